//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod vibration;

use drillsim::{InputSignal, Params, Simulation};

/// Revolutions per minute to rad/s.
pub fn rpm(x: f64) -> f64 {
    x * std::f64::consts::PI / 30.0
}

/// A simulation with constant inputs.
pub fn constant(params: Params, hookload: f64, speed: f64) -> Simulation {
    Simulation::new(
        params,
        InputSignal::constant(hookload),
        InputSignal::constant(speed),
    )
    .expect("valid parameters")
}

/// Default parameters, BM or DR.
pub fn params(regulator: bool) -> Params {
    let mut p = Params::default();
    p.regulator.enabled = regulator;
    p
}

/// Relative difference `|a - b| / |b|`.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The worst energy residual, over the input, of `sim` at each whole second up to
/// `seconds`.
pub fn worst_residual(sim: &mut Simulation, seconds: f64) -> f64 {
    let mut worst: f64 = 0.0;
    let mut t = 0.0;
    while t < seconds {
        t += 1.0;
        sim.advance_to(t).unwrap();
        let e = sim.energy();
        worst = worst.max(e.residual().abs() / e.input().abs());
    }
    worst
}
