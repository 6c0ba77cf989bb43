"""A top-drive speed controller with surface-torque feedback, as an FMI 2.0 Co-Simulation
FMU built with pythonfmu (`pythonfmu build -f topdrive_controller.py --handle-state
-d target/`). The model identifier is the class name, TopDriveController.

Design (in the spirit of soft-torque systems). A top drive's speed loop is a PI
controller acting on the motor torque, J Omega' = T_motor - T_surface, T_motor =
P (Omega_set - Omega) + I int(Omega_set - Omega). With the rotor inertia J neglected, the
speed it holds answers a change of the pipe torque T by

    Omega = Omega_set - T s / (P s + I),

a high-pass filter: a slow torque change leaves the speed at the setpoint (the integral
action wins), a fast torque swing makes the drive give way like a damper of impedance P
(N m s/rad), which absorbs the torsional wave coming up the pipe instead of reflecting it
back down as a stiff drive does. This FMU implements that admittance directly, as a
controller on the torque deviation:

    T_ref' = (T - T_ref) / tau          torque reference: T low-pass filtered
    e      = T - T_ref                  torque deviation: T high-pass filtered
    Omega  = max(0, Omega_set - kp e - ki int e dt)

- kp (rad/s per N m) is the drive's admittance 1/P at the torsional frequencies:
  kp = 1/P, tau = P/I in the terms above.
- ki ((rad/s) per (N m s)) acts on the integral of the deviation. Because e is high-pass
  filtered, int e dt = tau (T_ref - T_ref(0)) stays bounded: ki gives a slow torque droop
  (the speed drops by ki tau per N m of sustained extra torque, as drives sharing a load
  do), not an unbounded wind-up. Its default is 0.
- With kp = ki = 0 the output is the setpoint exactly (the subtraction of two exact
  zeros), whatever the torque.
- The output has direct feedthrough from the input: set `surface.torque`, then read
  `topdrive.speed` at the same communication point.

Discretization: over a communication step of length h the torque input is held
(zero-order hold); the filter advances exactly, T_ref <- T + (T_ref - T) exp(-h/tau), and
the integral of e over the step is exactly tau (T_ref,new - T_ref,old). T_ref starts at the
torque input's value at fmi2ExitInitializationMode (set `surface.torque` in
initialization mode, as a master that initializes the coupled system does).

The FMU state (fmi2GetFMUstate / fmi2SetFMUstate) holds the parameters, the input and the
two filter states, so a master can reject a step and redo it.

Defaults: setpoint 80 rpm; kp = 2.5e-3 rad/s per N m (P = 400 N m s/rad, of the order of
the characteristic impedance sqrt(C_p I) ~ 300 N m s/rad of the default drill string, the
value that absorbs its first torsional mode best), tau = 5 s (well above the stick-slip
period of a few seconds), ki = 0.
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

RPM = math.pi / 30.0


class TopDriveController(Fmi2Slave):
    author = "drillsim"
    description = "Top-drive speed controller with high-pass filtered surface-torque feedback (soft-torque style)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.setpoint = 80.0 * RPM  # 8.37758041 rad/s
        self.kp = 2.5e-3
        self.ki = 0.0
        self.tau = 5.0
        self.torque = 0.0
        self.torque_ref = 0.0
        self.integral = 0.0

        def real(name, attr, causality, variability, description, **kw):
            self.register_variable(
                Real(
                    name,
                    causality=causality,
                    variability=variability,
                    description=description,
                    getter=lambda: getattr(self, attr),
                    setter=(lambda v: setattr(self, attr, float(v))),
                    **kw,
                )
            )

        P, I, O = Fmi2Causality.parameter, Fmi2Causality.input, Fmi2Causality.output
        real("setpoint", "setpoint", P, Fmi2Variability.tunable, "Top-drive speed setpoint, rad/s")
        real("kp", "kp", P, Fmi2Variability.fixed, "Gain on the torque deviation, rad/s per N m")
        real("ki", "ki", P, Fmi2Variability.fixed, "Gain on the integral of the torque deviation, rad/s per N m s")
        real("tau", "tau", P, Fmi2Variability.fixed, "Time constant of the torque reference (low-pass), s")
        real("surface.torque", "torque", I, Fmi2Variability.continuous, "Pipe torque at the top drive, N m")
        self.register_variable(
            Real(
                "topdrive.speed",
                causality=O,
                variability=Fmi2Variability.continuous,
                description="Top-drive speed command, rad/s",
                getter=self.speed,
            )
        )
        self.register_variable(
            Real(
                "torque.reference",
                causality=O,
                variability=Fmi2Variability.continuous,
                description="Low-pass filtered surface torque, N m",
                getter=lambda: self.torque_ref,
            )
        )

    def speed(self):
        e = self.torque - self.torque_ref
        return max(0.0, self.setpoint - self.kp * e - self.ki * self.integral)

    def exit_initialization_mode(self):
        if not self.tau > 0.0:
            raise ValueError(f"tau = {self.tau} s must be positive")
        self.torque_ref = self.torque
        self.integral = 0.0

    def do_step(self, current_time, step_size):
        old = self.torque_ref
        self.torque_ref = self.torque + (old - self.torque) * math.exp(-step_size / self.tau)
        self.integral += self.tau * (self.torque_ref - old)
        return True

    def _get_fmu_state(self):
        return {
            "setpoint": self.setpoint,
            "kp": self.kp,
            "ki": self.ki,
            "tau": self.tau,
            "torque": self.torque,
            "torque_ref": self.torque_ref,
            "integral": self.integral,
        }

    def _set_fmu_state(self, state):
        for k, v in state.items():
            setattr(self, k, v)
