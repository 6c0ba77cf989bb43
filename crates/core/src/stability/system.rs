//! A linear system with one constant regenerative delay: the form every linearized drill
//! string takes (`docs/model.md` 13).
//!
//! ```text
//! M x''(t) + C x'(t) + K x(t) + e g^T (x(t) - x(t - tau)) = 0
//! ```
//!
//! `x` are perturbations of the generalized coordinates; `g^T (x(t) - x(t - tau))` is the
//! perturbation of the depth of cut `delta d`, and `e delta d` the generalized force of
//! the cutting laws' perturbation (`W_c` and `T_c` grow with `d`). The characteristic
//! matrix is `Delta(lambda) = lambda^2 M + lambda C + K + e g^T (1 - exp(-lambda tau))`.
//!
//! The bodies list the physical inertias as linear maps of `x`, with whether each moves
//! axially or in torsion: the kinetic energy of a mode splits over them, which names the
//! mode. An N-element string fills the same struct with its larger matrices.

use super::banded::Band;
use nalgebra::{Complex, DMatrix, DVector};

/// Whether a body moves along the hole axis or turns about it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Motion {
    /// Axial translation (m).
    Axial,
    /// Rotation about the axis (rad).
    Torsional,
}

/// One physical inertia: its coordinate is `map . x`, its kinetic energy
/// `1/2 inertia (map . x')^2`.
#[derive(Debug, Clone)]
pub struct Body {
    /// What the body is, for reports (e.g. "upper body, axial").
    pub name: &'static str,
    /// Axial or torsional.
    pub motion: Motion,
    /// Mass (kg) or polar inertia (kg m2).
    pub inertia: f64,
    /// The body coordinate as a linear map of the generalized coordinates.
    pub map: DVector<f64>,
}

/// The linear delay system about one stationary state.
#[derive(Debug, Clone)]
pub struct LinearSystem {
    /// Names of the generalized coordinates, for reports.
    pub coordinates: Vec<&'static str>,
    /// Whether each generalized coordinate is axial or torsional (names the modes).
    pub motions: Vec<Motion>,
    /// Mass matrix `M` (symmetric positive definite).
    pub mass: DMatrix<f64>,
    /// Damping matrix `C` (viscous dampers and the linearized stabilizer friction).
    pub damping: DMatrix<f64>,
    /// Stiffness matrix `K` (pipe torsion, regulator spring).
    pub stiffness: DMatrix<f64>,
    /// Generalized force per unit depth of cut `e` (N/m on axial, N m/m on angular rows).
    pub cut_force: DVector<f64>,
    /// Depth-of-cut gauge `g`: `delta d = g . (x(t) - x(t - tau))`.
    pub cut_gauge: DVector<f64>,
    /// The regenerative delay `tau = 2 pi / (n Omega_0)`, s.
    pub delay: f64,
    /// The physical inertias, whose energy names a mode.
    pub bodies: Vec<Body>,
}

impl LinearSystem {
    /// Number of generalized coordinates.
    pub fn dof(&self) -> usize {
        self.mass.nrows()
    }

    /// Whether every matrix entry and the delay are finite (and the delay positive): what
    /// the spectrum's dense solves need.
    pub fn is_finite(&self) -> bool {
        let finite = |m: &DMatrix<f64>| m.iter().all(|x| x.is_finite());
        finite(&self.mass)
            && finite(&self.damping)
            && finite(&self.stiffness)
            && self.cut_force.iter().all(|x| x.is_finite())
            && self.cut_gauge.iter().all(|x| x.is_finite())
            && self.delay.is_finite()
            && self.delay > 0.0
    }

    /// The characteristic matrix `Delta(lambda)`.
    pub fn characteristic(&self, lambda: Complex<f64>) -> DMatrix<Complex<f64>> {
        let c = |m: &DMatrix<f64>| m.map(|x| Complex::new(x, 0.0));
        let regenerative = Complex::new(1.0, 0.0) - (-lambda * self.delay).exp();
        let cut = (&self.cut_force * self.cut_gauge.transpose()).map(|x| Complex::new(x, 0.0));
        c(&self.mass) * (lambda * lambda)
            + c(&self.damping) * lambda
            + c(&self.stiffness)
            + cut * regenerative
    }

    /// `d Delta / d lambda = 2 lambda M + C + tau e g^T exp(-lambda tau)`.
    pub fn characteristic_derivative(&self, lambda: Complex<f64>) -> DMatrix<Complex<f64>> {
        let c = |m: &DMatrix<f64>| m.map(|x| Complex::new(x, 0.0));
        let cut = (&self.cut_force * self.cut_gauge.transpose()).map(|x| Complex::new(x, 0.0));
        c(&self.mass) * (lambda * 2.0)
            + c(&self.damping)
            + cut * ((-lambda * self.delay).exp() * self.delay)
    }

    /// The same system with its axial-torsional couplings scaled by `s` in `[0, 1]`:
    /// the cross blocks of `M`, `C`, `K` and the angular entries of the depth-of-cut gauge
    /// (the `-(V / Omega_0) delta Phi` term). At `s = 0` the characteristic matrix is
    /// block lower-triangular (torsion is still driven by the cutting torque, but nothing
    /// drives the axial motion back), so every root belongs to the axial or to the
    /// torsional block alone: that is what names a mode (see [`super::mode`]).
    pub fn with_coupling(&self, s: f64) -> LinearSystem {
        let mut out = self.clone();
        let n = self.dof();
        for i in 0..n {
            for j in 0..n {
                if self.motions[i] != self.motions[j] {
                    out.mass[(i, j)] *= s;
                    out.damping[(i, j)] *= s;
                    out.stiffness[(i, j)] *= s;
                }
            }
            if self.motions[i] == Motion::Torsional {
                out.cut_gauge[i] *= s;
            }
        }
        out
    }

    /// `M^-1`, or `None` when `M` is singular. (By LU: a system reduced by the bit body's
    /// constraint at the depth-of-cut limit has a mass matrix that is not symmetric.)
    pub fn mass_inverse(&self) -> Option<DMatrix<f64>> {
        self.mass.clone().lu().try_inverse()
    }

    /// The first-order form `X' = A0 X(t) + A1 X(t - tau)`, `X = [x, x']`: returns
    /// `(A0, A1)`, or `None` when `M` is singular.
    pub fn first_order(&self) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
        let m = self.dof();
        let inv = self.mass_inverse()?;
        let cut = &self.cut_force * self.cut_gauge.transpose();
        let mut a0 = DMatrix::zeros(2 * m, 2 * m);
        let mut a1 = DMatrix::zeros(2 * m, 2 * m);
        a0.view_mut((0, m), (m, m)).fill_with_identity();
        a0.view_mut((m, 0), (m, m))
            .copy_from(&(-(&inv * (&self.stiffness + &cut))));
        a0.view_mut((m, m), (m, m))
            .copy_from(&(-(&inv * &self.damping)));
        a1.view_mut((m, 0), (m, m)).copy_from(&(&inv * &cut));
        Some((a0, a1))
    }
}

/// `Delta'(lambda) x = (2 lambda M + C) x + tau exp(-lambda tau) e (g . x)`, without forming
/// `Delta'`.
fn derivative_times(
    system: &LinearSystem,
    lambda: Complex<f64>,
    x: &DVector<Complex<f64>>,
) -> DVector<Complex<f64>> {
    let m = system.dof();
    let delayed = (-lambda * system.delay).exp() * system.delay;
    let gx: Complex<f64> = (0..m).map(|k| x[k] * system.cut_gauge[k]).sum();
    DVector::from_fn(m, |i, _| {
        let mut sum = Complex::new(0.0, 0.0);
        for k in 0..m {
            sum += x[k] * (system.mass[(i, k)] * 2.0 * lambda + system.damping[(i, k)]);
        }
        sum + delayed * gx * system.cut_force[i]
    })
}

/// Newton's method on the nonlinear eigenvalue problem `Delta(lambda) x = 0` (Ruhe's
/// nonlinear inverse iteration, "Algorithms for the nonlinear eigenvalue problem", SIAM J.
/// Numer. Anal. 10, 1973): with `u = Delta(lambda)^-1 Delta'(lambda) x`, `lambda -= (x^H x)
/// / (x^H u)` and `x = u / |u|`. It converges quadratically to a simple root, like Newton
/// on `det Delta = 0` (`lambda -= 1 / tr(Delta^-1 Delta')`), which it replaced: one solve
/// per iteration instead of an inverse and a matrix product, and that solve in `Delta`'s
/// band form ([`super::banded`]).
///
/// `band`: [`Band::of`] `system`, or of a system with the same pattern or a wider one (the
/// callers form it once for a spectrum and every coupling of its continuation).
pub(crate) fn polish(
    system: &LinearSystem,
    band: &Band,
    start: Complex<f64>,
) -> Option<Complex<f64>> {
    let m = system.dof();
    let mut lambda = start;
    let mut last = f64::INFINITY;
    // The start vector: one inverse-iteration step from a fixed, generic right-hand side.
    let generic = DVector::from_fn(m, |i, _| Complex::new(1.0, 0.5 + i as f64 * 0.1));
    let Some(mut x) = band.solve_characteristic(system, lambda, &generic) else {
        return Some(lambda);
    };
    for _ in 0..40 {
        let norm = x.norm();
        if !(norm > 0.0 && norm.is_finite()) {
            return None;
        }
        x /= Complex::new(norm, 0.0);
        // An exactly singular matrix (a zero pivot) means lambda is a root to round-off.
        let Some(u) =
            band.solve_characteristic(system, lambda, &derivative_times(system, lambda, &x))
        else {
            return Some(lambda);
        };
        let den = x.dotc(&u);
        if den.norm() == 0.0 || !den.is_finite() {
            return None;
        }
        let step = Complex::new(1.0, 0.0) / den;
        lambda -= step;
        if !lambda.is_finite() || (lambda - start).norm() > 0.1 * start.norm() + 1.0 {
            return None;
        }
        last = step.norm();
        if last <= 1e-13 * lambda.norm().max(1.0) {
            return Some(lambda);
        }
        x = u;
    }
    // Round-off can keep the last steps from shrinking further: accept a tiny one.
    (last <= 1e-9 * lambda.norm().max(1.0)).then_some(lambda)
}
