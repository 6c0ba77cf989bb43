//! The applied weight as an input (`wob`): the hookload follows as the string's buoyed
//! weight less it, `H = W_s - W_0`, with `W_s = (1 - rho_mud / rho_steel) (M_a + M_b) g`
//! in a vertical well (written here from docs/model.md 2, not from the code), and the axial
//! components in an inclined one.

use drillsim::scenario::Scenario;
use drillsim::Error;

fn summary(doc: &str) -> drillsim::measures::Summary {
    let sc = Scenario::parse(doc).unwrap();
    sc.validate().unwrap();
    drillsim::driver::run_with(&sc, |_, _| Ok(()))
        .unwrap()
        .summary
}

#[test]
fn a_weight_on_bit_runs_as_the_hookload_it_implies() {
    let p = drillsim::Params::default();
    let ws = (1.0 - p.mud_density / p.string.steel_density) * (p.string.m_a + p.string.m_b) * 9.81;
    let w0 = 150e3;
    let by_wob = summary(
        r#"{"duration": 20, "inputs": {"wob": 150e3}, "parameters": {"regulator.enabled": false}}"#,
    );
    let by_hookload = summary(&format!(
        r#"{{"duration": 20, "inputs": {{"hookload": {}}}, "parameters": {{"regulator.enabled": false}}}}"#,
        ws - w0
    ));
    assert!(
        (by_wob.applied_weight - w0).abs() < 1e-9 * w0,
        "{}",
        by_wob.applied_weight
    );
    assert!((by_wob.avg_rop / by_hookload.avg_rop - 1.0).abs() < 1e-9);
    assert!((by_wob.mean_wob / by_hookload.mean_wob - 1.0).abs() < 1e-9);
}

#[test]
fn a_table_of_weights_is_a_table_of_hookloads_and_a_study_base_may_carry_one() {
    let mut sc = Scenario::parse(r#"{"inputs": {"wob": [[0, 100e3], [30, 200e3]]}}"#).unwrap();
    sc.validate().unwrap();
    let ws = sc.string_weight();
    let h = sc.hookload_signal();
    for (t, w) in [(0.0, 100e3), (15.0, 150e3), (30.0, 200e3)] {
        assert!((h.at(t) - (ws - w)).abs() < 1e-9, "t = {t}");
    }
    // A hookload given later replaces the weight (a study's own grid over a base).
    sc.set_hookload(drillsim::InputSignal::constant(400e3));
    assert_eq!(sc.hookload_signal().at(0.0), 400e3);
    // --set wob= takes it back.
    sc.set("wob", &serde_json::json!(120e3)).unwrap();
    assert!((sc.hookload_signal().at(0.0) - (ws - 120e3)).abs() < 1e-9);
}

#[test]
fn in_an_inclined_well_the_weight_is_the_axial_one() {
    let doc = |inc: f64| {
        format!(r#"{{"parameters": {{"well.inclination": {inc}}}, "inputs": {{"wob": 100e3}}}}"#)
    };
    let vertical = Scenario::parse(&doc(0.0)).unwrap().string_weight();
    let inclined = Scenario::parse(&doc(0.6)).unwrap().string_weight();
    assert!(inclined < vertical);
    let sc = Scenario::parse(&doc(0.6)).unwrap();
    assert!((sc.hookload_signal().at(0.0) - (inclined - 100e3)).abs() < 1e-9);
}

#[test]
fn impossible_weights_are_refused_by_name() {
    let refused = |doc: &str, part: &str| match Scenario::parse(doc).and_then(|s| s.validate()) {
        Err(Error::Scenario { field, message }) => {
            assert_eq!(field, "inputs.wob", "{doc}");
            assert!(message.contains(part), "{doc}: {message}");
        }
        other => panic!("{doc}: {other:?}"),
    };
    refused(r#"{"inputs": {"wob": -1}}"#, "negative");
    refused(
        r#"{"inputs": {"wob": 1e7}}"#,
        "exceeds the string's buoyed weight",
    );
    refused(r#"{"inputs": {"wob": [[0, 1e5], [10, 9e5]]}}"#, "exceeds");
    refused(r#"{"inputs": {"wob": 1e5, "hookload": 4e5}}"#, "not both");
}

mod cli_support;

#[test]
fn a_stability_map_takes_weights_on_bit() {
    let dir = cli_support::scratch("wob-map");
    let run = cli_support::drillsim(
        &dir,
        &[
            "stability",
            "--wob",
            "100e3:250e3:4",
            "--speed-rpm",
            "60:120:3",
            "--out",
            "s",
        ],
    );
    assert!(run.ok, "{}", run.stderr);
    let csv = std::fs::read_to_string(dir.join("s/stability.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|&c| c == "applied_weight").unwrap();
    let mut weights: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(col).unwrap().parse::<f64>().unwrap())
        .collect();
    weights.sort_by(f64::total_cmp);
    weights.dedup_by(|a, b| (*a - *b).abs() < 1e-3);
    assert_eq!(weights.len(), 4, "{weights:?}");
    for (w, want) in weights.iter().zip([100e3, 150e3, 200e3, 250e3]) {
        assert!((w - want).abs() < 1e-6 * want, "{w} vs {want}");
    }
    cli_support::refused(
        &dir,
        &["stability", "--wob", "1e5:9e5:3", "--out", "t"],
        &["--wob", "buoyed weight"],
    );
}

#[test]
fn study_regimes_takes_a_grid_of_weights_and_speeds() {
    let dir = cli_support::scratch("wob-regimes");
    let run = cli_support::drillsim_within(
        120,
        &dir,
        &[
            "study",
            "regimes",
            "--wob",
            "120e3:180e3:2",
            "--speed-rpm",
            "60:120:2",
            "--out",
            "r",
        ],
    );
    assert!(run.ok, "{}", run.stderr);
    let report = std::fs::read_to_string(dir.join("r/report.md")).unwrap();
    assert!(
        report.contains("applied weights W_0 from 120 to 180 kN")
            && report.contains("2 speeds from 60 to 120 rpm"),
        "{report}"
    );
    cli_support::refused(
        &dir,
        &["study", "deviated", "--wob", "1e5:2e5:2"],
        &["--wob", "only `study regimes`"],
    );
}
