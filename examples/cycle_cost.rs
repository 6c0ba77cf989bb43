//! The instructions of one internal step over the limit-cycle bench's window, for
//! `scripts/measure-cost.sh` (callgrind counts only inside `measured_window`): the cycle grown
//! for 90 s from the stationary start, then 10 s measured, as `benches/limit_cycle.rs` does.
//! It uses only the API every commit since the first wave has, so the same file builds in an
//! older checkout for a comparison in the same session.
//!
//! `cycle_cost REGULATOR RPM STEP [INCLINATION [SOLVE]]`: REGULATOR 1 (DR) or 0 (BM), the
//! top-drive speed in rpm, `solver.step` in s, the well's inclination in degrees (default
//! 0), and SOLVE `prox` to take the general prox solve where the direct one applies (the
//! measure of what the direct path pays). Prints the number of measured steps.

use drillsim::scenario::Scenario;
use drillsim::InputSignal;

/// Advances the grown cycle to `until`; the only function callgrind counts.
#[inline(never)]
fn measured_window(s: &mut drillsim::Simulation, until: f64) -> f64 {
    s.advance_to(until).expect("the limit cycle runs");
    s.outputs().bit_rop
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: cycle_cost REGULATOR(0|1) RPM STEP [INCLINATION [prox]]";
    let (regulator, rpm, step, inclination, prox) = match args.as_slice() {
        [_, r, w, h] => (r, w, h, "0", false),
        [_, r, w, h, i] => (r, w, h, i.as_str(), false),
        [_, r, w, h, i, s] if s == "prox" => (r, w, h, i.as_str(), true),
        _ => panic!("{usage}"),
    };
    let inclination: f64 = inclination.parse().expect(usage);
    let rpm: f64 = rpm.parse().expect(usage);
    let step: f64 = step.parse().expect(usage);
    let mut sc = Scenario::default();
    sc.params.regulator.enabled = regulator == "1";
    sc.params.solver.step = step;
    sc.params.well.inclination = inclination.to_radians();
    sc.topdrive_speed = InputSignal::constant(rpm * std::f64::consts::PI / 30.0);
    let mut s = sc.build().expect("the default scenario builds");
    if prox {
        s.set_direct_solve(false);
    }
    s.advance_to(90.0).expect("the cycle grows");
    let rop = measured_window(&mut s, 100.0);
    println!(
        "steps {} (bit ROP at the window's end {rop}, m/s)",
        (10.0 / step).round()
    );
}
