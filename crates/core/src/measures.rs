//! The performance measures of `docs/model.md` 8 (paper 001 eqs. 19-24), accumulated step by
//! step over a time window: averages are integrals divided by the window's length.

use serde::{Deserialize, Serialize};

/// What one time step contributes to the measures.
#[derive(Debug, Clone, Copy, Default)]
pub struct StepRecord {
    /// Step length, s.
    pub dt: f64,
    /// Bit displacement over the step, m.
    pub drilled: f64,
    /// Cutting and friction parts of the weight and torque on bit during the step.
    pub wob_cutting: f64,
    /// Wear-flat contact force, N.
    pub wob_contact: f64,
    /// Cutting torque, N m.
    pub tob_cutting: f64,
    /// Friction torque, N m.
    pub tob_friction: f64,
    /// Work done on the rock at the bit during the step, J.
    pub bit_work: f64,
    /// Bit angular velocity at the end of the step, rad/s.
    pub bit_speed: f64,
    /// Top-drive speed at the step's midpoint, rad/s.
    pub topdrive_speed: f64,
    /// Applied weight `W_s - H_0` at the step's midpoint, N.
    pub applied_weight: f64,
    /// Torsionally stuck at the end of the step.
    pub stuck: bool,
    /// Off bottom during the step.
    pub off_bottom: bool,
    /// At the depth-of-cut limit during the step (at its midpoint).
    pub doc_limited: bool,
    /// The step reached the limit from short of it: an impact of the bit body.
    pub landing: bool,
    /// The body's impulse over the step `W_body dt`, N s.
    pub body_impulse: f64,
    /// Stuck while the pipe's torque exceeds the most the bit's laws can resist at rest: a
    /// jammed bit (`Simulation::jam_torque`).
    pub jammed: bool,
}

/// The times of a window's steps, summed step by step as [`Measures::add`] sums them:
/// the window's length and the times stuck, off bottom, at the limit and jammed.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Times {
    time: f64,
    stuck: f64,
    off_bottom: f64,
    doc_limited: f64,
    jammed: f64,
}

impl Times {
    /// Adds one step's times.
    #[inline(always)]
    pub fn add(&mut self, r: &StepRecord) {
        self.time += r.dt;
        if r.stuck {
            self.stuck += r.dt;
        }
        if r.off_bottom {
            self.off_bottom += r.dt;
        }
        if r.doc_limited {
            self.doc_limited += r.dt;
        }
        if r.jammed {
            self.jammed += r.dt;
        }
    }
}

/// Integrals over a window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Measures {
    time: f64,
    drilled: f64,
    wob_cutting: f64,
    wob_contact: f64,
    tob_cutting: f64,
    tob_friction: f64,
    bit_work: f64,
    topdrive_speed: f64,
    applied_weight: f64,
    stuck_time: f64,
    off_bottom_time: f64,
    doc_limited_time: f64,
    #[serde(default)]
    impacts: f64,
    #[serde(default)]
    body_impulse: f64,
    #[serde(default)]
    jammed_time: f64,
    /// Extremes of the bit speed; meaningful once `time > 0` (finite, so that the state
    /// serializes to any format).
    min_speed: f64,
    max_speed: f64,
}

impl Default for Measures {
    fn default() -> Self {
        Measures {
            time: 0.0,
            drilled: 0.0,
            wob_cutting: 0.0,
            wob_contact: 0.0,
            tob_cutting: 0.0,
            tob_friction: 0.0,
            bit_work: 0.0,
            topdrive_speed: 0.0,
            applied_weight: 0.0,
            stuck_time: 0.0,
            off_bottom_time: 0.0,
            doc_limited_time: 0.0,
            impacts: 0.0,
            body_impulse: 0.0,
            jammed_time: 0.0,
            min_speed: 0.0,
            max_speed: 0.0,
        }
    }
}

/// The measures of one window, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Summary {
    /// Window length, s.
    pub duration: f64,
    /// Depth drilled in the window, m.
    pub drilled_depth: f64,
    /// Average rate of penetration `<U_b'>`, m/s.
    pub avg_rop: f64,
    /// Drilling efficiency `<T_c> / (<T_c> + <T_f>)`, -.
    pub efficiency: f64,
    /// Cutting force ratio `<W_c> / (<W_c> + <W_f>)`, -.
    pub cutting_force_ratio: f64,
    /// Contact force ratio `<W_f> / (<W_c> + <W_f>)`, -.
    pub contact_force_ratio: f64,
    /// Mechanical specific energy, Pa (`None` when nothing was drilled).
    pub mse: Option<f64>,
    /// Fraction of the time the bit is torsionally stuck, -.
    pub stick_fraction: f64,
    /// Fraction of the time the bit is off bottom, -.
    pub off_bottom_fraction: f64,
    /// Fraction of the time the depth of cut is at the limit `bit.doc_limit`, -. In bounce
    /// it counts steps of short impacts and shrinks with the step: see `impact_rate`.
    pub doc_limited_fraction: f64,
    /// Landings of the bit body on the rock at the depth-of-cut limit per second, 1/s.
    pub impact_rate: f64,
    /// The body's mean impulse per landing (its contact force integrated over the time at
    /// the limit, over the landings), N s (0 without landings).
    pub mean_impact_impulse: f64,
    /// Fraction of the time the bit is jammed: stuck while the pipe's torque exceeds the
    /// most its laws can resist at rest, -.
    pub jammed_fraction: f64,
    /// Stick-slip severity `(max Phi_b' - min Phi_b') / (2 <Omega_0>)`, -.
    pub severity: f64,
    /// Mean applied weight `W_0 = W_s - H_0`, N.
    pub applied_weight: f64,
    /// Mean weight on bit `<W_c + W_f + W_body>`, N.
    pub mean_wob: f64,
    /// Mean torque on bit `<T_c + T_f + T_body>`, N m.
    pub mean_tob: f64,
    /// Mean top-drive speed, rad/s.
    pub mean_topdrive_speed: f64,
    /// Minimum and maximum bit speed, rad/s.
    pub min_bit_speed: f64,
    /// Maximum bit speed, rad/s.
    pub max_bit_speed: f64,
}

fn ratio(a: f64, b: f64) -> f64 {
    if a + b != 0.0 {
        a / (a + b)
    } else {
        0.0
    }
}

impl Measures {
    /// True when every integral (and extreme) is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        crate::outputs::all_finite(self.integrals())
    }

    /// Every integral and extreme, for finiteness checks.
    #[inline]
    pub fn integrals(&self) -> [f64; 17] {
        let [a, b, c, d, e, f, g, h, i, j, k, l, m, n, o] = self.sums();
        [
            a,
            b,
            c,
            d,
            e,
            f,
            g,
            h,
            i,
            j,
            k,
            l,
            m,
            n,
            o,
            self.min_speed,
            self.max_speed,
        ]
    }

    /// The integrals (without the extremes), in an order that pairs them as they lie in
    /// memory (for the step's finiteness probe).
    #[inline]
    pub fn sums(&self) -> [f64; 15] {
        [
            self.time,
            self.drilled,
            self.wob_cutting,
            self.wob_contact,
            self.tob_cutting,
            self.tob_friction,
            self.bit_work,
            self.topdrive_speed,
            self.stuck_time,
            self.off_bottom_time,
            self.applied_weight,
            self.doc_limited_time,
            self.impacts,
            self.body_impulse,
            self.jammed_time,
        ]
    }

    /// Adds one step.
    #[inline]
    pub fn add(&mut self, r: &StepRecord) {
        self.time += r.dt;
        self.drilled += r.drilled;
        self.wob_cutting += r.wob_cutting * r.dt;
        self.wob_contact += r.wob_contact * r.dt;
        self.tob_cutting += r.tob_cutting * r.dt;
        self.tob_friction += r.tob_friction * r.dt;
        self.bit_work += r.bit_work;
        self.topdrive_speed += r.topdrive_speed * r.dt;
        self.applied_weight += r.applied_weight * r.dt;
        if r.stuck {
            self.stuck_time += r.dt;
        }
        if r.off_bottom {
            self.off_bottom_time += r.dt;
        }
        if r.doc_limited {
            self.doc_limited_time += r.dt;
        }
        if r.landing {
            self.impacts += 1.0;
        }
        self.body_impulse += r.body_impulse;
        if r.jammed {
            self.jammed_time += r.dt;
        }
        if self.time == r.dt {
            (self.min_speed, self.max_speed) = (r.bit_speed, r.bit_speed);
        } else {
            // Written out in place of `f64::min` and `max`: the same result for the finite
            // extremes kept here (a NaN speed leaves them, as `min` and `max` do, and ties
            // keep the old one, as their x86 form does), without their NaN fix-ups.
            if r.bit_speed < self.min_speed {
                self.min_speed = r.bit_speed;
            }
            if r.bit_speed > self.max_speed {
                self.max_speed = r.bit_speed;
            }
        }
    }

    /// Adds another window's integrals (a later stretch of time).
    pub fn merge(&mut self, o: &Measures) {
        self.time += o.time;
        self.drilled += o.drilled;
        self.wob_cutting += o.wob_cutting;
        self.wob_contact += o.wob_contact;
        self.tob_cutting += o.tob_cutting;
        self.tob_friction += o.tob_friction;
        self.bit_work += o.bit_work;
        self.topdrive_speed += o.topdrive_speed;
        self.applied_weight += o.applied_weight;
        self.stuck_time += o.stuck_time;
        self.off_bottom_time += o.off_bottom_time;
        self.doc_limited_time += o.doc_limited_time;
        self.impacts += o.impacts;
        self.body_impulse += o.body_impulse;
        self.jammed_time += o.jammed_time;
        if o.time > 0.0 {
            if self.time == o.time {
                (self.min_speed, self.max_speed) = (o.min_speed, o.max_speed);
            } else {
                self.min_speed = self.min_speed.min(o.min_speed);
                self.max_speed = self.max_speed.max(o.max_speed);
            }
        }
    }

    /// The measures of the steps added since `base` was these measures' value: each integral
    /// less `base`'s, the times `times` and the bit speed's extremes `extremes` of those
    /// steps (summed step by step: a difference of two long sums of time would put a
    /// fraction of it past 1 by round-off). `base` all zero gives these measures, bit for
    /// bit.
    pub fn since(&self, base: &Measures, times: &Times, extremes: Option<(f64, f64)>) -> Measures {
        let (min_speed, max_speed) = extremes.unwrap_or((self.min_speed, self.max_speed));
        Measures {
            time: times.time,
            drilled: self.drilled - base.drilled,
            wob_cutting: self.wob_cutting - base.wob_cutting,
            wob_contact: self.wob_contact - base.wob_contact,
            tob_cutting: self.tob_cutting - base.tob_cutting,
            tob_friction: self.tob_friction - base.tob_friction,
            bit_work: self.bit_work - base.bit_work,
            topdrive_speed: self.topdrive_speed - base.topdrive_speed,
            applied_weight: self.applied_weight - base.applied_weight,
            stuck_time: times.stuck,
            off_bottom_time: times.off_bottom,
            doc_limited_time: times.doc_limited,
            impacts: self.impacts - base.impacts,
            body_impulse: self.body_impulse - base.body_impulse,
            jammed_time: times.jammed,
            min_speed,
            max_speed,
        }
    }

    /// Length of the window so far, s.
    pub fn duration(&self) -> f64 {
        self.time
    }

    /// Average rate of penetration so far, m/s (0 for an empty window).
    pub fn avg_rop(&self) -> f64 {
        if self.time > 0.0 {
            self.drilled / self.time
        } else {
            0.0
        }
    }

    /// Drilling efficiency so far (0 before any torque).
    pub fn efficiency(&self) -> f64 {
        ratio(self.tob_cutting, self.tob_friction)
    }

    /// Mechanical specific energy so far, Pa, given the bit radius; `None` before the bit
    /// has drilled forward.
    pub fn mse(&self, bit_radius: f64) -> Option<f64> {
        if self.drilled > 0.0 {
            Some(self.bit_work / (std::f64::consts::PI * bit_radius * bit_radius * self.drilled))
        } else {
            None
        }
    }

    /// All measures of the window.
    pub fn summary(&self, bit_radius: f64) -> Summary {
        let t = self.time;
        let avg = |x: f64| if t > 0.0 { x / t } else { 0.0 };
        let mean_speed = avg(self.topdrive_speed);
        let (min_s, max_s) = (self.min_speed, self.max_speed);
        Summary {
            duration: t,
            drilled_depth: self.drilled,
            avg_rop: self.avg_rop(),
            efficiency: self.efficiency(),
            cutting_force_ratio: ratio(self.wob_cutting, self.wob_contact),
            contact_force_ratio: ratio(self.wob_contact, self.wob_cutting),
            mse: self.mse(bit_radius),
            stick_fraction: avg(self.stuck_time),
            off_bottom_fraction: avg(self.off_bottom_time),
            doc_limited_fraction: avg(self.doc_limited_time),
            impact_rate: avg(self.impacts),
            mean_impact_impulse: if self.impacts > 0.0 {
                self.body_impulse / self.impacts
            } else {
                0.0
            },
            jammed_fraction: avg(self.jammed_time),
            severity: if mean_speed != 0.0 {
                (max_s - min_s) / (2.0 * mean_speed.abs())
            } else {
                0.0
            },
            applied_weight: avg(self.applied_weight),
            mean_wob: avg(self.wob_cutting + self.wob_contact),
            mean_tob: avg(self.tob_cutting + self.tob_friction),
            mean_topdrive_speed: mean_speed,
            min_bit_speed: min_s,
            max_bit_speed: max_s,
        }
    }
}

mod table;
mod window;
pub use table::{column, measure, Measure, BIT_RUN_MEASURES, MEASURES};
pub use window::WindowMeasures;
