//! The admissible sets of the set-valued laws' rows and the projections onto them: what
//! the proximal-point equations `Lambda = prox_C(Lambda - r gamma)` project onto.

/// What a coupled row's bounds grow with: `max(0, w_0 Lambda_r0 + w_1 Lambda_r1 + offset)`,
/// a non-negative combination of (at most two) other rows' impulses. A friction row's
/// normal load is one row (`w_0 = 1`, the rest zero); the bit's friction counts the weight
/// its wear flats carry beyond the cutters' share (two rows and a negative offset).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Load {
    /// The rows the load is formed from (a row of weight 0 is not read).
    pub rows: [usize; 2],
    /// Their weights.
    pub weights: [f64; 2],
    /// Constant part (before the floor at zero).
    pub offset: f64,
}

impl Load {
    /// The load of one row's impulse (`Lambda_row`, floored at zero).
    pub const fn of(row: usize) -> Load {
        Load {
            rows: [row, row],
            weights: [1.0, 0.0],
            offset: 0.0,
        }
    }

    /// The combination before its floor: `w_0 Lambda_r0 + w_1 Lambda_r1 + offset`.
    #[inline]
    pub fn raw(&self, lambda: &[f64]) -> f64 {
        let mut x = self.offset + self.weights[0] * lambda[self.rows[0]];
        if self.weights[1] != 0.0 {
            x += self.weights[1] * lambda[self.rows[1]];
        }
        x
    }

    /// The load `max(0, raw)`.
    #[inline]
    pub fn value(&self, lambda: &[f64]) -> f64 {
        let x = self.raw(lambda);
        if x > 0.0 {
            x
        } else {
            0.0
        }
    }
}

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
    /// An interval whose bounds move with a [`Load`] formed from other rows' impulses:
    /// `lo + lo_slope L <= Lambda <= hi + hi_slope L`, `L = load(Lambda)`. Coulomb friction
    /// on a normal row is `lo = hi = 0`, `lo_slope = -beta`, `hi_slope = beta`.
    Coupled {
        /// What the bounds grow with.
        load: Load,
        /// Constant part of the lower bound.
        lo: f64,
        /// Lower bound per unit load.
        lo_slope: f64,
        /// Constant part of the upper bound (may be infinite).
        hi: f64,
        /// Upper bound per unit load.
        hi_slope: f64,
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
    /// Coulomb friction of coefficient `beta` on the normal row `normal`, its bounds offset
    /// by `lo_offset` and `hi_offset`: `lo_offset - beta Lambda_n <= Lambda <= hi_offset +
    /// beta Lambda_n`.
    pub const fn friction(normal: usize, beta: f64, lo_offset: f64, hi_offset: f64) -> RowSet {
        RowSet::Coupled {
            load: Load::of(normal),
            lo: lo_offset,
            lo_slope: -beta,
            hi: hi_offset,
            hi_slope: beta,
        }
    }

    /// The current bounds of a scalar row (a coupled row's moving with its load); `None`
    /// for discs and inactive rows.
    #[inline]
    pub fn bounds(&self, lambda: &[f64]) -> Option<(f64, f64)> {
        match *self {
            RowSet::Interval { lo, hi } => Some((lo, hi)),
            RowSet::Coupled {
                load,
                lo,
                lo_slope,
                hi,
                hi_slope,
            } => {
                let l = load.value(lambda);
                Some((lo + lo_slope * l, hi + hi_slope * l))
            }
            _ => None,
        }
    }

    /// Whether the row is a scalar one (an interval, coupled or not).
    #[inline]
    pub fn is_scalar(&self) -> bool {
        matches!(self, RowSet::Interval { .. } | RowSet::Coupled { .. })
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn projections() {
        assert_eq!(project_interval(5.0, 0.0, 1.0), 1.0);
        assert_eq!(project_interval(-5.0, 0.0, f64::INFINITY), 0.0);
        assert_eq!(project_interval(0.5, 0.0, 1.0), 0.5);
        assert_eq!(project_disc(3.0, 4.0, 10.0), (3.0, 4.0));
        let (x, y) = project_disc(3.0, 4.0, 1.0);
        assert!((x - 0.6).abs() < 1e-15 && (y - 0.8).abs() < 1e-15);
    }

    #[test]
    fn a_coupled_rows_bounds_follow_its_floored_load() {
        // Friction on what rows 0 and 1 carry beyond 3: bound 0.5 max(0, x0 + 2 x1 - 3).
        let set = RowSet::Coupled {
            load: Load {
                rows: [0, 1],
                weights: [1.0, 2.0],
                offset: -3.0,
            },
            lo: 0.0,
            lo_slope: -0.5,
            hi: 0.0,
            hi_slope: 0.5,
        };
        assert_eq!(set.bounds(&[1.0, 0.5, 0.0]), Some((0.0, 0.0)));
        assert_eq!(set.bounds(&[2.0, 1.5, 0.0]), Some((-1.0, 1.0)));
        let f = RowSet::friction(2, 0.25, 0.0, 1.0);
        assert_eq!(f.bounds(&[0.0, 0.0, 4.0]), Some((-1.0, 2.0)));
    }
}
