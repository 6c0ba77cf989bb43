//! Fixed memory: the regenerative delay is a surface of fixed size, so the simulator's
//! state is as large after 1000 s as after 10 s, through stick-slip.

mod common;
use common::*;
use drillsim::{InputSignal, Simulation};

#[test]
fn state_size_does_not_grow_with_simulated_time() {
    let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(50.0))]);
    let mut sim = Simulation::new(params(true), InputSignal::constant(420e3), speed).unwrap();
    sim.advance_to(10.0).unwrap();
    let early = sim.state_bytes();
    let early_json = serde_json::to_vec(sim.state()).unwrap().len();
    sim.advance_to(1000.0).unwrap();
    assert!(
        sim.running_summary().stick_fraction > 0.0,
        "the run must stick-slip"
    );
    assert_eq!(sim.state_bytes(), early);
    // The serialized state (the FMU state) only differs in how many digits numbers take.
    let late = serde_json::to_vec(sim.state()).unwrap();
    let late_json = late.len();
    // And it round-trips exactly: every number in it is finite.
    let back: drillsim::sim::SimState = serde_json::from_slice(&late).unwrap();
    assert_eq!(&back, sim.state());
    assert!(
        (late_json as f64) < 1.2 * early_json as f64,
        "{early_json} -> {late_json} bytes"
    );
}
