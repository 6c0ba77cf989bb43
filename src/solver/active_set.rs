//! The pieces of the direct solve (`direct`): a problem's live rows gathered once, the
//! impulses of one active set by elimination on its free rows, the complementarity check of
//! a candidate, and the snap onto bounds.

use super::sets::RowSet;

/// Live rows a direct solve takes at most (3^4 active sets).
pub const DIRECT_MAX_ROWS: usize = 4;

/// Where a row's impulse is held in an active set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Side {
    /// On its lower bound.
    Lo,
    /// On its upper bound.
    Hi,
    /// Strictly inside: its relative velocity is zero.
    Free,
}

impl Side {
    pub(super) fn from_digit(d: usize) -> Side {
        match d {
            0 => Side::Free,
            1 => Side::Hi,
            _ => Side::Lo,
        }
    }
    pub(super) fn digit(self) -> usize {
        match self {
            Side::Free => 0,
            Side::Hi => 1,
            Side::Lo => 2,
        }
    }
}

/// No row (a bound row's normal when it has none).
pub(super) const NONE: usize = usize::MAX;

/// The live rows of a problem, gathered once per solve: their indices, bounds and the
/// part of `b` and `G` they see.
pub(super) struct Live {
    pub(super) count: usize,
    /// Row index of each live row.
    pub(super) rows: [usize; DIRECT_MAX_ROWS],
    /// Constant parts of the bounds (an interval's bounds, a coupled row's offsets).
    pub(super) lo: [f64; DIRECT_MAX_ROWS],
    pub(super) hi: [f64; DIRECT_MAX_ROWS],
    /// A coupled row's bound per unit normal impulse (0 for an interval).
    pub(super) beta: [f64; DIRECT_MAX_ROWS],
    /// A coupled row's normal row, as a live position (`NONE` for an interval).
    pub(super) normal: [usize; DIRECT_MAX_ROWS],
    b: [f64; DIRECT_MAX_ROWS],
    g: [[f64; DIRECT_MAX_ROWS]; DIRECT_MAX_ROWS],
}

impl Live {
    /// No rows.
    pub(super) fn new() -> Live {
        Live {
            count: 0,
            rows: [0; DIRECT_MAX_ROWS],
            lo: [0.0; DIRECT_MAX_ROWS],
            hi: [0.0; DIRECT_MAX_ROWS],
            beta: [0.0; DIRECT_MAX_ROWS],
            normal: [NONE; DIRECT_MAX_ROWS],
            b: [0.0; DIRECT_MAX_ROWS],
            g: [[0.0; DIRECT_MAX_ROWS]; DIRECT_MAX_ROWS],
        }
    }

    /// Gathers the live rows of `sets` in place (the struct is a few hundred bytes: no
    /// copy out); false if a direct solve does not apply to them.
    pub(super) fn gather<const N: usize>(
        &mut self,
        sets: &[RowSet; N],
        b: &[f64; N],
        g: &nalgebra::SMatrix<f64, N, N>,
    ) -> bool {
        let live = self;
        let mut normals = [NONE; DIRECT_MAX_ROWS];
        for (i, set) in sets.iter().enumerate() {
            let p = live.count;
            match *set {
                RowSet::Inactive => continue,
                RowSet::Interval { lo, hi } if p < DIRECT_MAX_ROWS => {
                    live.lo[p] = lo;
                    live.hi[p] = hi;
                }
                RowSet::Coupled {
                    normal,
                    beta,
                    lo_offset,
                    hi_offset,
                } if p < DIRECT_MAX_ROWS => {
                    if !matches!(sets.get(normal), Some(RowSet::Interval { .. })) {
                        return false;
                    }
                    live.lo[p] = lo_offset;
                    live.hi[p] = hi_offset;
                    live.beta[p] = beta;
                    normals[p] = normal;
                }
                _ => return false,
            }
            live.rows[p] = i;
            live.b[p] = b[i];
            live.count += 1;
        }
        let k = live.count;
        for p in 0..k {
            if normals[p] != NONE {
                match live.rows[..k].iter().position(|&r| r == normals[p]) {
                    Some(n) => live.normal[p] = n,
                    None => return false,
                }
            }
            for q in 0..k {
                live.g[p][q] = g[(live.rows[p], live.rows[q])];
            }
        }
        true
    }

    /// The bounds of live row `p` at the live impulses `x`.
    #[inline]
    pub(super) fn bounds(&self, p: usize, x: &[f64; DIRECT_MAX_ROWS]) -> (f64, f64) {
        match self.normal[p] {
            NONE => (self.lo[p], self.hi[p]),
            n => {
                let bound = self.beta[p] * x[n];
                (self.lo[p] - bound, self.hi[p] + bound)
            }
        }
    }

    /// The impulses of one active set: bound rows on their bounds (a coupled row's moving
    /// with its normal impulse), free rows from `gamma_i = 0`, by elimination on the free
    /// rows. `None` for an infinite bound or a singular system.
    pub(super) fn candidate(
        &self,
        sides: &[Side; DIRECT_MAX_ROWS],
    ) -> Option<[f64; DIRECT_MAX_ROWS]> {
        let k = self.count;
        // Bound rows: x_p = constant_p + slope_p x_normal(p), the slope only where the
        // normal row is free (else folded into the constant).
        let mut constant = [0.0; DIRECT_MAX_ROWS];
        let mut slope = [0.0; DIRECT_MAX_ROWS];
        let mut depends = [NONE; DIRECT_MAX_ROWS];
        for p in 0..k {
            let upper = match sides[p] {
                Side::Free => continue,
                Side::Hi => true,
                Side::Lo => false,
            };
            constant[p] = if upper { self.hi[p] } else { self.lo[p] };
            if !constant[p].is_finite() {
                return None;
            }
            if self.normal[p] != NONE {
                slope[p] = if upper { self.beta[p] } else { -self.beta[p] };
                depends[p] = self.normal[p];
            }
        }
        for p in 0..k {
            let n = depends[p];
            if n != NONE && sides[n] != Side::Free {
                constant[p] += slope[p] * constant[n];
                depends[p] = NONE;
            }
        }
        // The free rows' equations sum_q G_pq x_q = -b_p, bound rows substituted; the
        // unknowns are numbered in live order.
        let mut unknown = [NONE; DIRECT_MAX_ROWS];
        let mut free = [0usize; DIRECT_MAX_ROWS];
        let mut nf = 0;
        for p in 0..k {
            if sides[p] == Side::Free {
                unknown[p] = nf;
                free[nf] = p;
                nf += 1;
            }
        }
        let mut a = [[0.0; DIRECT_MAX_ROWS]; DIRECT_MAX_ROWS];
        let mut rhs = [0.0; DIRECT_MAX_ROWS];
        for (e, &p) in free[..nf].iter().enumerate() {
            let g = &self.g[p];
            let mut r = -self.b[p];
            for q in 0..k {
                match unknown[q] {
                    NONE => {
                        r -= g[q] * constant[q];
                        if depends[q] != NONE {
                            a[e][unknown[depends[q]]] += g[q] * slope[q];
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
        let mut x = [0.0; DIRECT_MAX_ROWS];
        for (e, &p) in free[..nf].iter().enumerate() {
            x[p] = rhs[e];
        }
        for p in 0..k {
            if sides[p] != Side::Free {
                x[p] = match depends[p] {
                    NONE => constant[p],
                    n => constant[p] + slope[p] * x[n],
                };
            }
        }
        x[..k].iter().all(|v| v.is_finite()).then_some(x)
    }

    /// Whether `x` satisfies every live row's law ([`laws_hold`] on the live rows).
    pub(super) fn satisfies_laws(
        &self,
        sides: &[Side; DIRECT_MAX_ROWS],
        x: &[f64; DIRECT_MAX_ROWS],
        tol: f64,
    ) -> bool {
        let bounds = |p, x: &[f64; DIRECT_MAX_ROWS]| self.bounds(p, x);
        laws_hold(&self.b, &self.g, bounds, sides, x, self.count, tol)
    }

    /// Puts impulses near a bound on it ([`snap_onto_bounds`] on the live rows).
    pub(super) fn snap_to_bounds(&self, x: &mut [f64; DIRECT_MAX_ROWS], tol: f64) {
        let bounds = |p, x: &[f64; DIRECT_MAX_ROWS]| self.bounds(p, x);
        snap_onto_bounds(bounds, x, self.count, tol);
    }
}

/// Whether the impulses `x` of the leading `n` rows satisfy every row's law to `tol` of the
/// largest: a free row within its bounds, a row on its lower bound not approaching
/// (`gamma >= 0`), on its upper bound not separating (`gamma <= 0`); the prox residual's
/// measure (`|gamma| / G_ii`). A row whose bounds coincide holds whatever its velocity.
/// `bounds(p, x)` are row `p`'s bounds at `x`. One body for the general direct solve
/// ([`Live`], `n` its count) and the first guess's fixed layouts (`n = K`; inlined: the
/// step's hot path).
// Indexed loops: the sums keep the order of the prox solve's (row by row from `b`).
#[allow(clippy::needless_range_loop)]
#[inline(always)]
pub(super) fn laws_hold<const K: usize>(
    b: &[f64; K],
    g: &[[f64; K]; K],
    bounds: impl Fn(usize, &[f64; K]) -> (f64, f64),
    sides: &[Side; K],
    x: &[f64; K],
    n: usize,
    tol: f64,
) -> bool {
    let size = x[..n].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let near = tol * size;
    for p in 0..n {
        let (lo, hi) = bounds(p, x);
        let holds = match sides[p] {
            Side::Free => x[p] >= lo - near && x[p] <= hi + near,
            _ if lo == hi => true,
            side => {
                let mut gamma = b[p];
                for q in 0..n {
                    gamma += g[p][q] * x[q];
                }
                let slack = near * g[p][p];
                if side == Side::Lo {
                    gamma >= -slack
                } else {
                    gamma <= slack
                }
            }
        };
        if !holds {
            return false;
        }
    }
    true
}

/// Puts every impulse of the leading `n` rows within `tol` (of the largest) of a bound
/// exactly on it, in row order, as [`ProxSolver::solve`] does (a coupled row's bounds at
/// its normal's final impulse), so that "strictly inside" reads the same after either
/// solve. One body for [`Live`] and the first guess, as [`laws_hold`].
///
/// [`ProxSolver::solve`]: super::prox::ProxSolver::solve
#[inline(always)]
pub(super) fn snap_onto_bounds<const K: usize>(
    bounds: impl Fn(usize, &[f64; K]) -> (f64, f64),
    x: &mut [f64; K],
    n: usize,
    tol: f64,
) {
    let near = tol * x[..n].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for p in 0..n {
        let (lo, hi) = bounds(p, x);
        if (x[p] - hi).abs() <= near {
            x[p] = hi;
        } else if (x[p] - lo).abs() <= near {
            x[p] = lo;
        }
    }
}

/// Solves the leading `n x n` block of `a x = rhs` in place (Gaussian elimination with
/// partial pivoting); false if singular. One body for the general direct solve's
/// `DIRECT_MAX_ROWS` and the first guess's 2 or 3 rows (inlined: the first guess is the
/// step's hot path).
#[allow(clippy::needless_range_loop)]
#[inline(always)]
pub(super) fn solve_leading<const K: usize>(
    a: &mut [[f64; K]; K],
    rhs: &mut [f64; K],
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
