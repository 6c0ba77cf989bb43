//! A small dense linear solve on the stack (Gaussian elimination with partial pivoting),
//! for the exact active-set solves.

/// Pivots smaller than this, relative to the largest entry of the matrix, count as zero in
/// [`solve_dense`]: an active set whose equations are dependent (a stuck bit whose cutting,
/// contact and friction rows all hold, three rows on two velocities) is singular in exact
/// arithmetic but leaves a pivot of round-off size, whose "solution" is noise.
const SINGULAR_PIVOT: f64 = 1e-12;

/// Solves the leading `n x n` block of `a x = rhs` in place (`rhs` becomes `x`) by
/// Gaussian elimination with partial pivoting; false if the block is singular (a pivot
/// below [`SINGULAR_PIVOT`] of its largest entry) or the result not finite.
pub(super) fn solve_dense<const K: usize>(
    a: &mut [[f64; K]; K],
    rhs: &mut [f64; K],
    n: usize,
) -> bool {
    solve_dense_with(a, rhs, n, SINGULAR_PIVOT)
}

/// [`solve_dense`] with pivots below `min_pivot` of the largest entry counted as zero (0:
/// only exact zeros; a regularized system, as the polish's, is solvable by construction).
/// On the stack: nothing allocated. (Indexed loops: a row update reads another row of the
/// same array.)
///
/// With `min_pivot` 0 the largest entry is not needed, and the scan for it (a fifth of the
/// polish's solve, measured) is skipped: an infinite entry then fails as an infinite pivot
/// or a non-finite result, and the polish keeps no result its residual check rejects.
/// Zero entries below a pivot (the identity rows of the bounds) cost no division, and a
/// pivot already in place no swap; neither changes a bit of the result.
#[allow(clippy::needless_range_loop)]
pub(super) fn solve_dense_with<const K: usize>(
    a: &mut [[f64; K]; K],
    rhs: &mut [f64; K],
    n: usize,
    min_pivot: f64,
) -> bool {
    let mut tiny = 0.0;
    if min_pivot > 0.0 {
        let mut largest: f64 = 0.0;
        for row in a.iter().take(n) {
            for x in &row[..n] {
                largest = largest.max(x.abs());
            }
        }
        if !largest.is_finite() {
            return false;
        }
        tiny = min_pivot * largest;
    }
    for col in 0..n {
        let mut pivot = col;
        for row in col + 1..n {
            if a[row][col].abs() > a[pivot][col].abs() {
                pivot = row;
            }
        }
        let size = a[pivot][col].abs();
        // Not below `tiny`, not NaN, not infinite.
        let usable = size > tiny && size < f64::INFINITY;
        if !usable {
            return false;
        }
        if pivot != col {
            a.swap(col, pivot);
            rhs.swap(col, pivot);
        }
        for row in col + 1..n {
            let below = a[row][col];
            if below == 0.0 {
                continue;
            }
            let f = below / a[col][col];
            if f != 0.0 {
                // Column `col` of the rows below is read no more: not updated.
                let (above, rest) = a.split_at_mut(row);
                let pivot_row = &above[col][col + 1..n];
                for (x, p) in rest[0][col + 1..n].iter_mut().zip(pivot_row) {
                    *x -= f * p;
                }
                rhs[row] -= f * rhs[col];
            }
        }
    }
    for col in (0..n).rev() {
        let mut x = rhs[col];
        for (entry, known) in a[col][col + 1..n].iter().zip(&rhs[col + 1..n]) {
            x -= entry * known;
        }
        rhs[col] = x / a[col][col];
    }
    rhs[..n].iter().all(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_regular_system_and_refuses_a_dependent_one() {
        let mut a = [[2.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 4.0]];
        let mut rhs = [3.0, 5.0, 5.0];
        assert!(solve_dense(&mut a, &mut rhs, 3));
        for (x, want) in rhs.iter().zip([1.0, 1.0, 1.0]) {
            assert!((x - want).abs() < 1e-15);
        }
        // Rows 0 + 1 = row 2 up to round-off: dependent.
        let third = 0.1 + 0.2;
        let mut a = [[0.1, 1.0, 0.0], [0.2, 0.0, 1.0], [third, 1.0, 1.0]];
        let mut rhs = [1.0, 1.0, 2.0];
        assert!(!solve_dense(&mut a, &mut rhs, 3));
    }
}
