//! No density diffusion.

use crate::pair::{DdtPair, NearWall};
use crate::scheme::DensityDiffusion;
use sph_kernels::{Real, Vector};

/// No density diffusion: `D_a = 0`. The solver's loop contains no diffusion code at all.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoDiffusion;

impl<V: Vector> DensityDiffusion<V> for NoDiffusion {
    const NAME: &'static str = "none";
    const ACTIVE: bool = false;
    type Gradient = ();
    type Accumulator = ();
    #[inline(always)]
    fn coefficient(&self) -> V::Real {
        V::Real::ZERO
    }
    #[inline(always)]
    fn pair_unscaled(&self, _: &DdtPair<V>, _: &(), _: &()) -> V::Real {
        V::Real::ZERO
    }
    fn near_wall(&self) -> NearWall {
        NearWall::SwitchOff
    }
}
