//! What a run starts from: a fresh case, or a run folder read back for its resume.

use super::RunArgs;
use crate::limits::load_case_with;
use sph_run::checkpoint::{Checkpoint, Manifest, MANIFEST_FILE};
use sph_run::run_folder::RunFolder;
use sph_solver::{build_simulation_from, Setup, Simulation};
use std::path::{Path, PathBuf};

/// What a run starts from: the case, its solver (built once, from the particles taken out of the
/// case, and checked), its manifest, the checkpoint of a resume, the locked folder.
pub type Prepared = (
    sph_solver::Setup,
    Box<dyn Simulation>,
    Manifest,
    Option<Checkpoint>,
    RunFolder,
);

/// Builds the solver from the particles taken out of `setup` and checks the run as `sph check`
/// would ([`sph_run::check_built`]).
fn build_checked(setup: &mut Setup, checkpoint_every: Option<f64>) -> Result<Box<dyn Simulation>, String> {
    let particles = setup.take_particles();
    let mut sim = build_simulation_from(setup, particles).map_err(|e| e.to_string())?;
    sph_run::check_built(setup, sim.as_mut(), checkpoint_every).map_err(|e| e.to_string())?;
    Ok(sim)
}

/// A resume: the folder locked first, then read back and checked (nothing in it is changed yet).
pub fn resume(args: &RunArgs, dir: &Path) -> Result<Prepared, String> {
    // a folder without a manifest is no run folder: say so without creating the lock file there
    if !dir.join(MANIFEST_FILE).is_file() {
        Manifest::read(dir).map_err(|e| e.to_string())?;
    }
    let folder = RunFolder::lock(dir, false).map_err(|e| e.to_string())?;
    let changes = sph_run::resume::ResumeChanges {
        end: args.end,
        max_particles: args.limits.max_particles,
        max_steps: args.limits.max_steps,
    };
    let r = sph_run::resume::prepare(dir, args.case.as_deref(), changes).map_err(|e| e.to_string())?;
    let mut manifest = r.manifest;
    if args.checkpoint_every.is_some() {
        manifest.checkpoint_every = args.checkpoint_every;
    }
    let mut setup = r.setup;
    let sim = build_checked(&mut setup, manifest.checkpoint_every)?;
    eprintln!(
        "resuming {} from t = {:.6} s ({} outputs so far) with the case {}",
        dir.display(),
        r.checkpoint.run.time,
        r.checkpoint.run.series.len(),
        r.case_path.display()
    );
    Ok((setup, sim, manifest, Some(r.checkpoint), folder))
}

/// A fresh run: the case loaded and checked in full before the output folder is touched; then
/// the folder locked and claimed (an earlier run in it refused, or removed with --overwrite).
pub fn fresh(args: &RunArgs) -> Result<Prepared, String> {
    // clap requires the case without --resume
    let Some(case) = args.case.as_deref() else {
        return Err("give a case file, or --resume DIR".into());
    };
    let precision = args.precision.map(|p| p.0);
    let (text, mut setup) = load_case_with(case, &args.limits, args.end, precision)?;
    let sim = build_checked(&mut setup, args.checkpoint_every)?;
    let mut manifest = Manifest::new(
        case,
        &text,
        &setup.case().name,
        setup.case().time.end,
        args.checkpoint_every,
    );
    manifest.precision = precision;
    let out_dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&setup.case().name));
    let folder = RunFolder::lock(&out_dir, true).map_err(|e| e.to_string())?;
    let removed = folder
        .claim_fresh(&setup.case().name, &[case], args.overwrite)
        .map_err(|e| e.to_string())?;
    if removed > 0 {
        eprintln!(
            "--overwrite: removed the {removed} files of the earlier run in {}",
            out_dir.display()
        );
    }
    Ok((setup, sim, manifest, None, folder))
}
