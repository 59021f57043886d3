//! A dense linear system of at most 4 unknowns, solved in place (mDBC's corrected interpolation:
//! 3 unknowns in 2D, 4 in 3D).

use sph_kernels::Real;

/// Solves `A x = b` for the leading `n x n` block (`n <= 4`) by Gaussian elimination with partial
/// pivoting. Returns `det A` and, when `|det A| > 0` and the solution is finite, `x`.
pub fn solve<R: Real>(mut a: [[R; 4]; 4], mut b: [R; 4], n: usize) -> (R, Option<[R; 4]>) {
    debug_assert!(n <= 4);
    let mut det = R::ONE;
    for col in 0..n {
        // pivot: the largest entry of the column at or below the diagonal
        let mut piv = col;
        for row in col + 1..n {
            if a[row][col].abs() > a[piv][col].abs() {
                piv = row;
            }
        }
        if a[piv][col] == R::ZERO {
            return (R::ZERO, None);
        }
        if piv != col {
            a.swap(piv, col);
            b.swap(piv, col);
            det = -det;
        }
        let d = a[col][col];
        det *= d;
        let inv = R::ONE / d;
        let (pivot_row, pivot_b) = (a[col], b[col]);
        for (row_a, row_b) in a[col + 1..n].iter_mut().zip(b[col + 1..n].iter_mut()) {
            let f = row_a[col] * inv;
            if f != R::ZERO {
                for (x, &p) in row_a[col..n].iter_mut().zip(&pivot_row[col..n]) {
                    *x -= f * p;
                }
                *row_b -= f * pivot_b;
            }
        }
    }
    let mut x = [R::ZERO; 4];
    for row in (0..n).rev() {
        let mut s = b[row];
        for (&a_rk, &x_k) in a[row][row + 1..n].iter().zip(&x[row + 1..n]) {
            s -= a_rk * x_k;
        }
        x[row] = s / a[row][row];
    }
    if x[..n].iter().all(|v| v.is_finite()) {
        (det, Some(x))
    } else {
        (det, None)
    }
}

/// The inverse of the leading `n x n` block (`n <= 4`), column by column with [`solve`]; `None`
/// when the block is singular or the inverse is not finite.
pub fn inverse<R: Real>(a: [[R; 4]; 4], n: usize) -> Option<[[R; 4]; 4]> {
    let mut inv = [[R::ZERO; 4]; 4];
    for col in 0..n {
        let mut e = [R::ZERO; 4];
        e[col] = R::ONE;
        let x = solve(a, e, n).1?;
        for (row, &v) in inv.iter_mut().zip(&x).take(n) {
            row[col] = v;
        }
    }
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::{inverse, solve};

    #[test]
    fn inverse_times_matrix_is_the_identity() {
        let a = [
            [2.0, 1.0, 0.0, 0.5],
            [1.0, 3.0, 1.0, 0.0],
            [0.0, 1.0, 4.0, 1.0],
            [0.5, 0.0, 1.0, 5.0],
        ];
        for n in [3, 4] {
            let inv = inverse(a, n).unwrap();
            for (i, row) in a.iter().enumerate().take(n) {
                let product = (0..n).map(|j| (0..n).map(|k| row[k] * inv[k][j]).sum::<f64>());
                for (j, s) in product.enumerate() {
                    let want = if i == j { 1.0 } else { 0.0 };
                    assert!((s - want).abs() < 1e-14, "n = {n}: ({i}, {j}) = {s}");
                }
            }
        }
        let singular = [[1.0, 2.0, 0.0, 0.0], [2.0, 4.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
        assert!(inverse(singular, 2).is_none());
    }

    #[test]
    fn solves_a_3x3_and_reports_its_determinant() {
        // A = [[2, 1, 0], [1, 3, 1], [0, 1, 4]], det = 2 (12 - 1) - 1 (4 - 0) = 18
        let a = [
            [2.0, 1.0, 0.0, 0.0],
            [1.0, 3.0, 1.0, 0.0],
            [0.0, 1.0, 4.0, 0.0],
            [0.0; 4],
        ];
        let x_true = [1.0, -2.0, 3.0];
        let b = [0.0, 1.0 * 1.0 - 6.0 + 3.0, -2.0 + 12.0, 0.0];
        let (det, x) = solve(a, b, 3);
        assert!((det - 18.0f64).abs() < 1e-12);
        let x = x.unwrap();
        for k in 0..3 {
            assert!((x[k] - x_true[k]).abs() < 1e-12, "{x:?}");
        }
    }

    #[test]
    fn pivoting_and_singular_matrices() {
        // a zero leading entry needs a row swap; det = -(1 * 1) = -1 for [[0, 1], [1, 0]]
        let a = [[0.0, 1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
        let (det, x) = solve(a, [2.0, 3.0, 0.0, 0.0], 2);
        assert_eq!(det, -1.0);
        assert_eq!(x.unwrap()[..2], [3.0, 2.0]);
        let singular = [[1.0, 2.0, 0.0, 0.0], [2.0, 4.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
        let (det, x) = solve(singular, [1.0, 1.0, 0.0, 0.0], 2);
        assert_eq!(det, 0.0);
        assert!(x.is_none());
    }
}
