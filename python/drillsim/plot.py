"""Matplotlib figures: a run's time series, its pipe profiles along the hole, a sweep's
measures against a varied name, and a regime map.

The figures are built on ``matplotlib.figure.Figure`` (no pyplot), so they work in any
backend, in threads and without a display. Each function draws on axes of its own, or on
the caller's (``ax=``: one Axes, or one per panel), and returns the figure; given ``path``
it also saves it (the format from the suffix: .png, .svg, .pdf). Legends sit outside the
data.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
from matplotlib.figure import Figure

from ._core import display_unit, unit


def _label(name: str, display: bool) -> tuple[str, float]:
    u, factor = display_unit(name) if display else (unit(name), 1.0)
    # A ratio ("1") reads best by its name alone.
    return (f"{name} [{u}]" if u and u != "1" else name), factor


def _axes(ax, count: int, size: tuple[float, float]):
    """``count`` axes stacked on one figure: the caller's (one Axes or a sequence), or new."""
    if ax is None:
        fig = Figure(figsize=size, layout="constrained")
        return fig, list(fig.subplots(count, 1, sharex=True, squeeze=False)[:, 0])
    axes = [ax] if hasattr(ax, "plot") else list(ax)
    if len(axes) != count:
        raise ValueError(f"ax: {len(axes)} axes given for {count} panels")
    return axes[0].figure, axes


def plot_timeseries(df, columns: Sequence[str] | str, path=None, *, display_units: bool = True,
                    title: str | None = None, window=None, ax=None) -> Figure:
    """One panel per column of ``df`` (a :func:`drillsim.simulate` result) against time,
    sharing the time axis; each y label is ``name [unit]``, in display units (rpm, m/h,
    kN, ...) unless ``display_units=False``. ``window`` ``(start, end)`` s is shaded (by
    default the run's averaging window, from ``df.attrs["summary"]``)."""
    columns = [columns] if isinstance(columns, str) else list(columns)
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise ValueError(f"no column {missing} in the time series")
    fig, axes = _axes(ax, len(columns), (8, 1.8 + 1.7 * len(columns)))
    if window is None:
        window = df.attrs.get("summary", {}).get("window")
    for axis, name in zip(axes, columns):
        label, factor = _label(name, display_units)
        if window is not None:
            axis.axvspan(window[0], window[1], color="0.9", zorder=0)
        axis.plot(df["time"], df[name].astype(float) * factor, lw=0.8)
        axis.set_ylabel(label)
        axis.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    if title:
        fig.suptitle(title)
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


# The display units of a profile's quantities: those of the outputs they profile.
_PROFILE_DISPLAY = {
    "speed": ("rpm", 30.0 / np.pi),
    "velocity": ("m/h", 3600.0),
    "tension": ("kN", 1e-3),
    "torque": ("kN.m", 1e-3),
    "normal_load": ("N/m", 1.0),
}


def plot_profile(df, columns: Sequence[str] | str = ("speed", "tension", "torque", "normal_load"),
                 path=None, *, display_units: bool = True, title: str | None = None,
                 ax=None) -> Figure:
    """One panel per quantity of a run's pipe profiles against measured depth, one line per
    instant: ``df`` is a :func:`drillsim.simulate` result whose scenario set ``profiles``
    (or its ``df.attrs["profiles"]`` frame)."""
    profiles = df.attrs.get("profiles") if "md" not in df.columns else df
    if profiles is None:
        raise ValueError("no profiles in this run: give the scenario `profiles` (times, s)")
    columns = [columns] if isinstance(columns, str) else list(columns)
    missing = [c for c in columns if c not in _PROFILE_DISPLAY]
    if missing:
        raise ValueError(f"no profile quantity {missing} (the quantities: {list(_PROFILE_DISPLAY)})")
    units = profiles.attrs.get("units", {})
    fig, axes = _axes(ax, len(columns), (8, 1.8 + 1.7 * len(columns)))
    for axis, name in zip(axes, columns):
        u, factor = _PROFILE_DISPLAY[name] if display_units else (units.get(name, ""), 1.0)
        for t, rows in profiles.groupby("time"):
            axis.plot(rows["md"], rows[name] * factor, lw=1.0, label=f"t = {t:g} s")
        axis.set_ylabel(f"{name} [{u}]")
        axis.grid(alpha=0.3)
    axes[-1].set_xlabel("md [m]")
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
    if title:
        fig.suptitle(title)
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


def plot_sweep(df, x: str, y: Sequence[str] | str, path=None, *, by: str | None = None,
               display_units: bool = True, title: str | None = None, ax=None) -> Figure:
    """A sweep's measures ``y`` (columns of a :func:`drillsim.sweep` result) against the
    varied name ``x``, one panel per measure, one line per value of ``by`` (another varied
    name, e.g. ``regulator.enabled``) if given. Labels are ``name [unit]``."""
    ys = [y] if isinstance(y, str) else list(y)
    for name in [x, *ys, *([by] if by else [])]:
        if name not in df.columns:
            raise ValueError(f"no column `{name}` in the sweep")
    fig, axes = _axes(ax, len(ys), (7.5, 1.8 + 2.2 * len(ys)))
    xlabel, xf = _label(x, display_units)
    groups = [(None, df)] if by is None else list(df.groupby(by, sort=True))
    for axis, name in zip(axes, ys):
        label, factor = _label(name, display_units)
        for key, part in groups:
            part = part.sort_values(x)
            axis.plot(part[x] * xf, part[name] * factor, marker="o", ms=3,
                      label=None if by is None else f"{by} = {key}")
        axis.set_ylabel(label)
        axis.grid(alpha=0.3)
        if by is not None:
            axis.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    axes[-1].set_xlabel(xlabel)
    if title:
        fig.suptitle(title)
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


# The regimes in the command line's order and colours (its figures and this one agree).
REGIMES = {
    "jammed": "#ff00ff",
    "steady": "#78be78",
    "oscillating": "#f0c850",
    "stick-slip": "#d23c32",
    "bit bounce": "#5a50c8",
    "doc-limited": "#3c3c3c",
    "off bottom": "#aaaaaa",
}


def plot_map(df, model: str = "BM", path=None, *, ax=None, title: str | None = None) -> Figure:
    """A :func:`drillsim.regime_map` result for one ``model`` (``"BM"``, ``"DR"`` or
    ``"scenario"``) as the command line draws it: weight on bit (kN) to the right, speed
    (rpm) upward, each cell coloured by its regime with its average ROP (m/h) and severity
    written in it, unsettled points marked x, the legend outside the data."""
    from matplotlib.patches import Patch

    part = df[df["model"] == model]
    if part.empty:
        raise ValueError(f"model: no rows for `{model}` (the map has {sorted(set(df['model']))})")
    wob = np.sort(part["applied_weight"].unique())
    rpm = np.sort(part["topdrive_speed"].unique())
    colours = np.ones((len(rpm), len(wob), 3))
    if ax is None:
        fig = Figure(figsize=(9, 6), layout="constrained")
        ax = fig.subplots()
    fig = ax.figure
    names = list(REGIMES)
    for _, row in part.iterrows():
        i = int(np.searchsorted(wob, row["applied_weight"]))
        j = int(np.searchsorted(rpm, row["topdrive_speed"]))
        hex_colour = REGIMES.get(row["regime"], "#bebebe")
        colours[j, i] = [int(hex_colour[k:k + 2], 16) / 255 for k in (1, 3, 5)]
        dark = names.index(row["regime"]) in (3, 4, 5) if row["regime"] in names else False
        text = f"{row['avg_rop'] * 3600:.1f} / {row['severity']:.2f}"
        if str(row.get("settled")).lower() == "false":
            text += " x"
        ax.text(i, j, text, ha="center", va="center", fontsize=7, color="white" if dark else "black")
    ax.imshow(colours, origin="lower", aspect="auto")
    ax.set_xticks(range(len(wob)), [f"{w / 1e3:.0f}" for w in wob])
    ax.set_yticks(range(len(rpm)), [f"{w * 30 / np.pi:.0f}" for w in rpm])
    ax.set_xlabel("weight on bit W_0 [kN]")
    ax.set_ylabel("top-drive speed [rpm]")
    ax.set_title(title or f"{model}: regime; in each cell ROP [m/h] / severity (x: not settled)")
    seen = [r for r in names if r in set(part["regime"])]
    ax.legend(handles=[Patch(color=REGIMES[r], label=r) for r in seen], loc="upper left",
              bbox_to_anchor=(1.01, 1.0), fontsize="small")
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig
