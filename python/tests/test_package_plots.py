"""Plots: the files are written and are images, the axes carry the names with their
units, and what is drawn is the data (in display units)."""

import math

import numpy as np
import pytest
from matplotlib.image import imread

import drillsim


@pytest.fixture(scope="module")
def df():
    return drillsim.simulate(duration=4.0, output_interval=0.01, **{"regulator.enabled": False})


def assert_image(path):
    assert path.stat().st_size > 1000
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    img = imread(path)
    # Not blank: the drawn lines make the picture vary.
    assert img.ndim == 3 and img[..., :3].std() > 0.01


def test_timeseries_plot(df, tmp_path):
    path = tmp_path / "series.png"
    fig = drillsim.plot_timeseries(df, ["bit.speed", "bit.rop", "bit.wob"], path)
    assert_image(path)
    axes = fig.axes
    assert [ax.get_ylabel() for ax in axes] == ["bit.speed [rpm]", "bit.rop [m/h]", "bit.wob [kN]"]
    assert axes[-1].get_xlabel() == "time [s]"
    x, y = axes[0].lines[0].get_data()
    np.testing.assert_array_equal(x, df["time"])
    np.testing.assert_allclose(y, df["bit.speed"] * 60 / (2 * math.pi), rtol=1e-15)
    si = drillsim.plot_timeseries(df, "bit.speed", display_units=False)
    assert si.axes[0].get_ylabel() == "bit.speed [rad/s]"
    with pytest.raises(ValueError, match="bit.nonsense"):
        drillsim.plot_timeseries(df, ["bit.nonsense"])


def test_sweep_plot(tmp_path):
    sw = drillsim.sweep({"duration": 6.0, "window": [3.0, 6.0]},
                        {"regulator.enabled": [False, True], "hookload": [400e3, 440e3]})
    path = tmp_path / "sweep.png"
    fig = drillsim.plot_sweep(sw, "hookload", ["avg_rop", "efficiency"], path, by="regulator.enabled")
    assert_image(path)
    assert [ax.get_ylabel() for ax in fig.axes] == ["avg_rop [m/s]", "efficiency"]
    assert fig.axes[-1].get_xlabel() == "hookload [kN]"
    lines = fig.axes[0].lines
    assert [ln.get_label() for ln in lines] == ["regulator.enabled = False", "regulator.enabled = True"]
    for ln, enabled in zip(lines, [False, True]):
        part = sw[sw["regulator.enabled"] == enabled].sort_values("hookload")
        np.testing.assert_allclose(ln.get_xdata(), part["hookload"] * 1e-3)
        np.testing.assert_array_equal(ln.get_ydata(), part["avg_rop"])
    svg = tmp_path / "sweep.svg"
    drillsim.plot_sweep(sw, "hookload", "mse", svg)
    assert svg.read_text().lstrip().startswith("<?xml") and "mse" in svg.read_text()


def test_the_fig11_example_writes_its_figure(tmp_path):
    import subprocess
    import sys

    from conftest import ROOT

    out = tmp_path / "fig11.png"
    subprocess.run([sys.executable, str(ROOT / "examples/fig11_bit_velocity.py"), "--duration", "8",
                    "--out", str(out)], check=True, capture_output=True, cwd=tmp_path)
    assert_image(out)
    # 8 s at about 26 m/h stays in the first (soft) layer, drawn green: the picture is
    # mostly the pale green of the shading, so green outweighs red over the whole image.
    img = imread(out)[..., :3]
    assert img[..., 1].mean() > img[..., 0].mean()


def test_the_frame_is_indexed_by_time_and_its_units_survive(df):
    assert df.index.name == "time [s]"
    np.testing.assert_array_equal(df.index.to_numpy(), df["time"].to_numpy())
    part = df.loc[1.0:2.0]
    assert part["time"].min() >= 1.0 and part["time"].max() <= 2.0 and len(part) == 101
    # pandas drops attrs in many operations; the unit is the name's.
    derived = (df[["bit.speed", "bit.wob"]] * 2).rolling(5).mean()
    assert [drillsim.unit(c) for c in derived.columns] == ["rad/s", "N"]
    named = drillsim.with_units(df[["time", "bit.speed", "bit.stuck", "bit.rop"]], display=True)
    assert list(named.columns) == ["time [s]", "bit.speed [rpm]", "bit.stuck", "bit.rop [m/h]"]
    np.testing.assert_allclose(named["bit.rop [m/h]"], df["bit.rop"] * 3600.0, rtol=1e-15)


def test_plots_draw_on_the_callers_axes_with_the_window_shaded(df):
    from matplotlib.figure import Figure

    fig = Figure()
    axes = fig.subplots(2, 1)
    got = drillsim.plot_timeseries(df, ["bit.speed", "bit.wob"], ax=axes, window=(1.0, 3.0))
    assert got is fig and len(fig.axes) == 2
    assert len(axes[1].lines) == 1 and axes[1].get_ylabel() == "bit.wob [kN]"
    shade = axes[0].patches[0]
    assert shade.get_x() == 1.0 and shade.get_x() + shade.get_width() == 3.0
    with pytest.raises(ValueError, match="ax: 1 axes given for 2 panels"):
        drillsim.plot_timeseries(df, ["bit.speed", "bit.wob"], ax=axes[0])


def test_the_regime_map_plot_puts_values_in_cells_and_the_legend_outside(tmp_path):
    m = drillsim.regime_map(wob=[100e3, 200e3], rpm=[60, 120], settle=(2, 2, 4), linear=False)
    fig = drillsim.plot_map(m, "BM", tmp_path / "map.png")
    assert_image(tmp_path / "map.png")
    ax = fig.axes[0]
    texts = [t.get_text() for t in ax.texts]
    bm = m[m.model == "BM"]
    for _, row in bm.iterrows():
        assert any(t.startswith(f"{row.avg_rop * 3600:.1f} / {row.severity:.2f}") for t in texts), texts
    assert ax.get_xlabel() == "weight on bit W_0 [kN]"
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    renderer = FigureCanvasAgg(fig).get_renderer()
    legend = ax.get_legend().get_window_extent(renderer)
    assert legend.x0 >= ax.get_window_extent(renderer).x1, "the legend lies right of the data"
    with pytest.raises(ValueError, match="model"):
        drillsim.plot_map(m, "scenario")


def test_profiles_come_with_the_run_and_plot_along_the_hole(tmp_path):
    survey = [[0, 0, 0], [500, 0, 0], [1100, 1.0472, 0], [3000, 1.0472, 0]]
    df = drillsim.simulate(duration=2, profiles=[0, 2], **{"string.elements": 10, "well.survey": survey})
    p = df.attrs["profiles"]
    assert list(p.columns) == ["time", "md", "speed", "velocity", "tension", "torque", "normal_load", "stuck"]
    assert len(p) == 2 * 11 and sorted(set(p["time"])) == [0.0, 2.0]
    # The top node's tension and torque are the outputs' at the same instant.
    top = p[(p["time"] == 2.0) & (p["md"] == 0.0)].iloc[0]
    assert top["tension"] == df["surface.tension"].iloc[-1]
    assert top["torque"] == df["surface.torque"].iloc[-1]
    assert drillsim.profile_units()["normal_load"] == "N/m"
    fig = drillsim.plot_profile(df, path=tmp_path / "profile.png")
    assert len(fig.axes) == 4 and (tmp_path / "profile.png").is_file()
    assert drillsim.simulate(duration=1).attrs["profiles"] is None
    with pytest.raises(ValueError, match="profiles"):
        drillsim.plot_profile(drillsim.simulate(duration=1))
