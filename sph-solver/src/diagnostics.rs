//! Global quantities and snapshots of the state, for output.

use crate::frame::{Frame, LiveFrame};
use crate::solver_core::Core;
use sph_kernels::{Kernel, KernelFn, Real, Vector};

/// Global quantities at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Diagnostics {
    /// Simulated time (s).
    pub time: f64,
    /// Steps taken.
    pub step: u64,
    /// The last step (s).
    pub dt: f64,
    /// Kinetic energy of the fluid, `sum m |v|^2 / 2` (J, or J/m in 2D).
    pub kinetic_energy: f64,
    /// Mass of the active fluid (kg, or kg/m in 2D).
    pub total_mass: f64,
    /// Largest fluid speed (m/s).
    pub max_speed: f64,
    /// Surge front: the largest `x + dp/2` over the fluid (m).
    pub front_x: f64,
    /// Active fluid particles.
    pub active: usize,
    /// Fluid particles excluded so far for leaving the domain.
    pub excluded_domain: usize,
    /// Fluid particles excluded so far for leaving the density limits.
    pub excluded_density: usize,
}

/// Particle kind in output files.
pub const KIND_FLUID: u8 = 0;
/// Particle kind in output files.
pub const KIND_WALL: u8 = 1;

/// A copy of the particle state for output, in `f64`, fluid (active only) then walls.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Snapshot {
    /// Simulated time (s).
    pub time: f64,
    /// Positions, padded to three components.
    pub pos: Vec<[f64; 3]>,
    /// Velocities.
    pub vel: Vec<[f64; 3]>,
    /// Densities.
    pub rho: Vec<f64>,
    /// Pressures.
    pub press: Vec<f64>,
    /// [`KIND_FLUID`] or [`KIND_WALL`].
    pub kind: Vec<u8>,
    /// Stable ids.
    pub id: Vec<u32>,
    /// Kernel-sum densities `sum_b m_b W_ab` over fluid and walls
    /// ([`Core::kernel_sum_densities`]).
    pub kernel_sum: Vec<f64>,
}

impl Snapshot {
    /// The median (the upper middle value for an even count) over the fluid particles of `rho~_a / rho_a`, the kernel-sum density over
    /// the density the solver integrates ([`Core::kernel_sum_densities`]); `None` without
    /// fluid. Deep in the fluid the ratio keeps its starting value (near 1) unless the densities
    /// drift from the particle arrangement (through the density diffusion term or the
    /// integration); the median is over every fluid particle, so it sits a little below the
    /// interior's value where a free surface cuts the support of a share of them (about the
    /// 60th percentile of the interior in a flume 16 particles deep). A rise means the
    /// particles pack closer than their densities say (the pressure too low for the packing,
    /// a column that settles); a fall, the reverse.
    pub fn kernel_sum_ratio(&self) -> Option<f64> {
        Frame::kernel_sum_ratio(self)
    }
}

impl<V: Vector> Core<V> {
    /// Global quantities (summed serially, in particle order, so they are reproducible).
    pub fn diagnostics(&self) -> Diagnostics {
        let f = &self.fluid;
        let n = f.n_active;
        let m = self.params.mass.to_f64();
        let mut ke = 0.0;
        let mut vmax2 = 0.0f64;
        let mut front = f64::MIN;
        for a in 0..n {
            let v2 = f.vel[a].length_squared().to_f64();
            ke += 0.5 * m * v2;
            vmax2 = vmax2.max(v2);
            front = front.max(f.pos[a].get(0).to_f64());
        }
        Diagnostics {
            time: self.time,
            step: self.step,
            dt: self.last_dt,
            kinetic_energy: ke,
            total_mass: m * n as f64,
            max_speed: vmax2.sqrt(),
            front_x: front + 0.5 * self.params.dp.to_f64(),
            active: n,
            excluded_domain: self.n_excluded_domain,
            excluded_density: self.n_excluded_density,
        }
    }

    /// The current state, with pressures from the equation of state and kernel-sum densities
    /// with `kernel`: a copy of the frame that output writes ([`Simulation::frame`](crate::Simulation::frame)).
    pub fn snapshot<K: Kernel>(&self, kernel: &KernelFn<K, V>) -> Snapshot {
        Snapshot::of(&LiveFrame {
            core: self,
            kernel_sum: self.kernel_sum_densities(kernel),
        })
    }
}
