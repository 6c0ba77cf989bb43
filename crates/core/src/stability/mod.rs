//! Linear stability of the stationary drilling state (`docs/model.md` 13): the linearization
//! about the state of [`crate::model::stationary`], the rightmost characteristic roots of
//! the resulting delay equation, the name of the mode that goes unstable, and the verdict at
//! a point of a hookload x top-drive speed grid (the grid itself runs in the command line's
//! `stability_maps`).
//!
//! The pieces, one concept each:
//! - [`system`]: a linear delay system `M x'' + C x' + K x + E (x(t) - x(t - tau)) = 0`,
//!   in any number of generalized coordinates, with the bodies that name its modes;
//!   anything that can fill one (the lumped BM and DR here, an N-element string later)
//!   gets the spectrum and the verdict for free;
//! - [`linearize`]: that system for the lumped BM and DR from the parameters and inputs;
//! - [`spectrum`]: the rightmost roots, by a Chebyshev discretization of the infinitesimal
//!   generator (Breda, Maset and Vermiglio) and a dense eigenvalue solve, each root then
//!   polished by Newton's method on the characteristic matrix ([`system`], its solves in
//!   the matrix's band form, [`banded`]);
//! - [`mode`]: whether a root's mode is torsional or axial, from its kinetic energy;
//! - [`map`]: the verdict at one point of a hookload x top-drive speed grid, the grid's
//!   spec, and the speed where the verdict changes.

pub mod banded;
pub mod linearize;
pub mod map;
pub mod mode;
pub mod spectrum;
pub mod system;

pub use linearize::{linearize, Configuration, Linearization};
pub use map::{MapPoint, MapSpec};
pub use mode::Mode;
pub use spectrum::{rightmost_roots, Discretization, Root};
pub use system::{Body, LinearSystem};
