//! # drillsim_cli
//!
//! The `drillsim` command line ([`cli`], `src/main.rs`) and the papers' studies ([`study`]),
//! over the FMU crate `drillsim` (the FMI adapters, and the core it re-exports): many runs on
//! all cores ([`parallel`]), their tables ([`tables`]) and the stability maps as files and
//! figures ([`stability_maps`]). The Python package (`python/`) uses it too.

#![warn(missing_docs)]
#![forbid(unsafe_code)]

// The core's modules and the FMI adapters, by the paths the command line's code names them.
use drillsim::fmi;
use drillsim_core::{
    driver, error, inputs, interrupt, json, limits, measures, model, numbers, outputs, scenario,
    sim, stability, suggest, variables,
};
pub use drillsim_core::{Error, InputSignal, Params, Simulation};

pub mod cli;
pub mod parallel;
pub mod stability_maps;
pub mod study;
pub mod tables;
