//! The inclined well's step (stabilizer discs beside the bit's rows) is a regression-
//! guarded arithmetic: BM and DR runs at 45 degrees, in stick-slip and at the nominal load,
//! hash to recorded digests. The polish of the prox solve tries the active set the
//! Gauss-Seidel iterate points to first (crates/core/src/solver/polish.rs); the digests were recorded
//! with that order and are those of the plain order before it (806c24f gives the same
//! four). A change that alters the round-off on purpose must regenerate them and say why
//! they differ.

mod digest;
use digest::Digest;
use drillsim_core::{InputSignal, Params, Simulation};

/// FNV-1a over the state and every Real output of the variable table every 10 ms for 5 s.
fn digest(regulator: bool, hookload: f64) -> u64 {
    let mut p = Params::default();
    p.regulator.enabled = regulator;
    p.well.inclination = std::f64::consts::FRAC_PI_4;
    let speed = InputSignal::constant(80.0 * std::f64::consts::PI / 30.0);
    let mut sim = Simulation::new(p, InputSignal::constant(hookload), speed).unwrap();
    let mut h = Digest::new();
    for k in 1..=500 {
        sim.advance_to(k as f64 * 0.01).unwrap();
        h.coordinates(sim.state());
        h.outputs(sim.outputs());
    }
    h.0
}

#[test]
fn inclined_runs_keep_their_bits() {
    let got = [
        digest(false, 380e3),
        digest(false, 420e3),
        digest(true, 380e3),
        digest(true, 420e3),
    ];
    assert_eq!(got, EXPECTED);
}

/// Re-recorded at 91bfd6d over every Real output of the variable table, where they had
/// hashed four (0xaeeb56b4a3973404, 0x631e54ef4c6a796c, 0xd3fd7cf29c318bc1,
/// 0xfe3b7e854ba1246f, which held there): the same runs.
const EXPECTED: [u64; 4] = [
    0x2d6aaa3494664287,
    0xfe760d389f422471,
    0x7c3dcb237cfd6015,
    0x2185bd39fbaaeca7,
];
