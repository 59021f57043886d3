//! Tests of the circles and cylinders (`cylinder.rs`): ring counts and spacing, the ghost nodes
//! as mirrors across the curved surface and the flat caps, the displaced fluid, whole cases with
//! mDBC, and the errors naming their field.

use super::*;
use crate::case::normals::resolve_normals;
use crate::case::{parse_case, CaseError};

/// Distances below this are round-off: positions are sums of a few terms of size 1 m at most.
const ROUND_OFF: f64 = 1e-12;

fn circle(centre: [f64; 2], radius: f64, layers: u32, inside: bool) -> CylinderShape {
    CylinderShape {
        centre: [centre[0], centre[1], 0.0],
        radius,
        layers,
        inside,
        axial: None,
    }
}

/// Groups particles by their distance from the axis (rings `dp` apart: 1e-9 separates them).
fn rings_of(c: &CylinderShape, pos: &[[f64; 3]]) -> Vec<(f64, Vec<[f64; 3]>)> {
    let mut rings: Vec<(f64, Vec<[f64; 3]>)> = Vec::new();
    for x in pos {
        let rho = c.radial(x).0;
        match rings.iter_mut().find(|(r, _)| (r - rho).abs() < 1e-9) {
            Some((_, list)) => list.push(*x),
            None => rings.push((rho, vec![*x])),
        }
    }
    rings
}

#[test]
fn rings_hold_round_2_pi_r_over_dp_particles_about_dp_apart() {
    let dp = 0.01;
    // solid: rings at 0.095, 0.085, 0.075; 2 pi r / dp = 59.69, 53.41, 47.12
    // tank: rings at 0.105, 0.115, 0.125; 2 pi r / dp = 65.97, 72.26, 78.54
    for (inside, radii, counts) in [
        (false, [0.095, 0.085, 0.075], [60, 53, 47]),
        (true, [0.105, 0.115, 0.125], [66, 72, 79]),
    ] {
        let c = circle([0.3, 0.2], 0.1, 3, inside);
        let mut pos = Vec::new();
        c.walls(dp, &mut pos);
        let rings = rings_of(&c, &pos);
        assert_eq!(rings.len(), 3);
        for ((rho, list), (r, n)) in rings.iter().zip(radii.iter().zip(counts)) {
            assert!((rho - r).abs() < ROUND_OFF, "ring at {rho}, expected {r}");
            assert_eq!(list.len(), n, "ring {r}");
            // consecutive particles (placed in angle order, the last next to the first): the
            // chord 2 r sin(pi/n) must lie in [0.9, 1.1] dp (here 0.994 to 1.007 dp)
            for k in 0..n {
                let (a, b) = (list[k], list[(k + 1) % n]);
                let s = (a[0] - b[0]).hypot(a[1] - b[1]) / dp;
                assert!((0.9..=1.1).contains(&s), "ring {r}: spacing {s} dp");
            }
        }
    }
}

#[test]
fn a_ring_below_half_dp_is_the_centre_particle() {
    let mut v = Vec::new();
    ring(&[1.0, 2.0, 0.0], 0.004, [0, 1], 0.01, &mut v);
    assert_eq!(v, vec![[1.0, 2.0, 0.0]]);
    // at 0.6 dp: round(2 pi 0.6) = round(3.77) = 4 particles
    v.clear();
    ring(&[0.0; 3], 0.006, [0, 1], 0.01, &mut v);
    assert_eq!(v.len(), 4);
    // a full disc, R = 5.5 dp with 6 layers: rings at 5, 4, 3, 2, 1 dp (31, 25, 19, 13, 6
    // particles) and the centre
    let c = circle([0.0, 0.0], 0.055, 6, false);
    v.clear();
    c.walls(0.01, &mut v);
    assert_eq!(v.len(), 31 + 25 + 19 + 13 + 6 + 1);
    assert_eq!(v.iter().filter(|x| x[0] == 0.0 && x[1] == 0.0).count(), 1);
    assert!(c.candidates(&[0.0; 3], 0.01).is_empty());
}

#[test]
fn ghost_nodes_mirror_across_the_curved_surface() {
    let dp = 0.01;
    for inside in [false, true] {
        let c = circle([0.3, 0.2], 0.1, 3, inside);
        let mut pos = Vec::new();
        c.walls(dp, &mut pos);
        for x in &pos {
            let cand = c.candidates(x, dp);
            let n = cand[0];
            let rho = c.radial(x).0;
            let g = [x[0] + n[0], x[1] + n[1], 0.0];
            let (rg, eg) = c.radial(&g);
            // the mirror lies at R + (R - rho) from the axis, on the same ray
            assert!((rg - (2.0 * c.radius - rho)).abs() < ROUND_OFF, "{x:?}: {rg}");
            let e = c.radial(x).1;
            assert!((eg[0] - e[0]).abs() < 1e-9 && (eg[1] - e[1]).abs() < 1e-9);
            // first layer: the ghost lies dp/2 beyond the surface, on the fluid side
            if (rho - c.radius).abs() < 0.6 * dp {
                let beyond = if inside { c.radius - rg } else { rg - c.radius };
                assert!((beyond - 0.5 * dp).abs() < ROUND_OFF, "{x:?}: {beyond}");
            }
        }
    }
}

#[test]
fn the_centre_of_a_full_disc_is_buried() {
    // R = 5.5 dp: the centre is 5.5 dp from the surface, farther than 2h = 2.83 dp from any
    // fluid site, and has no candidate; every ring particle has its radial mirror
    let dp = 0.01;
    let c = circle([0.0, 0.0], 0.055, 6, false);
    let mut pos = Vec::new();
    c.walls(dp, &mut pos);
    let cand: Vec<_> = pos.iter().map(|x| c.candidates(x, dp)).collect();
    let outside = |x: &[f64; 3]| !c.within(x);
    let r = resolve_normals(&pos, &cand, dp, 1.414 * dp, 2, &outside);
    assert!(r.exposed.is_empty(), "{:?}", r.exposed);
    assert_eq!(r.buried, 1);
    for (k, x) in pos.iter().enumerate() {
        if x[0] == 0.0 && x[1] == 0.0 {
            assert_eq!(r.normal[k], [0.0; 3]);
        } else {
            assert_eq!(r.normal[k], cand[k][0], "{x:?}");
        }
    }
}

#[test]
fn cylinder_caps_take_axial_normals_and_the_rim_ties() {
    // axis y, R = 0.1, dp = 0.02, 3 layers, length 0.2 (10 layers along the axis: caps of 3 at
    // either end, 4 of side rings between)
    let dp = 0.02;
    let c = CylinderShape {
        centre: [0.5, 0.0, 0.4],
        radius: 0.1,
        layers: 3,
        inside: false,
        axial: Some((1, 0.0, 0.2)),
    };
    let mut pos = Vec::new();
    c.walls(dp, &mut pos);
    // cap discs: rings at 0.09, 0.07, 0.05, 0.03, 0.01 (28, 22, 16, 9, 3 particles); side: 3 rings
    let disc = 28 + 22 + 16 + 9 + 3;
    assert_eq!(pos.len(), 6 * disc + 4 * (28 + 22 + 16));
    let tie = 1e-6 * dp;
    let (mut axial, mut rim) = (0, 0);
    for x in &pos {
        let n = c.candidates(x, dp)[0];
        let (rho, e) = c.radial(x);
        let (d_r, d_lo, d_hi) = (c.radius - rho, x[1], 0.2 - x[1]);
        let d_cap = d_lo.min(d_hi);
        let sign = if d_lo < d_hi { -1.0 } else { 1.0 };
        if d_cap < d_r - tie {
            // the cap is nearest: n = -+ 2 d e_y, nothing radial
            axial += 1;
            assert!(n[0] == 0.0 && n[2] == 0.0, "{x:?}: {n:?}");
            assert!((n[1] - sign * 2.0 * d_cap).abs() < ROUND_OFF, "{x:?}: {n:?}");
        } else if (d_cap - d_r).abs() <= tie {
            // the rim: the mirror through the edge, 2 d (e_r -+ e_y)
            rim += 1;
            for (got, want) in [
                (n[0], 2.0 * d_r * e[0]),
                (n[1], sign * 2.0 * d_cap),
                (n[2], 2.0 * d_r * e[2]),
            ] {
                assert!((got - want).abs() < ROUND_OFF, "{x:?}: {n:?}");
            }
        } else {
            assert!(n[1] == 0.0, "{x:?}: {n:?}");
            let rg = c.radial(&[x[0] + n[0], x[1], x[2] + n[2]]).0;
            assert!((rg - (2.0 * c.radius - rho)).abs() < ROUND_OFF);
        }
    }
    // rim: ring j in cap layer j at either end (28 + 22 + 16); axial: the rings j > i in cap
    // layer i (i = 0: 22 + 16 + 9 + 3, i = 1: 16 + 9 + 3, i = 2: 9 + 3); the rings j < i of a cap
    // are nearer the side and mirror radially
    assert_eq!(rim, 2 * (28 + 22 + 16));
    assert_eq!(axial, 2 * (50 + 28 + 12));
    let cand: Vec<_> = pos.iter().map(|x| c.candidates(x, dp)).collect();
    let outside = |x: &[f64; 3]| !c.within(x);
    let r = resolve_normals(&pos, &cand, dp, 1.732 * dp, 3, &outside);
    assert!(r.exposed.is_empty() && r.buried == 0, "{r:?}");
    assert_eq!(r.normal, cand.iter().map(|c| c[0]).collect::<Vec<_>>());
}

#[test]
fn a_cylindrical_can_mirrors_into_its_fluid() {
    // a closed can, axis z, fluid inside: every primary ghost node lies in the fluid's cylinder
    // rho <= R - dp/2, min + dp/2 <= z <= max - dp/2 (the mirrors of the layers at dp/2, 3dp/2,
    // 5dp/2 beyond the surface, for R = 0.1 and length 0.2 well inside)
    let dp = 0.02;
    let c = CylinderShape {
        centre: [0.0, 0.0, 0.0],
        radius: 0.1,
        layers: 3,
        inside: true,
        axial: Some((2, 0.0, 0.2)),
    };
    let mut pos = Vec::new();
    c.walls(dp, &mut pos);
    let cand: Vec<_> = pos.iter().map(|x| c.candidates(x, dp)).collect();
    for (x, n) in pos.iter().zip(&cand) {
        let g = [x[0] + n[0][0], x[1] + n[0][1], x[2] + n[0][2]];
        let rg = c.radial(&g).0;
        assert!(rg <= c.radius - 0.5 * dp + ROUND_OFF, "{x:?} -> {g:?}");
        assert!(
            g[2] >= 0.5 * dp - ROUND_OFF && g[2] <= 0.2 - 0.5 * dp + ROUND_OFF,
            "{x:?} -> {g:?}"
        );
    }
    let r = resolve_normals(&pos, &cand, dp, 1.732 * dp, 3, &|x| c.within(x));
    assert!(r.exposed.is_empty() && r.buried == 0, "{r:?}");
}

/// A 2D tank of 1 m x 0.6 m, water 0.5 m deep, `dp` = 0.01, mDBC; `extra` goes into `geometry`
/// (also the wall boxes' tests, `box_shape_tests.rs`).
pub(in crate::case) fn case_2d(extra: &str) -> String {
    format!(
        r#"(
    dimension: 2,
    dp: 0.01,
    sound_speed: CoefSound(coef: 20.0),
    boundary: Mdbc(),
    time: (end: 0.1, output_interval: 0.05),
    geometry: (
        fluid: [(min: [0.0, 0.0], max: [1.0, 0.5], hydrostatic: true)],
        tanks: [(min: [0.0, 0.0], max: [1.0, 0.6])],
        {extra}
    ),
)"#
    )
}

#[test]
fn a_circle_in_the_water_displaces_it_and_every_wall_has_a_ghost() {
    let src = case_2d("cylinders: [(centre: [0.5, 0.25], radius: 0.1)],");
    let s = parse_case(&src, "case.ron", "case").unwrap();
    let p = &s.particles();
    let dist = |x: &[f64; 3]| (x[0] - 0.5).hypot(x[1] - 0.25);
    // the lattice points 0.005 + 0.01 i within R + dp/2 = 0.105 of the centre are not created
    let mut displaced = 0;
    for i in 0..100 {
        for j in 0..50 {
            let x = [0.005 + 0.01 * i as f64, 0.005 + 0.01 * j as f64, 0.0];
            displaced += usize::from(dist(&x) < 0.105);
        }
    }
    assert!(displaced > 300, "{displaced}");
    assert_eq!(p.fluid_pos.len(), 100 * 50 - displaced);
    assert!(p.fluid_pos.iter().all(|x| dist(x) >= 0.105 - 1e-9));
    // mDBC accepted: no exposed particle; nothing buried either (the circle is clear of the floor)
    assert_eq!(p.buried_walls, 0);
    let n_circle = 60 + 53 + 47;
    let first = p.wall_pos.len() - n_circle;
    for (x, n) in p.wall_pos[first..].iter().zip(&p.wall_normal[first..]) {
        let g = [x[0] + n[0], x[1] + n[1], 0.0];
        assert!((dist(&g) - (0.2 - dist(x))).abs() < ROUND_OFF, "{x:?}: {n:?}");
    }
}

#[test]
fn a_circular_tank_holds_its_fluid_inside() {
    // no box tank: the fluid box bounds the lower half of the circle and is clipped to it
    let src = r#"(
    dimension: 2,
    dp: 0.01,
    sound_speed: C0(20.0),
    boundary: Mdbc(),
    time: (end: 0.1, output_interval: 0.05),
    geometry: (
        fluid: [(min: [0.2, 0.2], max: [0.8, 0.5])],
        cylinders: [(centre: [0.5, 0.5], radius: 0.3, inside: true)],
    ),
)"#;
    let s = parse_case(src, "case.ron", "case").unwrap();
    let p = &s.particles();
    let dist = |x: &[f64; 3]| (x[0] - 0.5).hypot(x[1] - 0.5);
    // kept: the lattice points at most R - dp/2 = 0.295 from the centre
    let mut kept = 0;
    for i in 0..60 {
        for j in 0..30 {
            let x = [0.205 + 0.01 * i as f64, 0.205 + 0.01 * j as f64, 0.0];
            kept += usize::from(dist(&x) <= 0.295);
        }
    }
    assert_eq!(p.fluid_pos.len(), kept);
    assert!(p.fluid_pos.iter().all(|x| dist(x) <= 0.295 + 1e-9));
    // rings at 0.305, 0.315, 0.325: 192, 198, 204 particles, every one mirrored inwards
    assert_eq!(p.wall_pos.len(), 192 + 198 + 204);
    assert_eq!(p.buried_walls, 0);
    for (x, n) in p.wall_pos.iter().zip(&p.wall_normal) {
        let g = [x[0] + n[0], x[1] + n[1], 0.0];
        assert!((dist(&g) - (0.6 - dist(x))).abs() < ROUND_OFF, "{x:?}: {n:?}");
    }
}

#[test]
fn a_3d_cylinder_in_a_tank_displaces_the_fluid_around_it_and_its_ends() {
    // a horizontal cylinder (axis y, the default) across the middle of a 0.4 m cube of water
    let src = r#"(
    dimension: 3,
    dp: 0.02,
    sound_speed: CoefSound(coef: 20.0),
    boundary: Mdbc(),
    time: (end: 0.1, output_interval: 0.05),
    geometry: (
        fluid: [(min: [0.0, 0.0, 0.0], max: [0.4, 0.4, 0.4])],
        tanks: [(min: [0.0, 0.0, 0.0], max: [0.4, 0.4, 0.5])],
        cylinders: [(centre: [0.2, 0.0, 0.2], radius: 0.08, min: 0.1, max: 0.3)],
    ),
)"#;
    let s = parse_case(src, "case.ron", "case").unwrap();
    let p = &s.particles();
    let rho = |x: &[f64; 3]| (x[0] - 0.2).hypot(x[2] - 0.2);
    // displaced: within R + dp/2 = 0.09 of the axis and within dp/2 beyond the ends
    let inside = |x: &[f64; 3]| rho(x) < 0.09 - 1e-9 && x[1] > 0.09 + 1e-9 && x[1] < 0.31 - 1e-9;
    assert!(p.fluid_pos.iter().all(|x| !inside(x)));
    let mut displaced = 0;
    for i in 0..20 {
        for j in 0..20 {
            for k in 0..20 {
                let x = [
                    0.01 + 0.02 * i as f64,
                    0.01 + 0.02 * j as f64,
                    0.01 + 0.02 * k as f64,
                ];
                displaced += usize::from(inside(&x));
            }
        }
    }
    // 10 layers along y, each the 60 lattice points within 0.09 of the axis
    assert_eq!(displaced, 10 * 60);
    assert_eq!(p.fluid_pos.len(), 8000 - displaced);
    assert_eq!(p.buried_walls, 0);
}

fn invalid(src: &str) -> (String, Option<(usize, usize)>, String) {
    match parse_case(src, "case.ron", "case") {
        Err(CaseError::Invalid {
            field,
            location,
            reason,
            ..
        }) => (field, location, reason),
        other => panic!("expected a validation error, got {other:?}"),
    }
}

#[test]
fn bad_cylinder_fields_are_named() {
    let base = "cylinders: [(centre: [0.5, 0.25], radius: 0.1)],";
    for (edit, field) in [
        ("radius: -0.1", "geometry.cylinders[0].radius"),
        ("radius: 0.004", "geometry.cylinders[0].radius"),
        ("radius: 0.1, layers: 0", "geometry.cylinders[0].layers"),
        ("radius: 0.1, axis: 1", "geometry.cylinders[0].axis"),
        ("radius: 0.1, min: 0.0", "geometry.cylinders[0].min"),
    ] {
        let src = case_2d(&base.replace("radius: 0.1", edit));
        let (f, at, why) = invalid(&src);
        assert_eq!(f, field, "{edit}: {why}");
        assert!(
            at.is_some(),
            "{edit}: the field is written, its position is known"
        );
    }
    // the messages as docs/case-format.md quotes them (line 10 of the case holds the cylinder)
    for (edit, text) in [
        (
            "radius: -0.1",
            "case.ron:10:43: field `geometry.cylinders[0].radius`: must be a finite number > 0 (got -0.1)",
        ),
        (
            "radius: 0.1, axis: 1",
            "case.ron:10:56: field `geometry.cylinders[0].axis`: a 2D circle lies in the case's plane and has no axis or axial extent: remove the field",
        ),
    ] {
        let e = parse_case(&case_2d(&base.replace("radius: 0.1", edit)), "case.ron", "case").unwrap_err();
        assert_eq!(e.to_string(), text);
    }
    let (f, _, _) = invalid(&case_2d("cylinders: [(centre: [0.5], radius: 0.1)],"));
    assert_eq!(f, "geometry.cylinders[0].centre");
    // a circle filling the water: every particle of the fluid box displaced
    let (f, _, why) = invalid(&case_2d("cylinders: [(centre: [0.5, 0.25], radius: 2.0)],"));
    assert!(f == "geometry.fluid[0]" && why.contains("cylinder"), "{f}: {why}");
}

#[test]
fn bad_3d_cylinder_fields_are_named() {
    let case = |cyl: &str| {
        format!(
            r#"(
    dimension: 3,
    dp: 0.02,
    sound_speed: C0(20.0),
    time: (end: 0.1, output_interval: 0.05),
    geometry: (
        fluid: [(min: [0.0, 0.0, 0.0], max: [0.4, 0.4, 0.4])],
        cylinders: [{cyl}],
    ),
)"#
        )
    };
    for (cyl, field, located) in [
        (
            "(centre: [0.2, 0.0, 0.2], radius: 0.08, axis: 3, min: 0.1, max: 0.3)",
            "axis",
            true,
        ),
        ("(centre: [0.2, 0.0, 0.2], radius: 0.08, max: 0.3)", "min", false),
        ("(centre: [0.2, 0.0, 0.2], radius: 0.08, min: 0.1)", "max", false),
        (
            "(centre: [0.2, 0.0, 0.2], radius: 0.08, min: 0.3, max: 0.1)",
            "max",
            true,
        ),
        (
            "(centre: [0.2, 0.0, 0.2], radius: 0.08, min: 0.1, max: 0.31)",
            "max",
            true,
        ),
    ] {
        let (f, at, why) = invalid(&case(cyl));
        assert_eq!(f, format!("geometry.cylinders[0].{field}"), "{cyl}: {why}");
        assert_eq!(at.is_some(), located, "{cyl}");
    }
}

/// A known limitation: a circle closer to the floor than about 2.75 dp leaves floor particles
/// whose mirrors land among its rings (and rings whose mirrors land in the floor) with no valid
/// ghost; mDBC refuses the case, DBC takes it. With a 3 dp gap every particle has its mirror.
#[test]
fn a_circle_near_the_floor_needs_a_gap_under_mdbc() {
    for (cy, accepted) in [(0.1, false), (0.11, false), (0.13, true)] {
        let src = case_2d(&format!("cylinders: [(centre: [0.5, {cy}], radius: 0.1)],"));
        match parse_case(&src, "case.ron", "case") {
            Ok(s) => {
                assert!(accepted, "centre at {cy}: accepted");
                assert_eq!(s.particles().buried_walls, 0);
            }
            Err(CaseError::Invalid { field, .. }) => {
                assert!(!accepted && field == "boundary", "centre at {cy}: {field}");
                let dbc = src.replace("boundary: Mdbc(),", "boundary: Dbc,");
                assert!(parse_case(&dbc, "case.ron", "case").is_ok());
            }
            Err(e) => panic!("{e}"),
        }
    }
}
