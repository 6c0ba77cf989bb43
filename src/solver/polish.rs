//! The polish of the prox solve: once Gauss-Seidel has found which rows stick, the
//! linear system of that active set solved exactly (by Newton on a sliding disc's rim), kept
//! only if it satisfies every law.

use super::dense::solve_dense_with;
use super::prox::ProxSolver;
use super::sets::RowSet;

/// Proximal term of the polishing solve, relative to the largest diagonal of `G`: enough
/// to make redundant sticking rows solvable, far below the residual it must meet.
const PROXIMAL_WEIGHT: f64 = 1e-12;

impl<const N: usize> ProxSolver<N> {
    /// Takes the rows strictly inside their sets as equalities `gamma_i = 0` and the rows on
    /// a bound as that bound (a coupled row's bound moves with its load, so it is the
    /// linear equation `Lambda_i = c + s load(Lambda)` while the load is positive), solves
    /// that system exactly, and keeps the result if it satisfies every law to `tol` of the
    /// largest impulse. A sliding disc is held on its rim against its slip, by Newton.
    pub(super) fn polish(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        lambda: &mut [f64; N],
        tol: f64,
    ) -> bool {
        // Which discs sit on their rim: each may slide or (at a stick-slip transition,
        // with next to no slip) be about to stick. Every reading is tried, all stuck first.
        let mut rim = [0usize; N];
        let mut on_rim = 0;
        for i in 0..N {
            if let RowSet::Disc { radius } = sets[i] {
                if lambda[i].hypot(lambda[i + 1]) >= radius {
                    rim[on_rim] = i;
                    on_rim += 1;
                }
            }
        }
        // The reading the Gauss-Seidel iterate points to comes first: a disc whose slip is
        // clearly not zero slides. (Tried in plain order, two sliding stabilizers, the
        // inclined well's steady state, took three failed readings and about seventeen
        // dense solves a step before the right one.) The others follow in order, so any
        // reading is still found. Where two readings both meet the tolerance (a stick-slip
        // transition) the first in this order is kept: the same to the tolerance.
        let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let mut predicted = 0usize;
        for (k, &i) in rim[..on_rim.min(4)].iter().enumerate() {
            let slip = self.gamma(b, lambda, i).hypot(self.gamma(b, lambda, i + 1));
            if slip > 1e-9 * scale {
                predicted |= 1 << k;
            }
        }
        let readings = 1usize << on_rim.min(4);
        let order = std::iter::once(predicted).chain((0..readings).filter(|&r| r != predicted));
        for reading in order {
            let mut sliding = [false; N];
            for (k, &i) in rim[..on_rim].iter().enumerate() {
                sliding[i] = reading >> k & 1 == 1;
            }
            // A sliding disc's law `Lambda = -R gamma / |gamma|` is not linear: Newton on
            // it from the Gauss-Seidel iterate; without one, a single exact solve.
            let newton_steps = if reading == 0 { 1 } else { 8 };
            let mut guess = *lambda;
            for _ in 0..newton_steps {
                guess = match self.solve_active_set(b, sets, &guess, &sliding) {
                    Some(x) => x,
                    None => break,
                };
                if self.accepts(b, sets, &guess, tol) {
                    *lambda = guess;
                    return true;
                }
            }
        }
        false
    }

    /// Whether `candidate` satisfies every law to `tol` of its largest impulse.
    fn accepts(&self, b: &[f64; N], sets: &[RowSet; N], candidate: &[f64; N], tol: f64) -> bool {
        let size = candidate.iter().fold(0.0f64, |m, l| m.max(l.abs()));
        self.residual(b, sets, candidate) <= tol * size
    }

    /// The linear solve of [`Self::polish`] for the active set of `guess`, with the discs
    /// marked in `sliding` (by their first row) on their rim and the others stuck: one
    /// Newton step, exact for every row but the sliding discs'. Solved for the correction
    /// from `guess`, with a tiny proximal term on the equality rows: sticking rows can
    /// outnumber the degrees of freedom (a stuck bit and two stuck stabilizers), and then
    /// the correction nearest the Gauss-Seidel iterate is the one wanted. (Indexed loops:
    /// the rows are built from `G`'s entries by index.)
    #[allow(clippy::needless_range_loop)]
    fn solve_active_set(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        guess: &[f64; N],
        sliding: &[bool; N],
    ) -> Option<[f64; N]> {
        let lambda = guess;
        let scale = (0..N).fold(0.0f64, |m, i| m.max(self.g[(i, i)]));
        let proximal = PROXIMAL_WEIGHT * scale;
        // Row equations a dx = rhs for the correction dx, built on the stack.
        let mut a = [[0.0; N]; N];
        let mut rhs = [0.0; N];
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
                    let (gx, gy) = (self.gamma(b, lambda, i), self.gamma(b, lambda, i + 1));
                    let speed = gx.hypot(gy);
                    if !sliding[i] {
                        equality(&mut a, &mut rhs, i);
                        equality(&mut a, &mut rhs, i + 1);
                    } else if speed > 0.0 {
                        // F = Lambda + R n with n = gamma / |gamma|; its derivative is
                        // I + (R / |gamma|) (I - n n^T) G on the disc's two rows.
                        let n = [gx / speed, gy / speed];
                        let k = radius / speed;
                        let (gi, gj) = (i, i + 1);
                        for j in 0..N {
                            let (u, v) = (self.g[(gi, j)], self.g[(gj, j)]);
                            let along = n[0] * u + n[1] * v;
                            a[gi][j] = k * (u - n[0] * along);
                            a[gj][j] = k * (v - n[1] * along);
                        }
                        a[gi][gi] += 1.0;
                        a[gj][gj] += 1.0;
                        rhs[gi] = -(lambda[gi] + radius * n[0]);
                        rhs[gj] = -(lambda[gj] + radius * n[1]);
                    } else {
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
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}
