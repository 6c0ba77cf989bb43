"""Reading the command line's CSVs back: shortest round-trip decimals to the same floats,
a units row under the header skipped. Below both the run (``_core``) and the sweep
(``_sweep``), which read them."""

from __future__ import annotations

import io

import pandas as pd

from . import _native

# The CSVs hold shortest round-trip decimals; read them back bit-exactly (pandas 3 does by
# default and deprecates the option).
_EXACT = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}


def _is_units_row(line: str) -> bool:
    """A row of unit names under the header (``s,N,rad/s,...``), as a tool may write one."""
    known = {u for _, u in _native.summary_units()} | {row[3] for row in _native.variables()} | {"s", "-"}
    fields = [f.strip().strip('"') for f in line.rstrip("\n").split(",")]
    return any(fields) and all(f in known for f in fields)


def read_csv_exact(source) -> pd.DataFrame:
    """A CSV of the command line (a path, a file object or CSV text in a StringIO), floats
    read back bit-exactly; a units row under the header, if there is one, is skipped."""
    if hasattr(source, "read"):
        text = source.read()
    else:
        with open(source) as f:
            text = f.read()
    lines = text.splitlines(keepends=True)
    if len(lines) > 1 and _is_units_row(lines[1]):
        text = lines[0] + "".join(lines[2:])
    return pd.read_csv(io.StringIO(text), **_EXACT)


