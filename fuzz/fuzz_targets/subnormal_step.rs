//! Issue 12, items 6-7: a zero step is refused (the standard asks for h > 0), and
//! subnormal or tiny steps among ordinary ones do not disturb the run: from the
//! stationary state, the depth after a sequence of steps with tiny ones inserted equals
//! the depth of the same sequence without them (to 1e-6 relative: the state is
//! stationary, so only round-off may differ).
#![no_main]

#[path = "fmu.rs"]
mod fmu;

use drillsim::fmi::types::*;
use drillsim::fmi::*;
use libfuzzer_sys::fuzz_target;

/// Steps `c` through `steps` from t = 0; the final time and depth, or None if refused.
fn run(c: fmi2Component, steps: &[f64]) -> Option<(f64, f64)> {
    let mut t = 0.0;
    for &h in steps {
        if unsafe { fmi2DoStep(c, t, h, fmi2True) } != fmi2OK {
            return None;
        }
        t += h;
    }
    Some((t, fmu::real(c, "bit.depth")))
}

fuzz_target!(|data: &[u8]| {
    let mut b = fmu::Bytes(data);
    let c = fmu::initialized(0.0).expect("the defaults initialize");
    assert_ne!(unsafe { fmi2DoStep(c, 0.0, 0.0, fmi2True) }, fmi2OK, "h = 0 accepted");
    unsafe { fmi2FreeInstance(c) };
    let mut ordinary = Vec::new();
    let mut with_tiny = Vec::new();
    while !b.is_empty() && ordinary.len() < 20 {
        let h = 1e-3 + 0.02 * b.unit();
        if b.u8() < 96 {
            // 5e-324 .. about 1e-300, or a tiny normal step.
            let tiny = if b.u8() & 1 == 0 { f64::from_bits(1 + (b.u64() & 0xFFFF)) } else { 1e-15 * b.unit() };
            if tiny > 0.0 {
                with_tiny.push(tiny);
            }
        }
        ordinary.push(h);
        with_tiny.push(h);
    }
    let a = fmu::initialized(0.0).unwrap();
    let b2 = fmu::initialized(0.0).unwrap();
    let plain = run(a, &ordinary).expect("ordinary steps are accepted");
    if let Some((_, depth)) = run(b2, &with_tiny) {
        let scale = plain.1.abs().max(1e-9);
        assert!((depth - plain.1).abs() <= 1e-6 * scale, "depth {depth} vs {} without the tiny steps", plain.1);
    }
    unsafe {
        fmi2FreeInstance(a);
        fmi2FreeInstance(b2);
    }
});
