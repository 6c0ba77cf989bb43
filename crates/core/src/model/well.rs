//! The well trajectory (`docs/model.md` 4, paper 001 eqs. 4-5): how inclination takes weight off
//! the string's axis and presses the stabilizers on the wall. With a survey
//! (`docs/model.md` 17) the inclination here is the survey's at the bit.

use super::params::{Params, GRAVITY};
use super::survey::Survey;

/// The inclination `Theta` of section 4, rad: `well.inclination`, or with a survey the
/// survey's at the bit (`pipe.length + well.bha_length` along the hole). A survey that does
/// not parse counts as none here: the parameters' checks refuse it.
pub fn bit_inclination(params: &Params) -> f64 {
    match Survey::parse(&params.well.survey) {
        Ok(Some(survey)) => survey.inclination(bit_md(params)),
        _ => params.well.inclination,
    }
}

/// True when `well.survey` holds a survey (not empty; one that does not parse counts as
/// none here, the parameters' checks refuse it).
pub fn has_survey(params: &Params) -> bool {
    matches!(Survey::parse(&params.well.survey), Ok(Some(_)))
}

/// True when a survey bends the hole away from the vertical somewhere: the string's
/// weights then lie along the hole and the wall rubs along the pipe (`docs/model.md` 17).
pub fn deviated_survey(params: &Params) -> bool {
    matches!(Survey::parse(&params.well.survey), Ok(Some(s)) if !s.is_vertical())
}

/// The bit's measured depth, m: the pipe from the surface, then the assembly below it.
pub fn bit_md(params: &Params) -> f64 {
    params.pipe.length + params.well.bha_length
}

/// Axial buoyed weights `(W_a, W_b)` on the upper body and the bit body, N.
///
/// The inclined section `M_ds` loses `1 - cos(Theta)` of its axial weight; that share is
/// taken off the upper body, and off the bit body only for what exceeds `W_a`.
pub fn axial_weights(params: &Params) -> (f64, f64) {
    let bg = params.buoyancy() * GRAVITY;
    let upper = bg * params.string.m_a;
    let lower = bg * params.string.m_b;
    let loss = bg * params.well.m_ds * (1.0 - bit_inclination(params).cos());
    take_loss(upper, lower, loss)
}

/// Section 4's loss of axial weight `loss` taken off the upper weight `upper`, and off the
/// lower `lower` only for what exceeds it: `(upper, lower)` after, N.
pub fn take_loss(mut upper: f64, mut lower: f64, loss: f64) -> (f64, f64) {
    if loss <= upper {
        upper -= loss;
    } else {
        lower -= loss - upper;
        upper = 0.0;
    }
    (upper, lower)
}

/// Normal force on the stabilizers `F_N = B_f M_ds g sin(Theta)`, N.
pub fn normal_force(params: &Params) -> f64 {
    params.buoyancy() * GRAVITY * params.well.m_ds * bit_inclination(params).sin()
}

/// Friction bounds `(upper, lower) = (Delta mu_w F_N, (1 - Delta) mu_w F_N)`, N.
pub fn stabilizer_friction_bounds(params: &Params) -> (f64, f64) {
    let f = params.well.mu_w * normal_force(params);
    (params.well.delta * f, (1.0 - params.well.delta) * f)
}
