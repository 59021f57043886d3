//! [`AnyKernel`] is the kernel it holds: for each built-in kernel, in 2D and 3D and in both
//! precisions, its value, gradient factor, support and name are bitwise those of the
//! [`KernelFn`] compiled for that kernel, called directly or through [`with_kernel!`].

use glam::{DVec2, DVec3, Vec2, Vec3};
use proptest::prelude::*;
use sph_kernels::{
    with_kernel, AnyKernel, BuiltinKernel, CubicSpline, Kernel, KernelFn, Real, Vector, WendlandC2,
    WendlandC4,
};

/// `AnyKernel::new(which, h)` against `KernelFn::<K, V>::new(h)` at `r = s h`.
fn same_as<K: Kernel, V: Vector>(which: BuiltinKernel, h: f64, s: f64) -> Result<(), TestCaseError> {
    let r = <V::Real as Real>::from_f64;
    let any = AnyKernel::<V>::new(which, r(h));
    let fixed = KernelFn::<K, V>::new(r(h));
    let x = r(s * h);
    let bits = |v: V::Real| v.to_f64().to_bits();
    prop_assert_eq!(any.which(), which);
    prop_assert_eq!(any.name(), K::NAME);
    prop_assert_eq!(which.name(), K::NAME);
    prop_assert_eq!(bits(any.value(x)), bits(fixed.value(x)));
    prop_assert_eq!(bits(any.grad_factor(x)), bits(fixed.grad_factor(x)));
    prop_assert_eq!(bits(with_kernel!(&any, k => k.value(x))), bits(fixed.value(x)));
    prop_assert_eq!(
        bits(with_kernel!(&any, k => k.grad_factor(x))),
        bits(fixed.grad_factor(x))
    );
    prop_assert_eq!(bits(any.h()), bits(fixed.h()));
    prop_assert_eq!(bits(any.support()), bits(fixed.support()));
    prop_assert_eq!(bits(any.support_squared()), bits(fixed.support_squared()));
    Ok(())
}

fn all<V: Vector>(h: f64, s: f64) -> Result<(), TestCaseError> {
    same_as::<WendlandC2, V>(BuiltinKernel::WendlandC2, h, s)?;
    same_as::<WendlandC4, V>(BuiltinKernel::WendlandC4, h, s)?;
    same_as::<CubicSpline, V>(BuiltinKernel::CubicSpline, h, s)
}

proptest! {
    #[test]
    fn any_kernel_is_the_kernel_it_holds(h in 1e-3f64..1.0, s in 0.0f64..2.5) {
        all::<DVec2>(h, s)?;
        all::<DVec3>(h, s)?;
        all::<Vec2>(h, s)?;
        all::<Vec3>(h, s)?;
    }
}

#[test]
fn every_builtin_kernel_is_listed_once() {
    let names: Vec<&str> = BuiltinKernel::ALL.iter().map(|k| k.name()).collect();
    assert_eq!(names, [WendlandC2::NAME, WendlandC4::NAME, CubicSpline::NAME]);
    assert_eq!(BuiltinKernel::default(), BuiltinKernel::WendlandC2);
}
