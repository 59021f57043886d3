//! Tests of the gauge spectrum (`gauge_spectrum.rs`): Parseval, a sine's peak and height, a
//! synthetic JONSWAP record's sea state and shape against its target, and the refusals.

use super::*;
use sph_boundary::motion::Spectrum;

fn record(n: usize, dt: f64, eta: impl Fn(f64) -> f64) -> Vec<f64> {
    (0..n).map(|i| eta(i as f64 * dt)).collect()
}

#[test]
fn the_spectrum_integrates_to_the_variance() {
    // a sine of amplitude 0.02 m plus a smaller one off any bin: variance 0.02^2/2 + 0.005^2/2;
    // Welch's estimate with the window's power divided out recovers it within 1 %
    let dt = 0.01;
    let x = record(40_000, dt, |t| {
        0.02 * (TAU * 0.8 * t).sin() + 0.005 * (TAU * 1.37 * t + 1.0).cos() + 0.3
    });
    let s = welch(&x, dt, 2048).unwrap();
    let var = 0.02f64.powi(2) / 2.0 + 0.005f64.powi(2) / 2.0;
    let m0 = s.moment(0, 0.0, f64::INFINITY);
    assert!((m0 / var - 1.0).abs() < 0.01, "{m0} against {var}");
    assert_eq!(s.segments, (40_000 - 2048) / 1024 + 1);
    assert!((s.df - 1.0 / 20.48).abs() < 1e-15);
}

#[test]
fn a_sine_has_its_height_and_period() {
    // H_m0 = 4 sqrt(A^2 / 2) = 2 sqrt(2) A for a sine; its period from the refined peak
    let (a, period, dt) = (0.015, 1.158, 0.01);
    let x = record(30_000, dt, |t| a * (TAU * t / period).cos());
    let s = welch(&x, dt, 4096).unwrap();
    let sea = s.sea_state(0.3, 3.0).unwrap();
    assert!((sea.hm0 / (2.0 * 2f64.sqrt() * a) - 1.0).abs() < 0.01, "{sea:?}");
    assert!((sea.tp / period - 1.0).abs() < 0.01, "{sea:?}");
    assert!((sea.tm01 / period - 1.0).abs() < 0.01, "{sea:?}");
}

#[test]
fn a_jonswap_record_gives_back_its_sea_state_and_shape() {
    // the sea of sph-boundary's spectrum (Hm0 0.1 m, Tp 1.2 s, gamma 3.3, 512 components on
    // [0.5, 3] fp) over one repeat period, 205 Tp, sampled at 0.02 s as the probes are
    let sea = Spectrum::jonswap(0.1, 1.2, 3.3).unwrap();
    let fp = 1.0 / 1.2;
    let waves = sea.components(512, 0.5 * fp, 3.0 * fp, 7).unwrap();
    let dt = 0.02;
    let length = 512.0 / (2.5 * fp);
    let n = (length / dt) as usize;
    let x = record(n, dt, |t| {
        waves
            .iter()
            .map(|c| c.amplitude * (TAU * c.frequency * t + c.phase).cos())
            .sum()
    });
    let s = welch(&x, dt, 1024).unwrap();
    let got = s.sea_state(0.5 * fp, 3.0 * fp).unwrap();
    // the band's m0 from the components, sum a^2 / 2, and its m1
    let m0: f64 = waves.iter().map(|c| 0.5 * c.amplitude * c.amplitude).sum();
    let m1: f64 = waves
        .iter()
        .map(|c| 0.5 * c.amplitude * c.amplitude * c.frequency)
        .sum();
    assert!((got.hm0 / (4.0 * m0.sqrt()) - 1.0).abs() < 0.02, "{got:?}");
    assert!((got.tp / 1.2 - 1.0).abs() < 0.03, "{got:?}");
    assert!((got.tm01 / (m0 / m1) - 1.0).abs() < 0.02, "{got:?}");
    // the shape over 0.8-1.5 fp: its energy is the target's (the integral of S over the band),
    // within 5 % (+1.6, +0.1 and -4.8 % for seeds 1, 7 and 42, printed by the next test); its bins
    // scatter about the target as Welch's estimate does with random phases, a mean deviation of
    // 6-11 % and at most 12-19 % over the three seeds (a bin's standard error is about
    // 1 / sqrt(23) = 21 %), so a bin-by-bin 10 % needs a longer record or smoothing
    let (lo, hi) = (0.8 * fp, 1.5 * fp);
    let target: f64 = (0..20_000)
        .map(|i| sea.density(lo + (i as f64 + 0.5) * (hi - lo) / 20_000.0) * (hi - lo) / 20_000.0)
        .sum();
    assert!((s.moment(0, lo, hi) / target - 1.0).abs() < 0.05);
    let devs: Vec<f64> = (0..s.density.len())
        .filter(|&j| (lo..=hi).contains(&s.frequency(j)))
        .map(|j| (s.density[j] / sea.density(s.frequency(j)) - 1.0).abs())
        .collect();
    let mean = devs.iter().sum::<f64>() / devs.len() as f64;
    let worst = devs.iter().copied().fold(0.0, f64::max);
    assert!(
        devs.len() == 12 && mean < 0.12 && worst < 0.2,
        "mean {mean}, worst {worst}"
    );
}

#[test]
fn bad_records_are_refused() {
    assert!(welch(&[0.0; 100], 0.0, 32).is_err());
    assert!(welch(&[0.0; 100], 0.01, 8).is_err());
    assert!(welch(&[0.0; 10], 0.01, 32).is_err());
    let mut x = vec![0.0; 100];
    x[7] = f64::NAN;
    assert!(welch(&x, 0.01, 32).unwrap_err().contains("sample 7"));
    // still water: no energy, no sea state
    let s = welch(&[0.0; 100], 0.01, 32).unwrap();
    assert!(s.sea_state(0.1, 10.0).is_none());
}

#[test]
fn the_estimate_scatters_with_the_seed_as_welch_says() {
    // the record of the test above for three seeds, each seed's figures printed (`cargo test
    // --release -p sph-studies --lib gauge_spectrum -- --nocapture`; docs/cases.md quotes them).
    // Over 23 Hann segments the estimate's H_m0 scatters about the record's own by a few per cent
    // (+1.0, +0.3 and -2.2 % for these seeds), its band energy over 0.8-1.5 fp by up to 5 %, and
    // each of the 12 bins there by about 1 / sqrt(23) = 21 % (a standard error): the bounds
    // below are those figures', a bin-by-bin 10 % needing a longer record or smoothing
    let sea = Spectrum::jonswap(0.1, 1.2, 3.3).unwrap();
    let fp = 1.0 / 1.2;
    let (lo, hi) = (0.8 * fp, 1.5 * fp);
    let target: f64 = (0..20_000)
        .map(|i| sea.density(lo + (i as f64 + 0.5) * (hi - lo) / 20_000.0) * (hi - lo) / 20_000.0)
        .sum();
    let dt = 0.02;
    let n = (512.0 / (2.5 * fp) / dt) as usize;
    for seed in [1, 7, 42] {
        let waves = sea.components(512, 0.5 * fp, 3.0 * fp, seed).unwrap();
        let x = record(n, dt, |t| {
            waves
                .iter()
                .map(|c| c.amplitude * (TAU * c.frequency * t + c.phase).cos())
                .sum()
        });
        let s = welch(&x, dt, 1024).unwrap();
        let got = s.sea_state(0.5 * fp, 3.0 * fp).unwrap();
        let m0: f64 = waves.iter().map(|c| 0.5 * c.amplitude * c.amplitude).sum();
        let hm0 = got.hm0 / (4.0 * m0.sqrt()) - 1.0;
        let band = s.moment(0, lo, hi) / target - 1.0;
        let devs: Vec<f64> = (0..s.density.len())
            .filter(|&j| (lo..=hi).contains(&s.frequency(j)))
            .map(|j| (s.density[j] / sea.density(s.frequency(j)) - 1.0).abs())
            .collect();
        let mean = devs.iter().sum::<f64>() / devs.len() as f64;
        let worst = devs.iter().copied().fold(0.0, f64::max);
        eprintln!(
            "seed {seed}: Hm0 {:+.1} %, Tp {:+.1} %, band energy {:+.1} %, bins mean {:.1} %, worst {:.1} %",
            100.0 * hm0,
            100.0 * (got.tp / 1.2 - 1.0),
            100.0 * band,
            100.0 * mean,
            100.0 * worst
        );
        assert!(
            hm0.abs() < 0.03 && (got.tp / 1.2 - 1.0).abs() < 0.03,
            "seed {seed}: {got:?}"
        );
        assert!(band.abs() < 0.05, "seed {seed}: band {band}");
        assert!(
            devs.len() == 12 && mean < 0.12 && worst < 0.2,
            "seed {seed}: {mean} {worst}"
        );
    }
}
