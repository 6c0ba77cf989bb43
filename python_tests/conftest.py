"""Shared fixtures for the FMU tests. Nothing is built here: scripts/test-all.sh packages
the FMU first and passes its path in DRILLSIM_FMU (default target/DrillString.fmu) and the
command line in DRILLSIM_BIN (default target/release/drillsim)."""

import ctypes
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

ROOT = pathlib.Path(__file__).resolve().parent.parent


def _path(env, default):
    p = pathlib.Path(os.environ.get(env, ROOT / default))
    if not p.exists():
        pytest.fail(f"{p} does not exist: run scripts/test-all.sh (or set {env})")
    return p


@pytest.fixture(scope="session")
def fmu_path():
    return str(_path("DRILLSIM_FMU", "target/DrillString.fmu"))


@pytest.fixture(scope="session")
def drillsim_bin():
    return str(_path("DRILLSIM_BIN", "target/release/drillsim"))


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    return extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("fmu")))


@pytest.fixture(scope="session")
def vr(model_description):
    """Value reference by variable name."""
    return {v.name: v.valueReference for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def output_names(model_description):
    return [v.name for v in model_description.modelVariables if v.causality == "output"]


class LogCapture:
    """An FMI logger that records (status, category, message); the messages are formatted
    from the variadic arguments by fmpy's native logger proxy."""

    def __init__(self):
        self.records = []

        def log(env, name, status, category, message):
            self.records.append((status, category.decode(), message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(0)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(0)
        from fmpy.logging import addLoggerProxy

        addLoggerProxy(ctypes.byref(self.callbacks))

    def errors(self):
        return [m for s, c, m in self.records if s == 3]

    def clear(self):
        self.records.clear()


@pytest.fixture
def log_capture():
    return LogCapture()


@pytest.fixture
def make_slave(model_description, unzipdir):
    """Instantiated FMU2Slave instances (with a log capture), freed after the test."""
    made = []

    def make(name="drill", capture=None, logging_on=False):
        slave = FMU2Slave(
            guid=model_description.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        slave.instantiate(callbacks=capture.callbacks if capture else None, loggingOn=logging_on)
        made.append(slave)
        return slave

    yield make
    for s in made:
        if s.component is not None:
            s.freeInstance()


def run_cli(drillsim_bin, scenario, tmp_path):
    """Runs `drillsim simulate` on a scenario dict; returns timeseries.csv as a structured
    array with the CSV's column names."""
    sc = tmp_path / "scenario.json"
    sc.write_text(json.dumps(scenario))
    out = tmp_path / "out"
    subprocess.run(
        [drillsim_bin, "simulate", "--scenario", str(sc), "--out", str(out)],
        check=True,
        capture_output=True,
    )
    return np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True, deletechars="")
