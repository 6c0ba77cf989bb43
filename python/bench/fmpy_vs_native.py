"""Wall time of the default 60 s run (DR, output every 0.01 s, every output recorded)
through the FMU with fmpy and through the native bindings; the numbers in
python/README.md come from this script.

    python python/bench/fmpy_vs_native.py target/DrillString.fmu

Needs fmpy (not a dependency of the package). Prints the minimum and the median of REPEATS runs of each,
and the largest difference between the two time series (they take the same
communication steps, so they agree to rounding)."""

import statistics
import sys
import time

import numpy as np
from fmpy import read_model_description, simulate_fmu

import drillsim

REPEATS = 15


def timed(f):
    times, result = [], None
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        result = f()
        times.append(time.perf_counter() - t0)
    return (min(times), statistics.median(times)), result


def main(fmu):
    md = read_model_description(fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    t_fmpy, r = timed(lambda: simulate_fmu(fmu, stop_time=60.0, output_interval=0.01,
                                           output=outputs, validate=False))
    t_native, df = timed(drillsim.simulate)
    t_summary, _ = timed(drillsim.summary)
    diff = max(float(np.max(np.abs(r[n].astype(float) - df[n].to_numpy(float)))) for n in outputs)
    print(f"fmpy simulate_fmu: min {t_fmpy[0] * 1e3:.0f} ms, median {t_fmpy[1] * 1e3:.0f} ms")
    print(f"native simulate:   min {t_native[0] * 1e3:.0f} ms, median {t_native[1] * 1e3:.0f} ms")
    print(f"native summary:    min {t_summary[0] * 1e3:.0f} ms, median {t_summary[1] * 1e3:.0f} ms (no time series kept)")
    print(f"rows: fmpy {len(r)}, native {len(df)}; max |difference| over outputs {diff:.3g}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "target/DrillString.fmu")
