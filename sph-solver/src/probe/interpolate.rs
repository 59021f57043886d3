//! Kernel interpolation of the fluid at a point: the kernel sum, pressure and velocity.

use super::thresholds::DRY_KERNEL_SUM;
use crate::solver_core::Core;
use sph_kernels::{Kernel, KernelFn, Real, Vector};

impl<V: Vector> Core<V> {
    /// Calls `f(b, V_b W(x - x_b))` for every active fluid particle `b` within `2h` of the
    /// position `x`, with
    /// `V_b = m / rho_b`. Reads the cell grid of the last sort (the state after a step).
    #[inline(always)]
    fn for_each_fluid_weight<K: Kernel, F: FnMut(usize, V::Real)>(
        &self,
        kernel: &KernelFn<K, V>,
        x: V::Position,
        mut f: F,
    ) {
        let fluid = &self.fluid;
        let m = self.params.mass;
        self.fluid_grid
            .for_each_neighbor(x, &fluid.pos[..fluid.n_active], |b, _r, r2| {
                f(b, m / fluid.rho[b] * kernel.value(r2.sqrt()));
            });
    }

    /// The kernel sum `Gamma(x) = sum_b V_b W(x - x_b)` over the fluid, `V_b = m / rho_b`: the
    /// fluid's volume fraction in the kernel around `x` (about 1 inside the fluid, 1/2 on a flat
    /// free surface or a wall face, 0 beyond `2h` from any fluid particle).
    pub fn kernel_sum_at<K: Kernel>(&self, kernel: &KernelFn<K, V>, x: V::Position) -> V::Real {
        let mut sum = V::Real::ZERO;
        self.for_each_fluid_weight(kernel, x, |_, w| sum += w);
        sum
    }

    /// The pressure at `x`, Shepard-normalised:
    /// `p(x) = sum_b p_b V_b W(x - x_b) / sum_b V_b W(x - x_b)`, `V_b = m / rho_b`, with
    /// `p_b = p(rho_b)` from the equation of state of the current density. This is DualSPHysics
    /// MeasureTool's interpolation with its kernel correction (the division by the kernel sum,
    /// `-kcorr` in its help; DualSPHysics `doc/help/MeasureTool4_Help.out`).
    ///
    /// `None` (dry) when the kernel sum is below [`DRY_KERNEL_SUM`](crate::probe::DRY_KERNEL_SUM)
    /// (0.1: more than about one `dp` outside the fluid). The normalisation makes it exact for a
    /// constant pressure and, on a symmetric neighbourhood, for a linear one.
    pub fn pressure_at<K: Kernel>(&self, kernel: &KernelFn<K, V>, x: V::Position) -> Option<V::Real> {
        let (mut sum_w, mut sum_pw) = (V::Real::ZERO, V::Real::ZERO);
        let (eos, rho) = (&self.eos, &self.fluid.rho);
        self.for_each_fluid_weight(kernel, x, |b, w| {
            sum_w += w;
            sum_pw += w * eos.pressure(rho[b]);
        });
        (sum_w >= V::Real::from_f64(DRY_KERNEL_SUM)).then(|| sum_pw / sum_w)
    }

    /// The velocity at `x`, Shepard-normalised like [`Core::pressure_at`]:
    /// `v(x) = sum_b v_b V_b W(x - x_b) / sum_b V_b W(x - x_b)`; `None` (dry) when the kernel sum
    /// is below [`DRY_KERNEL_SUM`](crate::probe::DRY_KERNEL_SUM).
    ///
    /// DualSPHysics's velocity gauge (`JGaugeVelocity`, `JDsGaugeItem.cpp`) sums `v_b V_b W`
    /// without the division (it is commented out there), which reads a velocity too small by the
    /// factor `Gamma` near a surface; MeasureTool divides, as here, so a uniform flow reads its
    /// velocity up to rounding wherever the probe is wet.
    pub fn velocity_at<K: Kernel>(&self, kernel: &KernelFn<K, V>, x: V::Position) -> Option<V> {
        let (mut sum_w, mut sum_vw) = (V::Real::ZERO, V::ZERO);
        let vel = &self.fluid.vel;
        self.for_each_fluid_weight(kernel, x, |b, w| {
            sum_w += w;
            sum_vw += vel[b] * w;
        });
        (sum_w >= V::Real::from_f64(DRY_KERNEL_SUM)).then(|| sum_vw / sum_w)
    }
}
