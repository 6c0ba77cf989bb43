"""drillsim.stability is the command line's linear stability map: the same rows for the
same grid, and the verdicts the model's documentation states (docs/model.md 13)."""

import numpy as np

import drillsim

from conftest import read_csv, run


def test_stability_equals_the_command_line(drillsim_bin, tmp_path):
    df = drillsim.stability(hookload=[400e3, 440e3], speed_rpm=[60.0, 120.0], intervals=12)
    run([drillsim_bin, "stability", "--hookload", "400e3:440e3:2", "--speed-rpm", "60:120:2",
         "--intervals", "12", "--serial", "--out", str(tmp_path / "s")])
    cli = read_csv(tmp_path / "s" / "stability.csv")
    assert list(df.columns) == list(cli.columns)
    assert len(df) == len(cli) == 8
    # Bit for bit: the same rows of the same library.
    assert df.astype(str).equals(cli.astype(str))
    assert df.attrs["units"]["abscissa"].startswith("1/s")


def test_the_default_bm_is_torsionally_unstable_and_heavy_damping_leaves_an_axial_mode():
    # docs/model.md 9 and 13: with the defaults the BM's torsional mode is unstable at
    # 20-200 rpm; with string.D_ta = 350 the torsional mode is stable and the axial
    # regenerative mode is unstable at 80 rpm and stable at 150 rpm (crossing near 113 rpm).
    d = drillsim.stability(hookload=[420e3], speed_rpm=[30.0, 150.0], intervals=12)
    bm = d[d.model == "BM"]
    # The torsional root is unstable at both speeds (at 30 rpm an axial root lies further
    # right and is the rightmost).
    assert (bm.verdict == "unstable").all() and (bm.torsional_rate > 0).all()
    h = drillsim.stability(hookload=[420e3], speed_rpm=[80.0, 150.0], intervals=12,
                           **{"string.D_ta": 350.0})
    bm = h[h.model == "BM"].set_index("topdrive_speed")
    slow, fast = bm.iloc[0], bm.iloc[1]
    assert slow.verdict == "unstable" and slow["mode"] == "axial"
    assert fast.verdict == "stable"
    assert np.isfinite(bm.abscissa).all()
