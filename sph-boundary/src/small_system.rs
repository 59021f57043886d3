//! A dense linear system of at most 4 unknowns, solved in place (mDBC's corrected interpolation:
//! 3 unknowns in 2D, 4 in 3D).

use sph_kernels::Real;

/// A 4 x 4 matrix, rows first, of which a leading block is used.
type Matrix4<R> = [[R; 4]; 4];

/// Solves `A x = b` for the leading `n x n` block (`n <= 4`) by Gaussian elimination with partial
/// pivoting. Returns `det A` and, when `|det A| > 0` and the solution is finite, `x`.
pub fn solve<R: Real>(a: [[R; 4]; 4], b: [R; 4], n: usize) -> (R, Option<[R; 4]>) {
    let (det, [x]) = solve_columns(a, [b], n);
    (det, x)
}

/// [`solve`] and the inverse from one elimination: `(det A, x, A^-1)`, the same numbers as
/// [`solve`] with `b` and with each unit vector (the row operations on `A` do not depend on the right-hand sides,
/// and each column gets the same ones), for the price of one factorisation instead of `n + 1`.
pub fn solve_and_invert<R: Real>(
    a: [[R; 4]; 4],
    b: [R; 4],
    n: usize,
) -> (R, Option<[R; 4]>, Option<Matrix4<R>>) {
    // `A^-1` is `None` when `A` is singular or one of its columns is not finite
    let mut cols = [[R::ZERO; 4]; 5];
    cols[0] = b;
    for (k, col) in cols[1..].iter_mut().enumerate() {
        col[k] = R::ONE;
    }
    let (det, x) = solve_columns(a, cols, n);
    let mut inv = [[R::ZERO; 4]; 4];
    for (k, col) in x[1..1 + n].iter().enumerate() {
        let col = match col {
            Some(c) => c,
            None => return (det, x[0], None),
        };
        for (row, &v) in inv.iter_mut().zip(col).take(n) {
            row[k] = v;
        }
    }
    (det, x[0], Some(inv))
}

/// Gaussian elimination with partial pivoting on the leading `n x n` block of `A`, applied to
/// `M` right-hand sides at once (`cols[c]` is the `c`-th). Returns `det A` and each solution that
/// is finite (all `None` when a pivot is zero).
fn solve_columns<R: Real, const M: usize>(
    mut a: [[R; 4]; 4],
    mut cols: [[R; 4]; M],
    n: usize,
) -> (R, [Option<[R; 4]>; M]) {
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
            return (R::ZERO, [None; M]);
        }
        if piv != col {
            a.swap(piv, col);
            for b in cols.iter_mut() {
                b.swap(piv, col);
            }
            det = -det;
        }
        let d = a[col][col];
        det *= d;
        let inv = R::ONE / d;
        let pivot_row = a[col];
        for row in col + 1..n {
            let f = a[row][col] * inv;
            if f != R::ZERO {
                for (x, &p) in a[row][col..n].iter_mut().zip(&pivot_row[col..n]) {
                    *x -= f * p;
                }
                for b in cols.iter_mut() {
                    let pivot_b = b[col];
                    b[row] -= f * pivot_b;
                }
            }
        }
    }
    let mut out = [None; M];
    for (b, o) in cols.iter().zip(out.iter_mut()) {
        let mut x = [R::ZERO; 4];
        for row in (0..n).rev() {
            let mut s = b[row];
            for (&a_rk, &x_k) in a[row][row + 1..n].iter().zip(&x[row + 1..n]) {
                s -= a_rk * x_k;
            }
            x[row] = s / a[row][row];
        }
        if x[..n].iter().all(|v| v.is_finite()) {
            *o = Some(x);
        }
    }
    (det, out)
}

#[cfg(test)]
mod tests {
    use super::{solve, solve_and_invert};

    #[test]
    fn inverse_times_matrix_is_the_identity() {
        let a = [
            [2.0, 1.0, 0.0, 0.5],
            [1.0, 3.0, 1.0, 0.0],
            [0.0, 1.0, 4.0, 1.0],
            [0.5, 0.0, 1.0, 5.0],
        ];
        for n in [3, 4] {
            let inv = solve_and_invert(a, [0.0; 4], n).2.unwrap();
            for (i, row) in a.iter().enumerate().take(n) {
                let product = (0..n).map(|j| (0..n).map(|k| row[k] * inv[k][j]).sum::<f64>());
                for (j, s) in product.enumerate() {
                    let want = if i == j { 1.0 } else { 0.0 };
                    assert!((s - want).abs() < 1e-14, "n = {n}: ({i}, {j}) = {s}");
                }
            }
        }
        let singular = [[1.0, 2.0, 0.0, 0.0], [2.0, 4.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
        assert!(solve_and_invert(singular, [0.0; 4], 2).2.is_none());
    }

    #[test]
    fn one_elimination_gives_the_same_numbers_as_separate_solves() {
        let a: [[f64; 4]; 4] = [
            [2.0, 1.0, 0.0, 0.5],
            [1.0, 3.0, 1.0, 0.0],
            [0.0, 1.0, 4.0, 1.0],
            [0.5, 0.0, 1.0, 5.0],
        ];
        let b: [f64; 4] = [1.0, -2.0, 0.25, 3.0];
        for n in [2, 3, 4] {
            let (det, x, inv) = solve_and_invert(a, b, n);
            let (det1, x1) = solve(a, b, n);
            assert_eq!(det.to_bits(), det1.to_bits());
            assert_eq!(x, x1);
            // each column of the inverse as its own solve, the way the inverse used to be built
            let inv = inv.unwrap();
            for k in 0..n {
                let mut e = [0.0; 4];
                e[k] = 1.0;
                let col = solve(a, e, n).1.unwrap();
                for row in 0..n {
                    assert_eq!(inv[row][k].to_bits(), col[row].to_bits(), "n {n} ({row}, {k})");
                }
            }
        }
        let singular = [[1.0, 2.0, 0.0, 0.0], [2.0, 4.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
        assert_eq!(solve_and_invert(singular, b, 2), (0.0, None, None));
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
