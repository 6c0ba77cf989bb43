//! Proximal-point projections and the projected Gauss-Seidel solve of the set-valued
//! force laws on velocity level (`docs/model.md` 7). Knows nothing of drilling: rows are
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

impl RowSet {
    /// The current bounds of a scalar row (a coupled row's move with its normal impulse);
    /// `None` for discs and inactive rows.
    #[inline]
    pub fn bounds(&self, lambda: &[f64]) -> Option<(f64, f64)> {
        match *self {
            RowSet::Interval { lo, hi } => Some((lo, hi)),
            RowSet::Coupled {
                normal,
                beta,
                lo_offset,
                hi_offset,
            } => {
                let bound = beta * lambda[normal];
                Some((lo_offset - bound, hi_offset + bound))
            }
            _ => None,
        }
    }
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

/// Prox residual, relative to the largest impulse, below which a polished solution is
/// accepted: far below what the change-based Gauss-Seidel stop guarantees on coupled rows.
const POLISH_TOLERANCE: f64 = 1e-11;

/// Proximal term of the polishing solve, relative to the largest diagonal of `G`: enough
/// to make redundant sticking rows solvable, far below the residual it must meet.
const PROXIMAL_WEIGHT: f64 = 1e-12;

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

    /// Puts every impulse that lies within `tol` (of the largest) of a bound exactly on it,
    /// the bounds of coupled rows taken at the final normal impulse. A caller that reads
    /// "strictly inside" as "sticking" then never mistakes a slipping row, left a rounding
    /// error inside its moving bound, for a stuck one.
    fn snap_to_bounds(&self, sets: &[RowSet; N], lambda: &mut [f64; N], tol: f64) {
        let size = lambda.iter().fold(0.0f64, |m, l| m.max(l.abs()));
        let near = tol * size;
        for i in 0..N {
            if let RowSet::Disc { radius } = sets[i] {
                let norm = lambda[i].hypot(lambda[i + 1]);
                if norm > 0.0 && (norm - radius).abs() <= near {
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

    /// `gamma_i = b_i + (G lambda)_i`.
    #[inline]
    fn gamma(&self, b: &[f64; N], lambda: &[f64; N], i: usize) -> f64 {
        let mut y = b[i];
        for (j, l) in lambda.iter().enumerate() {
            y += self.g[(i, j)] * l;
        }
        y
    }

    /// The prox image of row `i` (rows `i` and `i + 1` for a disc, else the second value
    /// is unused); `None` for rows without a law of their own.
    #[inline]
    fn prox_row(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        lambda: &[f64; N],
        i: usize,
    ) -> Option<(f64, f64)> {
        match sets[i] {
            RowSet::Inactive | RowSet::DiscSecond => None,
            RowSet::Disc { radius } => {
                let r = self.r_disc[i];
                let x = lambda[i] - r * self.gamma(b, lambda, i);
                let y = lambda[i + 1] - r * self.gamma(b, lambda, i + 1);
                Some(project_disc(x, y, radius))
            }
            set => {
                let (lo, hi) = set.bounds(lambda).expect("a scalar row");
                let x = lambda[i] - self.r[i] * self.gamma(b, lambda, i);
                Some((project_interval(x, lo, hi), 0.0))
            }
        }
    }

    /// Largest prox residual `|lambda - prox_C(lambda - r gamma)|` over all rows: zero
    /// exactly when `lambda` satisfies every law.
    fn residual(&self, b: &[f64; N], sets: &[RowSet; N], lambda: &[f64; N]) -> f64 {
        let mut worst: f64 = 0.0;
        for i in 0..N {
            let res = match (sets[i], self.prox_row(b, sets, lambda, i)) {
                (RowSet::Inactive, _) => lambda[i].abs(),
                (RowSet::Disc { .. }, Some((x, y))) => {
                    (lambda[i] - x).abs().max((lambda[i + 1] - y).abs())
                }
                (_, Some((x, _))) => (lambda[i] - x).abs(),
                (_, None) => 0.0,
            };
            worst = worst.max(res);
        }
        worst
    }

    /// Takes the rows strictly inside their sets as equalities `gamma_i = 0` and the rows on
    /// a bound as that bound (a coupled row's bound moves with its normal impulse, so it is
    /// the linear equation `Lambda_i = offset +- beta Lambda_n`), solves that linear system
    /// exactly, and keeps the result if it satisfies every law to `tol` of the largest
    /// impulse. A sliding disc is held on its rim, re-aimed against the slip the solve gives,
    /// a few times over.
    fn polish(&self, b: &[f64; N], sets: &[RowSet; N], lambda: &mut [f64; N], tol: f64) -> bool {
        // At a stick-slip transition a disc may sit on its rim with next to no slip while
        // the law wants it stuck: try that reading too.
        if let Some((candidate, _)) = self.solve_active_set(b, sets, lambda, true) {
            let size = candidate.iter().fold(0.0f64, |m, l| m.max(l.abs()));
            if self.residual(b, sets, &candidate) <= tol * size {
                *lambda = candidate;
                return true;
            }
        }
        let mut guess = *lambda;
        for _ in 0..8 {
            let (candidate, sliding) = match self.solve_active_set(b, sets, &guess, false) {
                Some(x) => x,
                None => return false,
            };
            let size = candidate.iter().fold(0.0f64, |m, l| m.max(l.abs()));
            if self.residual(b, sets, &candidate) <= tol * size {
                *lambda = candidate;
                return true;
            }
            if !sliding {
                return false;
            }
            guess = candidate;
            for i in 0..N {
                if let RowSet::Disc { radius } = sets[i] {
                    let (gx, gy) = (
                        self.gamma(b, &candidate, i),
                        self.gamma(b, &candidate, i + 1),
                    );
                    let speed = gx.hypot(gy);
                    if candidate[i].hypot(candidate[i + 1]) >= radius && speed > 0.0 {
                        guess[i] = -radius * gx / speed;
                        guess[i + 1] = -radius * gy / speed;
                    }
                }
            }
        }
        false
    }

    /// The linear solve of [`Self::polish`] for the active set of `guess` (discs on their
    /// rim taken as stuck if `rim_sticks`); also says whether some disc slides (is held on
    /// its rim). Solved for the correction from `guess`, with a tiny proximal term on the
    /// equality rows: sticking rows can outnumber the degrees of freedom (a stuck bit and
    /// two stuck stabilizers), and then the correction nearest the Gauss-Seidel iterate is
    /// the one wanted.
    fn solve_active_set(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        guess: &[f64; N],
        rim_sticks: bool,
    ) -> Option<([f64; N], bool)> {
        let lambda = guess;
        let scale = (0..N).fold(0.0f64, |m, i| m.max(self.g[(i, i)]));
        let proximal = PROXIMAL_WEIGHT * scale;
        // Row equations a dx = rhs for the correction dx, built on the stack.
        let mut a = [[0.0; N]; N];
        let mut rhs = [0.0; N];
        let mut sliding = false;
        let equality = |a: &mut [[f64; N]; N], rhs: &mut [f64; N], i: usize| {
            rhs[i] = -self.gamma(b, lambda, i);
            for j in 0..N {
                a[i][j] = self.g[(i, j)];
            }
            a[i][i] += proximal;
        };
        let mut i = 0;
        while i < N {
            match sets[i] {
                RowSet::Inactive | RowSet::DiscSecond => {
                    a[i][i] = 1.0;
                    rhs[i] = -lambda[i];
                }
                set @ (RowSet::Interval { .. } | RowSet::Coupled { .. }) => {
                    let (lo, hi) = set.bounds(lambda).expect("a scalar row");
                    if lambda[i] > lo && lambda[i] < hi {
                        equality(&mut a, &mut rhs, i);
                    } else {
                        // Held on the bound it is on; a coupled row's bound moves with its
                        // normal impulse: Lambda_i -+ beta Lambda_n = offset.
                        let at_hi = lambda[i] >= hi;
                        a[i][i] = 1.0;
                        rhs[i] = if at_hi { hi } else { lo } - lambda[i];
                        if let RowSet::Coupled { normal, beta, .. } = set {
                            a[i][normal] += if at_hi { -beta } else { beta };
                        }
                    }
                }
                RowSet::Disc { radius } => {
                    if rim_sticks || lambda[i].hypot(lambda[i + 1]) < radius {
                        equality(&mut a, &mut rhs, i);
                        equality(&mut a, &mut rhs, i + 1);
                    } else {
                        sliding = true;
                        a[i][i] = 1.0;
                        a[i + 1][i + 1] = 1.0;
                    }
                    i += 1;
                }
            }
            i += 1;
        }
        if !solve_dense(&mut a, &mut rhs) {
            return None;
        }
        let mut x = *lambda;
        for (xi, d) in x.iter_mut().zip(rhs) {
            *xi += d;
        }
        x.iter().all(|v| v.is_finite()).then_some((x, sliding))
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
                    change = change.max((x - lambda[i]).abs());
                    lambda[i] = x;
                    if matches!(sets[i], RowSet::Disc { .. }) {
                        change = change.max((y - lambda[i + 1]).abs());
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
            // Strongly coupled rows (a stuck bit on a tool resting on its stop) make
            // Gauss-Seidel crawl; once it has found which rows stick, solve those exactly.
            let done = change <= tol * size
                || size == 0.0
                || (sweeps.is_power_of_two()
                    && sweeps >= 2
                    && self.polish(b, sets, lambda, tol.max(POLISH_TOLERANCE)));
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

/// Solves `a x = rhs` in place (`rhs` becomes `x`) by Gaussian elimination with partial
/// pivoting; false if `a` is singular. On the stack: nothing allocated.
fn solve_dense<const N: usize>(a: &mut [[f64; N]; N], rhs: &mut [f64; N]) -> bool {
    for col in 0..N {
        let pivot = (col..N)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .expect("a column has rows");
        if a[pivot][col] == 0.0 || !a[pivot][col].is_finite() {
            return false;
        }
        a.swap(col, pivot);
        rhs.swap(col, pivot);
        for row in col + 1..N {
            let f = a[row][col] / a[col][col];
            if f != 0.0 {
                for k in col..N {
                    a[row][k] -= f * a[col][k];
                }
                rhs[row] -= f * rhs[col];
            }
        }
    }
    for col in (0..N).rev() {
        let mut x = rhs[col];
        for k in col + 1..N {
            x -= a[col][k] * rhs[k];
        }
        rhs[col] = x / a[col][col];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SMatrix;

    #[test]
    fn projections() {
        assert_eq!(project_interval(5.0, 0.0, 1.0), 1.0);
        assert_eq!(project_interval(-5.0, 0.0, f64::INFINITY), 0.0);
        assert_eq!(project_interval(0.5, 0.0, 1.0), 0.5);
        assert_eq!(project_disc(3.0, 4.0, 10.0), (3.0, 4.0));
        let (x, y) = project_disc(3.0, 4.0, 1.0);
        assert!((x - 0.6).abs() < 1e-15 && (y - 0.8).abs() < 1e-15);
    }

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
