//! Regression tests of issue 25 ("one gate for every face"; docs/hardening.md, third
//! pass): each fails on ff27dc1, where the limits and checks lived in the command line
//! only. The faces here are the command line (the built binary, under a deadline), FMI
//! 2.0 and FMI 3.0 (the C API of this build) and the stability map; the Python package's
//! are in python/tests/test_package_gate.py.

mod cli_support;
mod fmi_driver;
use ciborium::Value;
use cli_support::*;
use drillsim::fmi::fmi3::types::*;
use drillsim::fmi::fmi3::*;
use drillsim::fmi::types::*;
use drillsim::fmi::*;
use fmi_driver::{instantiate, seal, Env};
use std::ffi::{c_char, c_void, CString};
use std::path::Path;

const HOOKLOAD: u32 = 0;

/// An FMI 2.0 instance logging into `env`, past initialization.
unsafe fn running2(env: &Env) -> fmi2Component {
    let c = instantiate(c"gate", Some(env));
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    c
}

unsafe extern "C" fn log3(env: *mut c_void, status: i32, _: *const c_char, msg: *const c_char) {
    if status == fmi3Error {
        let log = &*(env as *const std::cell::RefCell<Vec<String>>);
        let text = std::ffi::CStr::from_ptr(msg).to_string_lossy().into_owned();
        log.borrow_mut().push(text);
    }
}

/// An FMI 3.0 Co-Simulation instance logging its errors into `log`.
unsafe fn instantiate3(log: &std::cell::RefCell<Vec<String>>) -> fmi3Instance {
    let token = CString::new(xml3::instantiation_token()).unwrap();
    let c = fmi3InstantiateCoSimulation(
        c"gate3".as_ptr(),
        token.as_ptr(),
        std::ptr::null(),
        fmi3False,
        fmi3False,
        fmi3False,
        fmi3False,
        std::ptr::null(),
        0,
        log as *const _ as *mut c_void,
        Some(log3),
        None,
    );
    assert!(!c.is_null());
    c
}
use drillsim::fmi::fmi3::xml as xml3;

fn last_error(env: &Env) -> String {
    env.last_error.borrow().clone()
}

// --- Input ranges ------------------------------------------------------------------------

/// Inputs outside their declared ranges are refused on every face that sets them: a
/// scenario's constant and table, `--set`, an input file, and the stability map's axes.
#[test]
fn inputs_outside_their_ranges_are_refused_on_the_command_line() {
    let dir = scratch("gate-ranges");
    write(dir.join("neg.json"), r#"{"inputs": {"hookload": -1e9}}"#);
    refused(
        &dir,
        &["simulate", "--scenario", "neg.json"],
        &["inputs.hookload", "-1e9", "[0, 1e8] N"],
    );
    write(
        dir.join("table.json"),
        r#"{"inputs": {"topdrive.speed": [[0, 8], [10, 1000]]}}"#,
    );
    refused(
        &dir,
        &["simulate", "--scenario", "table.json"],
        &["inputs.topdrive.speed[1][1]", "1000", "[-100, 100] rad/s"],
    );
    refused(
        &dir,
        &["simulate", "--set", "hookload=1e12"],
        &["--set hookload=1e12", "1e12"],
    );
    write(dir.join("in.csv"), "time,hookload\n0,420e3\n1,-5\n");
    refused(
        &dir,
        &["simulate", "--input-file", "in.csv"],
        &["in.csv", "line 3, column `hookload`", "-5"],
    );
    refused(
        &dir,
        &["stability", "--speed-rpm", "5000:6000:2", "--out", "s"],
        &["topdrive.speed", "[-100, 100] rad/s"],
    );
}

/// fmi2SetRealInputDerivatives draws a line that may leave the range within the step: the
/// step is refused before it starts (the instance stays usable, and its own state is one
/// it accepts back); a step the line stays inside runs.
#[test]
fn a_derivative_that_takes_an_input_out_of_range_refuses_the_step() {
    let env = Box::<Env>::default();
    unsafe {
        let c = running2(&env);
        assert_eq!(fmi2SetReal(c, &HOOKLOAD, 1, &1e3), fmi2OK);
        let (order, slope) = (1, -1e4);
        assert_eq!(
            fmi2SetRealInputDerivatives(c, &HOOKLOAD, 1, &order, &slope),
            fmi2OK
        );
        // 1e3 - 1e4 * 0.05 = 500 N at the end: inside.
        assert_eq!(fmi2DoStep(c, 0.0, 0.05, fmi2True), fmi2OK);
        assert_eq!(
            fmi2SetRealInputDerivatives(c, &HOOKLOAD, 1, &order, &slope),
            fmi2OK
        );
        // From 500 N, 0.1 s at -1e4 N/s ends at -500 N: refused, naming the input.
        assert_eq!(fmi2DoStep(c, 0.05, 0.1, fmi2True), fmi2Error);
        let message = last_error(&env);
        // (-500 N to the rounding of the step's end on the grid of whole internal steps.)
        assert!(
            message.contains("`hookload`")
                && (message.contains("-500") || message.contains("-499.99999")),
            "{message}"
        );
        // Not in the error state: a shorter step inside the range runs, and the state
        // round-trips through serialization.
        assert_eq!(fmi2DoStep(c, 0.05, 0.01, fmi2True), fmi2OK);
        let bytes = fmi_driver::serialized(c);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let p = bytes.as_ptr() as *const fmi2Byte;
        assert_eq!(
            fmi2DeSerializeFMUstate(c, p, bytes.len(), &mut s),
            fmi2OK,
            "{}",
            last_error(&env)
        );
        assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2OK);
        fmi2FreeInstance(c);
    }
}

// --- Files and documents -----------------------------------------------------------------

/// A FIFO as --scenario is refused at once (it blocked until a writer came), and so is a
/// device as the FMU's library (it was read without end).
#[test]
fn only_regular_files_are_read_on_the_command_line() {
    let dir = scratch("gate-files");
    let fifo = dir.join("fifo.json");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let r = drillsim_within(10, &dir, &["simulate", "--scenario", "fifo.json"]);
    assert!(
        !r.ok && r.stderr.contains("not a regular file"),
        "{}",
        r.stderr
    );
    let r = drillsim_within(
        10,
        &dir,
        &["fmu", "--out", "x.fmu", "--library", "/dev/zero"],
    );
    assert!(
        !r.ok && r.stderr.contains("not a regular file"),
        "{}",
        r.stderr
    );
    assert!(!dir.join("x.fmu").exists());
}

/// A formation of more than 16 MiB (what a scenario file may hold) is refused by the set
/// itself on both FMI versions, before anything parses it.
#[test]
fn a_huge_formation_string_is_refused_by_the_set() {
    let vr = drillsim::variables::by_name("formation").unwrap().vr;
    let huge = CString::new(format!(
        "{{\"layers\": [{}]}}",
        "{\"thickness\": 1, \"epsilon\": 1e8, \"sigma\": 1e8, \"mu\": 0.5},".repeat(300_000)
    ))
    .unwrap();
    assert!(huge.as_bytes().len() > drillsim::limits::MAX_DOCUMENT_BYTES);
    let env = Box::<Env>::default();
    unsafe {
        let c = instantiate(c"huge", Some(&env));
        assert_eq!(fmi2SetString(c, &vr, 1, &huge.as_ptr()), fmi2Error);
        assert!(
            last_error(&env).contains("over the limit"),
            "{}",
            last_error(&env)
        );
        fmi2FreeInstance(c);
        let log = std::cell::RefCell::new(Vec::new());
        let c3 = instantiate3(&log);
        assert_eq!(fmi3SetString(c3, &vr, 1, &huge.as_ptr(), 1), fmi3Error);
        let errors = log.borrow().clone();
        assert!(
            errors.iter().any(|m| m.contains("over the limit")),
            "{errors:?}"
        );
        fmi3FreeInstance(c3);
    }
}

// --- JSON and wording --------------------------------------------------------------------

/// A key given twice is refused with its name: in a scenario file, in a formation given
/// with --set and in a formation set over FMI.
#[test]
fn duplicate_keys_are_refused_with_their_name() {
    let dir = scratch("gate-json");
    write(
        dir.join("dup.json"),
        r#"{"inputs": {"hookload": 300e3, "hookload": 420e3}}"#,
    );
    refused(
        &dir,
        &["simulate", "--scenario", "dup.json"],
        &["duplicate key `hookload`"],
    );
    let layer = r#"{"thickness": 1, "epsilon": 1e8, "epsilon": 2e8, "sigma": 1e8, "mu": 0.5}"#;
    let formation = format!(r#"{{"layers": [{layer}]}}"#);
    refused(
        &dir,
        &["simulate", "--set", &format!("formation={formation}")],
        &["duplicate key `epsilon`"],
    );
    let vr = drillsim::variables::by_name("formation").unwrap().vr;
    let text = CString::new(formation).unwrap();
    let env = Box::<Env>::default();
    unsafe {
        let c = instantiate(c"dup", Some(&env));
        assert_eq!(fmi2SetString(c, &vr, 1, &text.as_ptr()), fmi2Error);
        assert!(
            last_error(&env).contains("duplicate key `epsilon`"),
            "{}",
            last_error(&env)
        );
        fmi2FreeInstance(c);
    }
}

/// Numbers in messages are in %g style: 1e-300 is not spelled out with 300 zeros.
#[test]
fn numbers_in_messages_are_short() {
    let dir = scratch("gate-numbers");
    let message = refused(
        &dir,
        &["simulate", "--set", "hookload=-1e-300"],
        &["-1e-300"],
    );
    assert!(!message.contains("0.000"), "{message}");
}

/// A mistake inside the formation reaches an FMU's importer named by the FMI variable and
/// the place in its value, on both versions: no "scenario field" (an FMU has no scenario).
#[test]
fn fmi_errors_name_the_fmi_variable() {
    let vr = drillsim::variables::by_name("formation").unwrap().vr;
    let bad =
        CString::new(r#"{"layers": [{"thickness": -1, "epsilon": 1e8, "sigma": 1e8, "mu": 0.5}]}"#)
            .unwrap();
    let env = Box::<Env>::default();
    unsafe {
        let c = instantiate(c"wording", Some(&env));
        assert_eq!(fmi2SetString(c, &vr, 1, &bad.as_ptr()), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Error);
        let m = last_error(&env);
        assert!(
            m.contains("variable `formation`, at `layers[0].thickness`") && !m.contains("scenario"),
            "{m}"
        );
        fmi2FreeInstance(c);
        let log = std::cell::RefCell::new(Vec::new());
        let c3 = instantiate3(&log);
        assert_eq!(fmi3SetString(c3, &vr, 1, &bad.as_ptr(), 1), fmi3OK);
        assert_eq!(fmi3EnterInitializationMode(c3, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c3), fmi3Error);
        let errors = log.borrow().clone();
        assert!(
            errors
                .iter()
                .any(|m| m.contains("variable `formation`") && !m.contains("scenario")),
            "{errors:?}"
        );
        fmi3FreeInstance(c3);
    }
}

// --- Crafted FMU states ------------------------------------------------------------------

fn field<'a>(v: &'a mut Value, key: &str) -> &'a mut Value {
    let m = v.as_map_mut().expect("a map");
    &mut m
        .iter_mut()
        .find(|(k, _)| k.as_text() == Some(key))
        .expect(key)
        .1
}

/// One crafted state: its name, the edit of a valid record, what the refusal says.
type Craft = (&'static str, Box<dyn Fn(&mut Value)>, &'static str);

/// The edits of a valid record (taken after 0.1 s of the default DR) that break an
/// invariant, with what the refusal says.
fn crafts() -> Vec<Craft> {
    let float = |v: &mut Value| v.as_float().unwrap();
    vec![
        (
            "an output that is not the state's",
            Box::new(move |v| {
                let o = field(field(field(v, "sim"), "outputs"), "bit_rop");
                *o = Value::Float(float(o) * 2.0);
            }),
            "output `bit.rop`",
        ),
        (
            "a contraction of 5 m against a 0.15 m stroke",
            Box::new(|v| {
                let sim = field(v, "sim");
                let p = field(sim, "position").as_array_mut().unwrap();
                p[2] = Value::Float(5.0);
                // The output follows, so that only the stop is wrong.
                *field(field(sim, "outputs"), "contraction") = Value::Float(5.0);
            }),
            "contraction",
        ),
        (
            "a top-drive angle of 1e15 rad (a twist no step survives)",
            Box::new(|v| *field(field(v, "sim"), "topdrive_angle") = Value::Float(1e15)),
            "FMU state",
        ),
    ]
}

fn crafted_from(bytes: &[u8], edit: &dyn Fn(&mut Value)) -> Vec<u8> {
    let tag = drillsim::fmi::state::TAG.len();
    let mut v: Value = ciborium::from_reader(&bytes[tag..bytes.len() - 4]).unwrap();
    edit(&mut v);
    let mut out = bytes[..tag].to_vec();
    ciborium::into_writer(&v, &mut out).unwrap();
    seal(out)
}

/// With trailing bytes between the record and the checksum (sealed again).
fn with_trailing(bytes: &[u8]) -> Vec<u8> {
    let mut out = bytes[..bytes.len() - 4].to_vec();
    out.extend_from_slice(&[0xf6, 0xf6]);
    seal(out)
}

/// Loads each crafted state made from `valid` (and one with trailing bytes) with `load`
/// (accepted?, the last error message): each must be refused saying why.
fn each_crafted(valid: &[u8], load: impl Fn(&[u8]) -> (bool, String)) {
    let mut cases: Vec<(&str, Vec<u8>, &str)> = crafts()
        .into_iter()
        .map(|(what, edit, says)| (what, crafted_from(valid, &*edit), says))
        .collect();
    cases.push((
        "trailing bytes",
        with_trailing(valid),
        "bytes after the record",
    ));
    for (what, bytes, says) in cases {
        let (accepted, message) = load(&bytes);
        assert!(!accepted, "{what}: accepted");
        assert!(message.contains(says), "{what}: {message}");
    }
}

/// Crafted FMI 2.0 states with a valid checksum but inconsistent contents are refused;
/// the state they were made from is accepted.
#[test]
fn crafted_fmi2_states_breaking_an_invariant_are_refused() {
    let env = Box::<Env>::default();
    unsafe {
        let c = running2(&env);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
        let valid = fmi_driver::serialized(c);
        let load = |bytes: &[u8]| {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            let p = bytes.as_ptr() as *const fmi2Byte;
            let st = fmi2DeSerializeFMUstate(c, p, bytes.len(), &mut s);
            if st == fmi2OK {
                fmi2FreeFMUstate(c, &mut s);
            }
            (st, last_error(&env))
        };
        assert_eq!(load(&valid).0, fmi2OK);
        each_crafted(&valid, |bytes| {
            let (st, message) = load(bytes);
            (st == fmi2OK, message)
        });
        fmi2FreeInstance(c);
    }
}

/// The same crafted states through FMI 3.0.
#[test]
fn crafted_fmi3_states_breaking_an_invariant_are_refused() {
    let log = std::cell::RefCell::new(Vec::new());
    unsafe {
        let c = instantiate3(&log);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        let (mut event, mut terminate, mut early, mut last) = (0, 0, 0, 0.0);
        let st = fmi3DoStep(
            c,
            0.0,
            0.1,
            1,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        );
        assert_eq!(st, fmi3OK);
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut s), fmi3OK);
        let mut n = 0;
        assert_eq!(fmi3SerializedFMUStateSize(c, s, &mut n), fmi3OK);
        let mut valid = vec![0u8; n];
        assert_eq!(fmi3SerializeFMUState(c, s, valid.as_mut_ptr(), n), fmi3OK);
        assert_eq!(fmi3FreeFMUState(c, &mut s), fmi3OK);
        let load = |bytes: &[u8]| {
            let mut s: fmi3FMUState = std::ptr::null_mut();
            let st = fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut s);
            if st == fmi3OK {
                fmi3FreeFMUState(c, &mut s);
            }
            (st, log.borrow().last().cloned().unwrap_or_default())
        };
        assert_eq!(load(&valid).0, fmi3OK, "{:?}", log.borrow());
        each_crafted(&valid, |bytes| {
            let (st, message) = load(bytes);
            (st == fmi3OK, message)
        });
        fmi3FreeInstance(c);
    }
}

// --- The stability map -------------------------------------------------------------------

/// Degenerate maps are errors, never panics or endless work: tiny speeds (the slowest
/// speed the discretization resolves is named), 601 intervals, 1e8 points, 50 elements.
#[test]
fn degenerate_stability_maps_are_refused_before_they_run() {
    let dir = scratch("gate-stability");
    let map = |extra: &[&str], parts: &[&str]| {
        let mut args = vec!["stability", "--out", "s", "--hookload", "400e3:420e3:2"];
        args.extend_from_slice(extra);
        refused(&dir, &args, parts)
    };
    for speeds in ["1e-20:2e-20:2", "1e-150:2e-150:2", "1e-80:1e-79:2"] {
        let message = map(
            &["--speed-rpm", speeds],
            &["too slow", "slowest speed it resolves"],
        );
        assert!(!message.contains("panicked"), "{message}");
    }
    map(
        &["--speed-rpm", "100:110:2", "--intervals", "601"],
        &["intervals", "601", "[2, 600]"],
    );
    map(
        &["--speed-rpm", "100:110:2", "--intervals", "1"],
        &["intervals", "[2, 600]"],
    );
    refused(
        &dir,
        &[
            "stability",
            "--out",
            "s",
            "--hookload",
            "1:2:10000",
            "--speed-rpm",
            "20:200:10000",
        ],
        &["map points", "100000000"],
    );
    // 300 elements: the generator's dense eigenvalue solve is of order ~1600 (the band
    // solves made 50 elements a map of seconds).
    write(
        dir.join("n300.json"),
        r#"{"parameters": {"string.elements": 300}}"#,
    );
    let message = map(
        &["--scenario", "n300.json", "--speed-rpm", "100:200:37"],
        &["estimated CPU time", "--allow-large"],
    );
    assert!(!message.contains("panicked"), "{message}");
    assert!(!dir.join("s").join("stability.csv").exists());
}

/// The library answers a degenerate point with an error too: the tiny-speed
/// linearization whose SVD panicked, and an unresolved discretization.
#[test]
fn the_map_returns_errors_for_degenerate_linearizations() {
    use drillsim::stability::map::analyse;
    use drillsim::stability::Discretization;
    let p = drillsim::Params::default();
    for rpm in [1e-20, 1e-80, 1e-150] {
        let speed = rpm * std::f64::consts::PI / 30.0;
        let r = analyse(&p, 400e3, speed, Discretization::default());
        match r {
            Err(drillsim::Error::InvalidInput { name, reason, .. }) => {
                assert_eq!(name, "topdrive.speed");
                assert!(reason.contains("too slow"), "{reason}");
            }
            other => panic!("{rpm} rpm: {other:?}"),
        }
    }
    // Zero and negative speeds do not drill: reported so, as before.
    let still = analyse(&p, 400e3, 0.0, Discretization::default()).unwrap();
    assert_eq!(still.verdict(), "not drilling");
}

// --- Output streams and interrupts -------------------------------------------------------

/// A full disk and a closed pipe on standard output are errors with a message and exit
/// code 2, not a panic. (The pipe's reader closes its end at once; the writer starts half
/// a second later.)
#[test]
fn a_full_disk_or_a_closed_pipe_is_an_error() {
    let bin = env!("CARGO_BIN_EXE_drillsim");
    for command in [
        format!("'{bin}' variables > /dev/full"),
        format!(
            "set -o pipefail; {{ sleep 0.5; exec '{bin}' variables; }} | {{ exec 0<&-; sleep 2; }}"
        ),
    ] {
        let out = std::process::Command::new("bash")
            .arg("-c")
            .arg(&command)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{command}: {stderr}");
        assert!(
            stderr.contains("error: standard output") && !stderr.contains("panicked"),
            "{command}: {stderr}"
        );
    }
}

/// SIGINT and SIGTERM during a run remove its temporary files (each ~70 MB was left) and
/// leave the previous outputs; the exit code is 128 + the signal.
#[test]
fn signals_remove_the_temporary_files() {
    let dir = scratch("gate-signals");
    let temps = |out: &Path| -> Vec<String> {
        std::fs::read_dir(out)
            .map(|d| {
                d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                    .filter(|n| n.ends_with(".tmp"))
                    .collect()
            })
            .unwrap_or_default()
    };
    for (signal, code) in [("INT", 130), ("TERM", 143)] {
        let out = dir.join(signal);
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_drillsim"))
            .args([
                "simulate",
                "--duration",
                "1000",
                "--set",
                "solver.step=1e-5",
            ])
            .arg("--out")
            .arg(&out)
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Wait (up to 30 s) until the run has opened its temporary files.
        let start = std::time::Instant::now();
        while temps(&out).len() < 3 {
            assert!(start.elapsed().as_secs() < 30, "no temporary files");
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let killed = std::process::Command::new("kill")
            .args([format!("-{signal}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(code), "SIG{signal}");
        assert!(temps(&out).is_empty(), "SIG{signal} left {:?}", temps(&out));
        assert!(!out.join("timeseries.csv").exists());
    }
}

/// `drillsim plot` of a column of +-1e308 ends (it spun forever in the axis's ticks).
#[test]
fn plotting_huge_values_ends() {
    let dir = scratch("gate-plot");
    std::fs::create_dir_all(dir.join("run")).unwrap();
    write(
        dir.join("run").join("timeseries.csv"),
        "time,bit.rop\n0,1e308\n1,-1e308\n2,1.7976931348623157e308\n",
    );
    let r = drillsim_within(30, &dir, &["plot", "--run", "run", "--columns", "bit.rop"]);
    assert!(r.ok, "{}", r.stderr);
    assert!(dir.join("run").join("plot-bit_rop.png").exists());
}
