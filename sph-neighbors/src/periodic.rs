//! One periodic axis of the cell grid: the period `[lo, hi)`, its cells, wrapping a coordinate
//! into the period and the minimum image of a displacement.
//!
//! Along a periodic axis of period `L = hi - lo` the coordinates `x` and `x + k L` (any integer
//! `k`) are the same point. Of the displacements `x_a - x_b - k L` between two particles the one
//! used is the *minimum image*, the one of least magnitude, `|r| <= L / 2` (the minimum image
//! convention of molecular dynamics; Allen & Tildesley, *Computer Simulation of Liquids*, chapter
//! on periodic boundary conditions). With at least three cells per period, `L >= 3 cell_size`, so
//! at most one image of a particle lies within the support radius and that image is the minimum
//! one: the grid yields each neighbour once, with its minimum-image displacement.

use sph_kernels::Real;

use crate::GridError;

/// The period of one axis and the cells that tile it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PeriodicAxis<R: Real> {
    /// Lower end of the period (included).
    pub(crate) lo: R,
    /// Upper end of the period (excluded).
    pub(crate) hi: R,
    /// `L = hi - lo`.
    pub(crate) len: R,
    /// `L / 2`, the threshold of the minimum image.
    pub(crate) half: R,
    /// `n = floor(L / cell_size)`, at least 3.
    pub(crate) cells: usize,
    /// `n / L`, the inverse of the cell side `L / n >= cell_size`.
    pub(crate) inv: R,
}

impl<R: Real> PeriodicAxis<R> {
    /// The period `[lo, hi)` of axis `axis`, tiled by `n = floor((hi - lo) / cell_size)` cells.
    ///
    /// `n` is the largest integer with `n * cell_size <= hi - lo` as computed in `R` (the quotient
    /// is corrected down where it rounded up to an integer), so cells are never narrower than
    /// the support radius. Fails when `lo` or `hi` is not finite, `hi <= lo`, or `n < 3`.
    pub(crate) fn new(axis: usize, lo: R, hi: R, cell_size: R) -> Result<Self, GridError> {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(GridError::BadPeriod {
                axis,
                lo: lo.to_f64(),
                hi: hi.to_f64(),
            });
        }
        let len = hi - lo;
        let mut n = (len / cell_size).to_f64().floor();
        if n >= 1.0 && R::from_f64(n) * cell_size > len {
            n -= 1.0;
        }
        // NaN (a NaN cell size) and negative quotients give 0 here; `as` saturates huge ones,
        // which the cell limit of `sort` then rejects
        let cells = if n.is_nan() { 0 } else { n as usize };
        if cells < 3 {
            return Err(GridError::PeriodTooShort {
                axis,
                length: len.to_f64(),
                cell_size: cell_size.to_f64(),
            });
        }
        Ok(Self {
            lo,
            hi,
            len,
            half: len * R::from_f64(0.5),
            cells,
            inv: R::from_f64(n) / len,
        })
    }

    /// True when `v` lies in the period, `lo <= v < hi` (false for NaN).
    #[inline(always)]
    pub(crate) fn contains(&self, v: R) -> bool {
        v >= self.lo && v < self.hi
    }

    /// `v` moved by a multiple of `L` into `[lo, hi)`. Exact (the same bits) for `v` already in
    /// the period; `v = hi` gives `lo`. Round-off in `v - floor((v - lo) / L) L` can land on `hi`
    /// or just below `lo`; one correction by `L` fixes that, and where it cannot (`L` below the
    /// rounding error of `v`, a coordinate ~1e16 periods away) the result is `lo`. Non-finite
    /// `v` is returned as it is.
    #[inline]
    pub(crate) fn wrap(&self, v: R) -> R {
        if self.contains(v) || !v.is_finite() {
            return v;
        }
        let mut w = v - ((v - self.lo) / self.len).floor() * self.len;
        if w >= self.hi {
            w -= self.len;
        }
        if w < self.lo {
            w += self.len;
        }
        if self.contains(w) {
            w
        } else {
            self.lo
        }
    }
}

/// The cells along one periodic axis within one cell of cell coordinate `c` (`0 <= c <= n`),
/// as up to two inclusive index ranges in `0..n`; the second is empty (`(1, 0)`) unless the
/// window wraps around the period. `slack` (just above 1) is the half-width of the window in
/// cells. A window of `n` cells or more is the whole axis, scanned once (`n = 3` with a query
/// near a cell face).
#[inline(always)]
pub(crate) fn wrapped_window(c: f64, slack: f64, n: usize) -> [(isize, isize); 2] {
    const EMPTY: (isize, isize) = (1, 0);
    let n = n as isize;
    let lo = (c - slack).floor() as isize;
    let hi = (c + slack).floor() as isize;
    if hi - lo + 1 >= n {
        [(0, n - 1), EMPTY]
    } else if lo < 0 {
        [(lo + n, n - 1), (0, hi)]
    } else if hi >= n {
        [(lo, n - 1), (0, hi - n)]
    } else {
        [(lo, hi), EMPTY]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The window covers each cell once: the union of the two ranges as a set, and its size.
    fn cells(w: [(isize, isize); 2]) -> Vec<isize> {
        let mut v: Vec<isize> = w.iter().flat_map(|&(a, b)| a..=b).collect();
        let len = v.len();
        v.sort_unstable();
        v.dedup();
        assert_eq!(v.len(), len, "a cell appears twice in {w:?}");
        v
    }

    #[test]
    fn window_wraps_and_never_repeats() {
        // middle of a 10-cell axis: cells 3, 4, 5
        assert_eq!(cells(wrapped_window(4.5, 1.0 + 1e-12, 10)), vec![3, 4, 5]);
        // near the lower end: cell -1 is cell 9
        assert_eq!(cells(wrapped_window(0.5, 1.0 + 1e-12, 10)), vec![0, 1, 9]);
        // at c = 0 the slack reaches into cell -2 = 8
        assert_eq!(cells(wrapped_window(0.0, 1.0 + 1e-12, 10)), vec![0, 1, 8, 9]);
        // near the upper end and at c = n (a coordinate that rounded up to hi)
        assert_eq!(cells(wrapped_window(9.5, 1.0 + 1e-12, 10)), vec![0, 8, 9]);
        assert_eq!(cells(wrapped_window(10.0, 1.0 + 1e-12, 10)), vec![0, 1, 8, 9]);
        // three cells: every window is the whole axis, once
        for c in [0.0, 0.5, 1.0, 1.5, 2.999, 3.0] {
            assert_eq!(cells(wrapped_window(c, 1.0 + 1e-12, 3)), vec![0, 1, 2], "c = {c}");
        }
        // four cells, on a face: four cells, each once
        assert_eq!(cells(wrapped_window(2.0, 1.0 + 1e-12, 4)), vec![0, 1, 2, 3]);
    }

    #[test]
    fn cell_count_never_rounds_up() {
        // 0.3 / 0.1 = 2.9999999999999996 in f64: the float period holds two cells, not three
        assert!(matches!(
            PeriodicAxis::new(0, 0.0, 0.3, 0.1),
            Err(GridError::PeriodTooShort { .. })
        ));
        let p = PeriodicAxis::new(1, -1.0, 2.0, 1.0).unwrap();
        assert_eq!((p.cells, p.len, p.inv), (3, 3.0, 1.0));
        // 10 / 0.7 = 14.29: 14 cells (14 * 0.7 = 9.8 <= 10 < 15 * 0.7 = 10.5)
        let p = PeriodicAxis::new(0, 0.0, 10.0, 0.7).unwrap();
        assert_eq!(p.cells, 14);
    }
}
