//! What the FMI fuzz targets share: the fuzzer's bytes read as numbers, and (from the
//! tests' `tests/fmi_driver`) an instance through the C API without a logger, an output
//! read by its FMI name, a serialized state.
#![allow(dead_code, unused_imports)] // each target uses a part of it

use drillsim::fmi::types::*;

/// Reads the fuzzer's bytes as numbers; zeros once they run out.
pub struct Bytes<'a>(pub &'a [u8]);

impl Bytes<'_> {
    pub fn u64(&mut self) -> u64 {
        let n = self.0.len().min(8);
        let mut b = [0u8; 8];
        b[..n].copy_from_slice(&self.0[..n]);
        self.0 = &self.0[n..];
        u64::from_le_bytes(b)
    }
    pub fn u8(&mut self) -> u8 {
        let (first, rest) = self.0.split_first().map_or((0, &[][..]), |(f, r)| (*f, r));
        self.0 = rest;
        first
    }
    /// A number in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// The instance, initialization, output and state helpers the tests use.
#[path = "../../tests/fmi_driver/mod.rs"]
mod fmi_driver;
pub use fmi_driver::{real, serialized};

/// A fresh instance (no logger), or a panic.
pub fn instantiate() -> fmi2Component {
    fmi_driver::instantiate(c"fuzz", None)
}

/// An instance set up at `start` and initialized, or None if either call was refused.
pub fn initialized(start: f64) -> Option<fmi2Component> {
    fmi_driver::initialized(c"fuzz", start)
}
