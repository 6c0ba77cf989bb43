//! Criterion benchmark of the distributed pipe's cost: 1000 internal steps of the DR in
//! stick-slip at `string.elements` N = 1 (lumped), 10, 50, 200 and 1000, so the cost per
//! step against N can be read off (the chain's update is linear in N).

use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion};
use drillsim::{InputSignal, Params, Simulation};

fn sim(elements: i32) -> Simulation {
    let mut p = Params::default();
    p.regulator.enabled = true;
    p.string.elements = elements;
    p.solver.step = 1e-4;
    let speed = InputSignal::Table(vec![
        (0.0, 80.0 * std::f64::consts::PI / 30.0),
        (1.0, 50.0 * std::f64::consts::PI / 30.0),
    ]);
    let mut s = Simulation::new(p, InputSignal::constant(420e3), speed).unwrap();
    // Into the limit cycle: stick, slip and the stops.
    s.advance_to(10.0).unwrap();
    s
}

fn steps(c: &mut Criterion) {
    let mut g = c.benchmark_group("distributed 1000 steps");
    for n in [1, 10, 50, 200, 1000] {
        let base = sim(n);
        g.bench_function(format!("N = {n}"), |b| {
            b.iter_batched_ref(
                || base.clone(),
                |s| {
                    for _ in 0..1000 {
                        s.step().unwrap();
                    }
                    black_box(s.outputs().surface_torque)
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
