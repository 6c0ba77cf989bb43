//! Numerics that know nothing of drilling: the proximal-point projections and the
//! projected Gauss-Seidel solve used by the Moreau-Jean time step in [`crate::sim`].

pub mod prox;

pub use prox::{project_disc, project_interval, ProxSolver, RowSet, SolveReport};
