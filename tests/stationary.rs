//! The analytic stationary state of `docs/model.md` 6 as an oracle: the formulas reproduce the
//! spec's quoted numbers, a run started on the state stays on it, and where it is stable a
//! run started elsewhere converges to it, BM and DR alike.

mod common;
use common::*;
use drillsim::{InputSignal, Simulation};

#[test]
fn formulas_give_the_spec_numbers_at_the_defaults() {
    // docs/model.md 9: about 34 m/h at a bit torque of about 8.2 kN m (soft rock, 420 kN, 80 rpm).
    let sim = constant(params(true), 420e3, rpm(80.0));
    let st = sim.stationary_now();
    assert!(
        (st.rop * 3600.0 - 34.0).abs() < 0.5,
        "ROP {} m/h",
        st.rop * 3600.0
    );
    assert!((st.tob() - 8.2e3).abs() < 0.1e3, "TOB {} N m", st.tob());
    // The same from docs/model.md 6 written out independently here.
    let (n, a, zeta, eps, sigma, l, mu, xi) = (4.0, 0.1111, 0.7, 150e6, 150e6, 0.6e-3, 0.75, 1.0);
    let p = params(true);
    let ws = p.buoyancy() * (p.string.m_a + p.string.m_b) * 9.81;
    let omega = rpm(80.0);
    let v = (ws - 420e3 - n * a * sigma * l)
        / (2.0 * std::f64::consts::PI * a * zeta * eps / omega + p.string.d_a);
    let d = 2.0 * std::f64::consts::PI * v / (n * omega);
    let t = 0.5 * n * a * a * eps * d + mu * xi * a / 2.0 * n * a * sigma * l;
    assert!(rel(st.rop, v) < 1e-14 && rel(st.tob(), t) < 1e-14 && rel(st.depth_of_cut, d) < 1e-14);
    // At 420 kN the tool rests on its open stop (docs/model.md 9).
    assert_eq!(st.contraction, 0.0);
}

/// Runs `seconds` and returns the worst relative deviation of ROP, bit torque and pipe
/// torque from the stationary state over the last step.
fn deviation_after(sim: &mut Simulation, seconds: f64) -> (f64, f64, f64, f64) {
    sim.advance_to(seconds).unwrap();
    let st = sim.stationary_now();
    let o = *sim.outputs();
    (
        rel(o.bit_rop, st.rop),
        rel(o.tob, st.tob()),
        rel(o.surface_torque, st.pipe_torque),
        (o.contraction - st.contraction).abs(),
    )
}

#[test]
fn a_run_started_on_the_stationary_state_stays_on_it() {
    for regulator in [false, true] {
        for (hookload, speed) in [(400e3, rpm(60.0)), (420e3, rpm(80.0)), (440e3, rpm(120.0))] {
            let mut sim = constant(params(regulator), hookload, speed);
            // Unstable at these speeds: round-off grows, so a short run.
            let (r, t, p, c) = deviation_after(&mut sim, 2.0);
            assert!(
                r < 1e-8 && t < 1e-8 && p < 1e-8 && c < 1e-12,
                "DR={regulator} H0={hookload}: {r:e} {t:e} {p:e} {c:e}"
            );
        }
    }
}

#[test]
fn where_stable_a_run_converges_to_the_stationary_state() {
    // With more torsional damping above the tool the state is stable above about 100 rpm
    // (damping below the tool would also load the regulator's spring through the spline).
    // At these weights the DR's tool rests on its open stop.
    for regulator in [false, true] {
        for (hookload, speed) in [
            (420e3, rpm(120.0)),
            (400e3, rpm(240.0)),
            (440e3, rpm(240.0)),
        ] {
            let mut p = params(regulator);
            p.string.d_ta = 350.0;
            // Start on the stationary state of a 5 kN lighter hookload, then step it.
            let start = Simulation::new(
                p,
                InputSignal::constant(hookload - 5e3),
                InputSignal::constant(speed),
            );
            let mut sim = start.unwrap();
            sim.set_hookload(InputSignal::constant(hookload)).unwrap();
            let first = sim.stationary_now();
            let (r0, ..) = deviation_after(&mut sim, 1.0);
            assert!(r0 > 1e-3, "the step must disturb the state");
            let (r, t, q, c) = deviation_after(&mut sim, 60.0);
            assert!(
                r < 1e-6 && t < 1e-6 && q < 1e-6 && c < 1e-9,
                "DR={regulator} H0={hookload}: {r:e} {t:e} {q:e} {c:e}"
            );
            assert_eq!(first.rop, sim.stationary_now().rop);
        }
    }
}

#[test]
fn a_contracted_regulator_settles_on_the_spring_balance() {
    // Heavier weight on bit: the spring force exceeds the preload and the tool contracts
    // to a point strictly between its stops. The bit body then hangs on the spring with
    // little damping and chatters against the rock's regenerative delay unless the
    // regulator's damper is raised as well.
    let mut p = params(true);
    p.string.d_ta = 350.0;
    p.regulator.d = 1e6;
    let speed = rpm(160.0);
    let mut sim = constant(p, 360e3, speed);
    let st = sim.stationary_now();
    assert!(
        st.contraction > 0.0 && st.contraction < 0.15,
        "c = {}",
        st.contraction
    );
    sim.set_hookload(InputSignal::constant(355e3)).unwrap();
    let (r, t, q, c) = deviation_after(&mut sim, 120.0);
    let st = sim.stationary_now();
    assert!(r < 1e-6 && t < 1e-6 && q < 1e-6, "{r:e} {t:e} {q:e}");
    assert!(
        c < 1e-6 * st.contraction,
        "contraction off by {c:e} of {}",
        st.contraction
    );
}
