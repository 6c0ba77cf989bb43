//! Criterion benchmark of the distributed pipe's cost: 1000 internal steps at
//! `string.elements` N = 1 (lumped), 10, 50, 200 and 1000, of the DR in stick-slip (the
//! total, whose prox solve depends on the regime each N reaches) and of the BM hanging
//! off bottom (a trivial prox solve: the chain's own cost, linear in N, stands out).

use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion};
use drillsim::{InputSignal, Params, Simulation};

fn sim(elements: i32, hanging: bool) -> Simulation {
    let mut p = Params::default();
    p.regulator.enabled = !hanging;
    p.string.elements = elements;
    p.solver.step = 1e-4;
    let speed = InputSignal::Table(vec![
        (0.0, 80.0 * std::f64::consts::PI / 30.0),
        (1.0, 50.0 * std::f64::consts::PI / 30.0),
    ]);
    let (upper, lower) = drillsim::model::well::axial_weights(&p);
    let hookload = if hanging { upper + lower + 1e3 } else { 420e3 };
    let mut s = Simulation::new(p, InputSignal::constant(hookload), speed).unwrap();
    // Into the limit cycle: stick, slip and the stops.
    s.advance_to(10.0).unwrap();
    s
}

fn steps(c: &mut Criterion) {
    let mut g = c.benchmark_group("distributed 1000 steps");
    for (what, hanging) in [("DR stick-slip", false), ("BM off bottom", true)] {
        for n in [1, 10, 50, 200, 1000] {
            let base = sim(n, hanging);
            g.bench_function(format!("{what}, N = {n}"), |b| {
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
    }
    g.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
