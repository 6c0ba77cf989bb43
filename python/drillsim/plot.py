"""Matplotlib figures: a run's time series and a sweep's measures against a varied name.

The figures are built on ``matplotlib.figure.Figure`` (no pyplot), so they work in any
backend, in threads and without a display; each function returns the figure and, given
``path``, also saves it (the format from the suffix: .png, .svg, .pdf).
"""

from __future__ import annotations

from typing import Sequence

from matplotlib.figure import Figure

from ._core import display_unit, unit


def _label(name: str, display: bool) -> tuple[str, float]:
    u, factor = display_unit(name) if display else (unit(name), 1.0)
    return (f"{name} [{u}]" if u else name), factor


def plot_timeseries(df, columns: Sequence[str] | str, path=None, *, display_units: bool = True,
                    title: str | None = None) -> Figure:
    """One panel per column of ``df`` (a :func:`drillsim.simulate` result) against time,
    sharing the time axis; each y label is ``name [unit]``, in display units (rpm, m/h,
    kN, ...) unless ``display_units=False``."""
    columns = [columns] if isinstance(columns, str) else list(columns)
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise ValueError(f"no column {missing} in the time series")
    fig = Figure(figsize=(8, 1.8 + 1.7 * len(columns)), layout="constrained")
    axes = fig.subplots(len(columns), 1, sharex=True, squeeze=False)[:, 0]
    for ax, name in zip(axes, columns):
        label, factor = _label(name, display_units)
        ax.plot(df["time"], df[name].astype(float) * factor, lw=0.8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    if title:
        fig.suptitle(title)
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


def plot_sweep(df, x: str, y: Sequence[str] | str, path=None, *, by: str | None = None,
               display_units: bool = True, title: str | None = None) -> Figure:
    """A sweep's measures ``y`` (columns of a :func:`drillsim.sweep` result) against the
    varied name ``x``, one panel per measure, one line per value of ``by`` (another varied
    name, e.g. ``regulator.enabled``) if given. Labels are ``name [unit]``."""
    ys = [y] if isinstance(y, str) else list(y)
    for name in [x, *ys, *([by] if by else [])]:
        if name not in df.columns:
            raise ValueError(f"no column `{name}` in the sweep")
    fig = Figure(figsize=(7, 1.8 + 2.2 * len(ys)), layout="constrained")
    axes = fig.subplots(len(ys), 1, sharex=True, squeeze=False)[:, 0]
    xlabel, xf = _label(x, display_units)
    groups = [(None, df)] if by is None else list(df.groupby(by, sort=True))
    for ax, name in zip(axes, ys):
        label, factor = _label(name, display_units)
        for key, part in groups:
            part = part.sort_values(x)
            ax.plot(part[x] * xf, part[name] * factor, marker="o", ms=3,
                    label=None if by is None else f"{by} = {key}")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        if by is not None:
            ax.legend(fontsize="small")
    axes[-1].set_xlabel(xlabel)
    if title:
        fig.suptitle(title)
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig
