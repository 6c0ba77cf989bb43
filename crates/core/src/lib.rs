//! # drillsim-core
//!
//! Lumped and distributed axial-torsional drill-string dynamics: the benchmark model (BM)
//! and the downhole-regulator model (DR), with Detournay's bit-rock laws as exact set-valued
//! contact and friction, the regenerative cutting delay through the bottom-hole surface,
//! layered formations, deviated and surveyed wells, and the papers' performance measures.
//!
//! The model, its equations and every modelling choice are in `docs/model.md`; every
//! variable (name, unit, default, range, description) is in `docs/variables.md`.
//!
//! This crate is the core every face uses: the model ([`model`]) and its solver
//! ([`solver`]), the simulation ([`sim`]), the variable table ([`variables`]) and the
//! measures ([`measures`]), scenarios ([`scenario`]) and the run driver ([`driver`]), the
//! one gate of every face ([`limits`]), the version-neutral co-simulation slave
//! ([`cosim`]), and the linear stability analysis ([`stability`]). The faces are the
//! other crates of the workspace: the FMI 2.0 and 3.0 C APIs (`crates/fmu`, the library
//! `drillsim`, which re-exports this crate), the command line and the studies (the root
//! package, `drillsim_cli`), and the Python package (`python/`).
//!
//! Arrows point down the layers of `ARCHITECTURE.md` (faces use [`sim`], which uses
//! [`model`] and [`solver`]; the model uses only [`error`], [`json`] and [`numbers`]),
//! without circles; `tests/architecture.rs` checks every module's uses against it.

#![warn(missing_docs)]
// The core has no unsafe code: the FMI adapters, the only unsafe code, are the FMU
// crate's (`crates/fmu`).
#![forbid(unsafe_code)]

pub mod bounds;
pub mod cosim;
pub mod driver;
pub mod energy;
pub mod error;
pub mod inputs;
pub mod interrupt;
pub mod json;
pub mod limits;
pub mod measures;
pub mod model;
pub mod numbers;
pub mod outputs;
pub mod scenario;
pub mod sim;
pub mod solver;
pub mod stability;
pub mod suggest;
pub mod variables;

pub use error::Error;
pub use inputs::InputSignal;
pub use model::Params;
pub use sim::Simulation;
