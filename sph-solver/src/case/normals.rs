//! mDBC normals for the walls the case builds: for each wall particle, the vector to its ghost
//! node, `n_k = x_g - x_k`, twice the way to the nearest point of the wall surface.
//!
//! The wall surface is where the case's boxes put it: a tank's inner box (its fluid-facing layer
//! lies `dp/2` outside it), a wall box's own faces (its outer layer lies `dp/2` inside). So
//! - tank particles (outside the inner box): `n_k = 2 (clamp(x_k, lo, hi) - x_k)`; beside a flat
//!   wall that is the mirror across the face, in an outer corner of the wall (an inner corner of
//!   the fluid) the mirror through the corner point, as DualSPHysics does;
//! - wall-box particles (inside the box): `n_k = 2 d e`, `d` the distance to the nearest face and
//!   `e` its outward normal; where faces tie (the box's own corners and edges), the sum of the tied
//!   faces' mirrors, i.e. the mirror through the edge or corner;
//! - circles and cylinders: the radial mirror across the curved surface, flat caps as a box's
//!   faces (`super::cylinder`, which makes their candidates).
//!
//! A normal is valid when its ghost node is not inside the walls: farther than `0.75 dp` from
//! every wall particle (a ghost node in the fluid is at least `dp` from the walls on a lattice,
//! one among wall particles at most `dp sqrt(d) / 2`). Each particle tries its candidates in order
//! (tanks: the clamp mirror, then its single-axis parts; wall boxes: the nearest face first, then
//! the others by distance) and keeps the first valid one. A particle with no valid candidate is
//! *buried* when every lattice site within `2h` of it is a wall particle (no fluid can reach it:
//! the floor under an obstacle; only sites the fluid can reach count, e.g. inside a tank): it gets
//! `n_k = 0` and keeps `rho0`. Otherwise (the floor beside an obstacle's foot) it is mirrored
//! through the wall surface towards the nearest empty reachable site, `dp/2` before it; if even
//! that ghost lies in the walls, the particle is *exposed* with no normal, and the case is refused
//! ([`NormalReport::exposed`]).

use super::point_bins::PointBins;
use rayon::prelude::*;

/// `2 (clamp(x, lo, hi) - x)` for a tank particle.
pub fn tank_normal(x: &[f64; 3], lo: &[f64], hi: &[f64], dim: usize) -> [f64; 3] {
    let mut n = [0.0; 3];
    for d in 0..dim {
        n[d] = 2.0 * (x[d].clamp(lo[d], hi[d]) - x[d]);
    }
    n
}

/// The mirror of a wall-box particle across its nearest face (or faces, where they tie).
pub fn box_normal(x: &[f64; 3], lo: &[f64], hi: &[f64], dim: usize, dp: f64) -> [f64; 3] {
    let mut best = f64::INFINITY;
    for d in 0..dim {
        best = best.min(x[d] - lo[d]).min(hi[d] - x[d]);
    }
    let tie = 1e-6 * dp;
    let mut n = [0.0; 3];
    for d in 0..dim {
        if (x[d] - lo[d] - best).abs() <= tie {
            n[d] -= 2.0 * best;
        }
        if (hi[d] - x[d] - best).abs() <= tie {
            n[d] += 2.0 * best;
        }
    }
    n
}

/// Candidate normals of a tank particle, best first.
pub fn tank_candidates(x: &[f64; 3], lo: &[f64], hi: &[f64], dim: usize) -> Vec<[f64; 3]> {
    let n = tank_normal(x, lo, hi, dim);
    let mut out = vec![n];
    let axes: Vec<usize> = (0..dim).filter(|&d| n[d] != 0.0).collect();
    if axes.len() > 1 {
        for d in axes {
            let mut single = [0.0; 3];
            single[d] = n[d];
            out.push(single);
        }
    }
    out
}

/// Candidate normals of a wall-box particle, best first: the nearest face (the mirror through
/// the edge or corner where faces tie), then every face by increasing distance. An infinite
/// `lo[d]` or `hi[d]` means the box has no face there (it spans a periodic axis).
pub fn box_candidates(x: &[f64; 3], lo: &[f64], hi: &[f64], dim: usize, dp: f64) -> Vec<[f64; 3]> {
    let mut faces: Vec<(f64, [f64; 3])> = Vec::new();
    for d in 0..dim {
        push_axis_faces(x, lo, hi, d, &mut faces);
    }
    faces.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = vec![box_normal(x, lo, hi, dim, dp)];
    out.extend(faces.into_iter().map(|f| f.1));
    out
}

/// The two flat faces of a box across axis `d` as `(distance, mirror vector)` of the particle at
/// `x`: `-2 (x_d - lo_d)` and `2 (hi_d - x_d)` along the axis. An infinite `lo[d]` or `hi[d]`
/// (a box spanning a periodic axis) has no face there.
pub(super) fn push_axis_faces(
    x: &[f64; 3],
    lo: &[f64],
    hi: &[f64],
    d: usize,
    faces: &mut Vec<(f64, [f64; 3])>,
) {
    if lo[d].is_finite() {
        let mut down = [0.0; 3];
        down[d] = -2.0 * (x[d] - lo[d]);
        faces.push((x[d] - lo[d], down));
    }
    if hi[d].is_finite() {
        let mut up = [0.0; 3];
        up[d] = 2.0 * (hi[d] - x[d]);
        faces.push((hi[d] - x[d], up));
    }
}

/// Candidate normals from a particle's faces `(distance, mirror vector)`, best first: the nearest
/// face's mirror (the sum of the tied faces' mirrors, to `1e-6 dp`: the mirror through the edge
/// or corner where they meet), then every face's by increasing distance; empty without faces.
pub(super) fn nearest_then_all(mut faces: Vec<(f64, [f64; 3])>, dp: f64) -> Vec<[f64; 3]> {
    let Some(best) = faces.iter().map(|f| f.0).min_by(f64::total_cmp) else {
        return Vec::new();
    };
    let tie = 1e-6 * dp;
    let mut nearest = [0.0; 3];
    for (dist, n) in &faces {
        if (dist - best).abs() <= tie {
            for c in 0..3 {
                nearest[c] += n[c];
            }
        }
    }
    faces.sort_by(|p, q| p.0.total_cmp(&q.0));
    let mut out = vec![nearest];
    out.extend(faces.into_iter().map(|f| f.1));
    out
}

/// The normals chosen, and the particles left without one.
#[derive(Clone, Debug, Default)]
pub struct NormalReport {
    /// One per wall particle (zero for buried ones).
    pub normal: Vec<[f64; 3]>,
    /// Buried particles (no fluid can reach them): normal zero, density `rho0`.
    pub buried: usize,
    /// Exposed particles with no valid normal: the case cannot run with mDBC.
    pub exposed: Vec<usize>,
}

/// What [`resolve_normals`] chose for one wall particle.
enum Choice {
    Normal([f64; 3]),
    Buried,
    Exposed,
}

/// Chooses each wall particle's normal among its candidates (see the module documentation);
/// `h` is the smoothing length (the reach of a fluid particle is `2h`). The particles are
/// taken in parallel, each on its own, so the report does not depend on the thread count.
pub fn resolve_normals(
    pos: &[[f64; 3]],
    candidates: &[Vec<[f64; 3]>],
    dp: f64,
    h: f64,
    dim: usize,
    reachable: &(dyn Fn(&[f64; 3]) -> bool + Sync),
) -> NormalReport {
    let bins = PointBins::new(pos, dp, dim);
    // a wall particle within `r` (`r <= dp`) of `x`
    let occupied = |x: &[f64; 3], r: f64| bins.near(pos, x, r, |_| true).is_some();
    let reach = (2.0 * h / dp).ceil() as i64;
    let valid_ghost = |x: &[f64; 3], n: &[f64; 3]| {
        let len2: f64 = n.iter().map(|v| v * v).sum();
        let mut g = [0.0; 3];
        for d in 0..dim {
            g[d] = x[d] + n[d];
        }
        len2 > 0.0 && len2.is_finite() && !occupied(&g, 0.75 * dp)
    };
    let choose = |k: usize, x: &[f64; 3]| {
        if let Some(n) = candidates[k].iter().find(|n| valid_ghost(x, n)) {
            return Choice::Normal(*n);
        }
        // no candidate: the nearest empty site the fluid can reach within 2h, if any
        let r = |d: usize| if d < dim { -reach..=reach } else { 0..=0 };
        let mut nearest: Option<(f64, [f64; 3])> = None;
        for i in r(0) {
            for j in r(1) {
                for l in r(2) {
                    let o = [i as f64 * dp, j as f64 * dp, l as f64 * dp];
                    let d2 = o.iter().map(|v| v * v).sum::<f64>();
                    if d2 >= 4.0 * h * h || nearest.is_some_and(|(b, _)| b <= d2) {
                        continue;
                    }
                    let site = [x[0] + o[0], x[1] + o[1], x[2] + o[2]];
                    if reachable(&site) && !occupied(&site, 0.5 * dp) {
                        nearest = Some((d2, o));
                    }
                }
            }
        }
        let Some((d2, o)) = nearest else {
            return Choice::Buried;
        };
        // the wall surface lies dp/2 before that site, on the way from x_k: mirror through it
        // (the corner between two walls the fluid fills)
        let len = d2.sqrt();
        let n = o.map(|v| 2.0 * v * (len - 0.5 * dp) / len);
        if valid_ghost(x, &n) {
            Choice::Normal(n)
        } else {
            Choice::Exposed
        }
    };
    let choices: Vec<Choice> = pos.par_iter().enumerate().map(|(k, x)| choose(k, x)).collect();
    let mut report = NormalReport {
        normal: Vec::with_capacity(pos.len()),
        ..Default::default()
    };
    for (k, c) in choices.into_iter().enumerate() {
        report.normal.push(match c {
            Choice::Normal(n) => n,
            Choice::Buried => {
                report.buried += 1;
                [0.0; 3]
            }
            Choice::Exposed => {
                report.exposed.push(k);
                [0.0; 3]
            }
        });
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::geometry::tank_walls;

    #[test]
    fn tank_normals_mirror_across_faces_and_corners() {
        let (lo, hi) = ([0.0, 0.0], [1.0, 1.0]);
        // a bottom particle of the second layer: 1.5 dp below the floor, ghost 1.5 dp above
        let n = tank_normal(&[0.35, -0.15, 0.0], &lo, &hi, 2);
        assert!((n[0]).abs() < 1e-15 && (n[1] - 0.3).abs() < 1e-15);
        // the corner particle (-dp/2, -dp/2): through the corner to (dp/2, dp/2)
        let n = tank_normal(&[-0.05, -0.05, 0.0], &lo, &hi, 2);
        assert!((n[0] - 0.1).abs() < 1e-15 && (n[1] - 0.1).abs() < 1e-15);
    }

    #[test]
    fn box_normals_use_the_nearest_face() {
        let (lo, hi) = ([0.0, 0.0], [1.0, 0.4]);
        let n = box_normal(&[0.55, 0.35, 0.0], &lo, &hi, 2, 0.1);
        assert!(n[0].abs() < 1e-15 && (n[1] - 0.1).abs() < 1e-12, "{n:?}");
        let n = box_normal(&[0.05, 0.35, 0.0], &lo, &hi, 2, 0.1);
        assert!((n[0] + 0.1).abs() < 1e-12 && (n[1] - 0.1).abs() < 1e-12, "{n:?}");
    }

    fn normal_of(pos: &[[f64; 3]], lo: &[f64; 3], hi: &[f64; 3], dim: usize) -> Vec<[f64; 3]> {
        pos.iter().map(|x| tank_normal(x, lo, hi, dim)).collect()
    }

    #[test]
    fn every_tank_particle_has_a_valid_normal() {
        for dim in [2, 3] {
            let (lo, hi) = ([0.0, 0.0, 0.0], [0.6, 0.4, 0.5]);
            let mut pos = Vec::new();
            tank_walls(&lo[..dim], &hi[..dim], 0.05, dim, 3, true, &mut pos);
            let cand: Vec<_> = pos.iter().map(|x| tank_candidates(x, &lo, &hi, dim)).collect();
            let inside = |_: &[f64; 3]| true;
            let r = resolve_normals(&pos, &cand, 0.05, 0.07, dim, &inside);
            assert!(r.exposed.is_empty() && r.buried == 0, "{dim}D: {r:?}");
            for (x, n) in pos.iter().zip(&r.normal) {
                assert_eq!(*n, tank_normal(x, &lo, &hi, dim));
            }
            // normals pointing outwards put the ghost nodes in the outer layers: rejected (the
            // outermost layer's ghosts land outside the tank and pass)
            let wrong: Vec<_> = cand.iter().map(|c| vec![c[0].map(|v| -v)]).collect();
            // every candidate then fails, and the fallback towards the nearest empty site finds
            // the true mirror of every particle of the floor's first layer away from the corners
            let r = resolve_normals(&pos, &wrong, 0.05, 0.07, dim, &inside);
            assert!(r.exposed.is_empty(), "{dim}D");
            let truth = normal_of(&pos, &lo, &hi, dim);
            let mut checked = 0;
            for k in 0..pos.len() {
                let x = pos[k];
                let first_floor = (x[dim - 1] + 0.025).abs() < 1e-9
                    && (0..dim - 1).all(|d| x[d] > lo[d] + 0.1 && x[d] < hi[d] - 0.1);
                if first_floor {
                    checked += 1;
                    for (a, b) in r.normal[k].iter().zip(&truth[k]) {
                        assert!((a - b).abs() < 1e-12, "{dim}D {x:?}: {:?}", r.normal[k]);
                    }
                }
            }
            assert!(checked > 0);
        }
    }

    /// An obstacle standing on the floor of a tank: the floor under it is buried, the obstacle's
    /// bottom row takes its side faces or is buried, and nothing is left exposed.
    #[test]
    fn an_obstacle_on_the_floor_buries_what_it_covers() {
        let dp = 0.05;
        let (lo, hi) = ([0.0, 0.0, 0.0], [1.0, 0.5, 0.0]);
        let (blo, bhi) = ([0.4, 0.0, 0.0], [0.6, 0.2, 0.0]);
        let mut pos = Vec::new();
        tank_walls(&lo[..2], &hi[..2], dp, 2, 3, true, &mut pos);
        let n_tank = pos.len();
        crate::case::geometry::fill_box(&blo[..2], &bhi[..2], dp, 2, &mut pos);
        let cand: Vec<_> = pos
            .iter()
            .enumerate()
            .map(|(i, x)| {
                if i < n_tank {
                    tank_candidates(x, &lo, &hi, 2)
                } else {
                    box_candidates(x, &blo, &bhi, 2, dp)
                }
            })
            .collect();
        let in_tank = |x: &[f64; 3]| x[0] > 0.0 && x[0] < 1.0 && x[1] > 0.0;
        let r = resolve_normals(&pos, &cand, dp, 1.41 * dp, 2, &in_tank);
        assert!(r.exposed.is_empty(), "{:?}", r.exposed);
        assert!(r.buried > 0);
        // the floor particle beside the obstacle's foot, (0.425, -0.025), is mirrored towards
        // the fluid beside the obstacle: its ghost lies left of the obstacle, above the floor
        let k = pos
            .iter()
            .position(|x| (x[0] - 0.425).abs() < 1e-9 && (x[1] + 0.025).abs() < 1e-9)
            .unwrap();
        let g = [pos[k][0] + r.normal[k][0], pos[k][1] + r.normal[k][1]];
        assert!(g[0] < 0.4 && g[1] > 0.0, "{g:?}");
    }
}
