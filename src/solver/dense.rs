//! A small dense linear solve on the stack (Gaussian elimination with partial pivoting),
//! for the exact active-set solves.

/// Solves `a x = rhs` in place (`rhs` becomes `x`) by Gaussian elimination with partial
/// pivoting; false if `a` is singular. On the stack: nothing allocated. (Indexed loops: a
/// row update reads another row of the same array.)
#[allow(clippy::needless_range_loop)]
pub(super) fn solve_dense<const N: usize>(a: &mut [[f64; N]; N], rhs: &mut [f64; N]) -> bool {
    for col in 0..N {
        let pivot = (col..N)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .expect("a column has rows");
        if a[pivot][col] == 0.0 || !a[pivot][col].is_finite() {
            return false;
        }
        a.swap(col, pivot);
        rhs.swap(col, pivot);
        for row in col + 1..N {
            let f = a[row][col] / a[col][col];
            if f != 0.0 {
                for k in col..N {
                    a[row][k] -= f * a[col][k];
                }
                rhs[row] -= f * rhs[col];
            }
        }
    }
    for col in (0..N).rev() {
        let mut x = rhs[col];
        for k in col + 1..N {
            x -= a[col][k] * rhs[k];
        }
        rhs[col] = x / a[col][col];
    }
    true
}
