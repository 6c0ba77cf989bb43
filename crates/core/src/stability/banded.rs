//! Linear solves with the characteristic matrix `Delta(lambda)` in its band form.
//!
//! The distributed pipe's nodes couple only to their neighbours (and the last ones to the
//! collars), so with its coordinates renumbered along the string (reverse Cuthill-McKee on
//! the pattern of `M`, `C`, `K` and the cutting coupling) `Delta` is a band matrix of a few
//! diagonals. Gaussian elimination with partial pivoting inside the band then costs
//! `O(m b^2)` instead of the dense LU's `O(m^3)` (`b` the bandwidth): the root polishing of
//! [`super::system::polish`] at `N = 50` pipe elements went from most of a map's time to a
//! small share of it. Any pattern is solved exactly as a dense elimination with the same
//! pivots would (a full pattern is a band as wide as the matrix).

use super::system::LinearSystem;
use nalgebra::{Complex, DVector};

/// A renumbering of a system's coordinates and the band it gives.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// `order[i]`: the coordinate at position `i` of the band matrix.
    order: Vec<usize>,
    /// Diagonals below the main one.
    lower: usize,
    /// Diagonals above it.
    upper: usize,
}

impl Band {
    /// The reverse Cuthill-McKee numbering of `system`'s coupling pattern (every entry of
    /// `M`, `C`, `K` or `e g^T` that is not zero), and its bandwidths.
    pub fn of(system: &LinearSystem) -> Band {
        let m = system.dof();
        let coupled = |i: usize, j: usize| {
            system.mass[(i, j)] != 0.0
                || system.damping[(i, j)] != 0.0
                || system.stiffness[(i, j)] != 0.0
                || system.cut_force[i] * system.cut_gauge[j] != 0.0
        };
        let neighbours: Vec<Vec<usize>> = (0..m)
            .map(|i| {
                (0..m)
                    .filter(|&j| j != i && (coupled(i, j) || coupled(j, i)))
                    .collect()
            })
            .collect();
        let mut order = Vec::with_capacity(m);
        let mut placed = vec![false; m];
        while order.len() < m {
            // Each connected part from its least connected coordinate, breadth first,
            // neighbours by increasing degree.
            let start = (0..m)
                .filter(|&i| !placed[i])
                .min_by_key(|&i| (neighbours[i].len(), i))
                .expect("an unplaced coordinate");
            placed[start] = true;
            let mut head = order.len();
            order.push(start);
            while head < order.len() {
                let mut next: Vec<usize> = neighbours[order[head]]
                    .iter()
                    .copied()
                    .filter(|&j| !placed[j])
                    .collect();
                next.sort_by_key(|&j| (neighbours[j].len(), j));
                for j in next {
                    placed[j] = true;
                    order.push(j);
                }
                head += 1;
            }
        }
        order.reverse();
        let mut position = vec![0; m];
        for (p, &i) in order.iter().enumerate() {
            position[i] = p;
        }
        let (mut lower, mut upper) = (0, 0);
        for i in 0..m {
            for j in 0..m {
                if coupled(i, j) {
                    let (pi, pj) = (position[i], position[j]);
                    lower = lower.max(pi.saturating_sub(pj));
                    upper = upper.max(pj.saturating_sub(pi));
                }
            }
        }
        Band {
            order,
            lower,
            upper,
        }
    }

    /// The solution `x` of `Delta(lambda) x = rhs` (`None` at a zero pivot: `Delta` is
    /// singular to round-off), `Delta`'s entries formed only inside the band.
    pub fn solve_characteristic(
        &self,
        system: &LinearSystem,
        lambda: Complex<f64>,
        rhs: &DVector<Complex<f64>>,
    ) -> Option<DVector<Complex<f64>>> {
        let regenerative = Complex::new(1.0, 0.0) - (-lambda * system.delay).exp();
        let lambda2 = lambda * lambda;
        self.solve_with(
            |i, j| {
                lambda2 * system.mass[(i, j)]
                    + lambda * system.damping[(i, j)]
                    + system.stiffness[(i, j)]
                    + regenerative * (system.cut_force[i] * system.cut_gauge[j])
            },
            rhs,
        )
    }

    /// The solution of `a x = rhs` for the matrix of entries `entry(i, j)` (in the
    /// system's numbering), which has this band's pattern.
    fn solve_with(
        &self,
        entry: impl Fn(usize, usize) -> Complex<f64>,
        rhs: &DVector<Complex<f64>>,
    ) -> Option<DVector<Complex<f64>>> {
        let m = self.order.len();
        let (kl, width) = (self.lower, self.lower + self.upper);
        let o = &self.order;
        // Row i of the renumbered matrix from column i - kl to i + kl + ku (the upper part
        // grows by kl with the row swaps), at offsets 0..=2 kl + ku.
        let stride = kl + width + 1;
        let zero = Complex::new(0.0, 0.0);
        let mut band = vec![zero; m * stride];
        for i in 0..m {
            for j in i.saturating_sub(kl)..=(i + self.upper).min(m - 1) {
                band[i * stride + j + kl - i] = entry(o[i], o[j]);
            }
        }
        let at = |i: usize, j: usize| i * stride + j + kl - i;
        let mut y: Vec<Complex<f64>> = (0..m).map(|i| rhs[o[i]]).collect();
        for k in 0..m {
            let last_row = (k + kl).min(m - 1);
            let last_col = (k + width).min(m - 1);
            let p = (k..=last_row)
                .max_by(|&i, &j| band[at(i, k)].norm().total_cmp(&band[at(j, k)].norm()))
                .expect("a row");
            let pivot = band[at(p, k)];
            if pivot.norm() == 0.0 || !pivot.is_finite() {
                return None;
            }
            if p != k {
                for j in k..=last_col {
                    band.swap(at(k, j), at(p, j));
                }
                y.swap(k, p);
            }
            for i in k + 1..=last_row {
                let f = band[at(i, k)] / pivot;
                if f == zero {
                    continue;
                }
                for j in k + 1..=last_col {
                    let u = band[at(k, j)];
                    band[at(i, j)] -= f * u;
                }
                let yk = y[k];
                y[i] -= f * yk;
            }
        }
        for i in (0..m).rev() {
            let mut s = y[i];
            for j in i + 1..=(i + width).min(m - 1) {
                s -= band[at(i, j)] * y[j];
            }
            y[i] = s / band[at(i, i)];
        }
        let mut x = DVector::zeros(m);
        for (p, &i) in o.iter().enumerate() {
            x[i] = y[p];
        }
        x.iter().all(|v| v.is_finite()).then_some(x)
    }

    /// Diagonals below and above the main one.
    pub fn bandwidths(&self) -> (usize, usize) {
        (self.lower, self.upper)
    }
}
