//! The first guess (`first_guess`) where it puts the interval row and the row coupled on
//! it on their upper bounds and the third row (if any) free: the bit cutting while it
//! turns, on its regulator stop or off it, most steps of a limit cycle. Both impulses are
//! known before solving, so the guess is written out on those sides, and a caller learns
//! the placement ([`Placed`]) to skip what it decides.

use super::super::active_set::Side;
use super::Layout;

/// Where a first guess that held placed rows 0 and 1 (the interval row and the row
/// coupled on it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placed {
    /// Both exactly on their upper bounds (`hi[0]`, and `hi[1] + beta hi[0]`).
    UpperBounds,
    /// Any other way.
    Other,
}

impl<const K: usize> Layout<K> {
    /// [`Layout::solve_on`] where rows 0 and 1 are on their upper bounds and row 2 (if
    /// `K = 3`) is free, written out: the same operations as the general body on those
    /// sides, less the snap of rows 0 and 1, which leaves them as they are. Row 0's
    /// impulse is its bound `hi[0]` and row 1's is its bound at that impulse, the same sum
    /// `hi[1] + beta x_0` that `bounds` forms, so `|x_p - hi_p|` is zero: the snap puts
    /// each on that bound (its own bits) where `near >= 0`, and touches neither where
    /// `near` is NaN (no comparison with it holds).
    #[inline(always)]
    pub(super) fn solve_on_upper_bounds<const N: usize>(
        &self,
        lambda: &mut [f64; N],
        tol: f64,
    ) -> bool {
        let mut sides = [Side::Hi; K];
        let mut x = [0.0; K];
        x[0] = self.hi[0];
        // `candidate`'s constant of row 1: its offset, the slope times row 0's folded in.
        x[1] = self.hi[1];
        x[1] += self.beta * x[0];
        if K == 3 {
            sides[2] = Side::Free;
            // `candidate`'s one free equation, `G_22 x_2 = -b_2 - G_20 x_0 - G_21 x_1`, and
            // `solve_leading` on it. (Its matrix entry is `0.0 + G_22` there: that differs
            // from `G_22` only for `-0.0`, declined as zero either way.)
            let g = &self.g[2];
            let mut r = -self.b[2];
            r -= g[0] * x[0];
            r -= g[1] * x[1];
            let a = g[2];
            if a == 0.0 || !a.is_finite() {
                return false;
            }
            x[2] = r / a;
        }
        if !x.iter().all(|v| v.is_finite()) || !self.satisfies_laws(&sides, &x, tol) {
            return false;
        }
        if K == 3 {
            // `snap_onto_bounds` on row 2 alone.
            let near = tol * x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let (lo, hi) = (self.lo[2], self.hi[2]);
            if (x[2] - hi).abs() <= near {
                x[2] = hi;
            } else if (x[2] - lo).abs() <= near {
                x[2] = lo;
            }
        }
        *lambda = [0.0; N];
        for p in 0..K {
            lambda[self.rows[p]] = x[p];
        }
        true
    }
}
