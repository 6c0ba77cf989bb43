//! The implicit pipe chain (`solver.pipe_scheme`, `docs/model.md` 12): the trapezoidal rule
//! on the chain's springs and dampers converges at second order to the same motion as the
//! explicit chain, keeps the chain's low periods at steps far beyond the explicit limit,
//! keeps the stationary state, closes the energy balance, and is chosen, or refused, by
//! name.

mod common;
use common::vibration::{free_string, modal_periods};
use common::*;
use drillsim::model::pipe::{check_chain_step, PipeScheme};
use drillsim::{InputSignal, Params, Simulation};

const AUTO: i32 = 0;
const EXPLICIT: i32 = 1;
const IMPLICIT: i32 = 2;

/// The torsional motion at `t` of the free string of `n` elements at `step` and `scheme`,
/// turned by a short ramp of the top drive (its corners on every step's grid): every
/// node's angular velocity and the collars'. (Off bottom the BM's torsion and axial motion
/// do not meet; the lifted bit's axial step load excites the axial chain's highest modes,
/// which no step here resolves.)
fn torsion(n: i32, step: f64, scheme: i32, t: f64) -> Vec<f64> {
    let turn = InputSignal::Table(vec![(0.0, 0.0), (0.048, 0.0), (0.096, 2.0), (0.144, 0.0)]);
    let (mut sim, _) = free_string(n, turn, step, scheme);
    sim.advance_to(t).unwrap();
    assert!(sim.outputs().off_bottom, "the bit must hang free");
    let s = sim.state();
    let mut out = s.chain.angular_velocity.clone();
    out.push(s.velocity[1]);
    out
}

/// Largest difference of two motions, over the largest speed of the second.
fn distance(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

#[test]
fn the_implicit_chain_converges_at_second_order_to_the_explicit_motion() {
    // The reference: the explicit chain at 1e-5 s. Both schemes are second order, and
    // the trapezoidal rule's phase error, (h w)^2 / 12, is twice Stormer-Verlet's: so is
    // its error here, at every step (measured 1.97-2.05 times the explicit one).
    let (n, t) = (50, 3.0);
    let reference = torsion(n, 1e-5, EXPLICIT, t);
    let steps = [1e-3, 5e-4, 2.5e-4];
    let mut errors = Vec::new();
    for h in steps {
        let implicit = distance(&torsion(n, h, IMPLICIT, t), &reference);
        let explicit = distance(&torsion(n, h, EXPLICIT, t), &reference);
        println!("h = {h:e} s: error {implicit:.3e} implicit, {explicit:.3e} explicit");
        let ratio = implicit / explicit;
        assert!((1.7..2.3).contains(&ratio), "error ratio {ratio} at {h}");
        errors.push(implicit);
    }
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!(
            (1.8..2.3).contains(&order),
            "observed order {order:.2} (errors {errors:?})"
        );
    }
}

#[test]
fn the_low_periods_hold_at_a_step_ten_times_the_explicit_limit() {
    // N = 500 at 5 ms, ten times its explicit limit: the step's modal velocities of the
    // first torsional and first elastic axial mode keep the chain's periods. The
    // trapezoidal rule lengthens a period by about (h w)^2 / 12: 1e-5 and 1.2e-4 here.
    let (_, chain) = free_string(500, InputSignal::constant(0.0), 5e-3, AUTO);
    assert!(5e-3 > 10.0 * chain.max_step(), "limit {}", chain.max_step());
    let ((period_t, f_t), (period_a, f_a)) = modal_periods(500, 5e-3, AUTO, 5e-3);
    println!(
        "N = 500 at 5 ms: torsional period {period_t:.5} s (chain {f_t:.5}), axial \
         {period_a:.5} s (chain {f_a:.5})"
    );
    assert!(rel(period_t, f_t) < 1e-3, "torsional {period_t} vs {f_t}");
    assert!(rel(period_a, f_a) < 1e-3, "axial {period_a} vs {f_a}");
}

#[test]
fn the_implicit_stationary_chain_stays_stationary() {
    for regulator in [false, true] {
        let mut p = params(regulator);
        p.string.elements = 40;
        p.solver.step = 1e-3;
        p.solver.pipe_scheme = IMPLICIT;
        let mut sim = constant(p, 420e3, rpm(80.0));
        let st = sim.stationary_now();
        sim.advance_to(1.0).unwrap();
        let s = sim.state();
        for &v in &s.chain.axial_velocity {
            assert!(rel(v, st.rop) < 1e-9, "axial node {v} vs {}", st.rop);
        }
        for &w in &s.chain.angular_velocity {
            assert!(rel(w, st.speed) < 1e-9, "angular node {w} vs {}", st.speed);
        }
        let o = sim.outputs();
        assert!(rel(o.surface_torque, st.pipe_torque) < 1e-9);
        assert!(rel(o.bit_rop, st.rop) < 1e-9 && rel(o.bit_speed, st.speed) < 1e-9);
    }
}

#[test]
fn the_energy_balance_closes_with_the_implicit_chain() {
    // Stick-slip and bounce at N = 1000 with a 1 ms step, four times the explicit limit.
    // The chain alone is exact in energy; the collars meet it explicitly (as they meet
    // the explicit chain), and in bounce, where their velocity jumps at each impact, that
    // costs 3.7e-5 of the input here (1.3e-5 at N = 200, 1.5e-6 for the explicit chain at
    // the same step; both fall as h^2). Stick-slip: 3.2e-7.
    let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(80.0)), (2.0, rpm(50.0))]);
    for (regulator, d_a, seconds) in [(false, None, 30.0), (true, Some(1e5), 20.0)] {
        let mut p = params(regulator);
        p.string.elements = 1000;
        p.solver.step = 1e-3;
        if let Some(d) = d_a {
            p.string.d_a = d;
        }
        let mut sim = Simulation::new(p, InputSignal::constant(420e3), speed.clone()).unwrap();
        let worst = worst_residual(&mut sim, seconds);
        let summary = sim.running_summary();
        println!(
            "regulator {regulator}: worst residual {worst:.2e} of the input, stick {:.3}, off bottom {:.3}",
            summary.stick_fraction, summary.off_bottom_fraction
        );
        let bound = if regulator { 1e-4 } else { 1e-6 };
        assert!(worst < bound, "energy residual {worst:e} of the input");
        let e = sim.energy();
        assert!(e.damping > 0.0 && e.cutting > 0.0 && e.topdrive > 0.0);
        if regulator {
            assert!(summary.off_bottom_fraction > 0.0, "the bit must bounce");
        } else {
            assert!(summary.stick_fraction > 0.05, "the bit must stick");
        }
    }
}

/// A surveyed well that presses the pipe on the wall: a build to 60 degrees.
fn bent(mut p: Params) -> Params {
    p.well.survey = "[[0, 0, 0], [500, 0, 0], [1100, 1.0472, 0], [2500, 1.0472, 0]]".into();
    p
}

#[test]
fn the_scheme_is_chosen_or_refused_by_name() {
    let mut p = params(false);
    p.string.elements = 1000;
    p.solver.step = 1e-3;
    p.validate().unwrap();
    // Auto: explicit inside the limit, implicit beyond it; bit for bit the named one.
    assert_eq!(check_chain_step(&p).unwrap(), Some(PipeScheme::Implicit));
    let run = |p: &Params| {
        let mut sim = constant(p.clone(), 420e3, rpm(80.0));
        sim.advance_to(0.5).unwrap();
        sim.state().clone()
    };
    let mut named = p.clone();
    named.solver.pipe_scheme = IMPLICIT;
    assert_eq!(run(&p), run(&named));
    let mut inside = p.clone();
    inside.string.elements = 20;
    assert_eq!(
        check_chain_step(&inside).unwrap(),
        Some(PipeScheme::Explicit)
    );
    let mut named = inside.clone();
    named.solver.pipe_scheme = EXPLICIT;
    assert_eq!(run(&inside), run(&named));
    // Explicit beyond the limit: refused naming the elements and the way out.
    p.solver.pipe_scheme = EXPLICIT;
    let err = check_chain_step(&p).unwrap_err().to_string();
    assert!(
        err.contains("string.elements") && err.contains("solver.pipe_scheme"),
        "{err}"
    );
    assert!(Simulation::new(
        p.clone(),
        InputSignal::constant(420e3),
        InputSignal::constant(8.0)
    )
    .is_err());
    // A surveyed well's wall friction needs the explicit chain.
    p.solver.pipe_scheme = IMPLICIT;
    let well = bent(p.clone());
    well.validate().unwrap();
    let err = check_chain_step(&well).unwrap_err().to_string();
    assert!(
        err.contains("solver.pipe_scheme") && err.contains("well.survey"),
        "{err}"
    );
    let mut well = bent(p.clone());
    well.solver.pipe_scheme = AUTO;
    let err = check_chain_step(&well).unwrap_err().to_string();
    assert!(
        err.contains("string.elements") && err.contains("well.survey"),
        "{err}"
    );
    well.solver.step = 1e-4;
    assert_eq!(check_chain_step(&well).unwrap(), Some(PipeScheme::Explicit));
    // A vertical survey presses nothing: the implicit chain takes it.
    let mut vertical = p.clone();
    vertical.well.survey = "[[0, 0, 0], [3000, 0, 0]]".into();
    assert_eq!(
        check_chain_step(&vertical).unwrap(),
        Some(PipeScheme::Implicit)
    );
    // Not an item.
    p.solver.pipe_scheme = 3;
    let err = p.validate().unwrap_err().to_string();
    assert!(err.contains("solver.pipe_scheme"), "{err}");
    // The lumped string has no chain to step.
    let mut lumped = params(true);
    lumped.solver.pipe_scheme = IMPLICIT;
    assert_eq!(check_chain_step(&lumped).unwrap(), None);
}
