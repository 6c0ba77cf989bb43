//! `string.elements = 1` is the lumped model bit for bit (`docs/model.md` 12): whole runs
//! (BM and DR, stick-slip and bit bounce) hash to recorded digests of the lumped step, and
//! the pipe's geometry leaves them untouched.
//!
//! The expected digests are regression guards of the lumped step's arithmetic: a change of
//! the step that alters its round-off on purpose must regenerate them (run this digest
//! function on the code before and after, and say why they differ). The stick-slip pair
//! was regenerated when a bit at rest on its friction bound to the solve's tolerance came
//! to read as held (its speed then exactly 0 and its impulses split as at rest, where the
//! solve had left 1e-15 rad/s): the bounce pair did not move.

mod digest;
use digest::Digest;
use drillsim_core::{InputSignal, Params, Simulation};

fn rpm(x: f64) -> f64 {
    x * std::f64::consts::PI / 30.0
}

/// FNV-1a over the state, every Real output of the variable table and the energy ledger, every
/// 10 ms for 10 s, at the step 1e-4 s.
fn digest(mut p: Params, regulator: bool, d_a: f64) -> u64 {
    p.regulator.enabled = regulator;
    p.string.d_a = d_a;
    p.solver.step = 1e-4;
    let speed = if d_a > 1e6 {
        InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(80.0)), (2.0, rpm(50.0))])
    } else {
        InputSignal::constant(rpm(80.0))
    };
    let mut sim = Simulation::new(p, InputSignal::constant(420e3), speed).unwrap();
    let mut h = Digest::new();
    for k in 1..=1000 {
        sim.advance_to(k as f64 * 0.01).unwrap();
        h.coordinates(sim.state());
        h.add(sim.state().topdrive_angle);
        h.outputs(sim.outputs());
        let e = sim.energy();
        h.extend(&[
            e.topdrive,
            e.gravity,
            e.damping,
            e.cutting,
            e.wearflat,
            e.stops,
            e.stabilizers,
            e.stored,
        ]);
    }
    h.0
}

/// The lumped model's digests with the passive bit law (docs/model.md 3 and 11: one-sided
/// cutting, the cutters' bearing, the body on its ramped rock) and the generic direct solve
/// (the earlier known-layout solve retired), on the grid-exact clock (docs/cosimulation.md
/// 4): the step's arithmetic changed on purpose, and the trajectories of these unstable and
/// chaotic runs with it. (Before, at 2f75ce1, they were
/// 0x9a26bb1a9344d898, 0x7972186b49c71343, 0x0fb0a609897b4406 and 0x41f2a1e7eacdd385.)
/// Re-recorded at 91bfd6d over every Real output of the variable table, where they had
/// hashed a hand-kept list of 20 (0x7f9788b9597fe8e6, 0xda53c9eed01526b5,
/// 0x1ea1e5d7d2a18b6e, 0x7be2fbb3dedaf32c, which held there): the same runs.
const LUMPED: [(&str, bool, f64, u64); 4] = [
    ("bm_stick_slip", false, 1.2e6, 0x3a38190227e64468),
    ("dr_stick_slip", true, 1.2e6, 0xec5dfe5f82a209fd),
    ("bm_bounce", false, 1e5, 0xd1287800aababe0f),
    ("dr_bounce", true, 1e5, 0x0ec8731da02528da),
];

#[test]
fn one_element_is_the_lumped_model_bit_for_bit() {
    let got: Vec<u64> = LUMPED
        .iter()
        .map(|&(name, regulator, d_a, _)| {
            let got = digest(Params::default(), regulator, d_a);
            eprintln!("{name}: {got:016x}");
            got
        })
        .collect();
    for ((name, _, _, expected), got) in LUMPED.iter().zip(got) {
        assert_eq!(got, *expected, "{name}: {got:016x} vs {expected:016x}");
    }
}

#[test]
fn one_element_ignores_the_pipe_geometry() {
    let mut p = Params::default();
    p.pipe.length = 900.0;
    p.pipe.outer_diameter = 0.2;
    p.pipe.inner_diameter = 0.05;
    p.pipe.mass_factor = 1.5;
    p.pipe.youngs_modulus = 1e11;
    let (name, regulator, d_a, expected) = LUMPED[1];
    assert_eq!(digest(p, regulator, d_a), expected, "{name}");
}
