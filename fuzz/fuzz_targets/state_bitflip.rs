//! Issue 12, item 4: bit flips of a valid serialized FMU state. The state carries a
//! checksum, so every blob that differs from the original is refused by
//! fmi2DeSerializeFMUstate; the original itself is accepted and restores the outputs
//! bit for bit.
#![no_main]

#[path = "fmu.rs"]
mod fmu;

use drillsim::fmi::types::*;
use drillsim::fmi::*;
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

/// A valid state after 0.1 s, serialized once per process, and its bit depth.
fn valid() -> &'static (Vec<u8>, f64) {
    static STATE: OnceLock<(Vec<u8>, f64)> = OnceLock::new();
    STATE.get_or_init(|| unsafe {
        let c = fmu::initialized(0.0).unwrap();
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
        let bytes = fmu::serialized(c);
        let depth = fmu::real(c, "bit.depth");
        fmi2FreeInstance(c);
        (bytes, depth)
    })
}

fuzz_target!(|data: &[u8]| {
    let (original, depth) = valid();
    let mut blob = original.clone();
    let mut b = fmu::Bytes(data);
    // 1 to 8 flips at positions the fuzzer picks.
    for _ in 0..1 + (b.u8() % 8) {
        let bit = (b.u64() % (8 * blob.len() as u64)) as usize;
        blob[bit / 8] ^= 1 << (bit % 8);
    }
    let c = fmu::instantiate();
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let st = unsafe { fmi2DeSerializeFMUstate(c, blob.as_ptr() as *const fmi2Byte, blob.len(), &mut s) };
    if blob != *original {
        assert_ne!(st, fmi2OK, "a corrupted state was accepted");
    } else {
        assert_eq!(st, fmi2OK);
        assert_eq!(unsafe { fmi2SetFMUstate(c, s) }, fmi2OK);
        assert_eq!(fmu::real(c, "bit.depth").to_bits(), depth.to_bits());
    }
    unsafe { fmi2FreeInstance(c) };
});
