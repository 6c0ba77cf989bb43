"""A small co-simulation master: the DrillString FMU and the TopDriveController FMU
(examples/cosim/topdrive_controller.py) coupled through fmpy's FMU2Slave, exchanging
`surface.torque` (drill -> controller) and `topdrive.speed` (controller -> drill) at
every communication point.

Exchange at a communication point t (the controller has direct feedthrough, the drill
string none from its speed input to its torque output, so there is no algebraic loop):

    T  = drill.surface.torque(t)
    controller.surface.torque <- T;  W = controller.topdrive.speed(t)
    drill.topdrive.speed <- W        (held constant over the step)
    drill.doStep(t, h); controller.doStep(t, h)

Step rejection: with `torque_jump` set, the master saves both FMUs' states (fmi2GetFMUstate)
before each step; if |T(t + h) - T(t)| exceeds `torque_jump` N m it restores both
(fmi2SetFMUstate) and takes the step as two half steps, each checked again, down to
`min_step`. Rejections are counted; every accepted step (t, h) is recorded, so a run can
be replayed with `schedule=` (no rejection test, the same steps taken directly).

Initialization: the drill string starts in its stationary drilling state at
`initial_speed` (default: the setpoint) and `hookload`; the controller's torque reference
starts at the drill's initial surface torque. A setpoint different from the initial speed
is a speed change at t = 0 (how stick-slip is triggered in the examples).

Run as a script:  python examples/cosim/master.py --drill target/DrillString.fmu
    --controller target/TopDriveController.fmu --stop 60 --rpm 55
(build the controller first: pythonfmu build -f examples/cosim/topdrive_controller.py
--handle-state -d target/). Prints a summary and, with --csv FILE, writes the series.
"""

import argparse
import math
import shutil
import sys
import tempfile
from dataclasses import dataclass, field

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

RPM = math.pi / 30.0
DRILL_OUTPUTS = ["bit.speed", "bit.wob", "bit.rop", "bit.depth", "bit.tob", "surface.torque"]


class Fmu:
    """One FMU, extracted, with value references by name."""

    def __init__(self, path, name):
        self.md = read_model_description(path)
        self.dir = extract(path, unzipdir=tempfile.mkdtemp(prefix=f"cosim_{name}_"))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.slave.instantiate()
        self.slave.setupExperiment(startTime=0.0)

    def set(self, values):
        for name, value in values.items():
            ty = self.types[name]
            vr = [self.vr[name]]
            if ty == "Real":
                self.slave.setReal(vr, [float(value)])
            elif ty == "Boolean":
                self.slave.setBoolean(vr, [bool(value)])
            elif ty == "Integer":
                self.slave.setInteger(vr, [int(value)])
            else:
                self.slave.setString(vr, [str(value)])

    def real(self, name):
        return self.slave.getReal([self.vr[name]])[0]

    def reals(self, names):
        return self.slave.getReal([self.vr[n] for n in names])

    def close(self):
        try:
            self.slave.terminate()
        finally:
            self.slave.freeInstance()
            shutil.rmtree(self.dir, ignore_errors=True)


@dataclass
class Result:
    """Series at every accepted communication point (t = 0 included)."""

    time: np.ndarray
    drill: dict  # output name -> array
    speed: np.ndarray  # topdrive.speed applied from each point on
    rejections: int
    steps: list = field(default_factory=list)  # accepted (t, h)

    def severity(self, t0, t1=math.inf):
        """(max - min bit speed) / (2 mean top-drive speed) over t0 <= t <= t1."""
        m = (self.time >= t0) & (self.time <= t1)
        w = self.drill["bit.speed"][m]
        return (w.max() - w.min()) / (2.0 * self.speed[m].mean())


def run(
    drill_fmu,
    controller_fmu,
    stop_time,
    step=0.01,
    setpoint=80.0 * RPM,
    kp=None,
    ki=None,
    tau=None,
    initial_speed=None,
    hookload=420e3,
    drill_parameters=None,
    torque_jump=None,
    min_step=None,
    schedule=None,
    outputs=DRILL_OUTPUTS,
):
    """Runs the coupled system to `stop_time`; returns a Result. `kp`, `ki`, `tau` None:
    the controller FMU's defaults. `schedule`: a list of (t, h) steps to take instead of
    the fixed grid k * step (no rejection test then)."""
    outputs = list(dict.fromkeys(list(outputs) + ["bit.speed", "surface.torque"]))
    min_step = step / 8 if min_step is None else min_step
    drill = Fmu(drill_fmu, "drill")
    ctrl = Fmu(controller_fmu, "topdrive")
    try:
        drill.set(drill_parameters or {})
        drill.slave.enterInitializationMode()
        drill.set({"hookload": hookload, "topdrive.speed": setpoint if initial_speed is None else initial_speed})
        drill.slave.exitInitializationMode()

        gains = {"kp": kp, "ki": ki, "tau": tau}
        ctrl.set({"setpoint": setpoint, **{k: v for k, v in gains.items() if v is not None}})
        ctrl.slave.enterInitializationMode()
        ctrl.set({"surface.torque": drill.real("surface.torque")})
        ctrl.slave.exitInitializationMode()

        vr_t_c = [ctrl.vr["surface.torque"]]
        vr_w_c = [ctrl.vr["topdrive.speed"]]
        vr_w_d = [drill.vr["topdrive.speed"]]
        vr_out = [drill.vr[n] for n in outputs]
        i_torque = outputs.index("surface.torque")

        times, rows, speeds, accepted = [], [], [], []
        rejections = 0

        def exchange():
            """Torque to the controller, its speed to the drill; returns the speed."""
            torque = drill.slave.getReal(vr_out)
            ctrl.slave.setReal(vr_t_c, [torque[i_torque]])
            w = ctrl.slave.getReal(vr_w_c)[0]
            drill.slave.setReal(vr_w_d, [w])
            return torque, w

        def record(t, y, w):
            times.append(t)
            rows.append(y)
            speeds.append(w)

        def do_step(t, h):
            drill.slave.doStep(t, h)
            ctrl.slave.doStep(t, h)

        def advance(t, t_end, y, w):
            """Steps from t to t_end (y, w: outputs and speed at t, already exchanged),
            halving on a torque jump; returns the outputs and speed at t_end."""
            nonlocal rejections
            h = t_end - t
            if torque_jump is not None and h > min_step:
                sd = drill.slave.getFMUstate()
                sc = ctrl.slave.getFMUstate()
                try:
                    do_step(t, h)
                    y1 = drill.slave.getReal(vr_out)
                    if abs(y1[i_torque] - y[i_torque]) > torque_jump:
                        rejections += 1
                        drill.slave.setFMUstate(sd)
                        ctrl.slave.setFMUstate(sc)
                        mid = t + 0.5 * h
                        y, w = advance(t, mid, y, w)
                        return advance(mid, t_end, y, w)
                finally:
                    drill.slave.freeFMUstate(sd)
                    ctrl.slave.freeFMUstate(sc)
            else:
                do_step(t, h)
            accepted.append((t, h))
            y, w = exchange()
            record(t_end, y, w)
            return y, w

        y, w = exchange()
        record(0.0, y, w)
        if schedule is not None:
            for t, h in schedule:
                do_step(t, h)
                accepted.append((t, h))
                y, w = exchange()
                record(t + h, y, w)
        else:
            n = round(stop_time / step)
            for k in range(n):
                y, w = advance(k * step, (k + 1) * step, y, w)
        rows = np.array(rows)
        return Result(
            time=np.array(times),
            drill={name: rows[:, i] for i, name in enumerate(outputs)},
            speed=np.array(speeds),
            rejections=rejections,
            steps=accepted,
        )
    finally:
        ctrl.close()
        drill.close()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--drill", default="target/DrillString.fmu")
    ap.add_argument("--controller", default="target/TopDriveController.fmu")
    ap.add_argument("--stop", type=float, default=60.0, help="stop time, s")
    ap.add_argument("--step", type=float, default=0.01, help="communication step, s")
    ap.add_argument("--rpm", type=float, default=55.0, help="speed setpoint, rpm")
    ap.add_argument("--initial-rpm", type=float, default=80.0, help="speed of the initial stationary state, rpm")
    ap.add_argument("--kp", type=float, default=None)
    ap.add_argument("--ki", type=float, default=None)
    ap.add_argument("--tau", type=float, default=None)
    ap.add_argument("--torque-jump", type=float, default=50.0, help="reject a step whose torque change exceeds this, N m (<= 0: never)")
    ap.add_argument("--dr", action="store_true", help="downhole-regulator model (default: BM)")
    ap.add_argument("--csv", default=None, help="write time, topdrive speed and the drill outputs here")
    a = ap.parse_args(argv)
    common = dict(
        stop_time=a.stop,
        step=a.step,
        setpoint=a.rpm * RPM,
        initial_speed=a.initial_rpm * RPM,
        drill_parameters={"regulator.enabled": a.dr},
        torque_jump=a.torque_jump if a.torque_jump > 0 else None,
    )
    settled = a.stop / 2
    stiff = run(a.drill, a.controller, kp=0.0, ki=0.0, **common)
    soft = run(a.drill, a.controller, kp=a.kp, ki=a.ki, tau=a.tau, **common)
    for label, r in (("stiff drive (kp = ki = 0)", stiff), ("speed controller", soft)):
        m = r.time >= settled
        print(
            f"{label:28s} severity {r.severity(settled):.3f}  bit speed {r.drill['bit.speed'][m].min() / RPM:6.1f}"
            f"..{r.drill['bit.speed'][m].max() / RPM:6.1f} rpm  top drive {r.speed[m].min() / RPM:6.1f}"
            f"..{r.speed[m].max() / RPM:6.1f} rpm  surface torque {r.drill['surface.torque'][m].min() / 1e3:5.2f}"
            f"..{r.drill['surface.torque'][m].max() / 1e3:5.2f} kN m  steps {len(r.steps)}  rejected {r.rejections}"
        )
    print(f"(severity = (max - min bit speed) / (2 mean top-drive speed) over t >= {settled:g} s)")
    if a.csv:
        names = list(soft.drill)
        data = np.column_stack([soft.time, soft.speed] + [soft.drill[n] for n in names])
        np.savetxt(a.csv, data, delimiter=",", header=",".join(["time", "topdrive.speed"] + names), comments="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
