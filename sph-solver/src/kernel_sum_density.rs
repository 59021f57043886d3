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

use crate::pair_block::{offer_neighbours, Isa, PairBlock};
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
    /// number of threads. The neighbours are taken as the force loop takes them, in blocks
    /// (`pair_block.rs`: a row's distances in SIMD lanes, the candidates inside the support
    /// compacted without a branch, then the kernel's values), and summed in the order
    /// [`Core::kernel_sum_density_at`] sums them: the same values, bit for bit.
    pub fn kernel_sum_densities<K: Kernel>(&self, kernel: &KernelFn<K, V>) -> Vec<f64> {
        let n = self.fluid.n_active;
        let fluid = &self.fluid.pos[..n];
        let walls = self.wall_pos();
        let isa = Isa::current();
        let mut out = Vec::with_capacity(n + walls.len());
        fluid
            .par_iter()
            .chain(walls.par_iter())
            .map_init(PairBlock::<V, ()>::new, |block, &x| {
                self.kernel_sum_in_blocks(block, kernel, x, isa).to_f64()
            })
            .collect_into_vec(&mut out);
        out
    }

    /// [`Core::kernel_sum_density_at`] through a block of pairs.
    fn kernel_sum_in_blocks<K: Kernel>(
        &self,
        block: &mut PairBlock<V, ()>,
        kernel: &KernelFn<K, V>,
        x: V::Position,
        isa: Isa,
    ) -> V::Real {
        let zero = V::Real::ZERO;
        let m = self.params.mass;
        let fluid = &self.fluid.pos[..self.fluid.n_active];
        let grid = &self.fluid_grid;
        let no_skip = usize::MAX;
        let fluid_sum = offer_neighbours(block, zero, grid, x, fluid, no_skip, isa, |blk, s| {
            blk.flush_kernel_sum(s, kernel, None)
        }) * m;
        if !self.wall_traits.present || self.walls.is_empty() {
            return fluid_sum;
        }
        let w = &self.walls;
        let weights = Some(&w.weight[..]);
        let wall_sum = offer_neighbours(block, zero, &self.wall_grid, x, &w.pos, no_skip, isa, |blk, s| {
            blk.flush_kernel_sum(s, kernel, weights)
        });
        fluid_sum + wall_sum * m
    }
}

#[cfg(test)]
mod tests;
