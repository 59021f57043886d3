//! The kernel-sum (summation) density of every particle, a diagnostic of the packing.
//!
//! `rho~_a = sum_b m_b W(|x_a - x_b|, h)` over every fluid and wall particle within `2h`, the
//! self term `m W(0)` included, `m_b = weight_b m` (a wall particle the later mDBC variant
//! switched off has no mass, as in the force loop). Its time derivative is the continuity sum
//! the solver integrates, `d rho~_a/dt = sum_b m_b v_ab . grad_a W_ab` (docs/theory.md
//! section 2, DualSPHysics's form), so `rho~_a - rho_a` changes only through the density
//! diffusion term `D_a`, the time integration's error and the walls' own density updates: the
//! ratio `rho~_a / rho_a` of a particle with a full kernel support stays where it started unless
//! the densities the pressure is computed from come loose from the particles' arrangement. It
//! starts near 1 (not at 1: a lattice's kernel sum differs from `rho0` by the kernel's
//! discretisation error, and the ratio is smaller where the support is cut by a free surface).
//!
//! Computed when asked (for output), not in the time step.

use crate::solver_core::Core;
use rayon::prelude::*;
use sph_kernels::{Kernel, KernelFn, Real, Vector};

impl<V: Vector> Core<V> {
    /// `rho~ = sum_b m_b W(|x - x_b|)` over the active fluid and, where the wall model has
    /// wall particles, the walls, at the point `x` (a particle's own position includes its
    /// self term). Reads the cell grids of the last sort (the state after a step).
    pub fn kernel_sum_density_at<K: Kernel>(&self, kernel: &KernelFn<K, V>, x: V::Position) -> V::Real {
        let fluid = &self.fluid;
        let m = self.params.mass;
        let fluid_sum = self.fluid_grid.fold_neighbors(
            x,
            &fluid.pos[..fluid.n_active],
            V::Real::ZERO,
            |s, _b, _r, r2| s + kernel.value(r2.sqrt()),
        ) * m;
        if !self.wall_traits.present || self.walls.is_empty() {
            return fluid_sum;
        }
        let w = &self.walls;
        let wall_sum = self
            .wall_grid
            .fold_neighbors(x, &w.pos, V::Real::ZERO, |s, k, _r, r2| {
                s + w.weight[k] * kernel.value(r2.sqrt())
            });
        fluid_sum + wall_sum * m
    }

    /// The kernel-sum density (see the module) of every active fluid particle, in the solver's
    /// order (that of [`Core::snapshot`]), then of every wall particle where the wall model
    /// has them. Each value is a gather of its own, so the result does not depend on the
    /// number of threads.
    pub fn kernel_sum_densities<K: Kernel>(&self, kernel: &KernelFn<K, V>) -> Vec<f64> {
        let n = self.fluid.n_active;
        let fluid = &self.fluid.pos[..n];
        let walls = self.wall_pos();
        let mut out = Vec::with_capacity(n + walls.len());
        fluid
            .par_iter()
            .chain(walls.par_iter())
            .map(|&x| self.kernel_sum_density_at(kernel, x).to_f64())
            .collect_into_vec(&mut out);
        out
    }
}
