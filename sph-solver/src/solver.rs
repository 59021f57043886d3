//! The solver: a [`Core`] (the state and everything that does not depend on the terms) and the
//! [`Terms`] of one combination of kernel, diffusion, walls and viscosity.

use crate::error::SolverError;
use crate::params::Params;
use crate::particles::{FluidParticles, WallParticles};
use crate::solver_core::{Core, WallTraits};
use crate::terms::Terms;
use crate::viscosity::Viscosity;
use sph_boundary::WallModel;
use sph_ddt::DensityDiffusion;
use sph_kernels::{with_kernel, AnyKernel, BuiltinKernel, Real, Vector};

/// A weakly-compressible SPH solver for one combination of density diffusion `D`, wall model
/// `B` and viscosity `Vi` in the dimension and precision of `V`, with one of the
/// [`BuiltinKernel`]s.
///
/// Every combination is its own type, so the force evaluation is compiled for exactly the terms
/// the scene uses; everything else lives in the [`Core`], compiled once per vector type. The
/// kernel is a value ([`AnyKernel`]): the force loop around the pairs is compiled once for the
/// three kernels, and each block of up to 64 pairs matches the kernel once and runs the pair
/// arithmetic compiled for it (docs/performance.md, "What is compiled per scheme").
#[derive(Debug)]
pub struct Solver<V: Vector, D: DensityDiffusion<V>, B: WallModel<V>, Vi: Viscosity<V>> {
    pub(crate) core: Core<V>,
    pub(crate) terms: Terms<V, D, B, Vi>,
}

impl<V: Vector, D: DensityDiffusion<V>, B: WallModel<V>, Vi: Viscosity<V>> Solver<V, D, B, Vi> {
    /// A solver over the given particles with `kernel` at the smoothing length `params.h`, with
    /// the body force `gravity` (m/s^2; zero for none). Walls are sorted by cell once (they are
    /// fixed).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        params: Params<V>,
        kernel: BuiltinKernel,
        ddt: D,
        wall_model: B,
        viscosity: Vi,
        gravity: V,
        fluid: FluidParticles<V>,
        walls: WallParticles<V>,
    ) -> Result<Self, SolverError> {
        let kernel = AnyKernel::<V>::new(kernel, params.h);
        let traits = WallTraits {
            // a wall model over no wall particles (`Walls::None`) skips the wall loops as one
            // without walls compiles them out
            present: B::PRESENT && !walls.is_empty(),
            continuity: B::WALL_CONTINUITY && wall_model.integrates_continuity(),
            no_penetration: B::PRESENT && wall_model.no_penetration(),
        };
        let n = fluid.len();
        let core = Core::new(params, gravity, traits, kernel.support(), fluid, walls)?;
        let terms = Terms::new(kernel, ddt, wall_model, viscosity, n);
        Ok(Self { core, terms })
    }

    /// The state and the operations that do not depend on the terms.
    pub fn core(&self) -> &Core<V> {
        &self.core
    }

    /// The state, mutable (wall motion, damping, shifting and periodic axes are set on it).
    pub fn core_mut(&mut self) -> &mut Core<V> {
        &mut self.core
    }

    /// The run's constants.
    pub fn params(&self) -> &Params<V> {
        &self.core.params
    }

    /// The fluid particles (`0..n_active` active).
    pub fn fluid(&self) -> &FluidParticles<V> {
        &self.core.fluid
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.core.time
    }

    /// The kernel.
    pub fn kernel(&self) -> &AnyKernel<V> {
        &self.terms.kernel
    }

    /// The combination as a checkpoint records it, e.g.
    /// `2D WendlandC2 Fourtakas DBC artificial true` (the last word: gravity is part of every
    /// force loop), followed by ` single` in single precision.
    pub fn combination(&self) -> String {
        format!(
            "{}D {} {} {} {} true{}",
            V::DIM,
            self.terms.kernel.name(),
            D::NAME,
            self.terms.wall_model.name(),
            Vi::NAME,
            if <V::Real as Real>::SINGLE { " single" } else { "" }
        )
    }

    /// The kernel sum at `x` with this solver's kernel ([`Core::kernel_sum_at`]).
    pub fn kernel_sum_at(&self, x: V::Position) -> V::Real {
        with_kernel!(&self.terms.kernel, k => self.core.kernel_sum_at(k, x))
    }

    /// The pressure at `x` ([`Core::pressure_at`]).
    pub fn pressure_at(&self, x: V::Position) -> Option<V::Real> {
        with_kernel!(&self.terms.kernel, k => self.core.pressure_at(k, x))
    }

    /// The velocity at `x` ([`Core::velocity_at`]).
    pub fn velocity_at(&self, x: V::Position) -> Option<V> {
        with_kernel!(&self.terms.kernel, k => self.core.velocity_at(k, x))
    }

    /// The free-surface height on the vertical line at `at` ([`Core::surface_elevation`]).
    pub fn surface_elevation(&self, at: &[f64], from: f64, to: f64) -> Option<f64> {
        with_kernel!(&self.terms.kernel, k => self.core.surface_elevation(k, at, from, to))
    }

    /// The force of the fluid on wall group `group` ([`Core::wall_group_force`]).
    pub fn wall_group_force(&self, group: u32) -> V {
        let visc = self.terms.viscosity;
        with_kernel!(&self.terms.kernel, k => self.core.wall_group_force(k, visc, group))
    }
}
