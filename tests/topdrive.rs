//! The top drive with inertia (`docs/model.md` 15): the PI speed controller against the
//! closed-form response of a motor to a load step (written from the ODE, not from the
//! step), the torque limit and its anti-windup, the stiff controller's convergence to the
//! ideal speed source, the energy ledger in every mode, the soft tuning against stick-slip,
//! and the refusals.

mod common;
use common::*;
use drillsim::inputs::InputSignal;
use drillsim::model::topdrive::{DriveMode, DriveState, TopDrive};
use drillsim::model::Params;
use drillsim::Simulation;

fn motor(kp: f64, ki: f64, torque_max: f64) -> TopDrive {
    TopDrive {
        mode: DriveMode::Controller,
        inertia: 800.0,
        kp,
        ki,
        torque_max,
    }
}

#[test]
fn the_pi_motor_answers_a_load_step_as_its_ode_says_to_first_order_in_the_step() {
    // J w' = kp e + ki x - L, x' = e = r - w: from equilibrium under L0, a step to L1 gives
    // J x'' + kp x' + ki x = L1, so e(t) = -A (alpha^2 + beta^2) / beta exp(-alpha t)
    // sin(beta t), A = (L0 - L1) / ki, alpha = kp / 2J, beta = sqrt(ki / J - alpha^2).
    let (kp, ki) = (2000.0, 40_000.0);
    let d = motor(kp, ki, 1e9);
    let (r, l0, l1) = (8.0, 5e3, 9e3);
    let alpha = kp / (2.0 * d.inertia);
    let beta = (ki / d.inertia - alpha * alpha).sqrt();
    let a = (l0 - l1) / ki;
    let exact =
        |t: f64| -a * (alpha * alpha + beta * beta) / beta * (-alpha * t).exp() * (beta * t).sin();
    let worst = |h: f64| {
        let mut s = d.start(r, l0).unwrap();
        let mut err: f64 = 0.0;
        let steps = (3.0 / h).round() as usize;
        for k in 1..=steps {
            s = d.step(&s, r, 0.0, l1, h);
            err = err.max(((r - s.speed) - exact(k as f64 * h)).abs());
        }
        err
    };
    let peak = a.abs() * (alpha * alpha + beta * beta) / beta;
    let (coarse, fine) = (worst(1e-3), worst(1e-4));
    assert!(coarse < 2e-2 * peak, "error {coarse} of a peak {peak}");
    let order = (coarse / fine).log10();
    assert!(
        (0.9..1.1).contains(&order),
        "order {order} (backward Euler: 1)"
    );
}

#[test]
fn at_its_limit_the_motor_gives_the_limit_and_the_integral_holds() {
    let d = motor(5e4, 1e5, 12e3);
    let s0 = d.start(5.0, 4e3).unwrap();
    let h = 1e-3;
    // A set point far above: the linear law asks for more than the limit.
    let s1 = d.step(&s0, 20.0, 0.0, 4e3, h);
    assert_eq!(s1.torque, 12e3);
    assert_eq!(s1.integral, s0.integral, "no windup while saturated");
    assert!(rel(s1.speed, 5.0 + h / d.inertia * (12e3 - 4e3)) < 1e-15);
    // Torque mode takes its command within the same limit.
    let t = TopDrive {
        mode: DriveMode::Torque,
        ..d
    };
    assert_eq!(
        t.step(&DriveState::default(), 0.0, -1e6, 0.0, h).torque,
        -12e3
    );
    // A load past the limit cannot be held at the start.
    let e = d.start(5.0, 13e3).unwrap_err().to_string();
    assert!(e.contains("topdrive.torque_max"), "{e}");
}

/// The BM at 80 rpm, its top drive as `set` makes it.
fn bm(set: impl Fn(&mut Params)) -> Params {
    let mut p = params(false);
    set(&mut p);
    p
}

#[test]
fn stiffer_gains_converge_to_the_ideal_speed_source() {
    // kp growing tenfold, ki = kp^2 / (4 J) (the motor's own loop critically damped): the
    // motor's speed error, and with it the stick-slip cycle, shrinks with 1 / kp. Compared
    // on the cycle's invariants over [100, 200] s (its extreme bit speeds; the cycle's phase,
    // set by round-off growing out of the unstable stationary state, is not one).
    let cycle = |p: Params| {
        let mut sim = constant(p, 420e3, rpm(80.0));
        sim.advance_to(100.0).unwrap();
        sim.set_window(100.0, 200.0);
        sim.advance_to(200.0).unwrap();
        let s = sim.summary();
        (s.max_bit_speed, s.min_bit_speed, s.severity)
    };
    let ideal = cycle(params(false));
    let mut errors = Vec::new();
    for kp in [1e4, 1e5, 1e6, 1e7] {
        let c = cycle(bm(|p| {
            p.topdrive.mode = 1;
            p.topdrive.kp = kp;
            p.topdrive.ki = kp * kp / (4.0 * p.topdrive.inertia);
            p.topdrive.torque_max = 1e6;
        }));
        errors.push((c.0 - ideal.0).abs() + (c.1 - ideal.1).abs() + (c.2 - ideal.2).abs());
    }
    eprintln!("cycle against the ideal source: {errors:?}");
    for w in errors.windows(2) {
        assert!(w[1] < 0.1 * w[0], "not converging: {errors:?}");
    }
    assert!(errors[3] < 1e-7, "{errors:?}");
}

/// The energy ledger's residual over a run, relative to the input.
fn residual(sim: &mut Simulation, t_end: f64) -> f64 {
    sim.advance_to(t_end).unwrap();
    let e = sim.energy();
    e.residual().abs() / e.input()
}

#[test]
fn the_ledger_books_the_motor_and_closes_in_every_mode() {
    for elements in [1, 4] {
        for mode in [0, 1, 2] {
            let p = bm(|p| {
                p.string.elements = elements;
                p.topdrive.mode = mode;
                p.topdrive.tuning = 1;
            });
            let mut sim = constant(p, 420e3, rpm(80.0));
            // Torque mode: the stationary torque with a slow swing on it.
            let t0 = sim.outputs().surface_torque;
            let swing: Vec<(f64, f64)> = (0..=30)
                .map(|k| (k as f64, t0 * (1.0 + 0.3 * (k as f64).sin())))
                .collect();
            sim.set_topdrive_torque(InputSignal::Table(swing)).unwrap();
            let r = residual(&mut sim, 30.0);
            eprintln!("N = {elements}, mode {mode}: residual {r:.2e} of the input");
            assert!(
                r < 1e-9,
                "N = {elements}, mode {mode}: residual {r:.2e} of the input"
            );
        }
    }
}

/// Stick fraction and severity of the BM over [100, 300] s at 80 rpm.
fn stick_slip(p: Params) -> (f64, f64) {
    let mut sim = constant(p, 420e3, rpm(80.0));
    sim.advance_to(100.0).unwrap();
    sim.set_window(100.0, 300.0);
    sim.advance_to(300.0).unwrap();
    let s = sim.summary();
    (s.stick_fraction, s.severity)
}

#[test]
fn the_soft_drive_takes_out_the_stick_slip_the_stiff_one_keeps() {
    for elements in [1, 20] {
        let with = |mode: i32, tuning: i32, kp: f64| {
            stick_slip(bm(|p| {
                p.string.elements = elements;
                p.topdrive.mode = mode;
                p.topdrive.tuning = tuning;
                p.topdrive.kp = kp;
                p.topdrive.ki = 4375.0;
            }))
        };
        let ideal = with(0, 0, 0.0);
        let stiff = {
            let p = bm(|p| {
                p.string.elements = elements;
                p.topdrive.mode = 1;
            });
            stick_slip(p)
        };
        let soft = with(1, 1, 0.0);
        let soft_x3 = with(1, 0, 1000.0);
        eprintln!(
            "N = {elements}: ideal {ideal:?} stiff {stiff:?} soft {soft:?} 3.4 Z {soft_x3:?}"
        );
        assert!(ideal.0 > 0.1 && stiff.0 > 0.1, "the stiff drive sticks");
        assert!(soft.0 < 0.5 * stiff.0, "the soft drive sticks less");
        assert!(
            soft_x3.0 == 0.0 && soft_x3.1 < 0.3,
            "kp 3.4 Z removes stick-slip"
        );
    }
}

#[test]
fn bad_top_drives_are_refused_by_name() {
    let refused = |set: &dyn Fn(&mut Params), field: &str| {
        let mut p = params(false);
        p.topdrive.mode = 1;
        set(&mut p);
        let e = Simulation::new(
            p,
            InputSignal::constant(420e3),
            InputSignal::constant(rpm(80.0)),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains(field), "{field}: {e}");
    };
    refused(&|p| p.topdrive.inertia = -1.0, "topdrive.inertia");
    refused(&|p| p.topdrive.inertia = 0.0, "topdrive.inertia");
    refused(&|p| p.topdrive.torque_max = 0.0, "topdrive.torque_max");
    refused(&|p| p.topdrive.kp = f64::NAN, "topdrive.kp");
    refused(&|p| p.topdrive.ki = f64::NAN, "topdrive.ki");
    refused(&|p| p.topdrive.ki = 0.0, "topdrive.ki");
    refused(&|p| p.topdrive.mode = 7, "topdrive.mode");
    refused(&|p| p.topdrive.tuning = 3, "topdrive.tuning");
    refused(&|p| p.topdrive.torque_max = 100.0, "topdrive.torque_max");
    // Too light for the step: the explicit coupling's bound k h^2 (N = 100: 2.5e-3).
    refused(
        &|p| {
            p.string.elements = 100;
            p.topdrive.inertia = 1e-3;
        },
        "topdrive.inertia",
    );
    refused(&|p| p.topdrive.ki = 1e-310, "topdrive.ki");
    let mut p = params(false);
    p.topdrive.mode = 2;
    let mut sim = Simulation::new(
        p,
        InputSignal::constant(420e3),
        InputSignal::constant(rpm(80.0)),
    )
    .unwrap();
    let e = sim
        .set_topdrive_torque(InputSignal::constant(f64::NAN))
        .unwrap_err()
        .to_string();
    assert!(e.contains("topdrive.torque"), "{e}");
    // A runaway motor: far more torque than the string takes.
    let mut p = params(false);
    p.topdrive.mode = 2;
    p.topdrive.torque_max = 1e7;
    let mut sim = Simulation::new(
        p,
        InputSignal::constant(420e3),
        InputSignal::constant(rpm(80.0)),
    )
    .unwrap();
    sim.set_topdrive_torque(InputSignal::constant(1e7)).unwrap();
    let e = sim.advance_to(30.0).unwrap_err().to_string();
    assert!(
        e.contains("topdrive.torque") && e.contains("1000 rad/s"),
        "{e}"
    );
    assert!(
        sim.state().drive.speed.abs() <= 1e3,
        "the state before the step is kept"
    );
}

/// An outside PI speed controller driving `torque` mode, its torque held over each
/// communication step `big_h` (an explicit coupling): the largest speed error over
/// [20, 60] s, rad/s, or infinity once the run has diverged.
fn outside_pi(kp: f64, ki: f64, big_h: f64) -> f64 {
    let mut p = params(false);
    p.topdrive.mode = 2;
    p.topdrive.torque_max = 1e6;
    let r = rpm(80.0);
    let mut sim = constant(p, 420e3, r);
    let mut integral = sim.outputs().surface_torque / ki;
    let mut worst: f64 = 0.0;
    let steps = (60.0 / big_h).round() as usize;
    for k in 0..steps {
        let e = r - sim.outputs().pipe.speed_top;
        integral += big_h * e;
        sim.set_topdrive_torque(InputSignal::constant(kp * e + ki * integral))
            .unwrap();
        if sim.advance_to((k + 1) as f64 * big_h).is_err() {
            return f64::INFINITY;
        }
        if (k + 1) as f64 * big_h >= 20.0 {
            worst = worst.max(e.abs());
        }
        if !(worst < 1e3) {
            return f64::INFINITY;
        }
    }
    worst
}

#[test]
fn an_explicit_coupling_is_stable_below_two_inertias_over_the_gain() {
    // The outside loop samples the motor's speed and holds its torque: on the motor alone
    // w_k+1 = w_k + H/J (kp e_k + ...), stable for kp H / J < 2 (the integral's share is
    // small at these gains). With J = 1000 kg m2 and kp = 1e4: H < 0.2 s. Measured with
    // the string: bounded (0.22 rad/s) to 0.16 s, diverging from 0.18 s.
    let (kp, ki) = (1e4, 2e4);
    let bound = 2.0 * 1000.0 / kp;
    let (inside, outside) = (
        outside_pi(kp, ki, 0.8 * bound),
        outside_pi(kp, ki, 1.25 * bound),
    );
    eprintln!(
        "speed error at H = {:.3} s: {inside:.3e}; at {:.3} s: {outside:.3e}",
        0.8 * bound,
        1.25 * bound
    );
    assert!(inside < 2.0, "stable inside the bound: {inside}");
    assert!(outside > 50.0, "unstable past it: {outside}");
}

#[test]
fn a_motor_state_restores_and_continues_identically() {
    // The motor's speed, integral and torque, and the torque input, are the FMU state's.
    for mode in [1, 2] {
        let p = bm(|p| {
            p.topdrive.mode = mode;
            p.topdrive.tuning = 1;
        });
        let mut sim = constant(p, 420e3, rpm(80.0));
        let t0 = sim.outputs().surface_torque;
        let swing: Vec<(f64, f64)> = (0..=20)
            .map(|k| (k as f64, t0 * (1.0 + 0.2 * (k as f64).cos())))
            .collect();
        sim.set_topdrive_torque(InputSignal::Table(swing)).unwrap();
        sim.advance_to(6.0).unwrap();
        let saved = sim.state().clone();
        assert!(
            saved.drive.speed != rpm(80.0),
            "mode {mode}: the motor has moved"
        );
        sim.advance_to(12.0).unwrap();
        let after = *sim.outputs();
        let mut again = Simulation::from_parts(sim.params().clone(), saved.clone()).unwrap();
        again.advance_to(12.0).unwrap();
        assert_eq!(again.outputs(), &after, "mode {mode}: from_parts");
        sim.set_state(&saved).unwrap();
        sim.advance_to(12.0).unwrap();
        assert_eq!(sim.outputs(), &after, "mode {mode}: set_state");
        assert_eq!(
            after.pipe.speed_top,
            sim.state().drive.speed,
            "pipe.speed_top is the motor's"
        );
        assert_eq!(after.motor_torque, sim.state().drive.torque);
    }
}

#[test]
fn enumerations_are_set_by_their_item_names_too() {
    use drillsim::scenario::Scenario;
    let by_name = Scenario::parse(r#"{"parameters": {"topdrive.mode": "controller", "topdrive.tuning": "soft", "bit.profile": "parabola"}}"#).unwrap();
    let by_value = Scenario::parse(
        r#"{"parameters": {"topdrive.mode": 1, "topdrive.tuning": 1, "bit.profile": 2}}"#,
    )
    .unwrap();
    assert_eq!(by_name.params, by_value.params);
    let e = Scenario::parse(r#"{"parameters": {"topdrive.mode": "fast"}}"#)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("parameters.topdrive.mode") && e.contains("1 (controller)"),
        "{e}"
    );
}
