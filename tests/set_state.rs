//! A state handed in from outside (`Simulation::set_state`, `Simulation::from_parts`) is
//! checked before it is kept: a non-finite number, a time a step cannot advance, or a
//! surface of another size is refused with an error that names it, and the simulation keeps
//! its own state. A measure window left open (its end `+inf`, as the studies set it) is not
//! a non-finite number: such a state restores and runs on as the original does.

mod common;
use common::*;
use drillsim::sim::SimState;
use drillsim::{Error, Simulation};

/// A DR run 2 s into drilling, and its state.
fn running() -> (Simulation, SimState) {
    let mut sim = constant(params(true), 420e3, rpm(80.0));
    sim.advance_to(2.0).unwrap();
    let state = sim.state().clone();
    (sim, state)
}

/// `set_state` refuses `bad` with an error `matches` accepts and keeps the state it had.
fn refused(bad: SimState, matches: impl Fn(&Error) -> bool) {
    let (mut sim, before) = running();
    let err = sim.set_state(&bad).expect_err("a bad state is refused");
    assert!(matches(&err), "unexpected error: {err}");
    assert_eq!(sim.state(), &before, "the simulation keeps its own state");
    // And the same state is refused when a simulation is rebuilt from it.
    let rebuilt = Simulation::from_parts(sim.params().clone(), bad);
    assert!(rebuilt.is_err_and(|e| matches(&e)));
}

fn non_finite(e: &Error) -> bool {
    matches!(e, Error::NonFinite { .. })
}

#[test]
fn a_non_finite_number_anywhere_in_the_state_is_refused() {
    let (_, good) = running();
    // What the state is spoiled in, and how.
    type Spoil = (&'static str, fn(&mut SimState));
    let cases: [Spoil; 6] = [
        ("position", |s| s.position[0] = f64::NAN),
        ("velocity", |s| s.velocity[1] = f64::INFINITY),
        ("top-drive angle", |s| s.topdrive_angle = f64::NEG_INFINITY),
        ("impulses", |s| s.impulses[1] = f64::NAN),
        ("energy", |s| s.energy.cutting = f64::NAN),
        ("outputs", |s| s.outputs.bit_rop = f64::NAN),
    ];
    for (what, spoil) in cases {
        let mut bad = good.clone();
        spoil(&mut bad);
        assert!(!bad.is_finite(), "{what}");
        refused(bad, non_finite);
    }
}

#[test]
fn a_time_that_no_step_advances_or_a_surface_of_another_size_is_refused() {
    let (_, good) = running();
    let mut negative = good.clone();
    negative.time = -1.0;
    refused(
        negative,
        |e| matches!(e, Error::InvalidInput { name, .. } if name == "state time"),
    );
    let mut other = params(true);
    other.solver.surface_cells *= 2;
    let foreign = constant(other, 420e3, rpm(80.0)).state().clone();
    refused(
        foreign,
        |e| matches!(e, Error::InvalidParameter { name, .. } if name == "solver.surface_cells"),
    );
}

#[test]
fn an_open_measure_window_restores_and_runs_on_as_the_original() {
    let (mut sim, _) = running();
    sim.set_window(2.0, f64::INFINITY);
    sim.advance_to(3.0).unwrap();
    let saved = sim.state().clone();
    assert!(
        saved.is_finite(),
        "an open window's end is not a non-finite number"
    );
    sim.advance_to(4.0).unwrap();

    let mut restored = Simulation::from_parts(sim.params().clone(), saved.clone()).unwrap();
    restored.advance_to(4.0).unwrap();
    assert_eq!(restored.state(), sim.state());
    assert_eq!(restored.summary(), sim.summary());

    let (mut other, _) = running();
    other.set_state(&saved).unwrap();
    other.advance_to(4.0).unwrap();
    assert_eq!(other.state(), sim.state());

    // A window open at both ends is allowed too; a start or an end that is NaN or
    // infinite the other way is still a non-finite number.
    let mut both_open = saved.clone();
    both_open.window.as_mut().unwrap().start = f64::NEG_INFINITY;
    assert!(both_open.is_finite());
    for (start, end) in [
        (f64::NAN, f64::INFINITY),
        (f64::INFINITY, f64::INFINITY),
        (2.0, f64::NAN),
        (2.0, f64::NEG_INFINITY),
    ] {
        let mut bad = saved.clone();
        let w = bad.window.as_mut().unwrap();
        (w.start, w.end) = (start, end);
        refused(bad, non_finite);
    }
}
