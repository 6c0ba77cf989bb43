//! Criterion benchmarks: one internal step of BM and DR over a fixed 1000 steps after 30 s
//! (whatever phase of the motion that is: the "stick-slip" window may be all stuck; the
//! outputs formed once, at the end),
//! and a whole simulated minute of the default scenario. The headline step cost is the
//! limit-cycle bench (`benches/limit_cycle.rs`), which averages over 10 s of the grown cycle.

use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion};
use drillsim::scenario::Scenario;
use drillsim::{InputSignal, Params, Simulation};

fn sim(regulator: bool, rpm: f64) -> Simulation {
    let mut p = Params::default();
    p.regulator.enabled = regulator;
    let speed = InputSignal::Table(vec![
        (0.0, 80.0 * std::f64::consts::PI / 30.0),
        (1.0, rpm * std::f64::consts::PI / 30.0),
    ]);
    let mut s = Simulation::new(p, InputSignal::constant(420e3), speed).unwrap();
    // Into the limit cycle, so that the step sees stick, slip and the stops.
    s.advance_to(30.0).unwrap();
    s
}

fn step(c: &mut Criterion) {
    for (name, regulator, rpm) in [
        ("BM", false, 80.0),
        ("DR", true, 80.0),
        ("BM stick-slip", false, 50.0),
        ("DR stick-slip", true, 50.0),
    ] {
        let base = sim(regulator, rpm);
        c.bench_function(&format!("step {name}"), |b| {
            b.iter_batched_ref(
                || base.clone(),
                |s| {
                    // 1000 internal steps, the outputs formed once at the end (as an
                    // importer's communication step forms them).
                    let t = s.time() + 1000.0 * s.params().solver.step;
                    s.advance_to(t).unwrap();
                    black_box(s.outputs().bit_rop)
                },
                BatchSize::LargeInput,
            )
        });
    }
}

fn minute(c: &mut Criterion) {
    let mut g = c.benchmark_group("simulated minute");
    g.sample_size(10);
    for regulator in [false, true] {
        let mut sc = Scenario::default();
        sc.params.regulator.enabled = regulator;
        g.bench_function(
            if regulator {
                "DR default"
            } else {
                "BM default"
            },
            |b| {
                b.iter(|| {
                    let mut s = sc.build().unwrap();
                    s.advance_to(60.0).unwrap();
                    black_box(s.summary().avg_rop)
                })
            },
        );
    }
    g.finish();
}

criterion_group!(benches, step, minute);
criterion_main!(benches);
