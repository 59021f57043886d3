//! The kernel-sum thresholds that decide wet from dry, and the gauge's sample spacing.
//!
//! All are values of the kernel sum `Gamma(x) = sum_b V_b W(x - x_b)` over the fluid, which is 1
//! inside the fluid, 1/2 on a flat free surface (half the support filled) and falls to 0 at `2h`
//! outside it. On the particle lattice of a still surface (top particle row `dp/2` below the
//! surface `H`, default `h`) it measures, at a height `s` above `H`:
//!
//! | kernel, dimension | `s = 0` | `s = dp/2` | `s = dp` | `s = 1.5 dp` |
//! |---|---|---|---|---|
//! | Wendland C2, 2D | 0.499 | 0.239 | 0.077 | 0.012 |
//! | Wendland C2, 3D | 0.500 | 0.284 | 0.125 | 0.038 |
//! | Wendland C4, 2D | 0.499 | 0.201 | 0.044 | 0.003 |
//! | Wendland C4, 3D | 0.500 | 0.252 | 0.088 | 0.018 |
//! | cubic spline, 2D | 0.500 | 0.259 | 0.093 | 0.020 |
//! | cubic spline, 3D | 0.500 | 0.298 | 0.141 | 0.049 |
//!
//! (lattice sums, docs/probes.md).

/// A point probe is dry when `Gamma(x) < 0.1`: by the table above, a point more than about one
/// particle spacing above a flat free surface (the crossing lies 0.76 dp to 1.18 dp above it, by
/// kernel and dimension).
///
/// Chosen below DualSPHysics MeasureTool's `-kclimit` default of 0.5 (the smallest kernel sum at
/// which it applies the Shepard correction, otherwise writing a dummy value): MeasureTool counts
/// the wall particles too, whereas these probes see the fluid alone, so a probe on a wall face has
/// `Gamma` near 0.5 (near 0.25 in a 2D corner, 0.125 in a 3D corner) and would flicker between
/// wet and dry with 0.5. With 0.1 such a probe stays wet, and a probe in the spray above the water
/// reads dry rather than the pressure of one stray particle.
pub const DRY_KERNEL_SUM: f64 = 0.1;

/// The free surface along a gauge line is where `Gamma` falls below 0.4 in 2D, 0.5 in 3D:
/// DualSPHysics GaugeSwl's default `masslimit` (`coefmasslimit` 0.4 in 2D, 0.5 in 3D, times the
/// particle mass, compared with `m sum_b V_b W`; `JDsGaugeSystem.cpp`, `_FmtXML_Gauges.xml`).
///
/// 0.5 is the value on a flat surface, so in 3D the crossing is the surface itself; 0.4 in 2D
/// places it 0.15 dp to 0.2 dp above the surface (lattice sums for the three kernels).
pub fn surface_kernel_sum(dim: usize) -> f64 {
    if dim == 2 {
        0.4
    } else {
        0.5
    }
}

/// Gauge samples are `0.5 dp` apart along the line (DualSPHysics's examples, `<pointdp
/// coefdp="0.5"/>`); the surface is interpolated linearly in `Gamma` between the last wet and the
/// first dry sample, so the spacing bounds only the interpolation error, not the resolution.
pub const GAUGE_SPACING_DP: f64 = 0.5;
