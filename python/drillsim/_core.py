"""One run: the time series as a pandas DataFrame with units, and the summary."""

from __future__ import annotations

import json
import os

import numpy as np
import pandas as pd

from . import _native, _scenario
from ._csv import read_csv_exact

# Units of the summary's measures (the fields of the library's Summary and of the
# command line's summary.json and sweep CSV): the library's own table, "1" for a ratio.
SUMMARY_UNITS = dict(_native.summary_units())


def variables() -> pd.DataFrame:
    """The variable table: one row per FMI variable, indexed by name, with its causality,
    type, SI unit, display unit and factor (display = factor * SI) and description."""
    rows = _native.variables()
    df = pd.DataFrame(
        rows,
        columns=["name", "causality", "type", "unit", "display_unit", "display_factor", "description"],
    ).set_index("name")
    return df


_TABLE = {row[0]: row for row in _native.variables()}


def unit(name: str) -> str:
    """SI unit of a variable, a time-series column or a summary measure ("1" for a
    dimensionless measure, "" for a variable without a unit)."""
    if name == "time":
        return "s"
    if name in _TABLE:
        return _TABLE[name][3]
    return SUMMARY_UNITS.get(name, "")


def display_unit(name: str) -> tuple[str, float]:
    """``(display unit, factor)`` of a variable (rpm, m/h, kN, ...), ``(SI unit, 1)`` if none."""
    row = _TABLE.get(name)
    if row is not None and row[4]:
        return row[4], row[5]
    return unit(name), 1.0


def _frame(columns, values) -> pd.DataFrame:
    data = np.frombuffer(values, dtype="<f8").reshape(-1, len(columns))
    df = pd.DataFrame(data, columns=columns)
    for name in columns:
        kind = _TABLE[name][2] if name in _TABLE else "Real"
        if kind == "Boolean":
            df[name] = df[name] != 0.0
        elif kind == "Integer":
            df[name] = df[name].astype("int64")
    return df


def simulate(scenario=None, *, allow_large: bool = False, **keywords) -> pd.DataFrame:
    """Runs one scenario and returns its time series: ``time``, the inputs (``hookload``,
    ``topdrive.speed``) and every output, one row per output interval from t = 0, in SI
    units, indexed by time (the index ``time [s]``: ``df.loc[20:60]`` is a window).
    ``df.attrs["summary"]`` holds the run's summary (as :func:`summary` returns it).

    **Units.** Every column is named by its FMI variable, and a name has one SI unit:
    :func:`unit` gives it for any column of any frame derived from this one, whatever pandas
    did to ``attrs`` (which many operations drop); ``df.attrs["units"]`` holds them too, and
    :func:`with_units` renames the columns ``name [unit]`` (SI or display units) for a
    table or a CSV. Values go in and come out in SI, the unit the names carry.

    ``scenario`` is ``None`` (the defaults), a dict or a path to a scenario JSON file;
    keywords set scenario fields and variables by name (see ``drillsim._scenario``).
    A bad name or value raises ``ValueError`` naming the field. A run of more than 2e6
    output rows or 2e9 internal steps is refused before it starts unless
    ``allow_large=True``; Ctrl-C stops a run with ``KeyboardInterrupt``.
    """
    doc = _scenario.document(scenario, **keywords)
    columns, values, summary_text, profiles = _native.simulate(
        _scenario.to_json(doc), True, allow_large
    )
    df = _frame(columns, values)
    df.index = pd.Index(df["time"].to_numpy(), name="time [s]")
    df.attrs["units"] = {c: unit(c) for c in columns}
    df.attrs["summary"] = json.loads(summary_text)
    df.attrs["scenario"] = doc
    df.attrs["profiles"] = _profiles(profiles)
    return df


def _profiles(values) -> pd.DataFrame | None:
    """The pipe's profiles of a run (its scenario's ``profiles``) as one long frame: a row
    per node and instant, columns ``time``, ``md`` and the quantities in SI units
    (``drillsim.profile_units()``); ``None`` when the scenario asked for none."""
    if len(values) == 0:
        return None
    names = [name for name, _ in _native.profile_columns()]
    data = np.frombuffer(values, dtype="<f8").reshape(-1, len(names))
    df = pd.DataFrame(data, columns=names)
    df["stuck"] = df["stuck"] != 0.0
    df.attrs["units"] = profile_units()
    return df


def profile_units() -> dict:
    """The SI unit of each column of a run's profiles (``df.attrs["profiles"]``)."""
    return dict(_native.profile_columns())


def with_units(df: pd.DataFrame, *, display: bool = False) -> pd.DataFrame:
    """A copy of ``df`` with each column named ``name [unit]`` (``[-]`` for a dimensionless
    one, none for a column without a unit) and, with ``display=True``, its values in the
    display unit (rpm, m/h, kN, ...: :func:`display_unit`). For reading and export; the
    library's functions take the plain names."""
    out = df.copy()
    renamed = {}
    for name in df.columns:
        u, factor = display_unit(name) if display else (unit(name), 1.0)
        if display and factor != 1.0:
            out[name] = df[name] * factor
        kind = _TABLE[name][2] if name in _TABLE else "Real"
        if u == "1" or (not u and kind == "Real" and name in _TABLE):
            renamed[name] = f"{name} [-]"
        elif u:
            renamed[name] = f"{name} [{u}]"
    return out.rename(columns=renamed)


def bha(bha=None, scenario=None, **keywords) -> dict:
    """The model parameters a BHA in dimensions gives, by FMI name in SI units: what a
    scenario's ``bha`` section sets (``drillsim bha --format json`` on the command line),
    and what an FMU takes as start values. ``bha`` is the section (a dict: ``pipe``,
    ``collars_above``, ``collars_below``, ``bit``, ``mud_density``, ...; each length a
    number in m or a string with its unit, ``"12.25 in"``), else the scenario's own.
    Bad dimensions raise ``ValueError`` naming the field (``bha.pipe.od``)."""
    if bha is not None:
        keywords["bha"] = bha
    doc = _scenario.document(scenario, **keywords)
    if "bha" not in doc:
        raise ValueError("bha: give the section, or a scenario that has one")
    return json.loads(_native.bha(_scenario.to_json(doc)))["parameters"]


def summary(scenario=None, *, allow_large: bool = False, **keywords) -> dict:
    """Runs one scenario without keeping the time series; returns the command line's
    ``summary.json`` document as a dict: the measures over the scenario's window (SI units,
    see ``SUMMARY_UNITS``), the energy ledger, per-layer measures (``layers``) and, for a
    repeating formation, the measures over whole repetitions (``whole_periods``).
    ``allow_large`` as in :func:`simulate`."""
    doc = _scenario.document(scenario, **keywords)
    _, _, summary_text, _ = _native.simulate(_scenario.to_json(doc), False, allow_large)
    return json.loads(summary_text)


def stability(
    scenario=None, hookload=None, speed_rpm=None, intervals=24, *, allow_large: bool = False, **keywords
) -> pd.DataFrame:
    """Linear stability of the stationary state of the BM and the DR over a grid of
    hookload (N, default 300-470 kN in 35 points) x top-drive speed (rpm, default 20-200 in
    37 points): one row per model and point with the stationary ROP and contraction, the
    spectral abscissa (1/s), the frequency of the rightmost root (Hz), the verdict and the
    mode that decides it (torsional or axial), as ``drillsim stability`` writes them
    (``stability.csv``; speeds in the ``topdrive_speed`` column in rad/s).
    ``df.attrs["units"]`` is the command line's units sidecar. ``scenario`` and keywords as
    in :func:`simulate`; ``intervals`` is the Chebyshev discretization's least size (2 to
    600). Hookloads and speeds must lie in the inputs' ranges, and speeds above zero must
    be fast enough for the discretization to resolve the delay (else ``ValueError`` with
    the slowest speed it resolves); a map of more than 1e4 points or an estimated 10 CPU
    minutes is refused unless ``allow_large=True``.
    """
    hookloads = np.linspace(300e3, 470e3, 35) if hookload is None else np.atleast_1d(hookload)
    speeds = np.linspace(20.0, 200.0, 37) if speed_rpm is None else np.atleast_1d(speed_rpm)
    doc = _scenario.document(scenario, **keywords)
    text, units = _native.stability(
        _scenario.to_json(doc),
        [float(h) for h in hookloads],
        [float(w) * (np.pi / 30.0) for w in speeds],  # rpm as the CLI converts it
        int(intervals),
        allow_large,
    )
    import io


    df = read_csv_exact(io.StringIO(text))
    df.attrs["units"] = json.loads(units)
    return df


def regime_map(
    scenario=None,
    *,
    wob=None,
    hookload=None,
    rpm=None,
    models=("bm", "dr"),
    settle=None,
    linear: bool = True,
    out=None,
    allow_large: bool = False,
    **keywords,
) -> pd.DataFrame:
    """The regime map of ``drillsim map``: BM and DR (``models``: any of ``"bm"``, ``"dr"``,
    ``"scenario"``) at every weight on bit ``wob`` (N; or ``hookload``, N) x top-drive
    speed ``rpm`` (default 40-200 in 9 points), each point started near its stationary
    state and settled over whole stick-slip cycles (``settle``: ``(transient, window,
    longest)`` in s, default 20, 14 and 28 periods of the string's torsional pendulum).
    One row per model and point, as ``map.csv``: regime, severity, stick and off-bottom
    fractions, average ROP (m/s), MSE (Pa), DR/BM ratios, the linear verdict
    (``linear=True``), whether the point settled, and its warnings. ``out``: a folder for
    the command line's table, figures and report too. ``scenario`` and keywords as in
    :func:`simulate` (a ``bha=`` for your own string). Bad axes raise ``ValueError``
    naming ``wob``, ``hookload``, ``rpm``, ``models`` or ``settle``."""
    if (wob is None) == (hookload is None):
        raise ValueError("wob: give the weights on bit (wob=...) or the hookloads (hookload=...), one of them")
    def numbers(name, values):
        try:
            return [float(x) for x in np.atleast_1d(values)]
        except (TypeError, ValueError):
            raise ValueError(f"{name}: must be numbers in SI (N for wob and hookload, rpm for rpm), not {values!r}") from None

    loads = numbers("wob" if wob is not None else "hookload", wob if wob is not None else hookload)
    speeds = numbers("rpm", np.linspace(40.0, 200.0, 9) if rpm is None else rpm)
    if models is None or not all(isinstance(m, str) for m in ([models] if isinstance(models, str) else models)):
        raise ValueError(f"models: must be names among 'bm', 'dr', 'scenario', not {models!r}")
    if settle is not None:
        settle = numbers("settle", settle)
        if len(settle) != 3:
            raise ValueError(f"settle: must be (transient, window, longest) in s, not {settle!r}")
    doc = _scenario.document(scenario, **keywords)
    text, units = _native.regime_map(
        _scenario.to_json(doc),
        loads,
        wob is not None,
        [w * (np.pi / 30.0) for w in speeds],
        [models] if isinstance(models, str) else list(models),
        None if settle is None else tuple(settle),
        bool(linear),
        None if out is None else os.fspath(out),
        allow_large,
    )
    import io


    df = read_csv_exact(io.StringIO(text))
    df.attrs["units"] = json.loads(units)
    return df
