//! The direct solve of a small problem: each live row on its lower bound, on its upper
//! bound or free (strictly inside, `gamma_i = 0`), one active set at a time, its linear
//! system solved exactly and kept only if it satisfies every law (complementarity). The
//! first active set tried is the one the previous relative velocities point to; the rest
//! follow in a fixed order. For a handful of rows this replaces the Gauss-Seidel sweeps
//! and the polish with one small solve; with discs or more rows it does not apply.

use super::active_set::{Live, Side, DIRECT_MAX_ROWS, NONE};
use super::prox::{ProxSolver, SolveReport, POLISH_TOLERANCE};
use super::sets::RowSet;

impl<const N: usize> ProxSolver<N> {
    /// Solves `gamma = b + G lambda` with every row's law exactly, for problems of at most
    /// [`DIRECT_MAX_ROWS`] live interval or coupled rows (a coupled row's normal row an
    /// interval). `previous_rates` are the rows' relative velocities at the end of the
    /// last step: a negative one points to the upper bound (to a free row where there is
    /// none: a unilateral contact closing), a positive one to the lower, an exact zero (a
    /// sticking row) to a free row. Tolerances as [`ProxSolver::solve`]'s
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
        // Nearly every step: the guess holds, on rows whose layout is known.
        if self.solve_first_guess(b, sets, lambda, tol, previous_rates) {
            return Some(SolveReport {
                sweeps: 0,
                converged: true,
            });
        }
        self.solve_enumerated(b, sets, lambda, tol, previous_rates)
    }

    /// The direct solve without its shortcut for the common layout: every active set, the
    /// guess first (the general solve the shortcut stands for, kept callable to test it).
    pub(crate) fn solve_enumerated(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        lambda: &mut [f64; N],
        tol: f64,
        previous_rates: &[f64; N],
    ) -> Option<SolveReport> {
        let tol = tol.max(POLISH_TOLERANCE);
        let mut live = Live::new();
        if !live.gather(sets, b, &self.g) {
            return None;
        }
        let k = live.count;
        let mut guess = 0;
        let mut weight = 1;
        for p in 0..k {
            let rate = previous_rates[live.rows[p]];
            // Approaching a unilateral contact (no upper bound): it will hold, free.
            let unbounded = live.normal[p] == NONE && live.hi[p] == f64::INFINITY;
            let side = if rate < 0.0 && !unbounded {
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
            if let Some(mut x) = live.candidate(&sides) {
                if live.satisfies_laws(&sides, &x, tol) {
                    live.snap_to_bounds(&mut x, tol);
                    *lambda = [0.0; N];
                    for p in 0..k {
                        lambda[live.rows[p]] = x[p];
                    }
                    return Some(SolveReport {
                        sweeps: 0,
                        converged: true,
                    });
                }
            }
        }
        None
    }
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
