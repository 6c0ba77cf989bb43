//! The locked step against the general one: the benchmark model stepped by the step's
//! locked instance (`step/mod.rs`) and by its general instance (the DR's code, the lock
//! tested at run time) gives the same state, bit for bit, after every step, and the same
//! events and solver counters.

use crate::inputs::InputSignal;
use crate::model::string::CONTRACTION;
use crate::scenario::Scenario;
use crate::sim::Simulation;

/// A benchmark-model scenario at top-drive speed `rpm`, step `h`, hookload `hookload` (N)
/// and well inclination `inclination` (rad).
fn benchmark(rpm: f64, h: f64, hookload: f64, inclination: f64) -> Simulation {
    let mut sc = Scenario::default();
    sc.params.regulator.enabled = false;
    sc.params.solver.step = h;
    sc.params.well.inclination = inclination;
    sc.hookload = InputSignal::constant(hookload);
    sc.topdrive_speed = InputSignal::constant(rpm * std::f64::consts::PI / 30.0);
    sc.build().expect("the scenario builds")
}

/// The bits of the state's mechanical part.
fn bits(s: &crate::sim::SimState) -> Vec<u64> {
    let numbers = s.position.iter().chain(&s.velocity).chain(&s.impulses);
    numbers
        .chain([&s.time, &s.topdrive_angle])
        .map(|x| x.to_bits())
        .collect()
}

/// Steps `a` by `internal_step` (which must take the locked instance) and `b` by the
/// general instance `steps` times, comparing the mechanical state's bits after every step
/// and the whole state's every 1000 steps and at the end (`Debug` prints each number's
/// shortest round-trip form, the sign of a zero included).
fn same_run(mut a: Simulation, mut b: Simulation, steps: usize) {
    let h = a.params.solver.step;
    for k in 0..steps {
        let s = &a.state;
        assert!(a.derived.model.exact_lock && a.derived.chain.is_none());
        assert_eq!(s.position[CONTRACTION].to_bits(), 0);
        assert_eq!(s.velocity[CONTRACTION].to_bits(), 0);
        let (ra, rb) = (a.internal_step(h), b.general_step(h));
        assert_eq!(ra.is_ok(), rb.is_ok(), "step {k}");
        assert_eq!(bits(&a.state), bits(&b.state), "step {k}");
        if k % 1000 == 0 || k + 1 == steps {
            assert_eq!(
                format!("{:?}", a.state),
                format!("{:?}", b.state),
                "step {k}"
            );
        }
    }
    assert_eq!(format!("{:?}", a.events), format!("{:?}", b.events));
    assert_eq!(a.stats, b.stats);
}

/// Drilling, stick-slip and bit bounce (past the depth-of-cut limit: the body contact's
/// general contact path), at a fine and a coarse step.
#[test]
fn the_locked_step_is_the_general_one_bit_for_bit() {
    for (rpm, h, hookload) in [
        (80.0, 1e-4, 420e3),
        (40.0, 1e-3, 420e3),
        (120.0, 1e-3, 380e3),
        (60.0, 5e-4, 440e3),
    ] {
        let steps = (6.0 / h) as usize;
        same_run(
            benchmark(rpm, h, hookload, 0.0),
            benchmark(rpm, h, hookload, 0.0),
            steps,
        );
    }
}

/// A deviated well: the stabilizers' friction rows, solved by the general contact path.
#[test]
fn the_locked_step_is_the_general_one_in_a_deviated_well() {
    let h = 1e-3;
    same_run(
        benchmark(60.0, h, 370e3, 0.8),
        benchmark(60.0, h, 370e3, 0.8),
        (6.0 / h) as usize,
    );
}

/// A state with a moving contraction (a restored state may carry one) takes the general
/// instance: the locked one's premise does not hold.
#[test]
fn a_moving_contraction_takes_the_general_step() {
    let sim = benchmark(80.0, 1e-3, 420e3, 0.0);
    let mut state = sim.state().clone();
    state.velocity[CONTRACTION] = 1e-3;
    let mut a = Simulation::from_parts(sim.params().clone(), state.clone()).unwrap();
    let mut b = Simulation::from_parts(sim.params().clone(), state).unwrap();
    for k in 0..2000 {
        let (ra, rb) = (a.internal_step(1e-3), b.general_step(1e-3));
        assert_eq!(ra.is_ok(), rb.is_ok(), "step {k}");
        assert_eq!(bits(&a.state), bits(&b.state), "step {k}");
    }
    assert_eq!(format!("{:?}", a.state), format!("{:?}", b.state));
    // The contraction kept its rate (the locked coordinate has no force).
    assert_eq!(a.state.velocity[CONTRACTION], 1e-3);
}

/// A restored state whose bit turns so fast that the smooth forces overflow: the locked
/// free motion declines the non-finite `h Q` and hands the step to the general instance,
/// which refuses it as the general step does, with the same error, both states left as
/// they were.
#[test]
fn an_overflowing_force_fails_as_in_the_general_step() {
    let sim = benchmark(80.0, 1e-3, 420e3, 0.0);
    for (coordinate, speed) in [(1, f64::MAX / 2.0), (0, -f64::MAX / 2.0)] {
        let mut state = sim.state().clone();
        state.velocity[coordinate] = speed;
        let mut a = Simulation::from_parts(sim.params().clone(), state.clone()).unwrap();
        let mut b = Simulation::from_parts(sim.params().clone(), state.clone()).unwrap();
        assert!(a.derived.model.exact_lock);
        let (ra, rb) = (a.internal_step(1e-3), b.general_step(1e-3));
        let (ea, eb) = (ra.unwrap_err(), rb.unwrap_err());
        assert_eq!(ea.to_string(), eb.to_string(), "coordinate {coordinate}");
        assert_eq!(format!("{:?}", a.state), format!("{:?}", state));
        assert_eq!(format!("{:?}", b.state), format!("{:?}", state));
    }
}
