//! The free-surface elevation along a vertical line (DualSPHysics's GaugeSwl).

use super::thresholds::{surface_kernel_sum, GAUGE_SPACING_DP};
use crate::solver_core::Core;
use sph_kernels::{Kernel, KernelFn, Real, Vector};

impl<V: Vector> Core<V> {
    /// The free-surface height (m) on the vertical line at the horizontal coordinates `at`
    /// (`DIM - 1` components; missing ones read as 0), searched upwards from `from` to `to`.
    ///
    /// The method of DualSPHysics's GaugeSwl (`JGaugeSwl::CalculeCpuT`, `JDsGaugeItem.cpp`):
    /// the kernel sum `Gamma(z) = sum_b V_b W` ([`Core::kernel_sum_at`]) is sampled at
    /// `n + 1` points `z_k = from + k (to - from)/n`, `n = ceil((to - from) / (0.5 dp))`
    /// ([`GAUGE_SPACING_DP`](crate::probe::GAUGE_SPACING_DP)). A sample is wet when
    /// `Gamma >= Gamma_s` ([`surface_kernel_sum`](crate::probe::surface_kernel_sum): 0.4 in 2D,
    /// 0.5 in 3D, GaugeSwl's default mass limit divided by the particle mass). At the first dry
    /// sample `k` that follows a wet one the surface is interpolated linearly between them:
    /// `z_s = z_{k-1} + (z_k - z_{k-1}) (Gamma_{k-1} - Gamma_s) / (Gamma_{k-1} - Gamma_k)`.
    ///
    /// Dry samples below the first wet one (under a tank floor, say) are skipped; fluid above the
    /// first wet-to-dry crossing (spray, an overturning crest) is not seen. A line wet up to `to`
    /// gives `to`, as GaugeSwl does; a line with no wet sample, or with `to <= from` or a
    /// non-finite bound, gives `None` (dry). Unlike GaugeSwl, a particle exactly at a sample
    /// point counts (`W(0)`).
    ///
    /// Walls are not in the sum, so within `2h` of a side wall `Gamma` is cut to about half:
    /// place gauges at least `2h` from walls.
    pub fn surface_elevation<K: Kernel>(
        &self,
        kernel: &KernelFn<K, V>,
        at: &[f64],
        from: f64,
        to: f64,
    ) -> Option<f64> {
        let finite = from.is_finite() && to.is_finite();
        if !finite || to.partial_cmp(&from) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        let dp = self.params.dp.to_f64();
        let n = ((to - from) / (GAUGE_SPACING_DP * dp)).ceil().max(1.0);
        let step = (to - from) / n;
        let limit = surface_kernel_sum(V::DIM);
        let point = |z: f64| {
            <V::Position as Vector>::from_fn(|d| {
                if d + 1 == V::DIM {
                    z
                } else {
                    at.get(d).copied().unwrap_or(0.0)
                }
            })
        };
        let mut last_wet: Option<(f64, f64)> = None;
        for k in 0..=(n as u64) {
            let z = from + k as f64 * step;
            let gamma = self.kernel_sum_at(kernel, point(z)).to_f64();
            if gamma >= limit {
                last_wet = Some((z, gamma));
            } else if let Some((z_wet, g_wet)) = last_wet {
                return Some(z_wet + (z - z_wet) * (g_wet - limit) / (g_wet - gamma));
            }
        }
        last_wet.map(|_| to)
    }
}
