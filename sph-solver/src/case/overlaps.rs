//! Overlapping items: particles of two items (or of one) on the same spot never separate (the
//! pair's kernel gradient is zero at zero distance), so overlaps are refused, not unioned.
//! Fluid boxes overlap when their boxes share a volume; wall particles, and fluid next to wall,
//! when closer than `dp/2` (the lattice puts neighbours `dp` apart, a ring's `~dp`).

use super::{BuiltParticles, CaseError, Checker, FluidBox};
use std::collections::HashMap;

/// Wall and fluid particles closer than this many `dp` are overlapping items.
const MIN_SEPARATION_DP: f64 = 0.5;

/// Two fluid boxes whose boxes intersect with a positive extent (over `1e-9 dp`) along every
/// axis would place particles on the same lattice points; boxes touching at a face are fine.
/// The error names the later box and the earlier one.
pub(super) fn check_fluid_boxes(
    ck: &Checker<'_>,
    boxes: &[FluidBox],
    dp: f64,
    dim: usize,
) -> Result<(), CaseError> {
    let tol = 1e-9 * dp;
    for (j, b) in boxes.iter().enumerate() {
        for (i, a) in boxes[..j].iter().enumerate() {
            let lo: Vec<f64> = (0..dim).map(|d| a.min[d].max(b.min[d])).collect();
            let hi: Vec<f64> = (0..dim).map(|d| a.max[d].min(b.max[d])).collect();
            if (0..dim).all(|d| hi[d] - lo[d] > tol) {
                return Err(ck.fail(
                    &format!("geometry.fluid[{j}]"),
                    format!(
                        "overlaps geometry.fluid[{i}] in {lo:?}..{hi:?}: both would put particles on the same lattice points, which never separate (overlaps are refused, not unioned); make the boxes only touch"
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Positions binned in cells of side `dp`, to find the pairs closer than `dp` by looking in the
/// `3^dim` cells around a point.
struct CellHash {
    dp: f64,
    dim: usize,
    bins: HashMap<[i64; 3], Vec<usize>>,
}

impl CellHash {
    fn new(points: &[[f64; 3]], dp: f64, dim: usize) -> Self {
        let mut hash = Self {
            dp,
            dim,
            bins: HashMap::new(),
        };
        for (i, p) in points.iter().enumerate() {
            hash.bins.entry(hash.key(p)).or_default().push(i);
        }
        hash
    }

    fn key(&self, p: &[f64; 3]) -> [i64; 3] {
        let mut k = [0i64; 3];
        for d in 0..self.dim {
            k[d] = (p[d] / self.dp).floor() as i64;
        }
        k
    }

    /// The first point of `points` (those binned) closer than `limit` to `p` for which `take`
    /// holds, with its distance.
    fn near(
        &self,
        points: &[[f64; 3]],
        p: &[f64; 3],
        limit: f64,
        take: impl Fn(usize) -> bool,
    ) -> Option<(usize, f64)> {
        let k = self.key(p);
        let range = |d: usize| if d < self.dim { -1i64..=1 } else { 0..=0 };
        for dz in range(2) {
            for dy in range(1) {
                for dx in range(0) {
                    let Some(list) = self.bins.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) else {
                        continue;
                    };
                    for &w in list {
                        let q = &points[w];
                        let r2: f64 = (0..self.dim).map(|d| (p[d] - q[d]).powi(2)).sum();
                        if r2 < limit * limit && take(w) {
                            return Some((w, r2.sqrt()));
                        }
                    }
                }
            }
        }
        None
    }
}

/// Wall particles closer than `dp/2` to each other, of two items or of one (a wall box inside a
/// tank's wall, two cylinders crossing): the error names both items (`fields`, indexed by wall
/// group) and both positions, at the later item.
pub(super) fn check_walls(
    ck: &Checker<'_>,
    parts: &BuiltParticles,
    fields: &[String],
    dp: f64,
    dim: usize,
) -> Result<(), CaseError> {
    let walls = &parts.wall_pos;
    let hash = CellHash::new(walls, dp, dim);
    for (i, p) in walls.iter().enumerate() {
        if let Some((j, r)) = hash.near(walls, p, MIN_SEPARATION_DP * dp, |j| j < i) {
            let (gi, gj) = (parts.wall_group[i] as usize, parts.wall_group[j] as usize);
            let which = if gi == gj {
                format!("has two wall particles {:.3e} dp apart", r / dp)
            } else {
                format!(
                    "overlaps {}: their wall particles are {:.3e} dp apart",
                    fields[gj],
                    r / dp
                )
            };
            return Err(ck.fail(
                &fields[gi],
                format!(
                    "{which}, at {:?} and {:?} (wall particles must be at least dp/2 = {} m apart: coincident ones never separate; overlaps are refused, not unioned)",
                    &walls[j][..dim],
                    &p[..dim],
                    0.5 * dp
                ),
            ));
        }
    }
    Ok(())
}

/// A fluid particle closer than `dp/2` to a wall particle means a fluid box overlaps a wall.
pub(super) fn check_fluid_walls(
    ck: &Checker<'_>,
    parts: &BuiltParticles,
    dp: f64,
    dim: usize,
) -> Result<(), CaseError> {
    if parts.wall_pos.is_empty() {
        return Ok(());
    }
    let hash = CellHash::new(&parts.wall_pos, dp, dim);
    for (i, p) in parts.fluid_pos.iter().enumerate() {
        if let Some((w, r)) = hash.near(&parts.wall_pos, p, MIN_SEPARATION_DP * dp, |_| true) {
            let b = parts.fluid_box[i];
            return Err(ck.fail(
                &format!("geometry.fluid[{b}]"),
                format!(
                    "overlaps a wall: the fluid particle at {:?} is {:.3} dp from the wall particle at {:?}",
                    &p[..dim],
                    r / dp,
                    &parts.wall_pos[w][..dim]
                ),
            ));
        }
    }
    Ok(())
}
