//! Each scene's runs turned into report rows and plots.

use super::row::{percent, relative};
use super::{dambreak, hydrostatic, scene, sloshing, standing_wave, taylor_green, wave_flume};
use super::{Row, SceneName, SceneResult, ValidateOptions};
use sph_plot::{write_line_plot, LinePlot, Series};
use std::path::{Path, PathBuf};

const SIZE: (u32, u32) = (900, 500);

fn plot(path: PathBuf, plot: &LinePlot) -> Result<PathBuf, String> {
    write_line_plot(&path, plot, SIZE).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

fn row(scene: &str, metric: &str, value: String, reference: String, source: &str) -> Row {
    Row {
        scene: scene.to_string(),
        metric: metric.to_string(),
        value,
        reference,
        source: source.to_string(),
        error: String::new(),
        target: String::new(),
        met: None,
    }
}

impl Row {
    fn error(mut self, error: String) -> Self {
        self.error = error;
        self
    }
    fn target(mut self, target: &str, met: bool) -> Self {
        self.target = target.to_string();
        self.met = Some(met);
        self
    }
}

fn result(name: SceneName, rows: Vec<Row>, plots: Vec<(PathBuf, String)>, about: String) -> SceneResult {
    SceneResult {
        name,
        rows,
        plots,
        seconds: 0.0,
        about,
    }
}

const HYDRO_SRC: &str = "`rho0 g (H - z)`, docs/theory.md section 12.1";

/// Still water under DBC and mDBC.
pub fn hydrostatic(opts: &ValidateOptions) -> Result<SceneResult, String> {
    let mut rows = Vec::new();
    let mut profiles = Vec::new();
    let mut dp = 0.0;
    for (label, boundary) in [("DBC", "Dbc"), ("mDBC", "Mdbc(velocity: Wall)")] {
        let text = hydrostatic::tank_case(boundary);
        let s = scene::from_text(&text, "hydrostatic.ron", "hydrostatic", &[], opts.variant)?;
        dp = s.case().dp;
        let (snap, vmax, _) = hydrostatic::settle(&s)?;
        let m = hydrostatic::measure(&s, &snap, vmax);
        let scene = format!("hydrostatic tank, {label}");
        let p_ref = hydrostatic::RHO0 * hydrostatic::G * hydrostatic::H / 2.0;
        rows.push(
            row(
                &scene,
                "pressure at the column's mid-depth",
                format!("{:.1} Pa", m.mid_depth_pressure),
                format!("{p_ref:.1} Pa"),
                HYDRO_SRC,
            )
            .error(relative(m.mid_depth_pressure, p_ref)),
        );
        let fluid = row(
            &scene,
            "largest fluid pressure error, z/H = 0.1 ... 0.9",
            percent(m.fluid_error),
            "0 (of `rho0 g H`)".into(),
            HYDRO_SRC,
        )
        .error(percent(m.fluid_error));
        let wall = row(
            &scene,
            &format!(
                "largest wall-layer pressure error ({} particles)",
                m.wall_particles
            ),
            percent(m.wall_error),
            "0 (of `rho0 g H`)".into(),
            HYDRO_SRC,
        )
        .error(percent(m.wall_error));
        let gap = row(
            &scene,
            "gap: lowest fluid row above `dp/2`",
            format!("{:.3} dp", m.gap),
            "0 dp".into(),
            "the fluid at rest on the wall surface (docs/theory.md section 7)",
        )
        .error(format!("{:.3} dp", m.gap));
        if label == "mDBC" {
            rows.push(fluid.target("< 2 % (project target)", m.fluid_error < 0.02));
            rows.push(wall.target("< 2 % (project target)", m.wall_error < 0.02));
            rows.push(gap.target("< 0.75 dp (project target)", m.gap < 0.75));
        } else {
            rows.extend([fluid, wall, gap]);
        }
        rows.push(
            row(
                &scene,
                "largest spurious speed",
                format!("{:.3e} sqrt(gH)", m.max_speed),
                "0".into(),
                "the fluid at rest",
            )
            .error(format!("{:.3e} sqrt(gH)", m.max_speed))
            .target("< 0.01 sqrt(gH)", m.max_speed < 0.01),
        );
        profiles.push((label, hydrostatic::profile(&s, &snap)));
    }
    let mut series = vec![Series {
        label: "rho0 g (H - z)".into(),
        points: profiles[0].1.iter().map(|r| (r.z, r.exact)).collect(),
    }];
    for (label, p) in &profiles {
        series.push(Series {
            label: format!("fluid, {label}"),
            points: p.iter().map(|r| (r.z, r.fluid)).collect(),
        });
        series.push(Series {
            label: format!("left wall layer, {label}"),
            points: p.iter().map(|r| (r.z, r.wall)).collect(),
        });
    }
    let png = plot(
        opts.plot_dir.join("hydrostatic-pressure.png"),
        &LinePlot {
            title: "Still water: pressure against height".into(),
            x_label: "z (m)".into(),
            y_label: "p (kPa)".into(),
            log_y: false,
            series,
            reference: None,
        },
    )?;
    let about = format!(
        "A 1 m x 1 m column of water in a tank 1 m wide, started hydrostatic, `dp = {dp} m`, Wendland C2 with `h = {:.3} m`, `c0 = 20 sqrt(gH)`, Fourtakas `delta = 0.1`, artificial viscosity 0.02, three wall layers; measured at `t sqrt(g/H) = 20` (6.4 s). Fluid pressures are Shepard-interpolated at x = 0.5 m.",
        dp * 1.414
    );
    Ok(result(
        SceneName::Hydrostatic,
        rows,
        vec![(
            png,
            "Pressure at x = 0.5 m and in the left wall's fluid-facing layer, DBC and mDBC".into(),
        )],
        about,
    ))
}

/// The dam break's surge front.
pub fn dambreak(opts: &ValidateOptions) -> Result<SceneResult, String> {
    let s = scene::bundled(&opts.cases_dir, "dambreak2d_coarse.ron", &[], opts.variant)?;
    let f = dambreak::fronts(&s)?;
    let scene = "dam break (dambreak2d_coarse)";
    let src = "Koshizuka & Oka (1996), docs/theory.md section 12.2";
    let mut rows = Vec::new();
    for i in 1..dambreak::EXPERIMENT_T.len() {
        let (z, z_ref) = (f.z[i], dambreak::EXPERIMENT_Z[i]);
        let err = (z - z_ref) / z_ref;
        rows.push(
            row(
                scene,
                &format!("front `Z = x/L` at `T = {}`", dambreak::EXPERIMENT_T[i]),
                format!("{z:.3}"),
                format!("{z_ref:.3}"),
                src,
            )
            .error(relative(z, z_ref))
            .target("within 10 %", err.abs() <= 0.10),
        );
    }
    let mm = "Martin & Moyce (1952), Table 6, n^2 = 2 (via TormodLandet/Ocellaris scripts/plot_dam_break.py)";
    for (i, (&tau, &eta_ref)) in dambreak::COLUMN_TAU.iter().zip(&dambreak::COLUMN_ETA).enumerate() {
        let eta = f.column[i];
        rows.push(
            row(
                scene,
                &format!("residual column `h/2L` at `t sqrt(g/L) = {tau}`"),
                format!("{eta:.3}"),
                format!("{eta_ref:.2}"),
                mm,
            )
            .error(relative(eta, eta_ref))
            .target("within 10 %", ((eta - eta_ref) / eta_ref).abs() <= 0.10),
        );
    }
    rows.push(
        row(
            scene,
            "time the front passes x = 3.9 m",
            format!("{:.4} s", f.t_39),
            format!("{} s", dambreak::DUALSPHYSICS_T_39),
            "DualSPHysics v5.4.355, CaseDambreakVal2D (docs/validation-dambreak.md)",
        )
        .error(relative(f.t_39, dambreak::DUALSPHYSICS_T_39))
        .target(
            "within 5 %",
            ((f.t_39 - dambreak::DUALSPHYSICS_T_39) / dambreak::DUALSPHYSICS_T_39).abs() <= 0.05,
        ),
    );
    rows.push(
        row(
            scene,
            "fluid particles outside the tank at t = 0.75 s",
            f.outside.to_string(),
            "0".into(),
            "walls hold the fluid",
        )
        .error(f.outside.to_string())
        .target("0", f.outside == 0),
    );
    let plots = dambreak_plots(opts, s.case().dp, &f)?;
    let tau_scale = (9.81 / dambreak::L).sqrt();
    let about = format!(
        "`cases/dambreak2d_coarse.ron`: a 1 m x 2 m column released in a 4 m tank, `dp = {} m`, DBC, no gate, run to t = 0.75 s (the impact on the far wall; `t sqrt(g/L)` = {:.2}). Without a gate and with DBC's frictionless gap, WCSPH runs ahead of the experiment once the surge is under way; docs/validation-dambreak.md discusses it. The residual column's height `h` is the highest fluid centre within `dp` of the left wall plus `dp/2`, at the first step at or after each instant of Martin & Moyce's table (their column was 2.25 in wide; the ratio, 2:1, is the same).",
        s.case().dp,
        dambreak::END * tau_scale
    );
    Ok(result(SceneName::Dambreak, rows, plots, about))
}

/// The dam break's figures: the surge front and the residual column against the experiments.
fn dambreak_plots(
    opts: &ValidateOptions,
    dp: f64,
    f: &dambreak::Fronts,
) -> Result<Vec<(PathBuf, String)>, String> {
    let experiment = Series {
        label: "Koshizuka & Oka (1996)".into(),
        points: dambreak::EXPERIMENT_T
            .iter()
            .copied()
            .zip(dambreak::EXPERIMENT_Z)
            .collect(),
    };
    let png = plot(
        opts.plot_dir.join("dambreak-front.png"),
        &LinePlot {
            title: "Dam break: surge front".into(),
            x_label: "T = t sqrt(2g/L)".into(),
            y_label: "Z = x/L".into(),
            log_y: false,
            series: vec![
                Series {
                    label: format!("SPH, dp = {dp} m"),
                    points: f.series.clone(),
                },
                experiment,
            ],
            reference: None,
        },
    )?;
    let column_png = plot(
        opts.plot_dir.join("dambreak-column.png"),
        &LinePlot {
            title: "Dam break: residual column at the left wall".into(),
            x_label: "t sqrt(g/L)".into(),
            y_label: "h / 2L".into(),
            log_y: false,
            series: vec![
                Series {
                    label: format!("SPH, dp = {dp} m"),
                    points: dambreak::COLUMN_TAU
                        .iter()
                        .copied()
                        .zip(f.column.iter().copied())
                        .collect(),
                },
                Series {
                    label: "Martin & Moyce (1952)".into(),
                    points: dambreak::COLUMN_TAU
                        .iter()
                        .copied()
                        .zip(dambreak::COLUMN_ETA)
                        .collect(),
                },
            ],
            reference: None,
        },
    )?;
    Ok(vec![
        (png, "The surge front against the experiment".into()),
        (
            column_png,
            "The residual column's height at the left wall against the experiment".into(),
        ),
    ])
}

/// The rolling tank's lateral pressure against SPHERIC benchmark 10.
pub fn sloshing(opts: &ValidateOptions) -> Result<SceneResult, String> {
    let s = scene::bundled(&opts.cases_dir, "sloshing2d.ron", &[], opts.variant)?;
    let l = sloshing::lateral(&s)?;
    let scene = "sloshing (sloshing2d), left wall at 93 mm";
    let src = "SPHERIC test 10, water 93 mm, 100 repeats (second-hand: kimimgo/slosim-agent, vamseeachanta/digitalmodel)";
    let mut rows = Vec::new();
    for (k, &(mean, std, lo, hi)) in sloshing::EXPERIMENT_PEAKS.iter().enumerate() {
        let (t, p) = l.peaks[k];
        let mbar = p / 100.0;
        rows.push(
            row(
                scene,
                &format!("peak pressure in roll period {} (at t = {t:.3} s)", k + 1),
                format!("{mbar:.1} mbar"),
                format!("{mean} +- {std} mbar (range {lo}-{hi})"),
                src,
            )
            .error(relative(mbar, mean))
            .target("within the repeats' range", (lo..=hi).contains(&mbar)),
        );
    }
    let png = plot(
        opts.plot_dir.join("sloshing-pressure.png"),
        &LinePlot {
            title: "Sloshing: pressure on the left wall at 93 mm".into(),
            x_label: "t (s)".into(),
            y_label: "p (mbar)".into(),
            log_y: false,
            series: vec![Series {
                label: format!("SPH, dp = {} m", s.case().dp),
                points: l.series.iter().map(|&(t, p)| (t, p / 100.0)).collect(),
            }],
            reference: Some((
                sloshing::EXPERIMENT_PEAKS[0].0,
                "experiment: mean first peak".into(),
            )),
        },
    )?;
    let about = format!(
        "`cases/sloshing2d.ron`: the SPHERIC benchmark 10 tank (900 mm wide) with water {:.0} mm deep at `dp = {} m` (the lattice holds whole layers; the experiment's is 93 mm), mDBC, rolled by 4 degrees with period {} s from t = 0, for {} periods; the probe (Shepard pressure one dp inside the left wall at 93 mm, carried with the tank) is sampled every {} s. The experiment's figures are second-hand (module `sph_studies::validate::sloshing` names the sources) and its roll started from rest along its measured angle, so the first periods are the least comparable.",
        1e3 * s.particles().fluid_pos.iter().map(|p| p[1]).fold(0.0, f64::max) + 1e3 * s.case().dp / 2.0,
        s.case().dp,
        sloshing::PERIOD,
        sloshing::PERIODS,
        s.case().probes.as_ref().map_or(f64::NAN, |p| p.interval)
    );
    Ok(result(
        SceneName::Sloshing,
        rows,
        vec![(
            png,
            "The lateral pressure; the dashed line is the experiment's mean first peak".into(),
        )],
        about,
    ))
}

/// The standing wave's period.
pub fn standing_wave(opts: &ValidateOptions) -> Result<SceneResult, String> {
    let s = scene::bundled(&opts.cases_dir, "standing_wave2d.ron", &[], opts.variant)?;
    let o = standing_wave::oscillation(&s)?;
    let t1 = standing_wave::linear_period();
    let err = (o.period - t1) / t1;
    let rows = vec![row(
        "standing wave (standing_wave2d)",
        &format!(
            "first-mode period, from {} crossings of the centroid's mean",
            o.crossings
        ),
        format!("{:.4} s", o.period),
        format!("{t1:.4} s"),
        "linear theory, `omega^2 = g k tanh(k d)`, docs/theory.md section 12.5",
    )
    .error(relative(o.period, t1))
    .target("within 3 % (project target)", err.abs() < 0.03)];
    let png = plot(
        opts.plot_dir.join("standing-wave.png"),
        &LinePlot {
            title: "Standing wave: horizontal centre of mass".into(),
            x_label: "t (s)".into(),
            y_label: "x (m)".into(),
            log_y: false,
            series: vec![Series {
                label: String::new(),
                points: o.series.clone(),
            }],
            reference: Some((standing_wave::LENGTH / 2.0, "tank centre".into())),
        },
    )?;
    let about = format!(
        "`cases/standing_wave2d.ron`: a 1 m tank with 0.5 m of water, `dp = {} m`, swayed by a one-period pulse, then free to {} s; the centroid swings by {:.2} mm.",
        s.case().dp,
        s.case().time.end,
        1e3 * o.swing
    );
    Ok(result(
        SceneName::StandingWave,
        rows,
        vec![(png, "The free oscillation after the pulse".into())],
        about,
    ))
}

/// The Taylor-Green vortex's decay.
pub fn taylor_green(opts: &ValidateOptions) -> Result<SceneResult, String> {
    let s = scene::bundled(&opts.cases_dir, "taylor_green2d.ron", &[], opts.variant)?;
    let d = taylor_green::decay(&s, 20)?;
    let scene = "Taylor-Green vortex (taylor_green2d)";
    let src = "`e^{2bt}`, `b = -8 pi^2 nu / L^2`, docs/theory.md section 12.4";
    let &(t, ratio, exact) = d.samples.last().ok_or("no samples")?;
    let (wt, we) = d.worst();
    let rows = vec![
        row(
            scene,
            &format!("`E/E0` at one decay time, t = {t:.4} s"),
            format!("{ratio:.5}"),
            format!("{exact:.5}"),
            src,
        )
        .error(relative(ratio, exact))
        .target("within 5 % (project target)", (ratio / exact - 1.0).abs() < 0.05),
        row(
            scene,
            &format!(
                "largest `E/E0` error over {} samples, at t = {wt:.3} s",
                d.samples.len() - 1
            ),
            format!("{:+.2} %", 100.0 * we),
            "0".into(),
            src,
        )
        .error(format!("{:+.2} %", 100.0 * we))
        .target("within 5 % (project target)", we.abs() < 0.05),
    ];
    let png = plot(
        opts.plot_dir.join("taylor-green-energy.png"),
        &LinePlot {
            title: "Taylor-Green vortex: kinetic energy".into(),
            x_label: "t (s)".into(),
            y_label: "E / E0".into(),
            log_y: true,
            series: vec![
                Series {
                    label: "SPH".into(),
                    points: d.samples.iter().map(|&(t, r, _)| (t, r)).collect(),
                },
                Series {
                    label: "exact e^(2bt)".into(),
                    points: d.samples.iter().map(|&(t, _, e)| (t, e)).collect(),
                },
            ],
            reference: None,
        },
    )?;
    let about = format!(
        "`cases/taylor_green2d.ron`: the unit square periodic in x and y, {} particles (`dp = {} m`), `U = 1 m/s`, `nu = 0.01 m^2/s` (Re = 100), `c0 = 10 U`, `h = {} dp`, delta-plus particle shifting (Sun et al. 2017); run for one decay time. docs/cases.md has the breakdown under DualSPHysics's shifting, what was tried on it, and a peer code's result on the same case.",
        d.n0,
        s.case().dp,
        s.h() / s.case().dp
    );
    Ok(result(
        SceneName::TaylorGreen,
        rows,
        vec![(png, "Kinetic energy against the analytical decay".into())],
        about,
    ))
}

/// The wave flume's gauges.
pub fn wave_flume(opts: &ValidateOptions) -> Result<SceneResult, String> {
    use wave_flume::{analyse, linear_k, stokes_second_amplitude, wavelength, H, T};
    let s = wave_flume::setup(&opts.cases_dir, true, opts.variant)?;
    let r = wave_flume::run(&s)?;
    let (gauges, pairs) = analyse(&r);
    let scene = "wave flume (wave_flume2d)";
    let biesel = "the piston's first-order Biesel stroke for H = 0.15 m (docs/theory.md section 12.6)";
    let mut rows = Vec::new();
    for p in &pairs {
        rows.push(
            row(
                scene,
                &format!(
                    "incident wave height, gauges {}-{} m (Goda & Suzuki)",
                    p.x.0, p.x.1
                ),
                format!("{:.4} m", p.incident_height),
                format!("{H} m"),
                biesel,
            )
            .error(relative(p.incident_height, H))
            .target("within 10 %", ((p.incident_height - H) / H).abs() <= 0.10),
        );
    }
    for p in &pairs {
        rows.push(
            row(
                scene,
                &format!("reflection coefficient, gauges {}-{} m", p.x.0, p.x.1),
                format!("{:.3}", p.reflection),
                "0".into(),
                "a fully absorbing far end",
            )
            .error(format!("{:.3}", p.reflection))
            .target("< 0.1", p.reflection < 0.1),
        );
    }
    for g in gauges.iter().take(5) {
        rows.push(
            row(
                scene,
                &format!("wave period at x = {} m (up-crossings)", g.x),
                format!("{:.4} s", g.period),
                format!("{T} s"),
                "the piston's period",
            )
            .error(relative(g.period, T))
            .target("within 1 %", ((g.period - T) / T).abs() < 0.01),
        );
    }
    let l_lin = std::f64::consts::TAU / linear_k();
    for (a, b) in [(1, 3), (1, 4)] {
        let l = wavelength(&gauges, a, b);
        rows.push(
            row(
                scene,
                &format!(
                    "wavelength from the phase between {} and {} m",
                    gauges[a].x, gauges[b].x
                ),
                format!("{l:.3} m"),
                format!("{l_lin:.4} m"),
                "linear dispersion, `omega^2 = g k tanh kd` (docs/theory.md section 12.5)",
            )
            .error(relative(l, l_lin)),
        );
    }
    let a2 = stokes_second_amplitude(H);
    let g6 = &gauges[3];
    rows.push(
        row(scene, "second-harmonic amplitude at x = 6 m", format!("{:.2} mm", 1e3 * g6.second.abs()), format!("{:.2} mm", 1e3 * a2), "second-order Stokes theory for H = 0.15 m (docs/theory.md section 12.7); a piston also makes free second harmonics, which this does not separate")
            .error(relative(g6.second.abs(), a2)),
    );
    let points = |g: usize| r.times.iter().copied().zip(r.series[g].iter().copied()).collect();
    let png = plot(
        opts.plot_dir.join("wave-flume-eta.png"),
        &LinePlot {
            title: "Wave flume: free-surface height at the gauges".into(),
            x_label: "t (s)".into(),
            y_label: "z of the surface (m)".into(),
            log_y: false,
            series: vec![
                Series {
                    label: "x = 2 m".into(),
                    points: points(0),
                },
                Series {
                    label: "x = 6 m".into(),
                    points: points(3),
                },
            ],
            reference: Some((wave_flume::D + H / 2.0, "d + H/2 (target crest)".into())),
        },
    )?;
    let about = format!(
        "`cases/wave_flume2d.ron`: a 12 m flume, depth 0.66 m, `dp = {} m`, a piston wavemaker with the Biesel stroke for H = 0.15 m and T = 2 s (wavelength 4.52 m), a damping zone over 7.5-12 m, run for 20 s (10 periods); the figures are over 12-20 s. The undamped control (the same run without the damping zone) is the ignored test `undamped_flume_reflects` (docs/cases.md).",
        s.case().dp
    );
    Ok(result(
        SceneName::WaveFlume,
        rows,
        vec![(png, "Elevation at 2 m and 6 m".into())],
        about,
    ))
}

/// A plot's path relative to the report's folder (plain path when it is not under it).
pub fn link(report: &Path, plot: &Path) -> String {
    let base = report.parent().unwrap_or(Path::new(""));
    plot.strip_prefix(base)
        .map(|p| p.display().to_string())
        .unwrap_or_else(|_| plot.display().to_string())
}
