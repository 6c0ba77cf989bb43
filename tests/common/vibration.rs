//! The distributed string's free vibration: its chain's modes from the very masses and
//! stiffnesses the step uses, and the periods of the step's own modal velocities.

use drillsim::model::pipe::ChainModel;
use drillsim::{InputSignal, Simulation};
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// Mode shapes (columns, M-normalized) and frequencies of `K phi = w^2 M phi`, ascending.
pub fn modes(k: &DMatrix<f64>, m: &DVector<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let scale = m.map(|x| 1.0 / x.sqrt());
    let a = DMatrix::from_fn(k.nrows(), k.ncols(), |i, j| scale[i] * k[(i, j)] * scale[j]);
    let eig = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..m.len()).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].partial_cmp(&eig.eigenvalues[b]).unwrap());
    let shapes = DMatrix::from_fn(m.len(), m.len(), |i, j| {
        scale[i] * eig.eigenvectors[(i, order[j])]
    });
    let w = order
        .iter()
        .map(|&j| eig.eigenvalues[j].max(0.0).sqrt())
        .collect();
    (shapes, w)
}

/// Undamped BM whose bit lifts off the rock (hookload 1 kN above the weight), with `n`
/// elements stepped at `step` by `solver.pipe_scheme` `scheme`: the pipe and the
/// collars-with-bit vibrate freely.
pub fn free_string(n: i32, speed: InputSignal, step: f64, scheme: i32) -> (Simulation, ChainModel) {
    let mut p = super::params(false);
    p.string.elements = n;
    p.string.d_a = 0.0;
    p.string.d_ta = 0.0;
    p.string.d_tb = 0.0;
    p.solver.step = step;
    p.solver.pipe_scheme = scheme;
    let chain = ChainModel::new(&p).unwrap().unwrap();
    let (upper, lower) = drillsim::model::well::axial_weights(&p);
    let hookload = InputSignal::constant(upper + lower + 1e3);
    (Simulation::new(p, hookload, speed).unwrap(), chain)
}

/// Period of a signal from its zero crossings (linear interpolation between samples), s.
pub fn period(samples: &[(f64, f64)]) -> f64 {
    let mut crossings = Vec::new();
    for w in samples.windows(2) {
        let ((t0, y0), (t1, y1)) = (w[0], w[1]);
        if y0 < 0.0 && y1 >= 0.0 || y0 > 0.0 && y1 <= 0.0 {
            crossings.push(t0 + (t1 - t0) * y0 / (y0 - y1));
        }
    }
    assert!(
        crossings.len() >= 6,
        "too few zero crossings: {}",
        crossings.len()
    );
    2.0 * (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

/// The free string of `n` elements at `step` and `scheme`, turned briefly and then held
/// (clamped): the periods of the step's modal velocities of the first torsional and the
/// first elastic axial mode over 25 s, sampled every `sample` s, and the chain's own
/// periods, `((torsional, chain's), (axial, chain's))`. The projection `phi^T M v` removes
/// every other mode, the rigid rise included.
pub fn modal_periods(n: i32, step: f64, scheme: i32, sample: f64) -> ((f64, f64), (f64, f64)) {
    let turn = InputSignal::Table(vec![(0.0, 0.0), (0.05, 0.0), (0.1, 1.0), (0.15, 0.0)]);
    let (mut sim, chain) = free_string(n, turn, step, scheme);
    let p = sim.params().clone();
    let n = chain.elements;
    let (k, m) = chain.torsional_matrices(chain.collar_inertia + p.string.i_b);
    let (shapes_t, w_t) = modes(&k, &m);
    let (k, m) = chain.axial_matrices(chain.collar_mass + p.string.m_b);
    let (shapes_a, w_a) = modes(&k, &m);
    let (mut torsion, mut axial) = (Vec::new(), Vec::new());
    let mut t = 0.2;
    while t < 25.0 {
        sim.advance_to(t).unwrap();
        let s = sim.state();
        let mut q_t = 0.0;
        for j in 0..n - 1 {
            q_t += shapes_t[(j, 0)] * chain.node_inertia[j] * s.chain.angular_velocity[j];
        }
        q_t += shapes_t[(n - 1, 0)] * (chain.collar_inertia + p.string.i_b) * s.velocity[1];
        let mut q_a = 0.0;
        for j in 0..n {
            q_a += shapes_a[(j, 1)] * chain.node_mass[j] * s.chain.axial_velocity[j];
        }
        q_a += shapes_a[(n, 1)] * (chain.collar_mass + p.string.m_b) * s.velocity[0];
        torsion.push((t, q_t));
        axial.push((t, q_a));
        t += sample;
    }
    assert!(sim.outputs().off_bottom, "the bit must hang free");
    let tau = 2.0 * std::f64::consts::PI;
    (
        (period(&torsion), tau / w_t[0]),
        (period(&axial), tau / w_a[1]),
    )
}
