//! # sph-kernels
//!
//! The bottom layer of the SPH workspace: a scalar trait ([`Real`]), a dimension trait
//! ([`Vector`], implemented for glam's `DVec2`, `DVec3`, `Vec2` and `Vec3`), and the smoothing kernels as
//! zero-sized types ([`WendlandC2`], [`WendlandC4`], [`CubicSpline`]) whose functions inline,
//! and [`AnyKernel`], one of them chosen at run time, with [`with_kernel!`] to run code
//! compiled for the one it holds.
//!
//! ## Formulas
//! With `q = r/h`, support radius `2h` (the DualSPHysics convention):
//!
//! | kernel | `w(q)` | `alpha_2` | `alpha_3` |
//! |---|---|---|---|
//! | Wendland C2 | `(1-q/2)^4 (2q+1)` | `7/(4 pi h^2)` | `21/(16 pi h^3)` |
//! | Wendland C4 | `(1-q/2)^6 (35q^2/12 + 3q + 1)` | `9/(4 pi h^2)` | `495/(256 pi h^3)` |
//! | cubic spline | `1 - 1.5q^2 + 0.75q^3`, `(2-q)^3/4` | `10/(7 pi h^2)` | `1/(pi h^3)` |
//!
//! `W = alpha_d w(q)` and `grad_a W_ab = F_ab r_ab` with `F_ab = alpha_d ((1/q) dw/dq) / h^2 < 0`
//! (Wendland 1995; Dehnen & Aly 2012).
//!
//! ## Example
//! A kernel integrates to one: summed over a fine lattice of spacing `dx`, `sum W dx^2` is one
//! to the lattice-sum error, and the gradient factor is `(1/r) dW/dr`.
//! ```
//! use sph_kernels::glam::DVec2;
//! use sph_kernels::{KernelFn, WendlandC2};
//!
//! let h = 2f64.sqrt() * 0.01;
//! let w = KernelFn::<WendlandC2, DVec2>::new(h);
//! // W(0) = 7 / (4 pi h^2), and nothing at the support radius 2h
//! assert!((w.value(0.0) - 7.0 / (4.0 * std::f64::consts::PI * h * h)).abs() < 1e-9);
//! assert_eq!(w.value(w.support()), 0.0);
//!
//! let dx = h / 20.0;
//! let n = 41; // lattice points up to 41 dx = 2.05 h from the origin
//! let mut sum = 0.0;
//! for i in -n..=n {
//!     for j in -n..=n {
//!         sum += w.value(DVec2::new(i as f64 * dx, j as f64 * dx).length()) * dx * dx;
//!     }
//! }
//! assert!((sum - 1.0).abs() < 1e-7, "sum W dx^2 = {sum}");
//!
//! // grad_a W_ab = F_ab r_ab with F_ab = (1/r) dW/dr < 0: compare with a central difference
//! let r_ab = DVec2::new(0.6 * h, 0.8 * h); // |r_ab| = h
//! let e = 1e-6 * h;
//! let dw_dr = (w.value(h + e) - w.value(h - e)) / (2.0 * e);
//! let grad = w.gradient(r_ab);
//! assert!((grad - r_ab * (dw_dr / h)).length() < 1e-8 * grad.length());
//! assert!(grad.dot(r_ab) < 0.0);
//! ```
#![warn(missing_docs)]

mod any_kernel;
mod components;
mod kernel;
mod kernels;
mod real;
mod vector;

pub use any_kernel::{AnyKernel, BuiltinKernel};
pub use components::Components;
pub use glam;
pub use kernel::{Kernel, KernelFn};
pub use kernels::{CubicSpline, WendlandC2, WendlandC4};
pub use real::Real;
pub use vector::Vector;
