//! The work-precision study's data path (`drillsim_cli::study::work_precision`) against two
//! properties of the Moreau-Jean midpoint step in steady drilling: it is first order (the
//! smooth forces are taken at the step's start velocity, so the scheme is not the
//! second-order midpoint rule), and its discrete stationary state is the continuous one
//! (a run that starts on it stays on it at any step).

use drillsim::scenario::Scenario;
use drillsim::InputSignal;
use drillsim_cli::study::work_precision::{richardson_order, run_point, Case, Regime, CASES};

fn steady_cases() -> impl Iterator<Item = Case> {
    CASES.into_iter().filter(|c| c.regime == Regime::Steady)
}

/// Average ROP and efficiency over the steady window (the transient after the speed ramp)
/// at h, h/2, h/4: the Richardson estimate of the order is 1 within 0.15.
#[test]
fn steady_averages_converge_at_first_order() {
    let base = Scenario::default();
    for case in steady_cases() {
        let runs: Vec<_> = [1e-3, 5e-4, 2.5e-4]
            .iter()
            .map(|&h| run_point(&base, &case, h).unwrap().summary)
            .collect();
        let rop = richardson_order(2.0, [0, 1, 2].map(|k| runs[k].avg_rop)).unwrap();
        let eff = richardson_order(2.0, [0, 1, 2].map(|k| runs[k].efficiency)).unwrap();
        for (name, p) in [("average ROP", rop), ("efficiency", eff)] {
            assert!(
                (p - 1.0).abs() < 0.15,
                "{}: observed order of {name} {p:.3}, expected 1",
                case.label()
            );
        }
    }
}

/// Started on the stationary state at the steady case's damping and speed, the averages
/// are the same at 1e-2 s and 1e-4 s to a part in 1e9: the steady error of the study is
/// the transient's only.
#[test]
fn stationary_state_does_not_depend_on_the_step() {
    for regulator in [false, true] {
        let at = |h: f64| {
            let mut sc = Scenario::default();
            sc.params.regulator.enabled = regulator;
            sc.params.string.d_ta = drillsim_cli::study::work_precision::STEADY_DAMPING;
            sc.params.solver.step = h;
            sc.topdrive_speed = InputSignal::constant(
                drillsim_cli::study::work_precision::STEADY_RPM * std::f64::consts::PI / 30.0,
            );
            let mut sim = sc.build().unwrap();
            sim.advance_to(5.0).unwrap();
            sim.summary()
        };
        let (coarse, fine) = (at(1e-2), at(1e-4));
        assert!(fine.avg_rop > 0.0 && fine.stick_fraction == 0.0);
        for (name, a, b) in [
            ("average ROP", coarse.avg_rop, fine.avg_rop),
            ("efficiency", coarse.efficiency, fine.efficiency),
        ] {
            assert!(
                ((a - b) / b).abs() < 1e-9,
                "regulator {regulator}: {name} {a} at 1e-2 s, {b} at 1e-4 s"
            );
        }
    }
}

/// The BM's grown stick-slip at 80 rpm is a periodic cycle, so averages over whole cycles
/// do not depend on how many cycles the window holds: the whole-cycle window's first half
/// and the whole agree in ROP, efficiency and stick fraction to within what a window's
/// ends, each on a stick to within a step, can move (a step's share of the half window).
/// A window of a fixed length over the same run cuts a part cycle that changes with the
/// window's length: its halves differ in ROP by hundreds of times more, the part cycle's
/// error that the study took for the step's.
#[test]
fn whole_cycle_windows_of_the_periodic_cycle_do_not_depend_on_their_length() {
    let base = Scenario::default();
    let case = CASES
        .into_iter()
        .find(|c| c.regime == Regime::StickSlip && !c.regulator)
        .unwrap();
    let step = 1e-3;
    let p = run_point(&base, &case, step).unwrap();
    let (start, end) = case.window();
    assert!(p.whole_cycles, "the BM sticks within the wait");
    assert!(
        p.window.0 >= start && p.window.0 < start + 10.0,
        "{:?}",
        p.window
    );
    assert!(
        p.window.1 >= end && p.window.1 < end + 10.0,
        "{:?}",
        p.window
    );
    // The cycle's period, about 3.06 s, in the window's about 120 s.
    let period = (p.window.1 - p.window.0) / f64::from(p.cycles);
    assert!(
        (period - 3.06).abs() < 0.05,
        "{} cycles, {period} s each",
        p.cycles
    );
    let whole = [p.first_half, p.summary].map(|s| [s.avg_rop, s.efficiency, s.stick_fraction]);
    // The same run's averages over fixed lengths from the same opening.
    let mut sim = case.scenario(&base, step).build().unwrap();
    sim.advance_to(p.window.0).unwrap();
    sim.set_window(p.window.0, f64::INFINITY);
    sim.advance_to(p.window.0 + 0.5 * (end - start)).unwrap();
    let half = sim.summary();
    sim.advance_to(p.window.0 + (end - start)).unwrap();
    let full = sim.summary();
    let fixed = [half, full].map(|s| [s.avg_rop, s.efficiency, s.stick_fraction]);
    // Each end falls on a stick to within a step, a change of at most about one step's
    // share of the half window in every average.
    let bound = step / (0.5 * (end - start));
    for (k, name) in ["average ROP", "efficiency", "stick fraction"]
        .iter()
        .enumerate()
    {
        // Relative for ROP and efficiency, absolute for the stick fraction (as the study).
        let change = |w: [[f64; 3]; 2]| {
            let d = (w[0][k] - w[1][k]).abs();
            if k == 2 {
                d
            } else {
                d / w[1][k]
            }
        };
        let (c_whole, c_fixed) = (change(whole), change(fixed));
        assert!(
            c_whole < bound,
            "{name}: whole cycles change by {c_whole:.2e}"
        );
        // ROP is what a part cycle moves most (the bit drills only while it slips).
        assert!(
            k > 0 || c_fixed > 100.0 * c_whole,
            "{name}: fixed windows change by {c_fixed:.2e}, whole cycles by {c_whole:.2e}"
        );
    }
}

/// The DR's bit re-sticks a few milliseconds apart as it comes to rest (at 40 rpm): those
/// are one stick phase, not cycles. The study's whole-cycle windows count a cycle per
/// stick after a slip of at least `MIN_SLIP`: about one per 3.2 s period (the grown
/// cycle's, from the reference run's table), where every stick event would make it one
/// per 1.9 s at 1e-3 s.
#[test]
fn a_stick_phase_that_chatters_is_one_cycle() {
    let base = Scenario::default();
    let case = CASES
        .into_iter()
        .find(|c| c.regime == Regime::StickSlip && c.regulator)
        .unwrap();
    let p = run_point(&base, &case, 1e-3).unwrap();
    assert!(p.whole_cycles);
    let period = (p.window.1 - p.window.0) / f64::from(p.cycles);
    assert!(
        (2.8..3.6).contains(&period),
        "{} cycles in {:.1} s: {period:.2} s each",
        p.cycles,
        p.window.1 - p.window.0
    );
}
