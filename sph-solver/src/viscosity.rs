//! Viscosity models, each a zero-cost type the force loop is generic over.

use core::fmt::Debug;
use sph_kernels::{Real, Vector};

/// One pair `(a, b)` as a viscosity model sees it.
#[derive(Clone, Copy, Debug)]
pub struct ViscPair<V: Vector> {
    /// `r_ab`.
    pub r_ab: V,
    /// `v_ab = v_a - v_b`.
    pub v_ab: V,
    /// `grad_a W_ab`.
    pub grad: V,
    /// `v_ab . r_ab / (r^2 + eta^2)`.
    pub vr_over_r2: V::Real,
    /// `1 / (r^2 + eta^2)`.
    pub inv_r2_eta2: V::Real,
    /// Densities.
    pub rho_a: V::Real,
    /// Density of b.
    pub rho_b: V::Real,
    /// Sound speeds.
    pub c_a: V::Real,
    /// Sound speed of b.
    pub c_b: V::Real,
    /// Mass of `b`, or that mass over a factor the caller multiplies the result by afterwards
    /// (the acceleration is linear in it): the force loop passes `m_b / m`, 1 for a fluid
    /// neighbour, and multiplies each particle's sum by `m` once.
    pub m_b: V::Real,
}

/// A viscosity model: the acceleration of `a` due to `b`.
pub trait Viscosity<V: Vector>: Copy + Send + Sync + Debug + 'static {
    /// Name used in reports.
    const NAME: &'static str;
    /// False for an inviscid run: the term is compiled out.
    const ACTIVE: bool = true;
    /// The contribution of `b` to `dv_a/dt`.
    fn acceleration(&self, p: &ViscPair<V>) -> V;
}

/// No viscosity.
#[derive(Clone, Copy, Debug, Default)]
pub struct Inviscid;

impl<V: Vector> Viscosity<V> for Inviscid {
    const NAME: &'static str = "none";
    const ACTIVE: bool = false;
    #[inline(always)]
    fn acceleration(&self, _: &ViscPair<V>) -> V {
        V::ZERO
    }
}

/// Monaghan (1992) artificial viscosity: `Pi_ab = -alpha c_bar mu_ab / rho_bar_ab` when
/// `v_ab . r_ab < 0`, else 0, with `mu_ab = h v_ab . r_ab / (r^2 + eta^2)`,
/// `c_bar = (c_a + c_b)/2`, `rho_bar = (rho_a + rho_b)/2`; the acceleration is
/// `-m_b Pi_ab grad_a W_ab`. Equivalent kinematic viscosity `nu = alpha h c0 / (2d + 4)`.
#[derive(Clone, Copy, Debug)]
pub struct Artificial<R> {
    /// `alpha` (0.01-0.05).
    pub alpha: R,
    /// Smoothing length `h`.
    pub h: R,
}

impl<V: Vector> Viscosity<V> for Artificial<V::Real> {
    const NAME: &'static str = "artificial";
    #[inline(always)]
    fn acceleration(&self, p: &ViscPair<V>) -> V {
        if p.vr_over_r2 < V::Real::ZERO {
            let mu = self.h * p.vr_over_r2;
            // -alpha c_bar mu / rho_bar with the halves folded: c_bar / rho_bar = (c_a+c_b)/(rho_a+rho_b)
            let pi = -self.alpha * (p.c_a + p.c_b) * mu / (p.rho_a + p.rho_b);
            p.grad * (-p.m_b * pi)
        } else {
            V::ZERO
        }
    }
}

/// Laminar viscosity, Lo & Shao (2002):
/// `sum_b m_b 4 nu0 (r_ab . grad_a W_ab) / ((rho_a + rho_b)(r^2 + eta^2)) v_ab`.
#[derive(Clone, Copy, Debug)]
pub struct Laminar<R> {
    /// Kinematic viscosity `nu0` (m^2/s).
    pub nu0: R,
}

impl<V: Vector> Viscosity<V> for Laminar<V::Real> {
    const NAME: &'static str = "laminar";
    #[inline(always)]
    fn acceleration(&self, p: &ViscPair<V>) -> V {
        let four = V::Real::from_f64(4.0);
        let s = p.m_b * four * self.nu0 * p.r_ab.dot(p.grad) * p.inv_r2_eta2 / (p.rho_a + p.rho_b);
        p.v_ab * s
    }
}
