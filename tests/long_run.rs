//! A long run: 10 000 simulated seconds of the benchmark model at 50 rpm top-drive speed
//! through a repeating soft/hard formation (stick-slip and a layer change every few
//! metres). The process memory stays flat between 1000 s and 10 000 s, the energy balance
//! stays closed, and no output is ever non-finite (all outputs checked at every output
//! interval).

mod common;
use common::*;
use drillsim::variables::{self, output_value};
use drillsim::{InputSignal, Simulation};

/// The internal step of this run, s, set here (the default is 1e-3 s): 1e8 steps of 1e-4 s
/// take about a minute in release on two cores; see docs/hardening.md for the measured times.
const STEP: f64 = 1e-4;
/// Simulated duration, s.
const DURATION: f64 = 10_000.0;
/// Output interval: every output is read and checked this often, s.
const OUTPUT_INTERVAL: f64 = 0.1;

/// Resident set size of this process, bytes (`/proc/self/statm`, second field, in pages).
fn rss_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4096
}

#[test]
fn ten_thousand_seconds_of_stick_slip_through_layers_keep_memory_energy_and_outputs_sound() {
    let mut p = params(false);
    p.solver.step = STEP;
    let soft = r#"{"thickness": 0.8, "epsilon": 150e6, "sigma": 150e6, "mu": 0.75}"#;
    let hard = r#"{"thickness": 0.5, "epsilon": 200e6, "sigma": 200e6, "mu": 1.0}"#;
    p.formation = format!(r#"{{"top": 0.2, "repeat": true, "layers": [{soft}, {hard}]}}"#);
    let mut sim = Simulation::new(
        p,
        InputSignal::constant(420e3),
        InputSignal::constant(rpm(50.0)),
    )
    .unwrap();
    let outputs: Vec<_> = variables::outputs().collect();
    let started = std::time::Instant::now();
    let mut rss_1000 = 0;
    let mut layer_changes = 0u64;
    let mut last_layer = sim.outputs().layer;
    let mut stuck_samples = 0u64;
    let n = (DURATION / OUTPUT_INTERVAL).round() as u64;
    for k in 1..=n {
        let t = k as f64 * OUTPUT_INTERVAL;
        sim.advance_to(t).unwrap();
        let o = sim.outputs();
        for v in &outputs {
            let x = output_value(v, o);
            assert!(x.is_finite(), "t = {t} s: output {} = {x}", v.name);
        }
        if o.layer != last_layer {
            layer_changes += 1;
            last_layer = o.layer;
        }
        stuck_samples += o.stuck as u64;
        if k * 10 == n {
            rss_1000 = rss_bytes();
        }
    }
    let rss_10000 = rss_bytes();
    let e = sim.energy();
    let relative_residual = e.residual().abs() / e.input().abs();
    let depth = sim.outputs().bit_depth;
    eprintln!(
        "long run: {DURATION} s at step {STEP} s in {:.1} s wall; RSS {} KiB at 1000 s, {} KiB at 10000 s; \
         residual {:.3e} J of input {:.3e} J (relative {relative_residual:.2e}); depth {depth:.1} m, \
         {layer_changes} layer changes, stuck in {stuck_samples} of {n} samples, stick fraction {:.3}",
        started.elapsed().as_secs_f64(),
        rss_1000 / 1024,
        rss_10000 / 1024,
        e.residual(),
        e.input(),
        sim.running_summary().stick_fraction,
    );
    assert!(
        sim.running_summary().stick_fraction > 0.05,
        "the run must stick-slip"
    );
    assert!(layer_changes >= 20, "only {layer_changes} layer changes");
    assert!(
        rss_10000 <= rss_1000 + 256 * 1024,
        "RSS grew from {rss_1000} to {rss_10000} bytes"
    );
    assert!(
        relative_residual < 1e-6,
        "energy residual {} J of input {} J",
        e.residual(),
        e.input()
    );
}
