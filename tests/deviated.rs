//! Deviated wells (`docs/model.md` 4, paper 001 eqs. 4-5): inclination takes axial weight off
//! the string and presses both stabilizers on the wall, where isotropic (disc) Coulomb
//! friction acts as a set-valued law in the same prox solve as the bit.

mod common;
use common::*;
use drillsim::model::well::stabilizer_friction_bounds;
use drillsim::{InputSignal, Params, Simulation};
use nalgebra::Vector3;

fn deviated(regulator: bool, degrees: f64) -> Params {
    let mut p = params(regulator);
    p.well.inclination = degrees.to_radians();
    p
}

fn outputs_trace(p: Params) -> Vec<drillsim::outputs::Outputs> {
    let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(50.0))]);
    let mut sim = Simulation::new(p, InputSignal::constant(420e3), speed).unwrap();
    (1..=1500)
        .map(|k| {
            sim.advance_to(k as f64 * 0.01).unwrap();
            *sim.outputs()
        })
        .collect()
}

#[test]
fn zero_inclination_is_bit_identical_to_the_vertical_model_whatever_the_well() {
    let vertical = outputs_trace(params(true));
    let mut p = params(true);
    p.well.mu_w = 0.6;
    p.well.delta = 0.2;
    p.well.m_ds = 55_000.0;
    p.well.stabilizer_radius = 0.2;
    assert_eq!(outputs_trace(p), vertical);
}

#[test]
fn stabilizer_friction_opposes_the_slip_on_the_disc_and_lies_inside_when_stuck() {
    for regulator in [false, true] {
        let p = deviated(regulator, 45.0);
        let (upper_bound, lower_bound) = stabilizer_friction_bounds(&p);
        assert!(upper_bound > 10e3 && lower_bound > 10e3);
        let r_s = p.well.stabilizer_radius;
        let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(40.0))]);
        let mut sim = Simulation::new(p, InputSignal::constant(380e3), speed).unwrap();
        let (mut slipping, mut stuck) = (0, 0);
        let mut capped = 0;
        for _ in 0..300_000 {
            let before = sim.solver_stats().capped;
            sim.step().unwrap();
            if sim.solver_stats().capped > before {
                // A solve stopped at its sweep cap (rare: at stick-slip transitions where
                // every velocity is ~1e-10 and the disc's direction is ill-conditioned)
                // meets the laws to about 1e-8 only: the 1e-6 direction check is not for it.
                capped += 1;
                continue;
            }
            let o = *sim.outputs();
            let b = sim
                .model()
                .body_velocities(&Vector3::from(sim.state().velocity));
            for (force, slip, bound) in [
                (
                    (o.stabilizer_upper_axial, o.stabilizer_upper_tangential),
                    (b.upper_axial, r_s * b.upper_angular),
                    upper_bound,
                ),
                (
                    (o.stabilizer_lower_axial, o.stabilizer_lower_tangential),
                    (b.bit_axial, r_s * b.bit_angular),
                    lower_bound,
                ),
            ] {
                let norm = force.0.hypot(force.1);
                let speed = slip.0.hypot(slip.1);
                assert!(
                    norm <= bound * (1.0 + 1e-12),
                    "outside the disc: {norm} vs {bound}"
                );
                if norm < bound * (1.0 - 1e-9) {
                    // Inside the disc: the stabilizer sticks.
                    stuck += 1;
                    assert!(speed < 1e-9, "inside the disc but slipping at {speed} m/s");
                } else if speed > 1e-6 {
                    slipping += 1;
                    let cross = (force.0 * slip.1 - force.1 * slip.0) / (norm * speed);
                    let dot = (force.0 * slip.0 + force.1 * slip.1) / (norm * speed);
                    assert!(
                        cross.abs() < 1e-6 && dot < -0.999_999,
                        "force {force:?} against slip {slip:?}"
                    );
                }
            }
        }
        assert!(
            capped < 1000,
            "DR={regulator}: {capped} capped solves in 300000 steps"
        );
        assert!(
            slipping > 1000 && stuck > 1000,
            "DR={regulator}: {slipping} slipping, {stuck} stuck"
        );
    }
}

#[test]
fn the_stationary_state_with_stabilizer_friction_is_the_analytic_one() {
    for regulator in [false, true] {
        // Started on it, it stays on it (short: unstable at 80 rpm).
        let mut sim = constant(deviated(regulator, 45.0), 380e3, rpm(80.0));
        let st = sim.stationary_now();
        assert!(st.stabilizer_upper.1 < -1e3 && st.stabilizer_lower.0 < 0.0);
        sim.advance_to(2.0).unwrap();
        let o = *sim.outputs();
        assert!(
            rel(o.bit_rop, st.rop) < 1e-8
                && rel(o.tob, st.tob()) < 1e-8
                && rel(o.surface_torque, st.pipe_torque) < 1e-8
        );
        assert!(rel(o.stabilizer_upper_axial, st.stabilizer_upper.0) < 1e-6);
        assert!(rel(o.stabilizer_lower_tangential, st.stabilizer_lower.1) < 1e-8);
        // Where stable, a disturbed run converges to it.
        let mut p = deviated(regulator, 45.0);
        p.string.d_ta = 350.0;
        let mut sim = constant(p, 375e3, rpm(160.0));
        sim.set_hookload(InputSignal::constant(380e3)).unwrap();
        sim.advance_to(60.0).unwrap();
        let st = sim.stationary_now();
        let o = *sim.outputs();
        assert!(
            rel(o.bit_rop, st.rop) < 1e-6,
            "DR={regulator}: ROP {} vs {}",
            o.bit_rop,
            st.rop
        );
        assert!(rel(o.tob, st.tob()) < 1e-6 && rel(o.surface_torque, st.pipe_torque) < 1e-6);
        assert!(rel(o.stabilizer_upper_axial, st.stabilizer_upper.0) < 1e-6);
        assert!(rel(o.stabilizer_lower_tangential, st.stabilizer_lower.1) < 1e-6);
    }
}

#[test]
fn friction_costs_rate_of_penetration_as_the_formula_says() {
    // Independent of the solver: the axial balance with the friction share V / |(V, r_s Omega)|.
    let p = deviated(false, 45.0);
    let sim = constant(p.clone(), 380e3, rpm(80.0));
    let st = sim.stationary_now();
    let (fu, fl) = stabilizer_friction_bounds(&p);
    let share = st.rop / st.rop.hypot(p.well.stabilizer_radius * st.speed);
    let bg = p.buoyancy() * 9.81;
    let ws = bg * (p.string.m_a + p.string.m_b - p.well.m_ds * (1.0 - p.well.inclination.cos()));
    let lhs = ws - 380e3;
    let rhs = st.wob() + p.string.d_a * st.rop + (fu + fl) * share;
    assert!(rel(rhs, lhs) < 1e-12, "{rhs} vs {lhs}");
}

#[test]
fn the_energy_balance_counts_the_stabilizers() {
    let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(50.0))]);
    let mut sim =
        Simulation::new(deviated(true, 45.0), InputSignal::constant(380e3), speed).unwrap();
    let mut worst: f64 = 0.0;
    for k in 1..=60 {
        sim.advance_to(k as f64).unwrap();
        let e = sim.energy();
        worst = worst.max(e.residual().abs() / e.input());
    }
    let e = sim.energy();
    assert!(worst < 1e-6, "residual {worst:e}");
    assert!(
        e.stabilizers > 0.1 * e.dissipated(),
        "stabilizers took {} of {}",
        e.stabilizers,
        e.dissipated()
    );
    let stats = sim.solver_stats();
    assert!(
        stats.capped * 100 < stats.steps,
        "{} of {} solves capped",
        stats.capped,
        stats.steps
    );
}
