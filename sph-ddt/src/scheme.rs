//! The trait every density diffusion scheme implements.

use crate::pair::{DdtPair, NearWall};
use core::fmt::Debug;
use sph_kernels::{Components, Vector};

/// A density diffusion term `D_a = sum_b delta h c psi_ab . grad_a W_ab V_b`
/// (docs/theory.md section 6).
///
/// The solver adds `pair_unscaled(...) * V_b` over the neighbours of `a` and multiplies the sum
/// once by [`DensityDiffusion::coefficient`] (the scheme's constant factor, so that it costs one
/// multiplication per particle, not one per pair); [`DensityDiffusion::pair`] is the product of the
/// two, the whole pair term. Schemes that need a per-particle
/// quantity first (Antuono's renormalised density gradient, `<grad rho>^L_a`) set
/// [`DensityDiffusion::NEEDS_PREPASS`]; the solver then runs one extra neighbour pass that feeds
/// [`DensityDiffusion::prepass_pair`] and stores [`DensityDiffusion::prepass_finish`] per particle,
/// and passes the two particles' values to [`DensityDiffusion::pair`]. For every other scheme that
/// pass, and its storage, are compiled out. [`DensityDiffusion::ACTIVE`] `= false` (no diffusion)
/// removes the term from the loop altogether.
pub trait DensityDiffusion<V: Vector>: Copy + Send + Sync + Debug + 'static {
    /// Name used in reports.
    const NAME: &'static str;
    /// False only for "no diffusion": the solver then compiles the term out.
    const ACTIVE: bool = true;
    /// True when the scheme needs the per-particle pre-pass.
    const NEEDS_PREPASS: bool = false;
    /// True when the scheme diffuses a shifted density, [`DensityDiffusion::diffused_density`]
    /// (Fourtakas): the solver then computes it from each particle's height where a pair takes
    /// it and passes it in [`DdtPair::rho_a`] and [`DdtPair::rho_b`]; for every other scheme
    /// those are the densities themselves.
    const SHIFTS_DENSITY: bool = false;
    /// Per-particle result of the pre-pass (`()` for schemes without one), held by the solver
    /// one array per component ([`Components`]).
    type Gradient: Copy + Send + Sync + Default + Debug + Components<V::Real>;
    /// Accumulator of the pre-pass over the neighbours of one particle.
    type Accumulator: Copy + Default;

    /// The density the pair term takes for a particle of density `rho` at height `z` (its last
    /// coordinate): `rho` itself unless [`DensityDiffusion::SHIFTS_DENSITY`]. A term
    /// `s(z_a) - s(z_b)` that a scheme adds to `rho_a - rho_b` costs one addition per particle
    /// this way instead of its arithmetic per pair.
    #[inline(always)]
    fn diffused_density(&self, rho: V::Real, _z: V::Real) -> V::Real {
        rho
    }

    /// One neighbour's contribution to the pre-pass of `a` (`V_b` is the neighbour's volume).
    #[inline(always)]
    fn prepass_pair(&self, _acc: &mut Self::Accumulator, _pair: &DdtPair<V>, _v_b: V::Real) {}

    /// Turns the accumulated sums into the per-particle value.
    #[inline(always)]
    fn prepass_finish(&self, _acc: Self::Accumulator) -> Self::Gradient {
        Self::Gradient::default()
    }

    /// The constant factor of the term (`2 delta h c0` for Molteni's form, `delta` for Ferrari's),
    /// taken out of the sum over the neighbours.
    fn coefficient(&self) -> V::Real;

    /// The pair term without [`DensityDiffusion::coefficient`]: `pair = coefficient *
    /// pair_unscaled` (the solver multiplies by `V_b`).
    fn pair_unscaled(&self, pair: &DdtPair<V>, g_a: &Self::Gradient, g_b: &Self::Gradient) -> V::Real;

    /// `delta h c psi_ab . grad_a W_ab` for one pair (multiplied by `V_b` and summed over `b`, it
    /// is `D_a`).
    #[inline(always)]
    fn pair(&self, pair: &DdtPair<V>, g_a: &Self::Gradient, g_b: &Self::Gradient) -> V::Real {
        self.coefficient() * self.pair_unscaled(pair, g_a, g_b)
    }

    /// The near-wall policy.
    fn near_wall(&self) -> NearWall;
}
