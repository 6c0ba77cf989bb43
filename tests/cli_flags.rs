//! The flags of the command line (issue 12 item 15, issue 16's CLI items), run as the
//! built binary under a deadline: mistakes worded as flag errors with the closest name,
//! `simulate`'s flags against the scenario file they stand for, and input files read as
//! their interpolation says.

mod cli_support;
use cli_support::*;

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
fn the_order_of_set_flags_does_not_matter() {
    // 500 elements need a step below 1e-3 s for the explicit chain (the 2e-4 s default is
    // below it): in either order the pair with a fine step runs, with a coarse step the
    // explicit chain's elements are refused under their own flag, naming the field (the
    // default scheme, auto, then steps the chain implicitly).
    let dir = scratch("set-order");
    let pair = ["string.elements=500", "solver.step=1e-4"];
    for order in [[pair[0], pair[1]], [pair[1], pair[0]]] {
        let args = [
            "simulate",
            "--out",
            "o",
            "--duration",
            "0.01",
            "--output-interval",
            "0.01",
            "--set",
            order[0],
            "--set",
            order[1],
        ];
        let r = drillsim(&dir, &args);
        assert!(r.ok, "{order:?} was refused: {}", r.stderr);
    }
    refused(
        &dir,
        &[
            "simulate",
            "--duration",
            "0.01",
            "--set",
            "solver.pipe_scheme=explicit",
            "--set",
            "solver.step=1e-3",
            "--set",
            "string.elements=500",
        ],
        &[
            "flag `--set string.elements=500`",
            "parameters.string.elements",
            "solver.step",
        ],
    );
    // A duration shorter than the scenario's output interval, fixed by the later flag.
    let r = drillsim(
        &dir,
        &[
            "simulate",
            "--out",
            "p",
            "--duration",
            "0.005",
            "--output-interval",
            "0.005",
        ],
    );
    assert!(r.ok, "{}", r.stderr);
    refused(
        &dir,
        &["simulate", "--output-interval", "2", "--duration", "1"],
        &["flag `--output-interval 2`", "must not exceed duration"],
    );
}
