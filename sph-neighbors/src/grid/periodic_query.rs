//! The neighbour query of a grid with periodic axes: the cell window wraps around each period
//! and displacements are minimum images.

use sph_kernels::Vector;

use super::CellGrid;
use crate::periodic::wrapped_window;

/// The most runs of particles a periodic query scans: up to four cells on each of the `y` and
/// `z` axes (the slack of the window can reach a fourth cell) and two ranges of cells along `x`.
const MAX_RUNS: usize = 4 * 4 * 2;

/// What a periodic query scans around one point: the point wrapped into the periods, the
/// minimum image's `L` and `L / 2` per axis, and the runs of sorted particles of its window of
/// cells, in the order they are scanned.
pub(super) struct PeriodicWindow<P> {
    /// The query point, wrapped into the periods.
    pub(super) x: P,
    /// `L` per axis (0 where not periodic).
    pub(super) len: [f64; 3],
    /// `L / 2` per axis (infinite where not periodic, so the minimum image leaves it alone).
    pub(super) half: [f64; 3],
    /// The runs `start..end` of sorted particles; the first `n` are used.
    pub(super) runs: [(u32, u32); MAX_RUNS],
    /// The number of runs.
    pub(super) n: usize,
}

impl<V: Vector> CellGrid<V> {
    /// [`CellGrid::for_each_neighbor`] when some axis is periodic.
    ///
    /// The window of cells and its runs of particles come from [`CellGrid::periodic_window`],
    /// which does not depend on `f`; this function, one copy per closure, is the loop over the
    /// runs' particles alone. Never inlined: inlined into [`CellGrid::for_each_neighbor`], its
    /// copy of the caller's closure made the non-periodic loop too large for the closure to be
    /// inlined there, and every non-periodic pair paid a call (+23 % instructions per step on the
    /// coarse dam break).
    #[inline(never)]
    pub(super) fn for_each_neighbor_periodic<F>(&self, x: V::Position, positions: &[V::Position], mut f: F)
    where
        F: FnMut(usize, V, V::Real),
    {
        let support2 = self.cutoff_squared();
        let w = self.periodic_window(x);
        for &(start, end) in &w.runs[..w.n] {
            let start = start as usize;
            for (j, &xj) in positions[start..end as usize].iter().enumerate() {
                let r = V::from_position(min_image(w.x - xj, w.len, w.half));
                let r2 = r.length_squared();
                if r2 < support2 {
                    f(start + j, r, r2);
                }
            }
        }
    }

    /// The window of a periodic query around `x` ([`PeriodicWindow`]).
    ///
    /// Per axis the window is up to two ranges of cells (two when it wraps around a period);
    /// along `x` each range is one contiguous run of particles, as in the non-periodic query.
    /// The half-width of the window, in cells, is `1 + 16 eps (n + 1)` on a periodic axis of `n`
    /// cells: besides the rounding of the cell coordinates (a few ulps of `c <= n`, as in the
    /// non-periodic query), the displacement across the period, `fl(x - x_j) -+ L`, carries the
    /// rounding error of `x - x_j ~ L`, up to `eps L / 2`, which is `eps n / 2` cells (the
    /// correction by `L` itself is exact, Sterbenz). Cells are at least `cell_size` wide, so one
    /// cell of half-width covers the support. A non-finite coordinate on a periodic axis, or a
    /// point whose window misses the grid on another axis, gives no runs.
    ///
    /// Never inlined, and independent of the caller's closure: one copy per vector type.
    #[inline(never)]
    pub(super) fn periodic_window(&self, x: V::Position) -> PeriodicWindow<V::Position> {
        const EMPTY: (isize, isize) = (1, 0);
        let x = self.wrap(x);
        let mut w = PeriodicWindow {
            x,
            len: [0.0; 3],
            half: [f64::INFINITY; 3],
            runs: [(0, 0); MAX_RUNS],
            n: 0,
        };
        let mut window = [[(0isize, 0isize), EMPTY]; 3];
        for (d, win) in window.iter_mut().enumerate().take(V::DIM) {
            let n = self.dims[d];
            let xd = x.get(d);
            match &self.periodic[d] {
                Some(p) => {
                    w.len[d] = p.len;
                    w.half[d] = p.half;
                    if !xd.is_finite() {
                        return w;
                    }
                    // `x` is in the period, so 0 <= c <= n
                    let c = (xd - p.lo) * p.inv;
                    let slack = 1.0 + 16.0 * f64::EPSILON * (n as f64 + 1.0);
                    *win = wrapped_window(c, slack, n);
                }
                None => {
                    // as in the non-periodic query
                    let n = n as isize;
                    let c = ((xd - self.origin.get(d)) * self.inv_cell).clamp(-4.0, n as f64 + 4.0);
                    let slack = 1.0 + 8.0 * f64::EPSILON * (c.abs() + 1.0);
                    let lo = ((c - slack).floor() as isize).max(0);
                    let hi = ((c + slack).floor() as isize).min(n - 1);
                    if lo > hi {
                        return w;
                    }
                    *win = [(lo, hi), EMPTY];
                }
            }
        }
        let (nx, ny) = (self.dims[0], self.dims[1]);
        for &(za, zb) in &window[2] {
            for cz in za..=zb {
                for &(ya, yb) in &window[1] {
                    for cy in ya..=yb {
                        let row = (cz as usize * ny + cy as usize) * nx;
                        for &(xa, xb) in &window[0] {
                            if xa > xb {
                                continue;
                            }
                            let start = self.cell_start[row + xa as usize];
                            let end = self.cell_start[row + xb as usize + 1];
                            w.runs[w.n] = (start, end);
                            w.n += 1;
                        }
                    }
                }
            }
        }
        w
    }
}

impl<V: Vector> CellGrid<V> {
    /// [`CellGrid::displacement`] on a grid with periodic axes: the query's minimum image of
    /// `wrap(x) - x_j`, with its per-axis `L` and `L / 2`. Never inlined, as the query.
    #[inline(never)]
    pub(super) fn displacement_periodic(&self, x: V::Position, xj: V::Position) -> V {
        let mut len = [0.0; 3];
        let mut half = [f64::INFINITY; 3];
        for d in 0..V::DIM {
            if let Some(p) = &self.periodic[d] {
                len[d] = p.len;
                half[d] = p.half;
            }
        }
        V::from_position(min_image(self.wrap(x) - xj, len, half))
    }
}

/// The minimum image of a displacement `r = x - x_j` between two points inside the periods
/// (so `|r_d| < L_d`): per axis `r - L` above `L / 2`, `r + L` below `-L / 2`, else `r`
/// (`half = inf` on a non-periodic axis). Within the support there is at most one image when
/// `L >= 3 cell_size`, and it is this one, since `cell_size <= L / 3 < L / 2`.
#[inline(always)]
fn min_image<P: Vector<Real = f64>>(r: P, len: [f64; 3], half: [f64; 3]) -> P {
    P::from_fn(|d| {
        let v = r.get(d);
        if v > half[d] {
            v - len[d]
        } else if v < -half[d] {
            v + len[d]
        } else {
            v
        }
    })
}
