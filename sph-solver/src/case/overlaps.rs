//! Overlapping items: particles of two items (or of one) on the same spot never separate (the
//! pair's kernel gradient is zero at zero distance), so overlaps are refused, not unioned.
//! Fluid boxes overlap when their boxes share a volume; wall particles, and fluid next to wall,
//! when closer than `dp/2` (the lattice puts neighbours `dp` apart, a ring's `~dp`).

use super::point_bins::PointBins;
use super::{BuiltParticles, CaseError, Checker, FluidBox};
use rayon::prelude::*;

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
    let bins = PointBins::new(walls, dp, dim);
    // the first particle in order with an earlier one too close, searched in parallel
    let first = walls.par_iter().enumerate().find_map_first(|(i, p)| {
        let near = bins.near(walls, p, MIN_SEPARATION_DP * dp, |j| j < i);
        near.map(|(j, r)| (i, j, r))
    });
    let Some((i, j, r)) = first else {
        return Ok(());
    };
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
    Err(ck.fail(
        &fields[gi],
        format!(
            "{which}, at {:?} and {:?} (wall particles must be at least dp/2 = {} m apart: coincident ones never separate; overlaps are refused, not unioned)",
            &walls[j][..dim],
            &walls[i][..dim],
            0.5 * dp
        ),
    ))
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
    let bins = PointBins::new(&parts.wall_pos, dp, dim);
    // the first fluid particle in order too close to a wall, searched in parallel
    let first = parts.fluid_pos.par_iter().enumerate().find_map_first(|(i, p)| {
        let near = bins.near(&parts.wall_pos, p, MIN_SEPARATION_DP * dp, |_| true);
        near.map(|(w, r)| (i, w, r))
    });
    let Some((i, w, r)) = first else {
        return Ok(());
    };
    let b = parts.fluid_box[i];
    Err(ck.fail(
        &format!("geometry.fluid[{b}]"),
        format!(
            "overlaps a wall: the fluid particle at {:?} is {:.3} dp from the wall particle at {:?}",
            &parts.fluid_pos[i][..dim],
            r / dp,
            &parts.wall_pos[w][..dim]
        ),
    ))
}
