"""simulate and summary against the command line, which writes the same run through its
own code path (CSV text, summary.json); units against the generated modelDescription.xml."""

import json
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import drillsim
from conftest import ROOT, read_csv, run


@pytest.fixture(scope="module")
def default_run(drillsim_bin, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli")
    run([drillsim_bin, "simulate", "--out", str(out)])
    return read_csv(out / "timeseries.csv"), json.loads((out / "summary.json").read_text())


@pytest.fixture(scope="module")
def default_df():
    return drillsim.simulate()


def test_default_dataframe_equals_the_cli_timeseries(default_run, default_df):
    cli, _ = default_run
    df = default_df
    assert len(df) == len(cli) == 6001
    outputs = [n for n, row in drillsim.variables().iterrows() if row.causality == "output"]
    # Every output is in the DataFrame; every column both have is equal, bit for bit.
    assert set(outputs) <= set(df.columns)
    common = [c for c in cli.columns if c in df.columns]
    assert set(outputs) | {"time"} <= set(common)
    for c in common:
        np.testing.assert_array_equal(df[c].to_numpy(float), cli[c].to_numpy(float), err_msg=c)


def test_summary_equals_the_cli_summary(default_run, default_df):
    _, cli = default_run
    for s in (drillsim.summary(), default_df.attrs["summary"]):
        assert s.keys() == cli.keys()
        for k in cli:
            if k != "wall_seconds":
                assert s[k] == cli[k], k


def test_units_are_the_model_descriptions():
    root = ET.parse(ROOT / "modelDescription/modelDescription.xml").getroot()
    declared = {}
    for sv in root.iter("ScalarVariable"):
        typed = next(iter(sv))
        declared[sv.get("name")] = typed.get("unit", "")
    units = drillsim.simulate(duration=0.1).attrs["units"]
    assert units["time"] == "s"
    for name, u in units.items():
        if name != "time":
            assert u == declared[name], name
    assert units["bit.speed"] == "rad/s" and units["bit.tob"] == "N.m"


def test_inputs_are_in_the_series_as_piecewise_linear_signals():
    ramp = [[0.0, 8.0], [1.0, 6.0], [1.5, 6.0]]
    df = drillsim.simulate(duration=2.0, output_interval=0.05, hookload=430e3,
                           inputs={"topdrive.speed": ramp})
    t = df["time"].to_numpy()
    np.testing.assert_allclose(df["topdrive.speed"], np.interp(t, *np.array(ramp).T), rtol=0, atol=1e-12)
    assert (df["hookload"] == 430e3).all()


def test_keywords_and_the_document_are_the_same_scenario():
    a = drillsim.summary(duration=5, **{"regulator.enabled": False}, hookload=440e3)
    b = drillsim.summary({"duration": 5, "parameters": {"regulator.enabled": False},
                          "inputs": {"hookload": 440e3}})
    c = drillsim.summary(duration=5, regulator__enabled=False, hookload=440e3)
    assert {k: v for k, v in a.items() if k != "wall_seconds"} == \
        {k: v for k, v in b.items() if k != "wall_seconds"} == \
        {k: v for k, v in c.items() if k != "wall_seconds"}
    # BM vs DR differ (the keyword reached the model).
    d = drillsim.summary(duration=5, hookload=440e3)
    assert d["avg_rop"] != a["avg_rop"]


def test_scenario_file_path(tmp_path):
    p = tmp_path / "s.json"
    p.write_text(json.dumps({"duration": 3, "window": [1, 3]}))
    s = drillsim.summary(p)
    assert s["window"] == [1, 3] and math.isclose(s["duration"], 2.0)


def test_bad_input_names_the_field():
    with pytest.raises(ValueError, match=r"parameters\.bit\.radius"):
        drillsim.simulate(**{"bit.radius": -1.0})
    with pytest.raises(ValueError, match="bit.nonsense"):
        drillsim.simulate(**{"bit.nonsense": 1.0})
    with pytest.raises(ValueError, match="output"):
        drillsim.simulate(**{"bit.rop": 1.0})
    with pytest.raises(ValueError, match="duration"):
        drillsim.summary(duration=-1)


def test_a_bit_run_stops_on_its_rule_and_reports_like_the_cli(drillsim_bin, tmp_path):
    # The flats grow (bit.wear_coefficient) until stop.wearflat ends the run; Python's
    # keywords build the same scenario the CLI reads, and both report the same bit run.
    doc = {
        "duration": 300,
        "output_interval": 0.5,
        "parameters": {"regulator.enabled": False, "bit.wear_coefficient": 1e-13},
        "stop": {"wearflat": 0.9e-3},
    }
    path = tmp_path / "bit-run.json"
    path.write_text(json.dumps(doc))
    run([drillsim_bin, "simulate", "--scenario", str(path), "--out", str(tmp_path / "cli")])
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())["bit_run"]
    s = drillsim.summary(
        duration=300,
        output_interval=0.5,
        stop={"wearflat": 0.9e-3},
        **{"regulator.enabled": False, "bit.wear_coefficient": 1e-13},
    )["bit_run"]
    assert s == cli
    assert s["stopped_by"] == "wearflat"
    assert 0.9e-3 <= s["wearflat_final"] < 0.9e-3 + 1e-5
    assert s["time"] < 300
    assert s["units"]["footage"] == "m"
    with pytest.raises(ValueError, match="stop.wearflat"):
        drillsim.summary(stop={"wearflat": 0.9e-3})


def test_a_soft_top_drive_from_python_sticks_less_than_the_ideal_source():
    # topdrive.mode and topdrive.tuning are enumerations of the variable table: Python
    # takes them by value like the CLI. The BM at 80 rpm sticks under the ideal source;
    # the soft-tuned motor sticks less (docs/model.md 15), and its torque is an output.
    common = dict(duration=300, output_interval=0.5, window=[100, 300], regulator__enabled=False)
    ideal = drillsim.summary(**common)
    df = drillsim.simulate(**common, topdrive__mode=1, topdrive__tuning=1)
    soft = df.attrs["summary"]
    assert ideal["stick_fraction"] > 0.1
    assert soft["stick_fraction"] < 0.5 * ideal["stick_fraction"]
    assert df.attrs["units"]["topdrive.motor_torque"] == "N.m"
    assert (df["topdrive.motor_torque"].abs() <= 50e3).all()
    with pytest.raises(ValueError, match="topdrive.ki"):
        drillsim.summary(topdrive__mode=1, topdrive__ki=0.0)


def test_the_weight_on_bit_replaces_the_hookload():
    # wob= is the applied weight W_0; the hookload follows from the string's weight.
    s = drillsim.summary(duration=5, wob=150e3, regulator__enabled=False)
    assert abs(s["applied_weight"] - 150e3) < 1e-6
    base = {"inputs": {"hookload": 400e3}}
    assert abs(drillsim.summary(base, duration=5, wob=140e3)["applied_weight"] - 140e3) < 1e-6
    with pytest.raises(ValueError, match="inputs.wob"):
        drillsim.summary(wob=-1.0)


# The 12.25 in BHA of the worked example (docs/question), in field units.
BHA = json.loads((ROOT / "docs" / "question" / "bha.json").read_text())["bha"]


def test_a_bha_gives_the_command_lines_parameters(drillsim_bin, tmp_path):
    path = tmp_path / "bha.json"
    path.write_text(json.dumps({"bha": BHA}))
    out = run([drillsim_bin, "bha", "--scenario", str(path), "--format", "json"]).stdout
    assert drillsim.bha(BHA) == json.loads(out)["parameters"]
    p = drillsim.bha(BHA)
    assert p["bit.radius"] == 0.155575 and p["bit.blades"] == 5 and p["pipe.length"] == 3000.1464
    # A run with the bha reports what it derived, and is the run with those parameters.
    a = drillsim.summary(bha=BHA, duration=2.0, wob=150e3)
    b = drillsim.summary(duration=2.0, wob=150e3, parameters=p)
    assert a["bha"]["parameters"] == p
    assert a["avg_rop"] == b["avg_rop"] and a["mean_tob"] == b["mean_tob"]
    with pytest.raises(ValueError, match=r"bha\.pipe\.od"):
        drillsim.bha(dict(BHA, pipe={"od": "5 inch", "id": 0.1, "length": 100}))
    with pytest.raises(ValueError, match=r"parameters\.string\.C_p"):
        drillsim.simulate(bha=BHA, duration=1.0, **{"string.C_p": 500.0})


def test_regime_map_is_the_command_lines(drillsim_bin, tmp_path):
    """drillsim.regime_map runs `drillsim map`'s points: the same table to the digit, the
    same files with `out=`, and bad axes named."""
    path = tmp_path / "bha.json"
    path.write_text(json.dumps({"bha": BHA}))
    out = tmp_path / "cli"
    run([drillsim_bin, "map", "--scenario", str(path), "--wob", "60e3:120e3:2", "--rpm", "80:160:2",
         "--settle", "5:4:8", "--out", str(out)])
    cli = (out / "map.csv").read_text()
    df = drillsim.regime_map(bha=BHA, wob=[60e3, 120e3], rpm=[80, 160], settle=(5, 4, 8), out=tmp_path / "py")
    assert (tmp_path / "py" / "map.csv").read_text() == cli
    assert list(df.model) == ["BM"] * 4 + ["DR"] * 4
    assert df.attrs["units"]["avg_rop"] == "m/s"
    assert set(df.regime) <= {"steady", "oscillating", "stick-slip", "bit bounce", "doc-limited", "off bottom", "jammed"}
    for bad, field in [(dict(wob=[120e3, 60e3]), "wob"), (dict(wob=[60e3], rpm=[0.5]), "rpm"),
                       (dict(wob=[60e3], models=["bm", "bm"]), "models"), (dict(wob=[5e6]), "wob"),
                       (dict(wob=[60e3], settle=(1, 5, 2)), "settle")]:
        with pytest.raises(ValueError, match=field):
            drillsim.regime_map(bha=BHA, **bad)


def test_the_summary_units_are_the_command_lines(default_run):
    """One table of measures: the package's units are the summary.json's, "1" for a ratio."""
    _, summary = default_run
    for name, u in summary["units"].items():
        assert drillsim.SUMMARY_UNITS[name] == u, name
    assert drillsim.unit("efficiency") == "1"


def test_a_long_string_runs_at_a_coarse_step_and_the_explicit_chain_is_refused():
    # docs/model.md 12: 1000 elements need 0.24 ms for the explicit chain; auto steps it
    # implicitly at 1 ms, and the explicit scheme named is refused under the elements.
    common = dict(duration=2, output_interval=0.5, string__elements=1000, solver__step=1e-3)
    s = drillsim.summary(**common)
    assert s["duration"] > 1.99 and 0 < s["avg_rop"] < 1e-2
    named = drillsim.summary(**common, solver__pipe_scheme=2)
    assert named["avg_rop"] == s["avg_rop"]
    with pytest.raises(ValueError, match="string.elements"):
        drillsim.summary(**common, solver__pipe_scheme=1)
