//! The rightmost characteristic roots of a [`LinearSystem`]: a Chebyshev pseudospectral
//! discretization of the delay equation's infinitesimal generator (D. Breda, S. Maset and
//! R. Vermiglio, "Pseudospectral differencing methods for characteristic roots of delay
//! differential equations", SIAM J. Sci. Comput. 27, 2005), a dense eigenvalue solve, and
//! Newton's method on `det Delta(lambda) = 0` to polish each root to machine accuracy.
//!
//! The generator acts on functions `phi` on `[-tau, 0]`: `phi'` inside, and the equation
//! `phi'(0) = A0 phi(0) + A1 phi(-tau)` at `0`. Collocating at the `N + 1` Chebyshev
//! points `theta_j = tau/2 (cos(j pi / N) - 1)` gives a matrix (of order `2m + N` here, see
//! [`generator`]) whose
//! rightmost eigenvalues converge spectrally (faster than any power of `1/N`) to the
//! rightmost characteristic roots, once `N` resolves `|lambda| tau`.
//!
//! The depth translation `x = (1, 0, ...)` (drill a little deeper, the rock surface moved
//! along) is a neutral motion of every drilling state: `lambda = 0` is a root whenever `K`
//! is singular. It says nothing about stability and is dropped, one root per null
//! direction of `K`.

use super::mode::{classify, Mode};
use super::system::{polish, LinearSystem};
use crate::numbers::G;
use nalgebra::{Complex, DMatrix};

/// The discretization of the generator.
///
/// A root `lambda` is resolved once `N` exceeds about `|lambda| tau` (the error then falls
/// by about a decade per added interval, `tests/stability.rs`). The roots that matter
/// oscillate at most at the system's highest natural frequency `omega_max` (of
/// `M^-1 (K + 2 e g^T)`: the cutting stiffness is at most doubled by
/// `|1 - exp(-lambda tau)| <= 2`), so `N = max(intervals, per_radian omega_max tau + 8)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discretization {
    /// Least number of Chebyshev intervals `N` on `[-tau, 0]` (`N + 1` nodes). Default 24.
    pub intervals: usize,
    /// Intervals per radian of `omega_max tau` (0: always `intervals`). Default 1.2.
    pub per_radian: f64,
    /// Polish the roots by Newton's method on the characteristic matrix. Default true.
    pub newton: bool,
}

impl Default for Discretization {
    fn default() -> Self {
        Discretization {
            intervals: 24,
            per_radian: 1.2,
            newton: true,
        }
    }
}

impl Discretization {
    /// A fixed number of intervals, unpolished: the raw discretization (convergence studies).
    pub fn fixed(intervals: usize) -> Self {
        Discretization {
            intervals,
            per_radian: 0.0,
            newton: false,
        }
    }

    /// The number of intervals `system` needs: `per_radian omega_max tau + 8`, at least
    /// `intervals` (a float: at a tiny speed the delay, and so the count, is huge or
    /// infinite).
    pub fn required_intervals(&self, system: &LinearSystem) -> f64 {
        if self.per_radian <= 0.0 {
            return self.intervals as f64;
        }
        let n = (self.per_radian * highest_frequency(system) * system.delay).ceil() + 8.0;
        // NaN (a degenerate system) stays NaN: more than any limit.
        if n < self.intervals as f64 {
            self.intervals as f64
        } else {
            n
        }
    }

    /// The number of intervals used for `system`: [`Discretization::required_intervals`],
    /// or an error when that is more than [`MAX_INTERVALS`] (the roots would not be
    /// resolved) or the least number asked for is outside `2..=MAX_INTERVALS`.
    pub fn intervals_for(&self, system: &LinearSystem) -> Result<usize, SpectrumError> {
        if !(2..=MAX_INTERVALS).contains(&self.intervals) {
            return Err(SpectrumError::Intervals(self.intervals));
        }
        let n = self.required_intervals(system);
        if n <= MAX_INTERVALS as f64 {
            Ok(n as usize)
        } else {
            Err(SpectrumError::Unresolved {
                needed: n,
                delay: system.delay,
                omega: highest_frequency(system),
            })
        }
    }
}

/// The most Chebyshev intervals a discretization uses: the generator's order is then
/// about 600 plus twice the coordinates, a dense eigenvalue solve of a second or so.
pub const MAX_INTERVALS: usize = 600;

/// The highest natural frequency `omega_max`, rad/s: the square root of the largest
/// eigenvalue modulus of `M^-1 (K + 2 e g^T)`.
pub fn highest_frequency(system: &LinearSystem) -> f64 {
    let Some(inv) = system.mass_inverse() else {
        return 0.0;
    };
    let a = inv * (&system.stiffness + &system.cut_force * system.cut_gauge.transpose() * 2.0);
    a.complex_eigenvalues()
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max)
        .sqrt()
}

/// One characteristic root with its mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// The root `lambda`, 1/s: real part the growth rate, imaginary part the angular
    /// frequency (rad/s, non-negative: one of each conjugate pair is kept).
    pub value: Complex<f64>,
    /// Whether Newton's method converged on it (else it is the discretized eigenvalue).
    pub polished: bool,
    /// The mode's name, from its kinetic energy.
    pub mode: Mode,
    /// Share of the mode's kinetic energy in axial motion, 0..1.
    pub axial_share: f64,
}

impl Root {
    /// Growth rate `Re lambda`, 1/s.
    pub fn growth_rate(&self) -> f64 {
        self.value.re
    }
    /// Frequency `Im lambda / 2 pi`, Hz.
    pub fn frequency(&self) -> f64 {
        self.value.im / (2.0 * std::f64::consts::PI)
    }
}

/// Why no roots could be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpectrumError {
    /// The mass matrix is not positive definite.
    #[error("the mass matrix of the linear system ({dof} coordinates) is not positive definite")]
    Mass {
        /// Coordinates of the system.
        dof: usize,
    },
    /// The dense eigenvalue iteration did not converge.
    #[error(
        "the eigenvalue solve of the generator (order {order}, N = {intervals}) did not converge"
    )]
    Eigen {
        /// Order of the discretized generator.
        order: usize,
        /// Chebyshev intervals.
        intervals: usize,
    },
    /// Fewer than two Chebyshev intervals, or more than [`MAX_INTERVALS`].
    #[error(
        "stability discretization: N = {0} Chebyshev intervals, from 2 to {MAX_INTERVALS} allowed"
    )]
    Intervals(usize),
    /// The delay is too long for the discretization to resolve the roots up to the
    /// highest natural frequency (a top-drive speed near zero): more than
    /// [`MAX_INTERVALS`] intervals would be needed.
    #[error(
        "the regenerative delay of {} s needs {} Chebyshev intervals to resolve roots up to the highest natural frequency ({} rad/s), more than {MAX_INTERVALS}",
        G(*delay), G(*needed), G(*omega)
    )]
    Unresolved {
        /// Intervals needed.
        needed: f64,
        /// The delay, s.
        delay: f64,
        /// The highest natural frequency, rad/s.
        omega: f64,
    },
    /// The linear system has a non-finite entry, or a root's characteristic matrix has.
    #[error("the linear system is degenerate (a non-finite entry in its matrices or delay)")]
    Degenerate,
}

impl From<SpectrumError> for crate::Error {
    fn from(e: SpectrumError) -> Self {
        match e {
            SpectrumError::Intervals(n) => crate::Error::InvalidParameter {
                name: "intervals".into(),
                value: n as f64,
                reason: format!(
                    "must lie in [2, {MAX_INTERVALS}] (Chebyshev intervals of the stability discretization)"
                ),
            },
            other => crate::Error::InvalidParameter {
                name: "stability discretization".into(),
                value: f64::NAN,
                reason: other.to_string(),
            },
        }
    }
}

/// Chebyshev points `x_j = cos(j pi / N)` and the differentiation matrix on `[-1, 1]`
/// (Trefethen, "Spectral Methods in MATLAB", `cheb`).
pub fn chebyshev(n: usize) -> (Vec<f64>, DMatrix<f64>) {
    let x: Vec<f64> = (0..=n)
        .map(|j| (std::f64::consts::PI * j as f64 / n as f64).cos())
        .collect();
    let c = |i: usize| {
        let w = if i == 0 || i == n { 2.0 } else { 1.0 };
        if i & 1 == 0 {
            w
        } else {
            -w
        }
    };
    let mut d = DMatrix::zeros(n + 1, n + 1);
    for i in 0..=n {
        for j in 0..=n {
            if i != j {
                d[(i, j)] = c(i) / c(j) / (x[i] - x[j]);
            }
        }
        // Negative-sum diagonal: exact derivative of constants, better conditioned.
        let row: f64 = (0..=n).filter(|&j| j != i).map(|j| d[(i, j)]).sum();
        d[(i, i)] = -row;
    }
    (x, d)
}

/// The discretized infinitesimal generator, order `2m + N`.
///
/// The delay enters through one scalar only, the depth of cut's gauge `w = g . x`, so
/// only `w`'s history needs discretizing: the state is `X = [x, x']` now and `w` at the
/// nodes `theta_1 .. theta_N` (`w(theta_0 = 0) = g . x`). The generator is then
/// `X' = A0 X + b w(-tau)` (`b = [0, M^-1 e]`) and `w' = D w` at the nodes inside, the
/// same Chebyshev collocation as the full generator (whose other history components
/// never feed back) at a fraction of its order.
pub fn generator(system: &LinearSystem, intervals: usize) -> Result<DMatrix<f64>, SpectrumError> {
    if !(2..=MAX_INTERVALS).contains(&intervals) {
        return Err(SpectrumError::Intervals(intervals));
    }
    let (a0, _) = system
        .first_order()
        .ok_or(SpectrumError::Mass { dof: system.dof() })?;
    let m = system.dof();
    let s = 2 * m;
    let n = intervals;
    let inv = system
        .mass_inverse()
        .ok_or(SpectrumError::Mass { dof: m })?;
    let b = inv * &system.cut_force;
    let (_, d) = chebyshev(n);
    let scale = 2.0 / system.delay;
    let mut g = DMatrix::zeros(s + n, s + n);
    g.view_mut((0, 0), (s, s)).copy_from(&a0);
    for k in 0..m {
        g[(m + k, s + n - 1)] = b[k];
    }
    for i in 1..=n {
        let row = s + i - 1;
        for k in 0..m {
            g[(row, k)] = scale * d[(i, 0)] * system.cut_gauge[k];
        }
        for j in 1..=n {
            g[(row, s + j - 1)] = scale * d[(i, j)];
        }
    }
    Ok(g)
}

/// Up to `count` rightmost characteristic roots (one per conjugate pair, distinct),
/// rightmost first, without the neutral `lambda = 0` of the depth translation.
pub fn rightmost_roots(
    system: &LinearSystem,
    discretization: Discretization,
    count: usize,
) -> Result<Vec<Root>, SpectrumError> {
    if !system.is_finite() {
        return Err(SpectrumError::Degenerate);
    }
    let intervals = discretization.intervals_for(system)?;
    let g = generator(system, intervals)?;
    if !g.iter().all(|x| x.is_finite()) {
        return Err(SpectrumError::Degenerate);
    }
    let order = g.nrows();
    let schur = nalgebra::linalg::Schur::try_new(g, 1e-14, 100 * order)
        .ok_or(SpectrumError::Eigen { order, intervals })?;
    let mut eig: Vec<Complex<f64>> = schur
        .complex_eigenvalues()
        .iter()
        .copied()
        .filter(|l| l.is_finite())
        .collect();
    // Drop the neutral roots: as many eigenvalues nearest 0 as K has null directions.
    let sv = system.stiffness.singular_values();
    let big = sv.max().max(1.0);
    let null = sv.iter().filter(|&&x| x <= 1e-12 * big).count();
    for _ in 0..null {
        if let Some((i, _)) = eig
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
        {
            eig.swap_remove(i);
        }
    }
    eig.retain(|l| l.im >= -1e-9 * l.norm().max(1.0));
    eig.sort_by(|a, b| b.re.total_cmp(&a.re));
    let mut roots: Vec<Root> = Vec::new();
    let band = super::banded::Band::of(system);
    for l in eig {
        if roots.len() >= count {
            break;
        }
        let polished = if discretization.newton {
            polish(system, &band, l)
        } else {
            None
        };
        let mut value = polished.unwrap_or(l);
        if value.im.abs() <= 1e-9 * value.norm().max(1e-300) {
            value.im = 0.0;
        }
        value.im = value.im.abs();
        let close = |r: &Root| (r.value - value).norm() <= 1e-7 * value.norm().max(1.0);
        if roots.iter().any(close) {
            continue;
        }
        let (mode, axial_share) =
            classify(system, &band, value).ok_or(SpectrumError::Degenerate)?;
        roots.push(Root {
            value,
            polished: polished.is_some(),
            mode,
            axial_share,
        });
    }
    roots.sort_by(|a, b| b.value.re.total_cmp(&a.value.re));
    Ok(roots)
}
