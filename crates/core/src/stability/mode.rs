//! The name of a mode: torsional or axial, by the mechanism it continues from.
//!
//! Kinetic energy does not name these modes well: in the axial regenerative mode the bit
//! also turns, forced by the cutting torque, and its rotation carries most of the energy.
//! A mode is instead named by continuation: scale the axial-torsional couplings by `s`
//! (the cross terms of `M`, `C`, `K` and the depth of cut's `-(V / Omega_0) delta Phi`;
//! [`LinearSystem::with_coupling`]) from 1 down to 0, following the root by Newton's
//! method. At `s = 0` the characteristic matrix is block lower-triangular, and the root
//! is a root of the axial block (the regenerative axial delay equation: infinitely many
//! roots, the bit-bounce family) or of the torsional block (the torsional pendulums: the
//! stick-slip modes). Where the path cannot be followed (two roots collide on the way) the
//! kinetic-energy split decides instead.

use super::banded::Band;
use super::system::{polish, LinearSystem, Motion};
use nalgebra::{Complex, DMatrix};

/// Which mechanism a mode belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// The torsional pendulum(s): the stick-slip mode.
    Torsional,
    /// The regenerative axial modes: the bit-bounce family.
    Axial,
}

impl Mode {
    /// "torsional" or "axial".
    pub fn label(&self) -> &'static str {
        match self {
            Mode::Torsional => "torsional",
            Mode::Axial => "axial",
        }
    }
}

/// Continuation steps from full to zero coupling.
const STEPS: usize = 32;

/// The null vector of `Delta(lambda)`: the right singular vector of its smallest
/// singular value (None when `Delta(lambda)` has a non-finite entry: the SVD would panic).
pub fn mode_shape(
    system: &LinearSystem,
    lambda: Complex<f64>,
) -> Option<nalgebra::DVector<Complex<f64>>> {
    let delta = system.characteristic(lambda);
    if !delta.iter().all(|x| x.is_finite()) {
        return None;
    }
    let svd = delta.svd(false, true);
    let v_t = svd.v_t.expect("requested");
    let (i, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("at least one coordinate");
    Some(v_t.row(i).adjoint())
}

/// Share of the mode's kinetic energy in axial motion at `lambda`, 0..1 (None as
/// [`mode_shape`]).
pub fn axial_energy_share(system: &LinearSystem, lambda: Complex<f64>) -> Option<f64> {
    let v = mode_shape(system, lambda)?;
    let (mut axial, mut torsional) = (0.0, 0.0);
    for b in &system.bodies {
        let q: Complex<f64> = b.map.iter().zip(v.iter()).map(|(m, x)| x * *m).sum();
        let e = b.inertia * q.norm_sqr();
        match b.motion {
            Motion::Axial => axial += e,
            Motion::Torsional => torsional += e,
        }
    }
    Some(if axial + torsional > 0.0 {
        axial / (axial + torsional)
    } else {
        0.0
    })
}

/// How close the block of `Delta(lambda)` on the coordinates `idx` is to singular: its
/// smallest singular value over the sum of its terms' norms (`|lambda|^2 M`,
/// `|lambda| C`, `K`, the cutting term), a scale-free measure that is 0 at a root.
fn block_singularity(system: &LinearSystem, lambda: Complex<f64>, idx: &[usize]) -> f64 {
    if idx.is_empty() {
        return f64::INFINITY;
    }
    let pick =
        |m: &DMatrix<f64>| DMatrix::from_fn(idx.len(), idx.len(), |i, j| m[(idx[i], idx[j])]);
    let cut = &system.cut_force * system.cut_gauge.transpose();
    let regenerative = (Complex::new(1.0, 0.0) - (-lambda * system.delay).exp()).norm();
    let scale = lambda.norm_sqr() * pick(&system.mass).norm()
        + lambda.norm() * pick(&system.damping).norm()
        + pick(&system.stiffness).norm()
        + regenerative * pick(&cut).norm();
    let delta = system.characteristic(lambda);
    let block = DMatrix::from_fn(idx.len(), idx.len(), |i, j| delta[(idx[i], idx[j])]);
    if !block.iter().all(|x| x.is_finite()) {
        // The SVD panics on a non-finite entry: such a block says nothing.
        return f64::INFINITY;
    }
    block.singular_values().min() / scale.max(f64::MIN_POSITIVE)
}

/// The mode of the root `lambda` and the axial share of its kinetic energy (None as
/// [`mode_shape`]).
///
/// `band`: [`Band::of`] `system` (its couplings scaled keep or thin its pattern).
pub fn classify(system: &LinearSystem, band: &Band, lambda: Complex<f64>) -> Option<(Mode, f64)> {
    let share = axial_energy_share(system, lambda)?;
    let by_energy = if share > 0.5 {
        Mode::Axial
    } else {
        Mode::Torsional
    };
    let mut root = lambda;
    for k in 1..=STEPS {
        let s = 1.0 - k as f64 / STEPS as f64;
        match polish(&system.with_coupling(s), band, root) {
            Some(r) => root = r,
            None => return Some((by_energy, share)),
        }
    }
    let decoupled = system.with_coupling(0.0);
    let pick = |m: Motion| -> Vec<usize> {
        (0..system.dof())
            .filter(|&i| system.motions[i] == m)
            .collect()
    };
    let axial = block_singularity(&decoupled, root, &pick(Motion::Axial));
    let torsional = block_singularity(&decoupled, root, &pick(Motion::Torsional));
    let mode = if axial < torsional {
        Mode::Axial
    } else {
        Mode::Torsional
    };
    Some((mode, share))
}
