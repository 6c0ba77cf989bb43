//! The admissible sets of the set-valued laws' rows and the projections onto them: what
//! the proximal-point equations `Lambda = prox_C(Lambda - r gamma)` project onto.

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
    /// Friction-like interval whose bounds grow with another row's impulse `Lambda_n`:
    /// `lo_offset - beta Lambda_n <= Lambda <= hi_offset + beta Lambda_n`.
    Coupled {
        /// Row of the normal impulse.
        normal: usize,
        /// Friction coefficient (bound per unit normal impulse).
        beta: f64,
        /// Constant part of the lower bound.
        lo_offset: f64,
        /// Constant part of the upper bound.
        hi_offset: f64,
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
    /// The current bounds of a scalar row (a coupled row's move with its normal impulse);
    /// `None` for discs and inactive rows.
    #[inline]
    pub fn bounds(&self, lambda: &[f64]) -> Option<(f64, f64)> {
        match *self {
            RowSet::Interval { lo, hi } => Some((lo, hi)),
            RowSet::Coupled {
                normal,
                beta,
                lo_offset,
                hi_offset,
            } => {
                let bound = beta * lambda[normal];
                Some((lo_offset - bound, hi_offset + bound))
            }
            _ => None,
        }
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
}
