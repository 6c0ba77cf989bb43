//! # drillsim
//!
//! The FMI 2.0 and FMI 3.0 Co-Simulation C APIs of the drill-string model ([`fmi`], and
//! `fmi::fmi3`): thin adapters over the version-neutral slave of `drillsim-core`'s
//! `cosim`, built as the FMU's binary and the C library `libdrillsim.so`
//! (`include/drillsim.h`). The only crate with unsafe code, each use where a C pointer is
//! read, and a panic boundary at every export.
//!
//! The core is re-exported whole, so `drillsim::sim::Simulation` and the rest read as one
//! library for Rust users and the tests; its dependencies are the core's alone.

#![warn(missing_docs)]
#![deny(unsafe_code)]

pub use drillsim_core::*;

pub mod fmi;
