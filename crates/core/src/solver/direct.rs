//! The direct solve of a small problem: each live row on its lower bound, on its upper
//! bound or free (strictly inside, `gamma_i = 0`), one active set at a time, its linear
//! system solved exactly and kept only if it satisfies every law (complementarity). The
//! first active set tried is the one the previous relative velocities point to, then every
//! set one row away from it, then all the others. For a handful of rows this replaces the
//! Gauss-Seidel sweeps and the polish with one small solve; with discs or more rows it does
//! not apply, and the caller takes the prox solve.
//!
//! A bound row is a linear equation: its impulse equals its bound, which for a coupled row
//! moves with its [`Load`](super::sets::Load) (`Lambda = c + s (w . Lambda + offset)`) while
//! the load is positive, and is the constant `c` where the load's floor holds.

use super::dense::solve_dense;
use super::prox::{ProxSolver, SolveReport, POLISH_TOLERANCE};
use super::sets::{Load, RowSet};

/// Live rows a direct solve takes at most (3^6 active sets).
pub const DIRECT_MAX_ROWS: usize = 6;

/// Where a row's impulse is held in an active set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// Strictly inside: its relative velocity is zero.
    Free,
    /// On its upper bound.
    Hi,
    /// On its lower bound.
    Lo,
}

const SIDES: [Side; 3] = [Side::Free, Side::Hi, Side::Lo];

/// No live row.
const NONE: usize = usize::MAX;

/// A live row's bounds in live positions: `c + s max(0, w . x + offset)` for each side.
#[derive(Debug, Clone, Copy)]
struct Bounds {
    lo: f64,
    lo_slope: f64,
    hi: f64,
    hi_slope: f64,
    /// The load's rows as live positions (`NONE`: weight 0, not live).
    rows: [usize; 2],
    weights: [f64; 2],
    offset: f64,
}

impl Bounds {
    fn raw_load(&self, x: &[f64; DIRECT_MAX_ROWS]) -> f64 {
        let mut l = self.offset;
        for (&r, &w) in self.rows.iter().zip(&self.weights) {
            if r != NONE {
                l += w * x[r];
            }
        }
        l
    }

    fn at(&self, x: &[f64; DIRECT_MAX_ROWS]) -> (f64, f64) {
        let l = self.raw_load(x).max(0.0);
        (self.lo + self.lo_slope * l, self.hi + self.hi_slope * l)
    }

    /// `(constant, slope)` of the bound on `side`.
    fn side(&self, side: Side) -> (f64, f64) {
        match side {
            Side::Hi => (self.hi, self.hi_slope),
            _ => (self.lo, self.lo_slope),
        }
    }
}

/// The live rows of a problem, gathered once per solve.
struct Live {
    count: usize,
    /// Row index of each live row.
    rows: [usize; DIRECT_MAX_ROWS],
    bounds: [Bounds; DIRECT_MAX_ROWS],
    b: [f64; DIRECT_MAX_ROWS],
    g: [[f64; DIRECT_MAX_ROWS]; DIRECT_MAX_ROWS],
}

impl Live {
    /// The live rows of `sets`; `None` if a direct solve does not apply to them.
    fn gather<const N: usize>(
        sets: &[RowSet; N],
        b: &[f64; N],
        g: &nalgebra::SMatrix<f64, N, N>,
    ) -> Option<Live> {
        let none = Bounds {
            lo: 0.0,
            lo_slope: 0.0,
            hi: 0.0,
            hi_slope: 0.0,
            rows: [NONE; 2],
            weights: [0.0; 2],
            offset: 0.0,
        };
        let mut live = Live {
            count: 0,
            rows: [0; DIRECT_MAX_ROWS],
            bounds: [none; DIRECT_MAX_ROWS],
            b: [0.0; DIRECT_MAX_ROWS],
            g: [[0.0; DIRECT_MAX_ROWS]; DIRECT_MAX_ROWS],
        };
        let mut position = [NONE; N];
        let mut loads = [None::<Load>; DIRECT_MAX_ROWS];
        for (i, set) in sets.iter().enumerate() {
            let p = live.count;
            let bounds = match *set {
                RowSet::Inactive => continue,
                _ if p == DIRECT_MAX_ROWS => return None,
                RowSet::Interval { lo, hi } => Bounds { lo, hi, ..none },
                RowSet::Coupled {
                    load,
                    lo,
                    lo_slope,
                    hi,
                    hi_slope,
                } => {
                    loads[p] = Some(load);
                    Bounds {
                        lo,
                        lo_slope,
                        hi,
                        hi_slope,
                        offset: load.offset,
                        ..none
                    }
                }
                RowSet::Disc { .. } | RowSet::DiscSecond => return None,
            };
            position[i] = p;
            live.rows[p] = i;
            live.bounds[p] = bounds;
            live.b[p] = b[i];
            live.count += 1;
        }
        let k = live.count;
        for p in 0..k {
            if let Some(load) = loads[p] {
                for j in 0..2 {
                    // A row that is not live carries no impulse: its term is zero.
                    if load.weights[j] != 0.0 && position[load.rows[j]] != NONE {
                        live.bounds[p].rows[j] = position[load.rows[j]];
                        live.bounds[p].weights[j] = load.weights[j];
                    }
                }
            }
            for q in 0..k {
                live.g[p][q] = g[(live.rows[p], live.rows[q])];
            }
        }
        Some(live)
    }

    /// The impulses of one active set, or `None` (an infinite bound, a singular system, or
    /// a load whose floor contradicts the side taken). A bound row's load is first taken
    /// as positive; where the solution makes it negative the floor holds instead and the
    /// system is solved again (each row's floor changes at most once).
    fn candidate(&self, sides: &[Side; DIRECT_MAX_ROWS]) -> Option<[f64; DIRECT_MAX_ROWS]> {
        let k = self.count;
        let mut floored = [false; DIRECT_MAX_ROWS];
        for _ in 0..=k {
            let mut a = [[0.0; DIRECT_MAX_ROWS]; DIRECT_MAX_ROWS];
            let mut rhs = [0.0; DIRECT_MAX_ROWS];
            for p in 0..k {
                if sides[p] == Side::Free {
                    a[p][..k].copy_from_slice(&self.g[p][..k]);
                    rhs[p] = -self.b[p];
                    continue;
                }
                let bounds = &self.bounds[p];
                let (constant, slope) = bounds.side(sides[p]);
                if !constant.is_finite() {
                    return None;
                }
                a[p][p] = 1.0;
                rhs[p] = constant;
                if slope != 0.0 && !floored[p] {
                    rhs[p] += slope * bounds.offset;
                    for (&r, &w) in bounds.rows.iter().zip(&bounds.weights) {
                        if r != NONE {
                            a[p][r] -= slope * w;
                        }
                    }
                }
            }
            if !solve_dense(&mut a, &mut rhs, k) {
                return None;
            }
            let mut changed = false;
            for p in 0..k {
                let bounds = &self.bounds[p];
                if sides[p] == Side::Free || bounds.side(sides[p]).1 == 0.0 {
                    continue;
                }
                let raw = bounds.raw_load(&rhs);
                if !floored[p] && raw < 0.0 {
                    floored[p] = true;
                    changed = true;
                } else if floored[p] && raw > 0.0 {
                    return None;
                }
            }
            if !changed {
                return Some(rhs);
            }
        }
        None
    }

    /// Whether `x` satisfies every live row's law to `tol` of the largest impulse: a free
    /// row within its bounds, a row on its lower bound not approaching (`gamma >= 0`), on its
    /// upper bound not separating (`gamma <= 0`); the slack of a velocity is the prox
    /// residual's measure (`|gamma| / G_ii`). A row whose bounds coincide holds whatever its
    /// velocity.
    fn satisfies_laws(
        &self,
        sides: &[Side; DIRECT_MAX_ROWS],
        x: &[f64; DIRECT_MAX_ROWS],
        tol: f64,
    ) -> bool {
        let k = self.count;
        let size = super::largest(&x[..k]);
        let near = tol * size;
        (0..k).all(|p| {
            let (lo, hi) = self.bounds[p].at(x);
            match sides[p] {
                Side::Free => x[p] >= lo - near && x[p] <= hi + near,
                _ if lo == hi => true,
                side => {
                    let gamma = self.b[p] + (0..k).map(|q| self.g[p][q] * x[q]).sum::<f64>();
                    let slack = near * self.g[p][p];
                    if side == Side::Lo {
                        gamma >= -slack
                    } else {
                        gamma <= slack
                    }
                }
            }
        })
    }

    /// Puts every impulse within `tol` (of the largest) of a bound exactly on it, in row
    /// order (a coupled row's bounds at the impulses so far), as the prox solve does, so
    /// that "strictly inside" reads the same after either solve.
    fn snap_to_bounds(&self, x: &mut [f64; DIRECT_MAX_ROWS], tol: f64) {
        let k = self.count;
        let near = tol * super::largest(&x[..k]);
        for p in 0..k {
            let (lo, hi) = self.bounds[p].at(x);
            if (x[p] - hi).abs() <= near {
                x[p] = hi;
            } else if (x[p] - lo).abs() <= near {
                x[p] = lo;
            }
        }
    }

    /// The side the relative velocity `rate` at the end of the last step points to: a
    /// negative one to the upper bound (to a free row where that bound is infinite: a
    /// unilateral contact closing), a positive one to the lower, an exact zero (a held
    /// row) to a free row.
    fn guess(&self, p: usize, rate: f64) -> Side {
        if rate < 0.0 && self.bounds[p].hi.is_finite() {
            Side::Hi
        } else if rate > 0.0 {
            Side::Lo
        } else {
            Side::Free
        }
    }
}

/// The active set of number `code` (base 3, row 0 first).
fn sides_of(mut code: usize, k: usize) -> [Side; DIRECT_MAX_ROWS] {
    let mut sides = [Side::Free; DIRECT_MAX_ROWS];
    for side in sides.iter_mut().take(k) {
        *side = SIDES[code % 3];
        code /= 3;
    }
    sides
}

/// The number of the active set `sides`.
fn code_of(sides: &[Side; DIRECT_MAX_ROWS], k: usize) -> usize {
    sides[..k].iter().rev().fold(0, |c, s| {
        3 * c + SIDES.iter().position(|x| x == s).expect("a side")
    })
}

impl<const N: usize> ProxSolver<N> {
    /// Solves `gamma = b + G lambda` with every row's law exactly, for problems of at most
    /// [`DIRECT_MAX_ROWS`] live interval or coupled rows. `previous_rates` are the rows'
    /// relative velocities at the end of the last step (the first guess of the active set,
    /// [`Live::guess`]). The law holds to `max(tol, 1e-11)` of the largest impulse, and
    /// impulses that close to a bound are put on it.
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
        let live = Live::gather(sets, b, &self.g)?;
        let k = live.count;
        let mut guess = [Side::Free; DIRECT_MAX_ROWS];
        for (p, side) in guess.iter_mut().enumerate().take(k) {
            *side = live.guess(p, previous_rates[live.rows[p]]);
        }
        let first = code_of(&guess, k);
        let total = 3usize.pow(k as u32);
        // The guess, then each set one row away from it, then all the rest.
        let neighbours = (0..k).flat_map(|p| {
            SIDES
                .iter()
                .filter(move |&&s| s != guess[p])
                .map(move |&s| {
                    let mut sides = guess;
                    sides[p] = s;
                    code_of(&sides, k)
                })
        });
        let near_first = std::iter::once(first).chain(neighbours);
        let is_near = |c: usize| {
            let sides = sides_of(c, k);
            (0..k).filter(|&p| sides[p] != guess[p]).count() <= 1
        };
        let rest = (0..total).filter(|&c| !is_near(c));
        for code in near_first.chain(rest) {
            let sides = sides_of(code, k);
            let Some(mut x) = live.candidate(&sides) else {
                continue;
            };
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
        None
    }
}

#[cfg(test)]
mod tests;
