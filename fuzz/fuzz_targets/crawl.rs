//! Issue 12, item 1: a tiny positive top-drive speed (down to the subnormals) in an
//! inclined well, with any hookload and either model. Initialization must return (run
//! with libFuzzer's `-timeout`, which reports a hang as a crash), with an error or with
//! finite outputs and a non-negative depth of cut; a few steps after it stay finite.
#![no_main]

#[path = "fmu.rs"]
mod fmu;

use drillsim::{InputSignal, Params, Simulation};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = fmu::Bytes(data);
    // Speeds from 5e-324 to about 1e-290 (exponent bits 0..=60) and a few ordinary ones.
    let bits = b.u64() & ((61u64 << 52) | ((1u64 << 52) - 1));
    let speed = if b.u8() < 16 { 10.0 * b.unit() } else { f64::from_bits(bits.max(1)) };
    let mut p = Params::default();
    p.well.inclination = (1.0 - b.unit()) * std::f64::consts::FRAC_PI_2;
    p.regulator.enabled = b.u8() & 1 == 1;
    let hookload = 300e3 + 200e3 * b.unit();
    let Ok(mut sim) = Simulation::new(
        p,
        InputSignal::constant(hookload),
        InputSignal::constant(speed),
    ) else {
        return;
    };
    let st = sim.stationary_now();
    assert!(st.depth_of_cut >= 0.0 && st.depth_of_cut.is_finite(), "{st:?}");
    assert!(st.rop >= 0.0 && st.rop.is_finite(), "{st:?}");
    if sim.advance_to(0.005).is_ok() {
        for v in drillsim::variables::outputs() {
            let x = drillsim::variables::output_value(v, sim.outputs());
            assert!(x.is_finite(), "{} = {x} at speed {speed:e}", v.name);
        }
    }
});
