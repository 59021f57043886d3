//! Still water with DBC (the solver end to end). Expected: `p = rho0 g (H - z)`
//! (docs/theory.md section 12.1), so at mid-depth `p = rho0 g H / 2`, and the fluid at rest.
//! The tank and the measurement are `sph_studies::validate::hydrostatic`'s (the same rows as
//! docs/validation.md).

use sph_studies::validate::hydrostatic::{measure, settle, tank_case};
use sph_tests::setup;

#[test]
fn dbc_tank_holds_hydrostatic_pressure_and_rest() {
    let s = setup(&tank_case("Dbc"));
    let (snap, vmax, _) = settle(&s).unwrap();
    let m = measure(&s, &snap, vmax);
    eprintln!(
        "DBC: p(mid-depth) off by {:.2} %, max speed {:.3} % of sqrt(gH), gap {:.3} dp",
        m.mid_depth_error * 100.0,
        m.max_speed * 100.0,
        m.gap
    );
    assert!(
        m.mid_depth_error < 0.05,
        "mid-depth pressure off by {:.2} %",
        m.mid_depth_error * 100.0
    );
    sph_tests::guard("hydrostatic_dbc.p_mid_error", m.mid_depth_error);
    sph_tests::guard("hydrostatic_dbc.max_speed_over_sqrt_gH", m.max_speed);
    assert!(
        m.max_speed < 0.01,
        "max speed {} sqrt(gH) is not below 1 %",
        m.max_speed
    );
}

/// The same tank in single precision (docs/theory.md, "Precision"): held to the bounds of the
/// double-precision test above, and guarded as it is. (The two settle to mid-depth errors
/// 0.11 percentage points apart, 1.08 % and 1.19 %: the settling's sloshing differs from the
/// first rounding on, which moves the state it ends in by more than the rounding itself.)
#[test]
fn single_precision_tank_holds_hydrostatic_pressure_and_rest() {
    let single = tank_case("Dbc").replace("boundary: Dbc,", "boundary: Dbc, precision: Single,");
    let s = setup(&single);
    assert_eq!(s.case().precision, sph_solver::case::Precision::Single);
    let (snap, vmax, _) = settle(&s).unwrap();
    let m = measure(&s, &snap, vmax);
    eprintln!(
        "DBC single: p(mid-depth) off by {:.3} %, max speed {:.4} % of sqrt(gH)",
        m.mid_depth_error * 100.0,
        m.max_speed * 100.0
    );
    assert!(
        m.mid_depth_error < 0.05,
        "mid-depth pressure off by {:.2} %",
        m.mid_depth_error * 100.0
    );
    assert!(
        m.max_speed < 0.01,
        "max speed {} sqrt(gH) is not below 1 %",
        m.max_speed
    );
    sph_tests::guard("hydrostatic_dbc_single.p_mid_error", m.mid_depth_error);
    sph_tests::guard("hydrostatic_dbc_single.max_speed_over_sqrt_gH", m.max_speed);
}
