//! What the command-line tests share: a scratch folder, the built binary run under a
//! deadline (a hang or a run that should have been refused fails instead of stalling),
//! and small readers of its CSV output.
#![allow(dead_code)] // each test file uses a part

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A fresh scratch folder under target/.
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub struct Run {
    pub ok: bool,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `drillsim args` in `dir`; fails the test if it has not ended after `secs`.
pub fn drillsim_within(secs: u64, dir: &Path, args: &[&str]) -> Run {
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

pub fn drillsim(dir: &Path, args: &[&str]) -> Run {
    drillsim_within(60, dir, args)
}

/// Runs the scenario document `scenario` in a scratch folder `name` and returns its
/// `summary.json`; fails the test if the run is refused.
pub fn summary_of(name: &str, scenario: &str) -> serde_json::Value {
    let dir = scratch(name);
    std::fs::write(dir.join("s.json"), scenario).unwrap();
    let r = drillsim(&dir, &["simulate", "--scenario", "s.json", "--out", "out"]);
    assert!(r.ok, "{}", r.stderr);
    serde_json::from_slice(&std::fs::read(dir.join("out/summary.json")).unwrap()).unwrap()
}

/// Expects a refusal whose message contains every one of `parts`.
pub fn refused(dir: &Path, args: &[&str], parts: &[&str]) -> String {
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

pub fn read(path: impl AsRef<Path>) -> String {
    std::fs::read_to_string(path.as_ref())
        .unwrap_or_else(|e| panic!("{}: {e}", path.as_ref().display()))
}

pub fn write(path: impl AsRef<Path>, text: &str) {
    std::fs::write(path, text).unwrap();
}

pub fn header(csv: &str) -> Vec<String> {
    csv.lines()
        .next()
        .unwrap()
        .split(',')
        .map(String::from)
        .collect()
}

/// The column `name` of a CSV document.
pub fn column(csv: &str, name: &str) -> Vec<f64> {
    let k = header(csv).iter().position(|h| h == name).unwrap();
    csv.lines()
        .skip(1)
        .map(|l| l.split(',').nth(k).unwrap().parse().unwrap())
        .collect()
}
