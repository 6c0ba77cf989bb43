//! What the FMI fuzz targets share: an instance through the C API without a logger, the
//! fuzzer's bytes read as numbers, and an output read by its FMI name.
#![allow(dead_code)] // each target uses a part of it

use drillsim::fmi::types::*;
use drillsim::fmi::*;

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

/// A fresh instance (no logger), or a panic.
pub fn instantiate() -> fmi2Component {
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = std::ffi::CString::new(xml::guid()).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            c"fuzz".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            fmi2False,
            fmi2False,
        )
    };
    assert!(!c.is_null());
    c
}

/// An instance set up at `start` and initialized, or None if either call was refused.
pub fn initialized(start: f64) -> Option<fmi2Component> {
    let c = instantiate();
    unsafe {
        let ok = fmi2SetupExperiment(c, fmi2False, 0.0, start, fmi2False, 0.0) == fmi2OK
            && fmi2EnterInitializationMode(c) == fmi2OK
            && fmi2ExitInitializationMode(c) == fmi2OK;
        if ok {
            Some(c)
        } else {
            fmi2FreeInstance(c);
            None
        }
    }
}

/// The Real output `name`.
pub fn real(c: fmi2Component, name: &str) -> f64 {
    let vr = drillsim::variables::by_name(name).expect("a variable").vr;
    let mut x = f64::NAN;
    assert_eq!(unsafe { fmi2GetReal(c, &vr, 1, &mut x) }, fmi2OK);
    x
}
