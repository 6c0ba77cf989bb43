"""Paper 001's Fig. 11 from Python: the bit's axial velocity (ROP) while drilling
interbedded soft and hard layers as thick as the bit is high (H = b), at a hookload of
440 kN and 80 rpm, for the benchmark model (BM) and the downhole-regulator model (DR).
Soft layers are shaded green, hard ones red, as in the paper.

    pip install ./python
    python examples/fig11_bit_velocity.py [--scenario docs/tuned-regulator.json] [--out fig11.png]

The layers are paper 001's Table 1 rocks, from the initial bit tip down, soft first; the
bit starts on the stationary state in soft rock. `--scenario` adds a base scenario (for
example the tuned regulator); the figure is written as PNG (or SVG/PDF by its suffix).
"""

import argparse
import json
import pathlib

from matplotlib.figure import Figure

import drillsim

SOFT = {"epsilon": 150e6, "sigma": 150e6, "mu": 0.75}
HARD = {"epsilon": 200e6, "sigma": 200e6, "mu": 1.0}


def run(base, enabled, duration, height):
    formation = {"top": 0.0, "repeat": True,
                 "layers": [{"thickness": height, **SOFT}, {"thickness": height, **HARD}]}
    return drillsim.simulate(base, duration=duration, output_interval=0.005, hookload=440e3,
                             **{"regulator.enabled": enabled, "formation": formation})


def shade_layers(ax, df):
    """Green behind the time spent in soft layers, red in hard ones (by the tip's layer)."""
    layer = df["formation.layer"].to_numpy()
    t = df["time"].to_numpy()
    start = 0
    for i in range(1, len(t) + 1):
        if i == len(t) or layer[i] != layer[start]:
            color = "tab:green" if layer[start] in (-1, 0) else "tab:red"
            ax.axvspan(t[start], t[i - 1], color=color, alpha=0.12, lw=0)
            if i < len(t):
                ax.axvline(t[i], color="k", lw=0.5)
            start = i


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", help="base scenario JSON (default: the built-in defaults)")
    ap.add_argument("--duration", type=float, default=120.0, help="simulated time, s")
    ap.add_argument("--out", default="out/fig11_bit_velocity.png")
    args = ap.parse_args()
    base = json.loads(pathlib.Path(args.scenario).read_text()) if args.scenario else None
    # H = b: the bit height of the base scenario, else its default (docs/model.md 9).
    b = float((base or {}).get("parameters", {}).get("bit.height", 0.222))
    runs = {"BM": run(base, False, args.duration, b), "DR": run(base, True, args.duration, b)}

    fig = Figure(figsize=(9, 6), layout="constrained")
    axes = fig.subplots(2, 1, sharex=True, sharey=True)
    unit, factor = drillsim.display_unit("bit.rop")
    for ax, (name, df) in zip(axes, runs.items()):
        shade_layers(ax, df)
        ax.plot(df["time"], df["bit.rop"] * factor, lw=0.6, color="k")
        s = df.attrs["summary"]
        ax.set_title(f"{name}: average ROP {s['avg_rop'] * 3600:.1f} m/h, "
                     f"efficiency {s['efficiency']:.3f}", fontsize="medium")
        ax.set_ylabel(f"bit.rop [{unit}]")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"Interbedded soft/hard layers, H = b = {b} m, hookload 440 kN, 80 rpm")
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=130)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
