//! Issue 25, the `stability` face: any map the fuzzer's bytes describe (hookloads and
//! speeds anywhere in the doubles, subnormal and tiny speeds among them, 0 to 700
//! intervals, 1 to 1000 elements, either model, any inclination) passes the library's
//! gate or is refused by it, and an admitted point is computed without a panic: an error
//! that names the input or the discretization, or a verdict with finite roots. Run with
//! libFuzzer's `-timeout`: the gate's estimate must refuse what would run for minutes.
#![no_main]

#[path = "fmu.rs"]
mod fmu;

use drillsim::limits::{check_map, Allow};
use drillsim::stability::map::{analyse, MapSpec};
use drillsim::stability::Discretization;
use drillsim::{Error, Params};
use libfuzzer_sys::fuzz_target;

/// A double from anywhere: a raw bit pattern, or an ordinary value of the input's scale.
fn value(b: &mut fmu::Bytes, scale: f64) -> f64 {
    match b.u8() % 4 {
        0 => f64::from_bits(b.u64()),
        1 => f64::from_bits(b.u64() & ((61u64 << 52) | ((1u64 << 52) - 1))), // tiny
        _ => scale * (2.0 * b.unit() - 0.5),
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = fmu::Bytes(data);
    let mut p = Params::default();
    p.regulator.enabled = b.u8() & 1 == 1;
    p.well.inclination = b.unit() * std::f64::consts::FRAC_PI_2;
    p.string.elements = 1 + (b.u64() % 1000) as i32;
    let spec = MapSpec {
        hookloads: (0..1 + b.u8() % 3).map(|_| value(&mut b, 5e5)).collect(),
        speeds: (0..1 + b.u8() % 3).map(|_| value(&mut b, 20.0)).collect(),
        discretization: Discretization {
            intervals: (b.u64() % 700) as usize,
            ..Discretization::default()
        },
    };
    if p.validate().is_err() {
        return;
    }
    // The map's gate, as `drillsim stability` and `drillsim.stability` call it.
    if check_map(&p, &spec, Allow::cli(false)).is_err() {
        return;
    }
    // Admitted maps of many elements take seconds a point: the gate is what is fuzzed
    // for them; the points are computed for up to 8 elements.
    if p.string.elements > 8 {
        return;
    }
    for &h in &spec.hookloads {
        for &w in &spec.speeds {
            for enabled in [false, true] {
                p.regulator.enabled = enabled;
                match analyse(&p, h, w, spec.discretization) {
                    Ok(point) => {
                        if let Some(r) = point.rightmost {
                            assert!(r.value.is_finite(), "{r:?} at {h} N, {w} rad/s");
                        }
                    }
                    Err(Error::InvalidInput { .. } | Error::InvalidParameter { .. }) => {}
                    Err(e) => panic!("an untyped refusal at {h} N, {w} rad/s: {e}"),
                }
            }
        }
    }
});
