//! Tests of the wall boxes (`box_shape.rs`): a square box as before, the rounded corners'
//! particles, count, volume and ghost nodes, the fluid they displace, whole cases, and the
//! errors naming their field.

use super::*;
use crate::case::cylinder::tests::case_2d;
use crate::case::{parse_case, CaseError};

/// Distances below this are round-off: positions are sums of a few terms of size 1 m at most.
const ROUND_OFF: f64 = 1e-12;

fn shape(lo: [f64; 3], hi: [f64; 3], dim: usize, rounding: Option<(f64, [usize; 2])>) -> BoxShape {
    BoxShape {
        lo,
        hi,
        dim,
        rounding: rounding.map(|(radius, plane)| Rounding { radius, plane }),
    }
}

/// The arc centre of the corner nearest `x` for a 2D box: `[lo + R, hi - R]`'s nearest corner.
fn arc_centre(b: &BoxShape, x: &[f64; 3]) -> [f64; 2] {
    let r = b.rounding.unwrap().radius;
    [0, 1].map(|a| x[a].clamp(b.lo[a] + r, b.hi[a] - r))
}

#[test]
fn a_square_box_is_its_lattice_with_the_faces_candidates() {
    let b = shape([0.1, 0.2, 0.0], [0.5, 0.46, 0.0], 2, None);
    let dp = 0.02;
    let (mut got, mut lattice) = (Vec::new(), Vec::new());
    b.walls(dp, &mut got);
    fill_box(&b.lo, &b.hi, dp, 2, &mut lattice);
    assert_eq!(got, lattice);
    assert_eq!(b.wall_count(dp), (20 * 13) as f64);
    assert!((b.volume() - 0.4 * 0.26).abs() < ROUND_OFF);
    for x in &got {
        assert!(b.corner(x).is_none());
        assert_eq!(
            b.candidates(x, &b.lo, &b.hi, dp),
            normals::box_candidates(x, &b.lo, &b.hi, 2, dp)
        );
    }
}

#[test]
fn a_corner_of_radius_2_dp_gives_its_outer_site_to_the_fluid() {
    // R = 2 dp: the corner square holds the sites dp/2 and 3dp/2 from each face, at distances
    // 1.5 sqrt(2) = 2.12, sqrt(1.5^2 + 0.5^2) = 1.58 (twice) and 0.5 sqrt(2) = 0.71 dp from the
    // arc centre; the one beyond R = 2 dp goes: one per corner, four in all
    let dp = 0.01;
    let b = shape([0.0, 0.0, 0.0], [0.2, 0.1, 0.0], 2, Some((2.0 * dp, [0, 1])));
    let mut pos = Vec::new();
    b.walls(dp, &mut pos);
    assert_eq!(pos.len(), 20 * 10 - 4);
    assert_eq!(b.wall_count(dp), pos.len() as f64);
    for (x, gone) in [
        ([0.005, 0.005], true),
        ([0.005, 0.015], false),
        ([0.015, 0.005], false),
        ([0.015, 0.015], false),
    ] {
        for corner in [
            [x[0], x[1]],
            [0.2 - x[0], x[1]],
            [x[0], 0.1 - x[1]],
            [0.2 - x[0], 0.1 - x[1]],
        ] {
            let here = pos
                .iter()
                .any(|p| (p[0] - corner[0]).abs() < 1e-9 && (p[1] - corner[1]).abs() < 1e-9);
            assert_eq!(here, !gone, "{corner:?}");
            // the fluid takes exactly the sites the body gives up
            let site = [corner[0], corner[1], 0.0];
            assert_eq!(b.displaces(&site, dp, 1e-9 * dp), !gone, "{corner:?}");
        }
    }
}

#[test]
fn rounded_corners_keep_the_sites_inside_the_arc() {
    // the moored section of cases/moored_section2d.ron at B/dp = 20: R = 2.56 dp
    let dp = 0.02;
    let r = 0.0512;
    let b = shape([3.4, 0.8, 0.0], [3.8, 1.06, 0.0], 2, Some((r, [0, 1])));
    let (mut pos, mut lattice) = (Vec::new(), Vec::new());
    b.walls(dp, &mut pos);
    fill_box(&b.lo, &b.hi, dp, 2, &mut lattice);
    assert_eq!(b.wall_count(dp), pos.len() as f64);
    let mut corner_kept = 0;
    for x in &lattice {
        let kept = pos.contains(x);
        match b.corner(x) {
            None => assert!(kept, "{x:?} off the corners is kept"),
            Some((d, _)) => {
                let c = arc_centre(&b, x);
                assert!(((x[0] - c[0]).hypot(x[1] - c[1]) - d).abs() < ROUND_OFF);
                assert_eq!(kept, d <= r + 1e-9 * dp, "{x:?} at {d}");
                corner_kept += usize::from(kept);
            }
        }
    }
    // dropped per corner: only the site (0.5, 0.5) dp from the faces, 2.91 dp from the centre
    // 2.56 dp in; the next, (0.5, 1.5) and (1.5, 0.5), lie 2.32 dp from it, inside R = 2.56 dp
    assert_eq!(lattice.len() - pos.len(), 4);
    assert!(corner_kept > 0);
}

#[test]
fn the_volume_is_the_rounded_section() {
    // a square of side 2R rounded with radius R is a circle: pi R^2
    let b = shape([0.0, 0.0, 0.0], [0.2, 0.2, 0.0], 2, Some((0.1, [0, 1])));
    assert!((b.volume() - std::f64::consts::PI * 0.01).abs() < ROUND_OFF);
    // the moored section: 0.4 x 0.26 less (4 - pi) 0.0512^2 = 0.104 - 0.0022500
    let s = shape([3.4, 0.8, 0.0], [3.8, 1.06, 0.0], 2, Some((0.0512, [0, 1])));
    assert!((s.volume() - (0.104 - (4.0 - std::f64::consts::PI) * 0.0512 * 0.0512)).abs() < ROUND_OFF);
    // in 3D the section times the length along the axis (here y, 0.3 m)
    let b3 = shape([0.0, 0.0, 0.0], [0.4, 0.3, 0.26], 3, Some((0.0512, [0, 2])));
    assert!((b3.volume() - 0.3 * s.volume()).abs() < ROUND_OFF);
}

#[test]
fn the_area_of_the_particles_is_the_rounded_section() {
    // each particle stands for dp^2, and the arc divides the sites between body and fluid, so the
    // particles' area is the section's to the lattice's scatter along the arcs: within 0.3 of the
    // strip pi R dp at every dp here (0.11-0.28 measured), and falling with dp. (Keeping only the
    // sites dp/2 inside the arc would fall short by 1.1-1.5 strips.)
    let (lo, hi, r) = ([0.0, 0.0, 0.0], [0.4, 0.26, 0.0], 0.08);
    let b = shape(lo, hi, 2, Some((r, [0, 1])));
    let exact = b.volume();
    let err = |dp: f64| (exact - b.wall_count(dp) * dp * dp).abs();
    for dp in [0.02, 0.01, 0.005, 0.0025, 0.00125] {
        let strip = std::f64::consts::PI * r * dp;
        assert!(err(dp) < 0.3 * strip, "dp {dp}: {} against {strip}", err(dp));
    }
    assert!(err(0.00125) < 0.1 * err(0.02), "{} {}", err(0.00125), err(0.02));
}

#[test]
fn corner_ghost_nodes_mirror_across_the_arc() {
    let dp = 0.01;
    let r = 0.04;
    let b = shape([0.0, 0.0, 0.0], [0.3, 0.2, 0.0], 2, Some((r, [0, 1])));
    let mut pos = Vec::new();
    b.walls(dp, &mut pos);
    let mut corners = 0;
    for x in &pos {
        let cands = b.candidates(x, &b.lo, &b.hi, dp);
        let Some((d, e)) = b.corner(x) else {
            assert_eq!(cands, normals::box_candidates(x, &b.lo, &b.hi, 2, dp));
            continue;
        };
        corners += 1;
        // the ghost node lies on the same ray from the arc centre, mirrored across the arc, or
        // across a surface dp/2 beyond the particle where the arc is nearer than that
        let n = cands[0];
        let c = arc_centre(&b, x);
        let g = [x[0] + n[0], x[1] + n[1]];
        let want = d + 2.0 * (r - d).max(0.5 * dp);
        assert!(
            ((g[0] - c[0]).hypot(g[1] - c[1]) - want).abs() < ROUND_OFF,
            "{x:?}"
        );
        assert!(
            (n[0] * e[1] - n[1] * e[0]).abs() < ROUND_OFF,
            "{x:?}: {n:?} along {e:?}"
        );
        assert!(
            n[0].hypot(n[1]) >= dp - ROUND_OFF,
            "{x:?}: the ghost node within dp"
        );
        assert_eq!(
            cands.len(),
            2,
            "in 2D the arc is the only face of a corner particle"
        );
    }
    // each corner square holds 16 sites, at (a, b) dp from the arc centre with a, b in
    // {0.5, 1.5, 2.5, 3.5}; the 3 with sqrt(a^2 + b^2) > R = 4 dp, (3.5, 3.5), (3.5, 2.5) and
    // (2.5, 3.5), are the fluid's
    assert_eq!(corners, 4 * 13);
}

#[test]
fn a_rounded_box_displaces_the_fluid_from_its_sites() {
    let dp = 0.01;
    let r = 0.03;
    let tol = 1e-9 * dp;
    let b = shape([0.2, 0.1, 0.0], [0.4, 0.3, 0.0], 2, Some((r, [0, 1])));
    // the fluid lattice around it (same lattice: points at 0.005 + 0.01 i)
    for i in 0..60 {
        for j in 0..40 {
            let x = [0.005 + 0.01 * i as f64, 0.005 + 0.01 * j as f64, 0.0];
            // in a corner the arc divides the sites; elsewhere the fluid keeps dp/2 from a face
            let core = [0, 1].map(|a| x[a].clamp(b.lo[a] + r, b.hi[a] - r));
            let out = [0, 1].map(|a| (x[a] - core[a]).abs());
            let grown = (0..2).all(|a| x[a] > b.lo[a] - 0.5 * dp + tol && x[a] < b.hi[a] + 0.5 * dp - tol);
            let want = if out[0] > 0.0 && out[1] > 0.0 {
                grown && out[0].hypot(out[1]) <= r + 1e-9 * dp
            } else {
                grown
            };
            assert_eq!(b.displaces(&x, dp, tol), want, "{x:?}");
        }
    }
}

#[test]
fn a_3d_box_rounds_the_edges_along_its_axis() {
    let dp = 0.01;
    let r = 0.02;
    // edges along y rounded (the plane x-z), 0.1 x 0.05 x 0.06
    let b = shape([0.0, 0.0, 0.0], [0.1, 0.05, 0.06], 3, Some((r, [0, 2])));
    let mut pos = Vec::new();
    b.walls(dp, &mut pos);
    // one site dropped per corner (R = 2 dp, as in 2D) on each of the 5 slices along y
    assert_eq!(pos.len(), 10 * 5 * 6 - 4 * 5);
    assert_eq!(b.wall_count(dp), pos.len() as f64);
    for x in &pos {
        let cands = b.candidates(x, &b.lo, &b.hi, dp);
        if let Some((d, e)) = b.corner(x) {
            // the arc and the two end faces along y compete; the nearest wins, ties sum
            assert_eq!(cands.len(), 4);
            let (to_arc, to_end) = ((r - d).max(0.5 * dp), x[1].min(0.05 - x[1]));
            if to_arc < to_end - 1e-9 {
                assert!((cands[0][1]).abs() < ROUND_OFF);
                assert!((cands[0][0] - 2.0 * to_arc * e[0]).abs() < ROUND_OFF);
            } else if to_end < to_arc - 1e-9 {
                assert!(cands[0][0].abs() < ROUND_OFF && cands[0][2].abs() < ROUND_OFF);
            }
        }
    }
}

#[test]
fn a_floating_rounded_box_fills_its_corners_with_water_and_weighs_its_area() {
    let wall = |radius: &str| {
        format!(
            "walls: [(min: [0.4, 0.4], max: [0.6, 0.56], name: Some(\"hull\"){radius}, floating: Some((density: 500.0)))],"
        )
    };
    let square = parse_case(&case_2d(&wall("")), "case.ron", "case").unwrap();
    let rounded = parse_case(&case_2d(&wall(", corner_radius: Some(0.04)")), "case.ron", "case").unwrap();
    // the rounded box: 4 corners of R = 4 dp drop lattice sites; the fluid takes those of the
    // two bottom corners, below the water line (the top ones are dry)
    let (ps, pr) = (square.particles(), rounded.particles());
    let b = shape([0.4, 0.4, 0.0], [0.6, 0.56, 0.0], 2, Some((0.04, [0, 1])));
    let mut walls = Vec::new();
    b.walls(0.01, &mut walls);
    assert_eq!(ps.wall_pos.len() - pr.wall_pos.len(), 20 * 16 - walls.len());
    let gained: Vec<&[f64; 3]> = pr
        .fluid_pos
        .iter()
        .filter(|x| !ps.fluid_pos.contains(x))
        .collect();
    assert_eq!(
        gained.len(),
        2 * 3,
        "three sites in each bottom corner, as for R = 4 dp above"
    );
    assert_eq!(pr.fluid_pos.len(), ps.fluid_pos.len() + gained.len());
    for x in gained {
        let (d, _) = b.corner(x).expect("the water gained lies in a corner");
        assert!(d > 0.04, "{x:?} at {d}");
    }
    // mass from the density and the rounded area: 500 (0.2 x 0.16 - (4 - pi) 0.04^2)
    let m = |s: &crate::case::Setup| s.bodies()[0].body.mass.mass;
    assert!((m(&square) - 500.0 * 0.032).abs() < 1e-9);
    let area = 0.032 - (4.0 - std::f64::consts::PI) * 0.0016;
    assert!((m(&rounded) - 500.0 * area).abs() < 1e-9, "{}", m(&rounded));
    // mDBC accepted every corner particle (an exposed one refuses the case)
    assert_eq!(pr.wall_normal.len(), pr.wall_pos.len());
}

#[test]
fn a_fixed_rounded_box_may_stand_in_the_water() {
    // a square fixed box overlapping the fluid is refused; a rounded one displaces it
    let fixed = |radius: &str| format!("walls: [(min: [0.4, 0.1], max: [0.6, 0.3]{radius})],");
    assert!(parse_case(&case_2d(&fixed("")), "case.ron", "case").is_err());
    assert!(parse_case(
        &case_2d(&fixed(", corner_radius: Some(0.02)")),
        "case.ron",
        "case"
    )
    .is_ok());
}

fn invalid(src: &str) -> (String, String) {
    match parse_case(src, "case.ron", "case") {
        Err(CaseError::Invalid { field, reason, .. }) => (field, reason),
        other => panic!("expected a validation error, got {other:?}"),
    }
}

#[test]
fn bad_rounding_fields_are_named() {
    let wall = |extra: &str| format!("walls: [(min: [0.4, 0.4], max: [0.6, 0.56]{extra})],");
    for (extra, field, says) in [
        (
            ", corner_radius: Some(-0.01)",
            "geometry.walls[0].corner_radius",
            "> 0",
        ),
        (
            ", corner_radius: Some(0.004)",
            "geometry.walls[0].corner_radius",
            "dp/2",
        ),
        (
            ", corner_radius: Some(0.09)",
            "geometry.walls[0].corner_radius",
            "half the box's smaller side",
        ),
        (
            ", corner_radius: Some(0.02), corner_axis: Some(1)",
            "geometry.walls[0].corner_axis",
            "remove",
        ),
        (
            ", corner_axis: Some(1)",
            "geometry.walls[0].corner_axis",
            "corner_radius",
        ),
    ] {
        let (f, why) = invalid(&case_2d(&wall(extra)));
        assert_eq!(f, field, "{extra}: {why}");
        assert!(why.contains(says), "{extra}: {why}");
    }
    // a box spanning a periodic axis has no faces there to round
    let periodic = case_2d("walls: [(min: [0.0, 0.0], max: [1.0, 0.1], corner_radius: Some(0.02))],")
        .replace("tanks: [(min: [0.0, 0.0], max: [1.0, 0.6])],", "")
        .replace(
            "fluid: [(min: [0.0, 0.0], max: [1.0, 0.5]",
            "fluid: [(min: [0.0, 0.12], max: [1.0, 0.5]",
        )
        .replace(
            "    geometry:",
            "    periodic: [(axis: 0, min: 0.0, max: 1.0)],\n    geometry:",
        );
    let (f, why) = invalid(&periodic);
    assert_eq!(f, "geometry.walls[0].corner_radius", "{why}");
    assert!(why.contains("periodic"), "{why}");
}

#[test]
fn a_3d_rounded_box_needs_its_axis() {
    let src = r#"(
    dimension: 3,
    dp: 0.02,
    sound_speed: CoefSound(coef: 20.0),
    time: (end: 0.1, output_interval: 0.05),
    geometry: (
        fluid: [(min: [0.0, 0.0, 0.0], max: [0.4, 0.2, 0.2])],
        tanks: [(min: [0.0, 0.0, 0.0], max: [0.4, 0.2, 0.3])],
        walls: [(min: [0.1, 0.04, 0.1], max: [0.3, 0.16, 0.22], corner_radius: Some(0.04)AXIS)],
    ),
)"#;
    let (f, why) = invalid(&src.replace("AXIS", ""));
    assert_eq!(f, "geometry.walls[0].corner_radius", "{why}");
    assert!(why.contains("corner_axis"), "{why}");
    let (f, _) = invalid(&src.replace("AXIS", ", corner_axis: Some(3)"));
    assert_eq!(f, "geometry.walls[0].corner_axis");
    let s = parse_case(&src.replace("AXIS", ", corner_axis: Some(1)"), "case.ron", "case").unwrap();
    let b = shape([0.1, 0.04, 0.1], [0.3, 0.16, 0.22], 3, Some((0.04, [0, 2])));
    let group_of_box = s.particles().wall_group.iter().filter(|&&g| g == 1).count();
    assert_eq!(group_of_box as f64, b.wall_count(0.02));
}
