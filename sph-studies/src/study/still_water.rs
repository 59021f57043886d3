//! Still water held for a long time, once per density diffusion scheme.
//!
//! Each scheme runs the same case (the bundled `cases/still_water2d.ron` unless told otherwise),
//! with only `ddt.scheme` changed (its default `delta` and near-wall policy). Every
//! `sample_interval` the run records, over the active fluid particles:
//! - the largest and the RMS speed (the fluid should be at rest: every speed is spurious);
//! - the RMS of the pressure error `p_a - rho0 g (H - z_a)`, relative to `rho0 g H`, where `H`
//!   is the initial fill height (the top of the fluid box);
//! - the pressure error of the bottom fluid layer (`z_a < dp`), mean over the layer, relative to
//!   `rho0 g H`;
//! - the shift of the fluid's centroid height since the start, in units of `dp` (a density drift
//!   that compresses or expands the column shows here).
//!
//! Data files, one set per scheme, in the output folder: `series-<scheme>.csv` (the samples)
//! and `final-<scheme>.csv` (positions, velocities, pressures and pressure errors at the end),
//! then [`render`] turns them into the plots and the markdown report.

use rayon::prelude::*;
use sph_plot::{write_field_plot, write_line_plot, FieldPlot, LinePlot, Series};
use sph_solver::case::{prepare, read_case, DdtScheme, DdtSettings};
use sph_solver::{build_simulation, Setup, Snapshot, KIND_FLUID};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What to run.
#[derive(Clone, Debug)]
pub struct StillWaterOptions {
    /// The case file.
    pub case: PathBuf,
    /// End time (s), instead of the case's.
    pub end: Option<f64>,
    /// Particle spacing (m), instead of the case's.
    pub dp: Option<f64>,
    /// The precision of the arithmetic, instead of the case's.
    pub precision: Option<sph_solver::case::Precision>,
    /// Time between samples (s).
    pub sample_interval: f64,
    /// The schemes, in order.
    pub schemes: Vec<DdtScheme>,
    /// Folder of the data files and plots.
    pub out_dir: PathBuf,
    /// The markdown report to write (its plots are linked relative to it).
    pub report: Option<PathBuf>,
    /// The command line that reproduces the study, quoted in the report.
    pub command: String,
}

/// One sample of the still-water metrics.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Simulated time (s).
    pub time: f64,
    /// Largest fluid speed (m/s).
    pub max_speed: f64,
    /// RMS fluid speed (m/s).
    pub rms_speed: f64,
    /// RMS of `p_a - rho0 g (H - z_a)` over the fluid, relative to `rho0 g H`.
    pub rms_pressure_error: f64,
    /// Mean of `p_a - rho0 g (H - z_a)` over the bottom fluid layer, relative to `rho0 g H`.
    pub bottom_pressure_error: f64,
    /// Centroid height minus its initial value, in `dp`.
    pub centroid_shift: f64,
}

/// The scene's constants the metrics need.
#[derive(Clone, Copy, Debug)]
pub struct Scene {
    /// Fill height `H` (m).
    pub fill: f64,
    /// `rho0` (kg/m^3).
    pub rho0: f64,
    /// `|g|` (m/s^2).
    pub g: f64,
    /// `dp` (m).
    pub dp: f64,
    /// Initial centroid height (m).
    pub centroid0: f64,
}

impl Scene {
    fn of(setup: &Setup) -> Result<Self, String> {
        let dim = setup.dim();
        let fill = setup
            .case()
            .geometry
            .fluid
            .iter()
            .map(|b| b.max[dim - 1])
            .fold(f64::NEG_INFINITY, f64::max);
        if !fill.is_finite() {
            return Err("the case has no fluid box".into());
        }
        let n = setup.particles().fluid_pos.len() as f64;
        let centroid0 = setup
            .particles()
            .fluid_pos
            .iter()
            .map(|p| p[dim - 1])
            .sum::<f64>()
            / n;
        Ok(Self {
            fill,
            rho0: setup.case().rho0,
            g: setup.g_down(),
            dp: setup.case().dp,
            centroid0,
        })
    }

    /// `p - rho0 g (H - z)` (Pa).
    pub fn pressure_error(&self, p: f64, z: f64) -> f64 {
        p - self.rho0 * self.g * (self.fill - z)
    }

    /// The metrics of one snapshot (`vertical` is the index of the vertical axis).
    pub fn sample(&self, s: &Snapshot, vertical: usize) -> Sample {
        let scale = self.rho0 * self.g * self.fill;
        let (mut n, mut max_v, mut v2, mut e2, mut zsum) = (0usize, 0f64, 0f64, 0f64, 0f64);
        let (mut nb, mut eb) = (0usize, 0f64);
        for i in 0..s.pos.len() {
            if s.kind[i] != KIND_FLUID {
                continue;
            }
            let z = s.pos[i][vertical];
            let speed2 = s.vel[i].iter().map(|v| v * v).sum::<f64>();
            let e = self.pressure_error(s.press[i], z);
            n += 1;
            max_v = max_v.max(speed2.sqrt());
            v2 += speed2;
            e2 += e * e;
            zsum += z;
            if z < self.dp {
                nb += 1;
                eb += e;
            }
        }
        let nf = n.max(1) as f64;
        Sample {
            time: s.time,
            max_speed: max_v,
            rms_speed: (v2 / nf).sqrt(),
            rms_pressure_error: (e2 / nf).sqrt() / scale,
            bottom_pressure_error: if nb > 0 { eb / nb as f64 / scale } else { f64::NAN },
            centroid_shift: (zsum / nf - self.centroid0) / self.dp,
        }
    }
}

/// How one scheme's run went.
#[derive(Clone, Debug)]
pub struct SchemeRun {
    /// The scheme.
    pub scheme: DdtScheme,
    /// The samples, the first at t = 0.
    pub samples: Vec<Sample>,
    /// Steps taken.
    pub steps: u64,
    /// Wall seconds (runs share the machine: compare with care).
    pub wall_seconds: f64,
    /// Fluid particles excluded during the run.
    pub excluded: usize,
    /// The solver's diagnosis if the run stopped early.
    pub failure: Option<String>,
}

/// Lower-case file stem of a scheme.
pub fn stem(scheme: DdtScheme) -> String {
    format!("{scheme:?}").to_lowercase()
}

/// The case with the study's overrides.
pub fn study_setup(opts: &StillWaterOptions, scheme: DdtScheme) -> Result<Setup, String> {
    let file = opts.case.display().to_string();
    let src = std::fs::read_to_string(&opts.case).map_err(|e| format!("{file}: {e}"))?;
    let name = opts
        .case
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut case = read_case(&src, &file, &name).map_err(|e| e.to_string())?;
    if let Some(end) = opts.end {
        case.time.end = end;
    }
    if let Some(dp) = opts.dp {
        case.dp = dp;
    }
    if let Some(p) = opts.precision {
        case.precision = p;
    }
    case.ddt = DdtSettings {
        scheme,
        ..DdtSettings::default()
    };
    prepare(case, &src, &file).map_err(|e| e.to_string())
}

/// Runs one scheme, writing its data files.
pub fn run_scheme(opts: &StillWaterOptions, scheme: DdtScheme) -> Result<SchemeRun, String> {
    let setup = study_setup(opts, scheme)?;
    let scene = Scene::of(&setup)?;
    let vertical = setup.dim() - 1;
    let first = sph_run::check(&setup).map_err(|e| e.to_string())?.dt_estimate;
    if opts.sample_interval < first {
        return Err(format!(
            "--sample {:?} s is shorter than the first time step ({first:.4e} s): every step would be a sample; give at least one step",
            opts.sample_interval
        ));
    }
    let mut sim = build_simulation(&setup).map_err(|e| e.to_string())?;
    let end = setup.case().time.end;
    let eps = 1e-9 * opts.sample_interval.min(end);
    let start = Instant::now();
    let mut samples = vec![scene.sample(&sim.snapshot(), vertical)];
    let mut next = sph_run::schedule::Every::after(opts.sample_interval, sim.time());
    let mut steps = 0;
    let mut failure = None;
    let mut last = sim.snapshot();
    while sim.time() < end - eps {
        match sim.step() {
            Ok(r) => {
                steps += 1;
                if next.due(r.time) {
                    last = sim.snapshot();
                    samples.push(scene.sample(&last, vertical));
                    next.pass(r.time);
                }
            }
            Err(e) => {
                failure = Some(e.to_string());
                break;
            }
        }
    }
    if failure.is_none() && samples.last().map(|s| s.time) != Some(sim.time()) {
        last = sim.snapshot();
        samples.push(scene.sample(&last, vertical));
    }
    let d = sim.diagnostics();
    let run = SchemeRun {
        scheme,
        samples,
        steps,
        wall_seconds: start.elapsed().as_secs_f64(),
        excluded: d.excluded_domain + d.excluded_density,
        failure,
    };
    write_series(&opts.out_dir, &run)?;
    write_final(&opts.out_dir, scheme, &last, &scene, vertical)?;
    Ok(run)
}

fn csv_error(path: &Path, e: impl std::fmt::Display) -> String {
    format!("{}: {e}", path.display())
}

fn write_series(dir: &Path, run: &SchemeRun) -> Result<(), String> {
    let path = dir.join(format!("series-{}.csv", stem(run.scheme)));
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "time",
        "max_speed",
        "rms_speed",
        "rms_pressure_error",
        "bottom_pressure_error",
        "centroid_shift_dp",
    ])
    .map_err(|e| csv_error(&path, e))?;
    for s in &run.samples {
        w.write_record(
            [
                s.time,
                s.max_speed,
                s.rms_speed,
                s.rms_pressure_error,
                s.bottom_pressure_error,
                s.centroid_shift,
            ]
            .map(|x| format!("{x:e}")),
        )
        .map_err(|e| csv_error(&path, e))?;
    }
    let mut bytes = w.into_inner().map_err(|e| csv_error(&path, e))?;
    // the run's own facts, as comment lines after the data
    let _ = writeln!(
        Meta(&mut bytes),
        "# steps {} wall_seconds {:.3} excluded {} failure {}",
        run.steps,
        run.wall_seconds,
        run.excluded,
        run.failure.as_deref().unwrap_or("none").replace('\n', " ")
    );
    sph_atomic_write::write_atomic(&path, &bytes).map_err(|e| csv_error(&path, e))
}

struct Meta<'a>(&'a mut Vec<u8>);
impl std::fmt::Write for Meta<'_> {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        self.0.extend_from_slice(s.as_bytes());
        Ok(())
    }
}

fn write_final(
    dir: &Path,
    scheme: DdtScheme,
    s: &Snapshot,
    scene: &Scene,
    vertical: usize,
) -> Result<(), String> {
    let path = dir.join(format!("final-{}.csv", stem(scheme)));
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(["x", "z", "u", "w", "p", "p_error", "wall"])
        .map_err(|e| csv_error(&path, e))?;
    for i in 0..s.pos.len() {
        let z = s.pos[i][vertical];
        w.write_record([
            format!("{:e}", s.pos[i][0]),
            format!("{z:e}"),
            format!("{:e}", s.vel[i][0]),
            format!("{:e}", s.vel[i][vertical]),
            format!("{:e}", s.press[i]),
            format!("{:e}", scene.pressure_error(s.press[i], z)),
            (s.kind[i] != KIND_FLUID).to_string(),
        ])
        .map_err(|e| csv_error(&path, e))?;
    }
    let bytes = w.into_inner().map_err(|e| csv_error(&path, e))?;
    sph_atomic_write::write_atomic(&path, &bytes).map_err(|e| csv_error(&path, e))
}

/// Runs every scheme (in parallel on the current rayon pool), then renders.
pub fn run_study(opts: &StillWaterOptions) -> Result<Vec<SchemeRun>, String> {
    std::fs::create_dir_all(&opts.out_dir).map_err(|e| csv_error(&opts.out_dir, e))?;
    // fail early on a bad case, before starting the runs
    study_setup(opts, DdtScheme::None)?;
    let runs: Vec<Result<SchemeRun, String>> = opts
        .schemes
        .par_iter()
        .map(|&scheme| {
            let r = run_scheme(opts, scheme);
            match &r {
                Ok(run) => eprintln!(
                    "{scheme:?}: t = {:.3} s, {} steps, {:.1} s{}",
                    run.samples.last().map_or(0.0, |s| s.time),
                    run.steps,
                    run.wall_seconds,
                    run.failure
                        .as_ref()
                        .map(|f| format!(", stopped: {f}"))
                        .unwrap_or_default()
                ),
                Err(e) => eprintln!("{scheme:?}: {e}"),
            }
            r
        })
        .collect();
    let runs = runs.into_iter().collect::<Result<Vec<_>, _>>()?;
    render(opts)?;
    Ok(runs)
}

/// One scheme's data files, read back.
struct Loaded {
    scheme: DdtScheme,
    samples: Vec<Sample>,
    meta: String,
    final_fluid: Vec<([f64; 2], f64, f64)>,
    final_walls: Vec<[f64; 2]>,
}

fn parse_f64(path: &Path, s: &str) -> Result<f64, String> {
    s.trim()
        .parse()
        .map_err(|e| csv_error(path, format!("{s:?}: {e}")))
}

fn load(dir: &Path, scheme: DdtScheme) -> Result<Loaded, String> {
    let path = dir.join(format!("series-{}.csv", stem(scheme)));
    let text = std::fs::read_to_string(&path).map_err(|e| csv_error(&path, e))?;
    let mut samples = Vec::new();
    let mut meta = String::new();
    for line in text.lines().skip(1) {
        if let Some(m) = line.strip_prefix("# ") {
            meta = m.to_string();
            continue;
        }
        let v = line
            .split(',')
            .map(|x| parse_f64(&path, x))
            .collect::<Result<Vec<_>, _>>()?;
        if v.len() != 6 {
            return Err(csv_error(&path, format!("expected 6 columns: {line}")));
        }
        samples.push(Sample {
            time: v[0],
            max_speed: v[1],
            rms_speed: v[2],
            rms_pressure_error: v[3],
            bottom_pressure_error: v[4],
            centroid_shift: v[5],
        });
    }
    let path = dir.join(format!("final-{}.csv", stem(scheme)));
    let text = std::fs::read_to_string(&path).map_err(|e| csv_error(&path, e))?;
    let (mut final_fluid, mut final_walls) = (Vec::new(), Vec::new());
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 7 {
            return Err(csv_error(&path, format!("expected 7 columns: {line}")));
        }
        let x = [parse_f64(&path, f[0])?, parse_f64(&path, f[1])?];
        if f[6] == "true" {
            final_walls.push(x);
        } else {
            let speed = parse_f64(&path, f[2])?.hypot(parse_f64(&path, f[3])?);
            final_fluid.push((x, speed, parse_f64(&path, f[5])?));
        }
    }
    Ok(Loaded {
        scheme,
        samples,
        meta,
        final_fluid,
        final_walls,
    })
}

fn meta_field<'a>(meta: &'a str, key: &str) -> &'a str {
    let mut it = meta.split(' ');
    while let Some(k) = it.next() {
        if k == key {
            if key == "failure" {
                return meta.split_once("failure ").map_or("", |(_, f)| f);
            }
            return it.next().unwrap_or("");
        }
    }
    ""
}

/// Turns the data files in `opts.out_dir` into PNG plots there and the markdown report.
pub fn render(opts: &StillWaterOptions) -> Result<(), String> {
    let dir = &opts.out_dir;
    let loaded = opts
        .schemes
        .iter()
        .map(|&s| load(dir, s))
        .collect::<Result<Vec<_>, _>>()?;
    let setup = study_setup(opts, DdtScheme::None)?;
    let scene = Scene::of(&setup)?;
    let sqrt_gh = (scene.g * scene.fill).sqrt();
    let size = (1000, 640);
    let plot_err = |e: sph_plot::PlotError| e.to_string();

    let line =
        |file: &str, title: &str, y: &str, log_y: bool, f: &dyn Fn(&Sample) -> f64| -> Result<(), String> {
            let series = loaded
                .iter()
                .map(|l| Series {
                    label: format!("{:?}", l.scheme),
                    // t = 0 is the exact initial state (errors at round-off): left out of the plots
                    points: l
                        .samples
                        .iter()
                        .filter(|s| s.time > 0.0)
                        .map(|s| (s.time, f(s)))
                        .collect(),
                })
                .collect();
            let plot = LinePlot {
                title: title.to_string(),
                x_label: "t (s)".into(),
                y_label: y.to_string(),
                log_y,
                series,
                reference: None,
            };
            write_line_plot(&dir.join(file), &plot, size).map_err(plot_err)
        };
    line(
        "max-speed.png",
        "Largest spurious speed",
        "max |v| / sqrt(gH)",
        true,
        &|s| s.max_speed / sqrt_gh,
    )?;
    line(
        "rms-speed.png",
        "RMS spurious speed",
        "RMS |v| / sqrt(gH)",
        true,
        &|s| s.rms_speed / sqrt_gh,
    )?;
    line(
        "pressure-error.png",
        "RMS pressure error against rho0 g (H - z)",
        "RMS error / (rho0 g H)",
        true,
        &|s| s.rms_pressure_error,
    )?;
    line(
        "bottom-pressure-error.png",
        "Pressure error of the bottom fluid layer (mean)",
        "error / (rho0 g H)",
        false,
        &|s| s.bottom_pressure_error,
    )?;
    line(
        "centroid-shift.png",
        "Height of the fluid's centroid since t = 0",
        "shift / dp",
        false,
        &|s| s.centroid_shift,
    )?;

    field_plots(dir, &loaded, &scene, sqrt_gh)?;
    if let Some(report) = &opts.report {
        let md = report_markdown(opts, &loaded, &scene, &setup, report)?;
        sph_atomic_write::write_atomic(report, md.as_bytes()).map_err(|e| csv_error(report, e))?;
    }
    Ok(())
}

/// The final speed and pressure-error fields of each scheme, on common colour ranges so that
/// the schemes compare at a glance.
fn field_plots(dir: &Path, loaded: &[Loaded], scene: &Scene, sqrt_gh: f64) -> Result<(), String> {
    let plot_err = |e: sph_plot::PlotError| e.to_string();
    let vmax = loaded
        .iter()
        .flat_map(|l| l.final_fluid.iter().map(|f| f.1))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
        / sqrt_gh;
    let emax = loaded
        .iter()
        .flat_map(|l| l.final_fluid.iter().map(|f| f.2.abs()))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
        / (scene.rho0 * scene.g * scene.fill);
    for l in loaded {
        let t = l.samples.last().map_or(0.0, |s| s.time);
        let points: Vec<[f64; 2]> = l.final_fluid.iter().map(|f| f.0).collect();
        let name = format!("{:?}", l.scheme);
        let speed = FieldPlot {
            title: format!("{name}: speed at t = {t:.1} s"),
            value_label: "|v| / sqrt(gH)".into(),
            points: points.clone(),
            values: l.final_fluid.iter().map(|f| f.1 / sqrt_gh).collect(),
            range: Some((0.0, vmax.max(1e-12))),
            background: l.final_walls.clone(),
            marker_size: scene.dp,
        };
        write_field_plot(
            &dir.join(format!("speed-{}.png", stem(l.scheme))),
            &speed,
            (640, 640),
        )
        .map_err(plot_err)?;
        let perr = FieldPlot {
            title: format!("{name}: pressure error at t = {t:.1} s"),
            value_label: "(p - rho0 g (H - z)) / (rho0 g H)".into(),
            points,
            values: l
                .final_fluid
                .iter()
                .map(|f| f.2 / (scene.rho0 * scene.g * scene.fill))
                .collect(),
            range: Some((-emax.max(1e-12), emax.max(1e-12))),
            background: l.final_walls.clone(),
            marker_size: scene.dp,
        };
        write_field_plot(
            &dir.join(format!("pressure-error-{}.png", stem(l.scheme))),
            &perr,
            (640, 640),
        )
        .map_err(plot_err)?;
    }
    Ok(())
}

fn relative(from: &Path, to: &Path) -> String {
    // plots live under the report's folder or beside it: a plain relative path when possible
    let base = from.parent().unwrap_or(Path::new(""));
    to.strip_prefix(base)
        .map(|p| p.display().to_string())
        .unwrap_or_else(|_| to.display().to_string())
}

fn report_markdown(
    opts: &StillWaterOptions,
    loaded: &[Loaded],
    scene: &Scene,
    setup: &Setup,
    report: &Path,
) -> Result<String, String> {
    let sqrt_gh = (scene.g * scene.fill).sqrt();
    let end = setup.case().time.end;
    let mut md = String::new();
    let w = &mut md;
    let _ = writeln!(w, "# Still water, every density diffusion scheme\n");
    let _ = writeln!(
        w,
        "Generated by `{}` (do not edit by hand; rerun the command).\n",
        opts.command
    );
    let _ = writeln!(
        w,
        "Case `{}`: {} fluid and {} wall particles, H = {} m, dp = {} m (H/dp = {:.0}), c0 = {:.2} m/s, \
         h = {:.4} m, {} walls, {:?} kernel, viscosity {:?}, {:?} precision, end t = {end} s \
         (t sqrt(g/H) = {:.0}). \
         Each scheme with its default delta and near-wall policy. Samples every {:.4} s.\n",
        opts.case.display(),
        setup.particles().fluid_pos.len(),
        setup.particles().wall_pos.len(),
        scene.fill,
        scene.dp,
        scene.fill / scene.dp,
        setup.c0(),
        setup.h(),
        format!("{:?}", setup.case().boundary).to_uppercase(),
        setup.case().kernel,
        setup.case().viscosity,
        setup.case().precision,
        end * (scene.g / scene.fill).sqrt(),
        opts.sample_interval
    );
    let _ = writeln!(
        w,
        "Speeds are relative to sqrt(g H) = {sqrt_gh:.3} m/s, pressure errors to rho0 g H = {:.1} Pa. \
         \"Last 10 %\" is the mean over the samples of the last tenth of the run.\n",
        scene.rho0 * scene.g * scene.fill
    );
    let _ = writeln!(
        w,
        "| scheme | reached t (s) | steps | max speed, end | max speed, largest | RMS speed, last 10 % | RMS p error, last 10 % | bottom p error, last 10 % | centroid shift, end (dp) | excluded | wall s | stopped |"
    );
    let _ = writeln!(w, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    for l in loaded {
        let last = l.samples.last().copied().unwrap_or_default();
        let t_end = last.time;
        let tail: Vec<&Sample> = l.samples.iter().filter(|s| s.time >= 0.9 * t_end).collect();
        let mean =
            |f: &dyn Fn(&Sample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / tail.len().max(1) as f64;
        let largest = l.samples.iter().map(|s| s.max_speed).fold(0.0, f64::max);
        let _ = writeln!(
            w,
            "| {:?} | {:.2} | {} | {:.2e} | {:.2e} | {:.2e} | {:.3} % | {:+.3} % | {:+.3} | {} | {} | {} |",
            l.scheme,
            t_end,
            meta_field(&l.meta, "steps"),
            last.max_speed / sqrt_gh,
            largest / sqrt_gh,
            mean(&|s| s.rms_speed) / sqrt_gh,
            100.0 * mean(&|s| s.rms_pressure_error),
            100.0 * mean(&|s| s.bottom_pressure_error),
            last.centroid_shift,
            meta_field(&l.meta, "excluded"),
            meta_field(&l.meta, "wall_seconds"),
            meta_field(&l.meta, "failure"),
        );
    }
    let _ = writeln!(w, "\nWall seconds: the schemes ran side by side on a shared machine; the cost per step is measured by the benchmark in docs/performance.md, not here.\n");
    let _ = writeln!(w, "## Over time\n");
    for (file, what) in [
        ("max-speed.png", "largest spurious speed"),
        ("rms-speed.png", "RMS spurious speed"),
        ("pressure-error.png", "RMS pressure error"),
        ("bottom-pressure-error.png", "bottom-layer pressure error"),
        ("centroid-shift.png", "centroid height"),
    ] {
        let _ = writeln!(w, "![{what}]({})\n", relative(report, &opts.out_dir.join(file)));
    }
    let _ = writeln!(w, "## Fields at the end (common colour ranges)\n");
    let _ = writeln!(w, "| scheme | speed | pressure error |");
    let _ = writeln!(w, "|---|---|---|");
    for l in loaded {
        let s = stem(l.scheme);
        let _ = writeln!(
            w,
            "| {:?} | ![speed]({}) | ![pressure error]({}) |",
            l.scheme,
            relative(report, &opts.out_dir.join(format!("speed-{s}.png"))),
            relative(report, &opts.out_dir.join(format!("pressure-error-{s}.png")))
        );
    }
    Ok(md)
}
