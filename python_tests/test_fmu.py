"""The packaged DrillString.fmu through fmpy: validation, agreement with the command line,
inputs from a table, FMU state rollback and serialization, reset, parallel instances, and
error handling (every bad call returns an error status with a logged message). The FMI 3.0
DrillString3.fmu (beside it, or DRILLSIM_FMU3) is validated and simulated too, and must give
the FMI 2.0 results."""

import ctypes
import json
import math
import threading

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CoSimulation, fmi2Error, fmi2ModelExchange, fmi2OK
from fmpy.validation import validate_fmu

from conftest import ROOT, run_cli

STOP = 10.0
H = 0.01
DYNAMIC = {"hookload": 300e3}  # DR in stick-slip: events, regulator strokes


def test_validate_fmu_finds_no_problems(fmu_path):
    assert validate_fmu(fmu_path) == []


def fmu3_path(fmu_path):
    import os

    return os.environ.get("DRILLSIM_FMU3") or os.path.join(os.path.dirname(fmu_path), "DrillString3.fmu")


def test_fmi3_fmu_validates_and_simulates_like_fmi2(fmu_path, output_names):
    path3 = fmu3_path(fmu_path)
    assert validate_fmu(path3) == []
    start = {"regulator.enabled": False}
    a = simulate_fmu(fmu_path, stop_time=2.0, output_interval=H, start_values=start, output=output_names)
    b = simulate_fmu(path3, stop_time=2.0, output_interval=H, start_values=start, output=output_names)
    assert len(a) == len(b) == round(2.0 / H) + 1
    for col in output_names:
        x, y = np.asarray(a[col], dtype=float), np.asarray(b[col], dtype=float)
        np.testing.assert_allclose(y, x, rtol=1e-12, atol=1e-12, err_msg=col)


@pytest.mark.parametrize(
    "name, parameters",
    [("BM", {"regulator.enabled": False}), ("DR", {"regulator.enabled": True})],
)
def test_fmu_matches_command_line(name, parameters, fmu_path, drillsim_bin, output_names, tmp_path):
    scenario = {"duration": STOP, "output_interval": H, "parameters": parameters}
    cli = run_cli(drillsim_bin, scenario, tmp_path)
    fmu = simulate_fmu(
        fmu_path, stop_time=STOP, output_interval=H, start_values=parameters, output=output_names
    )
    assert len(fmu) == len(cli) == round(STOP / H) + 1
    np.testing.assert_array_equal(fmu["time"], cli["time"])
    for col in output_names:
        a = np.asarray(fmu[col], dtype=float)
        b = np.asarray(cli[col], dtype=float)
        scale = max(1.0, np.abs(b).max())
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * scale, err_msg=f"{name} {col}")


# The 12.25 in BHA of the worked example (docs/question), in field units.
BHA = json.loads((ROOT / "docs" / "question" / "bha.json").read_text())["bha"]


def test_fmu_takes_a_bha_through_drillsim_bha(fmu_path, drillsim_bin, output_names, tmp_path):
    """The FMU takes parameters, not dimensions: `drillsim bha --format json` gives them,
    and the FMU started with them runs the CLI's BHA scenario to round-off."""
    import subprocess

    scenario = {"duration": 3.0, "output_interval": H, "bha": BHA, "inputs": {"hookload": 950e3}}
    path = tmp_path / "bha.json"
    path.write_text(json.dumps(scenario))
    derived = json.loads(
        subprocess.run(
            [drillsim_bin, "bha", "--scenario", str(path), "--format", "json"],
            check=True, capture_output=True, text=True,
        ).stdout
    )["parameters"]
    assert derived["bit.blades"] == 5 and abs(derived["bit.radius"] - 0.155575) < 1e-15
    cli = run_cli(drillsim_bin, scenario, tmp_path)
    start = dict(derived, hookload=950e3)
    fmu = simulate_fmu(fmu_path, stop_time=3.0, output_interval=H, start_values=start, output=output_names)
    for col in output_names:
        b = np.asarray(cli[col], dtype=float)
        np.testing.assert_allclose(
            np.asarray(fmu[col], dtype=float), b, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(b).max()), err_msg=col
        )


def test_fmu_takes_a_survey_and_runs_the_wells_friction_like_the_cli(fmu_path, drillsim_bin, output_names, tmp_path):
    """A String parameter `well.survey` (docs/model.md 17) in both FMUs: the friction along
    the pipe, the stuck nodes and every other output as the command line's, to round-off;
    a survey of one station is refused by name at the end of initialization."""
    well = json.loads((ROOT / "docs" / "well" / "well.json").read_text())
    survey = json.dumps(well["parameters"]["well.survey"])
    parameters = {"string.elements": 12, "well.survey": survey, "well.mu_static": 0.3}
    scenario = {"duration": 3.0, "output_interval": H, "parameters": parameters, "inputs": {"hookload": 500e3}}
    cli = run_cli(drillsim_bin, scenario, tmp_path)
    assert float(np.asarray(cli["pipe.wall_torque"], dtype=float)[-1]) > 1e3
    start = dict(parameters, hookload=500e3)
    for path in (fmu_path, fmu3_path(fmu_path)):
        fmu = simulate_fmu(path, stop_time=3.0, output_interval=H, start_values=start, output=output_names)
        for col in output_names:
            b = np.asarray(cli[col], dtype=float)
            np.testing.assert_allclose(
                np.asarray(fmu[col], dtype=float), b, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(b).max()),
                err_msg=f"{path} {col}",
            )
        with pytest.raises(Exception, match="status 3"):
            simulate_fmu(path, stop_time=1.0, start_values={"string.elements": 12, "well.survey": "[[0, 0, 0]]"})


def test_dynamic_run_matches_command_line(fmu_path, drillsim_bin, output_names, tmp_path):
    scenario = {"duration": 5.0, "output_interval": H, "inputs": DYNAMIC}
    cli = run_cli(drillsim_bin, scenario, tmp_path)
    fmu = simulate_fmu(fmu_path, stop_time=5.0, output_interval=H, start_values=DYNAMIC, output=output_names)
    for col in output_names:
        b = np.asarray(cli[col], dtype=float)
        np.testing.assert_allclose(
            np.asarray(fmu[col], dtype=float), b, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(b).max()), err_msg=col
        )


def test_inputs_from_a_table_are_followed(fmu_path):
    w = 80 * math.pi / 30
    signals = np.array(
        [(0.0, 420e3, w), (3.0, 420e3, w), (3.0, 460e3, w), (8.0, 460e3, w)],
        dtype=[("time", np.float64), ("hookload", np.float64), ("topdrive.speed", np.float64)],
    )
    r = simulate_fmu(
        fmu_path,
        stop_time=8.0,
        output_interval=H,
        start_values={"regulator.enabled": False},
        input=signals,
        output=["hookload", "bit.rop", "bit.wob"],
    )
    t = r["time"]
    before = (t > 2.0) & (t < 3.0)
    after = (t > 7.0)
    np.testing.assert_allclose(r["hookload"][before], 420e3, rtol=1e-12)
    np.testing.assert_allclose(r["hookload"][after], 460e3, rtol=1e-12)
    # More hookload, less weight on bit, slower drilling.
    assert r["bit.wob"][after].mean() < r["bit.wob"][before].mean() - 30e3
    assert r["bit.rop"][after].mean() < 0.9 * r["bit.rop"][before].mean()


def initialize(slave, vr, reals=None, booleans=None):
    slave.setupExperiment(startTime=0.0)
    if booleans:
        slave.setBoolean([vr[k] for k in booleans], list(booleans.values()))
    slave.enterInitializationMode()
    if reals:
        slave.setReal([vr[k] for k in reals], list(reals.values()))
    slave.exitInitializationMode()


def start_dynamic(slave, vr, hookload=300e3, speed=None):
    """Initialized in the stationary state of the start inputs, then a hookload step at
    t = 0: a transient into stick-slip."""
    initialize(slave, vr)
    slave.setReal([vr["hookload"]], [hookload])
    if speed is not None:
        slave.setReal([vr["topdrive.speed"]], [speed])


def steps(slave, vrs, k0, k1):
    """Communication steps k0 -> k1 (times k * H, fmpy's arithmetic); the outputs after each."""
    rows = []
    t = k0 * H
    for k in range(k0 + 1, k1 + 1):
        nxt = k * H
        slave.doStep(t, nxt - t)
        t = nxt
        rows.append(slave.getReal(vrs))
    return np.array(rows)


def test_rollback_gives_bit_identical_outputs(make_slave, vr, output_names, model_description):
    reals = [vr[n] for n in output_names if model_description.modelVariables[[v.name for v in model_description.modelVariables].index(n)].type == "Real"]
    s = make_slave()
    start_dynamic(s, vr)
    steps(s, reals, 0, 100)
    state = s.getFMUstate()
    first = steps(s, reals, 100, 250)
    s.setFMUstate(state)
    second = steps(s, reals, 100, 250)
    assert np.array_equal(first, second)
    assert np.ptp(first[:, reals.index(vr["bit.speed"])]) > 1.0  # really dynamic

    # Through serialization into a fresh instance.
    blob = s.serializeFMUstate(state)
    s.freeFMUstate(state)
    fresh = make_slave(name="fresh")
    restored = fresh.deSerializeFMUstate(blob)
    fresh.setFMUstate(restored)
    third = steps(fresh, reals, 100, 250)
    assert np.array_equal(first, third)
    fresh.freeFMUstate(restored)


def test_reset_then_same_run_is_identical(make_slave, vr, output_names):
    vrs = [vr["bit.depth"], vr["bit.rop"], vr["bit.speed"], vr["surface.torque"]]
    s = make_slave()
    start_dynamic(s, vr)
    first = steps(s, vrs, 0, 200)
    s.reset()
    start_dynamic(s, vr)
    second = steps(s, vrs, 0, 200)
    assert np.array_equal(first, second)
    s.reset()
    s.enterInitializationMode()
    assert s.getReal([vr["hookload"], vr["string.M_a"]]) == [420e3, 62090.0]
    assert s.getBoolean([vr["regulator.enabled"]]) == [True]


def test_parallel_instances_equal_sequential(make_slave, vr):
    vrs = [vr["bit.depth"], vr["bit.speed"], vr["energy.dissipated"]]
    cases = [(300e3, None), (320e3, 6.0)]

    def run(i, out, slave):
        start_dynamic(slave, vr, *cases[i])
        out[i] = steps(slave, vrs, 0, 500)

    sequential = [None, None]
    for i in range(2):
        run(i, sequential, make_slave(name=f"seq{i}"))
    parallel = [None, None]
    slaves = [make_slave(name=f"par{i}") for i in range(2)]
    threads = [threading.Thread(target=run, args=(i, parallel, slaves[i])) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(2):
        assert np.array_equal(sequential[i], parallel[i])
    assert not np.array_equal(parallel[0], parallel[1])


def test_events_are_logged(make_slave, vr, log_capture):
    s = make_slave(capture=log_capture)
    s.setDebugLogging(True, ["logEvents"])
    start_dynamic(s, vr)
    steps(s, [], 0, 300)
    events = [m for st, c, m in log_capture.records if c == "logEvents"]
    assert any("stick" in m for m in events) and any("slip" in m for m in events)
    assert all(st == fmi2OK for st, c, m in log_capture.records)


def expect_error(log_capture, call, *words):
    log_capture.clear()
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status == fmi2Error
    errors = log_capture.errors()
    assert errors, "no message logged"
    for w in words:
        assert any(w in m for m in errors), (w, errors)


def test_bad_calls_return_errors_with_messages(make_slave, vr, log_capture):
    s = make_slave(capture=log_capture)
    # Wrong state.
    expect_error(log_capture, lambda: s.doStep(0.0, H), "not allowed in state instantiated")
    # Unknown value reference, wrong type, output set.
    expect_error(log_capture, lambda: s.setReal([12345], [1.0]), "unknown value reference 12345")
    expect_error(log_capture, lambda: s.setReal([vr["bit.blades"]], [3.0]), "bit.blades")
    expect_error(log_capture, lambda: s.setReal([vr["bit.rop"]], [3.0]), "output")
    # Non-finite values leave everything unchanged.
    expect_error(log_capture, lambda: s.setReal([vr["hookload"], vr["string.M_a"]], [400e3, math.nan]), "must be finite")
    expect_error(log_capture, lambda: s.setReal([vr["topdrive.speed"]], [math.inf]), "must be finite")
    # Bad formation JSON, and a JSON value that is not an object.
    expect_error(log_capture, lambda: s.setString([vr["formation"]], ["{layers: 1"]), "not valid JSON")
    expect_error(log_capture, lambda: s.setString([vr["formation"]], ["[1, 2]"]), "JSON object")
    # Derivative order 2.
    expect_error(
        log_capture,
        lambda: s.setRealInputDerivatives([vr["hookload"]], [2], [1.0]),
        "order 2",
    )
    s.enterInitializationMode()
    assert s.getReal([vr["hookload"], vr["string.M_a"]]) == [420e3, 62090.0]
    # Negative mass: rejected when initialization ends, naming the parameter.
    s.setReal([vr["string.M_a"]], [-1.0])
    expect_error(log_capture, lambda: s.getReal([vr["bit.rop"]]), "string.M_a")
    expect_error(log_capture, s.exitInitializationMode, "string.M_a", "must be positive")
    s.setReal([vr["string.M_a"]], [62090.0])
    s.exitInitializationMode()
    # Parameters are fixed now; wrong communication point; negative step.
    expect_error(log_capture, lambda: s.setReal([vr["string.M_b"]], [1.0]), "fixed")
    expect_error(log_capture, lambda: s.doStep(1.0, H), "not the FMU's time")
    expect_error(log_capture, lambda: s.doStep(0.0, -H), "not negative")
    expect_error(log_capture, s.cancelStep, "not supported")
    s.doStep(0.0, H)
    assert s.getReal([vr["hookload"]]) == [420e3]
    # Directional derivatives: of outputs with respect to inputs only.
    assert s.getDirectionalDerivative([vr["bit.rop"]], [vr["hookload"]], [1.0]) == [0.0]
    expect_error(log_capture, lambda: s.getDirectionalDerivative([vr["bit.rop"]], [vr["bit.wob"]], [1.0]), "`bit.wob`", "is an output, not an input")

    # Null pointers with n > 0 through raw ctypes.
    dll, c = s.dll, s.component
    log_capture.clear()
    status = dll.fmi2GetReal(c, None, ctypes.c_size_t(2), None)
    assert status == fmi2Error and any("NULL" in m for m in log_capture.errors())
    out = (ctypes.c_double * 1)()
    vrs = (ctypes.c_uint * 1)(vr["bit.rop"])
    assert dll.fmi2GetReal(c, vrs, ctypes.c_size_t(1), None) == fmi2Error
    assert dll.fmi2GetReal(c, None, ctypes.c_size_t(0), None) == fmi2OK
    assert dll.fmi2GetReal(c, vrs, ctypes.c_size_t(1), out) == fmi2OK and out[0] > 0
    assert dll.fmi2SetFMUstate(c, ctypes.c_void_p(12345)) == fmi2Error
    assert dll.fmi2DoStep(None, ctypes.c_double(0.0), ctypes.c_double(H), 0) == fmi2Error
    # Garbage as a serialized state.
    expect_error(log_capture, lambda: s.deSerializeFMUstate(b"not a state at all"), "not a drillsim FMU state")
    good = s.serializeFMUstate(st := s.getFMUstate())
    s.freeFMUstate(st)
    expect_error(log_capture, lambda: s.deSerializeFMUstate(good[:-100]), "corrupt")
    # Still usable after all that.
    s.doStep(H, H)
    assert s.getReal([vr["bit.depth"]])[0] > 0


def test_instantiate_refuses_wrong_guid_and_model_exchange(model_description, unzipdir, log_capture):
    for guid, kind, word in [
        ("{00000000-0000-0000-0000-000000000000}", fmi2CoSimulation, "GUID"),
        (model_description.guid, fmi2ModelExchange, "Co-Simulation"),
    ]:
        slave = FMU2Slave(
            guid=guid, unzipDirectory=unzipdir, modelIdentifier="DrillString", instanceName="x"
        )
        log_capture.clear()
        c = slave.fmi2Instantiate(b"x", kind, guid.encode(), b"", ctypes.byref(log_capture.callbacks), 0, 0)
        assert not c
        assert any(word in m for m in log_capture.errors()), log_capture.records
        slave.freeLibrary()


def test_input_derivatives_interpolate_within_a_step(make_slave, vr):
    s = make_slave()
    initialize(s, vr, booleans={"regulator.enabled": False})
    s.setReal([vr["hookload"]], [400e3])
    s.setRealInputDerivatives([vr["hookload"]], [1], [1e5])
    s.doStep(0.0, 0.1)
    assert s.getReal([vr["hookload"]])[0] == pytest.approx(410e3, rel=1e-12)
    # No new derivative: a new value makes the input constant again.
    s.setReal([vr["hookload"]], [420e3])
    s.doStep(0.1, 0.1)
    assert s.getReal([vr["hookload"]]) == [420e3]


def test_directional_derivatives_through_fmpy(make_slave, vr, model_description):
    """fmpy's reading of the ModelStructure and its own fmi2GetDirectionalDerivative call
    (docs/cosimulation.md 5): the three declared feedthrough pairs, and the derivatives of
    every Real output against central differences of the outputs read without stepping."""
    assert model_description.coSimulation.providesDirectionalDerivative
    deps = {u.variable.name: [d.name for d in u.dependencies] for u in model_description.outputs}
    assert deps["pipe.speed_top"] == ["topdrive.speed"]
    assert deps["pipe.speed_middle"] == ["topdrive.speed"]
    assert deps["surface.tension"] == ["hookload"]
    assert sum(1 for d in deps.values() if d) == 3
    reals = [
        v.valueReference
        for v in model_description.modelVariables
        if v.causality == "output" and v.type == "Real"
    ]
    s = make_slave()
    initialize(s, vr)
    steps(s, [vr["bit.rop"]], 0, 200)
    for name, value, nonzero in (("hookload", 420e3, 1), ("topdrive.speed", 80 * math.pi / 30, 2)):
        dv = 1e-3 * value
        s.setReal([vr[name]], [value + dv])
        up = np.array(s.getReal(reals))
        s.setReal([vr[name]], [value - dv])
        down = np.array(s.getReal(reals))
        s.setReal([vr[name]], [value])
        d = np.array(s.getDirectionalDerivative(reals, [vr[name]], [1.0]))
        np.testing.assert_allclose(d, (up - down) / (2 * dv), rtol=0, atol=1e-9)
        assert np.count_nonzero(d) == nonzero, (name, d)
