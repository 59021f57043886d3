//! The floating bodies of a case: each floating wall item's mass, centre of mass, inertia,
//! freedom, springs and dampers, from its spec and its particles (docs/floating.md).

use super::{pad, BoxShape, BuiltParticles, Case, CaseError, Checker, DofName, FloatingSpec};
use crate::bodies::{
    ContactLaw, Damper, Dof, FloatingBody, Freedom, LoadTable, MassProperties, RigidBody, Rotation, Spring,
};
use glam::{DMat3, DVec3};
use sph_boundary::motion::MotionTable;
use std::f64::consts::PI;

/// A floating item: its field, its wall group, its spec and its volume.
struct Item<'a> {
    field: String,
    group: u32,
    spec: &'a FloatingSpec,
    volume: f64,
    has_motion: bool,
}

/// The floating items of the case, in group order (tanks, then wall boxes, then cylinders).
fn floating_items<'a>(ck: &Checker<'_>, case: &'a Case, dim: usize) -> Result<Vec<Item<'a>>, CaseError> {
    let geo = &case.geometry;
    let mut items = Vec::new();
    let tanks = geo.tanks.len();
    for (i, w) in geo.walls.iter().enumerate() {
        if let Some(spec) = &w.floating {
            let volume = BoxShape::of(w, dim).volume();
            items.push(Item {
                field: format!("geometry.walls[{i}].floating"),
                group: (tanks + i) as u32,
                spec,
                volume,
                has_motion: w.motion.is_some(),
            });
        }
    }
    for (j, c) in geo.cylinders.iter().enumerate() {
        if let Some(spec) = &c.floating {
            let field = format!("geometry.cylinders[{j}].floating");
            if c.inside {
                return Err(ck.fail(&field, "a circular tank (`inside: true`) cannot float".into()));
            }
            let area = PI * c.radius * c.radius;
            let volume = if dim == 3 {
                area * (c.max.unwrap_or(0.0) - c.min.unwrap_or(0.0))
            } else {
                area
            };
            items.push(Item {
                field,
                group: (tanks + geo.walls.len() + j) as u32,
                spec,
                volume,
                has_motion: c.motion.is_some(),
            });
        }
    }
    Ok(items)
}

/// The degree of freedom `name` in the solver's axes (in 2D `0` horizontal, `1` vertical,
/// rotations about `2`); `None` for one a 2D body does not have.
fn dof_of(name: DofName, dim: usize) -> Option<Dof> {
    let v = dim - 1;
    Some(match (name, dim) {
        (DofName::Surge, _) => Dof::Translation(0),
        (DofName::Heave, _) => Dof::Translation(v),
        (DofName::Pitch, 2) => Dof::Rotation(2),
        (DofName::Sway, 3) => Dof::Translation(1),
        (DofName::Roll, 3) => Dof::Rotation(0),
        (DofName::Pitch, 3) => Dof::Rotation(1),
        (DofName::Yaw, 3) => Dof::Rotation(2),
        _ => return None,
    })
}

/// The body's freedom from the degrees of freedom it holds fixed.
fn freedom(ck: &Checker<'_>, field: &str, fixed: &[DofName], dim: usize) -> Result<Freedom, CaseError> {
    let mut translate = [true, true, dim == 3];
    let mut rotate = if dim == 3 { [true; 3] } else { [false, false, true] };
    for &name in fixed {
        match dof_of(name, dim) {
            Some(Dof::Translation(i)) => translate[i] = false,
            Some(Dof::Rotation(i)) => rotate[i] = false,
            None => {
                return Err(ck.fail(
                    &format!("{field}.fixed"),
                    format!("a 2D body has Surge, Heave and Pitch only, not {name:?}"),
                ))
            }
        }
    }
    let free: Vec<usize> = (0..3).filter(|&i| rotate[i]).collect();
    let rotate = match free.len() {
        0 => Rotation::Fixed,
        1 => Rotation::Axis(DVec3::AXES[free[0]]),
        3 => Rotation::Free,
        _ => {
            return Err(ck.fail(
                &format!("{field}.fixed"),
                "two free rotations are not supported: fix none, two or all three of Roll, Pitch and Yaw"
                    .into(),
            ))
        }
    };
    Ok(Freedom { translate, rotate })
}

/// The inertia tensor given in the case (2D: `[I]` about the out-of-plane axis; 3D: three
/// diagonal values or six with the products), refused where it is not positive definite.
fn given_inertia(ck: &Checker<'_>, field: &str, v: &[f64], dim: usize) -> Result<DMat3, CaseError> {
    let bad = |why: &str| Err(ck.fail(field, why.to_string()));
    let m = match (dim, v.len()) {
        (2, 1) => DMat3::from_diagonal(DVec3::new(v[0], v[0], v[0])),
        (3, 3) => DMat3::from_diagonal(DVec3::new(v[0], v[1], v[2])),
        (3, 6) => DMat3::from_cols_array(&[v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2]]),
        (2, _) => return bad("a 2D body's inertia is one value, about the axis out of the plane"),
        _ => return bad("a 3D body's inertia is [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]"),
    };
    if v.iter().any(|x| !x.is_finite()) {
        return bad("the inertia must be finite");
    }
    // Sylvester's criterion on the leading minors
    let (a, b) = (m.x_axis.x, m.x_axis.x * m.y_axis.y - m.y_axis.x * m.x_axis.y);
    if a <= 0.0 || b <= 0.0 || m.determinant() <= 0.0 {
        return bad("the inertia tensor must be positive definite");
    }
    Ok(m)
}

/// The inertia about `c` of `points`, each of mass `share`: `sum share (|r|^2 1 - r r^T)`.
fn particle_inertia(points: &[DVec3], c: DVec3, share: f64) -> DMat3 {
    points.iter().fold(DMat3::ZERO, |acc, &x| {
        let r = x - c;
        let outer = DMat3::from_cols(r * r.x, r * r.y, r * r.z);
        acc + (DMat3::IDENTITY * r.length_squared() - outer) * share
    })
}

/// The floating bodies of `case`, whose walls `parts` holds; refuses a spec that is incomplete,
/// contradictory or impossible, naming its field.
pub(super) fn build_bodies(
    ck: &Checker<'_>,
    case: &Case,
    dim: usize,
    names: &[String],
    parts: &BuiltParticles,
) -> Result<Vec<FloatingBody>, CaseError> {
    let mut bodies = Vec::new();
    for item in floating_items(ck, case, dim)? {
        let (field, spec) = (&item.field, item.spec);
        if item.has_motion {
            return Err(ck.fail(
                field,
                "a wall item either floats or moves by a law, not both".into(),
            ));
        }
        let mass = match (spec.density, spec.mass) {
            (Some(rho), None) => {
                ck.positive(&format!("{field}.density"), rho)?;
                rho * item.volume
            }
            (None, Some(m)) => {
                ck.positive(&format!("{field}.mass"), m)?;
                m
            }
            _ => {
                return Err(ck.fail(
                    field,
                    "give the body's `density` or its `mass`, one of the two".into(),
                ))
            }
        };
        let points: Vec<DVec3> = parts
            .wall_pos
            .iter()
            .zip(&parts.wall_group)
            .filter(|(_, &g)| u32::from(g) == item.group)
            .map(|(p, _)| DVec3::from_array(*p))
            .collect();
        if points.is_empty() {
            return Err(ck.fail(field, "the item has no wall particle to float".into()));
        }
        let centre = match &spec.centre {
            Some(c) => {
                ck.vector(&format!("{field}.centre"), c, dim)?;
                DVec3::from_array(pad(c))
            }
            None => points.iter().copied().sum::<DVec3>() / points.len() as f64,
        };
        let freedom = freedom(ck, field, &spec.fixed, dim)?;
        let inertia = match &spec.inertia {
            Some(v) => given_inertia(ck, &format!("{field}.inertia"), v, dim)?,
            None => particle_inertia(&points, centre, mass / points.len() as f64),
        };
        if let Rotation::Axis(e) = freedom.rotate {
            if e.dot(inertia * e) <= 0.0 {
                return Err(ck.fail(
                    &format!("{field}.inertia"),
                    "the inertia about the body's axis of rotation must be positive".into(),
                ));
            }
        }
        let velocity = match &spec.velocity {
            Some(v) => {
                ck.vector(&format!("{field}.velocity"), v, dim)?;
                DVec3::from_array(pad(v))
            }
            None => DVec3::ZERO,
        };
        let omega = match (&spec.angular_velocity, dim) {
            (None, _) => DVec3::ZERO,
            (Some(w), 2) if w.len() == 1 && w[0].is_finite() => DVec3::new(0.0, 0.0, w[0]),
            (Some(w), 3) if w.len() == 3 && w.iter().all(|x| x.is_finite()) => DVec3::from_slice(w),
            _ => {
                return Err(ck.fail(
                    &format!("{field}.angular_velocity"),
                    "one finite value in 2D, three in 3D".into(),
                ))
            }
        };
        let mp = MassProperties::new(mass, inertia, freedom);
        let rigid = RigidBody::new(mp, centre, velocity, omega);
        let mut body = FloatingBody::new(names[item.group as usize].clone(), item.group, rigid);
        for (s, sp) in spec.springs.iter().enumerate() {
            let f = format!("{field}.springs[{s}]");
            ck.vector(&format!("{f}.anchor"), &sp.anchor, dim)?;
            ck.vector(&format!("{f}.attach"), &sp.attach, dim)?;
            ck.positive(&format!("{f}.stiffness"), sp.stiffness)?;
            if !(sp.damping >= 0.0 && sp.damping.is_finite()) {
                return Err(ck.fail(&format!("{f}.damping"), "must be finite and not negative".into()));
            }
            let (anchor, attach0) = (
                DVec3::from_array(pad(&sp.anchor)),
                DVec3::from_array(pad(&sp.attach)),
            );
            let rest_length = sp.rest_length.unwrap_or_else(|| (attach0 - anchor).length());
            if !(rest_length >= 0.0 && rest_length.is_finite()) {
                return Err(ck.fail(
                    &format!("{f}.rest_length"),
                    "must be finite and not negative".into(),
                ));
            }
            body.springs.push(Spring {
                anchor,
                attach0,
                stiffness: sp.stiffness,
                rest_length,
                damping: sp.damping,
                slack: sp.slack,
            });
        }
        for (d, ds) in spec.dampers.iter().enumerate() {
            let f = format!("{field}.dampers[{d}]");
            ck.positive(&format!("{f}.coefficient"), ds.coefficient)?;
            let Some(dof) = dof_of(ds.dof, dim) else {
                return Err(ck.fail(&format!("{f}.dof"), format!("a 2D body has no {:?}", ds.dof)));
            };
            if spec.fixed.contains(&ds.dof) {
                return Err(ck.fail(
                    &format!("{f}.dof"),
                    format!("{:?} is held fixed: a damper on it does nothing", ds.dof),
                ));
            }
            body.dampers.push(Damper {
                dof,
                coefficient: ds.coefficient,
            });
        }
        if let Some(file) = &spec.load_table {
            body.load_table = Some(load_table(ck, &format!("{field}.load_table"), file, dim)?);
        }
        let c = &spec.contact;
        if !(0.0..=1.0).contains(&c.restitution) {
            return Err(ck.fail(
                &format!("{field}.contact.restitution"),
                format!(
                    "{} is not a coefficient of restitution: it must be in [0, 1]",
                    c.restitution
                ),
            ));
        }
        if !(c.friction >= 0.0 && c.friction.is_finite()) {
            return Err(ck.fail(
                &format!("{field}.contact.friction"),
                "must be finite and not negative".into(),
            ));
        }
        if !(spec.pause >= 0.0 && spec.pause.is_finite()) {
            return Err(ck.fail(
                &format!("{field}.pause"),
                "must be finite and not negative".into(),
            ));
        }
        if spec.pause > 0.0 && (velocity != DVec3::ZERO || omega != DVec3::ZERO) {
            return Err(ck.fail(
                &format!("{field}.pause"),
                "a body held for a pause starts at rest: give `pause` or an initial velocity, not both"
                    .into(),
            ));
        }
        body.pause = spec.pause;
        body.contact = ContactLaw {
            restitution: c.restitution,
            friction: c.friction,
        };
        bodies.push(body);
    }
    if !bodies.is_empty() && !case.periodic.is_empty() {
        return Err(ck.fail(
            "periodic",
            "floating bodies in a periodic domain are not supported: a body's particles would have to wrap"
                .into(),
        ));
    }
    if !bodies.is_empty() && case.integrator == crate::params::Integrator::Verlet {
        return Err(ck.fail(
            "integrator",
            "floating bodies move with the symplectic integrator only: set `integrator: Symplectic`".into(),
        ));
    }
    Ok(bodies)
}

/// The load table in `file` (relative to the case file), refused naming `field` and the row.
fn load_table(ck: &Checker<'_>, field: &str, file: &str, dim: usize) -> Result<LoadTable, CaseError> {
    let path = super::wall_groups::base_dir(ck.file).join(file);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| ck.fail(field, format!("cannot read {}: {e}", path.display())))?;
    parse_load_table(&text, dim).map_err(|reason| ck.fail(field, format!("{}: {reason}", path.display())))
}

/// A load table from CSV text: a header line, then `t, fx, fz, moment` (2D) or `t, fx, fy, fz,
/// mx, my, mz` (3D) per row.
fn parse_load_table(text: &str, dim: usize) -> Result<LoadTable, String> {
    let (columns, names) = if dim == 2 {
        (4, "t, fx, fz, moment")
    } else {
        (7, "t, fx, fy, fz, mx, my, mz")
    };
    let what = format!("a {dim}D load table has {columns} ({names})");
    let rows = super::motion::numeric_rows(text, columns, &what)?;
    let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let (forces, moments) = rows
        .iter()
        .map(|r| {
            if dim == 2 {
                ([r[1], r[2], 0.0], [0.0, 0.0, r[3]])
            } else {
                ([r[1], r[2], r[3]], [r[4], r[5], r[6]])
            }
        })
        .unzip();
    let force = MotionTable::new(times.clone(), forces).map_err(|e| e.to_string())?;
    let moment = MotionTable::new(times, moments).map_err(|e| e.to_string())?;
    Ok(LoadTable { force, moment })
}

#[cfg(test)]
mod tests {
    use super::parse_load_table;
    use glam::DVec3;

    #[test]
    fn load_tables_interpolate_and_refuse_bad_rows() {
        let t = parse_load_table("t, fx, fz, m\n0, 0, 0, 0\n2, 4, -2, 1\n", 2).unwrap();
        assert_eq!(t.at(1.0), (DVec3::new(2.0, -1.0, 0.0), DVec3::new(0.0, 0.0, 0.5)));
        assert_eq!(t.at(9.0), (DVec3::new(4.0, -2.0, 0.0), DVec3::new(0.0, 0.0, 1.0)));
        assert!(parse_load_table("t,fx,fz,m\n0,1,2\n", 2)
            .unwrap_err()
            .contains("row 1: 3 columns"));
        assert!(parse_load_table("t,fx,fz,m\n0,1,2,x\n", 2)
            .unwrap_err()
            .contains("`x` is not a number"));
        assert!(parse_load_table("h\n1,0,0,0\n0,0,0,0\n", 2)
            .unwrap_err()
            .contains("does not exceed"));
        let t3 = parse_load_table("t,fx,fy,fz,mx,my,mz\n0,1,2,3,4,5,6\n", 3).unwrap();
        assert_eq!(t3.at(0.0), (DVec3::new(1.0, 2.0, 3.0), DVec3::new(4.0, 5.0, 6.0)));
    }
}
