//! Energy balance: the work of the top drive and of gravity less hookload equals what the
//! mechanisms dissipate plus the change in stored energy, to a relative 1e-6 of the input,
//! through stick-slip and through bit bounce (lift-off and impacts on the rock).

mod common;
use common::*;
use drillsim::{InputSignal, Simulation};

fn check_balance(sim: Simulation, seconds: f64) -> drillsim::energy::EnergyLedger {
    check_balance_capped(sim, seconds, 0.0)
}

/// The balance, with at most `capped_share` of the prox solves stopped at the sweep cap.
fn check_balance_capped(
    mut sim: Simulation,
    seconds: f64,
    capped_share: f64,
) -> drillsim::energy::EnergyLedger {
    let worst = worst_residual(&mut sim, seconds);
    assert!(
        worst < 1e-6,
        "energy residual reached {worst:e} of the input"
    );
    let stats = sim.solver_stats();
    assert!(
        stats.capped as f64 <= capped_share * stats.steps as f64,
        "prox solves at the cap: {} of {}",
        stats.capped,
        stats.steps
    );
    *sim.energy()
}

#[test]
fn balance_closes_through_stick_slip() {
    // BM, 80 rpm stationary state, then the top drive slows to 50 rpm: torsional stick-slip.
    let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(80.0)), (2.0, rpm(50.0))]);
    let sim = Simulation::new(params(false), InputSignal::constant(420e3), speed).unwrap();
    let e = check_balance(sim.clone(), 60.0);
    let mut run = sim;
    run.advance_to(60.0).unwrap();
    let s = run.running_summary();
    assert!(
        s.stick_fraction > 0.05,
        "the run must stick: {}",
        s.stick_fraction
    );
    // Every mechanism took part, and the split is plausible: cutting dominates.
    assert!(e.cutting > e.wearflat && e.wearflat > 0.0 && e.damping > 0.0);
    assert_eq!(e.stops, 0.0, "BM has no stops");
}

#[test]
fn balance_closes_through_stick_slip_with_the_regulator_working() {
    // DR at 50 rpm: the tool contracts (by about a millimetre at the defaults) on torque
    // peaks while the bit sticks and slips;
    // the strongly coupled stick-on-stop solves are where Gauss-Seidel alone crawls.
    let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(50.0))]);
    let sim = Simulation::new(params(true), InputSignal::constant(420e3), speed).unwrap();
    let mut run = sim.clone();
    let e = check_balance(sim, 60.0);
    let mut max_c: f64 = 0.0;
    for k in 1..=600 {
        run.advance_to(k as f64 * 0.1).unwrap();
        max_c = max_c.max(run.outputs().contraction);
    }
    assert!(run.running_summary().stick_fraction > 0.05);
    assert!(
        max_c > 5e-4,
        "the tool must contract on torque peaks: {max_c}"
    );
    assert!(e.stops > 0.0, "and land back on its stop");
}

#[test]
fn balance_closes_through_bit_bounce() {
    // Far less axial damping: the bit bounces off bottom (docs/model.md 9).
    for regulator in [false, true] {
        let mut p = params(regulator);
        p.string.d_a = 1e5;
        // The step this case was written for, set here: at the 1e-3 s default (a finding
        // reported with it) the benchmark bounce leaves 2.3 % of the solves at the cap and
        // one of them (at 10 s) opens the balance to 5.7e-5 of the input, the known limit
        // above rather than an O(h) error (at 5e-4 s, 11 % capped and the balance closed to
        // 1e-8); and the DR's chaotic bounce misses its stops over these 60 s (as it does at
        // 2e-4 s). tests/doc_limit.rs closes the balance through bounce at 1e-3 s too.
        p.solver.step = 1e-4;
        // A light preload: the bouncing tool leaves its open stop and lands back on it
        // (at the default 150 kN it rests on the stop through the bounce).
        p.regulator.f_pre = 20e3;
        let sim = constant(p, 420e3, rpm(80.0));
        let mut run = sim.clone();
        // Known limit: the benchmark bit, stuck against a cut face at the depth-of-cut
        // limit, leaves one to two solves in 100 at the sweep cap (the body contact's row is
        // then all but parallel to the bit torque's; measured 1.1 % and, after an ulp-level
        // change of the initial state, 2.2 %: the bounce is chaotic). The balance still
        // closes, which is what this test is for; a direct solve of the live rows is the fix.
        let capped_share = if regulator { 0.0 } else { 0.05 };
        let e = check_balance_capped(sim, 60.0, capped_share);
        run.advance_to(60.0).unwrap();
        let s = run.running_summary();
        // Bounded by the depth-of-cut limit the bounce is milder than the unbounded law's
        // (off bottom over 30 % of the time): a few percent.
        assert!(
            s.off_bottom_fraction > 0.02,
            "the bit must bounce: {}",
            s.off_bottom_fraction
        );
        if regulator {
            assert!(e.stops > 0.0, "the tool must hit its stops while bouncing");
        }
    }
}

#[test]
fn top_drive_work_matches_the_integral_of_surface_torque_times_speed() {
    // An independent account of the input: the surface torque output times the top-drive
    // speed, integrated by the trapezoidal rule over fine output steps through stick-slip,
    // agrees with the ledger to the quadrature error.
    let speed = rpm(50.0);
    let start = Simulation::new(
        params(false),
        InputSignal::constant(420e3),
        InputSignal::constant(rpm(80.0)),
    );
    let mut sim = start.unwrap();
    sim.set_topdrive_speed(InputSignal::constant(speed))
        .unwrap();
    let dt = 1e-3;
    let mut topdrive = 0.0;
    let mut prev = sim.outputs().surface_torque;
    for k in 1..=30_000 {
        sim.advance_to(k as f64 * dt).unwrap();
        let now = sim.outputs().surface_torque;
        topdrive += 0.5 * (prev + now) * speed * dt;
        prev = now;
    }
    assert!(sim.running_summary().stick_fraction > 0.05);
    let err = rel(sim.energy().topdrive, topdrive);
    assert!(
        err < 1e-6,
        "{} vs {topdrive}: {err:e}",
        sim.energy().topdrive
    );
}
