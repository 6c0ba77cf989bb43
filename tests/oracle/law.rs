//! The benchmark model's constants, derived from the parameters as docs/model.md 2, 3, 9
//! and 11 write them (vertical well, homogeneous rock, the regulator locked).

use drillsim::Params;
use std::f64::consts::PI;

/// Standard gravity of docs/model.md 2.
const G: f64 = 9.81;

#[derive(Clone, Copy, Debug)]
pub struct Law {
    /// The one body: mass `M_a + M_b`, inertia `I_a + I_b`.
    pub mass: f64,
    pub inertia: f64,
    pub c_p: f64,
    pub d_a: f64,
    /// `D_ta + D_tb`: on one body both act on `Phi_b'`.
    pub d_t: f64,
    /// `W_s = B_f (M_a + M_b) g`.
    pub weight: f64,
    pub blades: u32,
    pub radius: f64,
    /// The sector `2 pi / n`.
    pub period: f64,
    /// `W_c = wc_per_d d`, `Tbar_c = tc_per_d d`, and their ratio `2 zeta / a`.
    pub wc_per_d: f64,
    pub tc_per_d: f64,
    pub k: f64,
    /// `Wbar_f = n a sigma l`, `beta = mu xi a / 2`.
    pub wf_bar: f64,
    pub beta: f64,
    pub d_max: f64,
    pub ramp: f64,
    pub step: f64,
}

impl Law {
    pub fn new(p: &Params) -> Self {
        assert!(!p.regulator.enabled, "the oracle is the benchmark model");
        assert!(p.well.inclination == 0.0 && p.formation.is_empty());
        assert!(p.string.elements == 1);
        let n = p.bit.blades as f64;
        let a = p.bit.radius;
        let eps = p.rock.epsilon;
        let mass = p.string.m_a + p.string.m_b;
        Law {
            mass,
            inertia: p.string.i_a + p.string.i_b,
            c_p: p.string.c_p,
            d_a: p.string.d_a,
            d_t: p.string.d_ta + p.string.d_tb,
            weight: (1.0 - p.mud_density / p.string.steel_density) * mass * G,
            blades: p.bit.blades as u32,
            radius: a,
            period: 2.0 * PI / n,
            wc_per_d: n * a * p.bit.zeta * eps,
            tc_per_d: 0.5 * n * a * a * eps,
            k: 2.0 * p.bit.zeta / a,
            wf_bar: n * a * p.rock.sigma * p.bit.wearflat,
            beta: p.rock.mu * p.bit.xi * a / 2.0,
            d_max: p.bit.doc_limit,
            ramp: p.bit.body_ramp,
            step: p.solver.step,
        }
    }
}
