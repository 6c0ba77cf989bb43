//! The depth-of-cut limit (`docs/model.md` 11): a bounded, passive bit. In bit bounce, after a
//! hookload drop, with a light regulator damper and in layered rock the depth of cut never
//! passes `d_max` by more than the stated bound, the cutting work is positive, the MSE is
//! above zero and the energy balance closes; where the depth of cut stays below the limit
//! the limit changes nothing.
//!
//! The stated bound: `d - d_max <= h * V_OVERSHOOT` at every step midpoint, O(h). The body
//! contact uses the exact gap rate (the least secant of the rock over the blade's reach in
//! the step) and acts on the step that would carry the next midpoint past the limit, so the
//! scheme itself leaves only round-off; the bound is what is promised.

mod common;
use common::*;
use drillsim::{InputSignal, Params, Simulation};

/// Overshoot rate of the stated bound `d - d_max <= h V_OVERSHOOT`, m/s: a hundredth of
/// the bit's axial speed when it lands in bit bounce (about 1 m/s).
const V_OVERSHOOT: f64 = 0.01;

struct Run {
    max_overshoot: f64,
    limited_steps: u64,
    off_bottom_fraction: f64,
    doc_limited_fraction: f64,
    cutting_work: f64,
    mse: f64,
    energy_residual: f64,
}

/// Steps `sim` for `seconds`, watching the depth of cut at every step's midpoint.
fn watch(mut sim: Simulation, seconds: f64) -> Run {
    let d_max = sim.params().bit.doc_limit;
    let mut run = Run {
        max_overshoot: f64::NEG_INFINITY,
        limited_steps: 0,
        off_bottom_fraction: 0.0,
        doc_limited_fraction: 0.0,
        cutting_work: 0.0,
        mse: 0.0,
        energy_residual: 0.0,
    };
    while sim.time() < seconds {
        sim.step().unwrap();
        let o = sim.outputs();
        run.max_overshoot = run.max_overshoot.max(o.depth_of_cut - d_max);
        run.limited_steps += o.doc_limited as u64;
    }
    let s = sim.running_summary();
    let e = sim.energy();
    run.off_bottom_fraction = s.off_bottom_fraction;
    run.doc_limited_fraction = s.doc_limited_fraction;
    run.cutting_work = e.cutting;
    run.mse = s.mse.expect("the bit drilled");
    run.energy_residual = e.residual().abs() / e.input().abs();
    // Known limit: a bit stuck against a cut face at the limit can leave a rare solve at
    // the sweep cap (see tests/energy.rs); allow one in a thousand, and say how many.
    let stats = sim.solver_stats();
    eprintln!(
        "  prox solves at the cap: {} of {}",
        stats.capped, stats.steps
    );
    assert!(
        stats.capped * 1000 <= stats.steps,
        "{} capped solves",
        stats.capped
    );
    run
}

fn check(name: &str, run: &Run, h: f64) {
    eprintln!(
        "{name} h={h:e}: overshoot {:.3e} m (bound {:.1e}), off bottom {:.3}, limited {:.4}, \
         cutting work {:.4e} J, MSE {:.4e} Pa, energy residual {:.2e}",
        run.max_overshoot,
        h * V_OVERSHOOT,
        run.off_bottom_fraction,
        run.doc_limited_fraction,
        run.cutting_work,
        run.mse,
        run.energy_residual
    );
    assert!(
        run.max_overshoot <= h * V_OVERSHOOT,
        "{name}: d - d_max reached {:e} m",
        run.max_overshoot
    );
    assert!(
        run.cutting_work > 0.0,
        "{name}: cutting work {}",
        run.cutting_work
    );
    assert!(run.mse > 0.0, "{name}: MSE {}", run.mse);
    assert!(
        run.energy_residual < 1e-6,
        "{name}: {:e}",
        run.energy_residual
    );
}

fn with_step(mut p: Params, h: f64) -> Params {
    p.solver.step = h;
    p
}

#[test]
fn bit_bounce_with_the_defaults_stays_within_the_bound() {
    // Without the limit the DR bounces off bottom over all of 370-410 kN; with it the bit
    // still bounces at the lower hookloads, and reaches the limit there.
    let mut bounced = 0;
    for h0 in [370e3, 380e3, 390e3, 400e3, 410e3] {
        for h in [1e-3, 2e-4, 1e-4] {
            let run = watch(constant(with_step(params(true), h), h0, rpm(80.0)), 20.0);
            check(&format!("DR {} kN", h0 / 1e3), &run, h);
            if run.off_bottom_fraction > 0.02 && run.limited_steps > 0 {
                bounced += 1;
            }
        }
    }
    assert!(
        bounced >= 4,
        "bit bounce must reach the limit: {bounced} runs"
    );
}

#[test]
fn a_hookload_step_from_420_to_300_kn_stays_within_the_bound() {
    for regulator in [false, true] {
        for h in [1e-3, 2e-4, 1e-4] {
            let hookload = InputSignal::Table(vec![(0.0, 420e3), (2.0, 420e3), (2.01, 300e3)]);
            let sim = Simulation::new(
                with_step(params(regulator), h),
                hookload,
                InputSignal::constant(rpm(80.0)),
            )
            .unwrap();
            let run = watch(sim, 12.0);
            check(&format!("step 420->300 kN, DR={regulator}"), &run, h);
            assert!(
                run.limited_steps > 0,
                "the drop must drive the bit to the limit"
            );
        }
    }
}

#[test]
fn a_light_regulator_damper_stays_within_the_bound() {
    for h in [1e-3, 2e-4, 1e-4, 5e-5] {
        let mut p = with_step(params(true), h);
        p.regulator.d = 5e3;
        let run = watch(constant(p, 400e3, rpm(80.0)), 20.0);
        check("DR, D_b = 5e3 N s/m", &run, h);
        assert!(run.limited_steps > 0);
    }
}

#[test]
fn layered_rock_stays_within_the_bound() {
    // Soft and hard layers (paper 001 Table 1) a quarter of the bit's height thick, so
    // that the bit drills through several boundaries in the run.
    let layer = |t: f64, e: f64, mu: f64| {
        format!(r#"{{"thickness": {t}, "epsilon": {e}, "sigma": {e}, "mu": {mu}}}"#)
    };
    let mut limited = 0;
    for h in [1e-3, 1e-4] {
        for (regulator, hookload) in [(false, 370e3), (true, 370e3), (true, 400e3)] {
            let mut p = with_step(params(regulator), h);
            let b = 0.25 * p.bit.height;
            p.formation = format!(
                r#"{{"top": -0.03, "repeat": true, "layers": [{}, {}]}}"#,
                layer(b, 150e6, 0.75),
                layer(b, 200e6, 1.0)
            );
            let run = watch(constant(p, hookload, rpm(80.0)), 20.0);
            check(
                &format!(
                    "layers H = b/4, DR={regulator} {} kN, h = {h:e} s",
                    hookload / 1e3
                ),
                &run,
                h,
            );
            limited += (run.limited_steps > 0) as u32;
        }
    }
    assert!(limited > 0, "some layered run must reach the limit");
}

/// Every output at every 10 ms of `seconds`, with the limit at `doc_limit`.
fn trace(
    mut p: Params,
    doc_limit: f64,
    hookload: f64,
    speed: InputSignal,
    seconds: f64,
) -> Vec<[f64; 9]> {
    p.bit.doc_limit = doc_limit;
    let mut sim = Simulation::new(p, InputSignal::constant(hookload), speed).unwrap();
    let mut out = vec![];
    for k in 1..=(seconds * 100.0).round() as usize {
        sim.advance_to(k as f64 * 0.01).unwrap();
        let o = sim.outputs();
        assert!(!o.doc_limited, "this run must stay below the limit");
        out.push([
            o.bit_depth,
            o.bit_rop,
            o.bit_speed,
            o.wob,
            o.tob,
            o.depth_of_cut,
            o.contraction,
            o.surface_torque,
            sim.energy().dissipated(),
        ]);
    }
    out
}

#[test]
fn below_the_limit_nothing_changes() {
    // Stationary drilling (DR at 420 and 440 kN), and torsional stick-slip (BM at 420 kN,
    // 80 rpm then 50): the same runs with the limit out of reach (1 m) agree to 1e-12.
    let cases: Vec<(bool, f64, InputSignal)> = vec![
        (true, 420e3, InputSignal::constant(rpm(80.0))),
        (true, 440e3, InputSignal::constant(rpm(80.0))),
        (
            false,
            420e3,
            InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(80.0)), (2.0, rpm(50.0))]),
        ),
    ];
    for (regulator, hookload, speed) in cases {
        let limited = trace(params(regulator), 5e-3, hookload, speed.clone(), 10.0);
        let free = trace(params(regulator), 1.0, hookload, speed, 10.0);
        let mut worst: f64 = 0.0;
        for (a, b) in limited.iter().zip(&free) {
            for (x, y) in a.iter().zip(b) {
                worst = worst.max((x - y).abs() / y.abs().max(1e-3));
            }
        }
        eprintln!(
            "DR={regulator} {} kN: largest relative difference {worst:e}",
            hookload / 1e3
        );
        assert!(worst <= 1e-12, "DR={regulator}: {worst:e}");
    }
}

#[test]
fn the_limit_saturates_cutting_and_carries_the_rest_on_the_body() {
    // After a drop to 200 kN (stationary depth of cut 5.9 mm unbounded) the bit presses
    // harder than the cutters at d_max can take: while limited and cutting, W_c is the
    // saturated n a zeta eps d_max, the flats carry at most their bound and the body the
    // rest, each with the friction torque beta times its force.
    let p = params(false);
    let hookload = InputSignal::Table(vec![(0.0, 420e3), (1.0, 420e3), (1.01, 200e3)]);
    let mut sim = Simulation::new(p.clone(), hookload, InputSignal::constant(rpm(80.0))).unwrap();
    let (n, a) = (p.bit.blades as f64, p.bit.radius);
    let saturated = n * a * p.bit.zeta * p.rock.epsilon * p.bit.doc_limit;
    let wearflat_bound = n * a * p.bit.wearflat * p.rock.sigma;
    let beta = 0.5 * a * p.bit.xi * p.rock.mu;
    let mut carried = 0;
    while sim.time() < 8.0 {
        sim.step().unwrap();
        let o = *sim.outputs();
        if o.depth_of_cut >= p.bit.doc_limit {
            assert!(o.doc_limited);
            assert!(
                rel(o.wob_cutting, saturated) < 1e-12,
                "{} vs {saturated}",
                o.wob_cutting
            );
            assert!(o.wob_contact <= wearflat_bound * (1.0 + 1e-12));
            assert!(o.tob_friction.abs() <= beta * o.wob_contact * (1.0 + 1e-9));
            if o.wob_body > 0.5 * wearflat_bound && o.bit_speed > 0.0 {
                carried += 1;
                assert!(rel(o.tob_friction, beta * o.wob_contact) < 1e-9);
                // The body's torque: its friction less its normal's torque on the rock's
                // slope, which a slope of at most the ramp's bounds.
                let body_friction = beta * o.wob_body;
                assert!(o.tob_body <= body_friction + p.bit.body_ramp * o.wob_body);
                assert!(o.tob_body >= body_friction - 0.01 * o.wob_body);
            }
        } else if !o.doc_limited {
            assert!(o.wob_contact <= wearflat_bound * (1.0 + 1e-12));
        }
    }
    assert!(
        carried > 100,
        "the body must carry the weight: {carried} steps"
    );
}
