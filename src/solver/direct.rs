//! The direct solve of a small problem: each live row on its lower bound, on its upper
//! bound or free (strictly inside, `gamma_i = 0`), one active set at a time, its linear
//! system solved exactly and kept only if it satisfies every law (complementarity). The
//! first active set tried is the one the previous relative velocities point to; the rest
//! follow in a fixed order. For a handful of rows this replaces the Gauss-Seidel sweeps
//! and the polish with one small solve; with discs or more rows it does not apply.

use super::prox::{ProxSolver, SolveReport, POLISH_TOLERANCE};
use super::sets::RowSet;

/// Live rows a direct solve takes at most (3^4 active sets).
pub const DIRECT_MAX_ROWS: usize = 4;

/// Where a row's impulse is held in an active set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// On its lower bound.
    Lo,
    /// On its upper bound.
    Hi,
    /// Strictly inside: its relative velocity is zero.
    Free,
}

impl Side {
    fn from_digit(d: usize) -> Side {
        match d {
            0 => Side::Free,
            1 => Side::Hi,
            _ => Side::Lo,
        }
    }
    fn digit(self) -> usize {
        match self {
            Side::Free => 0,
            Side::Hi => 1,
            Side::Lo => 2,
        }
    }
}

/// The live rows of a problem.
struct Live {
    rows: [usize; DIRECT_MAX_ROWS],
    count: usize,
}

impl<const N: usize> ProxSolver<N> {
    /// Solves `gamma = b + G lambda` with every row's law exactly, for problems of at most
    /// [`DIRECT_MAX_ROWS`] live interval or coupled rows (a coupled row's normal row an
    /// interval). `previous_rates` are the rows' relative velocities at the end of the
    /// last step: a negative one points to the upper bound, a positive one to the lower, an
    /// exact zero (a sticking row) to a free row. Tolerances as [`ProxSolver::solve`]'s
    /// polish: the law holds to `max(tol, 1e-11)` of the largest impulse, and impulses
    /// that close to a bound are put on it.
    ///
    /// `None` (lambda untouched) when the problem has a disc, too many rows, or no active
    /// set satisfies the laws: then use [`ProxSolver::solve`].
    pub fn solve_direct(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        lambda: &mut [f64; N],
        tol: f64,
        previous_rates: &[f64; N],
    ) -> Option<SolveReport> {
        let tol = tol.max(POLISH_TOLERANCE);
        let live = live_rows(sets)?;
        let k = live.count;
        let mut guess = 0;
        let mut weight = 1;
        for &i in &live.rows[..k] {
            let rate = previous_rates[i];
            let side = if rate < 0.0 {
                Side::Hi
            } else if rate > 0.0 {
                Side::Lo
            } else {
                Side::Free
            };
            guess += side.digit() * weight;
            weight *= 3;
        }
        let total = weight;
        for attempt in 0..total {
            // The guess first, then every other active set in order.
            let code = match attempt {
                0 => guess,
                a if a - 1 < guess => a - 1,
                a => a,
            };
            let mut sides = [Side::Free; DIRECT_MAX_ROWS];
            let mut c = code;
            for side in sides.iter_mut().take(k) {
                *side = Side::from_digit(c % 3);
                c /= 3;
            }
            if let Some(candidate) = self.active_set_candidate(b, sets, &live, &sides) {
                if self.satisfies_laws(b, sets, &live, &sides, &candidate, tol) {
                    *lambda = candidate;
                    self.snap_to_bounds(sets, lambda, tol);
                    return Some(SolveReport {
                        sweeps: 0,
                        converged: true,
                    });
                }
            }
        }
        None
    }

    /// The impulses of one active set: bound rows on their bounds (a coupled row's moving
    /// with its normal impulse), free rows from `gamma_i = 0`, by elimination on the free
    /// rows. `None` for an infinite bound or a singular system.
    fn active_set_candidate(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        live: &Live,
        sides: &[Side; DIRECT_MAX_ROWS],
    ) -> Option<[f64; N]> {
        let k = live.count;
        let rows = &live.rows[..k];
        // Bound rows: lambda_j = constant_j + slope_j lambda_normal(j); slope only where
        // the normal row is free (else folded into the constant in a second pass).
        let mut constant = [0.0; DIRECT_MAX_ROWS];
        let mut slope = [0.0; DIRECT_MAX_ROWS];
        let mut normal_of = [usize::MAX; DIRECT_MAX_ROWS];
        let position = |row: usize| rows.iter().position(|&r| r == row);
        for (p, &i) in rows.iter().enumerate() {
            if sides[p] == Side::Free {
                continue;
            }
            let hi = sides[p] == Side::Hi;
            match sets[i] {
                RowSet::Interval { lo, hi: upper } => {
                    constant[p] = if hi { upper } else { lo };
                }
                RowSet::Coupled {
                    normal,
                    beta,
                    lo_offset,
                    hi_offset,
                } => {
                    constant[p] = if hi { hi_offset } else { lo_offset };
                    slope[p] = if hi { beta } else { -beta };
                    normal_of[p] = position(normal)?;
                }
                _ => return None,
            }
            if !constant[p].is_finite() {
                return None;
            }
        }
        // A coupled row on a bound whose normal row is on a bound too: a constant.
        for p in 0..k {
            let n = normal_of[p];
            if n != usize::MAX && sides[n] != Side::Free {
                constant[p] += slope[p] * constant[n];
                slope[p] = 0.0;
                normal_of[p] = usize::MAX;
            }
        }
        // The free rows' equations sum_j G_ij lambda_j = -b_i, bound rows substituted.
        let mut free = [0usize; DIRECT_MAX_ROWS];
        let mut nf = 0;
        for p in 0..k {
            if sides[p] == Side::Free {
                free[nf] = p;
                nf += 1;
            }
        }
        let mut a = [[0.0; DIRECT_MAX_ROWS]; DIRECT_MAX_ROWS];
        let mut rhs = [0.0; DIRECT_MAX_ROWS];
        for (e, &pi) in free[..nf].iter().enumerate() {
            let i = rows[pi];
            rhs[e] = -b[i];
            for (u, &pj) in free[..nf].iter().enumerate() {
                a[e][u] = self.g[(i, rows[pj])];
            }
            for p in 0..k {
                if sides[p] == Side::Free {
                    continue;
                }
                let gij = self.g[(i, rows[p])];
                rhs[e] -= gij * constant[p];
                if normal_of[p] != usize::MAX {
                    let u = free[..nf].iter().position(|&q| q == normal_of[p])?;
                    a[e][u] += gij * slope[p];
                }
            }
        }
        if !solve_small(&mut a, &mut rhs, nf) {
            return None;
        }
        let mut x = [0.0; N];
        for (e, &p) in free[..nf].iter().enumerate() {
            x[rows[p]] = rhs[e];
        }
        for p in 0..k {
            if sides[p] != Side::Free {
                let n = normal_of[p];
                x[rows[p]] = if n == usize::MAX {
                    constant[p]
                } else {
                    constant[p] + slope[p] * x[rows[n]]
                };
            }
        }
        x.iter().all(|v| v.is_finite()).then_some(x)
    }

    /// Whether `x` satisfies every live row's law to `tol` of its largest impulse: a free
    /// row within its bounds, a row on its lower bound not approaching (`gamma >= 0`), on
    /// its upper bound not separating (`gamma <= 0`); the prox residual's measure
    /// (`|gamma| / G_ii`). A row whose bounds coincide holds whatever its velocity.
    fn satisfies_laws(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        live: &Live,
        sides: &[Side; DIRECT_MAX_ROWS],
        x: &[f64; N],
        tol: f64,
    ) -> bool {
        let rows = &live.rows[..live.count];
        let size = rows.iter().fold(0.0f64, |m, &i| m.max(x[i].abs()));
        let near = tol * size;
        for (p, &i) in rows.iter().enumerate() {
            let (lo, hi) = sets[i].bounds(x).expect("a scalar row");
            match sides[p] {
                Side::Free => {
                    if !(x[i] >= lo - near && x[i] <= hi + near) {
                        return false;
                    }
                }
                side => {
                    if lo == hi {
                        continue;
                    }
                    let mut gamma = b[i];
                    for &j in rows {
                        gamma += self.g[(i, j)] * x[j];
                    }
                    let slack = near * self.g[(i, i)];
                    let holds = match side {
                        Side::Lo => gamma >= -slack,
                        _ => gamma <= slack,
                    };
                    if !holds {
                        return false;
                    }
                }
            }
        }
        true
    }
}

/// The live rows of `sets`, if a direct solve applies to them.
fn live_rows<const N: usize>(sets: &[RowSet; N]) -> Option<Live> {
    let mut live = Live {
        rows: [0; DIRECT_MAX_ROWS],
        count: 0,
    };
    for (i, set) in sets.iter().enumerate() {
        match *set {
            RowSet::Inactive => {}
            RowSet::Interval { .. } | RowSet::Coupled { .. } => {
                if live.count == DIRECT_MAX_ROWS {
                    return None;
                }
                if let RowSet::Coupled { normal, .. } = *set {
                    if !matches!(sets.get(normal), Some(RowSet::Interval { .. })) {
                        return None;
                    }
                }
                live.rows[live.count] = i;
                live.count += 1;
            }
            RowSet::Disc { .. } | RowSet::DiscSecond => return None,
        }
    }
    Some(live)
}

/// Solves the leading `n x n` block of `a x = rhs` in place (Gaussian elimination with
/// partial pivoting); false if singular.
fn solve_small(
    a: &mut [[f64; DIRECT_MAX_ROWS]; DIRECT_MAX_ROWS],
    rhs: &mut [f64; DIRECT_MAX_ROWS],
    n: usize,
) -> bool {
    for col in 0..n {
        let mut pivot = col;
        for row in col + 1..n {
            if a[row][col].abs() > a[pivot][col].abs() {
                pivot = row;
            }
        }
        if a[pivot][col] == 0.0 || !a[pivot][col].is_finite() {
            return false;
        }
        a.swap(col, pivot);
        rhs.swap(col, pivot);
        for row in col + 1..n {
            let f = a[row][col] / a[col][col];
            if f != 0.0 {
                for c in col..n {
                    a[row][c] -= f * a[col][c];
                }
                rhs[row] -= f * rhs[col];
            }
        }
    }
    for col in (0..n).rev() {
        let mut x = rhs[col];
        for c in col + 1..n {
            x -= a[col][c] * rhs[c];
        }
        rhs[col] = x / a[col][col];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SMatrix;

    /// A deterministic pseudo-random stream in [0, 1).
    struct Stream(u64);
    impl Stream {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// The law checked on its own terms: `gamma = b + G lambda`; a row strictly inside
    /// does not move, a row on its lower bound does not approach, on its upper bound does
    /// not separate.
    fn complementarity_error(
        g: &SMatrix<f64, 4, 4>,
        b: &[f64; 4],
        sets: &[RowSet; 4],
        x: &[f64; 4],
    ) -> f64 {
        let scale = x.iter().chain(b).fold(1e-300f64, |m, v| m.max(v.abs()));
        let mut worst: f64 = 0.0;
        for i in 0..4 {
            let gamma = b[i] + (0..4).map(|j| g[(i, j)] * x[j]).sum::<f64>();
            let (lo, hi) = match sets[i].bounds(x) {
                Some(bounds) => bounds,
                None => {
                    worst = worst.max(x[i].abs());
                    continue;
                }
            };
            worst = worst.max((lo - x[i]).max(x[i] - hi).max(0.0));
            let near = 1e-9 * scale;
            if x[i] > lo + near && x[i] < hi - near {
                worst = worst.max(gamma.abs());
            } else if (x[i] - lo).abs() <= near && lo != hi {
                worst = worst.max(-gamma);
            } else if lo != hi {
                worst = worst.max(gamma);
            }
        }
        worst / scale
    }

    #[test]
    fn agrees_with_the_prox_solve_and_satisfies_the_laws_on_random_problems() {
        let mut rnd = Stream(7);
        let (mut solved, mut stuck_rows, mut compared) = (0, 0, 0);
        for case in 0..4000 {
            // A symmetric positive definite G with strong coupling, as the DR's mass matrix gives.
            let a = SMatrix::<f64, 4, 4>::from_fn(|_, _| rnd.next() - 0.5);
            let g = a * a.transpose() + SMatrix::<f64, 4, 4>::identity() * (0.05 + rnd.next());
            let b = [0, 1, 2, 3].map(|_| 4.0 * (rnd.next() - 0.5));
            // Wear flat, bit torque on it, a stop, and a fourth row live or not.
            let contact_bound = if case % 7 == 0 { 0.0 } else { 2.0 * rnd.next() };
            let sets = [
                RowSet::Interval {
                    lo: 0.0,
                    hi: contact_bound,
                },
                RowSet::Coupled {
                    normal: 0,
                    beta: 0.5 * rnd.next(),
                    lo_offset: 0.0,
                    hi_offset: if case % 5 == 0 { 0.0 } else { rnd.next() },
                },
                RowSet::Interval {
                    lo: 0.0,
                    hi: f64::INFINITY,
                },
                if case % 2 == 0 {
                    RowSet::Inactive
                } else {
                    RowSet::Interval {
                        lo: -rnd.next(),
                        hi: rnd.next(),
                    }
                },
            ];
            let rates = [0, 1, 2, 3].map(|_| match (rnd.next() * 3.0) as u32 {
                0 => -1.0,
                1 => 0.0,
                _ => 1.0,
            });
            let solver = ProxSolver::new(g);
            let mut direct = [0.0; 4];
            let Some(report) = solver.solve_direct(&b, &sets, &mut direct, 1e-13, &rates) else {
                continue;
            };
            assert!(report.converged);
            solved += 1;
            let err = complementarity_error(&g, &b, &sets, &direct);
            assert!(
                err < 1e-10,
                "case {case}: {direct:?} violates the law by {err:e}"
            );
            let mut prox = [0.0; 4];
            let rep = solver.solve(&b, &sets, &mut prox, 1e-15, 100_000);
            if rep.converged && complementarity_error(&g, &b, &sets, &prox) < 1e-10 {
                compared += 1;
                let size = direct.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                for i in 0..4 {
                    assert!(
                        (direct[i] - prox[i]).abs() < 1e-8 * size,
                        "case {case}: direct {direct:?} vs prox {prox:?}"
                    );
                }
            }
            let (lo, hi) = sets[1].bounds(&direct).unwrap();
            stuck_rows += (direct[1] > lo && direct[1] < hi) as u32;
        }
        // Nearly every problem has an active set that verifies, sticking ones included.
        // The prox solve, converged to its own tight tolerance, is the independent check.
        eprintln!("{solved} solved directly, {compared} compared, {stuck_rows} sticking");
        assert!(
            solved > 3900 && compared > 3000 && stuck_rows > 300,
            "{solved} {compared} {stuck_rows}"
        );
    }

    #[test]
    fn declines_discs_and_too_many_rows() {
        let solver = ProxSolver::new(SMatrix::<f64, 6, 6>::identity());
        let interval = RowSet::Interval { lo: 0.0, hi: 1.0 };
        let mut x = [0.0; 6];
        let disc = [
            interval,
            RowSet::Disc { radius: 1.0 },
            RowSet::DiscSecond,
            RowSet::Inactive,
            RowSet::Inactive,
            RowSet::Inactive,
        ];
        assert!(solver
            .solve_direct(&[-1.0; 6], &disc, &mut x, 1e-13, &[0.0; 6])
            .is_none());
        assert!(solver
            .solve_direct(&[-1.0; 6], &[interval; 6], &mut x, 1e-13, &[0.0; 6])
            .is_none());
        assert_eq!(x, [0.0; 6]);
    }
}
