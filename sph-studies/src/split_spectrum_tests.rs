//! Tests of the incident/reflected split (`split_spectrum.rs`): a JONSWAP sea with a known
//! reflection recovered from three gauges, the unresolved bins, and the refusals.

use super::*;
use sph_boundary::motion::Spectrum;
use std::f64::consts::PI;

#[test]
fn a_sea_and_its_reflection_are_separated() {
    // incident: the JONSWAP sea of the generator (Hm0 0.06 m, Tp 1.2 s) travelling to +x;
    // reflected: each component with amplitude 0.4 a_i and a phase lag of 1 rad, travelling back,
    // so K_r = 0.4 at every frequency; gauges at 1.0, 1.3 and 1.75 m in water 1 m deep
    let (depth, g) = (1.0, 9.81);
    let sea = Spectrum::jonswap(0.06, 1.2, 3.3).unwrap();
    let fp = 1.0 / 1.2;
    let waves = sea.components(512, 0.5 * fp, 3.0 * fp, 3).unwrap();
    let ks: Vec<f64> = waves
        .iter()
        .map(|c| wave_number(TAU * c.frequency, depth, g).unwrap())
        .collect();
    let xs = [1.0, 1.3, 1.75];
    let dt = 0.02;
    let n = (512.0 / (2.5 * fp) / dt) as usize;
    let records: Vec<Vec<f64>> = xs
        .iter()
        .map(|&x| {
            (0..n)
                .map(|i| {
                    let t = i as f64 * dt;
                    waves
                        .iter()
                        .zip(&ks)
                        .map(|(c, k)| {
                            let w = TAU * c.frequency;
                            c.amplitude * (w * t - k * x + c.phase).cos()
                                + 0.4 * c.amplitude * (w * t + k * x + c.phase - 1.0).cos()
                        })
                        .sum()
                })
                .collect()
        })
        .collect();
    let refs: Vec<&[f64]> = records.iter().map(|r| r.as_slice()).collect();
    let s = split_spectra(&refs, &xs, dt, 1024, depth, g).unwrap();
    let (mi, mr, kr) = s.moments(0.8 * fp, 1.5 * fp);
    // the incident energy over the band against the target's (the sea alone, as in the gauge
    // spectrum's test: within 5 %), and the reflection coefficient to 2 %
    let (lo, hi) = (0.8 * fp, 1.5 * fp);
    let target: f64 = (0..20_000)
        .map(|i| sea.density(lo + (i as f64 + 0.5) * (hi - lo) / 20_000.0) * (hi - lo) / 20_000.0)
        .sum();
    // printed with `cargo test --release -p sph-studies --lib split_spectrum -- --nocapture`
    eprintln!(
        "incident band energy {:+.2} % of the target's, K_r = {kr:.4}",
        100.0 * (mi / target - 1.0)
    );
    assert!((mi / target - 1.0).abs() < 0.05, "{mi} against {target}");
    assert!((kr - 0.4).abs() < 0.02 * 0.4, "K_r = {kr} ({mi}, {mr})");
    // every bin of the band is resolved by these spacings (0.3, 0.45 and 0.75 m)
    for j in 0..s.resolved.len() {
        let f = j as f64 * s.df;
        if (lo..=hi).contains(&f) {
            assert!(s.resolved[j], "{f} Hz");
        }
    }
}

#[test]
fn gauges_half_a_wavelength_apart_do_not_resolve_it() {
    // two gauges 1 m apart in deep water: k dx = pi at k = pi, f = sqrt(g pi / (4 pi^2)) = 0.884 Hz
    let x = [0.0, 1.0];
    let r = vec![0.0; 4096];
    let s = split_spectra(&[&r, &r], &x, 0.02, 1024, 100.0, 9.81).unwrap();
    let f_half = (9.81 * PI).sqrt() / TAU;
    let j = (f_half / s.df).round() as usize;
    assert!(!s.resolved[j], "the bin at {} Hz", j as f64 * s.df);
    assert!(s.resolved[j / 2], "half that frequency is resolved");
}

#[test]
fn bad_arrays_are_refused() {
    let r = vec![0.0; 2048];
    assert!(split_spectra(&[&r], &[0.0], 0.02, 1024, 1.0, 9.81).is_err());
    assert!(split_spectra(&[&r, &r], &[0.0], 0.02, 1024, 1.0, 9.81).is_err());
    assert!(split_spectra(&[&r, &r[..100]], &[0.0, 1.0], 0.02, 1024, 1.0, 9.81).is_err());
    assert!(split_spectra(&[&r, &r], &[0.0, 1.0], 0.02, 1024, 0.0, 9.81).is_err());
}
