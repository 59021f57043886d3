//! Tests of the periodic axes and the Taylor-Green initial field of a case: the domain becomes
//! the period, the vortex's velocity and density, and the errors naming their field.

use crate::case::{parse_case, prepare, read_case, taylor_green, CaseError};

fn case_with(periodic: &str, fluid: &str) -> String {
    format!(
        r#"(
    dimension: 2, dp: 0.1, sound_speed: C0(10.0), gravity: [0.0, 0.0],
    viscosity: Laminar(nu: 0.01),
    time: (end: 0.1, output_interval: 0.1),
    periodic: [{periodic}],
    geometry: (fluid: [{fluid}]),
)"#
    )
}

fn error_of(src: &str) -> (String, String) {
    match parse_case(src, "p.ron", "p") {
        Err(CaseError::Invalid { field, reason, .. }) => (field, reason),
        Err(e) => panic!("not a validation error: {e}"),
        Ok(_) => panic!("accepted:\n{src}"),
    }
}

const SQUARE: &str = "(min: [0.0, 0.0], max: [1.0, 1.0], taylor_green: 1.0)";
const BOTH: &str = "(axis: 0, min: 0.0, max: 1.0), (axis: 1, min: 0.0, max: 1.0)";

#[test]
fn the_period_is_the_domain_and_the_vortex_is_sampled_at_each_particle() {
    let s = parse_case(&case_with(BOTH, SQUARE), "p.ron", "p").unwrap();
    assert_eq!((s.domain_min()[0], s.domain_max()[0]), (0.0, 1.0));
    assert_eq!((s.domain_min()[1], s.domain_max()[1]), (0.0, 1.0));
    let p = &s.particles();
    assert_eq!(p.fluid_pos.len(), 100);
    for i in 0..p.fluid_pos.len() {
        let [x, y, _] = p.fluid_pos[i];
        let [u, v] = taylor_green::velocity(1.0, 1.0, x, y);
        assert_eq!(p.fluid_vel[i], [u, v, 0.0]);
        // rho from the inverse Tait law of p = -(rho0 U^2 / 4)(cos 4 pi x + cos 4 pi y)
        let press = taylor_green::pressure(1000.0, 1.0, 1.0, x, y);
        let b = 1000.0 * 100.0 / 7.0;
        let back = b * ((p.fluid_rho[i] / 1000.0).powi(7) - 1.0);
        assert!((back - press).abs() < 1e-9 * b, "p {back} against {press}");
    }
    // one axis periodic only: the other keeps the default margin
    let s = parse_case(&case_with("(axis: 0, min: 0.0, max: 1.0)", SQUARE), "p.ron", "p").unwrap();
    assert_eq!((s.domain_min()[0], s.domain_max()[0]), (0.0, 1.0));
    assert!(s.domain_min()[1] < 0.0 && s.domain_max()[1] > 1.0);
}

#[test]
fn bad_periods_are_named() {
    let cases = [
        (
            "(axis: 2, min: 0.0, max: 1.0)",
            SQUARE,
            "periodic[0].axis",
            "below the dimension",
        ),
        (
            "(axis: 0, min: 0.0, max: 1.0), (axis: 0, min: 0.0, max: 1.0)",
            SQUARE,
            "periodic[1].axis",
            "already periodic",
        ),
        (
            "(axis: 0, min: 1.0, max: 0.0)",
            SQUARE,
            "periodic[0].max",
            "min < max",
        ),
        (
            "(axis: 0, min: 0.0, max: 1.05)",
            "(min: [0.0, 0.0], max: [1.0, 1.0])",
            "periodic[0].max",
            "whole number of dp",
        ),
        // h = sqrt(2) dp: 3 x 2h = 0.85 m
        (
            "(axis: 0, min: 0.0, max: 0.5)",
            "(min: [0.0, 0.0], max: [0.5, 1.0])",
            "periodic[0].max",
            "three kernel supports",
        ),
        (
            "(axis: 0, min: 0.0, max: 1.0)",
            "(min: [0.0, 0.0], max: [1.2, 1.0])",
            "periodic[0]",
            "outside the period",
        ),
        // a mistyped 1e9 m period: 1e9 / 2h = 3.5e9 cells along it, times 3 along the other
        // period, against the grid's 2^28 (the case-mutation proptest found it reaching the
        // first sort, whose error names no field)
        (
            "(axis: 1, min: 0.0, max: 1.0), (axis: 0, min: 0.0, max: 1e9)",
            SQUARE,
            "periodic[1].max",
            "more than its limit of 268435456",
        ),
    ];
    for (periodic, fluid, field, why) in cases {
        let (f, reason) = error_of(&case_with(periodic, fluid));
        assert_eq!(f, field, "{periodic}: {reason}");
        assert!(reason.contains(why), "{periodic}: {reason}");
    }
}

#[test]
fn bad_vortices_are_named() {
    let cases = [
        (
            "(min: [0.0, 0.0], max: [1.0, 0.8], taylor_green: 1.0)",
            "square in x-y",
        ),
        ("(min: [0.0, 0.0], max: [1.0, 1.0], taylor_green: -1.0)", "> 0"),
        (
            "(min: [0.0, 0.0], max: [1.0, 1.0], taylor_green: 1.0, velocity: [1.0, 0.0])",
            "remove `velocity`",
        ),
        // p reaches -rho0 U^2 / 2 = -5e4 Pa at U = 10 m/s, below -B = -rho0 c0^2 / 7 = -1.43e4 Pa
        // at c0 = 10 m/s (a U above c0 is refused earlier, at `sound_speed`, as Mach above 1)
        (
            "(min: [0.0, 0.0], max: [1.0, 1.0], taylor_green: 10.0)",
            "too fast for c0",
        ),
    ];
    for (fluid, why) in cases {
        let (f, reason) = error_of(&case_with(BOTH, fluid));
        assert_eq!(f, "geometry.fluid[0].taylor_green", "{fluid}: {reason}");
        assert!(reason.contains(why), "{fluid}: {reason}");
    }
}

/// Fourtakas shifts each density by its height, which has no single value on a vertical axis
/// that wraps: with vertical gravity the case is refused, naming the axis; without gravity, or
/// with another scheme, or with the term off, it is accepted; a parsed case changed to Fourtakas
/// before [`prepare`] is refused the same way.
#[test]
fn fourtakas_refuses_a_periodic_vertical_axis_under_gravity() {
    let with = |gravity: &str, ddt: &str| {
        case_with(BOTH, SQUARE)
            .replace("gravity: [0.0, 0.0]", &format!("gravity: {gravity}"))
            .replace("viscosity:", &format!("ddt: {ddt},\n    viscosity:"))
    };
    for scheme in ["Fourtakas", "FourtakasFull"] {
        let (field, reason) = error_of(&with("[0.0, -9.81]", &format!("(scheme: {scheme})")));
        assert_eq!(field, "periodic[1].axis");
        assert!(reason.contains("bottom and a top"), "{reason}");
        assert!(reason.contains(scheme), "{reason}");
    }
    for (gravity, ddt) in [
        ("[0.0, 0.0]", "(scheme: Fourtakas)"),
        ("[0.0, -9.81]", "(scheme: Molteni)"),
        ("[0.0, -9.81]", "(scheme: Fourtakas, delta: 0.0)"),
    ] {
        let src = with(gravity, ddt);
        if let Err(e) = parse_case(&src, "p.ron", "p") {
            panic!("refused with gravity {gravity} and {ddt}: {e}");
        }
    }
    // a parsed case changed to Fourtakas goes through the same check: there is no other way to
    // a setup
    let src = with("[0.0, -9.81]", "(scheme: Molteni)");
    let mut case = read_case(&src, "p.ron", "p").unwrap();
    case.ddt.scheme = crate::case::DdtScheme::Fourtakas;
    match prepare(case, &src, "p.ron") {
        Err(CaseError::Invalid { field, reason, .. }) => {
            assert_eq!(field, "periodic[1].axis");
            assert!(reason.contains("bottom and a top"), "{reason}");
        }
        Err(e) => panic!("not a validation error: {e}"),
        Ok(_) => panic!("built Fourtakas on a periodic vertical axis"),
    }
}
