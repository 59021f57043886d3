//! The terms of one scheme: kernel, density diffusion, wall model and viscosity, with the
//! buffers their force evaluation keeps between calls.

use crate::neighbour_list::NeighbourList;
use crate::pair_block::Isa;
use crate::viscosity::Viscosity;
use sph_boundary::WallModel;
use sph_ddt::DensityDiffusion;
use sph_kernels::{AnyKernel, Vector};

/// The terms of a [`Solver`](crate::Solver), and what only they use: the diffusion pre-pass's
/// gradients and neighbour list. The solver is generic over the
/// diffusion, wall model and viscosity; the kernel is a value, matched where a block of pairs
/// is computed (`pair_block.rs`) and where a loop over particles starts.
#[derive(Debug)]
pub(crate) struct Terms<V: Vector, D: DensityDiffusion<V>, B: WallModel<V>, Vi: Viscosity<V>> {
    pub kernel: AnyKernel<V>,
    pub ddt: D,
    pub wall_model: B,
    pub viscosity: Vi,
    /// The diffusion pre-pass's gradient of each fluid particle (schemes with a pre-pass).
    pub ddt_gradient: Vec<D::Gradient>,
    /// The fluid neighbours the pre-pass records for the force loop (schemes with a pre-pass).
    pub neighbours: NeighbourList,
    /// The instruction set of the force loop's pair arithmetic ([`Isa::current`]).
    pub isa: Isa,
}

impl<V: Vector, D: DensityDiffusion<V>, B: WallModel<V>, Vi: Viscosity<V>> Terms<V, D, B, Vi> {
    /// The terms for `n` fluid particles, with the buffers their scheme needs.
    pub fn new(kernel: AnyKernel<V>, ddt: D, wall_model: B, viscosity: Vi, n: usize) -> Self {
        Self {
            kernel,
            ddt,
            wall_model,
            viscosity,
            ddt_gradient: if D::NEEDS_PREPASS {
                vec![Default::default(); n]
            } else {
                Vec::new()
            },
            neighbours: NeighbourList::default(),
            isa: Isa::current(),
        }
    }
}
