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

/// A run of `drillsim simulate` with `args`, stopped by SIGINT once it has opened its
/// temporary files in `out` (it writes its outputs through them and renames them at the
/// end). Returns the exit code.
fn interrupted(dir: &std::path::Path, args: &[&str], out: &std::path::Path) -> Option<i32> {
    let temps = |out: &std::path::Path| -> usize {
        std::fs::read_dir(out).map_or(0, |d| {
            d.filter(|e| {
                e.as_ref()
                    .is_ok_and(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
            })
            .count()
        })
    };
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_drillsim"))
        .current_dir(dir)
        .args(args)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while temps(out) < 3 {
        assert!(
            start.elapsed().as_secs() < 30,
            "no temporary files in {out:?}"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let killed = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    child.wait().unwrap().code()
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
    // A long run into the same folder, interrupted once it writes: the run fails midway
    // (no valid input makes a run's state overflow any more: every bit-rock force is a
    // bounded set-valued reaction, so the failure here is the user's Ctrl-C).
    write(dir.join("long.json"), r#"{"duration": 1000}"#);
    let code = interrupted(
        &dir,
        &["simulate", "--scenario", "long.json", "--out", "r"],
        &dir.join("r"),
    );
    assert_eq!(code, Some(130));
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

/// A layer of rock no force can cut (epsilon and sigma 1e300) stops the bit: it rests on
/// it, the cutting and the contact exact reactions, and the run ends normally. (With the
/// earlier law the explicit cutting force overflowed at the layer and the run failed.)
#[test]
fn a_layer_no_force_can_cut_stops_the_bit() {
    let dir = scratch("unbreakable");
    write(dir.join("hard.json"), &unbreakable_layer(3.0));
    let r = drillsim(&dir, &["simulate", "--scenario", "hard.json", "--out", "r"]);
    assert!(r.ok, "{}", r.stderr);
    let rows = std::fs::read_to_string(dir.join("r").join("timeseries.csv")).unwrap();
    let mut lines = rows.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let depth = header.iter().position(|&h| h == "bit.depth").unwrap();
    let depths: Vec<f64> = lines
        .map(|l| l.split(',').nth(depth).unwrap().parse().unwrap())
        .collect();
    // The layer starts 4 mm below the start; the bit tip stops within a depth of cut of
    // it (the cone's tip reaches it first), and stays: over the last second it moves less
    // than 10 um (it drilled 9 mm/s before).
    let last = depths[depths.len() - 1];
    assert!(last < 0.004 + 0.005, "the bit went on to {last} m");
    let late = &depths[depths.len() * 2 / 3..];
    let spread = late.iter().fold(0.0f64, |m, &d| m.max((d - last).abs()));
    assert!(spread < 1e-5, "the bit still moves: {spread} m");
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
    // --allow-large lifts the step limit: this run starts (it opens its outputs), and is
    // stopped by the user.
    let args = [
        "simulate",
        "--duration",
        "1e9",
        "--output-interval",
        "1000",
        "--out",
        "runaway",
    ];
    refused(&dir, &args, &["internal steps"]);
    let with: Vec<&str> = args.iter().copied().chain(["--allow-large"]).collect();
    assert_eq!(interrupted(&dir, &with, &dir.join("runaway")), Some(130));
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
            Access::Input(id, _) => sim.input(id).at(t),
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
    // Display units by default (docs/variables.md's), SI with --si.
    assert_figure(
        &dir.join("r/plot-bit_speed"),
        &["time (s)", "bit.speed (rpm)"],
    );
    assert_figure(
        &dir.join("r/plot-surface_torque"),
        &["time (s)", "surface.torque (kN.m)"],
    );
    let si = drillsim(
        &dir,
        &[
            "plot",
            "--run",
            "r",
            "--columns",
            "bit.speed",
            "--si",
            "--out",
            "si",
        ],
    );
    assert!(si.ok, "{}", si.stderr);
    assert_figure(
        &dir.join("si/plot-bit_speed"),
        &["time (s)", "bit.speed (rad/s)"],
    );
    // The values follow their unit: the run turns steadily at 80 rpm (8.378 rad/s), drawn
    // about that middle: `bit.speed - 80 (rpm)` against `bit.speed - 8.378 (rad/s)`.
    let middle = |p: &str| -> f64 {
        let texts = svg_texts(&dir.join(p));
        let l = texts
            .iter()
            .find(|t| t.starts_with("bit.speed - "))
            .expect("an offset label");
        l["bit.speed - ".len()..]
            .split(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    assert!((middle("r/plot-bit_speed.svg") - 80.0).abs() < 1e-6);
    assert!((middle("si/plot-bit_speed.svg") - 80.0 * std::f64::consts::PI / 30.0).abs() < 1e-6);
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
        &["hookload (kN)", "avg_rop (m/h)", legend[0], legend[1]],
    );
    assert_figure(
        &dir.join("s/sweep-efficiency"),
        &["hookload (kN)", "efficiency (-)"],
    );
    refused(
        &dir,
        &["plot", "--sweep", "s/sweep.csv", "--x", "hookloda"],
        &["did you mean `hookload`"],
    );
    // Several columns: also stacked panels on one time axis (labelled once), the window
    // of summary.json named and shaded.
    assert_figure(
        &dir.join("r/plot-panels"),
        &[
            "time (s)",
            "bit.speed (rpm)",
            "surface.torque (kN.m)",
            "bit.stuck (-)",
            "the averaging window 0 .. 1 s shaded",
        ],
    );
    let texts = svg_texts(&dir.join("r/plot-panels.svg"));
    assert_eq!(
        texts.iter().filter(|t| *t == "time (s)").count(),
        1,
        "{texts:?}"
    );
    // Two varied names: a heatmap of each measure with its value in each cell, in the
    // figure's display unit (m/h), from the CSV's SI values.
    assert_figure(
        &dir.join("s/sweep-avg_rop-map"),
        &["hookload (kN)", "regulator.enabled (-)", "avg_rop (m/h)"],
    );
    let csv = std::fs::read_to_string(dir.join("s/sweep.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let k = header.iter().position(|h| *h == "avg_rop").unwrap();
    let texts = svg_texts(&dir.join("s/sweep-avg_rop-map.svg"));
    for line in csv.lines().skip(1) {
        let rop: f64 = line.split(',').nth(k).unwrap().parse().unwrap();
        let cell = format!("{:.3}", rop * 3600.0);
        assert!(texts.contains(&cell), "no cell `{cell}` in {texts:?}");
    }
}

#[test]
fn profiles_are_written_and_plotted_along_the_hole_and_a_later_run_drops_them() {
    let dir = scratch("profiles");
    let survey = "[[0,0,0],[500,0,0],[1100,1.0472,0],[3000,1.0472,0]]";
    let scenario = format!(
        r#"{{"duration": 2, "profiles": [0, 1.005, 2],
            "parameters": {{"string.elements": 10, "well.survey": {survey}}}}}"#
    );
    std::fs::write(dir.join("well.json"), scenario).unwrap();
    let r = drillsim(&dir, &["simulate", "--scenario", "well.json", "--out", "r"]);
    assert!(r.ok, "{}", r.stderr);
    let csv = std::fs::read_to_string(dir.join("r/profiles.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(
        rows[0],
        "time,md,speed,velocity,tension,torque,normal_load,stuck"
    );
    // Three instants of 11 nodes; the middle one at the first output row after 1.005 s.
    assert_eq!(rows.len(), 1 + 3 * 11);
    assert!(rows[12].starts_with("1.01,0,"), "{}", rows[12]);
    assert!(dir.join("r/profiles.units.json").is_file());
    let r = drillsim(&dir, &["plot", "--run", "r"]);
    assert!(r.ok, "{}", r.stderr);
    assert_figure(&dir.join("r/profile-tension"), &["md (m)", "tension (kN)"]);
    assert_figure(&dir.join("r/profile-normal_load"), &["md (m)"]);
    // The same folder for a run without profiles: no stale profile of another run.
    let r = drillsim(&dir, &["simulate", "--duration", "1", "--out", "r"]);
    assert!(r.ok, "{}", r.stderr);
    assert!(!dir.join("r/profiles.csv").exists());
    assert!(!dir.join("r/profiles.units.json").exists());
    // Two times on one output row would be one profile twice: refused by field.
    std::fs::write(
        dir.join("same.json"),
        format!(
            r#"{{"duration": 1, "output_interval": 0.1, "profiles": [0.11, 0.12],
            "parameters": {{"string.elements": 10, "well.survey": {survey}}}}}"#
        ),
    )
    .unwrap();
    let r = drillsim(&dir, &["simulate", "--scenario", "same.json", "--out", "t"]);
    assert!(
        !r.ok && r.stderr.contains("profiles[1]") && r.stderr.contains("same output row"),
        "{}",
        r.stderr
    );
    // At N = 1 there is no pipe to profile: refused by field.
    let r = drillsim(
        &dir,
        &[
            "simulate",
            "--duration",
            "1",
            "--set",
            "string.elements=1",
            "--scenario",
            "well.json",
            "--out",
            "s",
        ],
    );
    assert!(!r.ok && r.stderr.contains("profiles"), "{}", r.stderr);
}
