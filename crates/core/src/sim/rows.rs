//! The set-valued rows' geometry for a step: their directions `W` (one column each), `M^-1 W`
//! and the Delassus matrix `G = W^T M^-1 W` with its solver. Formed once from the model;
//! a step whose rows point elsewhere (the cutting row in layered rock, where its direction
//! follows the rock under the bit; the contact row at the depth-of-cut limit, turned to the
//! rock's normal) replaces those columns on a copy, which updates `G`'s row and column.

use crate::model::coordinates::{dot, Coords};
use crate::model::string::{ContactDirections, StringModel, N_CONTACTS};
use crate::solver::ProxSolver;

/// The rows' directions, `M^-1 W` and the solver of `G`.
#[derive(Debug, Clone)]
pub(crate) struct RowGeometry {
    /// Directions, one column per row.
    pub(crate) w: ContactDirections,
    /// `M^-1 W`.
    pub(crate) mass_inv_w: ContactDirections,
    /// The solver of `G = W^T M^-1 W`.
    pub(crate) solver: ProxSolver<N_CONTACTS>,
}

impl RowGeometry {
    /// The geometry of the model's directions.
    pub(crate) fn new(m: &StringModel) -> Self {
        let w = m.directions;
        let mass_inv_w = m.mass_inv * w;
        RowGeometry {
            w,
            mass_inv_w,
            solver: ProxSolver::new(w.transpose() * mass_inv_w),
        }
    }

    /// Replaces column `j` by `column` (the locked regulator's row of it kept zero by the
    /// caller), with `G`'s row and column `j`.
    pub(crate) fn set_column(&mut self, m: &StringModel, j: usize, column: Coords) {
        self.w.set_column(j, &column);
        let image = m.mass_inv * column;
        self.mass_inv_w.set_column(j, &image);
        let mut g = self.solver.g;
        for i in 0..N_CONTACTS {
            let x = dot(&self.w.column(i), &image);
            g[(i, j)] = x;
            g[(j, i)] = x;
        }
        self.solver = ProxSolver::new(g);
    }

    /// The rows' relative velocities `W^T v`.
    #[inline]
    pub(crate) fn rates(&self, v: &Coords) -> [f64; N_CONTACTS] {
        (self.w.transpose() * v).into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::string::*;
    use crate::model::Params;

    #[test]
    fn a_replaced_column_gives_the_delassus_matrix_of_the_new_directions() {
        let mut p = Params::default();
        p.well.inclination = 0.5;
        let m = StringModel::new(&p).unwrap();
        let mut geometry = RowGeometry::new(&m);
        let mut column = Coords::zeros();
        (column[BIT_AXIAL], column[BIT_ANGLE]) = (-1.0, 0.37);
        geometry.set_column(&m, ROW_CONTACT, column);
        let mut w = m.directions;
        w.set_column(ROW_CONTACT, &column);
        let g = w.transpose() * m.mass_inv * w;
        let scale = g.abs().max();
        assert!((geometry.solver.g - g).abs().max() <= 1e-15 * scale);
        assert!((geometry.mass_inv_w - m.mass_inv * w).abs().max() <= 1e-15 * scale);
    }
}
