//! The distributed pipe carries the whole string's weight (`docs/model.md` 12): the weight
//! applied to the bit, and the bit body's own weight in a steep well, are the lumped
//! model's at every `N`, so a stationary start stays stationary and the applied weight
//! does not depend on `N`.

mod common;
use common::*;
use drillsim::model::params::GRAVITY;
use drillsim::model::pipe::ChainModel;
use drillsim::model::well::axial_weights;
use drillsim::Params;

/// `p` with `n` elements.
fn with_elements(p: &Params, n: i32) -> Params {
    let mut p = p.clone();
    p.string.elements = n;
    p
}

#[test]
fn the_applied_weight_is_the_whole_strings_at_every_n() {
    let base = params(false);
    let (upper, lower) = axial_weights(&base);
    let hookload = 420e3;
    let mut summaries = Vec::new();
    for n in [1, 20] {
        let mut sim = constant(with_elements(&base, n), hookload, rpm(80.0));
        sim.advance_to(5.0).unwrap();
        summaries.push(sim.summary());
    }
    // Stationary: the applied weight is `W_a + W_b - H` throughout, at both N.
    let expected = upper + lower - hookload;
    for s in &summaries {
        assert!(
            rel(s.applied_weight, expected) < 1e-9,
            "applied weight {} vs {expected}",
            s.applied_weight
        );
    }
    assert!(rel(summaries[1].avg_rop, summaries[0].avg_rop) < 1e-9);
}

/// The bit body's weight in a well steep enough that the string's lost weight
/// `B_f g M_ds (1 - cos Theta)` exceeds the collars' (but not the upper assembly's).
fn check_steep(inclination: f64, m_ds: f64) {
    let mut p = params(false);
    p.well.inclination = inclination;
    p.well.m_ds = m_ds;
    let (upper, lower) = axial_weights(&p);
    let bg = p.buoyancy() * GRAVITY;
    let loss = bg * m_ds * (1.0 - inclination.cos());
    let collars = ChainModel::new(&with_elements(&p, 20)).unwrap().unwrap();
    // The regime: more than the collars' weight lost, the bit body's whole in the lumped.
    assert!(loss > bg * collars.collar_mass && upper > 0.0 && lower == bg * p.string.m_b);
    // Off bottom by nothing: the hookload leaves a moderate weight on bit.
    let hookload = upper + lower - 60e3;
    for regulator in [false, true] {
        let mut q = with_elements(&p, 20);
        q.regulator.enabled = regulator;
        let mut sim = constant(q, hookload, rpm(80.0));
        let st = sim.stationary_now();
        sim.advance_to(1.0).unwrap();
        let o = sim.outputs();
        assert!(
            rel(o.bit_rop, st.rop) < 1e-9 && rel(o.bit_speed, st.speed) < 1e-9,
            "Theta {inclination}, M_ds {m_ds}: rop {} vs {}, speed {} vs {}",
            o.bit_rop,
            st.rop,
            o.bit_speed,
            st.speed
        );
        assert!(rel(o.wob, st.wob()) < 1e-9, "wob {} vs {}", o.wob, st.wob());
    }
}

#[test]
fn a_horizontal_well_keeps_the_bit_bodys_weight() {
    check_steep(std::f64::consts::FRAC_PI_2, Params::default().well.m_ds);
}

#[test]
fn a_60_degree_well_with_a_heavy_string_keeps_the_bit_bodys_weight() {
    check_steep(60f64.to_radians(), 40e3);
}
