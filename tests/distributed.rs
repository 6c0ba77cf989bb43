//! The distributed pipe's element model (`docs/model.md` 12) against the continuous pipe:
//! the lumped defaults follow from the pipe's geometry, and the chain's natural
//! frequencies (from the very masses and stiffnesses the step uses) converge to the
//! continuous shaft's and rod's at second order in `N`. Also the parameter checks.

mod common;
use common::*;
use drillsim::model::pipe::{check_chain_step, ChainModel, PipeProperties};
use drillsim::Params;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// Shear modulus of the pipe steel from which `string.C_p` was derived, Pa.
const SHEAR_MODULUS: f64 = 79.3e9;

fn chain(n: i32) -> ChainModel {
    let mut p = Params::default();
    p.string.elements = n;
    ChainModel::new(&p).unwrap().expect("a chain for N >= 2")
}

/// Annulus area and polar moment of a tube, m2 and m4.
fn tube(od: f64, id: f64) -> (f64, f64) {
    let area = std::f64::consts::FRAC_PI_4 * (od * od - id * id);
    let polar = std::f64::consts::PI / 32.0 * (od.powi(4) - id.powi(4));
    (area, polar)
}

/// The upper collars of `docs/model.md` 9: 6.75 in x 2.8125 in, 120 m; (mass, inertia).
fn upper_collars(rho: f64) -> (f64, f64) {
    let (area, polar) = tube(6.75 * 0.0254, 2.8125 * 0.0254);
    (rho * area * 120.0, rho * polar * 120.0)
}

#[test]
fn lumped_defaults_follow_from_the_pipe_geometry() {
    let p = Params::default();
    let pipe = PipeProperties::new(&p);
    let rho = p.string.steel_density;
    let (_, polar) = tube(p.pipe.outer_diameter, p.pipe.inner_diameter);
    let (collar_mass, collar_inertia) = upper_collars(rho);
    // The pipe's totals as docs/model.md 9 quotes them.
    assert!(rel(pipe.mass, 44_098.0) < 1e-3, "pipe mass {}", pipe.mass);
    assert!(
        rel(pipe.inertia, 139.9) < 1e-3,
        "pipe inertia {}",
        pipe.inertia
    );
    // The lumped parameters from the same geometry, to 0.1 %.
    let c_p = SHEAR_MODULUS * polar / p.pipe.length;
    assert!(
        rel(p.string.c_p, c_p) < 1e-3,
        "C_p {} vs G J / L {c_p}",
        p.string.c_p
    );
    let m_a = pipe.mass + collar_mass;
    assert!(
        rel(p.string.m_a, m_a) < 1e-3,
        "M_a {} vs {m_a}",
        p.string.m_a
    );
    let i_a = collar_inertia + pipe.inertia / 3.0;
    assert!(
        rel(p.string.i_a, i_a) < 1e-3,
        "I_a {} vs {i_a}",
        p.string.i_a
    );
    // The torsional wave speed is the shear wave's, sqrt(G / rho).
    let c_t = (SHEAR_MODULUS / rho).sqrt();
    assert!(rel(pipe.torsional_wave_speed(), c_t) < 1e-3);
}

#[test]
fn the_chain_keeps_the_lumped_totals() {
    let p = Params::default();
    for n in [2, 7, 50] {
        let c = chain(n);
        let mass: f64 = c.node_mass.iter().sum::<f64>() + c.collar_mass;
        assert!(rel(mass, p.string.m_a) < 1e-14, "mass at N = {n}");
        let weight: f64 = c.node_weight.iter().sum::<f64>() + c.collar_weight;
        let w_a = drillsim::model::well::axial_weights(&p).0;
        assert!(rel(weight, w_a) < 1e-14, "weight at N = {n}");
        let d_a: f64 = c.node_axial_damping.iter().sum::<f64>() + c.collar_axial_damping;
        assert!(rel(d_a, p.string.d_a) < 1e-14, "D_a at N = {n}");
        let d_ta: f64 = c.node_torsional_damping.iter().sum::<f64>() + c.collar_torsional_damping;
        assert!(rel(d_ta, p.string.d_ta) < 1e-14, "D_ta at N = {n}");
        // An axial element is E A / L_e from the geometry, L_e = L / N.
        let (area, polar) = tube(p.pipe.outer_diameter, p.pipe.inner_diameter);
        let element = p.pipe.length / n as f64;
        let k = p.pipe.youngs_modulus * area / element;
        assert!(rel(c.axial_stiffness, k) < 1e-12, "E A / L_e at N = {n}");
        // A torsional element is G J / L_e, to the 0.1 % that C_p is G J / L.
        let kt = SHEAR_MODULUS * polar / element;
        assert!(
            rel(c.torsional_stiffness, kt) < 1e-3,
            "G J / L_e at N = {n}"
        );
        // The assembled chain, clamped at the top drive, is C_p at its tip: the tip's
        // static compliance (K^-1 at the tip) is 1 / C_p, N springs in series.
        let (stiffness, _) = c.torsional_matrices(1.0);
        let compliance = stiffness.try_inverse().unwrap()[(n as usize - 1, n as usize - 1)];
        assert!(
            rel(compliance * p.string.c_p, 1.0) < 1e-10,
            "series at N = {n}"
        );
    }
}

/// Ascending angular frequencies of `K phi = w^2 M phi` (M diagonal), rad/s.
fn frequencies(k: &DMatrix<f64>, m: &DVector<f64>) -> Vec<f64> {
    let scale = m.map(|x| 1.0 / x.sqrt());
    let a = DMatrix::from_fn(k.nrows(), k.ncols(), |i, j| scale[i] * k[(i, j)] * scale[j]);
    let mut w: Vec<f64> = SymmetricEigen::new(a)
        .eigenvalues
        .iter()
        .map(|&l| l.max(0.0).sqrt())
        .collect();
    w.sort_by(|a, b| a.partial_cmp(b).unwrap());
    w
}

/// The root of `f` in `[lo, hi]` (a sign change) by bisection.
fn root(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let f_lo = f(lo);
    assert!(f_lo * f(hi) < 0.0, "no sign change in [{lo}, {hi}]");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) < 0.0) == (f_lo < 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The continuous shaft clamped at the top with a tip inertia: `beta tan beta = I_p / I_tip`,
/// `w = beta c_t / L`; the first `count` modes.
fn shaft_frequencies(pipe: &PipeProperties, tip: f64, count: usize) -> Vec<f64> {
    let r = pipe.inertia / tip;
    let f = |b: f64| b * b.sin() - r * b.cos();
    let pi = std::f64::consts::PI;
    (0..count)
        .map(|k| {
            let b = root(f, k as f64 * pi, k as f64 * pi + 0.5 * pi);
            b * pipe.torsional_wave_speed() / pipe.length
        })
        .collect()
}

/// The continuous rod free at the top (constant hookload) with a tip mass: `tan beta =
/// -(M_tip / m_p) beta`, `w = beta c_a / L`; the first `count` elastic modes.
fn rod_frequencies(pipe: &PipeProperties, tip: f64, count: usize) -> Vec<f64> {
    let mu = tip / pipe.mass;
    let f = |b: f64| b.sin() + mu * b * b.cos();
    let pi = std::f64::consts::PI;
    (1..=count)
        .map(|k| {
            let b = root(f, (k as f64 - 0.5) * pi, k as f64 * pi);
            b * pipe.axial_wave_speed() / pipe.length
        })
        .collect()
}

/// Relative errors of the chain's first three torsional and axial modes at `n` elements:
/// the tip is the collars with the bit body locked to them (BM), free at the bit.
fn errors(n: i32) -> ([f64; 3], [f64; 3]) {
    let p = Params::default();
    let c = chain(n);
    let pipe = c.pipe;
    let (k, m) = c.torsional_matrices(c.collar_inertia + p.string.i_b);
    let w = frequencies(&k, &m);
    let exact = shaft_frequencies(&pipe, p.string.i_a - pipe.inertia / 3.0 + p.string.i_b, 3);
    let torsional = [0, 1, 2].map(|i| rel(w[i], exact[i]));
    let (k, m) = c.axial_matrices(c.collar_mass + p.string.m_b);
    let w = frequencies(&k, &m);
    assert!(w[0] < 1e-6 * w[1], "one rigid-body mode: {}", w[0]);
    let exact = rod_frequencies(&pipe, p.string.m_a - pipe.mass + p.string.m_b, 3);
    let axial = [0, 1, 2].map(|i| rel(w[i + 1], exact[i]));
    (torsional, axial)
}

#[test]
fn natural_frequencies_converge_to_the_continuous_pipe_at_second_order() {
    let (t50, a50) = errors(50);
    println!("N = 50: torsional errors {t50:?}, axial errors {a50:?}");
    for i in 0..3 {
        assert!(t50[i] < 0.01, "torsional mode {} off by {}", i + 1, t50[i]);
        assert!(a50[i] < 0.01, "axial mode {} off by {}", i + 1, a50[i]);
    }
    let (t20, a20) = errors(20);
    let (t40, a40) = errors(40);
    let (t80, a80) = errors(80);
    for i in 0..3 {
        let order = |e1: f64, e2: f64| (e1 / e2).log2();
        let (ot1, ot2) = (order(t20[i], t40[i]), order(t40[i], t80[i]));
        let (oa1, oa2) = (order(a20[i], a40[i]), order(a40[i], a80[i]));
        println!(
            "mode {}: torsional order {ot1:.3} (20-40), {ot2:.3} (40-80); axial {oa1:.3}, {oa2:.3}",
            i + 1
        );
        for o in [ot1, ot2, oa1, oa2] {
            assert!(
                (1.8..2.2).contains(&o),
                "observed order {o} for mode {}",
                i + 1
            );
        }
    }
}

#[test]
fn the_pipe_must_leave_mass_and_inertia_to_the_collars() {
    let mut p = Params::default();
    p.string.elements = 10;
    p.string.m_a = 40_000.0;
    let err = p.validate().unwrap_err().to_string();
    assert!(err.contains("string.M_a"), "{err}");
    let mut p = Params::default();
    p.string.elements = 10;
    p.string.i_a = 40.0;
    let err = p.validate().unwrap_err().to_string();
    assert!(err.contains("string.I_a"), "{err}");
    // The lumped model does not use the pipe's geometry: the same values pass at N = 1.
    p.string.elements = 1;
    p.validate().unwrap();
}

#[test]
fn a_step_beyond_the_explicit_limit_is_refused_naming_the_elements() {
    let mut p = Params::default();
    p.string.elements = 50;
    p.solver.step = 1e-3;
    p.validate().unwrap();
    p.solver.pipe_scheme = 1; // explicit
    check_chain_step(&p).expect("N = 50 runs at 1 ms");
    let max = ChainModel::new(&p).unwrap().unwrap().max_step();
    // The bound is conservative but not far off: h w_max, with the Gershgorin bound, is
    // about 2 sqrt(k / m) for the axial chain.
    assert!(max > 2e-3 && max < 0.01, "largest step at N = 50: {max}");
    p.string.elements = 1000;
    // A valid parameter set (the linearization takes it), but not a simulation's.
    p.validate().unwrap();
    let err = check_chain_step(&p).unwrap_err().to_string();
    assert!(
        err.contains("string.elements") && err.contains("solver.step"),
        "{err}"
    );
    p.solver.step = 1e-4;
    check_chain_step(&p).expect("N = 1000 runs at 0.1 ms");
    p.string.elements = 1001;
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .contains("string.elements"));
    p.string.elements = 0;
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .contains("string.elements"));
    p.string.elements = 1;
    p.pipe.inner_diameter = p.pipe.outer_diameter;
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .contains("pipe.inner_diameter"));
}
