//! Which of the contact rows' directions (columns of `W`) are the model's signed unit
//! vectors: the wear flat `-e_U`, the bit torque `-e_Phi` and the regulator stops `+-e_c`
//! as the string model builds them. Checked on `W` once at build time, so that the step
//! may read a row's relative velocity `(W^T v)_i` as the one component it is, and fall
//! back to the product wherever `W` is not that. Likewise the signs of `M^-1 W`'s
//! stabilizer columns, which decide the sign of a zero velocity change.

use crate::model::string::*;
use nalgebra::SMatrix;

/// Whether rows 0-3 of `W` are the known signed unit vectors (the stops' only where the
/// regulator is free: a locked one has zero stop columns and no live stop).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct UnitRows {
    /// The wear flat's column is `-e_U` and the bit torque's `-e_Phi`, exactly (every other
    /// entry `+0.0`).
    pub(super) bit: bool,
    /// The open stop's column is `+e_c` and the closed stop's `-e_c`, exactly.
    pub(super) stops: bool,
    /// Per component `k` of `v`: some stabilizer column (rows 4-7) of `M^-1 W` has a `+0.0`
    /// or positive entry in row `k`. Then `(M^-1 W lambda)_k` with those rows' impulses
    /// `+0.0` is never `-0.0`: a sum is `-0.0` only if every term is, and that column's
    /// term `c * (+0.0)` is `+0.0`.
    pub(super) plus_zero_change: [bool; 3],
}

/// Column `row` of `w` is `sign * e_axis`, exactly, every other entry `+0.0`.
fn is_unit(w: &ContactDirections, row: usize, axis: usize, sign: f64) -> bool {
    (0..3).all(|k| {
        let want = if k == axis { sign } else { 0.0 };
        w[(k, row)].to_bits() == want.to_bits()
    })
}

impl UnitRows {
    /// The unit rows of `w`, with `mass_inv_w = M^-1 w`.
    pub(super) fn of(w: &ContactDirections, mass_inv_w: &SMatrix<f64, 3, N_CONTACTS>) -> Self {
        let plus_zero = |k: usize| {
            (ROW_STAB_UPPER..N_CONTACTS).any(|j| {
                let c = mass_inv_w[(k, j)];
                c.is_finite() && c.is_sign_positive()
            })
        };
        UnitRows {
            plus_zero_change: [plus_zero(0), plus_zero(1), plus_zero(2)],
            bit: is_unit(w, ROW_WEARFLAT, BIT_AXIAL, -1.0)
                && is_unit(w, ROW_BIT_TORQUE, BIT_ANGLE, -1.0),
            stops: is_unit(w, ROW_STOP_OPEN, CONTRACTION, 1.0)
                && is_unit(w, ROW_STOP_CLOSED, CONTRACTION, -1.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;

    fn model(enabled: bool) -> StringModel {
        let mut p = Params::default();
        p.regulator.enabled = enabled;
        StringModel::new(&p).unwrap()
    }

    /// The string model's `W` is the known one, free and locked (the locked one's stop
    /// columns are zero); a perturbed column is not.
    #[test]
    fn the_models_bit_and_stop_columns_are_unit() {
        for enabled in [true, false] {
            let m = model(enabled);
            let rows = UnitRows::of(&m.directions, &(m.mass_inv * m.directions));
            assert!(rows.bit);
            assert_eq!(rows.stops, enabled);
        }
        let m = model(true);
        let mut w = m.directions;
        w[(BIT_ANGLE, ROW_WEARFLAT)] = 1e-3;
        assert!(!UnitRows::of(&w, &(m.mass_inv * w)).bit);
        let mut w = m.directions;
        w[(BIT_AXIAL, ROW_BIT_TORQUE)] = -0.0;
        assert!(!UnitRows::of(&w, &(m.mass_inv * w)).bit);
        let mut w = m.directions;
        w[(CONTRACTION, ROW_STOP_CLOSED)] = 1.0;
        assert!(!UnitRows::of(&w, &(m.mass_inv * w)).stops);
    }

    /// Where `plus_zero_change` holds, the full product `M^-1 W lambda` with the
    /// stabilizer rows' impulses `+0.0` and the others `-0.0` (every term a zero, the
    /// case most prone to a `-0.0`) is `+0.0`; in the locked model it holds for the
    /// contraction (its row of `M^-1 W` is zero).
    #[test]
    fn a_plus_zero_change_is_plus_zero() {
        for enabled in [true, false] {
            let m = model(enabled);
            let mass_inv_w = m.mass_inv * m.directions;
            let rows = UnitRows::of(&m.directions, &mass_inv_w);
            let mut lambda = SMatrix::<f64, N_CONTACTS, 1>::repeat(-0.0);
            for j in ROW_STAB_UPPER..N_CONTACTS {
                lambda[j] = 0.0;
            }
            let change = mass_inv_w * lambda;
            for k in 0..3 {
                if rows.plus_zero_change[k] {
                    assert_eq!(change[k].to_bits(), 0.0f64.to_bits(), "component {k}");
                }
            }
            if !enabled {
                assert!(rows.plus_zero_change[CONTRACTION]);
            }
        }
    }
}
