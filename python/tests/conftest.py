"""Fixtures of the Python package's tests. The package must be installed
(``pip install ./python``); the command line they compare against is DRILLSIM_BIN
(default target/release/drillsim, built by ``cargo build --release``)."""

import os
import pathlib
import subprocess

import pandas as pd
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def drillsim_bin():
    p = pathlib.Path(os.environ.get("DRILLSIM_BIN", ROOT / "target/release/drillsim"))
    if not p.exists():
        pytest.fail(f"{p} does not exist: run cargo build --release (or set DRILLSIM_BIN)")
    return str(p)


def read_csv(path) -> pd.DataFrame:
    """A CSV of the command line, floats read back bit-exactly."""
    from drillsim._csv import read_csv_exact

    return read_csv_exact(path)


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, **kw)
