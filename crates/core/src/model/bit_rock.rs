//! Detournay's bit-rock interface laws (`docs/model.md` 3, paper 001 eqs. 6-10): the bounds
//! of the set-valued cutting force, wear-flat contact force and friction torque from the
//! depth of cut. The set-valued laws themselves are solved in the step's contact phase.
//!
//! The cutting force is Detournay's `(W_c, T_c)` while the cutters move into their face and
//! nothing while they leave it (`docs/model.md` 3): a set-valued row whose direction is the
//! force's, `(W_c / T_c, 1)` on `(U_b, Phi_b)`, [`BitRockLaw::cut_ratio`]. The cutters bite at
//! most `d_max = bit.doc_limit` per blade (`docs/model.md` 11): the cutting forces saturate
//! there, and at the limit the contact bound is lifted (the bit body carries whatever the
//! cutters cannot; the step makes the contact set `[0, +inf)`).

use super::formation::RockUnderBit;
use super::params::BitParams;

/// The bit-rock law at one instant: explicit cutting force and the bounds of the sets.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BitRockLaw {
    /// Depth of cut per blade `d`, m (negative when the blade is above the rock).
    pub depth_of_cut: f64,
    /// Axial cutting force while cutting `W_c = n a zeta min(d, d_max) sum(eps)`, N (zero
    /// unless `d > 0`): the cutting row's axial bound.
    pub wob_cutting: f64,
    /// Cutting torque while turning forward `Tbar_c = n a^2 min(d, d_max) sum(eps rho^2) / 2`,
    /// N m.
    pub tob_cutting_bound: f64,
    /// Wear-flat contact bound `Wbar_f = n a l sum(sigma)`, N (zero off bottom; the step
    /// lifts it to `+inf` when `doc_limited`).
    pub wob_contact_bound: f64,
    /// Friction torque per unit contact force `beta = Tbar_f / Wbar_f`, m.
    pub beta: f64,
    /// `W_c / Tbar_c`, 1/m: the cutting force's direction, its axial part per unit torque
    /// (`2 zeta / a` in homogeneous rock; a ratio of the layers' sums in layered rock).
    /// Independent of the depth of cut; 0 where the rock has no cutting resistance.
    pub cut_ratio: f64,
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
    RockLaw::new(&BitFactors::new(bit), rock).bounded(d)
}

/// Evaluates Detournay's unbounded laws (linear in `d > 0`, no depth-of-cut limit) for
/// depth of cut `d` in the rock `rock`: the stationary solution's coefficients.
///
/// `d == 0` counts as touching (on bottom, no cutting): a bit resting on the rock below
/// the cutting threshold is then a state of rest, as in `docs/model.md` 6's `V = 0` case.
#[inline]
pub fn bit_rock_law(bit: &BitParams, rock: &RockUnderBit, d: f64) -> BitRockLaw {
    RockLaw::new(&BitFactors::new(bit), rock).unbounded(d)
}

/// The bit's factors of the laws, formed once from the parameters: each is the leading
/// product of a law's expression, in the order that expression multiplies (left to right),
/// so a law formed from them is the same bits as the whole expression.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BitFactors {
    /// `n a zeta`, m: the axial cutting force per unit `epsilon d`.
    cutting_axial: f64,
    /// `n a^2 / 2`, m^2: the cutting torque per unit `epsilon d`.
    cutting_torque: f64,
    /// `n a l`, m^2: the wear-flat contact bound per unit `sigma`.
    contact: f64,
    /// `a xi / 2`, m: the friction torque per unit contact force and unit `mu`.
    friction: f64,
    /// The depth-of-cut limit `d_max`, m.
    doc_limit: f64,
}

impl BitFactors {
    /// The factors of the bit `bit`.
    pub fn new(bit: &BitParams) -> Self {
        BitFactors::with_wearflat(bit, bit.wearflat)
    }

    /// The factors of the bit `bit` with wear flats of length `l` (a worn bit's).
    pub fn with_wearflat(bit: &BitParams, l: f64) -> Self {
        let n = bit.blades as f64;
        let a = bit.radius;
        BitFactors {
            cutting_axial: n * a * bit.zeta,
            cutting_torque: 0.5 * n * a * a,
            contact: n * a * l,
            friction: 0.5 * a * bit.xi,
            doc_limit: bit.doc_limit,
        }
    }
}

/// The laws' coefficients in one rock under the bit: what stays of them for a given depth
/// of cut is a product and a comparison or two. Constant in homogeneous rock, so the
/// step forms them once there (the division of `beta` included).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RockLaw {
    /// `n a zeta sum(eps)`, N/m: the axial cutting force per unit depth of cut.
    wob_per_cut: f64,
    /// `n a^2 sum(eps rho^2) / 2`, N: the cutting torque per unit depth of cut.
    tob_per_cut: f64,
    /// `n a l sum(sigma)`, N: the wear-flat contact bound on bottom.
    contact_bound: f64,
    /// `beta = Tbar_f / Wbar_f`, m.
    beta: f64,
    /// `W_c / Tbar_c`, 1/m.
    cut_ratio: f64,
    /// The depth-of-cut limit `d_max`, m.
    doc_limit: f64,
}

impl RockLaw {
    /// The coefficients of the bit `bit` in the rock `rock`.
    #[inline]
    pub fn new(bit: &BitFactors, rock: &RockUnderBit) -> Self {
        let wob_per_cut = bit.cutting_axial * rock.epsilon_axial;
        let tob_per_cut = bit.cutting_torque * rock.epsilon_torque;
        RockLaw {
            wob_per_cut,
            tob_per_cut,
            cut_ratio: if tob_per_cut > 0.0 {
                wob_per_cut / tob_per_cut
            } else {
                0.0
            },
            contact_bound: bit.contact * rock.sigma_axial,
            beta: if rock.sigma_axial > 0.0 {
                bit.friction * rock.mu_sigma_torque / rock.sigma_axial
            } else {
                0.0
            },
            doc_limit: bit.doc_limit,
        }
    }

    /// The laws at depth of cut `d`, cutting at most `d_max` per blade (the law the time
    /// step uses).
    #[inline]
    pub fn bounded(&self, d: f64) -> BitRockLaw {
        // `d.min(d_max)` written as the select `minsd` makes: `d_max` is validated (not
        // NaN), and a NaN `d` gives `d_max` either way, so the same value without `min`'s
        // NaN fix-up.
        let capped = if d < self.doc_limit {
            d
        } else {
            self.doc_limit
        };
        let mut law = self.unbounded(capped);
        law.depth_of_cut = d;
        law.doc_limited = d >= self.doc_limit;
        law
    }

    /// The unbounded laws at depth of cut `d` (see [`bit_rock_law`]).
    #[inline]
    pub fn unbounded(&self, d: f64) -> BitRockLaw {
        let off_bottom = d < 0.0;
        // `d.max(0.0)` as a select: a NaN `d` gives 0 either way, and `d = -0` gives +0
        // (as `maxsd` with 0 as its source does for `max`).
        let cut = if d > 0.0 { d } else { 0.0 };
        BitRockLaw {
            depth_of_cut: d,
            wob_cutting: self.wob_per_cut * cut,
            tob_cutting_bound: self.tob_per_cut * cut,
            wob_contact_bound: if off_bottom { 0.0 } else { self.contact_bound },
            beta: self.beta,
            cut_ratio: self.cut_ratio,
            off_bottom,
            doc_limited: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::formation::Rock;
    use crate::model::Params;

    /// The laws with `min` and `max` as first written: the reference for the selects.
    fn with_min_max(law: &RockLaw, d: f64) -> [f64; 3] {
        let cut = d.min(law.doc_limit).max(0.0);
        [law.wob_per_cut * cut, law.tob_per_cut * cut, cut]
    }

    #[test]
    fn the_selects_cap_and_clip_as_min_and_max_do_bit_for_bit() {
        let p = Params::default();
        let rock = RockUnderBit::homogeneous(
            Rock {
                epsilon: 130e6,
                sigma: 60e6,
                mu: 0.6,
                abrasiveness: 1.0,
            },
            0,
        );
        let law = RockLaw::new(&BitFactors::new(&p.bit), &rock);
        let d_max = law.doc_limit;
        for d in [
            f64::NAN,
            -0.0,
            0.0,
            -1e-3,
            1e-300,
            0.5 * d_max,
            d_max,
            d_max * (1.0 + f64::EPSILON),
            2.0 * d_max,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            let got = law.bounded(d);
            let [wob, tob, cut] = with_min_max(&law, d);
            assert_eq!(got.wob_cutting.to_bits(), wob.to_bits(), "wob at {d}");
            assert_eq!(got.tob_cutting_bound.to_bits(), tob.to_bits(), "tob at {d}");
            let unbounded = law.unbounded(d);
            let clipped = if d.is_nan() { 0.0 } else { d.max(0.0) };
            assert_eq!(unbounded.wob_cutting, law.wob_per_cut * clipped, "at {d}");
            assert!(cut >= 0.0 && cut <= d_max);
        }
    }
}
