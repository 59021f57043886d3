//! Periodic axes: the solver's side of `sph_neighbors::CellGrid::set_periodic`.
//!
//! Along a periodic axis of period `[lo, hi)` both neighbour grids wrap their cells around and
//! yield minimum-image displacements, so every pair term (pressure, viscosity, diffusion, the
//! wall terms) sees the nearest image of each neighbour; positions are wrapped back into the
//! period at every sort (`Core::sort_fluid`), which is the only place a particle's
//! coordinates change meaning. Nothing else in the step depends on absolute coordinates, so a
//! scene without periodic axes pays one boolean test per sort.

use crate::error::SolverError;
use crate::solver_core::Core;
use sph_kernels::Vector;

impl<V: Vector> Core<V> {
    /// Makes each `(axis, lo, hi)` periodic with period `[lo, hi)`: the domain along the axis
    /// becomes the period, particles are wrapped into it and both grids are sorted again.
    ///
    /// Fails (from the grid) for an axis the dimension lacks, an empty or non-finite period, or
    /// one shorter than three kernel supports.
    pub fn set_periodic(&mut self, axes: &[(usize, f64, f64)]) -> Result<(), SolverError> {
        let (step, time) = (self.step, self.time);
        let grid_error = |source| SolverError::Grid { step, time, source };
        for &(axis, lo, hi) in axes {
            self.fluid_grid.set_periodic(axis, lo, hi).map_err(grid_error)?;
            self.wall_grid.set_periodic(axis, lo, hi).map_err(grid_error)?;
            let (dmin, dmax) = (self.params.domain_min, self.params.domain_max);
            let corner = |c: V::Position, v: f64| {
                <V::Position as Vector>::from_fn(|d| if d == axis { v } else { c.get(d) })
            };
            self.params.domain_min = corner(dmin, lo);
            self.params.domain_max = corner(dmax, hi);
        }
        let (lo, hi) = (self.params.domain_min, self.params.domain_max);
        self.fluid_grid.reserve(lo, hi, self.fluid.len());
        self.sort_walls()?;
        self.sort_fluid()
    }
}
