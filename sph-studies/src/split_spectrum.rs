//! Incident and reflected wave spectra from an array of gauges (Mansard & Funke 1980), bin by
//! bin of Welch's segments ([`crate::gauge_spectrum`]; docs/theory.md sections 12.8 and 12.9): what
//! `sph waves --split` prints.
//!
//! At each frequency `f_j` of a segment, gauge `g` at `x_g` sees the windowed transform
//! `X_g = A e^(-i k x_g) + B e^(i k x_g)`, `A` the wave travelling towards `+x` and `B` the one
//! coming back, `k` from the dispersion relation at `f_j` in the depth given. Least squares over
//! the gauges gives
//!
//! ```text
//! [ N        S2 ] [A]   [sum e^( i k x_g) X_g]
//! [ conj(S2)  N ] [B] = [sum e^(-i k x_g) X_g],      S2 = sum e^(2 i k x_g),
//! ```
//!
//! which is singular where every pair of gauges lies a whole number of half wavelengths apart
//! (`|S2| = N`). A bin is kept where `N^2 - |S2|^2 >= 0.1 N^2` (for two gauges `dx` apart,
//! `sin^2(k dx) >= 0.1`: the spacing between 0.05 and 0.45 of a wavelength, Goda & Suzuki's
//! range), and its densities are `S_I = 2 |A|^2 dt / sum w^2` and `S_R` from `B`, averaged over
//! the segments like a single gauge's.

use crate::gauge_spectrum::{dft_bin, hann, MAX_SEGMENT, MIN_SEGMENT};
use sph_boundary::motion::wave_number;
use std::f64::consts::TAU;

/// The incident and reflected spectra on `f_j = j df`, `j = 0 ..= n/2`.
#[derive(Clone, Debug, PartialEq)]
pub struct SplitSpectrum {
    /// Frequency resolution (Hz).
    pub df: f64,
    /// Incident density `S_I` (m^2 / Hz); 0 where the bin is not resolved.
    pub incident: Vec<f64>,
    /// Reflected density `S_R` (m^2 / Hz); 0 where the bin is not resolved.
    pub reflected: Vec<f64>,
    /// Whether the gauges resolve the bin (see the module documentation).
    pub resolved: Vec<bool>,
    /// The segments averaged.
    pub segments: usize,
}

/// The split of the records `records[g]` (the same times, spaced `dt`) of gauges at `x[g]` in
/// water `depth` deep under gravity `g`, in Welch segments of `segment` samples.
pub fn split_spectra(
    records: &[&[f64]],
    x: &[f64],
    dt: f64,
    segment: usize,
    depth: f64,
    gravity: f64,
) -> Result<SplitSpectrum, String> {
    if records.len() < 2 || records.len() != x.len() {
        return Err(format!(
            "the split needs two gauges or more, each with its position ({} records, {} positions)",
            records.len(),
            x.len()
        ));
    }
    if !(MIN_SEGMENT..=MAX_SEGMENT).contains(&segment) {
        return Err(format!(
            "a segment of {segment} samples: it needs {MIN_SEGMENT} to {MAX_SEGMENT}"
        ));
    }
    let len = records[0].len();
    if records.iter().any(|r| r.len() != len) || len < segment {
        return Err(format!(
            "the records must have the same length, at least one segment of {segment}"
        ));
    }
    if !(dt > 0.0 && depth > 0.0 && gravity > 0.0) {
        return Err("the sampling interval, the depth and gravity must be positive".into());
    }
    let n = segment;
    let (window, power) = hann(n);
    let half = n / 2;
    let df = 1.0 / (n as f64 * dt);
    let gauges = records.len() as f64;
    // per bin: the wave number and the system's rows, which do not change between segments
    let mut k = vec![0.0; half + 1];
    let mut resolved = vec![false; half + 1];
    for j in 1..=half {
        k[j] = wave_number(TAU * j as f64 * df, depth, gravity).map_err(|e| e.to_string())?;
        let (re, im) = x.iter().fold((0.0, 0.0), |(a, b), xg| {
            let p = 2.0 * k[j] * xg;
            (a + p.cos(), b + p.sin())
        });
        resolved[j] = gauges * gauges - (re * re + im * im) >= 0.1 * gauges * gauges;
    }
    let (mut incident, mut reflected) = (vec![0.0; half + 1], vec![0.0; half + 1]);
    let mut segments = 0;
    let mut start = 0;
    let mut spectra: Vec<Vec<(f64, f64)>> = vec![vec![(0.0, 0.0); half + 1]; records.len()];
    let mut buf = vec![0.0; n];
    while start + n <= len {
        for (g, r) in records.iter().enumerate() {
            let seg = &r[start..start + n];
            let mean = seg.iter().sum::<f64>() / n as f64;
            for i in 0..n {
                buf[i] = (seg[i] - mean) * window[i];
            }
            for (j, slot) in spectra[g].iter_mut().enumerate().skip(1) {
                *slot = dft_bin(&buf, j);
            }
        }
        for j in (1..=half).filter(|&j| resolved[j]) {
            let (a, b) = solve(&spectra, x, j, k[j]);
            let two = if n % 2 == 0 && j == half { 1.0 } else { 2.0 };
            incident[j] += two * (a.0 * a.0 + a.1 * a.1) * dt / power;
            reflected[j] += two * (b.0 * b.0 + b.1 * b.1) * dt / power;
        }
        segments += 1;
        start += n / 2;
    }
    for s in incident.iter_mut().chain(reflected.iter_mut()) {
        *s /= segments as f64;
    }
    Ok(SplitSpectrum {
        df,
        incident,
        reflected,
        resolved,
        segments,
    })
}

/// `A` and `B` of bin `j` from the gauges' transforms (see the module documentation).
fn solve(spectra: &[Vec<(f64, f64)>], x: &[f64], j: usize, k: f64) -> ((f64, f64), (f64, f64)) {
    let n = x.len() as f64;
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let (mut s2, mut r1, mut r2) = ((0.0, 0.0), (0.0, 0.0), (0.0, 0.0));
    for (g, xg) in x.iter().enumerate() {
        let p = k * xg;
        let (c, s) = (p.cos(), p.sin());
        s2 = (s2.0 + (2.0 * p).cos(), s2.1 + (2.0 * p).sin());
        let xj = spectra[g][j];
        let up = mul((c, s), xj);
        let down = mul((c, -s), xj);
        r1 = (r1.0 + up.0, r1.1 + up.1);
        r2 = (r2.0 + down.0, r2.1 + down.1);
    }
    // [n s2; conj(s2) n] [a; b] = [r1; r2], by Cramer's rule
    let det = n * n - (s2.0 * s2.0 + s2.1 * s2.1);
    let s2r1 = mul((s2.0, -s2.1), r1);
    let s2r2 = mul(s2, r2);
    let a = ((n * r1.0 - s2r2.0) / det, (n * r1.1 - s2r2.1) / det);
    let b = ((n * r2.0 - s2r1.0) / det, (n * r2.1 - s2r1.1) / det);
    (a, b)
}

impl SplitSpectrum {
    /// The zeroth moments of the incident and reflected spectra over the resolved bins in
    /// `[f_lo, f_hi]`, and the reflection coefficient `K_r = sqrt(m0_R / m0_I)`.
    pub fn moments(&self, f_lo: f64, f_hi: f64) -> (f64, f64, f64) {
        let (mut mi, mut mr) = (0.0, 0.0);
        for j in 0..self.incident.len() {
            let f = j as f64 * self.df;
            if self.resolved[j] && f >= f_lo && f <= f_hi {
                mi += self.incident[j] * self.df;
                mr += self.reflected[j] * self.df;
            }
        }
        let kr = if mi > 0.0 { (mr / mi).sqrt() } else { f64::NAN };
        (mi, mr, kr)
    }
}

#[cfg(test)]
#[path = "split_spectrum_tests.rs"]
mod tests;
