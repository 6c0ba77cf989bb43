//! What the command line writes (issue 12 items 13-16, issue 16's outputs and plots), run
//! as the built binary under a deadline: atomic outputs, no writing through a symbolic
//! link, run-size limits counted before running, the inputs and units in the outputs, and
//! `drillsim plot`.

mod cli_support;
use cli_support::*;
use std::path::Path;

/// A scenario of `duration` s whose bit meets, 4 mm down, a layer of specific energy
/// 1e300 Pa: the first step that cuts it overflows.
fn unbreakable_layer(duration: f64) -> String {
    format!(
        r#"{{"duration": {duration}, "parameters": {{"formation": {{"layers": [
            {{"thickness": 0.004, "epsilon": 1.5e8, "sigma": 1.5e8, "mu": 0.75}},
            {{"thickness": 1, "epsilon": 1e300, "sigma": 1e300, "mu": 0.75}}]}}}}}}"#
    )
}

#[test]
fn a_failed_run_leaves_the_previous_outputs_intact() {
    let dir = scratch("atomic");
    write(dir.join("good.json"), r#"{"duration": 1.5}"#);
    assert!(drillsim(&dir, &["simulate", "--scenario", "good.json", "--out", "r"]).ok);
    let before: Vec<(String, Vec<u8>)> =
        ["timeseries.csv", "timeseries.units.json", "summary.json"]
            .iter()
            .map(|f| (f.to_string(), std::fs::read(dir.join("r").join(f)).unwrap()))
            .collect();
    // The bit reaches a layer of rock no force can cut at about 0.43 s: the cutting
    // force overflows and the run fails after writing some 40 rows. (Inputs cannot run
    // away any more: they must stay in their ranges.)
    write(dir.join("bad.json"), &unbreakable_layer(2.0));
    refused(
        &dir,
        &["simulate", "--scenario", "bad.json", "--out", "r"],
        &["non-finite", "t = 0.4"],
    );
    for (name, bytes) in &before {
        assert!(
            std::fs::read(dir.join("r").join(name)).unwrap() == *bytes,
            "{name} changed by the failed run"
        );
    }
    let mut left: Vec<String> = std::fs::read_dir(dir.join("r"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(
        left,
        ["summary.json", "timeseries.csv", "timeseries.units.json"],
        "no temporary file is left"
    );
}

#[test]
fn outputs_are_not_written_through_a_symbolic_link() {
    let dir = scratch("symlink");
    std::fs::create_dir_all(dir.join("r")).unwrap();
    std::os::unix::fs::symlink(dir.join("victim"), dir.join("r/timeseries.csv")).unwrap();
    write(dir.join("short.json"), r#"{"duration": 0.1}"#);
    refused(
        &dir,
        &["simulate", "--scenario", "short.json", "--out", "r"],
        &["symbolic link"],
    );
    assert!(!dir.join("victim").exists(), "written through the link");
    std::os::unix::fs::symlink(dir.join("victim"), dir.join("sweep.csv")).unwrap();
    refused(
        &dir,
        &[
            "sweep",
            "--vary",
            "hookload=4e5,4.1e5",
            "--out",
            "sweep.csv",
        ],
        &["symbolic link"],
    );
    assert!(!dir.join("victim").exists(), "written through the link");
}

#[test]
fn runs_past_the_limits_are_refused_before_they_start() {
    let dir = scratch("limits");
    // 21 TB of rows; months of steps; a sweep of 1e11, 2^64 - 1 and 1e6 points.
    refused(
        &dir,
        &["simulate", "--output-interval", "1e-9"],
        &["output rows", "--allow-large"],
    );
    refused(
        &dir,
        &["simulate", "--duration", "1e9", "--output-interval", "1000"],
        &["internal steps", "--allow-large"],
    );
    refused(
        &dir,
        &["sweep", "--vary", "hookload=1e5:4e5:100000000000"],
        &["sweep points"],
    );
    refused(
        &dir,
        &[
            "sweep",
            "--vary",
            "hookload=1e5:4e5:18446744073709551615",
            "--vary",
            "bit.blades=3,4",
            "--allow-large",
        ],
        &["sweep points", "2^64"],
    );
    refused(
        &dir,
        &[
            "sweep",
            "--vary",
            "hookload=1e5:4e5:1000",
            "--vary",
            "bit.blades=3:1002:1000",
        ],
        &["sweep points", "1000000"],
    );
    refused(
        &dir,
        &[
            "sweep",
            "--vary",
            "hookload=1e5:4e5:201",
            "--vary",
            "bit.blades=3:52:50",
        ],
        &["10000", "--allow-large"],
    );
    // --allow-large lifts the step limit: this run starts, and fails where its bit meets
    // the unbreakable layer, as a short run of the same scenario does, not at the limit.
    write(dir.join("runaway.json"), &unbreakable_layer(60.0));
    let args = [
        "simulate",
        "--scenario",
        "runaway.json",
        "--duration",
        "1e9",
        "--output-interval",
        "1000",
    ];
    refused(&dir, &args, &["internal steps"]);
    let with: Vec<&str> = args.iter().copied().chain(["--allow-large"]).collect();
    // The step that fails is the first whose midpoint sees the runaway (after 1.0001 s):
    // the error names its start, within one internal step of 1 s whatever the step.
    let time_of = |message: &str| -> f64 {
        message
            .split("at t = ")
            .nth(1)
            .and_then(|rest| rest.split_whitespace().next())
            .and_then(|x| x.parse().ok())
            .unwrap_or_else(|| panic!("no time in: {message}"))
    };
    let message = refused(&dir, &with, &["non-finite", "at t = "]);
    let short = refused(
        &dir,
        &["simulate", "--scenario", "runaway.json"],
        &["non-finite", "at t = "],
    );
    // The same step fails (its time summed over other communication points: to rounding).
    let (at, short_at) = (time_of(&message), time_of(&short));
    assert!(
        (at - short_at).abs() < 1e-12 && at > 0.4 && at < 0.5,
        "failed at t = {at} s: {message}; the short run: {short}"
    );
    // A scenario that never ends is not read at all: a device is not a regular file.
    refused(
        &dir,
        &["simulate", "--scenario", "/dev/zero"],
        &["/dev/zero", "not a regular file"],
    );
}

#[test]
fn sweep_checks_its_output_before_running() {
    let dir = scratch("sweep-out");
    write(dir.join("file"), "not a folder");
    // Two runs of 1e5 s (2e9 steps) would take many minutes: the refusal must come first.
    write(
        dir.join("long.json"),
        r#"{"duration": 1e5, "output_interval": 100}"#,
    );
    refused(
        &dir,
        &[
            "sweep",
            "--scenario",
            "long.json",
            "--vary",
            "hookload=4e5,4.1e5",
            "--out",
            "file/sweep.csv",
        ],
        &["file"],
    );
}

#[test]
fn the_outputs_carry_the_inputs_and_their_units() {
    let dir = scratch("units");
    write(
        dir.join("ramp.json"),
        r#"{"duration": 0.5, "output_interval": 0.05, "inputs": {"topdrive.speed": [[0, 8], [0.5, 6]]}}"#,
    );
    assert!(drillsim(&dir, &["simulate", "--scenario", "ramp.json", "--out", "r"]).ok);
    let csv = read(dir.join("r/timeseries.csv"));
    let names = header(&csv);
    assert_eq!(names[..3], ["time", "hookload", "topdrive.speed"]);
    // The ramp is in the time series.
    for (t, w) in column(&csv, "time")
        .iter()
        .zip(column(&csv, "topdrive.speed"))
    {
        assert!((w - (8.0 - 4.0 * t)).abs() < 1e-12, "{t}: {w}");
    }
    // The sidecar names every column once, with the variable table's SI unit.
    let units: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(&read(dir.join("r/timeseries.units.json"))).unwrap();
    let mut keys: Vec<&String> = units.keys().collect();
    let mut cols: Vec<&String> = names.iter().collect();
    keys.sort();
    cols.sort();
    assert_eq!(keys, cols);
    assert_eq!(units["time"], "s");
    for v in drillsim::variables::VARIABLES {
        if let Some(u) = units.get(v.name) {
            let expected = if v.unit.is_empty() { "1" } else { v.unit };
            assert_eq!(u, expected, "{}", v.name);
        }
    }
    // summary.json: every measure has its unit.
    let summary: serde_json::Value =
        serde_json::from_str(&read(dir.join("r/summary.json"))).unwrap();
    let u = summary["units"].as_object().unwrap();
    for (k, v) in summary.as_object().unwrap() {
        if v.is_number() || k == "window" || k == "energy" {
            assert!(u.contains_key(k), "summary key `{k}` has no unit");
        }
    }
    assert_eq!(u["avg_rop"], "m/s");
    // --outputs chooses the columns, in the order given.
    assert!(
        drillsim(
            &dir,
            &[
                "simulate",
                "--duration",
                "0.2",
                "--outputs",
                "bit.rop,hookload",
                "--out",
                "c"
            ]
        )
        .ok
    );
    assert_eq!(
        header(&read(dir.join("c/timeseries.csv"))),
        ["time", "bit.rop", "hookload"]
    );
    let units: serde_json::Value =
        serde_json::from_str(&read(dir.join("c/timeseries.units.json"))).unwrap();
    assert_eq!(
        units,
        serde_json::json!({"time": "s", "bit.rop": "m/s", "hookload": "N"})
    );
}

/// timeseries.csv reads back to exactly the values of the run: the same scenario run
/// through the library gives, row by row and column by column, the same f64 bits as the
/// parsed file (the CSV's shortest round-trip numbers lose nothing), and the columns are
/// `time`, the inputs, then every output in table order.
#[test]
fn the_time_series_reads_back_to_the_same_values() {
    use drillsim::variables::{self, Access};
    let dir = scratch("roundtrip");
    // A top-drive ramp: the input columns vary too.
    write(
        dir.join("s.json"),
        r#"{"duration": 3, "output_interval": 0.01, "inputs": {"topdrive.speed": [[0, 8.4], [3, 6]]}}"#,
    );
    assert!(drillsim(&dir, &["simulate", "--scenario", "s.json", "--out", "r"]).ok);
    let csv = read(dir.join("r/timeseries.csv"));
    let sc = drillsim::scenario::Scenario::from_file(&dir.join("s.json")).unwrap();
    let table: Vec<&variables::Variable> = variables::VARIABLES
        .iter()
        .filter(|v| {
            matches!(
                v.access,
                Access::Input(..) | Access::RealOut(_) | Access::IntOut(_) | Access::BoolOut(_)
            )
        })
        .collect();
    let names: Vec<&str> = std::iter::once("time")
        .chain(table.iter().map(|v| v.name))
        .collect();
    assert_eq!(header(&csv), names);
    let mut expected: Vec<Vec<f64>> = Vec::new();
    drillsim::driver::run_with(&sc, |t, sim| {
        let row = std::iter::once(t).chain(table.iter().map(|v| match v.access {
            Access::Input(variables::InputId::Hookload, _) => sim.hookload().at(t),
            Access::Input(variables::InputId::TopdriveSpeed, _) => sim.topdrive_speed().at(t),
            _ => variables::output_value(v, sim.outputs()),
        }));
        expected.push(row.collect());
        Ok(())
    })
    .unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), expected.len());
    assert_eq!(rows.len(), 301);
    for (line, want) in rows.iter().zip(&expected) {
        let got: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(got.len(), want.len(), "{line}");
        for ((x, y), name) in got.iter().zip(want).zip(&names) {
            assert_eq!(x.to_bits(), y.to_bits(), "{name}: {x} read back, {y} run");
        }
    }
}

/// The text of an SVG's `<text>` elements.
fn svg_texts(path: &Path) -> Vec<String> {
    let svg = read(path);
    svg.split("<text")
        .skip(1)
        .filter_map(|s| Some(s.split_once('>')?.1.split('<').next()?.trim().to_string()))
        .collect()
}

/// `name - offset (unit)` for the label `name (unit)` of a series drawn about its middle.
fn axis_with_offset(text: &str, label: &str) -> bool {
    let Some((name, unit)) = label.split_once(' ') else {
        return false;
    };
    text.strip_prefix(name)
        .and_then(|r| r.strip_suffix(unit))
        .and_then(|r| r.trim().strip_prefix("- "))
        .is_some_and(|offset| offset.trim().parse::<f64>().is_ok())
}

fn assert_figure(stem: &Path, labels: &[&str]) {
    let png = std::fs::read(stem.with_extension("png")).unwrap();
    assert!(
        png.len() > 1000 && png.starts_with(b"\x89PNG"),
        "{}",
        stem.display()
    );
    let texts = svg_texts(&stem.with_extension("svg"));
    for l in labels {
        assert!(
            texts.iter().any(|t| t == l || axis_with_offset(t, l)),
            "{}: no `{l}` in {texts:?}",
            stem.display()
        );
    }
}

#[test]
fn plot_writes_time_series_and_sweep_figures_with_units_on_the_axes() {
    let dir = scratch("plot");
    assert!(drillsim(&dir, &["simulate", "--duration", "1", "--out", "r"]).ok);
    let r = drillsim(
        &dir,
        &[
            "plot",
            "--run",
            "r",
            "--columns",
            "bit.speed,surface.torque,bit.stuck",
        ],
    );
    assert!(r.ok, "{}", r.stderr);
    assert_figure(
        &dir.join("r/plot-bit_speed"),
        &["time (s)", "bit.speed (rad/s)"],
    );
    assert_figure(
        &dir.join("r/plot-surface_torque"),
        &["time (s)", "surface.torque (N.m)"],
    );
    assert_figure(
        &dir.join("r/plot-bit_stuck"),
        &["time (s)", "bit.stuck (-)"],
    );
    refused(
        &dir,
        &["plot", "--run", "r", "--columns", "bit.sped"],
        &["did you mean `bit.speed`"],
    );

    write(dir.join("short.json"), r#"{"duration": 1}"#);
    let sweep = [
        "sweep",
        "--scenario",
        "short.json",
        "--vary",
        "hookload=400e3:440e3:3",
        "--vary",
        "regulator.enabled=false,true",
        "--out",
        "s/sweep.csv",
    ];
    assert!(drillsim(&dir, &sweep).ok);
    let r = drillsim(
        &dir,
        &[
            "plot",
            "--sweep",
            "s/sweep.csv",
            "--x",
            "hookload",
            "--columns",
            "avg_rop,efficiency",
        ],
    );
    assert!(r.ok, "{}", r.stderr);
    let legend = ["regulator.enabled = false", "regulator.enabled = true"];
    assert_figure(
        &dir.join("s/sweep-avg_rop"),
        &["hookload (N)", "avg_rop (m/s)", legend[0], legend[1]],
    );
    assert_figure(
        &dir.join("s/sweep-efficiency"),
        &["hookload (N)", "efficiency (-)"],
    );
    refused(
        &dir,
        &["plot", "--sweep", "s/sweep.csv", "--x", "hookloda"],
        &["did you mean `hookload`"],
    );
}
