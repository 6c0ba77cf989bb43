//! Regression tests: reproducers of the bugs the hardening tests found (docs/hardening.md,
//! "Findings"), each asserting the correct behaviour; all are fixed. A would-be hang runs
//! in a thread and fails after a timeout instead of hanging.

mod fmi_driver;

use drillsim::fmi::types::*;
use drillsim::fmi::*;
use drillsim::scenario::Scenario;
use drillsim::{InputSignal, Params, Simulation};
use std::time::Duration;

/// Runs `f` in a thread; panics if it does not finish within `secs`.
fn within<T: Send + 'static>(secs: u64, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(secs))
        .unwrap_or_else(|_| panic!("did not finish within {secs} s (a hang)"))
}

fn sim(p: Params) -> Result<Simulation, drillsim::Error> {
    Simulation::new(p, InputSignal::constant(420e3), InputSignal::constant(8.0))
}

/// Bug 1: a repeating formation whose top lies more than ~9.2e18 periods above the bit
/// (`(tip - top) / period` saturates the `i64` repetition index in `Layered::locate`)
/// makes `Layered::for_each_span` loop forever: `Simulation::new` (and so
/// `fmi2ExitInitializationMode`, or any `fmi2GetReal` of an output in initialization
/// mode) hangs. `Params::validate` accepts it.
#[test]
fn a_formation_top_far_above_the_bit_does_not_hang() {
    let r = within(5, || {
        let p = Params {
            formation: r#"{"top": -1e20, "repeat": true, "layers": [{"thickness": 1, "epsilon": 1e8, "sigma": 1e8, "mu": 0.5}]}"#.into(),
            ..Params::default()
        };
        sim(p).map(|s| s.outputs().layer)
    });
    let _ = r; // an error or a layer index: either is fine, as long as it returns
}

/// Bug 2: `FmuState::deserialize` checks the inputs and the start time, but not the
/// simulation state: a serialized state whose time, positions or outputs are NaN is
/// accepted, and `fmi2GetReal` then returns NaN outputs (and `fmi2DoStep` does nothing,
/// since `NaN < target` is false).
#[test]
fn a_serialized_state_with_nan_is_refused() {
    let bytes = serialized_state_with_time(f64::NAN);
    unsafe {
        let c = fmi_driver::instantiate(c"bug", None);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s);
        if st == fmi2OK {
            assert_eq!(fmi2SetFMUstate(c, s), fmi2OK);
            let vr = 200u32;
            let mut x = 0.0;
            assert_eq!(fmi2GetReal(c, &vr, 1, &mut x), fmi2OK);
            fmi2FreeInstance(c);
            panic!("a state with time NaN was accepted; bit.depth reads {x}");
        }
        fmi2FreeInstance(c);
    }
}

/// Bug 3: `Simulation::advance_to` loops forever once `time + solver.step == time`
/// (time above ~2^53 steps, 9e11 s at the default step): reachable through a serialized
/// FMU state with time 1e17 s, which `fmi2DeSerializeFMUstate` accepts; the next
/// `fmi2DoStep` never returns.
#[test]
fn a_step_at_a_huge_time_does_not_hang() {
    let bytes = serialized_state_with_time(1e17);
    within(5, move || unsafe {
        let c = fmi_driver::instantiate(c"bug", None);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s);
        if st == fmi2OK {
            assert_eq!(fmi2SetFMUstate(c, s), fmi2OK);
            let _ = fmi2DoStep(c, 1e17, 1000.0, fmi2True);
        }
        fmi2FreeInstance(c);
    });
}

/// Bug 4: parameters that pass `Params::validate` can make the mass matrix numerically
/// indefinite: `StringModel::new` then panics (`expect` on the Cholesky factorization,
/// crates/core/src/model/string.rs). Through the FMI the panic is caught (fmi2Error, "internal
/// error", instance in the error state); through `Scenario::build` (the command line) it
/// is a crash.
/// (Since issue 26 the lead has a closed min, 1e-6 m, which the model descriptions
/// declare: the lead of the bug is refused by validation, naming the field, and the least
/// lead validation accepts builds without a panic.)
#[test]
fn a_validated_scenario_builds_without_panicking() {
    match Scenario::parse(r#"{"parameters": {"regulator.lead": 5e-324}}"#) {
        Err(drillsim::Error::Scenario { field, .. }) => {
            assert_eq!(field, "parameters.regulator.lead")
        }
        other => panic!("expected a refusal naming regulator.lead, got {other:?}"),
    }
    for lead in ["1e-6", "1.5e-6"] {
        let doc = format!(r#"{{"parameters": {{"regulator.lead": {lead}}}}}"#);
        let sc = Scenario::parse(&doc).expect("accepted by validation");
        let r = std::panic::catch_unwind(|| sc.build().map(|_| ()));
        assert!(r.is_ok(), "Scenario::build panicked at lead {lead}");
    }
}

/// Bug 5: finite but extreme parameters (here `string.M_b` = f64::MAX) pass validation and
/// give non-finite outputs at initialization without any error (`Simulation::new` does not
/// check the stationary state it computes).
#[test]
fn extreme_parameters_give_an_error_or_finite_outputs() {
    let mut p = Params::default();
    p.string.m_b = f64::MAX;
    if let Ok(s) = sim(p) {
        let o = *s.outputs();
        for v in drillsim::variables::outputs() {
            let x = drillsim::variables::output_value(v, &o);
            assert!(x.is_finite(), "{} = {x}", v.name);
        }
    }
}

/// Bug 5, second part (fixed: `Simulation::new` and every step now refuse any non-finite
/// output): the stationary check of `Simulation::new` covers rop,
/// speed, depth of cut, WOB, TOB, pipe torque and contraction, but not every output:
/// `bit.xi` = 1e300 gives `energy.stored` = inf at initialization without an error (found
/// by `fmi_fuzz.rs` after the fix). Checking all outputs (`Outputs`) and the energy
/// ledger for finiteness would close it.
#[test]
fn every_output_is_finite_or_initialization_fails() {
    let mut p = Params::default();
    p.bit.xi = 1e300;
    p.rock.sigma = 0.5;
    if let Ok(s) = sim(p) {
        let o = *s.outputs();
        for v in drillsim::variables::outputs() {
            let x = drillsim::variables::output_value(v, &o);
            assert!(x.is_finite(), "{} = {x}", v.name);
        }
    }
}

/// A valid serialized FMU state (after 0.1 s) with its simulation time replaced.
fn serialized_state_with_time(time: f64) -> Vec<u8> {
    use ciborium::Value;
    unsafe {
        let c = fmi_driver::initialized(c"bug", 0.0).unwrap();
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
        let bytes = fmi_driver::serialized(c);
        fmi2FreeInstance(c);
        let tag = drillsim::fmi::state::TAG.len();
        let mut v: Value = ciborium::from_reader(&bytes[tag..]).unwrap();
        let sim = v
            .as_map_mut()
            .unwrap()
            .iter_mut()
            .find(|(k, _)| k.as_text() == Some("sim"))
            .unwrap();
        let t = sim
            .1
            .as_map_mut()
            .unwrap()
            .iter_mut()
            .find(|(k, _)| k.as_text() == Some("time"))
            .unwrap();
        t.1 = Value::Float(time);
        let mut out = bytes[..tag].to_vec();
        ciborium::into_writer(&v, &mut out).unwrap();
        out
    }
}

/// Bug 6: an empty top-level key is rejected as an unknown field with an empty field
/// name (`Error::Scenario { field: "" }`), found by the `scenario` fuzz target.
#[test]
fn an_empty_key_is_named() {
    match Scenario::parse(r#"{"": 3}"#) {
        Err(drillsim::Error::Scenario { field, .. }) => {
            assert!(!field.is_empty(), "field is empty")
        }
        other => panic!("{other:?}"),
    }
}

fn inclined(inclination: f64, regulator: bool, speed: f64) -> Result<Simulation, drillsim::Error> {
    let mut p = Params::default();
    p.well.inclination = inclination;
    p.regulator.enabled = regulator;
    Simulation::new(
        p,
        InputSignal::constant(420e3),
        InputSignal::constant(speed),
    )
}

/// Issue 12, item 1: with `topdrive.speed` in (0, ~5e-301] and an inclination > 0,
/// `2 pi cut / (n speed)` overflowed in the stationary solve, its bracket became 0 and
/// `while residual(hi) < 0 { hi *= 2 }` never ended: `Simulation::new` (and so
/// `fmi2ExitInitializationMode`, simulate and sweep) hung. Now it returns, and the depth
/// of cut is the limit of a crawling bit: as `Omega -> 0` the axial balance no longer
/// depends on `Omega` (`V = n Omega d / 2 pi`), so `d` at 5e-301 rad/s equals `d` at
/// 1e-100 rad/s (where the old solve worked) to round-off.
#[test]
fn a_crawling_top_drive_in_an_inclined_well_does_not_hang() {
    let r = within(20, || {
        let mut rows = Vec::new();
        for regulator in [false, true] {
            for inclination in [1e-6, 0.3, 1.0] {
                let reference = inclined(inclination, regulator, 1e-100)
                    .expect("a slow but ordinary speed")
                    .stationary_now();
                for speed in [5e-301, 1e-305, 1e-310, 5e-324] {
                    let result = inclined(inclination, regulator, speed).map(|mut s| {
                        let st = s.stationary_now();
                        s.advance_to(0.02).map(|_| (st, *s.outputs()))
                    });
                    rows.push((regulator, inclination, speed, reference, result));
                }
            }
        }
        rows
    });
    for (regulator, inclination, speed, reference, result) in r {
        let case = format!("DR={regulator} inclination={inclination} speed={speed:e}");
        let (st, outputs) = result
            .unwrap_or_else(|e| panic!("{case}: refused: {e}"))
            .unwrap_or_else(|e| panic!("{case}: step failed: {e}"));
        let rel = (st.depth_of_cut - reference.depth_of_cut).abs() / reference.depth_of_cut;
        assert!(
            reference.depth_of_cut > 0.0 && rel < 1e-12,
            "{case}: d = {} vs {} at 1e-100 rad/s",
            st.depth_of_cut,
            reference.depth_of_cut
        );
        assert!(st.rop >= 0.0 && st.rop < 1e-290, "{case}: V = {}", st.rop);
        assert_eq!(st.wob_contact, reference.wob_contact, "{case}");
        for v in drillsim::variables::outputs() {
            let x = drillsim::variables::output_value(v, &outputs);
            assert!(x.is_finite(), "{case}: {} = {x}", v.name);
        }
    }
}

/// Issue 12, item 1, the same solve at ordinary speeds: the depth-of-cut form agrees with
/// the axial balance written out independently in `V` (deviated well, stabilizer friction
/// `f V / |(V, r_s Omega)|`) to round-off.
#[test]
fn the_stationary_solve_balances_the_axial_forces_in_a_deviated_well() {
    for speed in [1e-3, 1.0, 8.3776, 30.0] {
        let s = inclined(0.6, false, speed).unwrap();
        let st = s.stationary_now();
        let p = Params::default();
        // W_c + W_f + D_a V - (stabilizer axial friction, which opposes V) is what the
        // string applies: the same for every speed while drilling.
        let applied =
            st.wob() + p.string.d_a * st.rop - st.stabilizer_upper.0 - st.stabilizer_lower.0;
        let at_reference = {
            let r = inclined(0.6, false, 8.3776).unwrap().stationary_now();
            r.wob() + p.string.d_a * r.rop - r.stabilizer_upper.0 - r.stabilizer_lower.0
        };
        assert!(st.rop > 0.0, "drilling at {speed}");
        assert!(
            (applied - at_reference).abs() < 1e-9 * at_reference,
            "speed {speed}: {applied} vs {at_reference}"
        );
        // V = n Omega d / 2 pi.
        let v = p.bit.blades as f64 * speed * st.depth_of_cut / (2.0 * std::f64::consts::PI);
        assert!((st.rop - v).abs() <= 1e-14 * v, "speed {speed}");
    }
}
