//! The linear stability analysis (`docs/model.md` 13) of the distributed string
//! (`docs/model.md` 12): the linearization appends the chain's coordinates with the same
//! masses, springs and dampers as the step, its roots are the chain's natural frequencies
//! when the cutting is taken out, and the stick-slip mode of 50 elements is the lumped
//! model's, slightly lower.

mod common;
use common::rpm;
use drillsim::model::pipe::ChainModel;
use drillsim::stability::*;
use drillsim::Params;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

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

#[test]
fn without_cutting_the_roots_are_the_chains_natural_frequencies() {
    let mut p = Params::default();
    p.string.elements = 20;
    let chain = ChainModel::new(&p).unwrap().unwrap();
    let mut lin = linearize(&p, 420e3, rpm(80.0)).unwrap().unwrap();
    assert_eq!(lin.system.dof(), 2 + 20 + 19);
    // No cutting feedback; stiffness-proportional damping C = b K, so that each undamped
    // mode w becomes the root -b w^2 / 2 + i w sqrt(1 - (b w / 2)^2), the lowest rightmost.
    lin.system.cut_force.fill(0.0);
    let b = 1e-3;
    lin.system.damping = &lin.system.stiffness * b;
    // The rigid axial mode, undamped now, is a double root at 0: one is dropped as the
    // depth translation, the other (round-off from 0) left out here.
    let roots: Vec<_> = rightmost_roots(&lin.system, Discretization::default(), 8)
        .unwrap()
        .into_iter()
        .filter(|r| r.value.im > 1e-6)
        .collect();
    assert!(roots.len() >= 5);
    let torsional = frequencies(
        &chain
            .torsional_matrices(chain.collar_inertia + p.string.i_b)
            .0,
        &chain
            .torsional_matrices(chain.collar_inertia + p.string.i_b)
            .1,
    );
    let (k, m) = chain.axial_matrices(chain.collar_mass + p.string.m_b);
    let axial = frequencies(&k, &m);
    // The four lowest: torsional 1, torsional 2, axial 1 (the rigid axial mode is dropped).
    let mut expected: Vec<(f64, Mode)> = vec![
        (torsional[0], Mode::Torsional),
        (torsional[1], Mode::Torsional),
        (torsional[2], Mode::Torsional),
        (axial[1], Mode::Axial),
        (axial[2], Mode::Axial),
    ];
    expected.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    for (root, (w, mode)) in roots.iter().zip(&expected) {
        let re = -b * w * w / 2.0;
        let im = w * (1.0 - (b * w / 2.0).powi(2)).sqrt();
        println!("root {} vs {re} + {im} i ({})", root.value, mode.label());
        assert!(
            (root.value.re - re).abs() < 1e-9 * w,
            "{} vs {re}",
            root.value
        );
        assert!(
            (root.value.im - im).abs() < 1e-9 * w,
            "{} vs {im}",
            root.value
        );
        assert_eq!(root.mode, *mode);
    }
}

#[test]
fn fifty_elements_keep_the_lumped_stick_slip_mode() {
    let lumped = Params::default();
    let mut p = lumped.clone();
    p.string.elements = 50;
    let rightmost_torsional = |p: &Params| {
        let lin = linearize(p, 420e3, rpm(80.0)).unwrap().unwrap();
        let roots = rightmost_roots(&lin.system, Discretization::default(), 6).unwrap();
        *roots.iter().find(|r| r.mode == Mode::Torsional).unwrap()
    };
    let (one, fifty) = (rightmost_torsional(&lumped), rightmost_torsional(&p));
    p.string.elements = 20;
    let twenty = rightmost_torsional(&p);
    println!(
        "torsional root N = 1: {}, N = 20: {}, N = 50: {}",
        one.value, twenty.value, fifty.value
    );
    // Both unstable (docs/model.md 9: BM stick-slip at 80 rpm), at nearly the same
    // frequency: the distributed pipe's mode sits a few percent below the lumped one
    // (its undamped first mode 1 % below the Rayleigh estimate, its damping spread over
    // the pipe where the mode's amplitude is smaller).
    assert!(one.growth_rate() > 0.0 && fifty.growth_rate() > 0.0);
    let shift = fifty.value.im / one.value.im - 1.0;
    assert!((-0.08..0.0).contains(&shift), "frequency shift {shift}");
    // And converged in N: 20 and 50 elements agree to 0.5 % of the root.
    let change = (fifty.value - twenty.value).norm() / fifty.value.norm();
    assert!(change < 5e-3, "N = 20 vs 50: {change}");
}

#[test]
fn the_linearization_takes_any_n_the_simulation_needs_a_fine_step() {
    // 500 elements need about 4.9e-4 s for the explicit step; the linearization takes no
    // time steps and so no step limit, at a 1e-3 s step. (The explicit scheme named: auto
    // would step the chain implicitly.)
    let mut p = Params::default();
    p.string.elements = 500;
    p.solver.step = 1e-3;
    p.solver.pipe_scheme = 1;
    let lin = linearize(&p, 420e3, rpm(80.0)).unwrap().unwrap();
    assert_eq!(lin.system.dof(), 2 + 500 + 499);
    let speed = drillsim::InputSignal::constant(rpm(80.0));
    let hookload = drillsim::InputSignal::constant(420e3);
    let err = drillsim::Simulation::new(p.clone(), hookload.clone(), speed.clone())
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("string.elements") && err.contains("solver.step"),
        "{err}"
    );
    let chain = ChainModel::new(&p).unwrap().unwrap();
    p.solver.step = chain.max_step();
    assert!(drillsim::Simulation::new(p, hookload, speed).is_ok());
}

#[test]
fn the_band_solve_equals_the_dense_one_and_the_band_stays_narrow() {
    // Delta(lambda) x = r in the band form (reverse Cuthill-McKee, elimination inside the
    // band) against nalgebra's dense LU, for the lumped and two distributed strings at
    // points on and off the roots' region; the band's width does not grow with N.
    use drillsim::stability::banded::Band;
    use nalgebra::Complex;
    for (elements, regulator) in [(1, false), (1, true), (20, true), (50, false)] {
        let mut p = Params::default();
        p.string.elements = elements;
        p.regulator.enabled = regulator;
        let lin = linearize(&p, 400e3, rpm(80.0)).unwrap().unwrap();
        let s = &lin.system;
        let band = Band::of(s);
        let (lower, upper) = band.bandwidths();
        if elements > 1 {
            assert!(
                lower <= 4 && upper <= 4,
                "N = {elements}: bandwidths {lower}, {upper}"
            );
        }
        let m = s.dof();
        let r = DVector::from_fn(m, |i, _| {
            Complex::new((i as f64).sin(), 1.0 + (i as f64).cos())
        });
        for lambda in [
            Complex::new(0.1, 2.0),
            Complex::new(-3.0, 40.0),
            Complex::new(1.8, 30.4),
        ] {
            let dense = s.characteristic(lambda).lu().solve(&r).unwrap();
            let banded = band.solve_characteristic(s, lambda, &r).unwrap();
            let err = (&dense - &banded).norm() / dense.norm();
            assert!(err < 1e-11, "N = {elements}, lambda {lambda}: {err:.2e}");
        }
    }
}

#[test]
fn every_polished_root_of_a_long_string_makes_delta_singular() {
    // The roots at N = 50 (polished in the band form) against the characteristic matrix
    // itself: its smallest singular value there, relative to its largest, is round-off.
    let mut p = Params::default();
    p.string.elements = 50;
    let lin = linearize(&p, 400e3, rpm(80.0)).unwrap().unwrap();
    let roots = rightmost_roots(&lin.system, Discretization::default(), 12).unwrap();
    assert!(roots.len() >= 6);
    for r in roots.iter().filter(|r| r.polished) {
        let sv = lin.system.characteristic(r.value).singular_values();
        let ratio = sv.min() / sv.max();
        assert!(
            ratio < 1e-12,
            "root {}: smallest singular value {ratio:.2e} of the largest",
            r.value
        );
    }
}
