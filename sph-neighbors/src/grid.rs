//! The cell-linked grid: cells of side equal to the support radius, filled by a counting sort.

mod periodic_query;

use rayon::prelude::*;
use sph_kernels::{Real, Vector};

use crate::periodic::PeriodicAxis;

/// Why a grid could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    /// A particle position is NaN or infinite.
    #[error("particle {index} has a non-finite position")]
    NonFinite {
        /// Index of the particle in the array passed to [`CellGrid::sort`].
        index: usize,
    },
    /// The particle bounds need more cells than the grid allows.
    #[error("the particle bounds need {cells} cells, more than the limit {limit}")]
    TooManyCells {
        /// Cells needed.
        cells: usize,
        /// The limit set with [`CellGrid::with_max_cells`].
        limit: usize,
    },
    /// [`CellGrid::set_periodic`] named an axis the vector type does not have.
    #[error("axis {axis} does not exist in {dim} dimensions")]
    BadAxis {
        /// The axis asked for.
        axis: usize,
        /// `V::DIM`.
        dim: usize,
    },
    /// A period with a non-finite end, or empty (`hi <= lo`).
    #[error("the period [{lo}, {hi}) of axis {axis} is empty or not finite")]
    BadPeriod {
        /// The axis.
        axis: usize,
        /// Lower end asked for.
        lo: f64,
        /// Upper end asked for.
        hi: f64,
    },
    /// A period shorter than three support radii: the cells `-1, 0, +1` around a particle would
    /// not be distinct, and a neighbour could be found through two images.
    #[error(
        "the period of axis {axis} (length {length}) holds fewer than 3 cells of the support radius \
         {cell_size}: the neighbour cells -1, 0, +1 would not be distinct"
    )]
    PeriodTooShort {
        /// The axis.
        axis: usize,
        /// `hi - lo`.
        length: f64,
        /// The cell size (support radius) of the grid.
        cell_size: f64,
    },
    /// An included particle lies outside `[lo, hi)` on a periodic axis; wrap positions with
    /// [`CellGrid::wrap`] before sorting.
    #[error("particle {index} lies outside the period of axis {axis} (wrap it with CellGrid::wrap first)")]
    OutsidePeriod {
        /// Index of the particle in the array passed to [`CellGrid::sort`].
        index: usize,
        /// The periodic axis it is outside of.
        axis: usize,
    },
}

/// A uniform grid of cubic cells over the bounding box of the included particles.
///
/// [`CellGrid::sort`] computes each particle's cell, sorts them by a counting sort (stable, so the
/// result depends only on the input, never on the thread count) and returns the permutation; the
/// caller reorders its particle arrays with it (see [`crate::permute`]) so that the particles of a
/// cell, and of a row of cells, are contiguous in memory. Excluded particles go to the end, in
/// their previous order, and are never yielded as neighbours.
///
/// Any subset of the axes can be made periodic with [`CellGrid::set_periodic`]: along such an
/// axis the grid spans exactly the period `[lo, hi)`, its cells wrap around, and the
/// displacements yielded are minimum images (see [`CellGrid::set_periodic`]). The other axes
/// follow the particle bounds as without periodicity.
#[derive(Clone, Debug)]
pub struct CellGrid<V: Vector> {
    cell_size: f64,
    inv_cell: f64,
    origin: V::Position,
    dims: [usize; 3],
    max_cells: usize,
    /// `cell_start[c]..cell_start[c + 1]` are the sorted indices of cell `c`.
    cell_start: Vec<u32>,
    cell_of: Vec<u32>,
    order: Vec<u32>,
    n_active: usize,
    /// The period of each axis, `None` where it is not periodic.
    periodic: [Option<PeriodicAxis<f64>>; 3],
    /// Any entry of `periodic` set: the only test the non-periodic paths pay.
    any_periodic: bool,
}

const EXCLUDED: u32 = u32::MAX;

/// The most cells a grid holds unless [`CellGrid::with_max_cells`] sets another limit: 2^28, a
/// gigabyte of cell starts; a sort that would need more fails with [`GridError::TooManyCells`].
pub const DEFAULT_MAX_CELLS: usize = 1 << 28;

impl<V: Vector> CellGrid<V> {
    /// An empty grid with cells of side `cell_size` (the kernel support radius, `2h`).
    pub fn new(cell_size: V::Real) -> Self {
        let cell_size = cell_size.to_f64();
        Self {
            cell_size,
            inv_cell: 1.0 / cell_size,
            origin: <V::Position as Vector>::ZERO,
            dims: [1; 3],
            max_cells: DEFAULT_MAX_CELLS,
            cell_start: vec![0, 0],
            cell_of: Vec::new(),
            order: Vec::new(),
            n_active: 0,
            periodic: [None; 3],
            any_periodic: false,
        }
    }

    /// Makes axis `axis` periodic with period `[lo, hi)`, `L = hi - lo`.
    ///
    /// Along this axis the grid spans exactly `[lo, hi)` with `n = floor(L / cell_size)` cells
    /// of side `L / n` (at least the support radius, so at most `4/3` of it), and the cells at
    /// the two ends are neighbours. [`CellGrid::sort`] then requires every included particle to
    /// lie in `[lo, hi)` on this axis (wrap positions first with [`CellGrid::wrap`]), and
    /// [`CellGrid::for_each_neighbor`] yields minimum-image displacements: on this axis the
    /// component of `x - x_j` is moved by `-L` above `L / 2` and by `+L` below `-L / 2`, so
    /// `|r| <= L / 2`, and `r^2` is the squared length of that displacement.
    ///
    /// `n >= 3` is required (else [`GridError::PeriodTooShort`]): then `L >= 3 cell_size`, the
    /// cells `-1, 0, +1` around a particle are three distinct cells, and at most one image of a
    /// particle lies within the support radius, the minimum one, so each neighbour is yielded
    /// once. Other errors: [`GridError::BadAxis`] for `axis >= V::DIM`, [`GridError::BadPeriod`]
    /// for a non-finite or empty period. Setting the same axis again replaces its period.
    ///
    /// The last sort is discarded (the grid answers no query until the next [`CellGrid::sort`]),
    /// since its cells were laid out for the old periods.
    pub fn set_periodic(&mut self, axis: usize, lo: f64, hi: f64) -> Result<(), GridError> {
        if axis >= V::DIM {
            return Err(GridError::BadAxis { axis, dim: V::DIM });
        }
        self.periodic[axis] = Some(PeriodicAxis::new(axis, lo, hi, self.cell_size)?);
        self.any_periodic = true;
        self.discard_sort();
        Ok(())
    }

    /// Makes axis `axis` non-periodic again (no-op if it was not, or does not exist). Like
    /// [`CellGrid::set_periodic`], discards the last sort.
    pub fn clear_periodic(&mut self, axis: usize) {
        if axis < V::DIM && self.periodic[axis].is_some() {
            self.periodic[axis] = None;
            self.any_periodic = self.periodic.iter().any(Option::is_some);
            self.discard_sort();
        }
    }

    /// True when some axis is periodic.
    #[inline]
    pub fn any_periodic(&self) -> bool {
        self.any_periodic
    }

    /// The period `(lo, hi)` of axis `axis`, or `None` if it is not periodic.
    pub fn periodic(&self, axis: usize) -> Option<(f64, f64)> {
        self.periodic.get(axis).copied().flatten().map(|p| (p.lo, p.hi))
    }

    /// `x` moved by whole periods into `[lo, hi)` on every periodic axis; the other components
    /// are unchanged. A component already in its period keeps its exact value, `hi` becomes
    /// `lo`, and the result is always `< hi` despite round-off: `v - floor((v - lo) / L) L`
    /// that rounds onto `hi` (or below `lo`) is corrected by one period, and a coordinate so far
    /// away that the period is below its rounding error (~1e16 periods) goes to `lo`.
    /// Non-finite components are returned as they are, for [`CellGrid::sort`] to report.
    #[inline]
    pub fn wrap(&self, x: V::Position) -> V::Position {
        if !self.any_periodic {
            return x;
        }
        <V::Position as Vector>::from_fn(|d| match &self.periodic[d] {
            Some(p) => p.wrap(x.get(d)),
            None => x.get(d),
        })
    }

    /// An empty grid state, valid for queries (which find nothing) until the next sort.
    fn discard_sort(&mut self) {
        self.dims = [1; 3];
        self.cell_start.clear();
        self.cell_start.extend_from_slice(&[0, 0]);
        self.n_active = 0;
    }

    /// Sets the largest number of cells the grid may use (default 2^28).
    pub fn with_max_cells(mut self, max_cells: usize) -> Self {
        self.max_cells = max_cells;
        self
    }

    /// Reserves room for a grid over the box `[lo, hi]` and `particles` particles, so that later
    /// sorts within those bounds allocate nothing (the solver reserves its whole domain). On a
    /// periodic axis the box is the period, whatever `lo` and `hi` say.
    pub fn reserve(&mut self, lo: V::Position, hi: V::Position, particles: usize) {
        let mut cells = 1usize;
        for d in 0..V::DIM {
            let along = match &self.periodic[d] {
                Some(p) => p.cells,
                None => {
                    let extent = ((hi.get(d) - lo.get(d)) * self.inv_cell).max(0.0);
                    extent.floor() as usize + 2
                }
            };
            cells = cells.saturating_mul(along);
        }
        // a grid over the cell limit is refused by the sort; reserving up to the limit for it
        // would take a gigabyte before that refusal
        if cells <= self.max_cells {
            self.cell_start.reserve(cells + 1);
        }
        self.cell_of.reserve(particles);
        self.order.reserve(particles);
    }

    /// Side of a cell.
    pub fn cell_size(&self) -> V::Real {
        V::Real::from_f64(self.cell_size)
    }

    /// Number of cells along each axis (the unused third axis is 1 in 2D; a periodic axis has
    /// `floor((hi - lo) / cell_size)` once sorted).
    pub fn dims(&self) -> [usize; 3] {
        self.dims
    }

    /// Number of included particles; after reordering they are `0..n_active()`.
    pub fn n_active(&self) -> usize {
        self.n_active
    }

    /// The permutation of the last [`CellGrid::sort`]: new index `i` holds old index `order()[i]`.
    pub fn order(&self) -> &[u32] {
        &self.order
    }

    /// Rebuilds the grid over `positions`. Particles with `excluded[i] == true` are left out.
    ///
    /// An included particle outside `[lo, hi)` on a periodic axis is an error
    /// ([`GridError::OutsidePeriod`], naming the first one; a non-finite position is reported
    /// first as [`GridError::NonFinite`]): the caller wraps positions with [`CellGrid::wrap`].
    ///
    /// Returns the permutation (new index to old index). The grid is valid for `positions`
    /// reordered by it; until the caller reorders, neighbour queries are meaningless.
    /// Allocates only when the particle count or the number of cells grows.
    pub fn sort(
        &mut self,
        positions: &[V::Position],
        excluded: Option<&[bool]>,
    ) -> Result<&[u32], GridError> {
        let n = positions.len();
        let is_excluded = |i: usize| excluded.is_some_and(|e| e[i]);
        // bounds of the included particles (min/max are exact, so the reduction is deterministic)
        let big = <V::Position as Vector>::splat(f64::MAX);
        let (lo, hi) = (0..n)
            .into_par_iter()
            .with_min_len(4096)
            .filter(|&i| !is_excluded(i))
            .map(|i| (positions[i], positions[i]))
            .reduce(|| (big, -big), |a, b| (a.0.min_elem(b.0), a.1.max_elem(b.1)));
        if let Some(bad) = (0..n).find(|&i| !is_excluded(i) && !positions[i].is_finite()) {
            return Err(GridError::NonFinite { index: bad });
        }
        if self.any_periodic {
            self.check_in_periods(positions, excluded)?;
        }
        let any = lo.get(0) <= hi.get(0);
        let mut dims = [1usize; 3];
        if any {
            for (d, dim) in dims.iter_mut().enumerate().take(V::DIM) {
                let extent = (hi.get(d) - lo.get(d)) * self.inv_cell;
                // saturating: a far-away particle must give TooManyCells, not an overflow
                *dim = (extent.floor() as usize).saturating_add(1);
            }
            self.origin = lo;
        }
        if self.any_periodic {
            // periodic axes span their period, whatever the particles
            for (d, dim) in dims.iter_mut().enumerate().take(V::DIM) {
                if let Some(p) = &self.periodic[d] {
                    *dim = p.cells;
                }
            }
            let origin = self.origin;
            self.origin =
                <V::Position as Vector>::from_fn(|d| self.periodic[d].map_or(origin.get(d), |p| p.lo));
        }
        let cells = dims
            .iter()
            .try_fold(1usize, |a, &d| a.checked_mul(d))
            .unwrap_or(usize::MAX);
        if cells > self.max_cells || cells >= EXCLUDED as usize {
            return Err(GridError::TooManyCells {
                cells,
                limit: self.max_cells,
            });
        }
        self.dims = dims;

        self.cell_of.resize(n, 0);
        let (origin, inv, dims) = (self.origin, self.inv_cell, self.dims);
        if self.any_periodic {
            // per-axis inverse cell side: `n / L` on periodic axes
            let inv_axes = self.inv_axes();
            self.cell_of
                .par_iter_mut()
                .enumerate()
                .with_min_len(4096)
                .for_each(|(i, c)| {
                    *c = if is_excluded(i) {
                        EXCLUDED
                    } else {
                        cell_index_axes::<V::Position>(positions[i], origin, inv_axes, dims) as u32
                    }
                });
        } else {
            self.cell_of
                .par_iter_mut()
                .enumerate()
                .with_min_len(4096)
                .for_each(|(i, c)| {
                    *c = if is_excluded(i) {
                        EXCLUDED
                    } else {
                        cell_index::<V::Position>(positions[i], origin, inv, dims) as u32
                    }
                });
        }

        // counting sort: stable, serial (cheap next to the force loop)
        self.cell_start.clear();
        self.cell_start.resize(cells + 1, 0);
        let mut n_active = 0usize;
        for &c in &self.cell_of {
            if c != EXCLUDED {
                self.cell_start[c as usize + 1] += 1;
                n_active += 1;
            }
        }
        for c in 0..cells {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.order.resize(n, 0);
        // reuse cell_start as the fill cursor, then shift it back
        let mut tail = n_active;
        for (i, &c) in self.cell_of.iter().enumerate() {
            if c == EXCLUDED {
                self.order[tail] = i as u32;
                tail += 1;
            } else {
                let slot = &mut self.cell_start[c as usize];
                self.order[*slot as usize] = i as u32;
                *slot += 1;
            }
        }
        for c in (1..=cells).rev() {
            self.cell_start[c] = self.cell_start[c - 1];
        }
        self.cell_start[0] = 0;
        self.n_active = n_active;
        Ok(&self.order)
    }

    /// Calls `f(j, x - x_j, |x - x_j|^2)` for every included particle `j` within `cell_size` of
    /// `x` (strictly closer), reading the reordered `positions`. `x` may lie outside the grid
    /// (a query from another particle set). A particle at `x` itself is yielded too, with
    /// distance zero: the caller skips it by index.
    ///
    /// With periodic axes, `x` is first wrapped into the periods ([`CellGrid::wrap`]; a
    /// coordinate already inside keeps its value), the cell window wraps around the period,
    /// and `x - x_j` is the minimum image (see [`CellGrid::set_periodic`]). A non-finite
    /// coordinate on a periodic axis finds nothing.
    #[inline(always)]
    pub fn for_each_neighbor<F>(&self, x: V::Position, positions: &[V::Position], f: F)
    where
        F: FnMut(usize, V, V::Real),
    {
        if self.any_periodic {
            return self.for_each_neighbor_periodic(x, positions, f);
        }
        self.scan_cells(x, positions, f);
    }

    /// The same neighbours as [`CellGrid::for_each_neighbor`], with a state threaded through:
    /// `state = f(state, j, x - x_j, |x - x_j|^2)` for each, starting from `init`; returns the
    /// last state.
    ///
    /// For hot loops that sum over the neighbours. With `for_each_neighbor` the sums are local
    /// variables that the closure captures by reference; the periodic query is a separate,
    /// never-inlined function, so their addresses escape, and the compiler keeps them in memory:
    /// a load and a store per sum and pair, and the slices the closure reads reloaded each pair
    /// (a store through an escaped address might change them). Passed by value the state stays
    /// in registers (the coarse dam break's force loop: 2026-12-17, docs/performance.md).
    #[inline(always)]
    pub fn fold_neighbors<S, F>(&self, x: V::Position, positions: &[V::Position], init: S, mut f: F) -> S
    where
        S: Copy,
        F: FnMut(S, usize, V, V::Real) -> S,
    {
        if self.any_periodic {
            return self.fold_neighbors_periodic(x, positions, init, f);
        }
        let mut state = init;
        self.scan_cells(x, positions, |j, r, r2| state = f(state, j, r, r2));
        state
    }

    /// The rows of cells [`CellGrid::fold_neighbors`] scans around `x`, on a grid without
    /// periodic axes: `state = f(state, start, end)` for each row, where `start..end` are the
    /// sorted indices of the row's particles (the cells of a row are consecutive, so their
    /// particles are one range), rows in the order `fold_neighbors` scans them. Its neighbours
    /// are the particles of these ranges strictly within `cell_size` of `x`, in order.
    ///
    /// For a loop that takes the candidates of a row with the cut-off test as a lane mask
    /// instead of a branch. Returns `None`, calling nothing, on a grid with a periodic axis,
    /// whose window wraps around the period (use `fold_neighbors` there).
    #[inline(always)]
    pub fn fold_rows<S, F>(&self, x: V::Position, init: S, mut f: F) -> Option<S>
    where
        S: Copy,
        F: FnMut(S, usize, usize) -> S,
    {
        if self.any_periodic {
            return None;
        }
        let mut state = init;
        self.scan_rows(x, |start, end| state = f(state, start, end));
        Some(state)
    }

    /// The displacement `x - x_j` exactly as the queries yield it for a neighbour at `x_j`
    /// (`x_j` one of the sorted positions): on a periodic axis the minimum image of
    /// `wrap(x) - x_j`. For a list of neighbours kept by index, whose offsets are computed again.
    #[inline(always)]
    pub fn displacement(&self, x: V::Position, xj: V::Position) -> V {
        if self.any_periodic {
            return self.displacement_periodic(x, xj);
        }
        V::from_position(x - xj)
    }

    /// The squared cut-off of the queries, `cell_size^2`: a particle `j` is a neighbour of `x`
    /// where `|x - x_j|^2 < cutoff_squared()`, computed as `(x - x_j).length_squared()`.
    #[inline(always)]
    pub fn cutoff_squared(&self) -> V::Real {
        let c = V::Real::from_f64(self.cell_size);
        c * c
    }

    /// [`CellGrid::fold_neighbors`] on a grid with periodic axes: the state lives in this
    /// never-inlined function, so its address does not escape the caller's loop.
    #[inline(never)]
    fn fold_neighbors_periodic<S, F>(&self, x: V::Position, positions: &[V::Position], init: S, mut f: F) -> S
    where
        S: Copy,
        F: FnMut(S, usize, V, V::Real) -> S,
    {
        let mut state = init;
        self.for_each_neighbor_periodic(x, positions, |j, r, r2| state = f(state, j, r, r2));
        state
    }

    /// The non-periodic query's cell scan: `f(j, x - x_j, |x - x_j|^2)` for every included
    /// particle strictly within `cell_size` of `x`.
    #[inline(always)]
    fn scan_cells<F>(&self, x: V::Position, positions: &[V::Position], mut f: F)
    where
        F: FnMut(usize, V, V::Real),
    {
        let support2 = self.cutoff_squared();
        self.scan_rows(x, |start, end| {
            for (j, &xj) in positions[start..end].iter().enumerate() {
                let r = V::from_position(x - xj);
                let r2 = r.length_squared();
                if r2 < support2 {
                    f(start + j, r, r2);
                }
            }
        });
    }

    /// `f(start, end)` for each row of cells within one cell size of `x` (non-periodic): the
    /// sorted indices `start..end` of the row's particles, rows in order of their cells.
    #[inline(always)]
    fn scan_rows<F>(&self, x: V::Position, mut f: F)
    where
        F: FnMut(usize, usize),
    {
        let rel = (x - self.origin) * self.inv_cell;
        let mut lo = [0isize; 3];
        let mut hi = [0isize; 3];
        for d in 0..V::DIM {
            let n = self.dims[d] as isize;
            // clamp in f64 first: a far-away query must not overflow
            let c = rel.get(d).clamp(-4.0, n as f64 + 4.0);
            // the cells within one cell size of x, widened by a few ulps of `c`: rounding in
            // `(x - origin) / cell_size` can put a particle two cells from x although its
            // computed distance is below cell_size (particles on cell faces); the slack covers
            // that error (bounded by ~7 ulps of `c`); an extra cell is scanned only when `c` is
            // within `8 eps (|c| + 1)` of a cell face
            let slack = 1.0 + 8.0 * f64::EPSILON * (c.abs() + 1.0);
            lo[d] = floor_bounded(c - slack).max(0);
            hi[d] = floor_bounded(c + slack).min(n - 1);
            if lo[d] > hi[d] {
                return;
            }
        }
        let (nx, ny) = (self.dims[0], self.dims[1]);
        for cz in lo[2]..=hi[2] {
            for cy in lo[1]..=hi[1] {
                let row = (cz as usize * ny + cy as usize) * nx;
                // the cells of a row are consecutive, so their particles are one range
                let start = self.cell_start[row + lo[0] as usize] as usize;
                let end = self.cell_start[row + hi[0] as usize + 1] as usize;
                f(start, end);
            }
        }
    }
}

impl<V: Vector> CellGrid<V> {
    /// The first included particle outside its period on a periodic axis, as an error.
    fn check_in_periods(
        &self,
        positions: &[V::Position],
        excluded: Option<&[bool]>,
    ) -> Result<(), GridError> {
        for (index, x) in positions.iter().enumerate() {
            if excluded.is_some_and(|e| e[index]) {
                continue;
            }
            for d in 0..V::DIM {
                if let Some(p) = &self.periodic[d] {
                    if !p.contains(x.get(d)) {
                        return Err(GridError::OutsidePeriod { index, axis: d });
                    }
                }
            }
        }
        Ok(())
    }

    /// The inverse cell side along each axis: `n / L` on periodic axes, `1 / cell_size` else.
    fn inv_axes(&self) -> [f64; 3] {
        let mut inv = [self.inv_cell; 3];
        for (i, p) in inv.iter_mut().zip(&self.periodic) {
            if let Some(p) = p {
                *i = p.inv;
            }
        }
        inv
    }
}

/// [`cell_index`] with its own inverse cell side per axis (periodic grids).
#[inline(always)]
fn cell_index_axes<V: Vector>(x: V, origin: V, inv: [V::Real; 3], dims: [usize; 3]) -> usize {
    let mut c = [0usize; 3];
    for d in 0..V::DIM {
        let rel = (x.get(d) - origin.get(d)) * inv[d];
        // a coordinate just below hi may round up to the last face: it belongs to the last cell;
        // truncating `max(rel, 0)` is `max(floor(rel), 0)` (see `cell_index`)
        c[d] = (rel.to_f64().max(0.0) as usize).min(dims[d] - 1);
    }
    (c[2] * dims[1] + c[1]) * dims[0] + c[0]
}

#[inline(always)]
fn cell_index<V: Vector>(x: V, origin: V, inv: V::Real, dims: [usize; 3]) -> usize {
    let rel = (x - origin) * inv;
    let mut c = [0usize; 3];
    for d in 0..V::DIM {
        // particles on the upper bound fall in the last cell. `max(rel, 0) as usize` is
        // `max(floor(rel), 0)`: truncation is the floor of a non-negative number, a NaN `rel`
        // gives 0 either way and a huge one saturates; without SSE4.1 (the default x86-64
        // target) `f64::floor` is a library call, which cost about 4 % of a step's instructions
        c[d] = (rel.get(d).to_f64().max(0.0) as usize).min(dims[d] - 1);
    }
    (c[2] * dims[1] + c[1]) * dims[0] + c[0]
}

/// `floor(v)` for `v` with `|v| < 2^52` (the query's cell coordinates, clamped to a few cells
/// around the grid), as the truncation corrected by one below zero; NaN gives 0, as
/// `v.floor() as isize` does. Exact: truncation and the conversion back are exact in that range.
#[inline(always)]
fn floor_bounded(v: f64) -> isize {
    let t = v as isize;
    t - isize::from((t as f64) > v)
}

#[cfg(test)]
mod floor_tests {
    use super::floor_bounded;

    /// The query's floor against `f64::floor` on integers, their neighbours one ulp away,
    /// halves, negatives and NaN (the query clamps its coordinates to about [-6, n + 6]).
    #[test]
    fn floor_bounded_is_floor() {
        let mut values = vec![f64::NAN, 0.0, -0.0, 1e-300, -1e-300, 0.5, -0.5];
        for i in -8i32..1000 {
            let x = f64::from(i);
            values.extend([x, x + 0.5, x - 0.25, x.next_up(), x.next_down()]);
        }
        for v in values {
            assert_eq!(floor_bounded(v), v.floor() as isize, "{v:e}");
        }
    }
}

#[cfg(test)]
mod reserve_tests {
    use super::CellGrid;
    use glam::DVec2;

    /// A box that needs more cells than the limit reserves none (the sort refuses such a grid),
    /// while one within the limit reserves them all: a mistyped period of 1e9 m must not take a
    /// gigabyte before it is refused.
    #[test]
    fn reserve_over_the_cell_limit_takes_nothing() {
        let mut huge = CellGrid::<DVec2>::new(0.1).with_max_cells(1000);
        let before = huge.cell_start.capacity();
        huge.reserve(DVec2::ZERO, DVec2::new(1e9, 1.0), 10);
        assert_eq!(huge.cell_start.capacity(), before);
        let mut small = CellGrid::<DVec2>::new(0.1).with_max_cells(1000);
        small.reserve(DVec2::ZERO, DVec2::new(1.0, 1.0), 10);
        // (10 + 2) x (10 + 2) cells and the end marker
        assert!(
            small.cell_start.capacity() >= 145,
            "{}",
            small.cell_start.capacity()
        );
    }
}
