//! Runs a case to its end time, writing output at every interval.

use crate::output::{OutputError, OutputWriter, ProbeWriter};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use sph_solver::case::ProbeSettings;
use sph_solver::probe::probe_columns;
use sph_solver::{build_simulation, Setup, Simulation, SolverError};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// How to run.
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// Output folder.
    pub out_dir: PathBuf,
    /// Show a progress bar (on a terminal).
    pub progress: bool,
    /// Set from outside (Ctrl-C) to stop cleanly after the current step.
    pub stop: Option<Arc<AtomicBool>>,
}

/// What a finished run did.
#[derive(Clone, Debug)]
pub struct RunSummary {
    /// Steps taken.
    pub steps: u64,
    /// Simulated time reached (s).
    pub time: f64,
    /// Output files written.
    pub outputs: usize,
    /// Rows written to `probes.csv` (0 when the case has no probes).
    pub probe_rows: usize,
    /// Wall-clock seconds.
    pub wall_seconds: f64,
    /// Fluid particle-steps per wall second.
    pub particle_steps_per_second: f64,
    /// True when stopped early on request.
    pub interrupted: bool,
    /// Fluid particles excluded for leaving the domain.
    pub excluded_domain: usize,
    /// Fluid particles excluded for leaving the density limits.
    pub excluded_density: usize,
}

/// A run that did not finish.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The solver stopped (blow-up, collapse of the time step, ...). The outputs written before
    /// stay valid.
    #[error("{source}; the {outputs} outputs written before stay valid in {dir}")]
    Solver {
        /// The solver's diagnosis.
        source: SolverError,
        /// Outputs written.
        outputs: usize,
        /// The output folder.
        dir: String,
    },
    /// Output could not be written.
    #[error(transparent)]
    Output(#[from] OutputError),
}

/// Runs `setup` from t = 0 to its end time.
pub fn run(setup: &Setup, opts: &RunOptions) -> Result<RunSummary, RunError> {
    let dir = opts.out_dir.display().to_string();
    let mut sim = build_simulation(setup).map_err(|source| RunError::Solver {
        source,
        outputs: 0,
        dir: dir.clone(),
    })?;
    run_simulation(sim.as_mut(), setup, opts)
}

/// Runs an already built simulation to the case's end time.
///
/// The loop runs on a rayon worker thread, so the solver's parallel loops are spawned from inside
/// the pool (no cross-thread injection per loop, and no allocation by rayon's injector queue).
pub fn run_simulation(
    sim: &mut dyn Simulation,
    setup: &Setup,
    opts: &RunOptions,
) -> Result<RunSummary, RunError> {
    rayon::scope(|_| run_loop(sim, setup, opts))
}

fn run_loop(sim: &mut dyn Simulation, setup: &Setup, opts: &RunOptions) -> Result<RunSummary, RunError> {
    let t = setup.case.time;
    let mut out = OutputWriter::create(&opts.out_dir, &setup.case.name)?;
    let dir = opts.out_dir.display().to_string();
    out.write(&sim.snapshot(), &sim.diagnostics())?;
    let mut probes = ProbeOutput::start(setup, &opts.out_dir, &*sim)?;
    let bar = progress_bar(opts.progress, t.end);
    let start = Instant::now();
    let mut next_output = t.output_interval;
    let mut steps = 0u64;
    let mut particle_steps = 0f64;
    let mut last_draw = Instant::now();
    let mut interrupted = false;
    let mut last_output_time = sim.time();
    // a step shorter than this fraction of the interval counts as landing on the output time
    let eps = 1e-9 * t.output_interval;
    while sim.time() < t.end - eps {
        let report = match sim.step() {
            Ok(r) => r,
            Err(source) => {
                bar.abandon();
                return Err(RunError::Solver {
                    source,
                    outputs: out.count(),
                    dir,
                });
            }
        };
        steps += 1;
        particle_steps += sim.active_fluid() as f64;
        if report.time >= next_output - eps {
            out.write(&sim.snapshot(), &sim.diagnostics())?;
            last_output_time = report.time;
            while next_output <= report.time + eps {
                next_output += t.output_interval;
            }
        }
        if let Some(p) = probes.as_mut() {
            p.after_step(&*sim, report.time)?;
        }
        if last_draw.elapsed().as_millis() >= 200 {
            last_draw = Instant::now();
            let secs = start.elapsed().as_secs_f64().max(1e-9);
            bar.set_position((report.time.min(t.end) * 1e6) as u64);
            bar.set_message(format!(
                "t = {:.4} s  step {}  dt = {:.2e} s  {:.0} steps/s",
                report.time,
                report.step,
                report.dt,
                steps as f64 / secs
            ));
        }
        if opts.stop.as_ref().is_some_and(|s| s.load(Ordering::SeqCst)) {
            interrupted = true;
            break;
        }
    }
    if sim.time() != last_output_time {
        out.write(&sim.snapshot(), &sim.diagnostics())?;
    }
    bar.finish_and_clear();
    let secs = start.elapsed().as_secs_f64();
    let last = sim.diagnostics();
    Ok(RunSummary {
        excluded_domain: last.excluded_domain,
        excluded_density: last.excluded_density,
        steps,
        time: sim.time(),
        outputs: out.count(),
        probe_rows: probes.as_ref().map_or(0, |p| p.writer.rows()),
        wall_seconds: secs,
        particle_steps_per_second: particle_steps / secs.max(1e-9),
        interrupted,
    })
}

/// The probes of a run: their settings, `probes.csv`, the next sample time and the reused buffer of
/// values.
struct ProbeOutput<'a> {
    settings: &'a ProbeSettings,
    writer: ProbeWriter,
    next: f64,
    values: Vec<Option<f64>>,
}

impl<'a> ProbeOutput<'a> {
    /// Creates `probes.csv` and writes the row of the initial state; `None` without probes.
    fn start(setup: &'a Setup, dir: &Path, sim: &dyn Simulation) -> Result<Option<Self>, OutputError> {
        let Some(settings) = setup.case.probes.as_ref() else {
            return Ok(None);
        };
        let mut p = Self {
            settings,
            writer: ProbeWriter::create(dir, &probe_columns(settings, setup.dim))?,
            next: settings.interval,
            values: Vec::new(),
        };
        p.sample(sim)?;
        Ok(Some(p))
    }

    /// Writes a row after the first step that reaches each multiple of the interval (as the VTU
    /// outputs: steps are not shortened to land on it, the row gives the step's time).
    fn after_step(&mut self, sim: &dyn Simulation, time: f64) -> Result<(), OutputError> {
        let interval = self.settings.interval;
        let eps = 1e-9 * interval;
        if time >= self.next - eps {
            self.sample(sim)?;
            while self.next <= time + eps {
                self.next += interval;
            }
        }
        Ok(())
    }

    fn sample(&mut self, sim: &dyn Simulation) -> Result<(), OutputError> {
        sim.sample_probes(self.settings, &mut self.values);
        self.writer.write(sim.time(), &self.values)
    }
}

fn progress_bar(show: bool, end: f64) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(
        Some((end * 1e6) as u64),
        if show {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    if let Ok(style) =
        ProgressStyle::with_template("{bar:30} {percent:>3}% {msg} [{elapsed_precise}, ETA {eta_precise}]")
    {
        bar.set_style(style);
    }
    bar
}
