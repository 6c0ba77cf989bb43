//! The top drive (`docs/model.md` 15): an ideal speed source (`topdrive.mode = speed`, the
//! papers' model), or a motor of inertia `J` on the pipe's top, driven by the built-in PI
//! speed controller (`controller`) or by an outside torque (`torque`), within its torque
//! limit.
//!
//! The motor is one more smooth body of the midpoint step: its angle to the midpoint with
//! its speed, the pipe's torque on it there, and its new speed from
//! `J (w' - w) = h (T_m - T_pipe)`. The controller is implicit in the new speed (backward
//! Euler on its proportional and integral parts), so no gain makes the motor's own loop
//! unstable (its coupling to the pipe is explicit, like the chain's: [`TopDrive::new`]
//! refuses an inertia too small for the step), and the limit is exact: the torque is the one of the linear law unless that exceeds the
//! limit, and then the limit (the law is monotone in the torque, so that is its one
//! solution). While the motor is at its limit the integral holds (anti-windup by
//! conditional integration).

use super::params::{invalid, Params};
use super::pipe::PipeProperties;
use crate::error::Error;
use serde::{Deserialize, Serialize};

/// The fastest a top drive with inertia may turn, rad/s (about 9,500 rpm): ten times the
/// speed input's range, far past any drilling motion (a step past it is refused).
pub const MAX_TOPDRIVE_SPEED: f64 = 1e3;

/// How the top drive turns the pipe.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DriveMode {
    /// The built-in PI on `topdrive.speed`.
    Controller,
    /// The input `topdrive.torque`.
    Torque,
}

/// A top drive with inertia (modes `controller` and `torque`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TopDrive {
    /// Controller or outside torque.
    pub mode: DriveMode,
    /// Inertia `J`, kg m2.
    pub inertia: f64,
    /// Proportional gain, N m s/rad (after the tuning).
    pub kp: f64,
    /// Integral gain, N m/rad (after the tuning).
    pub ki: f64,
    /// Torque limit, N m.
    pub torque_max: f64,
}

/// The motor's state: what an FMU state holds of it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct DriveState {
    /// Speed `w`, rad/s.
    pub speed: f64,
    /// The controller's integral of the speed error, rad.
    pub integral: f64,
    /// The motor torque of the last step, N m.
    pub torque: f64,
}

/// The soft (impedance-matched) gains: `kp` the pipe's torsional characteristic impedance
/// `sqrt(C_p I_p) = J_p G / c_t` (a drive of that admittance absorbs the torsional wave
/// that reaches it instead of reflecting it), and `ki = J w_s^2`, which cancels the
/// motor's inertia at the string's torsional frequency `w_s = sqrt(C_p / (I_a + I_b))`
/// (the drive's impedance `kp + i (w J - ki / w)` is then real there).
pub fn soft_gains(params: &Params, inertia: f64) -> (f64, f64) {
    let pipe = PipeProperties::new(params);
    let impedance = (pipe.torsional_stiffness * pipe.inertia).sqrt();
    let s = &params.string;
    let omega = (s.c_p / (s.i_a + s.i_b)).sqrt();
    (impedance, inertia * omega * omega)
}

impl TopDrive {
    /// The top drive of `params`, `None` for the ideal speed source.
    pub fn new(params: &Params) -> Result<Option<TopDrive>, Error> {
        let t = &params.topdrive;
        let mode = match t.mode {
            0 => return Ok(None),
            1 => DriveMode::Controller,
            2 => DriveMode::Torque,
            m => {
                return Err(invalid(
                    "topdrive.mode",
                    m as f64,
                    "must be 0 (speed), 1 (controller) or 2 (torque)",
                ))
            }
        };
        let (kp, ki) = match t.tuning {
            0 => (t.kp, t.ki),
            1 => soft_gains(params, t.inertia),
            k => {
                return Err(invalid(
                    "topdrive.tuning",
                    k as f64,
                    "must be 0 (manual) or 1 (soft)",
                ))
            }
        };
        // The motor meets the pipe's torque explicitly (as the chain's nodes meet each
        // other): its mode on the top element's spring `k`, `w = sqrt(k / J)`, needs
        // `w h < 2`; the bound asks for `w h <= 1`.
        let k = params.string.c_p * params.string.elements.max(1) as f64;
        let h = params.solver.step;
        let least = k * h * h;
        if !(t.inertia >= least) {
            return Err(invalid(
                "topdrive.inertia",
                t.inertia,
                &format!(
                    "with solver.step = {} s and the top pipe element's torsional stiffness \
                     {} N m/rad the motor's coupling to the pipe is unstable: needs at least \
                     {} kg m2 (or a shorter step)",
                    crate::numbers::G(h),
                    crate::numbers::G(k),
                    crate::numbers::G(least)
                ),
            ));
        }
        if mode == DriveMode::Controller && !(ki > 0.0) {
            return Err(invalid(
                "topdrive.ki",
                ki,
                "must be positive in controller mode: without the integral the drive holds \
                 a speed error and the run cannot start on the stationary state",
            ));
        }
        Ok(Some(TopDrive {
            mode,
            inertia: t.inertia,
            kp,
            ki,
            torque_max: t.torque_max,
        }))
    }

    /// The motor's kinetic energy at `speed`, J.
    #[inline]
    pub fn kinetic_energy(&self, speed: f64) -> f64 {
        0.5 * self.inertia * speed * speed
    }

    /// The motor on the stationary state: turning at `speed` against the pipe's torque
    /// `load` with no speed error, its integral holding `load / ki`. Refused when the
    /// load is past the motor's limit.
    pub fn start(&self, speed: f64, load: f64) -> Result<DriveState, Error> {
        if !(load.abs() <= self.torque_max) {
            return Err(invalid(
                "topdrive.torque_max",
                self.torque_max,
                &format!(
                    "below the pipe's torque on the stationary state, {} N m: the motor \
                     cannot turn the string at the initial speed",
                    crate::numbers::G(load)
                ),
            ));
        }
        let integral = match self.mode {
            DriveMode::Controller => load / self.ki,
            DriveMode::Torque => 0.0,
        };
        if !integral.is_finite() {
            return Err(invalid(
                "topdrive.ki",
                self.ki,
                "too small: the integral that holds the stationary torque overflows",
            ));
        }
        Ok(DriveState {
            speed,
            integral,
            torque: load,
        })
    }

    /// One step of length `h` from `s`: the motor torque over it and the state at its
    /// end, with the pipe's torque `load` on the motor at the midpoint, the set point
    /// `set_point` (controller) or the commanded torque `command` (torque mode).
    #[inline]
    pub fn step(
        &self,
        s: &DriveState,
        set_point: f64,
        command: f64,
        load: f64,
        h: f64,
    ) -> DriveState {
        let (j, limit) = (self.inertia, self.torque_max);
        let speed_with = |torque: f64| s.speed + h / j * (torque - load);
        match self.mode {
            DriveMode::Torque => {
                let torque = command.clamp(-limit, limit);
                DriveState {
                    speed: speed_with(torque),
                    integral: s.integral,
                    torque,
                }
            }
            DriveMode::Controller => {
                // T = kp e' + ki (I + h e'), e' = set_point - w', w' = w + h/J (T - load):
                // linear in T with the gain k = kp + h ki.
                let k = self.kp + h * self.ki;
                let free = k * (set_point - s.speed + h / j * load) + self.ki * s.integral;
                let linear = free / (1.0 + k * h / j);
                if linear.abs() <= limit {
                    let speed = speed_with(linear);
                    DriveState {
                        speed,
                        integral: s.integral + h * (set_point - speed),
                        torque: linear,
                    }
                } else {
                    let torque = linear.clamp(-limit, limit);
                    DriveState {
                        speed: speed_with(torque),
                        integral: s.integral,
                        torque,
                    }
                }
            }
        }
    }
}
