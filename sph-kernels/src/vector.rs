//! The dimension and precision abstraction: one trait, implemented for glam's `DVec2` and
//! `DVec3` (double precision) and `Vec2` and `Vec3` (single).
//!
//! glam has no traits of its own, so the solver is written against [`Vector`]. The scalar is an
//! associated type ([`Vector::Real`]); positions are held in [`Vector::Position`], the
//! double-precision vector of the dimension, whatever the precision of the arithmetic.

use crate::real::Real;
use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};
use glam::{DMat2, DMat3, DVec2, DVec3, Mat2, Mat3, Vec2, Vec3};

/// A position, velocity or gradient in `DIM` dimensions. The last component is vertical (z up).
pub trait Vector:
    Copy
    + Clone
    + Send
    + Sync
    + Debug
    + Default
    + PartialEq
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Neg<Output = Self>
    + Mul<<Self as Vector>::Real, Output = Self>
    + Div<<Self as Vector>::Real, Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign<<Self as Vector>::Real>
{
    /// The scalar type of the components.
    type Real: Real;
    /// A `DIM x DIM` matrix (renormalisation tensors, ghost-node systems).
    type Matrix: Copy + Send + Sync + Debug + 'static + core::ops::Add<Output = Self::Matrix>;
    /// The vector positions are held in: the double-precision vector of the same dimension, so
    /// that in single precision a position keeps the digits a long run adds to it step by step
    /// (docs/theory.md, "Precision"); `Self` in double precision.
    type Position: Vector<Real = f64, Position = Self::Position>;
    /// Number of dimensions (2 or 3).
    const DIM: usize;
    /// The zero vector.
    const ZERO: Self;
    /// The zero matrix.
    const MAT_ZERO: Self::Matrix;
    /// The identity matrix.
    const MAT_IDENTITY: Self::Matrix;
    /// Dot product.
    fn dot(self, other: Self) -> Self::Real;
    /// The outer product `self (x) other`, entry `(i, j) = self_i other_j`.
    fn outer(self, other: Self) -> Self::Matrix;
    /// `m v`.
    fn mat_mul(m: Self::Matrix, v: Self) -> Self;
    /// `det m`.
    fn mat_det(m: Self::Matrix) -> Self::Real;
    /// `m^-1` (meaningless when `det m` is zero: check first).
    fn mat_inverse(m: Self::Matrix) -> Self::Matrix;
    /// Squared Euclidean length.
    #[inline(always)]
    fn length_squared(self) -> Self::Real {
        self.dot(self)
    }
    /// Euclidean length.
    #[inline(always)]
    fn length(self) -> Self::Real {
        self.dot(self).sqrt()
    }
    /// Component `i` (0-based; `DIM - 1` is vertical).
    fn get(self, i: usize) -> Self::Real;
    /// Builds a vector from a component function.
    fn from_fn(f: impl FnMut(usize) -> Self::Real) -> Self;
    /// The vertical (last) component.
    #[inline(always)]
    fn vertical(self) -> Self::Real {
        self.get(Self::DIM - 1)
    }
    /// All components equal to `v`.
    #[inline(always)]
    fn splat(v: Self::Real) -> Self {
        Self::from_fn(|_| v)
    }
    /// Component-wise minimum.
    fn min_elem(self, other: Self) -> Self;
    /// Component-wise maximum.
    fn max_elem(self, other: Self) -> Self;
    /// True when every component is finite.
    fn is_finite(self) -> bool;
    /// A position difference (or any double-precision vector) in this vector's precision
    /// (rounded to nearest in single precision; the identity in double).
    fn from_position(p: Self::Position) -> Self;
    /// This vector in the precision of positions (exact).
    fn to_position(self) -> Self::Position;
    /// `v` itself where `Self` is its own position type (double precision), so that a buffer of
    /// vectors can serve as the second buffer of a positions' reordering; `None` in single.
    fn as_positions(v: &mut Vec<Self>) -> Option<&mut Vec<Self::Position>>;
    /// The components as `f64`, padded with zeros to three (for output files).
    #[inline]
    fn to_xyz(self) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (i, o) in out.iter_mut().enumerate().take(Self::DIM) {
            *o = self.get(i).to_f64();
        }
        out
    }
    /// Builds from `f64` components (extra ones ignored).
    #[inline]
    fn from_f64_slice(c: &[f64]) -> Self {
        Self::from_fn(|i| Self::Real::from_f64(c.get(i).copied().unwrap_or(0.0)))
    }
}

/// The vector type of each precision and dimension, with its matrix, the position vector and its
/// other methods written once.
macro_rules! impl_vector {
    ($v:ty, $m:ty, $real:ty, $pos:ty, $dim:expr, [$($c:ident $i:literal),+], $as_positions:expr) => {
        impl Vector for $v {
            type Real = $real;
            type Matrix = $m;
            type Position = $pos;
            const DIM: usize = $dim;
            const ZERO: Self = <$v>::ZERO;
            const MAT_ZERO: $m = <$m>::ZERO;
            const MAT_IDENTITY: $m = <$m>::IDENTITY;
            #[inline(always)]
            fn outer(self, other: Self) -> $m {
                // glam is column-major: column j is self * other_j
                <$m>::from_cols($(self * other.$c),+)
            }
            #[inline(always)]
            fn mat_mul(m: $m, v: Self) -> Self {
                m * v
            }
            #[inline(always)]
            fn mat_det(m: $m) -> $real {
                m.determinant()
            }
            #[inline(always)]
            fn mat_inverse(m: $m) -> $m {
                m.inverse()
            }
            #[inline(always)]
            fn dot(self, other: Self) -> $real {
                <$v>::dot(self, other)
            }
            #[inline(always)]
            fn get(self, i: usize) -> $real {
                self[i]
            }
            #[inline(always)]
            fn from_fn(mut f: impl FnMut(usize) -> $real) -> Self {
                <$v>::new($(f($i)),+)
            }
            #[inline(always)]
            fn min_elem(self, other: Self) -> Self {
                self.min(other)
            }
            #[inline(always)]
            fn max_elem(self, other: Self) -> Self {
                self.max(other)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$v>::is_finite(self)
            }
            #[inline(always)]
            fn from_position(p: $pos) -> Self {
                <$v>::new($(p.$c as $real),+)
            }
            #[inline(always)]
            fn to_position(self) -> $pos {
                <$pos>::new($(self.$c as f64),+)
            }
            #[inline(always)]
            fn as_positions(v: &mut Vec<Self>) -> Option<&mut Vec<$pos>> {
                $as_positions(v)
            }
        }
    };
}

impl_vector!(DVec2, DMat2, f64, DVec2, 2, [x 0, y 1], Some);
impl_vector!(DVec3, DMat3, f64, DVec3, 3, [x 0, y 1, z 2], Some);
impl_vector!(Vec2, Mat2, f32, DVec2, 2, [x 0, y 1], |_| None);
impl_vector!(Vec3, Mat3, f32, DVec3, 3, [x 0, y 1, z 2], |_| None);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outer_product_layout_and_inverse() {
        let a = DVec2::new(1.0, 2.0);
        let b = DVec2::new(3.0, 5.0);
        let m = a.outer(b);
        // (a (x) b) v = a (b . v)
        let v = DVec2::new(-1.0, 0.5);
        assert_eq!(DVec2::mat_mul(m, v), a * b.dot(v));
        let s = m + DVec2::MAT_IDENTITY;
        let back = DVec2::mat_mul(DVec2::mat_inverse(s), DVec2::mat_mul(s, v));
        assert!((back - v).length() < 1e-12);
        let a3 = DVec3::new(1.0, 2.0, 3.0);
        let v3 = DVec3::new(0.5, -1.0, 2.0);
        assert_eq!(DVec3::mat_mul(a3.outer(a3), v3), a3 * a3.dot(v3));
        assert_eq!(DVec3::mat_det(DVec3::MAT_IDENTITY), 1.0);
    }
}
