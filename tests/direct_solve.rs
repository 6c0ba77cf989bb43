//! The direct active-set solve of the contact problem against the prox solve, over whole
//! runs: the same step with either gives the same outputs to round-off while a run stays on
//! one branch of its motion (stationary drilling, stick-slip, bit bounce, regulator stops).
//! The DR's stationary state is unstable and bit bounce is chaotic, so round-off grows
//! there; the windows below are where it has not yet grown past the tolerance.

mod common;
use common::*;
use drillsim::{InputSignal, Simulation};

/// The largest difference of the outputs, relative to each output's largest magnitude over
/// the run, and the number of steps whose stick or lift-off flag differs.
fn compare(regulator: bool, hookload: f64, speed_rpm: f64, seconds: f64) -> (f64, u32, f64) {
    let build = |direct: bool| {
        let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(speed_rpm))]);
        let mut sim =
            Simulation::new(params(regulator), InputSignal::constant(hookload), speed).unwrap();
        sim.set_direct_solve(direct);
        sim
    };
    let (mut a, mut b) = (build(true), build(false));
    let mut rows = Vec::new();
    let mut flips = 0;
    let mut ambiguous = 0;
    let steps = (seconds / a.params().solver.step).round() as usize;
    for _ in 0..steps {
        a.step().unwrap();
        b.step().unwrap();
        let (x, y) = (a.outputs(), b.outputs());
        // A stuck flag may differ where one solve holds the bit at rest and the other,
        // at a breakaway (every bit row within the tolerance of a bound), leaves it at a
        // round-off speed: a flip is a difference beyond that.
        let moving = x.bit_speed.abs().max(y.bit_speed.abs()) > 1e-10;
        flips += ((x.stuck != y.stuck && moving) || x.off_bottom != y.off_bottom) as u32;
        ambiguous += (x.stuck != y.stuck && !moving) as u32;
        rows.push([
            (x.bit_depth, y.bit_depth),
            (x.bit_rop, y.bit_rop),
            (x.bit_speed, y.bit_speed),
            (x.wob, y.wob),
            (x.tob, y.tob),
            (x.tob_friction, y.tob_friction),
            (x.contraction, y.contraction),
            (x.surface_torque, y.surface_torque),
            (x.energy_dissipated, y.energy_dissipated),
        ]);
    }
    let mut worst: f64 = 0.0;
    for k in 0..rows[0].len() {
        let scale = rows.iter().fold(1e-300f64, |m, r| m.max(r[k].0.abs()));
        for r in &rows {
            worst = worst.max((r[k].0 - r[k].1).abs() / scale);
        }
    }
    // The stick fractions differ by the ambiguous steps at most.
    let stick = a.running_summary().stick_fraction - b.running_summary().stick_fraction;
    (worst, flips, stick.abs() - ambiguous as f64 / steps as f64)
}

#[test]
fn whole_runs_agree_with_the_prox_solve_to_round_off() {
    for (name, regulator, hookload, speed, seconds, tolerance) in [
        // The prox solve stops at 1e-11 of the largest impulse (its polish's tolerance):
        // the BM's differences stay near it, the DR's unstable motion grows them.
        ("BM stick-slip", false, 420e3, 50.0, 10.0, 1e-11),
        ("BM deep stick-slip", false, 420e3, 30.0, 10.0, 1e-11),
        ("DR", true, 420e3, 80.0, 3.0, 1e-8),
        ("DR stick-slip", true, 420e3, 40.0, 5.0, 1e-8),
        ("DR bit bounce", true, 380e3, 80.0, 6.0, 1e-8),
    ] {
        let (worst, flips, stick) = compare(regulator, hookload, speed, seconds);
        eprintln!(
            "{name}: largest relative difference {worst:.2e} over {seconds} s, {flips} flag flips"
        );
        assert!(worst < tolerance, "{name}: {worst:e}");
        assert_eq!(flips, 0, "{name}");
        assert!(
            stick <= 1e-12,
            "{name}: stick fractions differ by {stick} beyond the ambiguous steps"
        );
    }
}
