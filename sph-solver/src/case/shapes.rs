//! Validation of the geometry's items before any particle is built: the fluid boxes, tanks,
//! wall boxes and cylinders, the fluid boxes' overlaps, the case's size, and fluid inside a
//! tank when there are tanks.

use super::box_shape::rounding_plane;
use super::{overlaps, size, BoundaryKind, Case, CaseError, Checker, CylinderShape, FluidBox, Tank, WallBox};

/// Why mDBC refuses a wall of one layer: fluid near it sees too little wall to be held off.
const MDBC_ONE_LAYER: &str = "mDBC needs at least 2 wall layers: with one, fluid goes through the wall (measured in tests/tests/suite/extremes.rs: 90 of 800 particles through in a small dam break; 2 layers hold it); 3 fill the kernel support at h = 1.41 dp";

/// Checks every item of `case.geometry`; gives the cylinders' shapes.
pub(super) fn check_shapes(
    ck: &Checker<'_>,
    case: &Case,
    dim: usize,
    h: f64,
) -> Result<Vec<CylinderShape>, CaseError> {
    let geo = &case.geometry;
    let dp = case.dp;
    if geo.fluid.is_empty() {
        return Err(ck.fail("geometry.fluid", "no fluid box: a case needs fluid".into()));
    }
    for (i, fb) in geo.fluid.iter().enumerate() {
        check_fluid_box(ck, i, fb, dim)?;
    }
    let mdbc = matches!(case.boundary, BoundaryKind::Mdbc { .. });
    for (i, tk) in geo.tanks.iter().enumerate() {
        check_tank(ck, i, tk, dp, dim, mdbc)?;
    }
    for (i, wb) in geo.walls.iter().enumerate() {
        ck.boxed(&format!("geometry.walls[{i}]"), &wb.min, &wb.max, dim)?;
        check_rounding(ck, case, i, wb, dim)?;
    }
    let cylinders = geo
        .cylinders
        .iter()
        .enumerate()
        .map(|(i, c)| CylinderShape::from_case(ck, i, c, dim, dp))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(i) = geo.cylinders.iter().position(|c| c.layers == 1) {
        if mdbc {
            let f = format!("geometry.cylinders[{i}].layers");
            return Err(ck.fail(&f, MDBC_ONE_LAYER.into()));
        }
    }
    overlaps::check_fluid_boxes(ck, &geo.fluid, dp, dim)?;
    size::check_size(ck, case, &cylinders, dim, h)?;
    check_fluid_in_tanks(ck, case, &cylinders, dim)?;
    Ok(cylinders)
}

/// One fluid box: its corners, its velocity, and a Taylor-Green vortex alone and square in x-y.
fn check_fluid_box(ck: &Checker<'_>, i: usize, fb: &FluidBox, dim: usize) -> Result<(), CaseError> {
    let f = format!("geometry.fluid[{i}]");
    ck.boxed(&f, &fb.min, &fb.max, dim)?;
    if let Some(v) = &fb.velocity {
        ck.vector(&format!("{f}.velocity"), v, dim)?;
    }
    if let Some(u0) = fb.taylor_green {
        let field = format!("{f}.taylor_green");
        ck.positive(&field, u0)?;
        if fb.velocity.is_some() || fb.hydrostatic {
            return Err(ck.fail(
                &field,
                "a Taylor-Green vortex sets the velocity and the density: remove `velocity` and `hydrostatic`".into(),
            ));
        }
        let (lx, ly) = (fb.max[0] - fb.min[0], fb.max[1] - fb.min[1]);
        if (lx - ly).abs() > 1e-9 * lx {
            return Err(ck.fail(
                &field,
                format!("the vortex needs a box square in x-y (got {lx} x {ly} m)"),
            ));
        }
    }
    Ok(())
}

/// A wall box's rounded edges: a radius of at least `dp/2` (its particles lie `dp/2` inside the
/// arc) and at most half the smaller side in their plane, the axis in 3D only, and no periodic
/// axis the box spans in that plane (its faces there do not exist).
fn check_rounding(
    ck: &Checker<'_>,
    case: &Case,
    i: usize,
    wb: &WallBox,
    dim: usize,
) -> Result<(), CaseError> {
    let f = format!("geometry.walls[{i}]");
    let Some(r) = wb.corner_radius else {
        if wb.corner_axis.is_some() {
            return Err(ck.fail(
                &format!("{f}.corner_axis"),
                "the axis of rounded edges needs `corner_radius`: give it, or remove this field".into(),
            ));
        }
        return Ok(());
    };
    let field = format!("{f}.corner_radius");
    ck.positive(&field, r)?;
    let axis = match (dim, wb.corner_axis) {
        (2, Some(_)) => {
            return Err(ck.fail(
                &format!("{f}.corner_axis"),
                "a 2D box's rounded edges are its corners in the case's plane: remove the field".into(),
            ))
        }
        (2, None) => 1,
        (_, None) => {
            return Err(ck.fail(
                &field,
                "a 3D box rounds the four edges along one axis: give `corner_axis` (0 x, 1 y, 2 z)".into(),
            ))
        }
        (_, Some(a)) if a > 2 => {
            return Err(ck.fail(
                &format!("{f}.corner_axis"),
                format!("must be 0 (x), 1 (y) or 2 (z) (got {a})"),
            ))
        }
        (_, Some(a)) => a as usize,
    };
    let dp = case.dp;
    if r < 0.5 * dp {
        return Err(ck.fail(
            &field,
            format!(
                "must be at least dp/2 = {} m: the box's particles lie dp/2 inside its surface, so a smaller arc leaves its corner particles out (got {r})",
                0.5 * dp
            ),
        ));
    }
    let plane = rounding_plane(dim, axis);
    let side = plane.map(|a| wb.max[a] - wb.min[a]);
    let smaller = side[0].min(side[1]);
    if r > 0.5 * smaller * (1.0 + 1e-12) {
        return Err(ck.fail(
            &field,
            format!("must be at most half the box's smaller side in the plane of its rounded edges, {} m (got {r})", 0.5 * smaller),
        ));
    }
    let tol = position_tolerance(dp);
    if let Some(p) = case
        .periodic
        .iter()
        .find(|p| plane.contains(&p.axis) && wb.min[p.axis] <= p.min + tol && wb.max[p.axis] >= p.max - tol)
    {
        return Err(ck.fail(
            &field,
            format!(
                "the box spans the periodic axis {} in the plane of its rounded edges, where it has no faces to round",
                p.axis
            ),
        ));
    }
    Ok(())
}

/// One tank: its corners, an extent of whole `dp` along every axis, and enough wall layers.
fn check_tank(
    ck: &Checker<'_>,
    i: usize,
    tk: &Tank,
    dp: f64,
    dim: usize,
    mdbc: bool,
) -> Result<(), CaseError> {
    let f = format!("geometry.tanks[{i}]");
    ck.boxed(&f, &tk.min, &tk.max, dim)?;
    for d in 0..dim {
        let cells = (tk.max[d] - tk.min[d]) / dp;
        if (cells - cells.round()).abs() > 1e-6 * cells.max(1.0) {
            return Err(ck.fail(
                &format!("{f}.max"),
                format!(
                    "the tank's extent along axis {d} ({} m) is not a whole number of dp = {dp} m ({cells:.4} dp); the wall lattice would not close",
                    tk.max[d] - tk.min[d]
                ),
            ));
        }
    }
    if tk.layers == 0 {
        return Err(ck.fail(
            &format!("{f}.layers"),
            "a tank needs at least one wall layer".into(),
        ));
    }
    if tk.layers == 1 && mdbc {
        return Err(ck.fail(&format!("{f}.layers"), MDBC_ONE_LAYER.into()));
    }
    Ok(())
}

/// The tolerance of the geometry's comparisons of positions: `1e-9 dp`.
pub(super) fn position_tolerance(dp: f64) -> f64 {
    1e-9 * dp
}

/// The circular tanks (cylinders with the fluid `inside`) whose bounding box holds the fluid
/// box `fb`.
pub(super) fn circular_tanks_around<'a>(
    cylinders: &'a [CylinderShape],
    fb: &FluidBox,
    tol: f64,
) -> Vec<&'a CylinderShape> {
    cylinders
        .iter()
        .filter(|c| c.inside && c.bounds_box(&fb.min, &fb.max, tol))
        .collect()
}

/// With tanks (box or circular), every fluid box inside one: a box tank's inner box or a
/// circular tank's bounding box.
fn check_fluid_in_tanks(
    ck: &Checker<'_>,
    case: &Case,
    cylinders: &[CylinderShape],
    dim: usize,
) -> Result<(), CaseError> {
    let geo = &case.geometry;
    if geo.tanks.is_empty() && !cylinders.iter().any(|c| c.inside) {
        return Ok(());
    }
    let tol = position_tolerance(case.dp);
    for (i, fb) in geo.fluid.iter().enumerate() {
        let inside = geo
            .tanks
            .iter()
            .any(|tk| (0..dim).all(|d| fb.min[d] >= tk.min[d] - tol && fb.max[d] <= tk.max[d] + tol));
        if !inside && circular_tanks_around(cylinders, fb, tol).is_empty() {
            return Err(ck.fail(
                &format!("geometry.fluid[{i}]"),
                format!("the fluid box {:?}..{:?} is not inside any tank", fb.min, fb.max),
            ));
        }
    }
    Ok(())
}
