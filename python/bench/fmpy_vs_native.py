"""Time of the default 60 s run (DR, output every 0.01 s, every output recorded) through
the FMU with fmpy and through the native bindings; the numbers in python/README.md come
from this script.

    python python/bench/fmpy_vs_native.py target/DrillString.fmu

Needs fmpy (not a dependency of the package). Prints, for REPEATS runs of each, the
minimum and median wall time and the minimum CPU time of this process (both paths run
in it; CPU time is the steadier figure on a shared machine), and the largest difference
between the two time series (they take the same communication steps)."""

import statistics
import sys
import time

import numpy as np
from fmpy import read_model_description, simulate_fmu

import drillsim

REPEATS = 15


def timed(f):
    wall, cpu, result = [], [], None
    for _ in range(REPEATS):
        w0, c0 = time.perf_counter(), time.process_time()
        result = f()
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
    return (min(wall), statistics.median(wall), min(cpu)), result


def line(label, t):
    return f"{label:<20} wall min {t[0] * 1e3:4.0f} ms, median {t[1] * 1e3:4.0f} ms; CPU min {t[2] * 1e3:4.0f} ms"


def main(fmu):
    md = read_model_description(fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    t_fmpy, r = timed(lambda: simulate_fmu(fmu, stop_time=60.0, output_interval=0.01,
                                           output=outputs, validate=False))
    t_native, df = timed(drillsim.simulate)
    t_summary, _ = timed(drillsim.summary)
    diff = max(float(np.max(np.abs(r[n].astype(float) - df[n].to_numpy(float)))) for n in outputs)
    print(line("fmpy simulate_fmu", t_fmpy))
    print(line("native simulate", t_native))
    print(line("native summary", t_summary) + " (no time series kept)")
    print(f"rows: fmpy {len(r)}, native {len(df)}; max |difference| over outputs {diff:.3g}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "target/DrillString.fmu")
