//! The fuzzer's bytes drive a sequence of FMI calls: the same driver and checks as
//! tests/fmi_fuzz.rs (any failed check is a panic, which libFuzzer reports as a crash).
#![no_main]

#[path = "../../tests/fmi_driver/mod.rs"]
mod fmi_driver;

use fmi_driver::{Bytes, Driver, Rng, Source};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut src = Bytes(data);
    let mut d = Driver::new(3);
    // At most 200 calls per input (each byte source yields 8 bytes per draw).
    for _ in 0..200 {
        if src.exhausted() {
            break;
        }
        let mut r = Rng(&mut src);
        d.step(&mut r);
    }
    d.finish();
    assert!(d.panics.is_empty(), "caught panics: {:?}", d.panics);
});
