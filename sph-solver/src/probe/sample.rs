//! Every probe of a case at once, in the column order of [`probe_columns`](super::probe_columns).

use crate::body_force::BodyForce;
use crate::case::ProbeSettings;
use crate::solver::Solver;
use crate::viscosity::Viscosity;
use sph_boundary::WallModel;
use sph_ddt::DensityDiffusion;
use sph_kernels::{Kernel, Real, Vector};

impl<V, K, D, B, Vi, G> Solver<V, K, D, B, Vi, G>
where
    V: Vector,
    K: Kernel,
    D: DensityDiffusion<V>,
    B: WallModel<V>,
    Vi: Viscosity<V>,
    G: BodyForce<V>,
{
    /// Samples every probe of `probes` at the current state into `out` (cleared first): the
    /// pressures (Pa), the velocities (m/s, `DIM` components each), then the surface elevations
    /// (m), in the order of [`probe_columns`](crate::probe::probe_columns); `None` where a probe
    /// is dry. A gauge without `from`/`to` searches the domain's vertical extent.
    ///
    /// Serial over the probes (a probe is one neighbour search, a gauge a few hundred: little
    /// next to a step), so the result does not depend on the thread count. Allocates nothing once
    /// `out` has grown to the number of columns.
    pub fn sample_probes(&self, probes: &ProbeSettings, out: &mut Vec<Option<f64>>) {
        out.clear();
        for p in &probes.pressure {
            let x = V::from_f64_slice(&p.at);
            out.push(self.pressure_at(x).map(Real::to_f64));
        }
        for p in &probes.velocity {
            let x = V::from_f64_slice(&p.at);
            match self.velocity_at(x) {
                Some(v) => out.extend((0..V::DIM).map(|d| Some(v.get(d).to_f64()))),
                None => out.extend((0..V::DIM).map(|_| None)),
            }
        }
        let bottom = self.params.domain_min.vertical().to_f64();
        let top = self.params.domain_max.vertical().to_f64();
        for g in &probes.elevation {
            let (from, to) = (g.from.unwrap_or(bottom), g.to.unwrap_or(top));
            out.push(self.surface_elevation(&g.at, from, to));
        }
    }
}
