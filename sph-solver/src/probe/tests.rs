//! Probes on still and uniformly moving water, sampled without stepping.
//!
//! The hydrostatic fluid box has `rho = rho0 (1 + rho0 g (H - z)/B)^(1/7)`, so the equation of
//! state gives every particle exactly `p = rho0 g (H - z)`, `H` the box's top (the top particle row
//! lies at `H - dp/2`).

use crate::case::{parse_case, CaseError, Setup};
use crate::dispatch::{fluid_of, params_of, walls_of};
use crate::probe::{probe_columns, DRY_KERNEL_SUM};
use crate::viscosity::Inviscid;
use crate::{Simulation, Solver};
use glam::{DVec2, DVec3};
use sph_boundary::NoWalls;
use sph_ddt::NoDiffusion;
use sph_kernels::{BuiltinKernel, Vector};

type Still<V> = Solver<V, NoDiffusion, NoWalls, Inviscid>;

const RHO0_G: f64 = 1000.0 * 9.81;
const DP: f64 = 0.05;

/// A free box of fluid, `[0, 1]^2` (2D, 400 particles) or `[0, 0.6]^3` (3D, 1728 particles),
/// hydrostatic, with `extra` fields appended to the case.
fn case_text(dim: usize, extra: &str) -> String {
    let (lo, hi) = if dim == 2 {
        ("[0.0, 0.0]", "[1.0, 1.0]")
    } else {
        ("[0.0, 0.0, 0.0]", "[0.6, 0.6, 0.6]")
    };
    format!(
        "(\n    dimension: {dim}, dp: {DP},\n    sound_speed: CoefSound(coef: 20.0),\n    \
         time: (end: 0.01, output_interval: 0.01),\n    \
         geometry: (fluid: [(min: {lo}, max: {hi}, hydrostatic: true)]),\n{extra})"
    )
}

fn setup(dim: usize, extra: &str) -> Setup {
    parse_case(&case_text(dim, extra), "probes.ron", "probes").unwrap()
}

fn solver<V: Vector<Real = f64>>(s: &Setup) -> Still<V> {
    Solver::new(
        params_of(s),
        BuiltinKernel::WendlandC2,
        NoDiffusion,
        NoWalls,
        Inviscid,
        V::ZERO,
        fluid_of(s),
        walls_of(s),
    )
    .unwrap()
}

#[test]
fn pressure_at_half_depth_is_hydrostatic() {
    // the probes' target: within 2 % of rho0 g (H - z). Measured: 2D 4904.966 Pa against
    // 4905.000 (-7e-6 relative), 3D 2942.919 Pa against 2943.000 (-3e-5): a linear field on a
    // symmetric neighbourhood, up to the volumes m / rho_b, which shrink with depth and tilt the
    // weights. The 2 % tolerance is the project's target, meant for probes in running flows.
    let s2 = setup(2, "");
    let p2 = solver::<DVec2>(&s2).pressure_at(DVec2::new(0.5, 0.5)).unwrap();
    let want2 = RHO0_G * 0.5;
    assert!((p2 - want2).abs() < 0.02 * want2, "2D: {p2} Pa, want {want2}");

    let s3 = setup(3, "");
    let p3 = solver::<DVec3>(&s3)
        .pressure_at(DVec3::new(0.3, 0.3, 0.3))
        .unwrap();
    let want3 = RHO0_G * 0.3;
    assert!((p3 - want3).abs() < 0.02 * want3, "3D: {p3} Pa, want {want3}");
    eprintln!("p 2D {p2:.4} (want {want2:.4}), 3D {p3:.4} (want {want3:.4})");
}

#[test]
fn gauge_recovers_the_still_water_level() {
    // the probes' target: the top of the fluid box H within 0.5 dp. Measured: 2D H + 0.189 dp
    // (the 0.4 threshold of 2D crosses above the surface, where the kernel sum is 0.5), 3D
    // H - 0.002 dp.
    let s2 = setup(2, "");
    let z2 = solver::<DVec2>(&s2).surface_elevation(&[0.5], -0.5, 2.0).unwrap();
    let s3 = setup(3, "");
    let z3 = solver::<DVec3>(&s3)
        .surface_elevation(&[0.3, 0.3], -0.5, 1.2)
        .unwrap();
    eprintln!(
        "gauge 2D {:+.3} dp, 3D {:+.3} dp",
        (z2 - 1.0) / DP,
        (z3 - 0.6) / DP
    );
    assert!((z2 - 1.0).abs() < 0.5 * DP, "2D: {z2} m, want 1.0");
    assert!((z3 - 0.6).abs() < 0.5 * DP, "3D: {z3} m, want 0.6");
}

#[test]
fn gauge_is_dry_beside_the_fluid_and_wet_to_the_top_inside_it() {
    let s = setup(2, "");
    let sim = solver::<DVec2>(&s);
    // 1 m beside the box: no fluid within 2h of the line
    assert_eq!(sim.surface_elevation(&[2.0], -0.5, 2.0), None);
    // a range that ends under water reports its top, as GaugeSwl does
    assert_eq!(sim.surface_elevation(&[0.5], 0.2, 0.6), Some(0.6));
    // an empty range, or an endless one, is dry
    assert_eq!(sim.surface_elevation(&[0.5], 0.6, 0.6), None);
    assert_eq!(sim.surface_elevation(&[0.5], 0.0, f64::INFINITY), None);
}

#[test]
fn probe_above_the_water_is_dry_and_below_it_wet() {
    let s = setup(2, "");
    let sim = solver::<DVec2>(&s);
    let h = 1.0;
    // 1.5 dp above the surface the kernel sum is 0.012 (< 0.1): dry
    let high = DVec2::new(0.5, h + 1.5 * DP);
    assert!(sim.kernel_sum_at(high) < DRY_KERNEL_SUM);
    assert_eq!(sim.pressure_at(high), None);
    assert_eq!(sim.velocity_at(high), None);
    // half a spacing above it the kernel sum is 0.24: wet, and the Shepard pressure is the
    // top rows' (between 0 and rho0 g 2 dp)
    let low = DVec2::new(0.5, h + 0.5 * DP);
    let p = sim.pressure_at(low).unwrap();
    assert!(p > 0.0 && p < RHO0_G * 2.0 * DP, "{p}");
    // deep inside, the kernel sum is 1 to within the lattice error of the kernel (1 %)
    let g = sim.kernel_sum_at(DVec2::new(0.5, 0.5));
    assert!((g - 1.0).abs() < 0.01, "{g}");
}

#[test]
fn velocity_probe_reads_a_uniform_flow() {
    // Shepard normalisation reproduces a constant field up to rounding, wherever the probe is
    // wet: inside, at the surface and at a corner (kernel sum ~0.25); 1e-9 relative leaves room
    // for the rounding of a few dozen terms only.
    let text = case_text(2, "").replace("hydrostatic: true", "velocity: [0.3, -0.2]");
    let s = parse_case(&text, "v.ron", "v").unwrap();
    let sim = solver::<DVec2>(&s);
    let want = DVec2::new(0.3, -0.2);
    for x in [DVec2::new(0.5, 0.5), DVec2::new(0.37, 1.0), DVec2::new(0.0, 0.0)] {
        let v = sim.velocity_at(x).unwrap();
        assert!((v - want).length() < 1e-9 * want.length(), "at {x}: {v}");
    }
}

#[test]
fn sample_probes_fills_the_columns_in_order() {
    let probes = "    probes: (\n        interval: 0.001,\n        \
                  pressure: [(name: \"p_mid\", at: [0.5, 0.5]), (name: \"p_air\", at: [0.5, 1.3])],\n        \
                  velocity: [(name: \"u\", at: [0.5, 0.25])],\n        \
                  elevation: [(name: \"eta\", at: [0.5]),\n            \
                  (name: \"eta_off\", at: [3.0], from: 0.0, to: 1.5)],\n    ),\n";
    let s = setup(2, probes);
    let settings = s.case().probes.clone().unwrap();
    assert_eq!(
        probe_columns(&settings, 2),
        ["p_mid", "p_air", "u.x", "u.y", "eta", "eta_off"]
    );
    // through the `Simulation` trait, as the CLI samples them (`build_simulation` itself is
    // exercised by the integration tests: calling it here would compile every solver again
    // into this test binary)
    let sim = solver::<DVec2>(&s);
    let mut out = Vec::new();
    Simulation::sample_probes(&sim, &settings, &mut out);
    assert_eq!(out.len(), 6);
    let p = out[0].unwrap();
    assert!((p - RHO0_G * 0.5).abs() < 0.02 * RHO0_G * 0.5, "{p}");
    assert_eq!(out[1], None, "0.3 m above the water");
    assert_eq!((out[2], out[3]), (Some(0.0), Some(0.0)), "still water");
    // the default range is the domain's vertical extent
    let eta = out[4].unwrap();
    assert!((eta - 1.0).abs() < 0.5 * DP, "{eta}");
    assert_eq!(out[5], None, "no fluid at x = 3");
    // a second call reuses the buffer
    let cap = out.capacity();
    Simulation::sample_probes(&sim, &settings, &mut out);
    assert_eq!((out.len(), out.capacity()), (6, cap));
}

#[test]
fn sample_probes_in_3d_names_three_components() {
    let probes = "    probes: (interval: 0.01, velocity: [(name: \"v\", at: [0.3, 0.3, 0.3])]),\n";
    let s = setup(3, probes);
    let settings = s.case().probes.clone().unwrap();
    assert_eq!(probe_columns(&settings, 3), ["v.x", "v.y", "v.z"]);
    let mut out = Vec::new();
    Simulation::sample_probes(&solver::<DVec3>(&s), &settings, &mut out);
    assert_eq!(out, [Some(0.0); 3]);
}

/// The field path and line of a validation error.
fn invalid(dim: usize, extra: &str) -> (String, Option<usize>, String) {
    match parse_case(&case_text(dim, extra), "bad.ron", "bad") {
        Err(CaseError::Invalid {
            field,
            location,
            reason,
            ..
        }) => (field, location.map(|l| l.0), reason),
        other => panic!("expected a validation error, got {other:?}"),
    }
}

#[test]
fn probe_errors_name_the_field_and_its_line() {
    // the probes start on line 6 of the case text; each case puts the culprit on line 7
    let cases: [(usize, &str, &str, &str); 10] = [
        (
            2,
            "    probes: (\n        interval: -1.0),\n",
            "probes.interval",
            "> 0",
        ),
        (
            2,
            "    probes: (interval: 0.1,\n        pressure: [(name: \"p\", at: [0.5, 0.5, 0.5])]),\n",
            "probes.pressure[0].at",
            "needs 2 components",
        ),
        (
            2,
            "    probes: (interval: 0.1,\n        velocity: [(name: \"\", at: [0.5, 0.5])]),\n",
            "probes.velocity[0].name",
            "non-empty",
        ),
        (
            2,
            "    probes: (interval: 0.1, pressure: [(name: \"a\", at: [0.5, 0.5])],\n        \
             elevation: [(name: \"a\", at: [0.5])]),\n",
            "probes.elevation[0].name",
            "already taken by `probes.pressure[0].name`",
        ),
        (
            2,
            "    probes: (interval: 0.1, pressure: [(name: \"u.x\", at: [0.5, 0.5])],\n        \
             velocity: [(name: \"u\", at: [0.5, 0.5])]),\n",
            "probes.velocity[0].name",
            "`u.x` is already taken",
        ),
        (
            2,
            "    probes: (interval: 0.1,\n        pressure: [(name: \"time\", at: [0.5, 0.5])]),\n",
            "probes.pressure[0].name",
            "first column",
        ),
        (
            2,
            "    probes: (interval: 0.1,\n        pressure: [(name: \"p 1\", at: [0.5, 0.5])]),\n",
            "probes.pressure[0].name",
            "white space",
        ),
        (
            3,
            "    probes: (interval: 0.1,\n        elevation: [(name: \"g\", at: [0.3])]),\n",
            "probes.elevation[0].at",
            "needs the 2 horizontal coordinates",
        ),
        (
            2,
            "    probes: (interval: 0.1, elevation: [(name: \"g\", at: [0.5], from: 1.0,\n        \
             to: 0.5)]),\n",
            "probes.elevation[0].to",
            "must lie above",
        ),
        // the case has no walls: the message says so
        (
            2,
            "    probes: (interval: 0.1,\n        force: [(name: \"F\", group: \"tank\")]),\n",
            "probes.force[0].group",
            "no wall group is named \"tank\"; the case has no walls",
        ),
    ];
    for (dim, extra, want_field, want_reason) in cases {
        let (field, line, reason) = invalid(dim, extra);
        assert_eq!(field, want_field, "{reason}");
        assert!(reason.contains(want_reason), "{field}: {reason}");
        assert_eq!(line, Some(7), "{field}: {reason}");
    }
    // a `from` above the default top (the domain's) names `from`: the `to` it contradicts is a default
    let (field, _, reason) = invalid(
        2,
        "    probes: (interval: 0.1, elevation: [(name: \"g\", at: [0.5], from: 50.0)]),\n",
    );
    assert_eq!(field, "probes.elevation[0].from", "{reason}");
}

/// A probe attached to a moving wall group is carried by the group's pose: a translated tank
/// moves it by the displacement, a rolled one rotates it about the pivot; a fixed probe stays.
#[test]
fn attached_probes_follow_their_wall_group() {
    use sph_boundary::{Dbc, Walls};
    type Moving = Solver<DVec2, NoDiffusion, Walls<f64>, Inviscid>;
    let text = |motion: &str| {
        format!(
            "(\n    dimension: 2, dp: {DP},\n    sound_speed: CoefSound(coef: 20.0),\n    \
             time: (end: 0.01, output_interval: 0.01),\n    \
             geometry: (fluid: [(min: [0.0, 0.0], max: [1.0, 0.5], hydrostatic: true)],\n        \
             tanks: [(name: \"tank\", min: [0.0, 0.0], max: [1.0, 1.0], motion: {motion})]),\n    \
             probes: (interval: 0.1, pressure: [(name: \"on\", at: [0.2, 0.1], group: \"tank\"),\n        \
             (name: \"off\", at: [0.2, 0.1])]),\n)"
        )
    };
    let place = |motion: &str, t: f64| -> (DVec2, DVec2) {
        let s = parse_case(&text(motion), "m.ron", "m").unwrap();
        let mut solver: Moving = Solver::new(
            params_of(&s),
            BuiltinKernel::WendlandC2,
            NoDiffusion,
            Walls::Dbc(Dbc { rho0: 1000.0 }),
            Inviscid,
            DVec2::ZERO,
            fluid_of(&s),
            walls_of(&s),
        )
        .unwrap();
        solver
            .core_mut()
            .set_wall_motion(s.wall_groups().iter().map(|g| g.motion.clone()).collect())
            .unwrap();
        solver.core.move_walls(t).unwrap();
        let p = &s.case().probes.as_ref().unwrap().pressure;
        assert_eq!((p[0].group_index, p[1].group_index), (Some(0), None));
        (solver.core.probe_point(&p[0]), solver.core.probe_point(&p[1]))
    };
    // d = A (sin(2 pi t / T) - 0) = A at a quarter period
    let (on, off) = place("Sinusoidal(amplitude: [0.1, 0.05], period: 1.0)", 0.25);
    assert!((on - DVec2::new(0.3, 0.15)).length() < 1e-12, "{on}");
    assert_eq!(off, DVec2::new(0.2, 0.1));
    // 30 degrees counterclockwise about (0.5, 0): (-0.3, 0.1) -> (-0.3 cos - 0.1 sin, -0.3 sin + 0.1 cos)
    let (on, _) = place("Roll(pivot: [0.5, 0.0], amplitude_deg: 30.0, period: 1.0)", 0.25);
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let want = DVec2::new(0.5 - 0.3 * c - 0.1 * s, -0.3 * s + 0.1 * c);
    assert!((on - want).length() < 1e-12, "{on} against {want}");
}
