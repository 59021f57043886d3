//! The pair terms: what one neighbour `b` adds to the sums of a fluid particle `a`, the same
//! function for a fluid neighbour and a wall neighbour (docs/theory.md sections 2, 3, 5 and 6).
//!
//! For a neighbour of mass `m_b = w_b m` (`w_b = 1` for fluid; the wall particle's weight for
//! walls, 0 where the later mDBC variant switched it off), with `grad_a W_ab = F_ab r_ab`:
//!
//! - continuity: `sum_b w_b v_ab . r_ab F_ab` (times `m` at the end);
//! - momentum: `-sum_b w_b (p_a + p_b) / (rho_a rho_b) grad_a W_ab` plus the viscous term
//!   `Pi_ab` of the case (times `m` at the end);
//! - diffusion: `sum_b psi_ab w_b / rho_b`, the scheme's unscaled pair term (times its
//!   coefficient and `m` at the end: `sph_ddt::DensityDiffusion`);
//! - the time-step limit `max_b |v_ab . r_ab / (r^2 + eta^2)|`.
//!
//! A pair's terms are [`PairTerms::term`], a function of the pair alone, and join the sums in
//! [`PairSums::take`]: the force loop computes the terms of a block of pairs in SIMD lanes and
//! adds them one by one (`pair_block.rs`).
//!
//! The masses are factored out of the sums, so each particle multiplies by `m` once instead of
//! three times a pair. A factor `w_b = 1` is exact in floating point, so a fluid pair computes
//! bitwise what a loop written for fluid pairs alone would.

use crate::eos::Tait;
use crate::viscosity::{ViscPair, Viscosity};
use sph_ddt::{DdtPair, DensityDiffusion};
#[cfg(doc)]
use sph_kernels::AnyKernel;
use sph_kernels::{Kernel, KernelFn, Real, Vector};

/// The sums of one fluid particle's force loop over its neighbours, each without the particle
/// mass `m`, which multiplies it once at the end.
#[derive(Clone, Copy)]
pub(crate) struct PairSums<V: Vector> {
    /// `dv_a/dt` without gravity, over `m`.
    pub acc: V,
    /// The continuity sum over `m`.
    pub cont: V::Real,
    /// The diffusion sum without the scheme's coefficient and the mass.
    pub diff: V::Real,
    /// `max_b |v_ab . r_ab / (r^2 + eta^2)|`, for the time step.
    pub vmax: V::Real,
    /// The wall pairs summed (a count, not a flag: a `bool` here leaves seven bytes of
    /// padding, which the copies of the sums between row scans move as overlapping loads that
    /// wait for the previous store).
    pub wall_pairs: usize,
}

impl<V: Vector> PairSums<V> {
    /// Nothing summed yet.
    pub const ZERO: Self = PairSums {
        acc: V::ZERO,
        cont: <V::Real as Real>::ZERO,
        diff: <V::Real as Real>::ZERO,
        vmax: <V::Real as Real>::ZERO,
        wall_pairs: 0,
    };
}

/// The particle `a` whose sums are taken.
#[derive(Clone, Copy)]
pub(crate) struct Centre<V: Vector, G> {
    pub vel: V,
    pub rho: V::Real,
    pub inv_rho: V::Real,
    pub press: V::Real,
    /// `c(rho_a)`.
    pub c: V::Real,
    /// `rho_a` as the diffusion term takes it (`DensityDiffusion::diffused_density`).
    pub rho_ddt: V::Real,
    /// `a`'s diffusion gradient (schemes with a pre-pass; the default otherwise).
    pub grad: G,
}

/// A neighbour `b` of `a`.
#[derive(Clone, Copy)]
pub(crate) struct Neighbour<V: Vector, G> {
    pub vel: V,
    pub rho: V::Real,
    pub press: V::Real,
    /// `m_b / m`.
    pub weight: V::Real,
    /// `b`'s diffusion gradient (the default for a wall particle, which has none).
    pub grad: G,
}

/// The distance terms of one pair: `r_ab`, `r^2`, `F_ab` and `1 / (r^2 + eta^2)`.
#[derive(Clone, Copy)]
pub(crate) struct PairGeometry<V: Vector> {
    pub r_ab: V,
    pub r2: V::Real,
    pub f_ab: V::Real,
    pub inv_r2_eta2: V::Real,
}

/// The constants every pair of one force evaluation shares. The kernel `Kn` is a
/// [`KernelFn`] where pairs are computed, or the [`AnyKernel`] the solver holds, which a block
/// of pairs matches once ([`PairTerms::with_kernel`]) before it computes its terms.
#[derive(Clone, Copy)]
pub(crate) struct PairTerms<V: Vector, Kn, D, Vi> {
    pub kernel: Kn,
    pub eos: Tait<V::Real>,
    /// `eta^2 = 0.01 h^2`.
    pub eta2: V::Real,
    pub ddt: D,
    pub visc: Vi,
}

/// `max(m, x)` where a NaN `x` leaves `m`, as `f64::max` would, in one comparison (`f64::max`
/// also handles a NaN `m`, which the running maximum, starting at 0, never is: six instructions
/// instead of one on x86-64).
#[inline(always)]
fn larger<R: Real>(m: R, x: R) -> R {
    if x > m {
        x
    } else {
        m
    }
}

impl<V: Vector, Kn, D: Copy, Vi: Copy> PairTerms<V, Kn, D, Vi> {
    /// The same constants with `kernel`.
    #[inline(always)]
    pub fn with_kernel<K2>(&self, kernel: K2) -> PairTerms<V, K2, D, Vi> {
        PairTerms {
            kernel,
            eos: self.eos,
            eta2: self.eta2,
            ddt: self.ddt,
            visc: self.visc,
        }
    }
}

impl<V, K, D, Vi> PairTerms<V, KernelFn<K, V>, D, Vi>
where
    V: Vector,
    K: Kernel,
    D: DensityDiffusion<V>,
{
    /// The distance terms of the pair at offset `r_ab`, `r2 = |r_ab|^2`.
    #[inline(always)]
    pub fn geometry(&self, r_ab: V, r2: V::Real) -> PairGeometry<V> {
        PairGeometry {
            r_ab,
            r2,
            f_ab: self.kernel.grad_factor(r2.sqrt()),
            inv_r2_eta2: V::Real::ONE / (r2 + self.eta2),
        }
    }

    /// The pair as the diffusion term sees it: the densities it diffuses (`rho_ddt_*`) and the
    /// sound speeds `c_a` and `c(rho_b)` of the densities themselves.
    #[inline(always)]
    pub fn ddt_pair(
        &self,
        g: &PairGeometry<V>,
        rho_ddt_a: V::Real,
        c_a: V::Real,
        rho_ddt_b: V::Real,
        rho_b: V::Real,
    ) -> DdtPair<V> {
        DdtPair {
            r_ab: g.r_ab,
            r2: g.r2,
            inv_r2_eta2: g.inv_r2_eta2,
            f_ab: g.f_ab,
            rho_a: rho_ddt_a,
            rho_b: rho_ddt_b,
            c_a,
            c_b: self.eos.sound_speed(rho_b),
        }
    }
}

impl<V, K, D, Vi> PairTerms<V, KernelFn<K, V>, D, Vi>
where
    V: Vector,
    K: Kernel,
    D: DensityDiffusion<V>,
    Vi: Viscosity<V>,
{
    /// The pair `(a, b)`'s terms, before they join the sums ([`PairSums::take`]): a function
    /// of the pair alone, so a block of pairs is one loop without a dependence between its
    /// iterations, which the compiler vectorises (`pair_block.rs`). The diffusion term is
    /// computed for every pair (`rho_ddt_b`: `b`'s density as the scheme diffuses it); whether
    /// it joins the sums is [`PairSums::take`]'s flag.
    #[inline(always)]
    pub fn term(
        &self,
        a: &Centre<V, D::Gradient>,
        b: &Neighbour<V, D::Gradient>,
        g: PairGeometry<V>,
        rho_ddt_b: V::Real,
    ) -> PairTerm<V> {
        let inv_rho_b = V::Real::ONE / b.rho;
        let grad = g.r_ab * g.f_ab;
        let v_ab = a.vel - b.vel;
        let vr = v_ab.dot(g.r_ab);
        let vr_over = vr * g.inv_r2_eta2;
        let mut t = PairTerm {
            press: grad * (b.weight * (a.press + b.press) * a.inv_rho * inv_rho_b),
            visc: V::ZERO,
            cont: b.weight * vr * g.f_ab,
            diff: V::Real::ZERO,
            vr: vr_over.abs(),
        };
        if Vi::ACTIVE {
            t.visc = self.visc.acceleration(&ViscPair {
                r_ab: g.r_ab,
                v_ab,
                grad,
                vr_over_r2: vr_over,
                inv_r2_eta2: g.inv_r2_eta2,
                rho_a: a.rho,
                rho_b: b.rho,
                c_a: a.c,
                c_b: self.eos.sound_speed(b.rho),
                m_b: b.weight,
            });
        }
        if D::ACTIVE {
            let pair = self.ddt_pair(&g, a.rho_ddt, a.c, rho_ddt_b, b.rho);
            t.diff = self.ddt.pair_unscaled(&pair, &a.grad, &b.grad) * (b.weight * inv_rho_b);
        }
        t
    }
}

/// One pair's terms ([`PairTerms::term`]), each as it joins its sum in [`PairSums::take`].
#[derive(Clone, Copy)]
pub(crate) struct PairTerm<V: Vector> {
    /// The pressure term, `w_b (p_a + p_b) / (rho_a rho_b) grad_a W_ab` (subtracted).
    pub press: V,
    /// The viscous acceleration over `m` (added; zero for an inviscid case).
    pub visc: V,
    /// `w_b v_ab . r_ab F_ab`.
    pub cont: V::Real,
    /// The diffusion term without its coefficient and `m`.
    pub diff: V::Real,
    /// `|v_ab . r_ab / (r^2 + eta^2)|`.
    pub vr: V::Real,
}

impl<V: Vector> PairSums<V> {
    /// The sums with one pair's terms added: the maximum, the continuity sum, the pressure
    /// term subtracted from the acceleration, the viscous term added, and the diffusion sum.
    /// `diffuse` says whether the diffusion term joins the sums (it is computed for every pair).
    #[inline(always)]
    pub fn take<D: DensityDiffusion<V>, Vi: Viscosity<V>>(mut self, t: &PairTerm<V>, diffuse: bool) -> Self {
        self.vmax = larger(self.vmax, t.vr);
        self.cont += t.cont;
        self.acc -= t.press;
        if Vi::ACTIVE {
            self.acc += t.visc;
        }
        if D::ACTIVE && diffuse {
            self.diff += t.diff;
        }
        self
    }
}
