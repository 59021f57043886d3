//! `sph run --resume DIR`: reading a run folder back into a case and a checkpoint, refusing
//! anything that does not match, before any file is touched.

use crate::checkpoint::{read_checkpoint, Checkpoint, Manifest, ResumeError, CHECKPOINT_FILE, MANIFEST_FILE};
use sph_solver::{parse_case, Setup};
use std::path::{Path, PathBuf};

/// A run folder read back, ready for [`crate::runner::resume`].
pub struct Resumable {
    /// The case, rebuilt from the case file (its end time and name from the manifest).
    pub setup: Setup,
    /// The run's manifest.
    pub manifest: Manifest,
    /// The checkpoint.
    pub checkpoint: Checkpoint,
    /// The case file that was read.
    pub case_path: PathBuf,
}

/// Reads `DIR/run.ron` and `DIR/checkpoint.bin`, finds the case file (`case` when given, else the
/// manifest's canonical path, else its path as given), checks that its text is the one the run
/// started with, and rebuilds the case with the manifest's end time. Errors name the file.
pub fn prepare(dir: &Path, case: Option<&Path>) -> Result<Resumable, ResumeError> {
    let manifest = Manifest::read(dir)?;
    let checkpoint = read_checkpoint(dir)?;
    if checkpoint.run.case_hash != manifest.hash() {
        return Err(ResumeError::File {
            path: dir.join(CHECKPOINT_FILE).display().to_string(),
            message: format!(
                "belongs to another run than {} (a different case hash)",
                dir.join(MANIFEST_FILE).display()
            ),
        });
    }
    let Some(case_path) = manifest.locate_case(case) else {
        let (path, message) = match case {
            Some(p) => (p.display().to_string(), "not found".to_string()),
            None => (
                manifest.case.clone(),
                format!(
                    "the case file of this run is missing (nor at {}); give its path: \
                     sph run --resume {} CASE",
                    manifest.case_canonical,
                    dir.display()
                ),
            ),
        };
        return Err(ResumeError::File { path, message });
    };
    let text = std::fs::read_to_string(&case_path).map_err(|e| ResumeError::File {
        path: case_path.display().to_string(),
        message: e.to_string(),
    })?;
    manifest
        .check_case_text(&text)
        .map_err(|diff| ResumeError::File {
            path: case_path.display().to_string(),
            message: format!(
                "the case has changed since the run in {} started ({diff}); a run resumes only with \
             the case it started with (its text is in {})",
                dir.display(),
                dir.join(MANIFEST_FILE).display()
            ),
        })?;
    let file = case_path.display().to_string();
    let mut setup = parse_case(&text, &file, &manifest.name)?;
    setup.case.name = manifest.name.clone();
    setup.case.time.end = manifest.end;
    Ok(Resumable {
        setup,
        manifest,
        checkpoint,
        case_path,
    })
}
