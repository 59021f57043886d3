//! Fourtakas, Dominguez, Vacondio & Rogers 2019.

use crate::pair::{DdtPair, NearWall};
use crate::scheme::DensityDiffusion;
use sph_kernels::{Real, Vector};

/// Fourtakas et al. (2019), Comput. Fluids 190:346 (DualSPHysics DensityDT 2, and 3 with
/// [`NearWall::FluidPairs`]):
/// `psi_ab = 2 ((rho_a - rho_b) + rho^H_ab) r_ab / (|r_ab|^2 + eta^2)`, with the hydrostatic
/// density difference `rho^H_ab = rho0 ((1 + rho0 g z_ab / B)^(1/gamma) - 1)`, `z_ab = z_a - z_b`,
/// `g > 0` the magnitude of the vertical gravity. It cancels the hydrostatic part of
/// `rho_a - rho_b`, so a still tank gets no diffusion, at Molteni's cost.
///
/// `rho^H_ab` is evaluated by its Taylor series to second order in `x = k z_ab`, `k = rho0 g / B`,
/// `m = 1/gamma`: `rho^H_ab = rho0 (m x + m (m-1)/2 x^2) = z_ab (a1 + a2 z_ab)`, two constants
/// folded once. Its first-order part `a1 z_ab = a1 z_a - a1 z_b` is added to each particle's
/// density once per evaluation ([`DensityDiffusion::diffused_density`], `rho' = rho + a1 z`),
/// so a pair pays only `a2 z_ab^2` on top of Molteni's term (the series to fourth order with a
/// `powf` fallback, used before 2026-12-17, cost 28 instructions a pair, more than the rest of
/// the term). The remainder is `rho0 m (m-1)(m-2)/6 x^3 (1 + xi)^(m-3)` for some
/// `xi` between 0 and `x`: at most `0.038 rho0 |x|^3 (1 - |x|)^(m-3)`, `0.27 x^2` of the leading
/// term `rho0 m x`, with `|x| <= 2 k h = 2 gamma g h / c0^2` inside the kernel support
/// (`4.9e-4` for the coarse dam break, `h = 0.028 m`, `c0 = 88.6 m/s`; `0.014` for
/// `c0 = 10 sqrt(g H)` and `h = H/10`, a relative `5e-5`). The scheme's own error on a still
/// tank is larger everywhere but at the surface itself: the pair formula treats `a` as if it
/// were at the surface, a relative error `(1 - m) k d_a` at depth `d_a`, above the remainder's
/// `0.27 (2 k h)^2` once `d_a > 1.3 k h^2` (`1e-5 m` in the dam break). The remainder is also
/// odd in `z_ab`, so it cancels pair by pair on a symmetric neighbourhood; the second-order
/// term, which does not, is kept exactly (docs/performance.md says why a first-order version
/// was rejected). [`Fourtakas::hydrostatic_difference_exact`] is the formula as published.
#[derive(Clone, Copy, Debug)]
pub struct Fourtakas<R> {
    coef: R,
    rho0: R,
    /// `rho0 g / B`.
    k: R,
    inv_gamma: R,
    /// `rho0 m k` and `rho0 m (m - 1)/2 k^2`: `rho^H_ab = z_ab (a1 + a2 z_ab)`.
    a1: R,
    a2: R,
    near_wall: NearWall,
}

impl<R: Real> Fourtakas<R> {
    /// The term for `delta`, `h`, `c0`, reference density `rho0`, vertical gravity magnitude `g`
    /// (> 0 pointing down), the Tait constant `B` and exponent `gamma`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(delta: R, h: R, c0: R, rho0: R, g: R, b: R, gamma: R, near_wall: NearWall) -> Self {
        let m = R::ONE / gamma;
        let k = rho0 * g / b;
        Self {
            coef: R::from_f64(2.0) * delta * h * c0,
            rho0,
            k,
            inv_gamma: m,
            a1: rho0 * m * k,
            a2: rho0 * m * (m - R::ONE) / R::from_f64(2.0) * k * k,
            near_wall,
        }
    }

    /// The hydrostatic density difference `rho^H_ab` for a height difference `z_ab`, to second
    /// order in `k z_ab` (the type's documentation gives the remainder).
    #[inline(always)]
    pub fn hydrostatic_difference(&self, z_ab: R) -> R {
        z_ab * (self.a1 + self.a2 * z_ab)
    }

    /// `rho^H_ab = rho0 ((1 + k z_ab)^(1/gamma) - 1)` as published (one `powf`): the reference for
    /// [`Fourtakas::hydrostatic_difference`].
    pub fn hydrostatic_difference_exact(&self, z_ab: R) -> R {
        self.rho0 * ((R::ONE + self.k * z_ab).powf(self.inv_gamma) - R::ONE)
    }
}

impl<V: Vector> DensityDiffusion<V> for Fourtakas<V::Real> {
    const NAME: &'static str = "Fourtakas";
    const SHIFTS_DENSITY: bool = true;
    type Gradient = ();
    type Accumulator = ();
    #[inline(always)]
    fn coefficient(&self) -> V::Real {
        self.coef
    }
    /// `rho + a1 z`: the first-order part of `rho^H_ab = z_ab (a1 + a2 z_ab)` is
    /// `a1 (z_a - z_b)`, so it joins each particle's density once, and the pair adds only
    /// `a2 z_ab^2` ([`Fourtakas::hydrostatic_difference`] is the sum of the two).
    #[inline(always)]
    fn diffused_density(&self, rho: V::Real, z: V::Real) -> V::Real {
        rho + self.a1 * z
    }
    /// `(rho'_a - rho'_b + a2 z_ab^2) F_ab r^2 / (r^2 + eta^2)` with the shifted densities
    /// `rho' = rho + a1 z` ([`DensityDiffusion::diffused_density`]).
    #[inline(always)]
    fn pair_unscaled(&self, p: &DdtPair<V>, _: &(), _: &()) -> V::Real {
        let z = p.r_ab.vertical();
        (p.rho_a - p.rho_b + self.a2 * (z * z)) * p.f_ab * p.r2 * p.inv_r2_eta2
    }
    fn near_wall(&self) -> NearWall {
        self.near_wall
    }
}
