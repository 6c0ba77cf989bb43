//! The analytic stationary drilling state for constant inputs (`MODEL.md` 6): the first
//! test oracle and the initial state of every run. Covers the deviated well too, where
//! both stabilizers slip at the constant `(V, r_s Omega)` and their friction opposes it.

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
    /// Cutting torque `T_c`, N m.
    pub tob_cutting: f64,
    /// Friction torque `T_f`, N m.
    pub tob_friction: f64,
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
    /// Total weight on bit `W = W_c + W_f`, N.
    pub fn wob(&self) -> f64 {
        self.wob_cutting + self.wob_contact
    }
    /// Total torque on bit `T = T_c + T_f`, N m.
    pub fn tob(&self) -> f64 {
        self.tob_cutting + self.tob_friction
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
    // Axial balance: cut_axial * 2 pi V / (n Omega) + contact + D_a V + f_total V / |(V, r_s Omega)| = applied.
    let friction_share = |v: f64| {
        let norm = v.hypot(r_s * speed);
        if norm > 0.0 {
            v / norm
        } else {
            0.0
        }
    };
    let residual = |v: f64| {
        cut_axial * 2.0 * std::f64::consts::PI * v / (n * speed)
            + contact
            + s.d_a * v
            + f_total * friction_share(v)
            - applied
    };
    let rop = if speed > 0.0 && residual(0.0) < 0.0 {
        if f_total == 0.0 {
            (applied - contact) / (2.0 * std::f64::consts::PI * cut_axial / (n * speed) + s.d_a)
        } else {
            // The residual increases with V: bisect to the last bit.
            let mut lo = 0.0;
            let mut hi = (applied - contact)
                / (2.0 * std::f64::consts::PI * cut_axial / (n * speed) + s.d_a);
            while residual(hi) < 0.0 {
                hi *= 2.0;
            }
            for _ in 0..200 {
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
    } else {
        0.0
    };
    let depth_of_cut = if speed > 0.0 {
        2.0 * std::f64::consts::PI * rop / (n * speed)
    } else {
        0.0
    };
    let wob_cutting = cut_axial * depth_of_cut;
    let tob_cutting = if speed > 0.0 {
        cut_torque * depth_of_cut
    } else {
        0.0
    };
    let wob_contact = if rop > 0.0 {
        contact
    } else {
        applied.clamp(0.0, contact)
    };
    let tob_friction = if speed > 0.0 {
        unit.beta * wob_contact
    } else if speed < 0.0 {
        -unit.beta * wob_contact
    } else {
        0.0
    };
    let tob = tob_cutting + tob_friction;
    // Stabilizer friction opposes the slip (V, r_s Omega).
    let slip = rop.hypot(r_s * speed);
    let dir = if slip > 0.0 {
        (rop / slip, r_s * speed / slip)
    } else {
        (0.0, 0.0)
    };
    let stabilizer_upper = (-f_upper * dir.0, -f_upper * dir.1);
    let stabilizer_lower = (-f_lower * dir.0, -f_lower * dir.1);
    let pipe_torque =
        tob + (s.d_ta + s.d_tb) * speed - r_s * (stabilizer_upper.1 + stabilizer_lower.1);
    let contraction = if model.locked {
        0.0
    } else {
        let reg = &params.regulator;
        let force = wob_cutting + wob_contact - model.weight_lower - stabilizer_lower.0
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
        tob_cutting,
        tob_friction,
        pipe_torque,
        contraction,
        stabilizer_upper,
        stabilizer_lower,
    }
}
