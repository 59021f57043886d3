//! `sph still-water`: still water held under every density diffusion scheme, compared.

use super::fail;
use crate::choices::{parse_schemes, PrecisionChoice};
use crate::threads::set_threads;
use sph_studies::study::still_water::{self, StillWaterOptions};
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `sph still-water`.
#[derive(clap::Args)]
pub struct StillWaterArgs {
    /// The case file (RON).
    #[arg(long, default_value = "cases/still_water2d.ron")]
    case: PathBuf,
    /// End time (s), instead of the case's.
    #[arg(long)]
    end: Option<f64>,
    /// Particle spacing (m), instead of the case's.
    #[arg(long)]
    dp: Option<f64>,
    /// The precision of the arithmetic, instead of the case's `precision`.
    #[arg(long)]
    precision: Option<PrecisionChoice>,
    /// Time between samples (s; default: end time / 300).
    #[arg(long)]
    sample: Option<f64>,
    /// Schemes (default: all), comma separated: none,molteni,fourtakas,fourtakasfull,ferrari,antuono,green.
    #[arg(long, value_delimiter = ',')]
    schemes: Vec<String>,
    /// Folder for the data files and plots.
    #[arg(long, default_value = "docs/still-water")]
    out: PathBuf,
    /// The markdown report.
    #[arg(long, default_value = "docs/still-water.md")]
    report: PathBuf,
    /// Only redraw the plots and the report from the data files already in the folder.
    #[arg(long)]
    render_only: bool,
    /// Number of threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

/// Runs the study (or only redraws it) and writes its report.
pub fn still_water(args: StillWaterArgs) -> ExitCode {
    if let Err(e) = set_threads(args.threads) {
        return fail(&e);
    }
    let schemes = match parse_schemes(&args.schemes) {
        Ok(s) => s,
        Err(e) => return fail(&e),
    };
    let end = match args.end {
        Some(e) if !(e > 0.0 && e.is_finite()) => return fail(&format!("--end {e}: must be positive")),
        Some(e) => e,
        None => match sph_solver::load_case(&args.case) {
            Ok(s) => s.case().time.end,
            Err(e) => return fail(&e.to_string()),
        },
    };
    let sample_interval = args.sample.unwrap_or(end / 300.0);
    if !(sample_interval > 0.0 && sample_interval.is_finite()) {
        return fail(&format!("--sample {sample_interval}: must be positive"));
    }
    let command = std::env::args()
        .skip(1)
        .fold(String::from("sph"), |acc, a| acc + " " + &a);
    let opts = StillWaterOptions {
        case: args.case,
        end: args.end,
        dp: args.dp,
        precision: args.precision.map(|p| p.0),
        sample_interval,
        schemes,
        out_dir: args.out,
        report: Some(args.report),
        command: command.replace(" --render-only", ""),
    };
    let result = if args.render_only {
        still_water::render(&opts).map(|_| ())
    } else {
        still_water::run_study(&opts).map(|_| ())
    };
    match result {
        Ok(()) => {
            eprintln!(
                "wrote {} and the plots in {}",
                opts.report
                    .as_ref()
                    .map_or(String::new(), |r| r.display().to_string()),
                opts.out_dir.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => fail(&e),
    }
}
