//! `sph check`: validate a case and print what a run of it would be.

use super::fail;
use crate::choices::PrecisionChoice;
use crate::limits::{load_case_with, LimitArgs};
use sph_run::run_folder::refuse_output_over_input;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `sph check`.
#[derive(clap::Args)]
pub struct CheckArgs {
    /// The case file (RON).
    case: PathBuf,
    /// Also write the wall particles' mDBC normals and ghost nodes to this VTU file, and the
    /// normals as line segments to FILE-ghosts.vtu beside it (for ParaView).
    #[arg(long, value_name = "FILE.vtu")]
    normals: Option<PathBuf>,
    #[command(flatten)]
    limits: LimitArgs,
    /// The precision of the arithmetic, instead of the case's `precision`.
    #[arg(long)]
    precision: Option<PrecisionChoice>,
}

/// Checks the case and prints its report (and writes the normals when asked).
pub fn check(args: CheckArgs) -> ExitCode {
    let CheckArgs {
        case,
        normals,
        limits,
        precision,
    } = args;
    if let Some(path) = &normals {
        let ghosts = sph_run::output::ghosts_path(path);
        for (flag, out) in [
            ("--normals", path.as_path()),
            ("--normals (its ghosts file)", ghosts.as_path()),
        ] {
            if let Err(e) = refuse_output_over_input(flag, out, &[&case]) {
                return fail(&e);
            }
        }
    }
    let setup = match load_case_with(&case, &limits, None, precision.map(|p| p.0)) {
        Ok((_, s)) => s,
        Err(e) => return fail(&e),
    };
    match sph_run::check(&setup) {
        Ok(r) => {
            print!("{}", r.render(&setup));
            if let Some(path) = normals {
                match sph_run::check::export_normals(&setup, &path) {
                    Ok(lines) => print!("{lines}"),
                    Err(e) => return fail(&format!("--normals: {e}")),
                }
            }
            ExitCode::SUCCESS
        }
        Err(e) => fail(&e.to_string()),
    }
}
