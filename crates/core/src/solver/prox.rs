//! The projected Gauss-Seidel solve of the set-valued force laws on velocity level
//! (`docs/model.md` 7). Knows nothing of drilling: rows are impulses `Lambda_i` with relative
//! velocities `gamma = b + G Lambda` and a convex set each, and the law is
//! `Lambda_i = prox_C(Lambda_i - r_i gamma_i)`, i.e. `-gamma in N_C(Lambda)`. Once the sweeps
//! have found which rows stick, the exact solve of that active set finishes it (`polish`).

use super::larger;
use super::sets::{project_disc, project_interval, RowSet};
use nalgebra::SMatrix;

/// Prox residual, relative to the largest impulse, below which a polished solution is
/// accepted: far below what the change-based Gauss-Seidel stop guarantees on coupled rows.
pub(super) const POLISH_TOLERANCE: f64 = 1e-11;

/// The sweep from which the polish tries every reading of the discs on their rim, not only
/// the one the iterate points to (the checks before it are at sweeps 2, 4 and 8).
const EVERY_READING_FROM: u32 = 16;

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
    pub(crate) g: SMatrix<f64, N, N>,
    /// `r_i = 1 / G_ii` for scalar rows.
    pub(super) r: [f64; N],
    /// `1 / lambda_max` of the 2x2 block starting at row `i`, for discs.
    pub(super) r_disc: [f64; N],
    /// The polish's proximal term: `PROXIMAL_WEIGHT` of `G`'s largest diagonal.
    pub(super) proximal: f64,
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
        let scale = (0..N).fold(0.0f64, |m, i| m.max(g[(i, i)]));
        ProxSolver {
            g,
            r,
            r_disc,
            proximal: super::polish::PROXIMAL_WEIGHT * scale,
        }
    }

    /// Puts every impulse that lies within `tol` (of the largest) of a bound exactly on it
    /// (and every disc impulse outside its disc on the rim),
    /// the bounds of coupled rows taken at the final normal impulse. A caller that reads
    /// "strictly inside" as "sticking" then never mistakes a slipping row, left a rounding
    /// error inside its moving bound, for a stuck one.
    pub(super) fn snap_to_bounds(&self, sets: &[RowSet; N], lambda: &mut [f64; N], tol: f64) {
        let size = super::largest(lambda);
        let near = tol * size;
        for i in 0..N {
            if let RowSet::Disc { radius } = sets[i] {
                // Onto the rim from outside whatever the distance: an accepted polish may
                // leave a disc held as stuck a residual's width beyond it.
                let norm = lambda[i].hypot(lambda[i + 1]);
                if norm > radius || (norm > 0.0 && (norm - radius).abs() <= near) {
                    lambda[i] *= radius / norm;
                    lambda[i + 1] *= radius / norm;
                }
            } else if let Some((lo, hi)) = sets[i].bounds(lambda) {
                if (lambda[i] - hi).abs() <= near {
                    lambda[i] = hi;
                } else if (lambda[i] - lo).abs() <= near {
                    lambda[i] = lo;
                }
            }
        }
    }

    /// The solution `lambda`'s rest test, accepted at `tol`: row `i` moving at the relative
    /// velocity `rate` is at rest as far as the solve can tell when `rate` is below `tol`
    /// (at least the polish's) of the largest impulse over the row's prox rate `1 / G_ii`.
    /// A row on a bound that moves slower is on the law's equality branch as much as on its
    /// bound (either solution meets the tolerance), and a caller that classifies rows
    /// should read it as at rest.
    pub fn rest_test(&self, lambda: &[f64; N], tol: f64) -> impl Fn(usize, f64) -> bool + '_ {
        let size = super::largest(lambda);
        let near = tol.max(POLISH_TOLERANCE) * size;
        move |i, rate| rate.abs() <= near * self.g[(i, i)]
    }

    /// `gamma_i = b_i + (G lambda)_i`.
    #[inline]
    pub(super) fn gamma(&self, b: &[f64; N], lambda: &[f64; N], i: usize) -> f64 {
        let mut y = b[i];
        for (j, l) in lambda.iter().enumerate() {
            y += self.g[(i, j)] * l;
        }
        y
    }

    /// Every row's [`Self::gamma`], each summed in the same order (the same bits), but by
    /// columns of `G`: one pass for all rows, where a row at a time reads `G` across. For
    /// the residual and the polish, which need every row's velocity at one `lambda`.
    #[inline]
    pub(super) fn gammas(&self, b: &[f64; N], lambda: &[f64; N]) -> [f64; N] {
        let mut y = *b;
        for (j, l) in lambda.iter().enumerate() {
            for (yi, gij) in y.iter_mut().zip(self.g.column(j).iter()) {
                *yi += gij * l;
            }
        }
        y
    }

    /// The prox image of row `i` (rows `i` and `i + 1` for a disc, else the second value
    /// is unused); `None` for rows without a law of their own.
    #[inline]
    pub(super) fn prox_row(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        lambda: &[f64; N],
        i: usize,
    ) -> Option<(f64, f64)> {
        match sets[i] {
            RowSet::Inactive | RowSet::DiscSecond => None,
            RowSet::Disc { .. } => {
                let (gx, gy) = (self.gamma(b, lambda, i), self.gamma(b, lambda, i + 1));
                Some(self.prox_at(sets, lambda, i, gx, gy))
            }
            _ => Some(self.prox_at(sets, lambda, i, self.gamma(b, lambda, i), 0.0)),
        }
    }

    /// The prox image of the live row `i` (a disc's first row or a scalar row) at its
    /// relative velocity `gx` (and the next row's `gy`, for a disc). Always inlined: called
    /// per row of every residual, where the call was a fifth of the row's cost (measured).
    #[inline(always)]
    fn prox_at(
        &self,
        sets: &[RowSet; N],
        lambda: &[f64; N],
        i: usize,
        gx: f64,
        gy: f64,
    ) -> (f64, f64) {
        match sets[i] {
            RowSet::Disc { radius } => {
                let r = self.r_disc[i];
                project_disc(lambda[i] - r * gx, lambda[i + 1] - r * gy, radius)
            }
            set => {
                let (lo, hi) = set.bounds(lambda).expect("a scalar row");
                (project_interval(lambda[i] - self.r[i] * gx, lo, hi), 0.0)
            }
        }
    }

    /// Largest prox residual `|lambda - prox_C(lambda - r gamma)|` over all rows: zero
    /// exactly when `lambda` satisfies every law.
    pub(super) fn residual(&self, b: &[f64; N], sets: &[RowSet; N], lambda: &[f64; N]) -> f64 {
        self.residual_at(sets, lambda, &self.gammas(b, lambda))
    }

    /// [`Self::residual`] with the rows' velocities `gamma` at `lambda` given.
    pub(super) fn residual_at(
        &self,
        sets: &[RowSet; N],
        lambda: &[f64; N],
        gamma: &[f64; N],
    ) -> f64 {
        let mut worst: f64 = 0.0;
        for i in 0..N {
            let res = match sets[i] {
                RowSet::Inactive => lambda[i].abs(),
                RowSet::DiscSecond => 0.0,
                RowSet::Disc { .. } => {
                    let (x, y) = self.prox_at(sets, lambda, i, gamma[i], gamma[i + 1]);
                    (lambda[i] - x).abs().max((lambda[i + 1] - y).abs())
                }
                _ => (lambda[i] - self.prox_at(sets, lambda, i, gamma[i], 0.0).0).abs(),
            };
            worst = larger(worst, res);
        }
        worst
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
        let mut sweeps = 0;
        while sweeps < max_sweeps {
            sweeps += 1;
            let mut change: f64 = 0.0;
            let mut size: f64 = 0.0;
            let mut i = 0;
            while i < N {
                if let Some((x, y)) = self.prox_row(b, sets, lambda, i) {
                    change = larger(change, (x - lambda[i]).abs());
                    lambda[i] = x;
                    if matches!(sets[i], RowSet::Disc { .. }) {
                        change = larger(change, (y - lambda[i + 1]).abs());
                        lambda[i + 1] = y;
                        i += 1;
                    }
                }
                i += 1;
            }
            for l in lambda.iter() {
                size = larger(size, l.abs());
            }
            // Strongly coupled rows (a stuck bit on a tool resting on its stop) make
            // Gauss-Seidel crawl; once it has found which rows stick, solve those exactly.
            // Dependent rows (a stuck bit's three rows on its two velocities, beside a stuck
            // stabilizer) leave a continuum of solutions, along which the iterates may drift
            // long after every law holds: the laws' residual ends that too.
            // The last sweep is checked too: drift along such a continuum can outlast the
            // last power of two with every law already met.
            let polish_tol = tol.max(POLISH_TOLERANCE);
            let check = (sweeps.is_power_of_two() && sweeps >= 2) || sweeps == max_sweeps;
            let every_reading = sweeps >= EVERY_READING_FROM || sweeps == max_sweeps;
            let done = change <= tol * size
                || size == 0.0
                || (check
                    && (self.polish(b, sets, lambda, polish_tol, every_reading)
                        || self.residual(b, sets, lambda) <= polish_tol * size));
            if done {
                self.snap_to_bounds(sets, lambda, tol.max(POLISH_TOLERANCE));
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SMatrix;

    /// Brute force: the solution of a 2-row problem among all active-set guesses.
    #[test]
    fn agrees_with_enumeration_of_active_sets_on_coupled_rows() {
        // Strongly coupled SPD pair: plain Gauss-Seidel converges at rate 0.98.
        let g = SMatrix::<f64, 2, 2>::new(1.0, 0.99, 0.99, 1.0);
        let solver = ProxSolver::new(g);
        let sets = [
            RowSet::Interval { lo: 0.0, hi: 1.0 },
            RowSet::Interval { lo: -0.5, hi: 0.5 },
        ];
        for b in [[-0.3, 0.2], [-3.0, 1.0], [0.4, -0.1], [-0.2, -0.3]] {
            let mut lambda = [0.0; 2];
            let rep = solver.solve(&b, &sets, &mut lambda, 1e-13, 200);
            assert!(rep.converged, "{b:?}");
            assert!(
                solver.residual(&b, &sets, &lambda) < 1e-10,
                "{b:?} -> {lambda:?}"
            );
            // Independent check: gamma = b + G lambda satisfies complementarity per row.
            for i in 0..2 {
                let gamma = b[i] + g[(i, 0)] * lambda[0] + g[(i, 1)] * lambda[1];
                let (lo, hi) = match sets[i] {
                    RowSet::Interval { lo, hi } => (lo, hi),
                    _ => unreachable!(),
                };
                if lambda[i] > lo + 1e-12 && lambda[i] < hi - 1e-12 {
                    assert!(gamma.abs() < 1e-10, "interior row {i} moves: {gamma}");
                } else if (lambda[i] - lo).abs() <= 1e-12 {
                    assert!(gamma >= -1e-10);
                } else {
                    assert!(gamma <= 1e-10);
                }
            }
        }
    }

    #[test]
    fn a_disc_opposes_the_slip_and_holds_inside_when_stuck() {
        let g = SMatrix::<f64, 2, 2>::new(2.0, 0.3, 0.3, 1.0);
        let solver = ProxSolver::new(g);
        let sets = [RowSet::Disc { radius: 1.0 }, RowSet::DiscSecond];
        // Small free slip: friction stops it, impulse inside the disc.
        let mut l = [0.0; 2];
        assert!(
            solver
                .solve(&[0.1, -0.2], &sets, &mut l, 1e-14, 500)
                .converged
        );
        assert!(l[0].hypot(l[1]) < 1.0);
        let gamma = [
            0.1 + 2.0 * l[0] + 0.3 * l[1],
            -0.2 + 0.3 * l[0] + 1.0 * l[1],
        ];
        assert!(gamma[0].abs() < 1e-10 && gamma[1].abs() < 1e-10);
        // Large slip: on the boundary, opposite to the remaining slip velocity.
        let mut l = [0.0; 2];
        assert!(
            solver
                .solve(&[5.0, 3.0], &sets, &mut l, 1e-14, 5000)
                .converged
        );
        assert!((l[0].hypot(l[1]) - 1.0).abs() < 1e-12);
        let gamma = [5.0 + 2.0 * l[0] + 0.3 * l[1], 3.0 + 0.3 * l[0] + 1.0 * l[1]];
        let cross = l[0] * gamma[1] - l[1] * gamma[0];
        let dot = l[0] * gamma[0] + l[1] * gamma[1];
        assert!(
            cross.abs() < 1e-9 && dot < 0.0,
            "impulse {l:?} vs slip {gamma:?}"
        );
    }
}
