//! The analytic stationary drilling state for constant inputs (`docs/model.md` 6): the first
//! test oracle and the initial state of every run. Covers the deviated well too, where
//! both stabilizers slip at the constant `(V, r_s Omega)` and their friction opposes it, and
//! the depth-of-cut limit (`docs/model.md` 11): where the unbounded depth of cut would pass
//! `d_max`, the bit cuts `d_max`, drills at `V = n Omega d_max / 2 pi`, and its body rides on
//! the helical rock carrying the rest of the weight.

use super::bit_rock::bit_rock_law;
use super::formation::RockUnderBit;
use super::params::Params;
use super::string::StringModel;
use super::well::stabilizer_friction_bounds;

/// The stationary state: constant rate of penetration and bit speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stationary {
    /// Rate of penetration `V`, m/s.
    pub rop: f64,
    /// Bit angular velocity (the top-drive speed), rad/s.
    pub speed: f64,
    /// Depth of cut per blade `d = 2 pi V / (n Omega)`, m.
    pub depth_of_cut: f64,
    /// Axial cutting force `W_c`, N.
    pub wob_cutting: f64,
    /// Wear-flat contact force `W_f`, N.
    pub wob_contact: f64,
    /// The bit body's contact force at the depth-of-cut limit (0 short of it), N.
    pub wob_body: f64,
    /// Cutting torque `T_c`, N m.
    pub tob_cutting: f64,
    /// Friction torque of the wear flats `T_f`, N m.
    pub tob_friction: f64,
    /// The body's torque: its friction less the contact's normal torque on the helical rock
    /// (which descends ahead at `n d_max / 2 pi` m/rad), N m.
    pub tob_body: f64,
    /// Slope of the rock ahead of the blade, `n d / 2 pi` m/rad (the helix).
    pub rock_slope: f64,
    /// Torque in the pipe, what the top drive feels, N m.
    pub pipe_torque: f64,
    /// Regulator contraction `c` (0 for the benchmark model), m.
    pub contraction: f64,
    /// Upper stabilizer friction `(axial, tangential)`, N.
    pub stabilizer_upper: (f64, f64),
    /// Lower stabilizer friction `(axial, tangential)`, N.
    pub stabilizer_lower: (f64, f64),
}

impl Stationary {
    /// Total weight on bit `W = W_c + W_f + W_body`, N.
    pub fn wob(&self) -> f64 {
        self.wob_cutting + self.wob_contact + self.wob_body
    }
    /// Total torque on bit `T = T_c + T_f + T_body`, N m.
    pub fn tob(&self) -> f64 {
        self.tob_cutting + self.tob_friction + self.tob_body
    }
    /// Whether the state is at the depth-of-cut limit (the body carries weight).
    pub fn doc_limited(&self) -> bool {
        self.wob_body > 0.0
    }
}

/// The stationary state for hookload `hookload` (N) and top-drive speed `speed` (rad/s)
/// with the rock `rock` under the bit. Full contact while drilling; `V = 0` (resting on the
/// rock, no cutting) when the applied weight does not exceed the wear-flat bound.
pub fn stationary(
    params: &Params,
    model: &StringModel,
    rock: &RockUnderBit,
    hookload: f64,
    speed: f64,
) -> Stationary {
    let bit = &params.bit;
    let s = &params.string;
    let n = bit.blades as f64;
    let r_s = params.well.stabilizer_radius;
    let (f_upper, f_lower) = stabilizer_friction_bounds(params);
    let f_total = f_upper + f_lower;
    let applied = model.weight_upper + model.weight_lower - hookload;
    // Per-unit-depth laws: W_c = cut_axial * d, T_c = cut_torque * d.
    let unit = bit_rock_law(bit, rock, 1.0);
    let (cut_axial, cut_torque) = (unit.wob_cutting, unit.tob_cutting_bound);
    let contact = unit.wob_contact_bound;
    // Axial balance, written in the depth of cut d (V = k d, k = n Omega / 2 pi):
    //   cut_axial d + contact + D_a k d + f_total d / |(d, 2 pi r_s / n)| = applied.
    // In d every term stays finite for any speed: written in V, `2 pi / (n Omega)` overflows
    // for Omega below about 1e-300 rad/s, which once made the bracket collapse to 0 and its
    // doubling loop spin forever (issue 12, item 1).
    let (mut depth_of_cut, mut rop) = if speed > 0.0 && contact < applied {
        let k = n * speed / (2.0 * std::f64::consts::PI);
        let damping = s.d_a * k;
        let d = if f_total == 0.0 {
            (applied - contact) / (cut_axial + damping)
        } else {
            solve_depth_of_cut(
                cut_axial + damping,
                f_total,
                2.0 * std::f64::consts::PI * r_s / n,
                applied - contact,
            )
        };
        // V underflows to 0 (or a subnormal) for such a crawl: that is the answer in f64.
        // A speed so large that `k` overflows makes V non-finite, which the caller refuses.
        (d, k * d)
    } else {
        (0.0, 0.0)
    };
    // Past the limit the cutters cut d_max, at the rate of penetration that goes with it.
    let limited = depth_of_cut > bit.doc_limit;
    if limited {
        depth_of_cut = bit.doc_limit;
        rop = n * speed / (2.0 * std::f64::consts::PI) * depth_of_cut;
    }
    let wob_cutting = cut_axial * depth_of_cut;
    let tob_cutting = if speed > 0.0 {
        cut_torque * depth_of_cut
    } else {
        0.0
    };
    let wob_contact = if depth_of_cut > 0.0 {
        contact
    } else {
        applied.clamp(0.0, contact)
    };
    // Stabilizer friction opposes the slip (V, r_s Omega), which points along
    // (d, 2 pi r_s / n) while turning forward: that form keeps its direction for a crawl
    // whose V and r_s Omega underflow.
    let (slip_axial, slip_tangential) = if speed > 0.0 {
        (depth_of_cut, 2.0 * std::f64::consts::PI * r_s / n)
    } else {
        (rop, r_s * speed)
    };
    let slip = slip_axial.hypot(slip_tangential);
    let dir = if slip > 0.0 {
        (slip_axial / slip, slip_tangential / slip)
    } else {
        (0.0, 0.0)
    };
    let stabilizer_upper = (-f_upper * dir.0, -f_upper * dir.1);
    let stabilizer_lower = (-f_lower * dir.0, -f_lower * dir.1);
    // At the limit the body carries what the axial balance leaves: the applied weight less
    // the cutting, the flats, the damper and the stabilizers' friction.
    let wob_body = if limited {
        let rest = applied - wob_cutting - wob_contact - s.d_a * rop
            + stabilizer_upper.0
            + stabilizer_lower.0;
        rest.max(0.0)
    } else {
        0.0
    };
    let friction = |load: f64| {
        if speed > 0.0 {
            unit.beta * load
        } else if speed < 0.0 {
            -unit.beta * load
        } else {
            0.0
        }
    };
    let tob_friction = friction(wob_contact);
    // At the limit the bit's contact (the flats with the body) rides on the helix, whose
    // normal `(-1, S')` turns the bit forward by `S'` times that contact force; below it the
    // flats' contact is axial.
    let rock_slope = n * depth_of_cut / (2.0 * std::f64::consts::PI);
    let normal_torque = if limited {
        rock_slope * (wob_contact + wob_body)
    } else {
        0.0
    };
    let tob_body = friction(wob_body) - normal_torque;
    let tob = tob_cutting + tob_friction + tob_body;
    let pipe_torque =
        tob + (s.d_ta + s.d_tb) * speed - r_s * (stabilizer_upper.1 + stabilizer_lower.1);
    let contraction = if model.locked {
        0.0
    } else {
        let reg = &params.regulator;
        let force = wob_cutting + wob_contact + wob_body - model.weight_lower - stabilizer_lower.0
            + model.kappa * (tob + s.d_tb * speed - r_s * stabilizer_lower.1);
        if reg.k > 0.0 {
            ((force - reg.f_pre) / reg.k).clamp(0.0, reg.stroke)
        } else if force > reg.f_pre {
            reg.stroke
        } else {
            0.0
        }
    };
    Stationary {
        rop,
        speed,
        depth_of_cut,
        wob_cutting,
        wob_contact,
        wob_body,
        tob_cutting,
        tob_friction,
        tob_body,
        rock_slope,
        pipe_torque,
        contraction,
        stabilizer_upper,
        stabilizer_lower,
    }
}

/// The root `d >= 0` of `linear d + friction d / |(d, scale)| = excess` (`linear > 0`,
/// `friction > 0`, `excess > 0`): the residual rises with `d`, is negative at 0 and
/// non-negative at `excess / linear`, so bisection on that bracket ends after at most a few
/// hundred halvings, whatever the inputs (no open-ended bracket search).
fn solve_depth_of_cut(linear: f64, friction: f64, scale: f64, excess: f64) -> f64 {
    let share = |d: f64| {
        let norm = d.hypot(scale);
        if norm > 0.0 {
            d / norm
        } else {
            0.0
        }
    };
    let residual = |d: f64| linear * d + friction * share(d) - excess;
    let (mut lo, mut hi) = (0.0_f64, (excess / linear).min(f64::MAX));
    if hi.is_nan() || hi <= 0.0 {
        return 0.0;
    }
    for _ in 0..2200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if residual(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}
