//! The command line as a user meets it (issue 12 items 13-16, issue 16's CLI items), run
//! as the built binary in a scratch folder, every call under a timeout so that a hang or
//! a run that should have been refused fails instead of stalling:
//! atomic outputs, run-size limits, flag errors worded as flag errors with "did you mean",
//! the flags of `simulate` against the scenario file they stand for, the inputs and
//! units in the outputs, and `drillsim plot`.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A fresh scratch folder under target/.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

struct Run {
    ok: bool,
    stdout: String,
    stderr: String,
}

/// Runs `drillsim args` in `dir`; fails the test if it has not ended after `secs`.
fn drillsim_within(secs: u64, dir: &Path, args: &[&str]) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_drillsim"))
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > Duration::from_secs(secs) {
            child.kill().unwrap();
            let _ = child.wait();
            panic!("drillsim {args:?} did not end within {secs} s");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    Run {
        ok: out.status.success(),
        stdout: String::from_utf8_lossy(&out.stdout).into(),
        stderr: String::from_utf8_lossy(&out.stderr).into(),
    }
}

fn drillsim(dir: &Path, args: &[&str]) -> Run {
    drillsim_within(60, dir, args)
}

/// Expects a refusal whose message contains every one of `parts`.
fn refused(dir: &Path, args: &[&str], parts: &[&str]) -> String {
    let r = drillsim_within(20, dir, args);
    assert!(!r.ok, "drillsim {args:?} was accepted: {}", r.stdout);
    for p in parts {
        assert!(
            r.stderr.contains(p),
            "drillsim {args:?}: `{p}` not in: {}",
            r.stderr
        );
    }
    r.stderr
}

fn read(path: impl AsRef<Path>) -> String {
    std::fs::read_to_string(path.as_ref())
        .unwrap_or_else(|e| panic!("{}: {e}", path.as_ref().display()))
}

fn write(path: impl AsRef<Path>, text: &str) {
    std::fs::write(path, text).unwrap();
}

fn header(csv: &str) -> Vec<String> {
    csv.lines()
        .next()
        .unwrap()
        .split(',')
        .map(String::from)
        .collect()
}

/// The column `name` of a CSV document.
fn column(csv: &str, name: &str) -> Vec<f64> {
    let k = header(csv).iter().position(|h| h == name).unwrap();
    csv.lines()
        .skip(1)
        .map(|l| l.split(',').nth(k).unwrap().parse().unwrap())
        .collect()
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
    // The top drive runs away at t = 1 s: the run fails after writing 100 rows.
    write(
        dir.join("bad.json"),
        r#"{"duration": 2, "inputs": {"topdrive.speed": [[0, 8], [1, 8], [1.0001, 1e200]]}}"#,
    );
    refused(
        &dir,
        &["simulate", "--scenario", "bad.json", "--out", "r"],
        &["non-finite", "t = 1"],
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
    // --allow-large lifts the step limit: this run starts, and fails where its input
    // runs away at t = 1 s, not at the limit.
    write(
        dir.join("runaway.json"),
        r#"{"inputs": {"topdrive.speed": [[0, 8], [1, 8], [1.0001, 1e200]]}}"#,
    );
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
    refused(&dir, &with, &["non-finite", "at t = 0.99"]);
    // A scenario that never ends is not read to the end.
    refused(
        &dir,
        &["simulate", "--scenario", "/dev/zero"],
        &["/dev/zero", "limit"],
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
fn flag_mistakes_are_worded_as_flag_errors_with_the_closest_name() {
    let dir = scratch("flags");
    for (args, parts) in [
        (
            vec!["sweep", "--vary", "hookload=1:2:x"],
            vec!["flag `--vary hookload=1:2:x`", "count"],
        ),
        (
            vec!["sweep", "--vary", "hookloda=1,2"],
            vec!["flag `--vary hookloda=1,2`", "did you mean `hookload`"],
        ),
        (
            vec![
                "sweep",
                "--vary",
                "hookload=4e5,4.1e5",
                "--vary",
                "hookload=4.2e5",
            ],
            vec!["flag `--vary hookload=4.2e5`", "twice"],
        ),
        (
            vec!["simulate", "--set", "string.M_x=1"],
            vec!["flag `--set string.M_x=1`", "did you mean `string.M_a`"],
        ),
        (
            vec!["simulate", "--set", "string.M_a=heavy"],
            vec!["flag `--set string.M_a=heavy`", "must be a number"],
        ),
        (
            vec!["simulate", "--set", "bit.blades=0"],
            vec!["flag `--set bit.blades=0`", "bit.blades"],
        ),
        (
            vec!["simulate", "--set", "hookload"],
            vec!["flag `--set hookload`", "name=value"],
        ),
        (
            vec!["simulate", "--duration", "-1"],
            vec!["flag `--duration -1`", "positive"],
        ),
        (
            vec!["simulate", "--duration", "NaN"],
            vec!["flag `--duration NaN`", "finite"],
        ),
        (
            vec!["simulate", "--output-interval", "0"],
            vec!["flag `--output-interval 0`"],
        ),
        (
            vec!["simulate", "--outputs", "bit.sped"],
            vec!["flag `--outputs bit.sped`", "did you mean `bit.speed`"],
        ),
        (
            vec!["simulate", "--outputs", "string.M_a"],
            vec!["parameter, not an input or output"],
        ),
    ] {
        let err = refused(&dir, &args, &parts);
        assert!(!err.contains("scenario field"), "{args:?}: {err}");
    }
    // A scenario file's own mistakes still name its field, now with the closest name.
    write(
        dir.join("typo.json"),
        r#"{"parameters": {"regulator.enable": true}}"#,
    );
    refused(
        &dir,
        &["simulate", "--scenario", "typo.json"],
        &[
            "scenario field `parameters.regulator.enable`",
            "did you mean `regulator.enabled`",
        ],
    );
}

#[test]
fn the_flags_of_simulate_equal_the_scenario_file_they_stand_for() {
    let dir = scratch("set");
    write(
        dir.join("sc.json"),
        r#"{"duration": 0.8, "output_interval": 0.02, "parameters": {"regulator.enabled": false, "bit.blades": 5},
            "inputs": {"hookload": 400e3}}"#,
    );
    assert!(drillsim(&dir, &["simulate", "--scenario", "sc.json", "--out", "a"]).ok);
    let flags = [
        "simulate",
        "--out",
        "b",
        "--duration",
        "0.8",
        "--output-interval",
        "0.02",
        "--set",
        "regulator.enabled=false",
        "--set",
        "bit.blades=5",
        "--set",
        "hookload=400e3",
    ];
    assert!(drillsim(&dir, &flags).ok);
    let (a, b) = (
        read(dir.join("a/timeseries.csv")),
        read(dir.join("b/timeseries.csv")),
    );
    assert_eq!(a, b);
    let t = column(&a, "time");
    assert_eq!(t.len(), 41);
    assert_eq!(*t.last().unwrap(), 0.8);
    assert!(column(&a, "hookload").iter().all(|&h| h == 400e3));
}

#[test]
fn an_input_file_is_read_as_its_interpolation_says() {
    let dir = scratch("input-file");
    write(
        dir.join("in.csv"),
        "time,topdrive.speed\n0,8\n0.25,6\n0.25,9\n0.6,5\n",
    );
    // Each mode against the scenario-file table it stands for. `sampled` (fmpy's):
    // the rows interpolated at each output point (every 0.1 s) and held over the step.
    let table =
        drillsim::InputSignal::Table(vec![(0.0, 8.0), (0.25, 6.0), (0.25, 9.0), (0.6, 5.0)]);
    let times: Vec<f64> = std::iter::once(0.0)
        .chain(drillsim::driver::communication_points(0.7, 0.1))
        .collect();
    let sampled: Vec<String> = times
        .iter()
        .enumerate()
        .flat_map(|(k, &t)| {
            let before = (k > 0).then(|| format!("[{t}, {}]", table.at(times[k - 1])));
            before
                .into_iter()
                .chain([format!("[{t}, {}]", table.at(t))])
        })
        .collect();
    for (mode, table) in [
        (
            "linear",
            "[[0, 8], [0.25, 6], [0.25, 9], [0.6, 5]]".to_string(),
        ),
        (
            "hold",
            "[[0, 8], [0.25, 8], [0.25, 6], [0.25, 6], [0.25, 9], [0.6, 9], [0.6, 5]]".to_string(),
        ),
        ("sampled", format!("[{}]", sampled.join(", "))),
    ] {
        write(
            dir.join(format!("{mode}.json")),
            &format!(
                r#"{{"duration": 0.7, "output_interval": 0.1, "inputs": {{"topdrive.speed": {table}}}}}"#
            ),
        );
        let file_run = [
            "simulate",
            "--scenario",
            &format!("{mode}.json"),
            "--out",
            &format!("{mode}-table"),
        ];
        assert!(drillsim(&dir, &file_run).ok, "{mode}");
        let csv_run = [
            "simulate",
            "--duration",
            "0.7",
            "--output-interval",
            "0.1",
            "--input-file",
            "in.csv",
            "--input-interpolation",
            mode,
            "--out",
            mode,
        ];
        let r = drillsim(&dir, &csv_run);
        assert!(r.ok, "{mode}: {}", r.stderr);
        let (a, b) = (
            read(dir.join(format!("{mode}-table/timeseries.csv"))),
            read(dir.join(format!("{mode}/timeseries.csv"))),
        );
        assert_eq!(a, b, "{mode}");
    }
    // At the rows' times the three modes differ as they should: at 0.2 s linear gives
    // 6.4, hold 8 (the 0 s row), sampled the linear value 6.4 at that output point.
    let at = |mode: &str, t: f64| {
        let csv = read(dir.join(format!("{mode}/timeseries.csv")));
        let k = column(&csv, "time")
            .iter()
            .position(|&x| (x - t).abs() < 1e-12)
            .unwrap();
        column(&csv, "topdrive.speed")[k]
    };
    assert!((at("linear", 0.2) - 6.4).abs() < 1e-12);
    assert_eq!(at("hold", 0.2), 8.0);
    assert!((at("sampled", 0.2) - 6.4).abs() < 1e-12);
    // Mistakes in the file name the flag, the line and the column.
    write(dir.join("bad.csv"), "time,topdrive.sped\n0,8\n");
    refused(
        &dir,
        &["simulate", "--input-file", "bad.csv"],
        &[
            "flag `--input-file bad.csv`",
            "did you mean `topdrive.speed`",
        ],
    );
    write(dir.join("bad.csv"), "time,hookload\n0,4e5\n1,x\n");
    refused(
        &dir,
        &["simulate", "--input-file", "bad.csv"],
        &["line 3", "`hookload`"],
    );
    write(dir.join("bad.csv"), "time,hookload\n1,4e5\n0,4e5\n");
    refused(
        &dir,
        &["simulate", "--input-file", "bad.csv"],
        &["line 3", "must not decrease"],
    );
    write(dir.join("bad.csv"), "hookload\n4e5\n");
    refused(&dir, &["simulate", "--input-file", "bad.csv"], &["`time`"]);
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

/// The text of an SVG's `<text>` elements.
fn svg_texts(path: &Path) -> Vec<String> {
    let svg = read(path);
    svg.split("<text")
        .skip(1)
        .filter_map(|s| Some(s.split_once('>')?.1.split('<').next()?.trim().to_string()))
        .collect()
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
            texts.iter().any(|t| t == l),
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
