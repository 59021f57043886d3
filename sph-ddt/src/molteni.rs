//! Molteni & Colagrossi 2009.

use crate::pair::{DdtPair, NearWall};
use crate::scheme::DensityDiffusion;
use sph_kernels::{Real, Vector};

/// Molteni & Colagrossi (2009), Comput. Phys. Commun. 180:861:
/// `psi_ab = 2 (rho_a - rho_b) r_ab / (|r_ab|^2 + eta^2)`, so that
/// `delta h c0 psi_ab . grad_a W_ab = 2 delta h c0 (rho_a - rho_b) F_ab r^2 / (r^2 + eta^2)`
/// (DualSPHysics DensityDT 1). Cheapest; not consistent at the free surface, where a resting
/// tank drifts.
#[derive(Clone, Copy, Debug)]
pub struct Molteni<R> {
    /// `2 delta h c0`.
    coef: R,
    near_wall: NearWall,
}

impl<R: Real> Molteni<R> {
    /// The term with coefficient `delta` (0.1 typical), smoothing length `h` and sound speed `c0`.
    pub fn new(delta: R, h: R, c0: R, near_wall: NearWall) -> Self {
        Self {
            coef: R::from_f64(2.0) * delta * h * c0,
            near_wall,
        }
    }
}

impl<V: Vector> DensityDiffusion<V> for Molteni<V::Real> {
    const NAME: &'static str = "Molteni";
    type Gradient = ();
    type Accumulator = ();
    #[inline(always)]
    fn coefficient(&self) -> V::Real {
        self.coef
    }
    #[inline(always)]
    fn pair_unscaled(&self, p: &DdtPair<V>, _: &(), _: &()) -> V::Real {
        (p.rho_a - p.rho_b) * p.f_ab * p.r2 * p.inv_r2_eta2
    }
    fn near_wall(&self) -> NearWall {
        self.near_wall
    }
}
