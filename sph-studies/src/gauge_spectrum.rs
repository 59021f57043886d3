//! The wave spectrum of a gauge's record and the sea state's parameters from its moments
//! (docs/theory.md section 12.9): what `sph waves --spectrum` prints.
//!
//! Welch's (1967) averaged periodogram: the record, sampled every `dt`, is cut into segments of
//! `n` samples that overlap by half; each has its mean removed, is multiplied by the Hann window
//! `w_i = sin^2(pi i / n)` and transformed, `X_j = sum_i w_i x_i e^(-2 pi i j i / n)`, at the
//! frequencies `f_j = j / (n dt)`; the one-sided density is
//! `S_j = 2 |X_j|^2 dt / sum w_i^2` (not doubled at `j = 0` and the Nyquist frequency), averaged
//! over the segments. Its integral is the record's variance (Parseval's theorem, the window's
//! power divided out). The moments are `m_k = sum f_j^k S_j df` over a band, and
//! `H_m0 = 4 sqrt(m0)`, `T_m01 = m0 / m1`, `T_p = 1 / f_p` with `f_p` the frequency of the
//! largest `S_j`, refined by the parabola through it and its neighbours.
//!
//! The transform is a direct sum over the segment, with the twiddle factors rotated rather than
//! recomputed: `O(n^2)` per segment, a fraction of a second for the records of a long run.

use sph_plot::series_csv::SeriesTable;
use std::f64::consts::{PI, TAU};

/// A gauge's one-sided spectral density on `f_j = j df`, `j = 0 ..= n/2`.
#[derive(Clone, Debug, PartialEq)]
pub struct GaugeSpectrum {
    /// Frequency resolution `df = 1 / (n dt)` (Hz).
    pub df: f64,
    /// `S_j` (m^2 / Hz).
    pub density: Vec<f64>,
    /// The segments averaged.
    pub segments: usize,
}

/// The sea state's parameters from a spectrum's moments over a band.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeaState {
    /// `H_m0 = 4 sqrt(m0)` (m).
    pub hm0: f64,
    /// Peak period `T_p` (s).
    pub tp: f64,
    /// Mean period `T_m01 = m0 / m1` (s).
    pub tm01: f64,
}

/// The fewest samples a segment may have.
pub const MIN_SEGMENT: usize = 16;

/// The most samples a segment may have (the direct transform is `O(n^2)`).
pub const MAX_SEGMENT: usize = 1 << 15;

/// Welch's estimate of the spectrum of `samples`, spaced `dt`, in segments of `segment` samples
/// (see the module documentation).
pub fn welch(samples: &[f64], dt: f64, segment: usize) -> Result<GaugeSpectrum, String> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(format!(
            "the sampling interval must be a positive number (got {dt})"
        ));
    }
    if !(MIN_SEGMENT..=MAX_SEGMENT).contains(&segment) {
        return Err(format!(
            "a segment of {segment} samples: it needs {MIN_SEGMENT} to {MAX_SEGMENT}"
        ));
    }
    if samples.len() < segment {
        return Err(format!(
            "the record has {} samples, fewer than one segment of {segment}",
            samples.len()
        ));
    }
    if let Some(i) = samples.iter().position(|x| !x.is_finite()) {
        return Err(format!("sample {i} is not a finite number ({})", samples[i]));
    }
    let n = segment;
    let (window, power) = hann(n);
    let half = n / 2;
    let mut density = vec![0.0; half + 1];
    let step = n / 2;
    let mut segments = 0;
    let mut start = 0;
    let mut x = vec![0.0; n];
    while start + n <= samples.len() {
        let seg = &samples[start..start + n];
        let mean = seg.iter().sum::<f64>() / n as f64;
        for i in 0..n {
            x[i] = (seg[i] - mean) * window[i];
        }
        for (j, s) in density.iter_mut().enumerate() {
            let (re, im) = dft_bin(&x, j);
            let two = if j == 0 || (n % 2 == 0 && j == half) {
                1.0
            } else {
                2.0
            };
            *s += two * (re * re + im * im) * dt / power;
        }
        segments += 1;
        start += step;
    }
    for s in &mut density {
        *s /= segments as f64;
    }
    Ok(GaugeSpectrum {
        df: 1.0 / (n as f64 * dt),
        density,
        segments,
    })
}

/// The Hann window `w_i = sin^2(pi i / n)` of `n` samples and its power `sum w_i^2`.
pub(crate) fn hann(n: usize) -> (Vec<f64>, f64) {
    let window: Vec<f64> = (0..n).map(|i| (PI * i as f64 / n as f64).sin().powi(2)).collect();
    let power = window.iter().map(|w| w * w).sum();
    (window, power)
}

/// `sum_i x_i e^(-2 pi i j i / n)`, the twiddle turned by one rotation per sample (its round-off
/// grows as `n eps`, below `1e-11` for the largest segment).
pub(crate) fn dft_bin(x: &[f64], j: usize) -> (f64, f64) {
    let n = x.len();
    let theta = -TAU * j as f64 / n as f64;
    let (s1, c1) = theta.sin_cos();
    let (mut c, mut s) = (1.0, 0.0);
    let (mut re, mut im) = (0.0, 0.0);
    for &xi in x {
        re += xi * c;
        im += xi * s;
        let c_next = c * c1 - s * s1;
        s = s * c1 + c * s1;
        c = c_next;
    }
    (re, im)
}

impl GaugeSpectrum {
    /// The frequency of bin `j` (Hz).
    pub fn frequency(&self, j: usize) -> f64 {
        j as f64 * self.df
    }

    /// The bins whose frequency lies in `[f_lo, f_hi]`.
    fn band(&self, f_lo: f64, f_hi: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.density
            .iter()
            .enumerate()
            .map(|(j, &s)| (self.frequency(j), s))
            .filter(move |&(f, _)| f >= f_lo && f <= f_hi)
    }

    /// The moment `m_k = sum f_j^k S_j df` over `[f_lo, f_hi]`.
    pub fn moment(&self, k: i32, f_lo: f64, f_hi: f64) -> f64 {
        self.band(f_lo, f_hi).map(|(f, s)| f.powi(k) * s * self.df).sum()
    }

    /// `H_m0`, `T_p` and `T_m01` over `[f_lo, f_hi]`; `None` when the band holds no energy.
    pub fn sea_state(&self, f_lo: f64, f_hi: f64) -> Option<SeaState> {
        let m0 = self.moment(0, f_lo, f_hi);
        let m1 = self.moment(1, f_lo, f_hi);
        if !(m0 > 0.0 && m1 > 0.0) {
            return None;
        }
        let (j, _) = self
            .density
            .iter()
            .enumerate()
            .filter(|&(j, _)| (f_lo..=f_hi).contains(&self.frequency(j)))
            .max_by(|a, b| a.1.total_cmp(b.1))?;
        let fp = self.peak(j);
        Some(SeaState {
            hm0: 4.0 * m0.sqrt(),
            tp: 1.0 / fp,
            tm01: m0 / m1,
        })
    }

    /// The peak's frequency from the parabola through bin `j` and its neighbours (bin `j`'s own
    /// at the ends of the spectrum or where the parabola does not open downwards).
    fn peak(&self, j: usize) -> f64 {
        if j == 0 || j + 1 >= self.density.len() {
            return self.frequency(j).max(self.df);
        }
        let (a, b, c) = (self.density[j - 1], self.density[j], self.density[j + 1]);
        let curvature = a - 2.0 * b + c;
        if curvature >= 0.0 {
            return self.frequency(j);
        }
        let shift = 0.5 * (a - c) / curvature;
        (j as f64 + shift.clamp(-0.5, 0.5)) * self.df
    }
}

/// The record of column `gauge` of `table` over `from <= time <= to` on an even grid, and its
/// interval. The probes sample at the time step nearest each interval, so their times scatter
/// by up to a step about the grid: the record is interpolated linearly onto
/// `t_0 + i dt`, `dt` the mean interval. Refused when the column is missing, holds an empty
/// field in the window, or two samples lie more than `1.5 dt` apart (a gap, not a scatter).
pub fn gauge_record(table: &SeriesTable, gauge: &str, from: f64, to: f64) -> Result<(Vec<f64>, f64), String> {
    let times = table.column("time").ok_or("the file has no `time` column")?;
    let values = table
        .column(gauge)
        .ok_or_else(|| format!("the file has no column `{gauge}`"))?;
    let picked: Vec<(f64, f64)> = times
        .iter()
        .zip(values)
        .filter(|(t, _)| **t >= from && **t <= to)
        .map(|(t, v)| (*t, *v))
        .collect();
    if picked.len() < 2 {
        return Err(format!(
            "fewer than two samples of `{gauge}` between {from} and {to} s"
        ));
    }
    if let Some((t, _)) = picked.iter().find(|(_, v)| !v.is_finite()) {
        return Err(format!("`{gauge}` has no finite value at {t} s"));
    }
    let (t0, t1) = (picked[0].0, picked[picked.len() - 1].0);
    let dt = (t1 - t0) / (picked.len() - 1) as f64;
    if let Some(w) = picked
        .windows(2)
        .find(|w| !(w[1].0 - w[0].0 > 0.0 && w[1].0 - w[0].0 <= 1.5 * dt))
    {
        return Err(format!(
            "the samples are not evenly spaced: {} s then {} s (the mean interval is {dt} s)",
            w[0].0, w[1].0
        ));
    }
    let mut out = Vec::with_capacity(picked.len());
    let mut k = 0;
    for i in 0..picked.len() {
        let t = t0 + i as f64 * dt;
        while k + 2 < picked.len() && picked[k + 1].0 < t {
            k += 1;
        }
        let ((ta, va), (tb, vb)) = (picked[k], picked[k + 1]);
        let w = ((t - ta) / (tb - ta)).clamp(0.0, 1.0);
        out.push(va + w * (vb - va));
    }
    Ok((out, dt))
}

#[cfg(test)]
#[path = "gauge_spectrum_tests.rs"]
mod tests;
