//! Values made of a fixed number of reals, so that buffers of them can be held one array per
//! component (structure of arrays) by code generic over what the value is.

use crate::real::Real;
use crate::vector::Vector;

/// A value of [`Components::COUNT`] reals of type `R`: `()` has none, a [`Vector`] its `DIM`.
///
/// A solver that keeps a per-particle quantity of a generic type (a density diffusion scheme's
/// gradient, or nothing) stores `N` of them in [`Components::Arrays`], one array per component,
/// so that a loop over pairs reads each component with unit stride, as it reads the other
/// fields, and the compiler can put consecutive pairs in SIMD lanes; for `()` the storage is
/// nothing at all.
///
/// ```
/// use sph_kernels::glam::DVec2;
/// use sph_kernels::Components;
///
/// let v = DVec2::new(1.0, -2.0);
/// assert_eq!(<DVec2 as Components<f64>>::COUNT, 2);
/// assert_eq!(v.component(1), -2.0);
/// assert_eq!(DVec2::from_components(|d| v.component(d)), v);
///
/// let mut lanes = <DVec2 as Components<f64>>::zeroed::<4>();
/// DVec2::store(&mut lanes, 3, v);
/// assert_eq!(DVec2::load(&lanes, 3), v);
/// assert_eq!(DVec2::load(&lanes, 0), DVec2::ZERO);
/// assert_eq!(core::mem::size_of::<<() as Components<f64>>::Arrays<64>>(), 0);
/// ```
pub trait Components<R: Real>: Copy {
    /// The number of components.
    const COUNT: usize;
    /// `N` values, one array of `N` per component.
    type Arrays<const N: usize>: Copy;
    /// Component `d < COUNT`.
    fn component(&self, d: usize) -> R;
    /// The value whose component `d` is `f(d)`, for `d < COUNT`.
    fn from_components(f: impl FnMut(usize) -> R) -> Self;
    /// Storage for `N` values, all zero.
    fn zeroed<const N: usize>() -> Self::Arrays<N>;
    /// Writes `v` at `i < N`.
    fn store<const N: usize>(arrays: &mut Self::Arrays<N>, i: usize, v: Self);
    /// The value at `i < N`.
    fn load<const N: usize>(arrays: &Self::Arrays<N>, i: usize) -> Self;
}

impl<R: Real> Components<R> for () {
    const COUNT: usize = 0;
    type Arrays<const N: usize> = ();
    #[inline(always)]
    fn component(&self, _d: usize) -> R {
        R::ZERO
    }
    #[inline(always)]
    fn from_components(_f: impl FnMut(usize) -> R) -> Self {}
    #[inline(always)]
    fn zeroed<const N: usize>() -> Self::Arrays<N> {}
    #[inline(always)]
    fn store<const N: usize>(_arrays: &mut (), _i: usize, _v: ()) {}
    #[inline(always)]
    fn load<const N: usize>(_arrays: &(), _i: usize) {}
}

impl<V: Vector> Components<V::Real> for V {
    const COUNT: usize = V::DIM;
    /// Three arrays whatever the dimension (a 2D vector leaves the third at zero).
    type Arrays<const N: usize> = [[V::Real; N]; 3];
    #[inline(always)]
    fn component(&self, d: usize) -> V::Real {
        self.get(d)
    }
    #[inline(always)]
    fn from_components(f: impl FnMut(usize) -> V::Real) -> Self {
        V::from_fn(f)
    }
    #[inline(always)]
    fn zeroed<const N: usize>() -> Self::Arrays<N> {
        [[V::Real::ZERO; N]; 3]
    }
    /// Written out for each component rather than as a loop: a loop over the components would
    /// be the one the compiler vectorises (or not) inside a loop over pairs.
    #[inline(always)]
    fn store<const N: usize>(arrays: &mut Self::Arrays<N>, i: usize, v: Self) {
        arrays[0][i] = v.get(0);
        if V::DIM > 1 {
            arrays[1][i] = v.get(1);
        }
        if V::DIM > 2 {
            arrays[2][i] = v.get(2);
        }
    }
    #[inline(always)]
    fn load<const N: usize>(arrays: &Self::Arrays<N>, i: usize) -> Self {
        V::from_fn(|d| arrays[d][i])
    }
}
