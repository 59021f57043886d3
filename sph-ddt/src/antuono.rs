//! Antuono, Colagrossi & Marrone: delta-SPH.

use crate::gradient::GradientSums;
use crate::pair::{DdtPair, NearWall};
use crate::scheme::DensityDiffusion;
use sph_kernels::{Real, Vector};

/// Antuono et al. (2010), Comput. Phys. Commun. 181:532, and (2012) 183:2570 (delta-SPH):
/// `psi_ab = 2 (rho_a - rho_b) r_ab / (|r_ab|^2 + eta^2) - (<grad rho>^L_a + <grad rho>^L_b)`,
/// with the renormalised density gradient
/// `<grad rho>^L_a = L_a sum_b (rho_b - rho_a) grad_a W_ab V_b`,
/// `L_a = [sum_b V_b (r_b - r_a) (x) grad_a W_ab]^-1` (computed in the pre-pass over fluid
/// neighbours). The gradient term removes the linear part of the density field, so a
/// hydrostatic state gets no diffusion, at the cost of one more neighbour pass.
///
/// Regularisation: `r^2 / (r^2 + eta^2)` multiplies the whole bracket (both the density
/// difference and the gradient term), so that an exactly linear field, whose renormalised
/// gradients are exact, gets `D_a = 0` pair by pair; regularising the first term alone leaves
/// `-2 delta h c0 F_ab (G . r_ab) eta^2 / (r^2 + eta^2)` per pair (found by the property suite).
///
/// Fallback for a truncated support: [`GradientSums::renormalised`].
#[derive(Clone, Copy, Debug)]
pub struct Antuono<R> {
    /// `delta h c0`.
    coef: R,
    near_wall: NearWall,
}

impl<R: Real> Antuono<R> {
    /// The term with coefficient `delta` (0.1 typical), smoothing length `h` and sound speed `c0`.
    pub fn new(delta: R, h: R, c0: R, near_wall: NearWall) -> Self {
        Self {
            coef: delta * h * c0,
            near_wall,
        }
    }
}

impl<V: Vector> DensityDiffusion<V> for Antuono<V::Real> {
    const NAME: &'static str = "Antuono";
    const NEEDS_PREPASS: bool = true;
    type Gradient = V;
    type Accumulator = GradientSums<V>;

    #[inline(always)]
    fn prepass_pair(&self, acc: &mut GradientSums<V>, p: &DdtPair<V>, v_b: V::Real) {
        acc.add(p, v_b);
    }

    #[inline(always)]
    fn prepass_finish(&self, acc: GradientSums<V>) -> V {
        acc.renormalised()
    }

    #[inline(always)]
    fn coefficient(&self) -> V::Real {
        self.coef
    }

    #[inline(always)]
    fn pair_unscaled(&self, p: &DdtPair<V>, g_a: &V, g_b: &V) -> V::Real {
        let two = V::Real::from_f64(2.0);
        // psi . grad W = F r^2 / (r^2 + eta^2) (2 (rho_a - rho_b) - (g_a + g_b) . r_ab)
        p.f_ab * p.r2 * p.inv_r2_eta2 * (two * (p.rho_a - p.rho_b) - (*g_a + *g_b).dot(p.r_ab))
    }

    fn near_wall(&self) -> NearWall {
        self.near_wall
    }
}
