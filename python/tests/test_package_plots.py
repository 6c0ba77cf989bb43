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
