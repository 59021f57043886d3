//! `sph validate`: the validation scenes and their report (then, if asked, the trade study).

use super::tradeoff::{tradeoff_quoting, TradeoffArgs};
use super::{fail, quoted_command};
use crate::choices::{picked_or_all, PrecisionChoice, ValidateScene};
use crate::threads::set_threads;
use sph_solver::case::Precision;
use sph_studies::validate::scene::Variant;
use sph_studies::validate::{run_validation, SceneName, ValidateOptions};
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `sph validate`.
#[derive(clap::Args)]
pub struct ValidateArgs {
    /// The scenes to run (default: all), comma separated.
    #[arg(long, value_delimiter = ',', value_enum)]
    scenes: Vec<ValidateScene>,
    /// Divide every scene's particle spacing by this (1: the bundled resolutions).
    #[arg(long, default_value_t = 1.0)]
    refine: f64,
    /// The folder of the bundled cases.
    #[arg(long, default_value = "cases")]
    cases: PathBuf,
    /// The precision every scene runs in (default: double).
    #[arg(long, value_enum)]
    precision: Option<PrecisionChoice>,
    /// The markdown report (default: docs/validation.md; in single precision
    /// docs/validation-single.md).
    #[arg(long)]
    report: Option<PathBuf>,
    /// Folder for the plots (default: docs/validation; in single precision
    /// docs/validation-single).
    #[arg(long)]
    plots: Option<PathBuf>,
    /// A report whose value of each row is written beside this run's (default: in single
    /// precision, the double-precision report docs/validation.md; in double, none).
    #[arg(long)]
    beside: Option<PathBuf>,
    /// Number of threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Then run the trade study with its defaults (`sph tradeoff`: only the runs its CSVs
    /// lack) and rewrite docs/tradeoff.md: one command for both reports.
    #[arg(long)]
    with_tradeoff: bool,
}

/// Runs the scenes and writes the report; with `--with-tradeoff`, then the trade study.
pub fn validate(args: ValidateArgs) -> ExitCode {
    if let Err(e) = set_threads(args.threads) {
        return fail(&e);
    }
    let command = quoted_command("cargo run --release -p sph-cli --", "--with-tradeoff");
    let with_tradeoff = args.with_tradeoff;
    let precision = args.precision.map_or(Precision::Double, |p| p.0);
    let (report, plots, beside) = match precision {
        Precision::Double => ("docs/validation.md", "docs/validation", None),
        Precision::Single => (
            "docs/validation-single.md",
            "docs/validation-single",
            Some(PathBuf::from("docs/validation.md")),
        ),
    };
    let opts = ValidateOptions {
        cases_dir: args.cases,
        variant: Variant {
            refine: args.refine,
            precision,
        },
        scenes: picked_or_all(&args.scenes, |s| s.0, &SceneName::ALL),
        report: args.report.unwrap_or_else(|| PathBuf::from(report)),
        plot_dir: args.plots.unwrap_or_else(|| PathBuf::from(plots)),
        command,
        beside: args.beside.or(beside),
    };
    match run_validation(&opts) {
        Ok(results) => {
            let rows: Vec<_> = results.iter().flat_map(|r| &r.rows).collect();
            let missed = rows.iter().filter(|r| r.met == Some(false)).count();
            eprintln!(
                "wrote {} ({} rows, {missed} targets missed) and the plots in {}",
                opts.report.display(),
                rows.len(),
                opts.plot_dir.display()
            );
            if !with_tradeoff {
                return ExitCode::SUCCESS;
            }
            tradeoff_quoting(
                TradeoffArgs::defaults(opts.cases_dir.clone()),
                String::from("cargo run --release -p sph-cli -- tradeoff"),
            )
        }
        Err(e) => fail(&e),
    }
}
