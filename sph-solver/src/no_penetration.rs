//! The later mDBC variant's no-penetration correction (DualSPHysics 5.4, `MDBC2_NoPen`): fluid
//! approaching a first-layer wall particle gets its approach removed in the symplectic corrector.

use crate::particles::{FluidParticles, WallParticles};
use rayon::prelude::*;
use sph_boundary::no_penetration_push;
use sph_kernels::{Real, Vector};
use sph_neighbors::CellGrid;

/// Minimum chunk of particles per rayon task.
const MIN_CHUNK: usize = 256;

/// For each of the first `n` fluid particles, the mean of the pushes
/// ([`no_penetration_push`]) of the wall particles near it, at the current state; `None` where
/// none pushes. A gather over each fluid particle's wall neighbours.
pub(crate) fn pushes<V: Vector>(
    out: &mut Vec<Option<V>>,
    fluid: &FluidParticles<V>,
    walls: &WallParticles<V>,
    wgrid: &CellGrid<V>,
    dp: V::Real,
) {
    let n = fluid.n_active;
    out.resize(fluid.len(), None);
    let (pos, vel) = (&fluid.pos, &fluid.vel);
    out[..n]
        .par_iter_mut()
        .enumerate()
        .with_min_len(MIN_CHUNK)
        .for_each(|(a, push)| {
            let (xa, va) = (pos[a], vel[a]);
            let init = (V::ZERO, 0u32);
            let (sum, count) = wgrid.fold_neighbors(xa, &walls.pos, init, |s, k, _, _| {
                match no_penetration_push(dp, xa, va, walls.pos[k], walls.normal[k], walls.wall_vel[k]) {
                    Some(p) => (s.0 + p, s.1 + 1),
                    None => s,
                }
            });
            *push = (count > 0).then(|| sum * (V::Real::ONE / V::Real::from_f64(count as f64)));
        });
}

/// After the symplectic corrector: each pushed particle gets `v^{n+1} = v^n + push` and
/// `x^{n+1} = x^n + dt v^{n+1}` (DualSPHysics's `ComputeSymplecticCorr`), in place of the
/// corrector's own update of the two.
pub(crate) fn apply<V: Vector>(fluid: &mut FluidParticles<V>, push: &[Option<V>], dt: V::Real) {
    let n = fluid.n_active;
    let (x0, v0) = (&fluid.pos_saved, &fluid.vel_saved);
    fluid.pos[..n]
        .par_iter_mut()
        .zip(fluid.vel[..n].par_iter_mut())
        .enumerate()
        .with_min_len(MIN_CHUNK)
        .for_each(|(a, (x, v))| {
            if let Some(p) = push[a] {
                *v = v0[a] + p;
                *x = x0[a] + (*v * dt).to_position();
            }
        });
}
