//! The spellings of fmpy and fmusim beside the command line's own: `--stop-time`,
//! `--start-value NAME VALUE`, `--output-variables`, `--output-file` (a file or `-`),
//! `--start-time 0`, sweeps' `-j N` and `variables --format csv|json` give what the
//! native options give.

mod cli_support;
use cli_support::*;

fn read(p: std::path::PathBuf) -> String {
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// summary.json without its wall time.
fn summary(p: std::path::PathBuf) -> serde_json::Value {
    let mut v: serde_json::Value = serde_json::from_str(&read(p)).unwrap();
    v.as_object_mut().unwrap().remove("wall_seconds");
    v
}

#[test]
fn fmpy_spellings_write_the_same_files() {
    let dir = scratch("fmpy-spellings");
    let fmpy = drillsim(
        &dir,
        &[
            "simulate",
            "--start-time",
            "0",
            "--stop-time",
            "3",
            "--start-value",
            "hookload",
            "400e3",
            "--start-value",
            "regulator.enabled",
            "false",
            "--output-variables",
            "bit.rop,bit.speed",
            "--output-file",
            "fmpy.csv",
            "--out",
            "a",
        ],
    );
    assert!(fmpy.ok, "{}", fmpy.stderr);
    let native = drillsim(
        &dir,
        &[
            "simulate",
            "--duration",
            "3",
            "--set",
            "hookload=400e3",
            "--set",
            "regulator.enabled=false",
            "--outputs",
            "bit.rop,bit.speed",
            "--out",
            "b",
        ],
    );
    assert!(native.ok, "{}", native.stderr);
    let csv = read(dir.join("b/timeseries.csv"));
    assert_eq!(read(dir.join("fmpy.csv")), csv);
    assert_eq!(read(dir.join("a/timeseries.csv")), csv);
    assert_eq!(
        summary(dir.join("a/summary.json")),
        summary(dir.join("b/summary.json"))
    );
    // To standard output: the CSV alone there, the summary on standard error.
    let piped = drillsim(
        &dir,
        &[
            "simulate",
            "--stop-time",
            "1",
            "--output-variables",
            "bit.rop",
            "--output-file",
            "-",
            "--out",
            "c",
        ],
    );
    assert!(piped.ok, "{}", piped.stderr);
    assert_eq!(piped.stdout, read(dir.join("c/timeseries.csv")));
    assert!(piped.stderr.contains("average ROP"), "{}", piped.stderr);
    refused(
        &dir,
        &["simulate", "--start-time", "5"],
        &["--start-time 5", "t = 0"],
    );
    refused(
        &dir,
        &["simulate", "--start-value", "bit.rop", "1"],
        &["--set bit.rop=1"],
    );
}

#[test]
fn jobs_give_the_serial_sweep() {
    let dir = scratch("fmpy-jobs");
    let vary = [
        "--vary",
        "hookload=400e3:420e3:3",
        "--vary",
        "regulator.enabled=false,true",
    ];
    let serial = drillsim(
        &dir,
        &[&["sweep", "--serial", "--out", "s.csv"][..], &vary].concat(),
    );
    let jobs = drillsim(
        &dir,
        &[&["sweep", "-j", "2", "--out", "j.csv"][..], &vary].concat(),
    );
    assert!(serial.ok && jobs.ok, "{} {}", serial.stderr, jobs.stderr);
    assert_eq!(read(dir.join("s.csv")), read(dir.join("j.csv")));
    refused(
        &dir,
        &[&["sweep", "-j", "0", "--out", "z.csv"][..], &vary].concat(),
        &["-j 0"],
    );
}

#[test]
fn the_variable_table_prints_as_csv_and_json() {
    let dir = scratch("fmpy-variables");
    let csv = drillsim(&dir, &["variables", "--format", "csv"]);
    let json = drillsim(&dir, &["variables", "--format", "json"]);
    assert!(csv.ok && json.ok);
    let n = drillsim::variables::VARIABLES.len();
    assert_eq!(csv.stdout.lines().count(), n + 1);
    assert!(csv
        .stdout
        .starts_with("name,value_reference,causality,type,unit,default,range,description\n"));
    let table: Vec<serde_json::Value> = serde_json::from_str(&json.stdout).unwrap();
    assert_eq!(table.len(), n);
    for (row, v) in table.iter().zip(drillsim::variables::VARIABLES) {
        assert_eq!(row["name"], v.name);
        assert_eq!(row["value_reference"], v.vr.to_string());
    }
}
