//! Regression tests for the FMI items of the second hardening pass (issue 12, items 2-11
//! and 16; docs/hardening.md, section "FMI API, second pass"). Each test fails on the
//! commit before the fixes (2b177bd): a hang (run under a timeout), a crafted or corrupted
//! FMU state that was accepted, a step that returned OK without advancing, or a logging
//! or status rule of the standard that was not kept.

mod fmi_driver;
use ciborium::Value;
use drillsim::fmi::types::*;
use drillsim::fmi::*;
use fmi_driver::{instantiate, instantiate_logging, seal, Env};
use std::ffi::CString;

const BIT_DEPTH: u32 = 200;
const HOOKLOAD: u32 = 0;

/// Runs `f` on another thread; fails if it takes longer than `secs` (a hang).
fn within<T: Send + 'static>(secs: u64, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(std::time::Duration::from_secs(secs))
        .expect("the call hangs (no answer within the timeout)")
}

/// An instance (no logger) past initialization, started at `start` with an optional stop.
unsafe fn running(start: f64, stop: Option<f64>) -> fmi2Component {
    let c = instantiate(c"hardening", None);
    let (defined, stop) = (stop.is_some() as fmi2Boolean, stop.unwrap_or(0.0));
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, start, defined, stop), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    c
}

/// The serialized FMU state of a default instance after 0.1 s.
fn valid_state() -> Vec<u8> {
    unsafe {
        let c = running(0.0, None);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
        serialized_and_freed(c)
    }
}

/// The serialized FMU state of instance `c`, which is then freed.
///
/// # Safety
/// `c` is a live instance.
unsafe fn serialized_and_freed(c: fmi2Component) -> Vec<u8> {
    let bytes = fmi_driver::serialized(c);
    fmi2FreeInstance(c);
    bytes
}

/// The record of a serialized state, as CBOR.
fn record(bytes: &[u8]) -> Value {
    ciborium::from_reader(&bytes[state::TAG.len()..]).unwrap()
}

/// The field `key` of a CBOR map.
fn field<'a>(v: &'a mut Value, key: &str) -> &'a mut Value {
    let m = v.as_map_mut().expect("a map");
    &mut m
        .iter_mut()
        .find(|(k, _)| k.as_text() == Some(key))
        .expect(key)
        .1
}

/// A valid state with `edit` applied to its record, sealed with a valid checksum.
fn crafted(edit: impl FnOnce(&mut Value)) -> Vec<u8> {
    let mut v = record(&valid_state());
    edit(&mut v);
    let mut out = state::TAG.to_vec();
    ciborium::into_writer(&v, &mut out).unwrap();
    seal(out)
}

/// Deserializes `bytes` into a fresh instance; Ok with the instance restored to it (and
/// one step taken) or Err with the status and the logged message.
fn load(bytes: &[u8]) -> Result<(), (fmi2Status, String)> {
    let env = Box::<Env>::default();
    unsafe {
        let c = instantiate(c"load", Some(&env));
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let p = bytes.as_ptr() as *const fmi2Byte;
        let st = fmi2DeSerializeFMUstate(c, p, bytes.len(), &mut s);
        let r = if st == fmi2OK {
            assert_eq!(fmi2SetFMUstate(c, s), fmi2OK);
            let mut t = 0.0;
            let _ = fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t);
            let _ = fmi2DoStep(c, t, 0.01, fmi2True);
            Ok(())
        } else {
            Err((st, env.last_error.borrow().clone()))
        };
        assert_eq!(env.panics.get(), 0, "a panic: {}", env.last_error.borrow());
        fmi2FreeInstance(c);
        r
    }
}

fn refused(what: &str, bytes: &[u8]) {
    match load(bytes) {
        Err((st, msg)) => {
            assert_eq!(st, fmi2Error, "{what}");
            assert!(msg.contains("FMU state"), "{what}: {msg}");
        }
        Ok(()) => panic!("{what}: accepted"),
    }
}

/// Item 2: a state just below the first power of two at which solver.step no longer
/// advances the time (where half a unit in the last place exceeds the step: 2^40 s for
/// 1e-4 s, 2^44 s for the default 1e-3 s). The first step crosses it: an error, not a hang.
#[test]
fn a_step_across_the_time_where_the_step_stops_advancing_is_an_error_not_a_hang() {
    let step = drillsim::Params::default().solver.step;
    let t0 = 2f64.powi((53.0 + step.log2()).floor() as i32 + 1) - 0.25;
    let edge = t0 + 0.25;
    assert!(
        t0 + step != t0 && edge + step == edge,
        "the step stops advancing at {edge} s"
    );
    let bytes = crafted(|v| *field(field(v, "sim"), "time") = Value::Float(t0));
    let status = within(20, move || unsafe {
        let c = instantiate(c"big", None);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let p = bytes.as_ptr() as *const fmi2Byte;
        assert_eq!(fmi2DeSerializeFMUstate(c, p, bytes.len(), &mut s), fmi2OK);
        assert_eq!(fmi2SetFMUstate(c, s), fmi2OK);
        let st = fmi2DoStep(c, t0, 1.0, fmi2True);
        fmi2FreeInstance(c);
        st
    });
    assert_eq!(status, fmi2Error);
}

/// Item 3: a state with an empty input table, or with an averaging window without its
/// per-layer slots, panicked on the next step. Both are refused when decoded.
#[test]
fn crafted_states_that_panicked_are_refused() {
    refused(
        "empty input table",
        &crafted(|v| {
            *field(field(v, "sim"), "hookload") =
                Value::Map(vec![(Value::Text("Table".into()), Value::Array(vec![]))]);
        }),
    );
    refused(
        "window without per-layer slots",
        &crafted(|v| {
            let sim = field(v, "sim");
            let running = field(sim, "running").clone();
            let text = |s: &str| Value::Text(s.into());
            *field(sim, "window") = Value::Map(vec![
                (text("start"), Value::Float(0.0)),
                (text("end"), Value::Float(10.0)),
                (text("total"), running.clone()),
                (text("per_layer"), Value::Array(vec![])),
                (text("whole_periods"), running.clone()),
                (text("periods"), Value::Integer(0.into())),
                (text("current_period"), running),
                (text("seen_period"), Value::Null),
                (text("tracking"), Value::Bool(true)),
            ]);
        }),
    );
}

/// Item 4: every single-bit flip of a serialized state is refused (the checksum), spread
/// over the whole blob.
#[test]
fn single_bit_flips_of_a_state_are_all_refused() {
    let good = valid_state();
    assert!(load(&good).is_ok());
    // The crafted states of these tests are refused for what was changed, not for how
    // they were re-encoded: an unchanged re-encoded record loads.
    assert!(load(&crafted(|_| {})).is_ok());
    let bits = good.len() * 8;
    for k in 0..200 {
        let bit = k * bits / 200 + k % 8;
        let mut bad = good.clone();
        bad[bit / 8] ^= 1 << (bit % 8);
        assert!(load(&bad).is_err(), "flip of bit {bit} of {bits} accepted");
    }
}

/// Item 4: decoded states are checked for every invariant: input slots in range and
/// consistent with the simulation, surface cell size, bounded finite velocities.
#[test]
fn decoded_states_breaking_an_invariant_are_refused() {
    let slot = |v: &mut Value, key: &str, x: f64| {
        let inputs = field(v, "inputs").as_array_mut().unwrap();
        *field(&mut inputs[0], key) = Value::Float(x);
    };
    refused("input slot 1e308", &crafted(|v| slot(v, "value", 1e308)));
    // Slot 1 N, simulation 420 kN: what was reported and what was simulated differ.
    refused("mismatched slots", &crafted(|v| slot(v, "value", 1.0)));
    for cell in [-1e-3, 1e-300, 0.0] {
        refused(
            &format!("cell {cell}"),
            &crafted(|v| *field(field(field(v, "sim"), "surface"), "cell") = Value::Float(cell)),
        );
    }
    let fast = crafted(|v| {
        let vel = field(field(v, "sim"), "velocity").as_array_mut().unwrap();
        vel[1] = Value::Float(1e150);
    });
    refused("velocity 1e150", &fast);
    // The refusal names the coordinate, its value and its bound.
    let msg = load(&fast).unwrap_err().1;
    assert!(
        msg.contains(
            "the velocity of the bit angle Phi_b, 1e150 rad/s, is out of bounds (10000 rad/s)"
        ),
        "{msg}"
    );
}

/// Item 5: a start time so large that the step is below the time's resolution is an
/// error (it returned OK with the time frozen), and an importer 1 s behind at epoch
/// seconds is refused (it got OK and no progress); at epoch seconds the steps advance.
#[test]
fn huge_start_times_refuse_steps_that_cannot_advance() {
    unsafe {
        for start in [1e17, 1e300] {
            let c = running(start, None);
            assert_eq!(fmi2DoStep(c, start, 0.01, fmi2True), fmi2Error, "{start}");
            fmi2FreeInstance(c);
        }
        let start = 1.7e9;
        let c = running(start, None);
        assert_eq!(fmi2DoStep(c, start - 1.0, 0.01, fmi2True), fmi2Error);
        let mut t = start;
        for _ in 0..100 {
            assert_eq!(fmi2DoStep(c, t, 0.01, fmi2True), fmi2OK);
            t += 0.01;
        }
        let mut now = 0.0;
        assert_eq!(
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut now),
            fmi2OK
        );
        // The FMU keeps its own grid of whole internal steps and follows this importer's
        // sums (each rounds 0.01 to 0.0099999904 s at 1.7e9 s) only when they drift
        // more than half the accepted rounding from it (docs/cosimulation.md 4): its time is
        // within that half, 4.8e-7 s, of the importer's.
        assert!(
            (now - t).abs() <= 0.5 * (1e-9 + 4.0 * 2.384185791015625e-7),
            "{now} {t}"
        );
        let mut depth = 0.0;
        assert_eq!(fmi2GetReal(c, &BIT_DEPTH, 1, &mut depth), fmi2OK);
        fmi2FreeInstance(c);
        // The same second from start time 0: the steps differ by the rounding of the
        // importer's time (2.4e-7 s at 1.7e9 s), the depths by as little.
        let c = running(0.0, None);
        assert_eq!(fmi2DoStep(c, 0.0, t - start, fmi2True), fmi2OK);
        let mut reference = 0.0;
        assert_eq!(fmi2GetReal(c, &BIT_DEPTH, 1, &mut reference), fmi2OK);
        fmi2FreeInstance(c);
        assert!(
            depth > 0.0 && (depth - reference).abs() < 1e-6 * reference,
            "{depth} {reference}"
        );
    }
}

/// Item 6: a subnormal step before normal ones leaves the run where it would be without
/// it (the warm start's scale h / last step overflowed to inf).
#[test]
fn a_subnormal_step_does_not_disturb_the_run() {
    let depth_at_10s = |tiny: bool| unsafe {
        let c = running(0.0, None);
        let mut t = 0.0;
        if tiny {
            assert_eq!(fmi2DoStep(c, 0.0, 5e-324, fmi2True), fmi2OK);
            t = 5e-324;
        }
        for k in 0..1000 {
            let next = (k + 1) as f64 * 0.01;
            assert_eq!(fmi2DoStep(c, t, next - t, fmi2True), fmi2OK);
            t = next;
        }
        let mut depth = 0.0;
        assert_eq!(fmi2GetReal(c, &BIT_DEPTH, 1, &mut depth), fmi2OK);
        fmi2FreeInstance(c);
        depth
    };
    let (with, without) = (depth_at_10s(true), depth_at_10s(false));
    assert!(
        (with - without).abs() < 1e-9 * without,
        "{with} vs {without}"
    );
}

/// Item 7: h = 0 is an error (the standard asks for h > 0).
#[test]
fn a_zero_step_is_an_error() {
    unsafe {
        let c = running(0.0, None);
        assert_eq!(fmi2DoStep(c, 0.0, 0.0, fmi2True), fmi2Error);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), fmi2OK);
        fmi2FreeInstance(c);
    }
}

/// Item 8: a step past a defined stopTime is an error; up to it is fine.
#[test]
fn stop_time_is_honoured() {
    unsafe {
        let c = running(0.0, Some(0.05));
        assert_eq!(fmi2DoStep(c, 0.0, 0.05, fmi2True), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.05, 0.01, fmi2True), fmi2Error);
        fmi2FreeInstance(c);
        let c = instantiate(c"stop", None);
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 1.0, fmi2True, 0.5),
            fmi2Error
        );
        fmi2FreeInstance(c);
    }
}

/// Item 10: switching on a list of categories makes them the only ones (logAll stays
/// off), and under logAll each doStep is traced once.
#[test]
fn debug_logging_honours_its_categories_and_traces_each_step_once() {
    let env = Box::<Env>::default();
    unsafe {
        let c = instantiate_logging(c"log", Some(&env), true);
        let events = [c"logEvents".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, events.as_ptr()), fmi2OK);
        let before = env.log_all.get();
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        for k in 0..10 {
            assert_eq!(fmi2DoStep(c, k as f64 * 0.01, 0.01, fmi2True), fmi2OK);
        }
        assert_eq!(
            env.log_all.get(),
            before,
            "logAll messages with only logEvents on"
        );
        let all = [c"logAll".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, all.as_ptr()), fmi2OK);
        let before = env.log_all.get();
        for k in 10..20 {
            assert_eq!(fmi2DoStep(c, k as f64 * 0.01, 0.01, fmi2True), fmi2OK);
        }
        assert_eq!(env.log_all.get() - before, 10, "one trace per doStep");
        fmi2FreeInstance(c);
    }
}

/// Item 11: status queries this FMU cannot answer return fmi2Discard, as the
/// Reference-FMUs do.
#[test]
fn unanswerable_status_queries_return_discard() {
    unsafe {
        let c = running(0.0, None);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), fmi2OK);
        let mut st = 0;
        assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, &mut st), fmi2Discard);
        let mut i = 0;
        assert_eq!(
            fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i),
            fmi2Discard
        );
        let mut s = std::ptr::null();
        assert_eq!(
            fmi2GetStringStatus(c, fmi2PendingStatus, &mut s),
            fmi2Discard
        );
        let mut b = 0;
        assert_eq!(
            fmi2GetBooleanStatus(c, fmi2DoStepStatus, &mut b),
            fmi2Discard
        );
        let mut t = 0.0;
        assert_eq!(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
        assert_eq!(t, 0.01);
        fmi2FreeInstance(c);
    }
}

/// Item 16: a message that echoes a huge JSON key is cut to a bounded length.
#[test]
fn a_huge_message_is_truncated() {
    let env = Box::<Env>::default();
    let key = "k".repeat(1 << 20);
    let doc = CString::new(format!("{{\"{key}\": 1}}")).unwrap();
    unsafe {
        let c = instantiate(c"huge", Some(&env));
        let vr = 126u32; // formation
        let p = doc.as_ptr();
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2SetString(c, &vr, 1, &p), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Error);
        fmi2FreeInstance(c);
    }
    let longest = env.longest.get();
    assert!(
        longest > 100 && longest < 5000,
        "a message of {longest} bytes"
    );
    assert!(env.last_error.borrow().contains("more bytes cut"));
}

/// Keeps HOOKLOAD used: an input out of its range is refused when set (the range the
/// decoded-state checks of item 4 rely on).
#[test]
fn an_input_outside_its_range_is_refused() {
    unsafe {
        let c = running(0.0, None);
        assert_eq!(fmi2SetReal(c, &HOOKLOAD, 1, &1e308), fmi2Error);
        assert_eq!(fmi2SetReal(c, &HOOKLOAD, 1, &400e3), fmi2OK);
        fmi2FreeInstance(c);
    }
}

/// Item 4, before initialization: a state saved in Instantiated mode carries no
/// simulation, only the parameters; one with a non-finite parameter is refused (it was
/// accepted, and the instance then held `string.M_a` = inf, which no fmi2SetReal allows).
#[test]
fn a_state_from_before_initialization_with_a_non_finite_parameter_is_refused() {
    let instantiated_state = || unsafe {
        let env = Box::<Env>::default();
        let c = instantiate(c"before", Some(&env));
        serialized_and_freed(c)
    };
    let with_mass = |x: f64| {
        let mut v = record(&instantiated_state());
        *field(field(field(&mut v, "params"), "string"), "m_a") = Value::Float(x);
        let mut out = state::TAG.to_vec();
        ciborium::into_writer(&v, &mut out).unwrap();
        seal(out)
    };
    // The same edit with a finite value is accepted: the refusal is the value's.
    assert!(load(&with_mass(1e4)).is_ok(), "a finite mass must load");
    for x in [f64::INFINITY, f64::NAN] {
        refused(&format!("string.M_a = {x}"), &with_mass(x));
    }
}
