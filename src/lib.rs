//! # drillsim
//!
//! Lumped axial-torsional drill-string dynamics: the benchmark model (BM) and the
//! downhole-regulator model (DR) of *Performance Analysis of a Downhole Regulator on
//! Rate-Of-Penetration and Drilling Efficiency: An Autonomous Load Management at Bit*, in
//! the layered rock of *Non-smooth dynamics modeling of drill-string systems in
//! heterogeneous formations*, with Detournay's bit-rock laws as exact set-valued contact
//! and friction, the regenerative cutting delay through the bottom-hole surface, and the
//! papers' performance measures.
//!
//! The model, its equations and every modelling choice are in `docs/model.md`; every
//! variable (name, unit, default, range, description) is in `docs/variables.md`.
//!
//! The faces, each using [`sim::Simulation`]:
//! - the FMI 2.0 and 3.0 Co-Simulation C APIs in [`fmi`] (and `fmi::fmi3`), thin adapters
//!   over the version-neutral slave in [`cosim`] (the cdylib, packaged as `DrillString.fmu`
//!   and `DrillString3.fmu`);
//! - the command line (`src/main.rs`, [`cli`]), with the studies in [`study`] and the
//!   linear stability maps in [`stability`];
//! - the Python package in `python/` (native bindings over the same run driver).
//!
//! Arrows point down the layers of `ARCHITECTURE.md` (faces use [`sim`], which uses
//! [`model`] and [`solver`]; the model uses only [`error`], [`json`] and [`numbers`]),
//! without circles; `tests/architecture.rs` checks every module's uses against it.

#![warn(missing_docs)]
// Only the FMI adapters (`fmi`, `fmi3`) may use unsafe code; each allows it where needed.
#![deny(unsafe_code)]

pub mod bounds;
pub mod cli;
pub mod cosim;
pub mod driver;
pub mod energy;
pub mod error;
pub mod fmi;
pub mod inputs;
pub mod interrupt;
pub mod json;
pub mod limits;
pub mod measures;
pub mod model;
pub mod numbers;
pub mod outputs;
pub mod parallel;
pub mod scenario;
pub mod sim;
pub mod solver;
pub mod stability;
pub mod study;
pub mod suggest;
pub mod tables;
pub mod variables;

pub use error::Error;
pub use inputs::InputSignal;
pub use model::Params;
pub use sim::Simulation;
