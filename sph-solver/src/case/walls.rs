//! The wall particles of a case: the lattice of each tank, wall box (square or rounded) and
//! cylinder with its group,
//! the overlaps refused, and each particle's normal.

use super::wall_groups::group_fields;
use super::{
    normals, overlaps, shapes::position_tolerance, tank_walls, BoundaryKind, BoxShape, BuiltParticles, Case,
    CaseError, Checker, CylinderShape,
};

/// The wall particles and their normals into `parts` (which holds the fluid already); refuses
/// walls that overlap each other or the fluid, and, with mDBC, a wall particle the fluid can
/// reach that has no ghost node in the fluid.
pub(super) fn build_walls(
    ck: &Checker<'_>,
    case: &Case,
    cylinders: &[CylinderShape],
    dim: usize,
    h: f64,
    parts: &mut BuiltParticles,
) -> Result<(), CaseError> {
    let dp = case.dp;
    let candidates = wall_lattice(case, cylinders, dim, parts);
    overlaps::check_walls(ck, parts, &group_fields(case), dp, dim)?;
    overlaps::check_fluid_walls(ck, parts, dp, dim)?;
    let geo = &case.geometry;
    // where fluid can ever be: inside a tank (open tops reach up) or a circular tank, or anywhere
    // without tanks; never inside a solid cylinder
    let circular_tanks: Vec<&CylinderShape> = cylinders.iter().filter(|c| c.inside).collect();
    let solids: Vec<&CylinderShape> = cylinders.iter().filter(|c| !c.inside).collect();
    let reachable = |x: &[f64; 3]| {
        (geo.tanks.is_empty() && circular_tanks.is_empty()
            || geo.tanks.iter().any(|t| {
                (0..dim).all(|d| x[d] > t.min[d] && (x[d] < t.max[d] || (d == dim - 1 && t.open_top)))
            })
            || circular_tanks.iter().any(|c| c.within(x)))
            && !solids.iter().any(|c| c.within(x))
    };
    let report = normals::resolve_normals(&parts.wall_pos, &candidates, dp, h, dim, &reachable);
    parts.wall_normal = report.normal;
    parts.buried_walls = report.buried;
    if let (BoundaryKind::Mdbc { .. }, Some(&first)) = (case.boundary, report.exposed.first()) {
        let x = parts.wall_pos[first];
        return Err(ck.fail(
            "boundary",
            format!(
                "mDBC needs a ghost node in the fluid for every wall particle the fluid can reach, \
                 but {} wall particles have none (the first at {:?}): walls that touch other walls \
                 at an angle the builder cannot mirror through; separate them, or use Dbc",
                report.exposed.len(),
                &x[..dim],
            ),
        ));
    }
    Ok(())
}

/// Appends the wall particles of every tank, wall box and cylinder to `parts` with their
/// group; gives each particle's candidate normals.
fn wall_lattice(
    case: &Case,
    cylinders: &[CylinderShape],
    dim: usize,
    parts: &mut BuiltParticles,
) -> Vec<Vec<[f64; 3]>> {
    let (geo, dp) = (&case.geometry, case.dp);
    let tol = position_tolerance(dp);
    let mut candidates = Vec::new();
    let mut group = 0u16;
    let mut close_group = |parts: &mut BuiltParticles| {
        parts.wall_group.resize(parts.wall_pos.len(), group);
        group += 1;
    };
    for tk in &geo.tanks {
        let start = parts.wall_pos.len();
        tank_walls(
            &tk.min,
            &tk.max,
            dp,
            dim,
            tk.layers,
            tk.open_top,
            &mut parts.wall_pos,
        );
        for x in &parts.wall_pos[start..] {
            candidates.push(normals::tank_candidates(x, &tk.min, &tk.max, dim));
        }
        close_group(parts);
    }
    for wb in &geo.walls {
        let start = parts.wall_pos.len();
        let shape = BoxShape::of(wb, dim);
        shape.walls(dp, &mut parts.wall_pos);
        // a box spanning a whole period continues across its ends: no faces there
        let (mut lo, mut hi) = (wb.min.clone(), wb.max.clone());
        for p in &case.periodic {
            if p.axis < dim && wb.min[p.axis] <= p.min + tol && wb.max[p.axis] >= p.max - tol {
                lo[p.axis] = f64::NEG_INFINITY;
                hi[p.axis] = f64::INFINITY;
            }
        }
        for x in &parts.wall_pos[start..] {
            candidates.push(shape.candidates(x, &lo, &hi, dp));
        }
        close_group(parts);
    }
    for c in cylinders {
        let start = parts.wall_pos.len();
        c.walls(dp, &mut parts.wall_pos);
        for x in &parts.wall_pos[start..] {
            candidates.push(c.candidates(x, dp));
        }
        close_group(parts);
    }
    candidates
}
