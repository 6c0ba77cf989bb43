//! The polish of the prox solve: once Gauss-Seidel has found which rows stick, the
//! linear system of that active set solved exactly (by Newton on a sliding disc's rim), kept
//! only if it satisfies every law.

use super::dense::solve_dense_with;
use super::prox::ProxSolver;
use super::sets::RowSet;

/// Proximal term of the polishing solve, relative to the largest diagonal of `G`: enough
/// to make redundant sticking rows solvable, far below the residual it must meet.
pub(super) const PROXIMAL_WEIGHT: f64 = 1e-12;

/// How far inside its rim (relative) a disc impulse still reads as on it: the rounding of
/// the projection onto the rim and of the length taken again (two `hypot`s of at most an
/// ulp, a division and two products of half an ulp each). A sliding disc that the sweeps
/// put on its rim read as strictly inside in a large share of the inclined well's solves:
/// the polish took it as stuck and failed, and the sweeps went on, 0.4 of a DR step's
/// instructions at 45 degrees (measured, docs/performance.md "Inclined wells").
const RIM_ROUNDING: f64 = 4.0 * f64::EPSILON;

impl<const N: usize> ProxSolver<N> {
    /// Takes the rows strictly inside their sets as equalities `gamma_i = 0` and the rows on
    /// a bound as that bound (a coupled row's bound moves with its load, so it is the
    /// linear equation `Lambda_i = c + s load(Lambda)` while the load is positive), solves
    /// that system exactly, and keeps the result if it satisfies every law to `tol` of the
    /// largest impulse. A sliding disc is held on its rim against its slip, by Newton.
    ///
    /// Early in the sweeps (`every_reading` false), where the iterate points to a sliding
    /// disc, only that reading is tried, and given up once its residual stops halving: in
    /// an inclined well's limit cycle it is the accepted one in every solve measured, and
    /// the others, each a few dense solves on a wrong active set, were a third of a step.
    /// Later checks try every reading, so none is missed.
    pub(super) fn polish(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        lambda: &mut [f64; N],
        tol: f64,
        every_reading: bool,
    ) -> bool {
        // Which discs sit on their rim (to its rounding): each may slide or (at a
        // stick-slip transition, with next to no slip) be about to stick. Every reading is
        // tried, all stuck first.
        let mut rim = [0usize; N];
        let mut on_rim = 0;
        for i in 0..N {
            if let RowSet::Disc { radius } = sets[i] {
                if lambda[i].hypot(lambda[i + 1]) >= radius * (1.0 - RIM_ROUNDING) {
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
        let scale = super::largest(b);
        // The rows' velocities at the iterate, where every reading's Newton starts.
        let start = self.gammas(b, lambda);
        let mut predicted = 0usize;
        for (k, &i) in rim[..on_rim.min(4)].iter().enumerate() {
            let slip = start[i].hypot(start[i + 1]);
            if slip > 1e-9 * scale {
                predicted |= 1 << k;
            }
        }
        // Where no disc is seen sliding (a bit at rest, whose statics with stuck
        // stabilizers on the same body are indeterminate), the full search as before: which
        // of the solutions the polish lands on is then what the outputs report.
        let quick = !every_reading && predicted != 0;
        let readings = if quick { 0 } else { 1usize << on_rim.min(4) };
        let order = std::iter::once(predicted).chain((0..readings).filter(|&r| r != predicted));
        for reading in order {
            let mut sliding = [false; N];
            for (k, &i) in rim[..on_rim].iter().enumerate() {
                sliding[i] = reading >> k & 1 == 1;
            }
            // A sliding disc's law `Lambda = -R gamma / |gamma|` is not linear: Newton on
            // it from the Gauss-Seidel iterate; without one, a single exact solve.
            // A reading whose residual does not halve in a step is the wrong one (on the
            // right one Newton converges quadratically): given up.
            let newton_steps = if reading == 0 { 1 } else { 8 };
            let (mut guess, mut gamma) = (*lambda, start);
            let mut last = f64::INFINITY;
            for _ in 0..newton_steps {
                guess = match self.solve_active_set(sets, &guess, &gamma, &sliding) {
                    Some(x) => x,
                    None => break,
                };
                // Formed once for the residual and the next step's system.
                gamma = self.gammas(b, &guess);
                let size = super::largest(&guess);
                let residual = self.residual_at(sets, &guess, &gamma);
                if residual <= tol * size {
                    *lambda = guess;
                    return true;
                }
                if quick && residual > 0.5 * last {
                    break;
                }
                last = residual;
            }
        }
        false
    }

    /// The linear solve of [`Self::polish`] for the active set of `guess` (its rows'
    /// velocities `gamma`), with the discs marked in `sliding` (by their first row) on
    /// their rim and the others stuck: one Newton step, exact for every row but the sliding
    /// discs'. Solved for the correction from `guess`, with a tiny proximal term on the
    /// equality rows: sticking rows can outnumber the degrees of freedom (a stuck bit and
    /// two stuck stabilizers), and then the correction nearest the Gauss-Seidel iterate is
    /// the one wanted. (Indexed loops: the rows are built from `G`'s entries by index.)
    #[allow(clippy::needless_range_loop)]
    fn solve_active_set(
        &self,
        sets: &[RowSet; N],
        guess: &[f64; N],
        gamma: &[f64; N],
        sliding: &[bool; N],
    ) -> Option<[f64; N]> {
        let lambda = guess;
        let proximal = self.proximal;
        // Row equations a dx = rhs for the correction dx, built on the stack.
        let mut a = [[0.0; N]; N];
        let mut rhs = [0.0; N];
        let equality = |a: &mut [[f64; N]; N], rhs: &mut [f64; N], i: usize| {
            rhs[i] = -gamma[i];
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
                    let (gx, gy) = (gamma[i], gamma[i + 1]);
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SMatrix;

    /// The early polish (only the reading the iterate points to, given up once its residual
    /// stops halving) is a fast path of the full search: it runs the same Newton iterates
    /// on the same first reading and only stops sooner. On random problems of two discs and
    /// a bounded row, from Gauss-Seidel iterates of a few sweeps: wherever it accepts, the
    /// full search accepts the identical impulses, and it does accept in most of the cases
    /// where the full search's accepted reading has a sliding disc.
    #[test]
    fn the_early_polish_accepts_what_the_full_search_accepts() {
        let mut rng = fastrand::Rng::with_seed(30);
        let mut rnd = move || rng.f64();
        let (mut quick_accepted, mut full_accepted) = (0, 0);
        for _ in 0..3000 {
            let a = SMatrix::<f64, 5, 5>::from_fn(|_, _| rnd() - 0.5);
            let g = a * a.transpose() + SMatrix::<f64, 5, 5>::identity() * (0.05 + rnd());
            let solver = ProxSolver::new(g);
            let b = [0; 5].map(|_| 4.0 * (rnd() - 0.5));
            let sets = [
                RowSet::Disc { radius: rnd() },
                RowSet::DiscSecond,
                RowSet::Disc { radius: rnd() },
                RowSet::DiscSecond,
                RowSet::Interval { lo: 0.0, hi: rnd() },
            ];
            let mut lambda = [0.0; 5];
            for _ in 0..2 + (rnd() * 6.0) as usize {
                let mut i = 0;
                while i < 5 {
                    let (x, y) = solver.prox_row(&b, &sets, &lambda, i).expect("a live row");
                    lambda[i] = x;
                    if matches!(sets[i], RowSet::Disc { .. }) {
                        lambda[i + 1] = y;
                        i += 1;
                    }
                    i += 1;
                }
            }
            let (mut quick, mut full) = (lambda, lambda);
            let quick_ok = solver.polish(&b, &sets, &mut quick, 1e-11, false);
            let full_ok = solver.polish(&b, &sets, &mut full, 1e-11, true);
            if quick_ok {
                assert!(
                    full_ok,
                    "the full search rejects what the early polish accepted"
                );
                assert_eq!(quick, full, "the two accepted different impulses");
                quick_accepted += 1;
            }
            let sliding = |l: &[f64; 5], i: usize| {
                let slip = solver.gamma(&b, l, i).hypot(solver.gamma(&b, l, i + 1));
                slip > 1e-9 * crate::solver::largest(&b)
            };
            if full_ok && (sliding(&full, 0) || sliding(&full, 2)) {
                full_accepted += 1;
            }
        }
        assert!(
            quick_accepted * 2 > full_accepted && full_accepted > 300,
            "early polish accepted {quick_accepted}, the full search with a sliding disc {full_accepted}"
        );
    }

    /// A disc that a sweep puts on its rim, the projection's rounding leaving it a few ulps
    /// inside: the polish still reads it as on its rim and solves it (347 of 347 such
    /// iterates here; read as strictly inside, as before `RIM_ROUNDING`, none).
    #[test]
    fn a_disc_the_sweep_put_on_its_rim_reads_as_on_it() {
        let mut rng = fastrand::Rng::with_seed(31);
        let mut rnd = move || rng.f64();
        let (mut inside, mut solved_inside) = (0, 0);
        for _ in 0..2000 {
            let a = SMatrix::<f64, 3, 3>::from_fn(|_, _| rnd() - 0.5);
            let g = a * a.transpose() + SMatrix::<f64, 3, 3>::identity() * (0.05 + rnd());
            let solver = ProxSolver::new(g);
            let radius = 0.1 + rnd();
            let sets = [
                RowSet::Disc { radius },
                RowSet::DiscSecond,
                RowSet::Interval {
                    lo: 0.0,
                    hi: 0.1 + rnd(),
                },
            ];
            // A slip well beyond what the disc can stop: it slides.
            let b = [0; 3].map(|_| 20.0 * (rnd() - 0.5));
            let mut lambda = [0.0; 3];
            for _ in 0..2 {
                let (x, y) = solver.prox_row(&b, &sets, &lambda, 0).expect("the disc");
                (lambda[0], lambda[1]) = (x, y);
                lambda[2] = solver.prox_row(&b, &sets, &lambda, 2).expect("a row").0;
            }
            // Only a rounding inside the rim: the sweep's projection put it there.
            let norm = lambda[0].hypot(lambda[1]);
            if norm >= radius || norm < radius * (1.0 - 1e-14) {
                continue;
            }
            inside += 1;
            let mut polished = lambda;
            if solver.polish(&b, &sets, &mut polished, 1e-11, false) {
                solved_inside += 1;
                let rim = polished[0].hypot(polished[1]);
                assert!(
                    (rim - radius).abs() <= 1e-10 * radius,
                    "{rim} on a rim of {radius}"
                );
            }
        }
        assert!(inside > 100, "{inside} sweeps left the disc inside its rim");
        assert!(
            solved_inside * 10 > inside * 9,
            "polished {solved_inside} of {inside} discs left just inside their rim"
        );
    }
}
