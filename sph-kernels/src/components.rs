//! Values made of a fixed number of reals, so that buffers of them can be held one array per
//! component (structure of arrays) by code generic over what the value is.

use crate::real::Real;
use crate::vector::Vector;

/// A value of [`Components::COUNT`] reals of type `R`: `()` has none, a [`Vector`] its `DIM`.
///
/// A solver that keeps a per-particle quantity of a generic type (a density diffusion scheme's
/// gradient, or nothing) stores it in per-component arrays through this trait, so that a loop
/// over pairs reads each component with unit stride, as it reads the other fields, and the
/// compiler can put consecutive pairs in SIMD lanes.
///
/// ```
/// use sph_kernels::glam::DVec2;
/// use sph_kernels::Components;
///
/// let v = DVec2::new(1.0, -2.0);
/// assert_eq!(<DVec2 as Components<f64>>::COUNT, 2);
/// assert_eq!(v.component(1), -2.0);
/// assert_eq!(DVec2::from_components(|d| v.component(d)), v);
/// assert_eq!(<() as Components<f64>>::COUNT, 0);
/// ```
pub trait Components<R: Real>: Copy {
    /// The number of components, at most 3.
    const COUNT: usize;
    /// Component `d < COUNT`.
    fn component(&self, d: usize) -> R;
    /// The value whose component `d` is `f(d)`, for `d < COUNT`.
    fn from_components(f: impl FnMut(usize) -> R) -> Self;
}

impl<R: Real> Components<R> for () {
    const COUNT: usize = 0;
    #[inline(always)]
    fn component(&self, _d: usize) -> R {
        R::ZERO
    }
    #[inline(always)]
    fn from_components(_f: impl FnMut(usize) -> R) -> Self {}
}

impl<V: Vector> Components<V::Real> for V {
    const COUNT: usize = V::DIM;
    #[inline(always)]
    fn component(&self, d: usize) -> V::Real {
        self.get(d)
    }
    #[inline(always)]
    fn from_components(f: impl FnMut(usize) -> V::Real) -> Self {
        V::from_fn(f)
    }
}
