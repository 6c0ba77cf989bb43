//! The bit body's contact with the rock at the depth-of-cut limit (`docs/model.md` 11): when
//! it acts in a step, and the geometry of its row.
//!
//! The body rides on the uncut rock ahead of the blade, seen through its leading ramp
//! ([`Surface::body_reach`]): the gap `d_max - (U_b - E(Phi_b))` never closes, with its
//! exact rate `-(U_b' - E' Phi_b')`. Over a step the row's slope is the least secant of `E`
//! over the blade's reach, so the gap is at least as large as the row predicts all along the
//! step. The ramp bounds that slope (`E' >= -ramp`), so the body resists turning with at most
//! `(ramp + beta)` times its force: a ledge in the rock is climbed, never a wall, and a blade
//! that backed off its face by round-off still rides on the uncut rock.

use crate::model::surface::Surface;

/// Solves per step at most, for the body contact's reach to cover the solved travel.
pub(super) const BODY_CONTACT_ATTEMPTS: u32 = 4;
/// Relative overshoot of the next midpoint past `d_max` that triggers another attempt.
pub(super) const BODY_CONTACT_SLACK: f64 = 1e-9;

/// The bit body's contact with the rock at the depth-of-cut limit for one step.
#[derive(Debug, Clone, Copy)]
pub(super) struct BodyContact {
    /// Slope `E'` of the rock the body rides on, m/rad: the least secant over the blade's
    /// reach in the step. The row's column is `(-1, slope)` on `(U_b, Phi_b)`.
    pub(super) slope: f64,
    /// `(d_max - depth) / h` where the body is still short of the rock (else 0), m/s: the
    /// gap the step may close.
    pub(super) closing_rate: f64,
}

/// Whether the bit body touches the rock in this step, and its contact's geometry: it acts
/// when the body is at the limit at the midpoint (`u_b`, `phi`), when the predicted motion
/// (`axial_rate`, m/s, and the blade's forward `reach`, rad) would carry the next midpoint
/// past it, or when `forced` (a solve without it did). Its law is the velocity-level
/// `gap / h + gap rate >= 0`, `lambda >= 0`, complementary: the body stops the bit at
/// `d_max` and never pushes it back.
#[allow(clippy::too_many_arguments)]
pub(super) fn body_contact(
    surface: &Surface,
    doc_limit: f64,
    ramp: f64,
    u_b: f64,
    phi: f64,
    axial_rate: f64,
    reach: f64,
    h: f64,
    forced: bool,
) -> Option<BodyContact> {
    if !doc_limit.is_finite() {
        return None;
    }
    let r = surface.body_reach(phi, reach.max(0.0), ramp);
    let depth = u_b - r.level;
    let predicted = depth + h * axial_rate + r.rise;
    (forced || depth >= doc_limit || predicted >= doc_limit).then(|| BodyContact {
        slope: r.slope,
        closing_rate: (doc_limit - depth).max(0.0) / h,
    })
}
