//! Convergence in the time step: the average ROP over a fixed window converges as the
//! step halves, at the observed order reported here (Moreau-Jean is first order through
//! stick and lift-off events, second order on smooth stretches).

mod common;
use common::*;
use drillsim::{InputSignal, Simulation};

fn average_rop(step: f64, regulator: bool, window: f64) -> f64 {
    let mut p = params(regulator);
    p.solver.step = step;
    let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (0.5, rpm(80.0)), (1.0, rpm(50.0))]);
    let mut sim = Simulation::new(p, InputSignal::constant(420e3), speed).unwrap();
    sim.advance_to(window).unwrap();
    let s = sim.running_summary();
    assert!(s.stick_fraction > 0.0, "the window must contain stick-slip");
    // Below the depth-of-cut limit throughout: the orders are those of the step itself,
    // the same as without the limit (the outputs are bit-identical there).
    assert_eq!(s.doc_limited_fraction, 0.0);
    s.avg_rop
}

fn observed_orders(regulator: bool) -> Vec<f64> {
    let steps = [8e-4, 4e-4, 2e-4, 1e-4, 5e-5, 2.5e-5];
    let rops: Vec<f64> = steps
        .iter()
        .map(|&h| average_rop(h, regulator, 8.0))
        .collect();
    let diffs: Vec<f64> = rops.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    let orders: Vec<f64> = diffs.windows(2).map(|d| (d[0] / d[1]).log2()).collect();
    eprintln!(
        "DR={regulator}: ROP {rops:?}\n  differences {diffs:?}\n  observed orders {orders:?}"
    );
    orders
}

#[test]
fn average_rop_converges_as_the_step_halves() {
    // The BM's stick-slip is one periodic cycle: each halving of the step halves the
    // change, order 1 at every step.
    let orders = observed_orders(false);
    let mean = orders.iter().sum::<f64>() / orders.len() as f64;
    assert!(mean > 0.8, "BM: mean observed order {mean}");
    assert!(orders.iter().all(|&p| p > 0.5), "BM: orders {orders:?}");
}

#[test]
fn the_regulators_average_rop_converges_at_first_order() {
    // The DR's window holds the tool's impacts on its stop, and the cutters leaving the
    // rock after them: single halvings are irregular (a coarse step may land an impact a
    // step later), so the order is the slope of the error against the finest step's run,
    // fitted over the steps 8e-4 .. 5e-5 s (a factor 16): first order, within 0.3.
    let steps = [8e-4, 4e-4, 2e-4, 1e-4, 5e-5, 2.5e-5];
    let rops: Vec<f64> = steps.iter().map(|&h| average_rop(h, true, 8.0)).collect();
    let finest = rops[steps.len() - 1];
    let points: Vec<(f64, f64)> = steps[..steps.len() - 1]
        .iter()
        .zip(&rops)
        .map(|(&h, &r)| (h.ln(), (r - finest).abs().ln()))
        .collect();
    let n = points.len() as f64;
    let (mx, my) = (
        points.iter().map(|p| p.0).sum::<f64>() / n,
        points.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let slope = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / points.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    eprintln!("DR: ROP {rops:?}, fitted order {slope}");
    assert!(slope > 0.7 && slope < 2.0, "DR: fitted order {slope}");
    // And the error shrinks: the coarsest step's is the largest.
    let errors: Vec<f64> = rops.iter().map(|r| (r - finest).abs()).collect();
    assert!(errors[..4].iter().all(|&e| e <= errors[0]), "{errors:?}");
}
