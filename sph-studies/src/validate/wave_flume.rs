//! The wave flume's generated waves and its damping zone (`cases/wave_flume2d.ron`: depth
//! d = 0.66 m, target height H = 0.15 m, period T = 2 s, piston with Biesel's stroke, damping
//! over 7.5-12 m), run for 20 s (10 periods) with the case's gauges plus two more at x = 5 and
//! 7 m.
//!
//! Method: over the window 12-20 s (four whole periods: the incident train is steady at the
//! gauges from about 6 s, and a reflection from the far wall at 12 m is back at x = 5 m by about
//! 11.5 s at the group velocity `c_g = 1.81 m/s`), the first-harmonic complex amplitude of each
//! gauge `Z(x) = (2/T_w) int eta e^{-i omega t} dt` is split into an incident and a reflected
//! wave by the two-gauge method of Goda & Suzuki (1976): `Z(x) = A_I e^{-ikx} + A_R e^{ikx}`,
//! with k from the linear dispersion relation (`k = 1.38896 1/m`), for the gauge pairs 4-5, 5-6
//! and 6-7 m (`k dx = 1.39`, far from the method's singular `k dx = 0, pi`; 8 m lies in the
//! damping zone). The reflection coefficient is `K_r = |A_R| / |A_I|`, the incident height
//! `H_I = 2 |A_I|`; the wavelength follows from the phase of `Z` between two gauges, and the
//! second harmonic `(2/T_w) int eta e^{-2 i omega t} dt` compares with second-order Stokes
//! theory (docs/theory.md sections 12.5 to 12.7).

use super::scene::Variant;
use sph_boundary::motion::wave_number;
use sph_solver::probe::probe_columns;
use sph_solver::{build_simulation, Setup};
use std::path::Path;

/// Wave period (s).
pub const T: f64 = 2.0;
/// Water depth (m).
pub const D: f64 = 0.66;
/// Target wave height (m).
pub const H: f64 = 0.15;
/// The analysis window (s).
pub const WINDOW: (f64, f64) = (12.0, 20.0);
/// The gauges' positions (m).
pub const GAUGES: [f64; 6] = [2.0, 4.0, 5.0, 6.0, 7.0, 8.0];
/// The gauge pairs of the reflection analysis, as indices into [`GAUGES`] (4-5, 5-6, 6-7 m).
pub const PAIRS: [(usize, usize); 3] = [(1, 2), (2, 3), (3, 4)];

/// A complex number, `(re, im)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Complex(pub f64, pub f64);

impl Complex {
    fn expi(phi: f64) -> Complex {
        Complex(phi.cos(), phi.sin())
    }
    fn mul(self, o: Complex) -> Complex {
        Complex(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn sub(self, o: Complex) -> Complex {
        Complex(self.0 - o.0, self.1 - o.1)
    }
    fn div(self, o: Complex) -> Complex {
        let n = o.0 * o.0 + o.1 * o.1;
        Complex(
            (self.0 * o.0 + self.1 * o.1) / n,
            (self.1 * o.0 - self.0 * o.1) / n,
        )
    }
    /// `|z|`.
    pub fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
    /// `arg z`.
    pub fn arg(self) -> f64 {
        self.1.atan2(self.0)
    }
}

/// The bundled flume, run to the window's end, with the extra gauges; without its damping zone
/// when `damped` is false.
pub fn setup(cases_dir: &Path, damped: bool, variant: Variant) -> Result<Setup, String> {
    super::scene::bundled(cases_dir, "wave_flume2d.ron", &changes(damped), variant)
}

/// The text replacements [`setup`] makes to `cases/wave_flume2d.ron`: the window's end time, the
/// gauges at 5, 6 and 7 m, and without the damping zone when `damped` is false.
pub fn changes(damped: bool) -> Vec<(&'static str, &'static str)> {
    let gauges = "(name: \"eta_5\", at: [5.0]), (name: \"eta_6\", at: [6.0]), \
                  (name: \"eta_7\", at: [7.0]),";
    let mut changes = vec![
        ("end: 4.0", "end: 20.0"),
        ("(name: \"eta_6\", at: [6.0]),", gauges),
    ];
    if !damped {
        changes.push(("damping: [(axis: 0, from: 7.5, to: 12.0, rate: 10.0)],", ""));
    }
    changes
}

/// The gauges' series.
#[derive(Clone, Debug, Default)]
pub struct FlumeRun {
    /// Sample times (s), every 0.02 s.
    pub times: Vec<f64>,
    /// Elevation at each of [`GAUGES`] (m).
    pub series: Vec<Vec<f64>>,
}

impl FlumeRun {
    /// Writes `time,eta_2,...` to a CSV file (for `sph plot`).
    pub fn write_csv(&self, path: &Path) -> Result<(), String> {
        let mut text = String::from("time");
        for x in GAUGES {
            text += &format!(",eta_{x}");
        }
        text.push('\n');
        for (j, t) in self.times.iter().enumerate() {
            text += &format!("{t}");
            for s in &self.series {
                text += &format!(",{}", s[j]);
            }
            text.push('\n');
        }
        std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
    }
}

/// Runs the flume [`setup`] gives to the window's end, sampling the gauges every 0.02 s.
pub fn run(s: &Setup) -> Result<FlumeRun, String> {
    run_until(s, WINDOW.1).map(|(r, _)| r)
}

/// Runs the flume [`setup`] gives to `end` (s), sampling the gauges every 0.02 s; returns the
/// series and the number of steps taken.
pub fn run_until(s: &Setup, end: f64) -> Result<(FlumeRun, u64), String> {
    let probes = s.case().probes.clone().ok_or("the flume case has no probes")?;
    let columns = probe_columns(&probes, 2);
    let mut index = Vec::new();
    for x in GAUGES {
        let name = format!("eta_{x}");
        index.push(
            columns
                .iter()
                .position(|c| *c == name)
                .ok_or(format!("no gauge {name}"))?,
        );
    }
    let mut sim = build_simulation(s).map_err(|e| e.to_string())?;
    let mut r = FlumeRun {
        times: Vec::new(),
        series: vec![Vec::new(); GAUGES.len()],
    };
    let mut out = Vec::new();
    let mut next = 0.0;
    let mut steps = 0u64;
    while sim.time() < end {
        sim.step().map_err(|e| e.to_string())?;
        steps += 1;
        if sim.time() >= next {
            next += 0.02;
            sim.sample_probes(&probes, &mut out);
            r.times.push(sim.time());
            for (g, &i) in index.iter().enumerate() {
                let eta = out[i].ok_or(format!("gauge at {} m dry at t = {}", GAUGES[g], sim.time()))?;
                r.series[g].push(eta);
            }
        }
    }
    Ok((r, steps))
}

/// `Z = (2/T_w) int eta e^{-i omega t} dt` over the window from `start` to the last sample
/// (trapezoids; the mean drops out over whole periods).
pub fn harmonic(times: &[f64], eta: &[f64], omega: f64, start: f64) -> Complex {
    let (mut re, mut im) = (0.0, 0.0);
    for j in 1..times.len() {
        let (t0, t1) = (times[j - 1], times[j]);
        if t0 < start {
            continue;
        }
        let f = |t: f64, e: f64| (e * (omega * t).cos(), -e * (omega * t).sin());
        let (a, b) = (f(t0, eta[j - 1]), f(t1, eta[j]));
        re += 0.5 * (a.0 + b.0) * (t1 - t0);
        im += 0.5 * (a.1 + b.1) * (t1 - t0);
    }
    let first = times.iter().find(|&&t| t >= start).copied().unwrap_or(f64::NAN);
    let tw = times.last().copied().unwrap_or(f64::NAN) - first;
    Complex(2.0 * re / tw, 2.0 * im / tw)
}

/// Mean period from the up-crossings of the mean over the window from `start` (NaN with fewer
/// than two).
pub fn crossing_period(times: &[f64], eta: &[f64], start: f64) -> f64 {
    let w: Vec<(f64, f64)> = times
        .iter()
        .zip(eta)
        .filter(|(t, _)| **t >= start)
        .map(|(t, e)| (*t, *e))
        .collect();
    let mean = w.iter().map(|p| p.1).sum::<f64>() / w.len() as f64;
    let mut ups = Vec::new();
    for p in w.windows(2) {
        let (a, b) = (p[0].1 - mean, p[1].1 - mean);
        if a < 0.0 && b >= 0.0 {
            ups.push(p[0].0 + (p[1].0 - p[0].0) * a / (a - b));
        }
    }
    if ups.len() < 2 {
        return f64::NAN;
    }
    (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64
}

/// One gauge's figures over the window.
#[derive(Clone, Copy, Debug)]
pub struct Gauge {
    /// Position (m).
    pub x: f64,
    /// First harmonic `Z`.
    pub first: Complex,
    /// Second harmonic.
    pub second: Complex,
    /// Highest minus lowest elevation (m).
    pub range: f64,
    /// Period from the up-crossings (s).
    pub period: f64,
}

/// One gauge pair's split into incident and reflected waves.
#[derive(Clone, Copy, Debug)]
pub struct Pair {
    /// The pair's positions (m).
    pub x: (f64, f64),
    /// Incident height `H_I = 2 |A_I|` (m).
    pub incident_height: f64,
    /// Reflection coefficient `K_r = |A_R| / |A_I|`.
    pub reflection: f64,
}

/// The linear wave number of the flume's waves (1/m).
pub fn linear_k() -> f64 {
    wave_number(std::f64::consts::TAU / T, D, 9.81).unwrap_or(f64::NAN)
}

/// The second-order Stokes amplitude of the second harmonic for height `h`,
/// `(pi h^2 / 8 L) cosh kd (2 + cosh 2kd) / sinh^3 kd` (m).
pub fn stokes_second_amplitude(h: f64) -> f64 {
    let k = linear_k();
    let l = std::f64::consts::TAU / k;
    let kd = k * D;
    std::f64::consts::PI * h * h / (8.0 * l) * kd.cosh() * (2.0 + (2.0 * kd).cosh()) / kd.sinh().powi(3)
}

/// The wavelength from the phase of the first harmonic between gauges `a` and `b`
/// (`|x_b - x_a|` below one wavelength): `L = 2 pi (x_b - x_a) / (arg Z_a - arg Z_b)`.
pub fn wavelength(gauges: &[Gauge], a: usize, b: usize) -> f64 {
    let tau = std::f64::consts::TAU;
    let dphi = (gauges[a].first.arg() - gauges[b].first.arg()).rem_euclid(tau);
    tau * (gauges[b].x - gauges[a].x) / dphi
}

/// Every gauge's figures and every pair's split over [`WINDOW`].
pub fn analyse(r: &FlumeRun) -> (Vec<Gauge>, Vec<Pair>) {
    analyse_from(r, WINDOW.0)
}

/// Every gauge's figures and every pair's split over the window from `start` (s) to the last
/// sample.
pub fn analyse_from(r: &FlumeRun, start: f64) -> (Vec<Gauge>, Vec<Pair>) {
    let omega = std::f64::consts::TAU / T;
    let k = linear_k();
    let gauges: Vec<Gauge> = GAUGES
        .iter()
        .zip(&r.series)
        .map(|(&x, eta)| {
            let (lo, hi) = eta
                .iter()
                .zip(&r.times)
                .filter(|(_, t)| **t >= start)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |a, (e, _)| {
                    (a.0.min(*e), a.1.max(*e))
                });
            Gauge {
                x,
                first: harmonic(&r.times, eta, omega, start),
                second: harmonic(&r.times, eta, 2.0 * omega, start),
                range: hi - lo,
                period: crossing_period(&r.times, eta, start),
            }
        })
        .collect();
    let pairs = PAIRS
        .iter()
        .map(|&(a, b)| {
            let (x1, x2) = (GAUGES[a], GAUGES[b]);
            let (z1, z2) = (gauges[a].first, gauges[b].first);
            let det = Complex::expi(k * (x2 - x1)).sub(Complex::expi(-k * (x2 - x1)));
            let a_i = z1
                .mul(Complex::expi(k * x2))
                .sub(z2.mul(Complex::expi(k * x1)))
                .div(det);
            let a_r = z2
                .mul(Complex::expi(-k * x1))
                .sub(z1.mul(Complex::expi(-k * x2)))
                .div(det);
            Pair {
                x: (x1, x2),
                incident_height: 2.0 * a_i.abs(),
                reflection: a_r.abs() / a_i.abs(),
            }
        })
        .collect();
    (gauges, pairs)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The seed's case (docs/theory.md sections 12.6 and 12.7): k = 1.38896 1/m, L = 4.5237 m; the Stokes
    /// second harmonic `(pi H^2 / 8L) cosh kd (2 + cosh 2kd) / sinh^3 kd` = 12.72 mm for
    /// H = 0.15 m (evaluated independently with those k and d).
    #[test]
    fn linear_and_stokes_figures_of_the_seed_case() {
        assert!((linear_k() - 1.38896).abs() < 1e-5, "{}", linear_k());
        let a2 = stokes_second_amplitude(H);
        assert!((a2 - 0.0127221).abs() < 1e-6, "{a2}");
    }

    /// A progressive wave `Z(x) = a e^{-ikx}` gives back `L = 2 pi / k` from the phases, and a
    /// wave run the other way (phase growing with x) gives a different, wrong-signed answer, so
    /// the sign convention is pinned.
    #[test]
    fn wavelength_from_phases_of_a_progressive_wave() {
        let k = 1.3;
        let gauge = |x: f64, s: f64| Gauge {
            x,
            first: Complex((s * k * x).cos(), -(s * k * x).sin()).mul(Complex(0.07, 0.0)),
            second: Complex(0.0, 0.0),
            range: 0.14,
            period: 2.0,
        };
        let forward: Vec<Gauge> = [4.0, 6.0].iter().map(|&x| gauge(x, 1.0)).collect();
        let l = wavelength(&forward, 0, 1);
        assert!((l - std::f64::consts::TAU / k).abs() < 1e-12, "{l}");
        let backward: Vec<Gauge> = [4.0, 6.0].iter().map(|&x| gauge(x, -1.0)).collect();
        assert!((wavelength(&backward, 0, 1) - std::f64::consts::TAU / k).abs() > 1.0);
    }
}
