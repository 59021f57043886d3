//! The density's low part in single precision (docs/theory.md, "Precision").
//!
//! A step changes a density by `dt D`; in still water that is far below half an `f32` ulp of
//! `rho ~ 1000 kg/m^3` (`3e-5 kg/m^3`), so `rho + dt D` rounds back to `rho` and the density
//! cannot follow the flow: it moves in steps of an ulp, when the rate happens to be large
//! enough, and the pressure it sets is a staircase. In single precision each particle therefore
//! keeps its density as an unevaluated sum `rho + rho_lo`, with `|rho_lo|` at most half an ulp of
//! `rho`: the pair loops read `rho` (the `f32` nearest the sum), the update adds each step's
//! change to the sum ([`add`]), so no change is lost. In double precision the low parts are not
//! kept (their arrays are empty) and the updates are those of a plain `f64`.

use core::mem::size_of;
use sph_kernels::Real;

/// Whether the real type `R` keeps a density's low part: a type narrower than `f64`.
#[inline(always)]
pub(crate) const fn keeps_low_part<R>() -> bool {
    size_of::<R>() < size_of::<f64>()
}

/// `(rho, rho_lo) + delta`, as a new `(rho, rho_lo)`: `rho_lo + delta` in one rounding, then
/// added to `rho` with its rounding error kept exactly (Dekker's Fast2Sum, exact when
/// `|rho| >= |rho_lo + delta|`, which a density's change in one step always is; Dekker 1971,
/// "A floating-point technique for extending the available precision").
#[inline(always)]
pub(crate) fn add<R: Real>(rho: R, rho_lo: R, delta: R) -> (R, R) {
    let low = rho_lo + delta;
    let sum = rho + low;
    (sum, low - (sum - rho))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_single_precision_keeps_low_parts() {
        assert!(keeps_low_part::<f32>());
        assert!(!keeps_low_part::<f64>());
    }

    /// A million changes of `1e-6 kg/m^3`, each below half an `f32` ulp of 1000 (`3.05e-5`):
    /// plain `f32` keeps none of them; the pair's sum is within a few ulps of the exact 1001.
    #[test]
    fn changes_below_half_an_ulp_are_kept() {
        let (mut plain, mut hi, mut lo) = (1000.0f32, 1000.0f32, 0.0f32);
        for _ in 0..1_000_000 {
            plain += 1e-6;
            (hi, lo) = add(hi, lo, 1e-6);
        }
        assert_eq!(plain, 1000.0);
        let sum = hi as f64 + lo as f64;
        // 1e-6 as an f32 is 9.9999997e-7; a million of them: 0.99999997 kg/m^3
        let exact = 1000.0 + 1e6 * (1e-6f32 as f64);
        assert!((sum - exact).abs() < 1e-5, "sum {sum}, exact {exact}");
        assert!(
            (hi as f64 - exact).abs() <= 6.2e-5,
            "rho {hi} is the f32 nearest the sum"
        );
    }

    /// The low part is the exact rounding error of the sum (Fast2Sum).
    #[test]
    fn the_low_part_is_the_exact_error() {
        let (hi, lo) = add(1000.0f32, 1e-5, 3.7e-6);
        let low = 1e-5f32 + 3.7e-6f32;
        assert_eq!(hi as f64 + lo as f64, 1000.0 + low as f64);
        assert!(lo.abs() <= 3.06e-5);
    }
}
