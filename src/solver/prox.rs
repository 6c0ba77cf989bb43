//! Proximal-point projections and the projected Gauss-Seidel solve of the set-valued
//! force laws on velocity level (`MODEL.md` 7). Knows nothing of drilling: rows are
//! impulses `Lambda_i` with relative velocities `gamma = b + G Lambda` and a convex set
//! each, and the law is `Lambda_i = prox_C(Lambda_i - r_i gamma_i)`, i.e. `-gamma in N_C(Lambda)`.

use nalgebra::SMatrix;

/// The admissible set of one row (or of a pair of rows, for a disc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RowSet {
    /// The row carries no impulse (`Lambda = 0`).
    Inactive,
    /// `lo <= Lambda <= hi` (`hi` may be infinite: a unilateral contact).
    Interval {
        /// Lower bound.
        lo: f64,
        /// Upper bound.
        hi: f64,
    },
    /// Friction-like interval whose bounds grow with another row's impulse `Lambda_n`:
    /// `lo_offset - beta Lambda_n <= Lambda <= hi_offset + beta Lambda_n`.
    Coupled {
        /// Row of the normal impulse.
        normal: usize,
        /// Friction coefficient (bound per unit normal impulse).
        beta: f64,
        /// Constant part of the lower bound.
        lo_offset: f64,
        /// Constant part of the upper bound.
        hi_offset: f64,
    },
    /// First row of an isotropic disc `|(Lambda_i, Lambda_i+1)| <= radius`; the next row
    /// must be [`RowSet::DiscSecond`].
    Disc {
        /// Radius of the disc.
        radius: f64,
    },
    /// Second row of a disc.
    DiscSecond,
}

/// Projection onto `[lo, hi]`.
#[inline]
pub fn project_interval(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

/// Projection onto the disc of radius `radius` around the origin.
#[inline]
pub fn project_disc(x: f64, y: f64, radius: f64) -> (f64, f64) {
    let n = x.hypot(y);
    if n <= radius {
        (x, y)
    } else if n > 0.0 {
        let s = radius / n;
        (x * s, y * s)
    } else {
        (0.0, 0.0)
    }
}

/// Outcome of one solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SolveReport {
    /// Gauss-Seidel sweeps taken.
    pub sweeps: u32,
    /// Whether the tolerance was met.
    pub converged: bool,
}

/// The projected Gauss-Seidel solver for a constant Delassus matrix `G = W^T M^-1 W`.
#[derive(Debug, Clone)]
pub struct ProxSolver<const N: usize> {
    g: SMatrix<f64, N, N>,
    /// `r_i = 1 / G_ii` for scalar rows.
    r: [f64; N],
    /// `1 / lambda_max` of the 2x2 block starting at row `i`, for discs.
    r_disc: [f64; N],
}

impl<const N: usize> ProxSolver<N> {
    /// Prepares the solver for the Delassus matrix `g`.
    pub fn new(g: SMatrix<f64, N, N>) -> Self {
        let mut r = [0.0; N];
        let mut r_disc = [0.0; N];
        for i in 0..N {
            r[i] = if g[(i, i)] > 0.0 {
                1.0 / g[(i, i)]
            } else {
                0.0
            };
            if i + 1 < N {
                // A prox step on a disc needs one rate for both rows: 1 / lambda_max of the block.
                let (a, b, c) = (g[(i, i)], g[(i, i + 1)], g[(i + 1, i + 1)]);
                let lmax = 0.5 * (a + c) + (0.25 * (a - c) * (a - c) + b * b).sqrt();
                r_disc[i] = if lmax > 0.0 { 1.0 / lmax } else { 0.0 };
            }
        }
        ProxSolver { g, r, r_disc }
    }

    /// The Delassus matrix.
    pub fn delassus(&self) -> &SMatrix<f64, N, N> {
        &self.g
    }

    /// Solves for `lambda` (warm-started from its content) with `gamma = b + G lambda`.
    /// Stops when no impulse changes by more than `tol` times the largest one.
    pub fn solve(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        lambda: &mut [f64; N],
        tol: f64,
        max_sweeps: u32,
    ) -> SolveReport {
        for (l, s) in lambda.iter_mut().zip(sets) {
            if matches!(s, RowSet::Inactive) {
                *l = 0.0;
            }
        }
        let gamma = |lambda: &[f64; N], i: usize| -> f64 {
            let mut y = b[i];
            for (j, l) in lambda.iter().enumerate() {
                y += self.g[(i, j)] * l;
            }
            y
        };
        let mut sweeps = 0;
        while sweeps < max_sweeps {
            sweeps += 1;
            let mut change: f64 = 0.0;
            let mut size: f64 = 0.0;
            let mut i = 0;
            while i < N {
                match sets[i] {
                    RowSet::Inactive | RowSet::DiscSecond => {}
                    RowSet::Interval { lo, hi } => {
                        let new =
                            project_interval(lambda[i] - self.r[i] * gamma(lambda, i), lo, hi);
                        change = change.max((new - lambda[i]).abs());
                        lambda[i] = new;
                    }
                    RowSet::Coupled {
                        normal,
                        beta,
                        lo_offset,
                        hi_offset,
                    } => {
                        let bound = beta * lambda[normal];
                        let new = project_interval(
                            lambda[i] - self.r[i] * gamma(lambda, i),
                            lo_offset - bound,
                            hi_offset + bound,
                        );
                        change = change.max((new - lambda[i]).abs());
                        lambda[i] = new;
                    }
                    RowSet::Disc { radius } => {
                        let r = self.r_disc[i];
                        let x = lambda[i] - r * gamma(lambda, i);
                        let y = lambda[i + 1] - r * gamma(lambda, i + 1);
                        let (x, y) = project_disc(x, y, radius);
                        change = change
                            .max((x - lambda[i]).abs())
                            .max((y - lambda[i + 1]).abs());
                        lambda[i] = x;
                        lambda[i + 1] = y;
                        i += 1;
                    }
                }
                size = size.max(lambda[i].abs());
                i += 1;
            }
            for l in lambda.iter() {
                size = size.max(l.abs());
            }
            if change <= tol * size || size == 0.0 {
                return SolveReport {
                    sweeps,
                    converged: true,
                };
            }
        }
        SolveReport {
            sweeps,
            converged: false,
        }
    }
}
