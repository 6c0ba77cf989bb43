"""drillsim: drill-string dynamics from Python.

The lumped axial-torsional benchmark model (BM) and downhole-regulator model (DR) with
exact set-valued bit-rock contact and friction, run by the drillsim library itself
through native bindings (the same code as the ``drillsim`` command line and the FMU).

- :func:`simulate`: one run, its time series as a pandas DataFrame indexed by time, each
  column named by its variable, whose unit :func:`unit` gives (:func:`with_units` writes
  them into the names);
- :func:`summary`: one run's measures (average ROP, efficiency, MSE, ...);
- :func:`bha`: the model's parameters from a BHA in dimensions (SI or field units);
- :func:`sweep`: a grid of runs, on all cores or on a Dask cluster;
- a scenario's ``profiles`` (times, s; ``string.elements >= 2``): the pipe along the hole
  at those instants in ``df.attrs["profiles"]`` (a row per node, :func:`profile_units`);
- :func:`plot_timeseries`, :func:`plot_profile`, :func:`plot_sweep`, :func:`plot_map`: matplotlib figures, on
  axes of their own or the caller's (``ax=``);
- :func:`variables`: every parameter, input and output with unit and description;
- :func:`stability`: the linear stability map of BM and DR over hookload x speed;
- :func:`regime_map`: the simulated regime map over weight on bit x speed (``drillsim map``).

Bad input raises ``ValueError`` naming the field; an internal failure raises
:class:`InternalError` (a ``RuntimeError``); Ctrl-C stops a run with
``KeyboardInterrupt``.

Everything is in SI units; the model and its choices are in docs/model.md of the
repository, the variables in docs/variables.md.
"""

from ._core import (
    SUMMARY_UNITS,
    bha,
    display_unit,
    profile_units,
    regime_map,
    simulate,
    stability,
    summary,
    unit,
    variables,
    with_units,
)
from ._native import InternalError
from ._sweep import read_sweep_csv, sweep
from .plot import plot_map, plot_profile, plot_sweep, plot_timeseries

__version__ = "0.1.0"

__all__ = [
    "simulate",
    "summary",
    "bha",
    "sweep",
    "read_sweep_csv",
    "plot_timeseries",
    "plot_profile",
    "profile_units",
    "plot_sweep",
    "plot_map",
    "with_units",
    "variables",
    "unit",
    "display_unit",
    "stability",
    "regime_map",
    "SUMMARY_UNITS",
    "InternalError",
]
