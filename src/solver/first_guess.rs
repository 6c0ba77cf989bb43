//! The direct solve's first guess for the problem the time step forms nearly every step:
//! an interval row, a row coupled on it (friction on a contact), and at most one more
//! interval row (a unilateral stop), every other row inactive. The guessed active set's
//! impulses, its law check and its snap onto the bounds are the same floating-point
//! operations, in the same order, as the general direct solve's (`active_set::Live`), on
//! two or three rows known at compile time: no rows to gather, no codes to decode, no
//! dependence to look up. Where the guess fails, the general solve runs as before, so the
//! result is the general solve's, bit for bit. The guess that puts the bit's two rows on
//! their upper bounds, most steps', is written out in `first_guess/upper_bounds.rs`.

use super::active_set::{laws_hold, snap_onto_bounds, solve_leading, Side};
use super::prox::{ProxSolver, POLISH_TOLERANCE};
use super::sets::RowSet;

/// The live rows of a problem in this layout: position 0 the interval row, 1 the row
/// coupled on it, 2 (if `K = 3`) the other interval row. A caller that knows its problem
/// has this layout builds it directly ([`Layout::new`]), without forming the row sets.
pub struct Layout<const K: usize> {
    /// Row index of each live row (increasing).
    rows: [usize; K],
    /// Constant parts of the bounds (interval bounds; the coupled row's offsets).
    lo: [f64; K],
    hi: [f64; K],
    /// The coupled row's bound per unit impulse of row 0.
    beta: f64,
    b: [f64; K],
    g: [[f64; K]; K],
}

/// The live rows of `sets` in this layout with two or three rows, or `None`.
enum Found {
    Two(Layout<2>),
    Three(Layout<3>),
    None,
}

/// Reads the layout off `sets`: the first live row an interval, the second coupled on it,
/// at most a third, an interval.
fn find<const N: usize>(solver: &ProxSolver<N>, sets: &[RowSet; N], b: &[f64; N]) -> Found {
    let mut rows = [0usize; 3];
    let mut k = 0;
    for (i, set) in sets.iter().enumerate() {
        if !matches!(set, RowSet::Inactive) {
            if k == 3 {
                return Found::None;
            }
            rows[k] = i;
            k += 1;
        }
    }
    let (lo0, hi0) = match sets.get(rows[0]) {
        Some(&RowSet::Interval { lo, hi }) if k >= 2 => (lo, hi),
        _ => return Found::None,
    };
    let (beta, lo1, hi1) = match sets[rows[1]] {
        RowSet::Coupled {
            normal,
            beta,
            lo_offset,
            hi_offset,
        } if normal == rows[0] => (beta, lo_offset, hi_offset),
        _ => return Found::None,
    };
    if k == 2 {
        let rows = [rows[0], rows[1]];
        return Found::Two(Layout::new(
            solver,
            rows,
            [lo0, lo1],
            [hi0, hi1],
            beta,
            rows.map(|r| b[r]),
        ));
    }
    match sets[rows[2]] {
        RowSet::Interval { lo, hi } => Found::Three(Layout::new(
            solver,
            rows,
            [lo0, lo1, lo],
            [hi0, hi1, hi],
            beta,
            rows.map(|r| b[r]),
        )),
        _ => Found::None,
    }
}

impl<const K: usize> Layout<K> {
    /// The problem on `rows` (increasing; the rest inactive) of `solver`'s `G`: row
    /// `rows[0]` the interval `[lo[0], hi[0]]`, row `rows[1]` coupled on it
    /// (`lo[1] - beta Lambda_0 <= Lambda_1 <= hi[1] + beta Lambda_0`), row `rows[2]` (if
    /// `K = 3`) the interval `[lo[2], hi[2]]`; `b` their part of `gamma = b + G lambda`.
    #[inline(always)]
    pub fn new<const N: usize>(
        solver: &ProxSolver<N>,
        rows: [usize; K],
        lo: [f64; K],
        hi: [f64; K],
        beta: f64,
        b: [f64; K],
    ) -> Self {
        let mut g = [[0.0; K]; K];
        for p in 0..K {
            for q in 0..K {
                g[p][q] = solver.g[(rows[p], rows[q])];
            }
        }
        Layout {
            rows,
            lo,
            hi,
            beta,
            b,
            g,
        }
    }

    /// [`ProxSolver::solve_direct`]'s first guess alone: `previous_rates` the live rows'
    /// relative velocities at the end of the last step, `tol` as there. True if the
    /// guessed active set satisfies every law: then `lambda` holds what `solve_direct`
    /// gives, bit for bit (every other row zero). False (lambda untouched) if not: then
    /// the general solve decides.
    #[inline(always)]
    pub fn solve_first_guess<const N: usize>(
        &self,
        lambda: &mut [f64; N],
        tol: f64,
        previous_rates: &[f64; K],
    ) -> bool {
        self.solve_placing(lambda, tol.max(POLISH_TOLERANCE), previous_rates)
            .is_some()
    }

    /// [`Layout::solve_first_guess`], and where it held, how it placed rows 0 and 1: a
    /// caller may then skip what that placement decides (rows on their upper bounds are
    /// not strictly inside).
    #[inline(always)]
    pub fn solve_first_guess_placing<const N: usize>(
        &self,
        lambda: &mut [f64; N],
        tol: f64,
        previous_rates: &[f64; K],
    ) -> Option<Placed> {
        self.solve_placing(lambda, tol.max(POLISH_TOLERANCE), previous_rates)
    }

    /// The bounds of live row `p` at the live impulses `x` (`Live::bounds`).
    #[inline(always)]
    fn bounds(&self, p: usize, x: &[f64; K]) -> (f64, f64) {
        if p == 1 {
            let bound = self.beta * x[0];
            (self.lo[1] - bound, self.hi[1] + bound)
        } else {
            (self.lo[p], self.hi[p])
        }
    }

    /// The active set the previous rates point to (as `ProxSolver::solve_direct` guesses).
    #[inline(always)]
    fn guess(&self, previous_rates: &[f64; K]) -> [Side; K] {
        let mut sides = [Side::Free; K];
        for p in 0..K {
            let rate = previous_rates[p];
            let unbounded = p != 1 && self.hi[p] == f64::INFINITY;
            sides[p] = if rate < 0.0 && !unbounded {
                Side::Hi
            } else if rate > 0.0 {
                Side::Lo
            } else {
                Side::Free
            };
        }
        sides
    }

    /// `Live::candidate` on this layout.
    #[inline(always)]
    fn candidate(&self, sides: &[Side; K]) -> Option<[f64; K]> {
        let mut constant = [0.0; K];
        for p in 0..K {
            let upper = match sides[p] {
                Side::Free => continue,
                Side::Hi => true,
                Side::Lo => false,
            };
            // An infinite bound (`Live::candidate` declines it here) leaves this row's
            // impulse non-finite below, so the final check declines it all the same.
            constant[p] = if upper { self.hi[p] } else { self.lo[p] };
        }
        // The coupled row on a bound moves with row 0: its slope where row 0 is free,
        // else folded into its constant.
        let mut slope = 0.0;
        let mut depends = false;
        if sides[1] != Side::Free {
            slope = if sides[1] == Side::Hi {
                self.beta
            } else {
                -self.beta
            };
            if sides[0] != Side::Free {
                constant[1] += slope * constant[0];
            } else {
                depends = true;
            }
        }
        const NONE: usize = usize::MAX;
        let mut unknown = [NONE; K];
        let mut free = [0usize; K];
        let mut nf = 0;
        for p in 0..K {
            if sides[p] == Side::Free {
                unknown[p] = nf;
                free[nf] = p;
                nf += 1;
            }
        }
        let mut a = [[0.0; K]; K];
        let mut rhs = [0.0; K];
        for e in 0..nf {
            let p = free[e];
            let g = &self.g[p];
            let mut r = -self.b[p];
            for q in 0..K {
                match unknown[q] {
                    NONE => {
                        r -= g[q] * constant[q];
                        if q == 1 && depends {
                            a[e][unknown[0]] += g[q] * slope;
                        }
                    }
                    u => a[e][u] += g[q],
                }
            }
            rhs[e] = r;
        }
        if !solve_leading(&mut a, &mut rhs, nf) {
            return None;
        }
        let mut x = [0.0; K];
        for e in 0..nf {
            x[free[e]] = rhs[e];
        }
        for p in 0..K {
            if sides[p] != Side::Free {
                x[p] = if p == 1 && depends {
                    constant[p] + slope * x[0]
                } else {
                    constant[p]
                };
            }
        }
        x.iter().all(|v| v.is_finite()).then_some(x)
    }

    /// [`laws_hold`] on this layout.
    #[inline(always)]
    fn satisfies_laws(&self, sides: &[Side; K], x: &[f64; K], tol: f64) -> bool {
        laws_hold(&self.b, &self.g, |p, x| self.bounds(p, x), sides, x, K, tol)
    }

    /// [`snap_onto_bounds`] on this layout.
    #[inline(always)]
    fn snap_to_bounds(&self, x: &mut [f64; K], tol: f64) {
        snap_onto_bounds(|p, x| self.bounds(p, x), x, K, tol);
    }

    /// The guessed active set's impulses into `lambda` (every other row zero) if they
    /// satisfy every law; false (lambda untouched) if not.
    #[inline(always)]
    fn solve<const N: usize>(
        &self,
        lambda: &mut [f64; N],
        tol: f64,
        previous_rates: &[f64; K],
    ) -> bool {
        self.solve_placing(lambda, tol, previous_rates).is_some()
    }

    /// [`Layout::solve`], and how it placed rows 0 and 1 where it held.
    #[inline(always)]
    fn solve_placing<const N: usize>(
        &self,
        lambda: &mut [f64; N],
        tol: f64,
        previous_rates: &[f64; K],
    ) -> Option<Placed> {
        let sides = self.guess(previous_rates);
        // Rows 0 and 1 on their upper bounds, row 2 (if any) free: the bit cutting while it
        // turns, most steps of a limit cycle.
        let upper = sides[0] == Side::Hi && sides[1] == Side::Hi;
        if upper && (K == 2 || sides[2] == Side::Free) {
            return self
                .solve_on_upper_bounds(lambda, tol)
                .then_some(Placed::UpperBounds);
        }
        self.solve_guessed(lambda, tol, &sides)
            .then_some(Placed::Other)
    }

    /// [`Layout::solve`] on the guessed active set `sides`.
    #[inline(always)]
    fn solve_guessed<const N: usize>(
        &self,
        lambda: &mut [f64; N],
        tol: f64,
        sides: &[Side; K],
    ) -> bool {
        let sides = *sides;
        // Which rows are free decides the elimination's whole shape; with it known at
        // compile time the general body below unrolls to straight-line code (no unknowns
        // to number, no rows to pick): the same operations, in the same order.
        let free = (0..K).fold(0u8, |m, p| m | ((sides[p] == Side::Free) as u8) << p);
        match free {
            0b000 => self.solve_on(&fixed_sides::<K, 0b000>(&sides), lambda, tol),
            0b001 => self.solve_on(&fixed_sides::<K, 0b001>(&sides), lambda, tol),
            0b010 => self.solve_on(&fixed_sides::<K, 0b010>(&sides), lambda, tol),
            0b011 => self.solve_on(&fixed_sides::<K, 0b011>(&sides), lambda, tol),
            0b100 => self.solve_on(&fixed_sides::<K, 0b100>(&sides), lambda, tol),
            0b101 => self.solve_on(&fixed_sides::<K, 0b101>(&sides), lambda, tol),
            0b110 => self.solve_on(&fixed_sides::<K, 0b110>(&sides), lambda, tol),
            _ => self.solve_on(&fixed_sides::<K, 0b111>(&sides), lambda, tol),
        }
    }

    /// [`Layout::solve`] on the active set `sides`.
    #[inline(always)]
    fn solve_on<const N: usize>(&self, sides: &[Side; K], lambda: &mut [f64; N], tol: f64) -> bool {
        let Some(mut x) = self.candidate(sides) else {
            return false;
        };
        if !self.satisfies_laws(sides, &x, tol) {
            return false;
        }
        self.snap_to_bounds(&mut x, tol);
        *lambda = [0.0; N];
        for p in 0..K {
            lambda[self.rows[p]] = x[p];
        }
        true
    }
}

/// `sides` rebuilt from `FREE`, the mask of its free rows (bit `p` for row `p`), and the
/// bound `sides` gives each other row: `sides` itself, with which rows are free now a
/// compile-time constant.
#[inline(always)]
fn fixed_sides<const K: usize, const FREE: u8>(sides: &[Side; K]) -> [Side; K] {
    let mut fixed = [Side::Free; K];
    for p in 0..K {
        fixed[p] = if FREE >> p & 1 == 1 {
            Side::Free
        } else if sides[p] == Side::Hi {
            Side::Hi
        } else {
            Side::Lo
        };
    }
    fixed
}

impl<const N: usize> ProxSolver<N> {
    /// The first guess of [`ProxSolver::solve_direct`] alone, where the problem has the
    /// layout of this file; true if it held (then `lambda` is what the general direct
    /// solve gives), false (lambda untouched) if the layout differs or the guess fails.
    pub(super) fn solve_first_guess(
        &self,
        b: &[f64; N],
        sets: &[RowSet; N],
        lambda: &mut [f64; N],
        tol: f64,
        previous_rates: &[f64; N],
    ) -> bool {
        match find(self, sets, b) {
            Found::Two(layout) => {
                layout.solve(lambda, tol, &layout.rows.map(|r| previous_rates[r]))
            }
            Found::Three(layout) => {
                layout.solve(lambda, tol, &layout.rows.map(|r| previous_rates[r]))
            }
            Found::None => false,
        }
    }
}

#[cfg(test)]
mod tests;
mod upper_bounds;

pub use upper_bounds::Placed;
