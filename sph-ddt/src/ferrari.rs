//! Ferrari, Dumbser, Toro & Armanini 2009.

use crate::pair::{DdtPair, NearWall};
use crate::scheme::DensityDiffusion;
use sph_kernels::{Real, Vector};

/// Ferrari et al. (2009), Comput. Fluids 38:1203: the density diffusion of a Rusanov flux,
/// `psi_ab = (rho_a - rho_b) r_ab / (h |r_ab|)` with the pair's largest sound speed
/// `c = max(c_a, c_b)`, so that
/// `delta h c psi_ab . grad_a W_ab = delta max(c_a, c_b) (rho_a - rho_b) F_ab |r_ab|`.
///
/// Coefficient: the Rusanov flux's dissipation `max(c_a, c_b) (rho_a - rho_b) / 2` across each
/// pair interface, summed with the SPH divergence, gives coefficient 1 (as TitSolver's Ferrari
/// term); TrixiParticles.jl writes `(rho_a - rho_b)/(h_a + h_b)` with the constant `c0`, half of
/// it. This project takes coefficient 1 and `delta = 1` by default (the scheme is meant to be
/// parameter free); `delta` remains a multiplier for sensitivity studies. docs/theory.md gives
/// the comparison.
#[derive(Clone, Copy, Debug)]
pub struct Ferrari<R> {
    delta: R,
    near_wall: NearWall,
}

impl<R: Real> Ferrari<R> {
    /// The term with multiplier `delta` (1 for the scheme as published).
    pub fn new(delta: R, near_wall: NearWall) -> Self {
        Self { delta, near_wall }
    }
}

impl<V: Vector> DensityDiffusion<V> for Ferrari<V::Real> {
    const NAME: &'static str = "Ferrari";
    type Gradient = ();
    type Accumulator = ();
    #[inline(always)]
    fn coefficient(&self) -> V::Real {
        self.delta
    }
    #[inline(always)]
    fn pair_unscaled(&self, p: &DdtPair<V>, _: &(), _: &()) -> V::Real {
        // (r_ab . grad W) / |r_ab| = F_ab |r_ab|
        p.c_a.max(p.c_b) * (p.rho_a - p.rho_b) * p.f_ab * p.r2.sqrt()
    }
    fn near_wall(&self) -> NearWall {
        self.near_wall
    }
}
