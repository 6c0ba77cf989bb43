//! The headline benchmark: the internal step over a long window of the stick-slip limit
//! cycle: a grown cycle (BM and DR at the defaults, 420 kN and 80 rpm; DR at 40 rpm, where
//! it sticks longest) advanced by 10 s of simulated time per iteration, so that one measurement mixes
//! stuck, slipping and recovering steps in the cycle's own proportions (the one-step
//! benches in `step.rs` see a fixed 0.1 s, which may be all stuck). Criterion's throughput
//! is in steps: 1e9 / (steps per second) is the mean time of one step over the window, ns.

use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use drillsim::scenario::Scenario;
use drillsim::InputSignal;

/// Simulated time per iteration, s.
const WINDOW: f64 = 10.0;
/// Time to grow the cycle from the stationary start before measuring, s (the BM's grows
/// for about 60 s, the DR's for about 90 s).
const WARM_UP: f64 = 90.0;

/// The internal step the cost is compared at across commits, s: 1e-4, the default before
/// this crate's default became 1e-3 (a coarser step crosses more surface cells per step, so
/// a step's cost depends on it); `limit cycle at the default step` measures that one too.
const COMPARED_STEP: f64 = 1e-4;

fn grown_cycle(regulator: bool, rpm: f64, step: Option<f64>) -> drillsim::Simulation {
    let mut sc = Scenario::default();
    sc.params.regulator.enabled = regulator;
    if let Some(step) = step {
        sc.params.solver.step = step;
    }
    sc.topdrive_speed = InputSignal::constant(rpm * std::f64::consts::PI / 30.0);
    let mut s = sc.build().unwrap();
    s.advance_to(WARM_UP).unwrap();
    s
}

fn limit_cycle(c: &mut Criterion) {
    for (group, step) in [
        ("limit cycle 10 s", Some(COMPARED_STEP)),
        ("limit cycle at the default step", None),
    ] {
        cycle_group(c, group, step);
    }
}

fn cycle_group(c: &mut Criterion, group: &str, step: Option<f64>) {
    let mut g = c.benchmark_group(group);
    g.sample_size(10);
    for (name, regulator, rpm) in [
        ("BM 80 rpm", false, 80.0),
        ("DR 80 rpm", true, 80.0),
        ("DR 40 rpm", true, 40.0),
    ] {
        let base = grown_cycle(regulator, rpm, step);
        let steps = (WINDOW / base.params().solver.step).round() as u64;
        // The stick fraction of the measured window, so the numbers can be read against it.
        let mut probe = base.clone();
        probe.set_window(WARM_UP, f64::INFINITY);
        probe.advance_to(WARM_UP + WINDOW).unwrap();
        eprintln!(
            "{name}: {steps} steps per iteration, stick fraction {:.3} over the window",
            probe.summary().stick_fraction
        );
        g.throughput(Throughput::Elements(steps));
        g.bench_function(name, |b| {
            b.iter_batched_ref(
                || base.clone(),
                |s| {
                    let t = s.time();
                    s.advance_to(t + WINDOW).unwrap();
                    black_box(s.outputs().bit_rop)
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, limit_cycle);
criterion_main!(benches);
