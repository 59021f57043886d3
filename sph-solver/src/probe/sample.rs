//! Every probe of a case at once, in the column order of [`probe_columns`](super::probe_columns).

use crate::case::{PointProbe, ProbeSettings};
use crate::solver_core::Core;
use crate::viscosity::Viscosity;
use sph_kernels::{Kernel, KernelFn, Real, Vector};

impl<V: Vector> Core<V> {
    /// Samples every probe of `probes` at the current state into `out` (cleared first): the
    /// pressures (Pa), the velocities (m/s, `DIM` components each), then the surface elevations
    /// (m), the wall-group forces (N, or N/m in 2D), in the order of [`probe_columns`](crate::probe::probe_columns); `None` where a probe
    /// is dry. A gauge without `from`/`to` searches the domain's vertical extent.
    ///
    /// Serial over the probes (a probe is one neighbour search, a gauge a few hundred: little
    /// next to a step), so the result does not depend on the thread count. Allocates nothing once
    /// `out` has grown to the number of columns.
    pub fn sample_probes<K: Kernel, Vi: Viscosity<V>>(
        &self,
        kernel: &KernelFn<K, V>,
        visc: Vi,
        probes: &ProbeSettings,
        out: &mut Vec<Option<f64>>,
    ) {
        out.clear();
        for p in &probes.pressure {
            let x = self.probe_point(p);
            out.push(self.pressure_at(kernel, x).map(Real::to_f64));
        }
        for p in &probes.velocity {
            let x = self.probe_point(p);
            match self.velocity_at(kernel, x) {
                Some(v) => out.extend((0..V::DIM).map(|d| Some(v.get(d).to_f64()))),
                None => out.extend((0..V::DIM).map(|_| None)),
            }
        }
        let bottom = self.params.domain_min.vertical().to_f64();
        let top = self.params.domain_max.vertical().to_f64();
        for g in &probes.elevation {
            let (from, to) = (g.from.unwrap_or(bottom), g.to.unwrap_or(top));
            out.push(self.surface_elevation(kernel, &g.at, from, to));
        }
        for p in &probes.force {
            let f = self.wall_group_force(kernel, visc, p.group_index as u32);
            out.extend((0..V::DIM).map(|d| Some(f.get(d).to_f64())));
        }
    }

    /// Where a point probe is now: `at`, or, for a probe attached to a moving wall group, `at`
    /// carried by the group's current pose (`x = p + R (at - p) + d`, as the group's walls).
    pub fn probe_point(&self, probe: &PointProbe) -> V::Position {
        match probe.group_index {
            Some(g) if self.walls_move && g < self.poses.len() => {
                let mut at = [0.0; 3];
                at[..V::DIM].copy_from_slice(&probe.at[..V::DIM]);
                <V::Position as Vector>::from_f64_slice(&self.poses[g].apply(at))
            }
            _ => <V::Position as Vector>::from_f64_slice(&probe.at),
        }
    }
}
