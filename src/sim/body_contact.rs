//! The bit body's contact with the rock at the depth-of-cut limit (`docs/model.md` 11): when
//! it acts in a step, and the geometry of its row (the exact gap rate).

use crate::model::surface::Surface;

/// Solves per step at most, for the body contact's reach to cover the solved travel.
pub(super) const BODY_CONTACT_ATTEMPTS: u32 = 4;
/// Relative overshoot of the next midpoint past `d_max` that triggers another attempt.
pub(super) const BODY_CONTACT_SLACK: f64 = 1e-9;

/// The bit body's contact with the rock at the depth-of-cut limit for one step.
#[derive(Debug, Clone, Copy)]
pub(super) struct BodyContact {
    /// Slope `S'` of the rock ahead of the blade, m/rad: the least secant over the blade's
    /// reach in the step, so that the gap `d_max - d` has at least the rate
    /// `-(U_b' - S' Phi_b')` over the whole step.
    pub(super) slope: f64,
    /// `(d_max - d) / h` where the midpoint is still short of the limit (else 0), m/s: the
    /// gap the step may close.
    pub(super) closing_rate: f64,
}

/// Whether the bit body touches the rock in this step, and its contact's geometry.
///
/// The gap is `d_max - d` with its exact rate `-(U_b' - S'(psi_b) Phi_b')` (`docs/model.md` 11,
/// the exact gap rate, not the axial-velocity approximation). The regenerative surface has
/// ledges (where the bit rose while stuck), steeper than a step can resolve: a blade that
/// crosses one in a step sees its whole rise. The axial velocity alone lets `d` grow by the
/// ledge's height (centimetres in bit bounce) and a midpoint-only check lets one step carry
/// it across the limit. So `S'` is the least secant of the rock over the blade's reach in
/// the step (`reach`, rad), the contact acts when the midpoint is at the limit or the
/// predicted motion (`axial_rate`, m/s, over `reach`) would carry the next midpoint past
/// it (or `forced`, when a solve without it did), and its law is the velocity-level
/// `gap / h + gap rate >= 0`, `lambda >= 0`, complementary. The body stops the bit at
/// `d_max` and never pushes it back: it puts no work in (passive).
#[allow(clippy::too_many_arguments)]
pub(super) fn body_contact(
    surface: &Surface,
    doc_limit: f64,
    depth_of_cut: f64,
    phi: f64,
    axial_rate: f64,
    reach: f64,
    h: f64,
    forced: bool,
) -> Option<BodyContact> {
    if !doc_limit.is_finite() {
        return None;
    }
    let (slope, rise) = if reach > 0.0 {
        surface.reach_ahead(phi, reach)
    } else {
        (surface.slope_ahead(phi), 0.0)
    };
    let predicted = depth_of_cut + h * axial_rate + rise;
    (forced || depth_of_cut >= doc_limit || predicted >= doc_limit).then(|| BodyContact {
        slope,
        closing_rate: (doc_limit - depth_of_cut).max(0.0) / h,
    })
}
