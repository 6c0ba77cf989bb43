//! The outputs are formed when a step or an advance ends, not after every internal step.
//! Formed late, from the kept state and the last step's report, they must be exactly those
//! formed right after each step: the same bits, the same state, the same events. And a step
//! whose state comes out non-finite must still be an error at that step, the state and the
//! outputs left as they were before it.

mod common;
use common::*;
use drillsim::{Error, InputSignal, Params, Simulation};

/// The interbedded layers of the event-location tests: the bit reaches the top within a
/// second and then crosses a layer every few seconds.
const LAYERS: &str = r#"{"top": 0.004, "repeat": true, "layers": [
    {"thickness": 0.02, "epsilon": 200e6, "sigma": 200e6, "mu": 1.0},
    {"thickness": 0.03, "epsilon": 150e6, "sigma": 150e6, "mu": 0.75}]}"#;

fn cases() -> Vec<(&'static str, Params, InputSignal, f64)> {
    let stick_slip = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(40.0))]);
    let mut layered = params(true);
    layered.formation = LAYERS.to_string();
    let mut deviated = params(true);
    deviated.well.inclination = 0.5;
    let mut chain = params(false);
    chain.string.elements = 8;
    chain.solver.step = 1e-4;
    vec![
        ("DR", params(true), InputSignal::constant(rpm(80.0)), 6.0),
        ("BM stick-slip", params(false), stick_slip, 6.0),
        ("DR layered", layered, InputSignal::constant(rpm(80.0)), 6.0),
        (
            "DR deviated",
            deviated,
            InputSignal::constant(rpm(80.0)),
            4.0,
        ),
        ("BM chain", chain, InputSignal::constant(rpm(80.0)), 1.0),
    ]
}

#[test]
fn outputs_formed_at_an_advances_end_equal_those_formed_after_every_step() {
    for (name, p, speed, seconds) in cases() {
        let h = p.solver.step;
        let build = || Simulation::new(p.clone(), InputSignal::constant(420e3), speed.clone());
        let (mut each, mut once) = (build().unwrap(), build().unwrap());
        let (mut events_each, mut events_once) = (Vec::new(), Vec::new());
        // Communication points 7.3 internal steps apart: every advance ends on a
        // shortened step, as an importer's do.
        let mut target = 0.0;
        while target < seconds {
            target += 7.3 * h;
            // The internal steps `advance_to` takes, each one a public step that forms the
            // outputs (as an importer's early-return loop takes them).
            while target - each.time() > h * (1.0 + 1e-9) {
                each.step().unwrap();
            }
            each.advance_to(target).unwrap();
            once.advance_to(target).unwrap();
            assert_eq!(each.state(), once.state(), "{name}: state at {target} s");
            let (a, b) = (each.outputs(), once.outputs());
            for v in drillsim::variables::outputs() {
                if let drillsim::variables::Access::RealOut(f) = v.access {
                    assert_eq!(
                        f(a).to_bits(),
                        f(b).to_bits(),
                        "{name}: {} at {target} s",
                        v.name
                    );
                }
            }
            assert_eq!(a, b, "{name}: outputs at {target} s");
            assert_eq!(each.energy(), once.energy(), "{name}: energy at {target} s");
            events_each.extend_from_slice(each.events().events());
            events_once.extend_from_slice(once.events().events());
            each.clear_events();
            once.clear_events();
        }
        assert_eq!(events_each, events_once, "{name}: events");
        let sticks = events_once
            .iter()
            .filter(|e| e.kind.name() == "stick")
            .count();
        if name == "BM stick-slip" {
            assert!(sticks > 0, "{name}: the comparison must cross stick events");
        }
        if name == "DR layered" {
            assert!(
                events_once.iter().any(|e| e.kind.name() == "layer entry"),
                "{name}: the comparison must cross a layer entry"
            );
        }
    }
}

#[test]
fn a_non_finite_step_is_an_error_at_that_step_and_keeps_the_state_before_it() {
    // A hookload held at its nominal value, then at the largest finite magnitude: the first
    // step past 0.05 s overflows the gravity's work (the state's own ledger).
    let hookload = InputSignal::held(&[(0.0, 420e3), (0.05, 1.7e308)]);
    let build = || {
        Simulation::new(
            params(true),
            hookload.clone(),
            InputSignal::constant(rpm(80.0)),
        )
        .unwrap()
    };
    let mut stepwise = build();
    let (t, stepwise_err) = loop {
        let before = stepwise.time();
        match stepwise.step() {
            Ok(()) => assert!(before < 1.0, "the step past 0.05 s must fail"),
            Err(e) => break (before, e),
        }
    };
    assert!((0.049..0.051).contains(&t), "failed from {t} s");
    let mut advanced = build();
    let err = advanced.advance_to(1.0).unwrap_err();
    for e in [&err, &stepwise_err] {
        match e {
            Error::NonFinite { time, .. } => assert_eq!(*time, t, "{e}"),
            other => panic!("expected a non-finite error, got {other}"),
        }
    }
    // The failing step left nothing: the state (outputs included) is the last good step's,
    // finite, and the same whether the outputs were formed after every step or at the end.
    assert_eq!(advanced.time(), t);
    assert!(advanced.state().is_finite());
    assert_eq!(advanced.state(), stepwise.state());
    let o = advanced.outputs();
    assert_eq!(o.bit_depth, advanced.state().position[0]);
    assert_eq!(o.bit_speed, advanced.state().velocity[1]);
}

#[test]
fn outputs_that_overflow_from_a_finite_state_are_an_error_and_never_read() {
    // A hookload ramp steep enough that the outputs' sums and quotients overflow while
    // (or before) the state does.
    let hookload = InputSignal::Linear {
        value: 420e3,
        slope: 1e160,
        from: 0.0,
    };
    let mut stepwise = Simulation::new(
        params(true),
        hookload.clone(),
        InputSignal::constant(rpm(80.0)),
    )
    .unwrap();
    let mut advanced = stepwise.clone();
    let stepwise_err = loop {
        if let Err(e) = stepwise.step() {
            break e;
        }
        assert!(
            stepwise.time() < 1.0,
            "the ramp must overflow within a second"
        );
    };
    let advanced_err = advanced.advance_to(1.0).unwrap_err();
    for (e, sim) in [(&stepwise_err, &stepwise), (&advanced_err, &advanced)] {
        assert!(matches!(e, Error::NonFinite { .. }), "{e}");
        assert!(
            sim.state().is_finite(),
            "{e}: the kept state must be finite"
        );
        let o = sim.outputs();
        for v in drillsim::variables::outputs() {
            if let drillsim::variables::Access::RealOut(f) = v.access {
                assert!(f(o).is_finite(), "{e}: {} = {}", v.name, f(o));
            }
        }
    }
}

#[test]
fn a_window_opened_at_the_start_equals_one_that_adds_every_step() {
    // A window opened on a fresh simulation follows the running measures until a step
    // leaves it or changes layer; one restored into the state adds every step itself.
    // Layered, so that the layer slots change and whole repetitions complete.
    let mut p = params(true);
    p.formation = LAYERS.to_string();
    for (start, end) in [(0.0, 30.0), (0.0, 0.5), (0.0, f64::INFINITY)] {
        let mut shared = Simulation::new(
            p.clone(),
            InputSignal::constant(420e3),
            InputSignal::constant(rpm(80.0)),
        )
        .unwrap();
        let mut own = shared.clone();
        shared.set_window(start, end);
        let mut state = own.state().clone();
        let layers = own.formation().layer_count();
        state.window = Some(drillsim::measures::WindowMeasures::new(start, end, layers));
        own.set_state(&state).unwrap();
        let mut t = 0.0;
        while t < 12.0 {
            t += 0.37;
            shared.advance_to(t).unwrap();
            own.advance_to(t).unwrap();
            assert_eq!(
                shared.window(),
                own.window(),
                "window [{start}, {end}] at {t} s"
            );
            assert_eq!(shared.summary(), own.summary());
        }
        let w = own.window().unwrap();
        assert!(
            w.layer_summaries(p.bit.radius).len() >= 2,
            "the bit must change layer"
        );
        if end > 12.0 {
            assert!(w.periods > 0, "whole repetitions must complete");
        }
    }
}
