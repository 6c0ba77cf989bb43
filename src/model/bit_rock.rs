//! Detournay's bit-rock interface laws (`docs/model.md` 3, paper 001 eqs. 6-10): the cutting
//! forces from the depth of cut, and the bounds of the set-valued wear-flat contact force
//! and bit torque. The set-valued laws themselves are solved in the prox step.
//!
//! The cutters bite at most `d_max = bit.doc_limit` per blade (`docs/model.md` 11): the cutting
//! forces saturate there, and at the limit the contact bound is lifted (the bit body
//! carries whatever the cutters cannot; the step makes the contact set `[0, +inf)`).

use super::formation::RockUnderBit;
use super::params::BitParams;

/// The bit-rock law at one instant: explicit cutting force and the bounds of the sets.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BitRockLaw {
    /// Depth of cut per blade `d`, m (negative when the blade is above the rock).
    pub depth_of_cut: f64,
    /// Axial cutting force `W_c = n a zeta min(d, d_max) sum(eps)`, N (zero unless `d > 0`).
    pub wob_cutting: f64,
    /// Cutting torque while turning forward `Tbar_c = n a^2 min(d, d_max) sum(eps rho^2) / 2`,
    /// N m.
    pub tob_cutting_bound: f64,
    /// Wear-flat contact bound `Wbar_f = n a l sum(sigma)`, N (zero off bottom; the step
    /// lifts it to `+inf` when `doc_limited`).
    pub wob_contact_bound: f64,
    /// Friction torque per unit contact force `beta = Tbar_f / Wbar_f`, m.
    pub beta: f64,
    /// True when the blade is above the rock (`d < 0`): no cutting and no contact.
    pub off_bottom: bool,
    /// True at the depth-of-cut limit (`d >= d_max`): the cutting forces are saturated and
    /// the contact force is unbounded above (the bit body rides on the rock).
    pub doc_limited: bool,
}

/// Evaluates the laws for depth of cut `d` in the rock `rock`, cutting at most
/// `bit.doc_limit` per blade (the law the time step uses).
#[inline]
pub fn bounded_bit_rock_law(bit: &BitParams, rock: &RockUnderBit, d: f64) -> BitRockLaw {
    let mut law = bit_rock_law(bit, rock, d.min(bit.doc_limit));
    law.depth_of_cut = d;
    law.doc_limited = d >= bit.doc_limit;
    law
}

/// Evaluates Detournay's unbounded laws (linear in `d > 0`, no depth-of-cut limit) for
/// depth of cut `d` in the rock `rock`: the stationary solution's coefficients.
///
/// `d == 0` counts as touching (on bottom, no cutting): a bit resting on the rock below
/// the cutting threshold is then a state of rest, as in `docs/model.md` 6's `V = 0` case.
#[inline]
pub fn bit_rock_law(bit: &BitParams, rock: &RockUnderBit, d: f64) -> BitRockLaw {
    let n = bit.blades as f64;
    let a = bit.radius;
    let off_bottom = d < 0.0;
    let cut = d.max(0.0);
    let wob_contact_bound = if off_bottom {
        0.0
    } else {
        n * a * bit.wearflat * rock.sigma_axial
    };
    let beta = if rock.sigma_axial > 0.0 {
        0.5 * a * bit.xi * rock.mu_sigma_torque / rock.sigma_axial
    } else {
        0.0
    };
    BitRockLaw {
        depth_of_cut: d,
        wob_cutting: n * a * bit.zeta * rock.epsilon_axial * cut,
        tob_cutting_bound: 0.5 * n * a * a * rock.epsilon_torque * cut,
        wob_contact_bound,
        beta,
        off_bottom,
        doc_limited: false,
    }
}
