"""Co-simulation in the wild (issue 6): the DrillString FMU coupled with a top-drive speed
controller FMU built from Python with pythonfmu (examples/cosim/), through the master loop
of examples/cosim/master.py; and the C++ autodriller (examples/autodriller.cpp) that
holds a weight on bit through the C API, compiled by scripts/test-all.sh and passed in
DRILLSIM_AUTODRILLER (default target/autodriller); and the C++ torque-feedback rig
controller (examples/torque_feedback.cpp) that drives the top drive's motor torque
(`topdrive.mode = torque`), passed in DRILLSIM_TORQUE_FEEDBACK."""

import io
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

from conftest import ROOT, _path

sys.path.insert(0, str(ROOT / "examples" / "cosim"))
import master  # noqa: E402

RPM = math.pi / 30.0
H = 0.01
BM = {"regulator.enabled": False}
# Stick-slip scenario: stationary drilling at 80 rpm, the setpoint drops to 55 rpm at t = 0.
STICK_SLIP = dict(setpoint=55 * RPM, initial_speed=80 * RPM, drill_parameters=BM)


@pytest.fixture(scope="session")
def controller_fmu(tmp_path_factory):
    """target/TopDriveController.fmu, built now from examples/cosim/topdrive_controller.py."""
    dest = ROOT / "target"
    fmu = dest / "TopDriveController.fmu"
    fmu.unlink(missing_ok=True)
    subprocess.run(
        [sys.executable, "-m", "pythonfmu", "build", "-f", str(ROOT / "examples/cosim/topdrive_controller.py"),
         "--handle-state", "-d", str(dest)],
        check=True,
        capture_output=True,
        cwd=tmp_path_factory.mktemp("pythonfmu"),
    )
    assert fmu.exists()
    return str(fmu)


@pytest.fixture(scope="session")
def real_outputs(model_description):
    return [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]


def uncoupled(fmu_path, model_description, unzipdir, names, stop, speed, initial_speed, hookload=420e3):
    """The DrillString FMU alone: stationary at `initial_speed`, `speed` from t = 0 on,
    steps k * H; the outputs at every point (at t = 0 read before the speed is set, as the
    master reads them: `pipe.speed_top` follows a set input at once)."""
    vr = {v.name: v.valueReference for v in model_description.modelVariables}
    s = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                  modelIdentifier=model_description.coSimulation.modelIdentifier, instanceName="alone")
    s.instantiate()
    try:
        s.setupExperiment(startTime=0.0)
        s.setBoolean([vr["regulator.enabled"]], [False])
        s.enterInitializationMode()
        s.setReal([vr["hookload"], vr["topdrive.speed"]], [hookload, initial_speed])
        s.exitInitializationMode()
        vrs = [vr[n] for n in names]
        rows = [s.getReal(vrs)]
        s.setReal([vr["topdrive.speed"]], [speed])
        for k in range(round(stop / H)):
            s.doStep(k * H, (k + 1) * H - k * H)
            rows.append(s.getReal(vrs))
        s.terminate()
    finally:
        s.freeInstance()
    return np.array(rows)


def assert_same(a, b, rtol=1e-12, what=""):
    scale = max(1.0, np.abs(b).max())
    np.testing.assert_allclose(a, b, rtol=rtol, atol=rtol * scale, err_msg=what)


def test_controller_fmu_with_zero_gains_outputs_the_setpoint_exactly(controller_fmu):
    from fmpy import simulate_fmu

    torque = np.array([(0.0, 9e3), (1.0, 12e3), (2.0, 3e3)], dtype=[("time", float), ("surface.torque", float)])
    r = simulate_fmu(controller_fmu, stop_time=2.0, output_interval=H, input=torque,
                     start_values={"kp": 0.0, "ki": 0.0, "setpoint": 6.5}, output=["topdrive.speed"])
    assert np.all(r["topdrive.speed"] == 6.5)
    # With a gain, a torque rise slows the drive and the high-pass lets it recover.
    r = simulate_fmu(controller_fmu, stop_time=30.0, output_interval=H, start_values={"kp": 1e-3, "tau": 2.0},
                     input=np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1e3), (30.0, 1e3)], dtype=torque.dtype),
                     output=["topdrive.speed"])
    w, t = r["topdrive.speed"], r["time"]
    setpoint = 80 * RPM
    assert w[(t > 1.05) & (t < 1.2)].max() < setpoint - 0.8
    assert abs(w[-1] - setpoint) < 1e-4


def test_coupled_run_with_zero_gains_reproduces_the_uncoupled_fmu(
    fmu_path, controller_fmu, model_description, unzipdir, real_outputs
):
    stop = 20.0
    r = master.run(fmu_path, controller_fmu, stop, step=H, kp=0.0, ki=0.0, outputs=real_outputs, **STICK_SLIP)
    n = round(stop / H)
    assert len(r.time) == n + 1 and r.time[-1] == pytest.approx(stop)
    assert np.all(r.speed == 55 * RPM)
    alone = uncoupled(fmu_path, model_description, unzipdir, real_outputs, stop, 55 * RPM, 80 * RPM)
    for i, name in enumerate(real_outputs):
        assert_same(r.drill[name], alone[:, i], what=name)
    # The run is not trivial: the bit sticks.
    assert r.drill["bit.speed"].min() == 0.0 and r.drill["bit.speed"].max() > 2 * 55 * RPM


def test_a_rejected_and_redone_step_equals_the_smaller_steps_taken_directly(fmu_path, controller_fmu, real_outputs):
    stop = 20.0
    gains = dict(kp=2e-4, ki=1e-4)
    r = master.run(fmu_path, controller_fmu, stop, torque_jump=20.0, outputs=real_outputs, **gains, **STICK_SLIP)
    print(f"\nrollback: {r.rejections} rejected steps, {len(r.steps)} accepted, smallest {min(h for _, h in r.steps)} s")
    assert r.rejections > 100
    assert min(h for _, h in r.steps) < H / 2  # nested: a half step was rejected too
    direct = master.run(fmu_path, controller_fmu, stop, schedule=r.steps, outputs=real_outputs, **gains, **STICK_SLIP)
    assert direct.rejections == 0
    np.testing.assert_array_equal(direct.time, r.time)
    np.testing.assert_array_equal(direct.speed, r.speed)
    for name in real_outputs:
        np.testing.assert_array_equal(direct.drill[name], r.drill[name], err_msg=name)
    # The redone steps matter: the fixed 0.01 s grid gives a different trajectory.
    fixed = master.run(fmu_path, controller_fmu, stop, outputs=real_outputs, **gains, **STICK_SLIP)
    assert fixed.rejections == 0 and len(fixed.steps) == round(stop / H)
    at = np.isin(np.round(r.time / H, 9), np.round(fixed.time / H, 9))
    assert np.abs(r.drill["bit.speed"][at] - fixed.drill["bit.speed"]).max() > 1e-6


def test_speed_controller_reduces_stick_slip_severity(fmu_path, controller_fmu):
    stop, settled = 60.0, 30.0
    stiff = master.run(fmu_path, controller_fmu, stop, kp=0.0, ki=0.0, torque_jump=50.0, **STICK_SLIP)
    soft = master.run(fmu_path, controller_fmu, stop, torque_jump=50.0, **STICK_SLIP)  # the FMU's default gains
    s0, s1 = stiff.severity(settled), soft.severity(settled)
    m = soft.time >= settled
    print(f"\nseverity over {settled:g}..{stop:g} s at 55 rpm (BM): stiff drive {s0:.3f} "
          f"({stiff.rejections} steps rejected), speed controller {s1:.3f} ({soft.rejections} rejected); "
          f"controller's top-drive speed {soft.speed[m].min() / RPM:.2f}..{soft.speed[m].max() / RPM:.2f} rpm, "
          f"mean {soft.speed[m].mean() / RPM:.3f} rpm")
    assert s0 > 1.0  # full stick-slip: the bit stops and overshoots to more than twice the speed
    assert stiff.drill["bit.speed"][stiff.time >= settled].min() == 0.0
    assert s1 < 0.5 * s0  # the measured direction: the controller cuts it by a large factor
    assert soft.drill["bit.speed"][m].min() > 0.5 * 55 * RPM  # no sticking once settled
    assert soft.speed[m].mean() == pytest.approx(55 * RPM, rel=1e-3)  # still a speed controller
    assert stiff.rejections > 0  # the master's rollback was used


# The autodriller.

TARGET = 150e3
FORMATION = {
    "top": 0.05,
    "repeat": False,
    "layers": [
        {"thickness": 0.25, "epsilon": 150e6, "sigma": 150e6, "mu": 0.75},
        {"thickness": 1.0, "epsilon": 200e6, "sigma": 200e6, "mu": 1.0},
    ],
}
SETTLING = 10.0  # s
WINDOW = 5.0  # s, moving average of WOB: longer than the stick-slip period (about 3 s)
BAND = 0.05  # of the target


@pytest.fixture(scope="session")
def autodriller():
    return str(_path("DRILLSIM_AUTODRILLER", "target/autodriller"))


def drive(autodriller, guid, *args):
    out = subprocess.run([autodriller, guid, *args], check=True, capture_output=True, text=True).stdout
    return np.genfromtxt(io.StringIO(out), delimiter=",", names=True)


def moving_average(t, x, window):
    """Trailing moving average over `window` s, at the times t >= t[0] + window."""
    n = round(window / (t[1] - t[0]))
    return t[n - 1:], np.convolve(x, np.ones(n) / n, "valid")


@pytest.mark.parametrize("formation", ["homogeneous", "layered"])
def test_autodriller_holds_weight_on_bit(autodriller, model_description, formation):
    args = ["--target", str(TARGET), "--stop", "60"]
    if formation == "layered":
        args += ["--formation", json.dumps(FORMATION)]
    r = drive(autodriller, model_description.guid, *args)
    t, wob, hook = r["time"], r["wob"], r["hookload"]
    assert len(t) == 6001 and t[-1] == 60.0
    tm, avg = moving_average(t, wob, WINDOW)
    after = tm >= SETTLING + WINDOW  # windows wholly after the settling time
    dev = np.abs(avg[after] - TARGET).max() / TARGET
    mean = wob[t >= SETTLING].mean()
    print(f"\n{formation}: {WINDOW:g} s moving average of WOB within {100 * dev:.2f} % of {TARGET / 1e3:g} kN "
          f"after {SETTLING:g} s; mean {mean / 1e3:.2f} kN; raw {wob[t >= SETTLING].min() / 1e3:.1f}.."
          f"{wob[t >= SETTLING].max() / 1e3:.1f} kN; hook load {hook[t >= SETTLING].min() / 1e3:.1f}.."
          f"{hook[t >= SETTLING].max() / 1e3:.1f} kN")
    assert dev < BAND
    assert abs(mean - TARGET) < 0.01 * TARGET
    assert wob[0] < 0.9 * TARGET  # it had something to do: the start is 28 kN short
    assert r["rop"][t >= SETTLING].mean() > 0
    if formation == "layered":
        layer = r["layer"]
        assert layer[0] == -1 and layer[-1] == 1
        enter = t[np.argmax(layer == 1)]
        assert SETTLING + WINDOW < enter < 50.0, enter  # the change is inside the checked window
        # Harder rock, slower drilling: at the same hook load more weight would rest on the
        # bit; the autodriller picks up hook load to hold the target.
        before = (t > enter - 8) & (t < enter)
        later = t > enter + 8
        assert hook[later].mean() > hook[before].mean() + 1e3
        assert r["rop"][later].mean() < 0.9 * r["rop"][before].mean()


def test_autodriller_rejects_a_wrong_guid_and_a_bad_formation(autodriller, model_description):
    p = subprocess.run([autodriller, "{wrong}"], capture_output=True, text=True)
    assert p.returncode == 1 and "fmi2Instantiate" in p.stderr
    p = subprocess.run([autodriller, model_description.guid, "--formation", "{not json"], capture_output=True, text=True)
    assert p.returncode == 1 and "formation" in p.stderr


# The torque-feedback rig controller (topdrive.mode = torque through the C API).


@pytest.fixture(scope="session")
def torque_feedback():
    return str(_path("DRILLSIM_TORQUE_FEEDBACK", "target/torque_feedback"))


def stick_slip(r, start=100.0):
    """Stick fraction and severity (max - min bit speed over twice the mean top-drive speed)
    from `start` on."""
    after = r["time"] >= start
    w, top = r["bit_speed"][after], r["topdrive_speed"][after]
    return r["stuck"][after].mean(), (w.max() - w.min()) / (2 * top.mean())


@pytest.mark.parametrize("elements", [1, 20])
def test_torque_feedback_cures_the_stick_slip_of_the_stiff_drive(torque_feedback, model_description, elements):
    # The BM at 80 rpm sticks under a stiff speed loop (--z 0); the same loop with torque
    # feedback at the pipe's impedance does not. Both drive the motor torque from C++.
    n = ["--elements", str(elements), "--every", "10"]
    stiff = drive(torque_feedback, model_description.guid, "--z", "0", *n)
    soft = drive(torque_feedback, model_description.guid, *n)
    (stick0, sev0), (stick1, sev1) = stick_slip(stiff), stick_slip(soft)
    print(f"\nN = {elements}: stiff drive stick {stick0:.3f}, severity {sev0:.3f}; "
          f"torque feedback stick {stick1:.3f}, severity {sev1:.3f}")
    assert stick0 > 0.1 and sev0 > 1.0
    assert stick1 == 0.0 and sev1 < 0.3
    # The motor torque is the command, within the motor's limit, and the pipe's torque
    # follows it on average (the string is driven, not held).
    assert np.abs(soft["motor_torque"]).max() <= 50e3
    assert abs(soft["motor_torque"].mean() - soft["surface_torque"].mean()) < 0.02 * soft["surface_torque"].mean()


def test_torque_feedback_rejects_a_wrong_guid(torque_feedback):
    p = subprocess.run([torque_feedback, "{wrong}"], capture_output=True, text=True)
    assert p.returncode == 1 and "fmi2Instantiate" in p.stderr
