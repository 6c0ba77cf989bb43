"""Sweeps: a grid of runs over one base scenario, on all local cores or on a Dask cluster.

The grid, each run and each result row are the library's own (the same code as
``drillsim sweep``), so a sweep here equals the command line's sweep for the same grid,
value for value, however it is scheduled.
"""

from __future__ import annotations

import csv
import io
from typing import Iterable, Mapping

import pandas as pd

from . import _core, _native, _scenario
from ._csv import read_csv_exact


def _spec_value(v) -> str:
    if isinstance(v, bool) or (hasattr(v, "dtype") and v.dtype == bool):
        return "true" if bool(v) else "false"
    if isinstance(v, int):
        return str(v)
    return repr(float(v))  # shortest text that reads back as the same float


def specs(vary) -> list[str]:
    """``--vary`` specs of the command line from ``vary``: a dict ``name -> values`` (a list
    or array of numbers or booleans, or a ``"start:stop:count"`` string), or a list of
    ``"name=..."`` specs as the command line takes them. Names are FMI names (a double
    underscore stands for the dot)."""
    if isinstance(vary, str):
        return [vary]
    if isinstance(vary, Mapping):
        out = []
        for name, values in vary.items():
            name = name.replace("__", ".")
            if isinstance(values, str):
                out.append(f"{name}={values}")
            else:
                values = list(values)
                if not values:
                    raise ValueError(f"vary `{name}`: no values")
                out.append(f"{name}=" + ",".join(_spec_value(v) for v in values))
        return out
    return [str(s) for s in vary]


def _read(csv_text: str) -> pd.DataFrame:
    return read_csv_exact(io.StringIO(csv_text))


def read_sweep_csv(path) -> pd.DataFrame:
    """Reads a sweep CSV written by ``drillsim sweep`` (bit-exact floats, units attached)."""
    return _with_units(read_csv_exact(path))


def _with_units(df: pd.DataFrame) -> pd.DataFrame:
    df.attrs["units"] = {c: _core.unit(c) for c in df.columns}
    return df


def run_point(base_json: str, point_json: str, allow_large: bool = False) -> str:
    """One run of a sweep: the CSV header and row of one grid point (a Dask task)."""
    return _native.sweep_case_csv(base_json, point_json, allow_large)


def _client(client):
    from distributed import Client, LocalCluster

    if isinstance(client, Client):
        return client, False
    if client is True or client == "local":
        return Client(LocalCluster(processes=True, threads_per_worker=1)), True
    if isinstance(client, str):
        return Client(client), True
    raise TypeError("client must be a dask.distributed.Client, 'local' (or True) or a scheduler address")


def sweep(
    base=None,
    vary=None,
    client=None,
    *,
    progress: bool = True,
    serial: bool = False,
    allow_large: bool = False,
    **keywords,
) -> pd.DataFrame:
    """Runs every combination of the varied values (the last name varies fastest) and
    returns one row per run: the varied names, then the summary measures of the command
    line's sweep CSV (``avg_rop``, ``efficiency``, ..., ``error``), in SI units
    (``df.attrs["units"]``). A run that fails has its message in ``error``.

    ``base``: the base scenario (``None``, a dict or a path), with ``keywords`` applied as in
    :func:`simulate`. ``vary``: see :func:`specs`.

    ``client``: ``None`` runs on all local cores (``serial=True``: one at a time);
    a ``dask.distributed.Client`` runs one task per run on its cluster; ``"local"`` (or
    ``True``) starts
    a ``LocalCluster`` for this sweep, any other string is a scheduler address
    (``"tcp://host:8786"``). Workers need this package installed. A worker lost
    mid-sweep loses no run: the scheduler runs its tasks again elsewhere. ``progress``
    shows Dask's progress bar.

    The limits of the command line's sweep hold: at most 1e4 grid points (1e6 with
    ``allow_large=True``), each run's rows and steps as in :func:`simulate`, and 1e11
    internal steps in all; they are counted before any run starts.
    """
    if vary is None:
        raise ValueError("sweep needs at least one varied name (vary=...)")
    base_json = _scenario.to_json(_scenario.document(base, **keywords))
    spec_list = specs(vary)
    if client is None:
        return _with_units(_read(_native.sweep_csv(base_json, spec_list, serial, allow_large)))
    points = _native.sweep_points(base_json, spec_list, allow_large)
    client, owned = _client(client)
    try:
        futures = client.map(
            run_point, [base_json] * len(points), points, [allow_large] * len(points), pure=True
        )
        if progress:
            from distributed import progress as dask_progress

            dask_progress(futures)
        texts = client.gather(futures)
    finally:
        if owned:
            cluster = getattr(client, "cluster", None)
            client.close()
            if cluster is not None:
                cluster.close()
    return _with_units(_read(join_point_csvs(texts)))


def join_point_csvs(texts) -> str:
    """One CSV of the points' CSVs: the first's header record(s), then each one's row (its
    last record). Read as CSV records, not lines: a quoted message may hold a newline."""
    records = [list(csv.reader(io.StringIO(t))) for t in texts]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerows(records[0][:-1] if records else [])
    writer.writerows(r[-1] for r in records)
    return out.getvalue()
