//! The FMI 3.0 Co-Simulation API (`DrillString3.fmu`) against the FMI 2.0 one, both from
//! the same library and variable table: with no early return the results are equal to
//! 1e-12; with early return the sequence of returns matches the FMI 2.0 run's stick,
//! slip, lift-off and touch-down events to one internal step; FMU states roll back and
//! serialize; the FMI 2.0 bad-call checks are mirrored; and the event times located inside
//! the internal step are checked against a run with a 100 times finer step.

mod fmi_driver;
use drillsim::cosim::Slave;
use drillsim::fmi::fmi3;
use drillsim::fmi::fmi3::types::*;
use drillsim::fmi::fmi3::*;
use drillsim::fmi::types::*;
use drillsim::fmi::*;
use drillsim::outputs::EventKind;
use drillsim::variables::{outputs, VarType};
use fmi_driver::three::{expect_error, instantiate3, log3, serialize3, Log3};
use fmi_driver::{instantiate, Env};
use std::ffi::{c_void, CString};

const H: f64 = 0.01;
const HOOKLOAD: u32 = 0;
const SOLVER_STEP: f64 = 1e-4;

/// The value references of the Real outputs.
fn real_outputs() -> Vec<u32> {
    outputs()
        .filter(|v| v.var_type() == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// An FMI 3.0 instance in step mode, in the transient into stick-slip (hookload step to
/// 300 kN at t = 0).
unsafe fn running3(log: &Log3, early: bool) -> fmi3Instance {
    let c = instantiate3(log, false, early);
    assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
    assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
    assert_eq!(fmi3SetFloat64(c, &HOOKLOAD, 1, &300e3, 1), fmi3OK);
    c
}

/// The same on FMI 2.0.
/// `fmi3DoStep` of one `H` from 0 with no event handling, its flags discarded: for the
/// calls that must be refused.
unsafe fn step_from_zero(instance: fmi3Instance) -> fmi3Status {
    let (mut e, mut t, mut r, mut l) = (0, 0, 0, 0.0);
    fmi3DoStep(instance, 0.0, H, 1, &mut e, &mut t, &mut r, &mut l)
}

unsafe fn running2(env: &Env) -> fmi2Component {
    let c = instantiate(c"two", Some(env));
    let events = [c"logEvents".as_ptr(), c"logStatusError".as_ptr()];
    assert_eq!(fmi2SetDebugLogging(c, fmi2True, 2, events.as_ptr()), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    assert_eq!(fmi2SetReal(c, &HOOKLOAD, 1, &300e3), fmi2OK);
    c
}

#[test]
fn without_early_return_fmi3_equals_fmi2() {
    let vrs = real_outputs();
    let (env, log) = (Box::<Env>::default(), Log3::default());
    unsafe {
        let (c2, c3) = (running2(&env), running3(&log, false));
        let (mut a, mut b) = (vec![0.0; vrs.len()], vec![0.0; vrs.len()]);
        for k in 0..1000 {
            let t = k as f64 * H;
            let next = (k + 1) as f64 * H;
            assert_eq!(fmi2DoStep(c2, t, next - t, fmi2True), fmi2OK);
            let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            let st = fmi3DoStep(c3, t, next - t, 1, &mut e, &mut term, &mut early, &mut last);
            assert_eq!((st, early, last), (fmi3OK, 0, next));
            assert_eq!(
                fmi2GetReal(c2, vrs.as_ptr(), vrs.len(), a.as_mut_ptr()),
                fmi2OK
            );
            let n = vrs.len();
            assert_eq!(
                fmi3GetFloat64(c3, vrs.as_ptr(), n, b.as_mut_ptr(), n),
                fmi3OK
            );
            for ((x, y), vr) in a.iter().zip(&b).zip(&vrs) {
                assert!(
                    (x - y).abs() <= 1e-12 * x.abs().max(1.0),
                    "vr {vr} at {next}: {x} vs {y}"
                );
            }
        }
        assert!(env.events.borrow().len() >= 2, "the run has events");
        fmi2FreeInstance(c2);
        fmi3FreeInstance(c3);
    }
}

/// The FMI 2.0 event log's (kind, time) of the bit's contact events.
fn fmi2_events(env: &Env) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    for m in env.events.borrow().iter() {
        // "t = 0.1234 s: stick (layer 0)"
        let rest = m.strip_prefix("t = ").unwrap();
        let (t, rest) = rest.split_once(" s: ").unwrap();
        let kind = rest.split(" (").next().unwrap();
        if kind != "layer entry" && !kind.starts_with("solver") {
            out.push((kind.to_string(), t.parse().unwrap()));
        }
    }
    out
}

#[test]
fn early_returns_match_the_fmi2_events_to_one_internal_step() {
    let (env, log) = (Box::<Env>::default(), Log3::default());
    let end = 10.0;
    unsafe {
        let c2 = running2(&env);
        for k in 0..1000 {
            let t = k as f64 * H;
            assert_eq!(fmi2DoStep(c2, t, (k + 1) as f64 * H - t, fmi2True), fmi2OK);
        }
        fmi2FreeInstance(c2);
        let expected = fmi2_events(&env);
        assert!(expected.len() >= 3, "{expected:?}");

        let c3 = running3(&log, true);
        let cats = [c"logEvents".as_ptr(), c"logStatusError".as_ptr()];
        assert_eq!(fmi3SetDebugLogging(c3, fmi3True, 2, cats.as_ptr()), fmi3OK);
        let mut returns = Vec::new();
        let mut t = 0.0;
        let mut k = 1;
        while t < end {
            let next = k as f64 * H;
            let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            let st = fmi3DoStep(c3, t, next - t, 1, &mut e, &mut term, &mut early, &mut last);
            assert_eq!(st, fmi3OK, "{:?}", log.errors());
            if early != 0 {
                assert!(last > t && last < next, "{t} {last} {next}");
                returns.push(last);
            } else {
                assert_eq!(last, next);
                k += 1;
            }
            t = last;
        }
        fmi3FreeInstance(c3);
        // Each FMI 2.0 event (not at a communication point, where no early return is
        // needed) has an early return within one internal step, and every early return is
        // one of the events.
        let inside: Vec<f64> = expected
            .iter()
            .map(|e| e.1)
            .filter(|t| ((t / H).round() * H - t).abs() > 1e-9)
            .collect();
        assert!(!inside.is_empty());
        for t in &inside {
            assert!(
                returns.iter().any(|r| (r - t).abs() <= SOLVER_STEP * 1.001),
                "event at {t}: {returns:?}"
            );
        }
        for r in &returns {
            assert!(
                expected
                    .iter()
                    .any(|e| (e.1 - r).abs() <= SOLVER_STEP * 1.001),
                "return at {r}: {expected:?}"
            );
        }
        let located = log
            .0
            .borrow()
            .iter()
            .filter(|m| m.2.contains("located at"))
            .count();
        assert_eq!(located, returns.len());
    }
}

#[test]
fn fmi3_states_roll_back_and_serialize() {
    let log = Log3::default();
    let vrs = real_outputs();
    let n = vrs.len();
    unsafe {
        let c = running3(&log, false);
        let step = |c: fmi3Instance, t: f64, h: f64| {
            let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            assert_eq!(
                fmi3DoStep(c, t, h, 1, &mut e, &mut term, &mut early, &mut last),
                fmi3OK
            );
        };
        step(c, 0.0, 0.5);
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut s), fmi3OK);
        step(c, 0.5, 0.5);
        let mut first = vec![0.0; n];
        assert_eq!(
            fmi3GetFloat64(c, vrs.as_ptr(), n, first.as_mut_ptr(), n),
            fmi3OK
        );
        // Roll back and redo: bit-identical.
        assert_eq!(fmi3SetFMUState(c, s), fmi3OK);
        step(c, 0.5, 0.5);
        let mut again = vec![0.0; n];
        assert_eq!(
            fmi3GetFloat64(c, vrs.as_ptr(), n, again.as_mut_ptr(), n),
            fmi3OK
        );
        assert_eq!(first, again);
        // Serialize, deserialize into a fresh instance, redo: bit-identical.
        let mut bytes = serialize3(c, s);
        let size = bytes.len();
        let other = instantiate3(&log, false, false);
        let mut s2: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(other, bytes.as_ptr(), size, &mut s2),
            fmi3OK
        );
        assert_eq!(fmi3SetFMUState(other, s2), fmi3OK);
        step(other, 0.5, 0.5);
        let mut third = vec![0.0; n];
        assert_eq!(
            fmi3GetFloat64(other, vrs.as_ptr(), n, third.as_mut_ptr(), n),
            fmi3OK
        );
        assert_eq!(first, third);
        // A flipped bit is refused.
        bytes[size / 2] ^= 4;
        let mut s3: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(other, bytes.as_ptr(), size, &mut s3),
            fmi3Error
        );
        assert_eq!(fmi3FreeFMUState(c, &mut s), fmi3OK);
        assert!(s.is_null());
        fmi3FreeInstance(c);
        fmi3FreeInstance(other);
    }
}

/// The FMI 2.0 bad-call checks (`python_tests/test_fmu.py`), mirrored.
#[test]
fn bad_calls_return_errors_with_messages() {
    let log = Log3::default();
    unsafe {
        let c = instantiate3(&log, false, false);
        let (mut e, mut t, mut r, mut l) = (0, 0, 0, 0.0);
        let st = fmi3DoStep(c, 0.0, H, 1, &mut e, &mut t, &mut r, &mut l);
        expect_error(&log, st, &["not allowed in state Instantiated"]);
        expect_error(
            &log,
            fmi3SetFloat64(c, &12345, 1, &1.0, 1),
            &["unknown value reference 12345"],
        );
        let (blades, rop, profile) = (117u32, 201u32, 122u32);
        expect_error(
            &log,
            fmi3SetFloat64(c, &blades, 1, &3.0, 1),
            &["bit.blades"],
        );
        expect_error(&log, fmi3SetFloat64(c, &rop, 1, &3.0, 1), &["output"]);
        expect_error(
            &log,
            fmi3SetFloat64(c, &HOOKLOAD, 1, &f64::NAN, 1),
            &["must be finite"],
        );
        expect_error(&log, fmi3SetInt32(c, &profile, 1, &2, 1), &["Enumeration"]);
        assert_eq!(fmi3SetInt64(c, &profile, 1, &2, 1), fmi3OK);
        expect_error(&log, fmi3SetInt64(c, &blades, 1, &2, 1), &["bit.blades"]);
        let bad = CString::new("{layers: 1").unwrap();
        let formation = 126u32;
        expect_error(
            &log,
            fmi3SetString(c, &formation, 1, &bad.as_ptr(), 1),
            &["not valid JSON"],
        );
        expect_error(
            &log,
            fmi3SetFloat64(c, std::ptr::null(), 2, std::ptr::null(), 2),
            &["NULL"],
        );
        assert_eq!(
            fmi3SetFloat64(c, std::ptr::null(), 0, std::ptr::null(), 0),
            fmi3OK
        );
        expect_error(&log, fmi3SetFloat64(c, &HOOKLOAD, 1, &1.0, 2), &["nValues"]);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        let ma = 101u32;
        assert_eq!(fmi3SetFloat64(c, &ma, 1, &-1.0, 1), fmi3OK);
        expect_error(
            &log,
            fmi3ExitInitializationMode(c),
            &["string.M_a", "must be positive"],
        );
        assert_eq!(fmi3SetFloat64(c, &ma, 1, &62090.0, 1), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        let mb = 102u32;
        expect_error(&log, fmi3SetFloat64(c, &mb, 1, &1.0, 1), &["fixed"]);
        let st = fmi3DoStep(c, 1.0, H, 1, &mut e, &mut t, &mut r, &mut l);
        expect_error(&log, st, &["not the FMU's time"]);
        let st = fmi3DoStep(c, 0.0, -H, 1, &mut e, &mut t, &mut r, &mut l);
        expect_error(&log, st, &["not negative"]);
        expect_error(&log, fmi3EnterEventMode(c), &["eventModeUsed"]);
        let mut x = f64::NAN;
        let st = fmi3GetDirectionalDerivative(c, &rop, 1, &HOOKLOAD, 1, &1.0, 1, &mut x, 1);
        assert_eq!(
            (st, x),
            (fmi3OK, 0.0),
            "the ROP does not depend directly on the hookload"
        );
        expect_error(
            &log,
            fmi3GetDirectionalDerivative(c, &rop, 1, &HOOKLOAD, 1, &1.0, 2, &mut x, 1),
            &["nSeed"],
        );
        expect_error(
            &log,
            fmi3GetAdjointDerivative(c, &rop, 1, &HOOKLOAD, 1, &1.0, 1, &mut x, 1),
            &["not supported"],
        );
        assert_eq!(
            fmi3DoStep(c, 0.0, H, 1, &mut e, &mut t, &mut r, &mut l),
            fmi3OK
        );
        let mut time = 0.0;
        assert_eq!(fmi3GetFloat64(c, &fmi3::TIME_VR, 1, &mut time, 1), fmi3OK);
        assert_eq!(time, H);
        let mut p = 0i64;
        assert_eq!(fmi3GetInt64(c, &profile, 1, &mut p, 1), fmi3OK);
        assert_eq!(p, 2);
        let garbage = b"not a state at all";
        let mut s: fmi3FMUState = std::ptr::null_mut();
        let st = fmi3DeserializeFMUState(c, garbage.as_ptr(), garbage.len(), &mut s);
        expect_error(&log, st, &["not a drillsim FMU state"]);
        assert_eq!(fmi3SetFMUState(c, 12345usize as fmi3FMUState), fmi3Error);
        assert_eq!(step_from_zero(std::ptr::null_mut()), fmi3Error);
        // Still usable.
        assert_eq!(
            fmi3DoStep(c, H, H, 1, &mut e, &mut t, &mut r, &mut l),
            fmi3OK
        );
        fmi3FreeInstance(c);
        // A wrong instantiation token: NULL and a message.
        let wrong = c"{00000000-0000-0000-0000-000000000000}";
        let c = fmi3InstantiateCoSimulation(
            c"x".as_ptr(),
            wrong.as_ptr(),
            std::ptr::null(),
            0,
            0,
            0,
            0,
            std::ptr::null(),
            0,
            &log as *const Log3 as *mut c_void,
            Some(log3),
            None,
        );
        assert!(c.is_null());
        assert!(log.errors().last().unwrap().contains("instantiationToken"));
        assert!(fmi3InstantiateModelExchange(
            c"x".as_ptr(),
            wrong.as_ptr(),
            std::ptr::null(),
            0,
            0,
            std::ptr::null_mut(),
            None
        )
        .is_null());
    }
}

/// Event mode: after initialization and after each early return the importer may enter
/// event mode, update (nothing to update) and go back to step mode.
#[test]
fn event_mode_round_trip() {
    let log = Log3::default();
    unsafe {
        let c = instantiate3(&log, true, true);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        let (mut e, mut t, mut r, mut l) = (0, 0, 0, 0.0);
        assert_eq!(
            fmi3DoStep(c, 0.0, H, 1, &mut e, &mut t, &mut r, &mut l),
            fmi3Error
        );
        let (mut a, mut b, mut d, mut f, mut g, mut next) = (1, 1, 1, 1, 1, 1.0);
        assert_eq!(
            fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut f, &mut g, &mut next),
            fmi3OK
        );
        assert_eq!((a, b, g), (0, 0, 0));
        assert_eq!(fmi3EnterStepMode(c), fmi3OK);
        assert_eq!(fmi3SetFloat64(c, &HOOKLOAD, 1, &300e3, 1), fmi3OK);
        let mut now = 0.0;
        while now < 1.0 {
            assert_eq!(
                fmi3DoStep(c, now, 1.0 - now, 1, &mut e, &mut t, &mut r, &mut l),
                fmi3OK
            );
            now = l;
            if r != 0 {
                assert_eq!(e, fmi3True, "an early return asks for event handling");
                assert_eq!(fmi3EnterEventMode(c), fmi3OK);
                assert_eq!(fmi3EnterStepMode(c), fmi3OK);
            }
        }
        fmi3FreeInstance(c);
    }
}

/// The time of the first event (a stick) located inside its internal step lies inside
/// that step and is closer to the first event of a 100 times finer run than the end of
/// the step where the coarse run saw it.
#[test]
fn located_event_times_are_accurate() {
    let first_event = |step: f64| {
        let mut s = Slave::new();
        s.set::<f64>(&[132], |_| step).unwrap();
        s.enter_initialization().unwrap();
        s.exit_initialization().unwrap();
        s.set::<f64>(&[HOOKLOAD], |_| 300e3).unwrap();
        let mut t = 0.0;
        loop {
            let r = s.step_until(t, 1.0, true).unwrap();
            if r.early_return {
                return (r.located.unwrap(), r.time);
            }
            t = r.time;
            assert!(t < 10.0, "no event");
        }
    };
    let ((kind, located), end) = first_event(SOLVER_STEP);
    let ((fine_kind, _), fine_end) = first_event(SOLVER_STEP / 100.0);
    assert_eq!(kind, fine_kind);
    println!(
        "first event {kind:?}: located {located} s, step end {end} s, 100x finer run {fine_end} s"
    );
    assert!(
        located <= end && located >= end - SOLVER_STEP * 1.000001,
        "{located} {end}"
    );
    // Strictly closer than the step's end (measured: 3.2e-5 s off instead of 4.2e-5 s).
    assert!(
        (located - fine_end).abs() < (end - fine_end).abs(),
        "{located} vs {end}, fine {fine_end}"
    );
    assert!(
        (located - fine_end).abs() < SOLVER_STEP,
        "{located} vs fine {fine_end}"
    );
}

/// A layered formation whose top the bit reaches within a second of the hookload step.
const LAYERS: &str = r#"{"top": 0.004, "repeat": true, "layers": [
    {"thickness": 0.02, "epsilon": 200e6, "sigma": 200e6, "mu": 1.0},
    {"thickness": 0.03, "epsilon": 150e6, "sigma": 150e6, "mu": 0.75}]}"#;

/// The time located for the first event of `kind`, and the end of its internal step, in
/// the layered run with internal step `step`, returning early at every event.
fn first_located(step: f64, kind: EventKind) -> (f64, f64) {
    let mut s = Slave::new();
    s.set::<f64>(&[132], |_| step).unwrap();
    s.set_strings(&[126], &[Some(LAYERS)]).unwrap();
    s.enter_initialization().unwrap();
    s.exit_initialization().unwrap();
    s.set::<f64>(&[HOOKLOAD], |_| 300e3).unwrap();
    let mut t = 0.0;
    loop {
        let r = s.step_until(t, 1.0, true).unwrap();
        if let Some((k, at)) = r.located {
            if k == kind {
                return (at, r.time);
            }
        }
        t = r.time;
        assert!(t < 10.0, "no {kind:?}");
    }
}

/// A layer entry is located by interpolating the bit tip's depth to the boundary's: the
/// time lies within the internal step (or the half step before it, where the tip crossed
/// before the step's midpoint did), closer to the entry located in a 100 times finer run
/// than the end of the step where the coarse run saw it, and its error converges at first
/// order, the order of the trajectory itself (measured: 3.1e-5 s at 1e-4 s, 2.7e-6 s at
/// 1e-5 s, against 8.5e-5 s for the step's end): the location adds no error of its own.
#[test]
fn located_layer_entries_are_accurate() {
    let (located, end) = first_located(SOLVER_STEP, EventKind::LayerEntry);
    let (ten, _) = first_located(SOLVER_STEP / 10.0, EventKind::LayerEntry);
    let (fine, _) = first_located(SOLVER_STEP / 100.0, EventKind::LayerEntry);
    println!(
        "first layer entry: located {located} s (step end {end} s), 10x finer {ten} s, 100x finer {fine} s"
    );
    assert!(
        located <= end && located >= end - 1.5 * SOLVER_STEP * 1.000001,
        "{located} {end}"
    );
    let error = (located - fine).abs();
    assert!(
        error < (end - fine).abs(),
        "{located} vs {end}, fine {fine}"
    );
    assert!(error < 0.5 * SOLVER_STEP, "{located} vs fine {fine}");
    let rate = error / (ten - fine).abs();
    assert!(
        rate > 5.0,
        "error {error} s at h, {} s at h/10",
        (ten - fine).abs()
    );
}

/// Reaching and leaving the depth-of-cut limit are events: each stops an FMI 3.0 step that
/// may return early, with `bit.doc_limited` then as the event says, and is named in the
/// log with its time located between the midpoints where the limit flag changed.
#[test]
fn the_depth_of_cut_limit_returns_early_and_is_logged() {
    const DOC_LIMITED: u32 = 226;
    const FORMATION: u32 = 126;
    let log = Log3::default();
    // This run keeps the default internal step.
    let default_step = drillsim::Params::default().solver.step;
    unsafe {
        let c = instantiate3(&log, false, true);
        let layers = CString::new(LAYERS).unwrap();
        assert_eq!(fmi3SetString(c, &FORMATION, 1, &layers.as_ptr(), 1), fmi3OK);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        assert_eq!(fmi3SetFloat64(c, &HOOKLOAD, 1, &300e3, 1), fmi3OK);
        let cats = [c"logEvents".as_ptr()];
        assert_eq!(fmi3SetDebugLogging(c, fmi3True, 1, cats.as_ptr()), fmi3OK);
        let (mut reached, mut left) = (0, 0);
        let mut t = 0.0;
        while t < 4.0 && (reached < 3 || left < 3) {
            let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            log.0.borrow_mut().clear();
            let st = fmi3DoStep(c, t, 4.0 - t, 1, &mut e, &mut term, &mut early, &mut last);
            assert_eq!(st, fmi3OK);
            t = last;
            if early == 0 {
                continue;
            }
            let messages = log.0.borrow();
            let Some(m) = messages.iter().find(|m| m.2.contains("located at")) else {
                panic!("an early return without its located event: {messages:?}");
            };
            let mut limited = 2;
            assert_eq!(fmi3GetBoolean(c, &DOC_LIMITED, 1, &mut limited, 1), fmi3OK);
            for (words, flag, count) in [
                ("depth-of-cut limit reached located", 1, &mut reached),
                ("depth-of-cut limit left located", 0, &mut left),
            ] {
                if m.2.contains(words) {
                    assert_eq!(limited, flag, "{}", m.2);
                    let at = m.2.rsplit("t = ").next().unwrap();
                    let at: f64 = at.trim_end_matches(" s").parse().unwrap();
                    assert!(at <= last && at >= last - 1.5 * default_step, "{}", m.2);
                    *count += 1;
                }
            }
        }
        assert!(reached >= 3 && left >= 3, "{reached} reached, {left} left");
        fmi3FreeInstance(c);
    }
}

/// An FMU state holds everything needed to continue, the state machine's state included
/// (FMI 3.0, 2.2.6.4, and the super state "FMU State Setable", where get and set are allowed
/// in every state): a state taken in event mode restores into event mode, one taken in step
/// mode into step mode, one taken in initialization mode into initialization mode, also
/// through serialize and deserialize; in an instance without `eventModeUsed` an event-mode
/// state lands in step mode.
#[test]
fn fmi3_states_restore_the_mode_they_were_taken_in() {
    let log = Log3::default();
    unsafe {
        // Which of event, step and initialization mode the instance is in, by the calls
        // each allows (a refused call changes nothing).
        let mode = |c: fmi3Instance| {
            let (mut a, mut b, mut d, mut f, mut g, mut next) = (0, 0, 0, 0, 0, 0.0);
            if fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut f, &mut g, &mut next)
                == fmi3OK
            {
                return "event";
            }
            let (mut e, mut t, mut r, mut l) = (0, 0, 0, 0.0);
            let now = {
                let mut x = 0.0;
                assert_eq!(fmi3GetFloat64(c, &fmi3::TIME_VR, 1, &mut x, 1), fmi3OK);
                x
            };
            if fmi3DoStep(c, now, H, 1, &mut e, &mut t, &mut r, &mut l) == fmi3OK {
                return "step";
            }
            if fmi3ExitInitializationMode(c) == fmi3OK {
                return "initialization";
            }
            "other"
        };
        let state = |c: fmi3Instance| {
            let mut s: fmi3FMUState = std::ptr::null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut s), fmi3OK);
            s
        };
        let c = instantiate3(&log, true, true);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        let in_init = state(c);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        let in_event = state(c);
        assert_eq!(fmi3EnterStepMode(c), fmi3OK);
        let in_step = state(c);

        assert_eq!(fmi3SetFMUState(c, in_event), fmi3OK);
        assert_eq!(mode(c), "event");
        assert_eq!(fmi3SetFMUState(c, in_step), fmi3OK);
        assert_eq!(mode(c), "step");
        assert_eq!(fmi3SetFMUState(c, in_init), fmi3OK);
        assert_eq!(mode(c), "initialization");

        // Serialized, into a fresh instance with event mode, and into one without.
        let bytes = serialize3(c, in_event);
        let size = bytes.len();
        for (event_mode_used, expected) in [(true, "event"), (false, "step")] {
            let other = instantiate3(&log, event_mode_used, true);
            let mut s: fmi3FMUState = std::ptr::null_mut();
            assert_eq!(
                fmi3DeserializeFMUState(other, bytes.as_ptr(), size, &mut s),
                fmi3OK
            );
            assert_eq!(fmi3SetFMUState(other, s), fmi3OK);
            assert_eq!(mode(other), expected, "eventModeUsed = {event_mode_used}");
            fmi3FreeInstance(other);
        }
        fmi3FreeInstance(c);
    }
}

/// In Instantiated, `fmi3Get*` reads the start values (FMI 3.0 2.3.2, as the Reference FMUs
/// allow): every Float64 parameter and input its table start, every Int32 and Boolean too.
#[test]
fn get_in_instantiated_reads_start_values() {
    use drillsim::variables::{Start, VARIABLES};
    let log = Log3::default();
    unsafe {
        let c = instantiate3(&log, false, false);
        for v in VARIABLES {
            match v.start {
                Start::Real(x) => {
                    let mut got = f64::NAN;
                    assert_eq!(
                        fmi3GetFloat64(c, &v.vr, 1, &mut got, 1),
                        fmi3OK,
                        "{}",
                        v.name
                    );
                    assert_eq!(got, x, "{}", v.name);
                }
                Start::Int(x) if v.enumeration.is_none() => {
                    let mut got = -7;
                    assert_eq!(fmi3GetInt32(c, &v.vr, 1, &mut got, 1), fmi3OK, "{}", v.name);
                    assert_eq!(got, x, "{}", v.name);
                }
                Start::Int(x) => {
                    let mut got = -7;
                    assert_eq!(fmi3GetInt64(c, &v.vr, 1, &mut got, 1), fmi3OK, "{}", v.name);
                    assert_eq!(got, x as i64, "{}", v.name);
                }
                Start::Bool(x) => {
                    let mut got = 7;
                    assert_eq!(
                        fmi3GetBoolean(c, &v.vr, 1, &mut got, 1),
                        fmi3OK,
                        "{}",
                        v.name
                    );
                    assert_eq!(got, x as u8, "{}", v.name);
                }
                _ => {}
            }
        }
        assert!(log.errors().is_empty(), "{:?}", log.errors());
        fmi3FreeInstance(c);
    }
}

/// The types this FMU has no variables of behave as Float64 does: no value references is
/// OK, the state is checked first, a value reference is refused with the variable's own
/// type (issue 24, item 3).
#[test]
fn types_without_variables_behave_like_the_others() {
    let log = Log3::default();
    unsafe {
        let c = instantiate3(&log, false, false);
        let none = std::ptr::null();
        let (mut f32s, mut u8s) = ([0f32; 1], [0u8; 1]);
        assert_eq!(fmi3GetFloat32(c, none, 0, std::ptr::null_mut(), 0), fmi3OK);
        assert_eq!(fmi3SetUInt64(c, none, 0, std::ptr::null(), 0), fmi3OK);
        assert_eq!(fmi3GetFloat64(c, none, 0, std::ptr::null_mut(), 0), fmi3OK);
        let (mut sizes, mut bins) = ([0usize; 1], [std::ptr::null::<u8>(); 1]);
        assert_eq!(
            fmi3GetBinary(c, none, 0, sizes.as_mut_ptr(), bins.as_mut_ptr(), 0),
            fmi3OK
        );
        expect_error(
            &log,
            fmi3GetFloat32(c, &HOOKLOAD, 1, f32s.as_mut_ptr(), 1),
            &["`hookload` is a Float64", "no Float32 variables"],
        );
        expect_error(
            &log,
            fmi3GetUInt8(c, &TIME_VR, 1, u8s.as_mut_ptr(), 1),
            &["`time` is a Float64"],
        );
        expect_error(
            &log,
            fmi3SetInt16(c, &12345, 1, [3i16].as_ptr(), 1),
            &["unknown value reference 12345"],
        );
        expect_error(
            &log,
            fmi3GetInt8(c, &HOOKLOAD, 1, [0i8].as_mut_ptr(), 2),
            &["nValues = 2"],
        );
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        assert_eq!(fmi3Terminate(c), fmi3OK);
        // In Terminated no set is allowed, whatever its count: the state comes first.
        expect_error(
            &log,
            fmi3SetFloat32(c, none, 0, std::ptr::null(), 0),
            &["not allowed in state Terminated"],
        );
        expect_error(
            &log,
            fmi3SetFloat64(c, none, 0, std::ptr::null(), 0),
            &["not allowed in state Terminated"],
        );
        fmi3FreeInstance(c);
    }
}

/// An instance of one version passed to the other version's functions is refused (each
/// version's instances carry their own mark, read before anything else of the instance),
/// and both instances work on afterwards.
#[test]
fn an_instance_of_the_other_version_is_refused() {
    let env = Env::default();
    let log = Log3::default();
    unsafe {
        let two = running2(&env);
        let three = running3(&log, false);
        let (mut e, mut t, mut r, mut l) = (0, 0, 0, 0.0);
        assert_eq!(step_from_zero(two as fmi3Instance), fmi3Error);
        let mut x = 0.0;
        assert_eq!(
            fmi3GetFloat64(two as fmi3Instance, &HOOKLOAD, 1, &mut x, 1),
            fmi3Error
        );
        assert_eq!(
            fmi2DoStep(three as fmi2Component, 0.0, H, fmi2True),
            fmi2Error
        );
        assert_eq!(
            fmi2GetReal(three as fmi2Component, &HOOKLOAD, 1, &mut x),
            fmi2Error
        );
        assert_eq!(fmi2DoStep(two, 0.0, H, fmi2True), fmi2OK);
        assert_eq!(
            fmi3DoStep(three, 0.0, H, 1, &mut e, &mut t, &mut r, &mut l),
            fmi3OK
        );
        assert_eq!(fmi3GetFloat64(three, &HOOKLOAD, 1, &mut x, 1), fmi3OK);
        assert_eq!(x, 300e3);
        fmi2FreeInstance(two);
        fmi3FreeInstance(three);
    }
}
