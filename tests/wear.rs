//! Bit wear (`docs/model.md` 14): the wear flats grow with the friction work on them,
//! `d(l^2) = 2 k_w A dE_f / (n a)`. Checked against the two closed forms written from the
//! law and Detournay's stationary state (not from the code): a bit that turns on bottom
//! below the cutting threshold (constant friction power: `l^2` grows linearly in time), and
//! a bit that drills with its flats in full contact (`l` grows linearly, the depth of cut
//! falls linearly, and the footage to a flat length has a closed form); then the
//! bit-identity of `k_w = 0`, the state's round trip and the refusals.

mod common;
use common::*;
use drillsim::scenario::Scenario;
use drillsim::{Error, Simulation};

/// The whole string's buoyed weight, N.
fn weight(sim: &Simulation) -> f64 {
    sim.model().weight_upper + sim.model().weight_lower
}

#[test]
fn a_bit_polishing_the_rock_grows_its_flats_as_the_square_root_of_time() {
    // The benchmark model (no regulator), the bit on bottom under 20 kN, half its flats'
    // bound (n a l sigma = 40 kN): below the cutting threshold it does not penetrate, the
    // flats carry the whole weight and rub at the top drive's speed. Friction power
    // P = beta W Omega, constant while the flats grow.
    let mut p = params(false);
    p.bit.wear_coefficient = 2e-12;
    p.rock.abrasiveness = 2.5;
    let omega = rpm(90.0);
    let w_applied = 20e3;
    let probe = constant(p.clone(), 400e3, omega);
    let hookload = weight(&probe) - w_applied;
    let mut sim = constant(p.clone(), hookload, omega);
    assert!(
        sim.outputs().bit_rop.abs() < 1e-12,
        "the bit must rest axially"
    );
    let (n, a, l0) = (p.bit.blades as f64, p.bit.radius, p.bit.wearflat);
    let beta = p.rock.mu * p.bit.xi * a / 2.0;
    let power = beta * w_applied * omega;
    let t_end = 60.0;
    sim.advance_to(t_end).unwrap();
    let l = sim.state().wearflat;
    let expected = (l0 * l0 + 2.0 * p.bit.wear_coefficient * 2.5 * power * t_end / (n * a)).sqrt();
    assert!(l > 1.5 * l0, "the flats must grow visibly: {l}");
    // The bit stays below the threshold throughout (the flats' bound only grows).
    assert!(sim.outputs().depth_of_cut.abs() < 1e-12);
    assert!(
        rel(l, expected) < 1e-6,
        "l = {l} m, closed form {expected} m ({:.2e})",
        rel(l, expected)
    );
    assert_eq!(
        sim.outputs().wearflat,
        l,
        "bit.wearflat_current is the state's length"
    );
}

#[test]
fn drilling_with_full_flats_wears_them_linearly_and_drills_the_closed_form_footage() {
    // The benchmark model drilling steadily at 120 rpm (no stick-slip): flats in full
    // contact, W_f = sigma n a l, so dl/dt = k_w A beta sigma Omega. The bit's weight is
    // W_0 less the axial damping D_a V, so with V = n d Omega / (2 pi):
    //   d(l) = (W_0 - sigma n a l) / (n a zeta epsilon + D_a n Omega / (2 pi)),
    // and the footage from l_0 to l_1 is the integral of V dl / (dl/dt).
    let mut p = params(false);
    p.bit.wear_coefficient = 1e-13;
    let omega = rpm(120.0);
    let hookload = 420e3;
    let mut sim = constant(p.clone(), hookload, omega);
    let w0 = weight(&sim) - hookload;
    let (n, a, l0) = (p.bit.blades as f64, p.bit.radius, p.bit.wearflat);
    let (sigma, eps, zeta) = (p.rock.sigma, p.rock.epsilon, p.bit.zeta);
    let beta = p.rock.mu * p.bit.xi * a / 2.0;
    let rate = p.bit.wear_coefficient * beta * sigma * omega;
    let stiffness = n * a * zeta * eps + p.string.d_a * n * omega / (2.0 * std::f64::consts::PI);
    let depth = |l: f64| (w0 - sigma * n * a * l) / stiffness;
    assert!(
        rel(sim.outputs().depth_of_cut, depth(l0)) < 1e-9,
        "the stationary start"
    );
    let start = sim.outputs().bit_depth;
    let angle0 = sim.state().position[1];
    let t_end = 60.0;
    let (mut worst_angle, mut worst_time, mut worst_depth): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for k in 1..=60 {
        sim.advance_to(k as f64 * t_end / 60.0).unwrap();
        let l = sim.state().wearflat;
        // Per radian of the bit's turning the flats grow by k_w A beta sigma exactly...
        let turned = sim.state().position[1] - angle0;
        worst_angle = worst_angle.max(rel(l, l0 + p.bit.wear_coefficient * beta * sigma * turned));
        // ... and so per second by that times Omega, up to the bit's speed wobble: the slowly
        // changing load excites the torsional mode (+-1 % in bit speed by 60 s).
        worst_time = worst_time.max(rel(l, l0 + rate * sim.time()));
        worst_depth = worst_depth.max(rel(sim.outputs().depth_of_cut, depth(l)));
    }
    // The step's update `l^2 += 2 k_w A dE_f / (n a)` takes the power at the step's start
    // length: it falls short of the linear growth by (dl)^2 / (2 l) per step of growth dl,
    // (l_1 - l_0) dl / (2 l_0^2) = 3.7e-7 of l over this run (dl = 1.6e-9 m per step).
    let dl = rate * p.solver.step;
    let bound = 1.2 * (rate * t_end) * dl / (2.0 * l0 * l0);
    assert!(
        worst_angle < bound,
        "l against l_0 + k_w A beta sigma Phi_b: {worst_angle:.2e} (bound {bound:.2e})"
    );
    assert!(
        worst_time < 1e-3,
        "l against l_0 + rate t: {worst_time:.2e}"
    );
    assert!(
        worst_depth < 3e-3,
        "d against the closed form: {worst_depth:.2e}"
    );
    let l1 = sim.state().wearflat;
    assert!(l1 > 1.5 * l0);
    let footage = sim.outputs().bit_depth - start;
    let expected = n / (2.0 * std::f64::consts::PI * p.bit.wear_coefficient * beta * sigma)
        * (w0 * (l1 - l0) - sigma * n * a * (l1 * l1 - l0 * l0) / 2.0)
        / stiffness;
    assert!(
        rel(footage, expected) < 2e-3,
        "footage {footage} m, closed form {expected} m ({:.2e})",
        rel(footage, expected)
    );
    // The ledger stays closed (no energy is stored in the flats).
    let e = sim.energy();
    assert!(
        e.residual().abs() < 1e-9 * e.input().abs(),
        "residual {}",
        e.residual()
    );
}

#[test]
fn without_wear_the_abrasiveness_changes_nothing_and_the_flats_stay() {
    let p = params(true);
    let mut q = p.clone();
    q.rock.abrasiveness = 3.0;
    let (mut a, mut b) = (
        constant(p.clone(), 420e3, rpm(80.0)),
        constant(q, 420e3, rpm(80.0)),
    );
    for t in [1.0, 5.0, 20.0] {
        a.advance_to(t).unwrap();
        b.advance_to(t).unwrap();
        assert_eq!(a.outputs(), b.outputs(), "at {t} s");
        assert_eq!(a.state().wearflat, p.bit.wearflat);
    }
}

#[test]
fn a_worn_state_restores_its_flats_and_continues_identically() {
    let mut p = params(true);
    p.bit.wear_coefficient = 1e-13;
    let mut sim = constant(p, 420e3, rpm(80.0));
    sim.advance_to(5.0).unwrap();
    let saved = sim.state().clone();
    assert!(saved.wearflat > sim.params().bit.wearflat);
    sim.advance_to(10.0).unwrap();
    let after = *sim.outputs();
    let mut again = drillsim::Simulation::from_parts(sim.params().clone(), saved.clone()).unwrap();
    again.advance_to(10.0).unwrap();
    assert_eq!(again.outputs(), &after, "from_parts");
    sim.set_state(&saved).unwrap();
    sim.advance_to(10.0).unwrap();
    assert_eq!(sim.outputs(), &after, "set_state");
}

fn scenario_error(doc: &str) -> (String, String) {
    match Scenario::parse(doc).and_then(|s| s.validate().map(|_| s)) {
        Err(Error::Scenario { field, message }) => (field, message),
        other => panic!("{doc}: expected a scenario error, got {other:?}"),
    }
}

#[test]
fn bad_wear_input_and_rules_that_never_trigger_are_refused_by_name() {
    let cases = [
        (
            r#"{"parameters": {"bit.wear_coefficient": -1e-13}}"#,
            "parameters.bit.wear_coefficient",
            "",
        ),
        (
            r#"{"parameters": {"rock.abrasiveness": -1}}"#,
            "parameters.rock.abrasiveness",
            "",
        ),
        (
            r#"{"parameters": {"bit.wear_coefficient": 1e-13, "bit.wearflat": 0}}"#,
            "parameters.bit.wearflat",
            "sharp",
        ),
        (
            r#"{"stop": {"wearflat": 2e-3}}"#,
            "stop.wearflat",
            "never trigger",
        ),
        (
            r#"{"parameters": {"bit.wear_coefficient": 1e-13}, "stop": {"wearflat": 5e-4}}"#,
            "stop.wearflat",
            "exceed",
        ),
        (r#"{"stop": {"drilled": 0}}"#, "stop.drilled", "positive"),
        (
            r#"{"stop": {"rop_floor": -1}}"#,
            "stop.rop_floor",
            "positive",
        ),
        (
            r#"{"stop": {"rop_floor": 1e-3, "rop_window": 60}}"#,
            "stop.rop_window",
            "never complete",
        ),
        (
            r#"{"stop": {"rop_window": 10}}"#,
            "stop.rop_window",
            "no effect",
        ),
        (r#"{"stop": {"wearfalt": 1}}"#, "stop.wearfalt", "wearflat"),
        (r#"{"stop": 3}"#, "stop", "object"),
        (
            r#"{"parameters": {"formation": {"layers": [{"thickness": 1, "epsilon": 1e8, "sigma": 1e8, "mu": 0.5, "abrasiveness": -2}]}}}"#,
            "parameters.formation.layers[0].abrasiveness",
            "negative",
        ),
    ];
    for (doc, field, words) in cases {
        let (got, message) = scenario_error(doc);
        assert_eq!(got, field, "{doc}: {message}");
        assert!(message.contains(words), "{doc}: {message}");
    }
}
