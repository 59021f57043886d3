//! `sph run`: a case run to its end time, or a run continued from its checkpoint.

mod prepare;
mod report;

use super::fail;
use crate::choices::PrecisionChoice;
use crate::limits::LimitArgs;
use crate::progress_bar::TimeBar;
use crate::threads::set_threads;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// Arguments of `sph run`.
#[derive(clap::Args)]
pub struct RunArgs {
    /// The case file (RON). With --resume: only when the case file has moved (its text must not
    /// have changed).
    #[arg(required_unless_present = "resume")]
    case: Option<PathBuf>,
    /// Output folder (default: out/NAME). A folder that holds an earlier run is refused (see
    /// --resume and --overwrite); other files in it are left alone.
    #[arg(long, conflicts_with = "resume")]
    out: Option<PathBuf>,
    /// Replace the earlier run in the output folder: delete all of its files (its VTU series, PVD,
    /// CSV files, checkpoint and run.ron) before writing. Other files in the folder are kept.
    #[arg(long, conflicts_with = "resume")]
    overwrite: bool,
    #[command(flatten)]
    limits: LimitArgs,
    /// Continue the run in this output folder from its checkpoint, appending to its outputs.
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,
    /// Write DIR/checkpoint.bin after the first step reaching each multiple of this simulated
    /// time (s), and at the end. Ctrl-C always writes one. With --resume: the run's own interval
    /// unless given.
    #[arg(long, value_name = "SECONDS")]
    checkpoint_every: Option<f64>,
    /// Number of threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// End time (s), instead of the case's (e.g. a case's long setting). With --resume: the run's
    /// own end time unless given (a later one extends a finished run).
    #[arg(long)]
    end: Option<f64>,
    /// The precision of the arithmetic, instead of the case's `precision` (a resume keeps the
    /// run's).
    #[arg(long, conflicts_with = "resume")]
    precision: Option<PrecisionChoice>,
    /// For testing stop and resume: stop as on Ctrl-C after the first step reaching this
    /// simulated time (s), writing a checkpoint.
    #[arg(long, hide = true, value_name = "SECONDS")]
    stop_at: Option<f64>,
}

fn positive(flag: &str, v: Option<f64>) -> Result<(), String> {
    match v {
        Some(x) if !(x > 0.0 && x.is_finite()) => {
            Err(format!("{flag} {x}: must be a positive time in seconds"))
        }
        _ => Ok(()),
    }
}

/// Runs (or resumes) the case; a signal stops it cleanly after the step in progress.
pub fn run(args: RunArgs) -> ExitCode {
    if let Err(e) = set_threads(args.threads)
        .and_then(|_| positive("--end", args.end))
        .and_then(|_| positive("--checkpoint-every", args.checkpoint_every))
        .and_then(|_| positive("--stop-at", args.stop_at))
    {
        return fail(&e);
    }
    // from here on a signal stops the run cleanly (a second one exits at once)
    let stop = Arc::new(AtomicBool::new(false));
    if let Err(e) = crate::signals::install(stop.clone()) {
        return fail(&e);
    }
    let prepared = match &args.resume {
        Some(dir) => prepare::resume(&args, dir),
        None => prepare::fresh(&args),
    };
    let (setup, mut sim, manifest, checkpoint, folder) = match prepared {
        Ok(p) => p,
        Err(e) => return fail(&e),
    };
    let out_dir = folder.dir().to_path_buf();
    let show_progress = !args.quiet && std::io::stderr().is_terminal();
    let opts = sph_run::RunOptions {
        out_dir: out_dir.clone(),
        progress: show_progress.then(|| Arc::new(TimeBar::new()) as Arc<dyn sph_run::Progress>),
        stop: Some(stop),
        manifest: Some(manifest),
        stop_at: args.stop_at,
    };
    eprintln!(
        "running {} ({} fluid, {} wall particles) to t = {} s into {} ({}, {})",
        setup.case().name,
        setup.fluid_count(),
        setup.wall_count(),
        setup.case().time.end,
        out_dir.display(),
        sph_solver::Isa::current().name(),
        match setup.case().precision {
            sph_solver::case::Precision::Double => "double precision",
            sph_solver::case::Precision::Single => "single precision",
        }
    );
    let result = match checkpoint {
        Some(c) => sph_run::runner::resume_built(&setup, sim, &opts, c),
        None => sph_run::run_simulation(sim.as_mut(), &setup, &opts),
    };
    // the folder stays locked until the run's files are all written
    drop(folder);
    match result {
        Ok(s) => {
            report::report(&s, &out_dir);
            ExitCode::SUCCESS
        }
        Err(e) => fail(&e.to_string()),
    }
}
