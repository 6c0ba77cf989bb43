//! The step is generic in its coordinates (issue 24; `crates/core/src/model/coordinates.rs`).
//!
//! Built with `--features stand-in-coordinate`, the model has a fourth coordinate of unit
//! mass that no force and no row touches. Every phase of the step forms `M^-1 Q`, `W^T v`
//! and `M^-1 W Lambda` over all coordinates, so the extra one adds only exact zeros: every
//! result must be what it is without it, bit for bit. `scripts/test-all.sh` runs the core's
//! tests so (this file, `inclined_identity` and `distributed_identity` among them); their
//! digests cover the discs, the
//! stops, the explicit chain, stick-slip and bounce, and this one's the phases they do not
//! reach: a surveyed well with the wall along the pipe, layered rock, the flats' wear, a
//! top drive under its controller, and the implicit chain beside the discs. The stand-in
//! is the first coordinate, so a phase that reads a physical one by a literal index, or
//! sums over three, moves a digest; one written in three-vectors does not compile. (The
//! linear stability analysis writes its own linearization, `stability/linearize.rs`, and
//! is not covered.)
//!
//! With the feature, the stand-in is also set moving: as a free unit mass it must keep its
//! speed and travel `v t`, the physical coordinates must not see it, and the stored energy
//! must rise by its kinetic energy `v^2 / 2` and nothing else.

mod digest;
use digest::Digest;
use drillsim_core::scenario::Scenario;
use drillsim_core::Simulation;

/// The DR drilling a surveyed well (the wall along 12 pipe elements) from a soft layer into
/// a hard one, its flats wearing, its top drive's motor under the PI controller.
fn scenario() -> Simulation {
    let doc = r#"{
      "parameters": {
        "string.elements": 12,
        "well.survey": [[0, 0, 0], [300, 0, 0], [900, 0.8, 0.5], [3000, 0.8, 0.5]],
        "well.mu_static": 0.3,
        "well.mu_kinetic": 0.25,
        "formation": {"layers": [
          {"thickness": 0.004, "epsilon": 60e6, "sigma": 60e6, "mu": 0.6},
          {"thickness": 10, "epsilon": 150e6, "sigma": 150e6, "mu": 0.6}
        ]},
        "bit.wear_coefficient": 1e-12,
        "topdrive.mode": 1
      },
      "inputs": {"wob": 100e3, "topdrive.speed": 8.0}
    }"#;
    Scenario::parse(doc)
        .expect("the scenario parses")
        .build()
        .expect("the scenario builds")
}

/// The DR with light axial damping on an implicit chain of 40 elements at the step
/// 1e-3 s, in a 30 degree well (the stabilizers' discs in the solve).
fn implicit_scenario() -> Simulation {
    let doc = r#"{
      "parameters": {
        "string.elements": 40,
        "solver.pipe_scheme": 2,
        "solver.step": 1e-3,
        "string.D_a": 1e5,
        "well.inclination": 0.5236
      },
      "inputs": {"hookload": 420e3, "topdrive.speed": 8.4}
    }"#;
    Scenario::parse(doc)
        .expect("the scenario parses")
        .build()
        .expect("the scenario builds")
}

/// FNV-1a over the physical coordinates, the top drive, the bit's outputs and the ledger
/// every 10 ms for `seconds`.
fn digest(sim: &mut Simulation, seconds: f64) -> u64 {
    let mut h = Digest::new();
    let steps = (seconds * 100.0).round() as usize;
    for k in 1..=steps {
        sim.advance_to(k as f64 * 0.01).unwrap();
        h.coordinates(sim.state());
        h.add(sim.state().topdrive_angle);
        let o = sim.outputs();
        h.extend(&[
            o.bit_depth,
            o.bit_rop,
            o.bit_speed,
            o.wob,
            o.tob,
            o.depth_of_cut,
            o.surface_torque,
            o.contraction,
            o.motor_torque,
            o.wearflat,
        ]);
        let e = sim.energy();
        h.extend(&[
            e.topdrive, e.gravity, e.damping, e.cutting, e.wearflat, e.wall,
        ]);
    }
    h.0
}

/// The digests of 2 s of [`scenario`] and of [`implicit_scenario`], recorded without the
/// feature. [`scenario`]'s re-recorded where the polish reads a disc within its rounding
/// of the rim as on it (it hashed 0x7cb78d7dcf105723 before): the run's outputs moved by
/// at most 1.3e-10 of their size over the 2 s, the solve's tolerance.
const EXPECTED: u64 = 0x7fd939dc6c8e8434;
const EXPECTED_IMPLICIT: u64 = 0x5ba538039c7687ea;

#[test]
fn the_phases_the_other_digests_miss_keep_their_bits() {
    let mut sim = scenario();
    let got = digest(&mut sim, 2.0);
    let o = sim.outputs();
    assert!(o.wearflat > sim.params().bit.wearflat, "the flats wear");
    assert!(sim.energy().wall > 0.0, "the wall takes work");
    assert!(
        o.bit_depth > 0.01,
        "the bit drills into the second layer: {}",
        o.bit_depth
    );
    assert_eq!(got, EXPECTED, "{got:#018x}");
}

#[test]
fn the_implicit_chain_and_the_discs_keep_their_bits() {
    let mut sim = implicit_scenario();
    let got = digest(&mut sim, 2.0);
    assert!(sim.outputs().bit_depth > 1e-3, "the bit drills");
    assert_eq!(got, EXPECTED_IMPLICIT, "{got:#018x}");
}

#[cfg(feature = "stand-in-coordinate")]
#[test]
fn a_moving_stand_in_is_a_free_mass_the_string_does_not_see() {
    use drillsim_core::model::coordinates::{COORDINATES, STAND_IN};
    assert_eq!(COORDINATES, 4);
    let speed = 0.5;
    let mut still = scenario();
    let mut moving = scenario();
    let mut st = moving.state().clone();
    st.velocity[STAND_IN] = speed;
    moving.set_state(&st).unwrap();
    let seconds = 2.0;
    assert_eq!(digest(&mut moving, seconds), EXPECTED);
    assert_eq!(digest(&mut still, seconds), EXPECTED);
    let st = moving.state();
    assert_eq!(st.velocity[STAND_IN], speed);
    let travel = st.position[STAND_IN];
    assert!(
        (travel - speed * seconds).abs() <= 1e-12,
        "travelled {travel}, not {}",
        speed * seconds
    );
    let added = moving.outputs().energy_stored - still.outputs().energy_stored;
    let kinetic = 0.5 * speed * speed;
    assert!(
        (added - kinetic).abs() <= 1e-9 * still.outputs().energy_stored.abs(),
        "stored energy rose by {added} J, not {kinetic}"
    );
}
