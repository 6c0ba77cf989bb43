//! Numerics that know nothing of drilling: the admissible sets and their projections, and
//! the projected Gauss-Seidel solve (with its exact active-set polish) and the direct
//! active-set solve of small problems, used by the Moreau-Jean time step in [`crate::sim`].

mod dense;
mod direct;
mod polish;
pub mod prox;
pub mod sets;

pub use direct::DIRECT_MAX_ROWS;
pub use prox::{ProxSolver, SolveReport};
pub use sets::{project_disc, project_interval, Load, RowSet};

/// The largest magnitude in `x` (0 for none): the scale the solves' tolerances are
/// relative to.
fn largest(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| larger(m, v.abs()))
}

/// `m.max(x)` for a running maximum `m` that is never NaN: the same value (a NaN `x` is
/// passed over either way, and the magnitudes compared carry no negative zero), without
/// `f64::max`'s handling of a NaN `m`, which took a third of the solve's maxima (measured).
#[inline(always)]
fn larger(m: f64, x: f64) -> f64 {
    if x > m {
        x
    } else {
        m
    }
}
