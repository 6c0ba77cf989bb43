//! Issue 12, item 5: huge start times (epoch seconds, 2^40 s, 1e17 s, 1e300 s). A doStep
//! that returns OK has advanced the time: the same communication point is then refused.
//! A step too small to change the time (`t + h == t`) is never OK. Every call returns
//! (libFuzzer's `-timeout` reports a hang).
#![no_main]

#[path = "fmu.rs"]
mod fmu;

use drillsim::fmi::types::*;
use drillsim::fmi::*;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = fmu::Bytes(data);
    let start = match b.u8() % 5 {
        0 => 1.7e9 + 1e8 * b.unit(),
        1 => 2f64.powi(40) * (1.0 - 1e-9 * b.unit()),
        2 => 1e17 * (1.0 + b.unit()),
        3 => 10f64.powf(300.0 * b.unit()),
        _ => f64::from_bits(b.u64() & !(1u64 << 63)),
    };
    if !start.is_finite() {
        return;
    }
    let Some(c) = fmu::initialized(start) else {
        return;
    };
    let mut t = start;
    for _ in 0..4 {
        if b.is_empty() {
            break;
        }
        let h = 10f64.powf(-12.0 + 12.0 * b.unit());
        let st = unsafe { fmi2DoStep(c, t, h, fmi2True) };
        if t + h == t {
            assert_ne!(st, fmi2OK, "a step of {h:e} at t = {t:e} cannot advance the time");
        }
        if st != fmi2OK {
            break;
        }
        // The instance is at t + h now, not at t.
        let again = unsafe { fmi2DoStep(c, t, h, fmi2True) };
        assert_ne!(again, fmi2OK, "t = {t:e} accepted twice: the time did not advance");
        t += h;
        assert!(fmu::real(c, "bit.depth").is_finite());
    }
    unsafe { fmi2FreeInstance(c) };
});
