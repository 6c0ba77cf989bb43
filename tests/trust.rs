//! Results that say when they cannot be trusted (`driver::trust`): each warning where a
//! run shows its cause, none on a settled run, and the regime and warnings in the summary
//! and the sweep rows.

use drillsim::scenario::Scenario;

fn run(doc: &str) -> drillsim::driver::RunReport {
    let sc = Scenario::parse(doc).unwrap();
    sc.validate().unwrap();
    drillsim::driver::run_with(&sc, |_, _| Ok(())).unwrap()
}

fn has(r: &drillsim::driver::RunReport, part: &str) -> bool {
    r.warnings.iter().any(|w| w.contains(part))
}

#[test]
fn a_settled_stick_slip_window_carries_no_warning() {
    // The BM's stick-slip cycle (about 3 s) over [100, 300] s: 66 whole cycles.
    let r = run(
        r#"{"duration": 300, "window": [100, 300], "output_interval": 0.1, "parameters": {"regulator.enabled": false}}"#,
    );
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    assert!(r.summary.stick_fraction > 0.1);
}

#[test]
fn a_window_over_the_start_up_transient_is_not_settled() {
    // The default scenario: the DR from its stationary state, measured from t = 0 while
    // its oscillation grows (severity over the first half a fraction of the whole's).
    let r = run("{}");
    assert!(has(&r, "not settled"), "{:?}", r.warnings);
}

#[test]
fn a_bit_that_never_lands_and_an_unconverged_solve_are_reported() {
    // A hookload above the string's weight (553 kN): the bit hangs off bottom.
    let r = run(r#"{"duration": 10, "inputs": {"hookload": 600e3}}"#);
    assert!(has(&r, "off bottom 100.0 %"), "{:?}", r.warnings);
    // One Gauss-Seidel sweep per step in a 45 degree well: the disc friction rows of the
    // stabilizers need more; the share of capped steps is reported.
    let r = run(
        r#"{"duration": 5, "parameters": {"well.inclination": 0.785, "solver.max_iterations": 1}}"#,
    );
    assert!(has(&r, "sweep cap"), "{:?}", r.warnings);
}

#[test]
fn the_thresholds_hold_on_made_up_measures() {
    use drillsim::driver::trust::{warnings, DRIFT, SPEED_MULTIPLE};
    use drillsim::sim::SolverStats;
    let base = run(r#"{"duration": 300, "window": [100, 300], "output_interval": 0.5, "parameters": {"regulator.enabled": false}}"#).summary;
    let stats = SolverStats {
        steps: 1000,
        sweeps: 5000,
        capped: 0,
    };
    assert!(warnings(&base, Some(&base), stats).is_empty());
    let mut s = base;
    s.jammed_fraction = 0.01;
    assert!(warnings(&s, None, stats)[0].contains("jammed 1.0 %"));
    let mut s = base;
    s.max_bit_speed = 1.01 * SPEED_MULTIPLE * s.mean_topdrive_speed;
    assert!(warnings(&s, None, stats)[0].contains("times the top drive's mean"));
    let mut half = base;
    half.avg_rop *= 1.0 + 0.9 * DRIFT;
    assert!(
        warnings(&base, Some(&half), stats).is_empty(),
        "within the drift"
    );
    half.avg_rop = base.avg_rop * (1.0 + 1.1 * DRIFT);
    assert!(warnings(&base, Some(&half), stats)[0].contains("not settled"));
    let capped = SolverStats {
        steps: 1000,
        sweeps: 5000,
        capped: 2,
    };
    assert!(warnings(&base, None, capped)[0].contains("0.20 %"));
}

#[test]
fn the_summary_and_a_sweep_row_carry_regime_and_warnings() {
    let sc = Scenario::parse(r#"{"duration": 10, "inputs": {"hookload": 600e3}}"#).unwrap();
    let r = drillsim::driver::run_with(&sc, |_, _| Ok(())).unwrap();
    let v = drillsim_cli::cli::summary::summary_json(&r);
    assert_eq!(v["regime"], "off bottom");
    assert!(v["warnings"][0].as_str().unwrap().contains("off bottom"));
    let cases = drillsim_cli::study::sweep::expand(
        &sc,
        &[drillsim_cli::study::sweep::Vary::parse("hookload=590e3,600e3").unwrap()],
    )
    .unwrap();
    let results = drillsim_cli::study::sweep::run(&cases, true);
    let mut out = Vec::new();
    drillsim_cli::study::sweep::write_csv(&mut out, &cases, &results).unwrap();
    let text = String::from_utf8(out).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert!(
        header.ends_with(&["regime", "warnings", "error"]),
        "{header:?}"
    );
    assert!(
        text.lines()
            .nth(1)
            .unwrap()
            .contains("\"the bit is off bottom"),
        "{text}"
    );
}
