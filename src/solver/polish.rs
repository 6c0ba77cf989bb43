//! The polish of the prox solve: once Gauss-Seidel has found which rows stick, the
//! linear system of that active set solved exactly, kept only if it satisfies every law.

use super::dense::solve_dense_with;
use super::prox::ProxSolver;
use super::sets::RowSet;

/// Proximal term of the polishing solve, relative to the largest diagonal of `G`: enough
/// to make redundant sticking rows solvable, far below the residual it must meet.
const PROXIMAL_WEIGHT: f64 = 1e-12;

impl<const N: usize> ProxSolver<N> {
    /// Takes the rows strictly inside their sets as equalities `gamma_i = 0` and the rows on
    /// a bound as that bound (a coupled row's bound moves with its load, so it is the
    /// linear equation `Lambda_i = c + s load(Lambda)` while the load is positive), solves that linear system
    /// exactly, and keeps the result if it satisfies every law to `tol` of the largest
    /// impulse. A sliding disc is held on its rim, re-aimed against the slip the solve gives,
    /// a few times over.
    pub(super) fn polish(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        lambda: &mut [f64; N],
        tol: f64,
    ) -> bool {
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
    /// the one wanted. (Indexed loops: the rows are built from `G`'s entries by index.)
    #[allow(clippy::needless_range_loop)]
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
                        // load.
                        let at_hi = lambda[i] >= hi;
                        a[i][i] = 1.0;
                        rhs[i] = if at_hi { hi } else { lo } - lambda[i];
                        if let RowSet::Coupled {
                            load,
                            lo_slope,
                            hi_slope,
                            ..
                        } = set
                        {
                            // Lambda_i - s (w . Lambda) = constant while the load is positive.
                            let slope = if at_hi { hi_slope } else { lo_slope };
                            if load.raw(lambda) > 0.0 {
                                for (&r, &w) in load.rows.iter().zip(&load.weights) {
                                    a[i][r] -= slope * w;
                                }
                            }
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
        if !solve_dense_with(&mut a, &mut rhs, N, 0.0) {
            return None;
        }
        let mut x = *lambda;
        for (xi, d) in x.iter_mut().zip(rhs) {
            *xi += d;
        }
        x.iter().all(|v| v.is_finite()).then_some((x, sliding))
    }
}
