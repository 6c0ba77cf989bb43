//! Numerics that know nothing of drilling: the admissible sets and their projections, and
//! the projected Gauss-Seidel solve (with its exact active-set polish) and the direct
//! active-set solve of small problems (with its first guess on a known layout of rows,
//! the common case), used by the Moreau-Jean time step in [`crate::sim`].

mod active_set;
mod dense;
mod direct;
mod first_guess;
mod polish;
pub mod prox;
pub mod sets;

pub use active_set::DIRECT_MAX_ROWS;
pub use first_guess::{Layout, Placed};
pub use prox::{ProxSolver, SolveReport};
pub use sets::{project_disc, project_interval, RowSet};
