//! The wave flume's generated waves and its damping zone (run and measured by
//! `sph_studies::validate::wave_flume`, as in docs/validation.md): `cases/wave_flume2d.ron`
//! (depth d = 0.66 m, target height H = 0.15 m, period T = 2 s, piston with Biesel's stroke,
//! damping over 7.5-12 m) run for 20 s (10 periods), with the case's gauges plus two more at
//! x = 5 and 7 m, once with the damping zone and once without. Long (about 25 min per run on 2
//! cores; the damped run is made once for the two tests that read it): ignored, run with
//! `cargo test --release -p sph-tests --test suite -- wave_flume:: --ignored --nocapture --test-threads 1`.
//!
//! Method (`sph_studies::validate::wave_flume`): the first harmonic of each gauge over the window
//! 12-20 s, split into incident and reflected waves by the two-gauge method of Goda & Suzuki
//! (1976) for the pairs 4-5, 5-6 and 6-7 m.
//!
//! Expected:
//! - with the damping zone, `K_r < 0.1` (a passive absorber is considered working at a few
//!   percent; 10 % is the limit above which a 150-period run would build a standing wave);
//! - without it (the far wall reflects), `K_r > 0.5`: this shows the method sees a reflection
//!   (a vertical wall reflects fully, less the dissipation over the 10 m back and forth);
//! - the incident height within 10 % of the target `H = 0.15 m` (the usual tolerance of a
//!   wave flume's calibration), the period from the gauges' zero crossings within 1 % of 2 s.
//!
//! `SPH_FLUME_CSV_DIR=DIR` writes each run's gauge series to `DIR/{damped,undamped}.csv` for
//! `sph plot`.

use sph_studies::validate::scene::Variant;
use sph_studies::validate::wave_flume::{analyse, crossing_period, linear_k, run, setup, FlumeRun, Pair};
use sph_studies::validate::wave_flume::{GAUGES, H, T, WINDOW};
use std::path::Path;
use std::sync::OnceLock;

fn flume(damped: bool) -> FlumeRun {
    let cases = Path::new(env!("CARGO_MANIFEST_DIR")).join("../cases");
    let r = run(&setup(&cases, damped, Variant::AS_WRITTEN).unwrap()).unwrap_or_else(|e| panic!("{e}"));
    if let Ok(dir) = std::env::var("SPH_FLUME_CSV_DIR") {
        let name = if damped { "damped" } else { "undamped" };
        r.write_csv(&Path::new(&dir).join(format!("{name}.csv"))).unwrap();
    }
    r
}

/// Prints every figure and returns the pairs' incident heights and reflection coefficients.
fn report(label: &str, r: &FlumeRun) -> Vec<Pair> {
    assert!((linear_k() - 1.38896).abs() < 1e-5, "k = {}", linear_k());
    let (gauges, pairs) = analyse(r);
    for g in &gauges {
        println!(
            "{label}: gauge x = {} m: first harmonic 2|Z| = {:.4} m, range {:.4} m, period {:.4} s",
            g.x,
            2.0 * g.first.abs(),
            g.range,
            g.period
        );
    }
    for p in &pairs {
        println!(
            "{label}: gauges {}-{} m: incident H = {:.4} m ({:+.1} % from {H}), K_r = {:.3}",
            p.x.0,
            p.x.1,
            p.incident_height,
            100.0 * (p.incident_height - H) / H,
            p.reflection
        );
    }
    pairs
}

/// The damped run, made once and shared by the two tests that read it (run them in one process,
/// `--test-threads 1`, as the module's command does).
fn damped() -> &'static FlumeRun {
    static RUN: OnceLock<FlumeRun> = OnceLock::new();
    RUN.get_or_init(|| flume(true))
}

/// Measured: K_r = 0.028, 0.040 and 0.012 (pairs 4-5, 5-6, 6-7 m); periods 1.998-2.010 s.
#[test]
#[ignore = "long: 20 s of the wave flume at dp = 0.02 m, about 25 min on 2 cores"]
fn damped_flume_absorbs_its_waves() {
    let r = damped();
    for (g, x) in GAUGES.iter().enumerate().take(5) {
        let p = crossing_period(&r.times, &r.series[g], WINDOW.0);
        assert!((p - T).abs() < 0.01 * T, "period {p} s at x = {x} m");
    }
    for p in report("damped", r) {
        assert!(p.reflection < 0.1, "reflection coefficient {}", p.reflection);
    }
}

/// Fails: the incident height is 0.1337, 0.1316 and 0.1278 m (pairs 4-5, 5-6, 6-7 m), 10.9 to
/// 14.8 % below the target, and falls by about 2 % per metre along the flume (the first
/// harmonic is 0.140 m at 2 m): the waves lose height to the scheme's dissipation at
/// H/dp = 7.5. Kept failing, not loosened; the target stays open on it.
#[test]
#[ignore = "fails: incident height 0.128-0.134 m, 11-15 % below H = 0.15 m (10 % asked)"]
fn damped_flume_generates_the_target_height() {
    for p in report("damped", damped()) {
        assert!(
            (p.incident_height - H).abs() < 0.1 * H,
            "incident height {} m",
            p.incident_height
        );
    }
}

/// A far wall instead of the damping zone reflects, and the method shows it.
#[test]
#[ignore = "long: 20 s of the wave flume at dp = 0.02 m, about 25 min on 2 cores"]
fn undamped_flume_reflects() {
    for p in report("undamped", &flume(false)) {
        assert!(
            p.reflection > 0.5,
            "reflection coefficient {} without the damping zone",
            p.reflection
        );
    }
}
