//! Numerics that know nothing of drilling: the admissible sets and their projections, and
//! the projected Gauss-Seidel solve (with its exact active-set polish) used by the
//! Moreau-Jean time step in [`crate::sim`].

mod dense;
mod polish;
pub mod prox;
pub mod sets;

pub use prox::{ProxSolver, SolveReport};
pub use sets::{project_disc, project_interval, RowSet};
