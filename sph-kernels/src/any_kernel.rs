//! A kernel chosen at run time among the three of this crate, bound to `h`.
//!
//! [`KernelFn<K, V>`](crate::KernelFn) compiles a kernel into the code that evaluates it. A
//! solver whose every loop is generic over `K` compiles each loop once per kernel; one that
//! holds an [`AnyKernel`] instead compiles its loops once and matches the kernel where the
//! arithmetic starts, with [`with_kernel!`](crate::with_kernel): a block of pairs' terms,
//! written generically over `K`, is then compiled once per kernel and the code around it once.
//!
//! ```
//! use sph_kernels::glam::DVec2;
//! use sph_kernels::{with_kernel, AnyKernel, BuiltinKernel, KernelFn, WendlandC4};
//!
//! let h = 0.02;
//! let any = AnyKernel::<DVec2>::new(BuiltinKernel::WendlandC4, h);
//! let fixed = KernelFn::<WendlandC4, DVec2>::new(h);
//! // the same bits as the kernel compiled in, whichever way it is called
//! assert_eq!(any.value(0.7 * h), fixed.value(0.7 * h));
//! let f = with_kernel!(&any, k => k.grad_factor(0.7 * h));
//! assert_eq!(f, fixed.grad_factor(0.7 * h));
//! assert_eq!(any.name(), "WendlandC4");
//! ```

use crate::{CubicSpline, Kernel, KernelFn, Vector, WendlandC2, WendlandC4};

/// The kernels of this crate, as a value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum BuiltinKernel {
    /// [`WendlandC2`].
    #[default]
    WendlandC2,
    /// [`WendlandC4`].
    WendlandC4,
    /// [`CubicSpline`].
    CubicSpline,
}

impl BuiltinKernel {
    /// Every kernel, in declaration order.
    pub const ALL: [BuiltinKernel; 3] = [Self::WendlandC2, Self::WendlandC4, Self::CubicSpline];

    /// The kernel's [`Kernel::NAME`].
    pub fn name(self) -> &'static str {
        match self {
            Self::WendlandC2 => WendlandC2::NAME,
            Self::WendlandC4 => WendlandC4::NAME,
            Self::CubicSpline => CubicSpline::NAME,
        }
    }
}

/// One of the [`BuiltinKernel`]s bound to a smoothing length and a dimension: a
/// [`KernelFn`] whose kernel is a value. [`with_kernel!`](crate::with_kernel) runs code
/// generic over the kernel on the one it holds; its own methods match on every call, for code
/// outside the loops.
#[derive(Clone, Copy, Debug)]
pub enum AnyKernel<V: Vector> {
    /// Wendland C2.
    WendlandC2(KernelFn<WendlandC2, V>),
    /// Wendland C4.
    WendlandC4(KernelFn<WendlandC4, V>),
    /// The cubic spline.
    CubicSpline(KernelFn<CubicSpline, V>),
}

/// Runs `$body` with `$k` bound to the [`KernelFn`] an [`AnyKernel`] (given by reference)
/// holds: the body is compiled once per kernel, and the kernel is matched once per call.
///
/// ```
/// use sph_kernels::glam::DVec3;
/// use sph_kernels::{with_kernel, AnyKernel, BuiltinKernel};
///
/// let any = AnyKernel::<DVec3>::new(BuiltinKernel::CubicSpline, 0.1);
/// let support = with_kernel!(&any, k => k.support());
/// assert_eq!(support, 0.2);
/// ```
#[macro_export]
macro_rules! with_kernel {
    ($any:expr, $k:ident => $body:expr) => {
        match $any {
            $crate::AnyKernel::WendlandC2($k) => $body,
            $crate::AnyKernel::WendlandC4($k) => $body,
            $crate::AnyKernel::CubicSpline($k) => $body,
        }
    };
}

impl<V: Vector> AnyKernel<V> {
    /// Binds `which` to smoothing length `h` (> 0) in `V::DIM` dimensions.
    pub fn new(which: BuiltinKernel, h: V::Real) -> Self {
        match which {
            BuiltinKernel::WendlandC2 => Self::WendlandC2(KernelFn::new(h)),
            BuiltinKernel::WendlandC4 => Self::WendlandC4(KernelFn::new(h)),
            BuiltinKernel::CubicSpline => Self::CubicSpline(KernelFn::new(h)),
        }
    }

    /// Which kernel it is.
    pub fn which(&self) -> BuiltinKernel {
        match self {
            Self::WendlandC2(_) => BuiltinKernel::WendlandC2,
            Self::WendlandC4(_) => BuiltinKernel::WendlandC4,
            Self::CubicSpline(_) => BuiltinKernel::CubicSpline,
        }
    }

    /// The kernel's [`Kernel::NAME`].
    pub fn name(&self) -> &'static str {
        self.which().name()
    }

    /// The smoothing length `h`.
    pub fn h(&self) -> V::Real {
        with_kernel!(self, k => k.h())
    }

    /// The support radius `2h`.
    pub fn support(&self) -> V::Real {
        with_kernel!(self, k => k.support())
    }

    /// `(2h)^2`.
    pub fn support_squared(&self) -> V::Real {
        with_kernel!(self, k => k.support_squared())
    }

    /// `W(r)` ([`KernelFn::value`]).
    pub fn value(&self, r: V::Real) -> V::Real {
        with_kernel!(self, k => k.value(r))
    }

    /// `F_ab = (1/r) dW/dr` ([`KernelFn::grad_factor`]).
    pub fn grad_factor(&self, r: V::Real) -> V::Real {
        with_kernel!(self, k => k.grad_factor(r))
    }
}
