//! # drillsim
//!
//! Lumped axial-torsional drill-string dynamics: the benchmark model (BM) and the
//! downhole-regulator model (DR) of the papers in `shared/papers/`, with Detournay's
//! bit-rock laws as exact set-valued contact and friction, the regenerative cutting delay
//! through the bottom-hole surface, and the papers' performance measures.
//!
//! The faces, each using [`sim::Simulation`]:
//! - the FMI 2.0 Co-Simulation C API in [`fmi`] (the cdylib, packaged as `DrillString.fmu`);
//! - the command line (`src/main.rs`, [`cli`]).
//!
//! Arrows point one way: faces use [`sim`], which uses [`model`] and [`solver`]; the model
//! uses nothing of ours.

#![warn(missing_docs)]
// Only the FMI adapters (`fmi`, `fmi3`) may use unsafe code; each allows it where needed.
#![deny(unsafe_code)]

pub mod cli;
pub mod cosim;
pub mod energy;
pub mod error;
pub mod fmi;
pub mod inputs;
pub mod measures;
pub mod model;
pub mod outputs;
pub mod scenario;
pub mod sim;
pub mod solver;
pub mod study;
pub mod variables;

pub use error::Error;
pub use inputs::InputSignal;
pub use model::Params;
pub use sim::Simulation;
