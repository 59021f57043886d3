//! `run.ron`: what a run was started with, so `sph run --resume DIR` rebuilds the same
//! simulation and refuses a case that has changed.
//!
//! Written by every `sph run` at its start (and again by a resume, with its `--end` and
//! `--checkpoint-every`). Example:
//!
//! ```text
//! (
//!     format: 1,
//!     name: "dambreak2d_coarse",
//!     case: "cases/dambreak2d_coarse.ron",
//!     case_canonical: "/home/me/sph/cases/dambreak2d_coarse.ron",
//!     case_hash: "fnv1a64:5b0e1f6c0a9d3e21",
//!     end: 1.0,
//!     checkpoint_every: Some(0.1),
//!     case_text: r#"( ...the case file, verbatim... )"#,
//! )
//! ```

use super::{fnv1a64, ResumeError};
use crate::output::write_atomic;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The file name inside the output folder.
pub const MANIFEST_FILE: &str = "run.ron";

const FORMAT: u32 = 1;

/// The contents of `run.ron`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// Format version of this file.
    pub format: u32,
    /// The case's name: the output files are `NAME_NNNN.vtu`, `NAME.pvd`, `NAME_globals.csv`.
    pub name: String,
    /// The case path as given on the command line.
    pub case: String,
    /// The case path made absolute (symbolic links resolved) when the run started.
    pub case_canonical: String,
    /// `fnv1a64:` and the FNV-1a 64 hash of `case_text` in hexadecimal; `checkpoint.bin` holds the
    /// same hash.
    pub case_hash: String,
    /// The end time of the run (s): the case's, or `--end`.
    pub end: f64,
    /// Simulated time between checkpoints (s), `None` without `--checkpoint-every`.
    pub checkpoint_every: Option<f64>,
    /// The precision `--precision` asked for instead of the case's (`None`: the case's own),
    /// which a resume keeps.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub precision: Option<sph_solver::case::Precision>,
    /// The case file's text, verbatim.
    pub case_text: String,
}

impl Manifest {
    /// The manifest of a run of the case at `case` (as given) whose text is `case_text`.
    pub fn new(case: &Path, case_text: &str, name: &str, end: f64, checkpoint_every: Option<f64>) -> Self {
        let canonical = std::fs::canonicalize(case).unwrap_or_else(|_| case.to_path_buf());
        Self {
            format: FORMAT,
            name: name.to_string(),
            case: case.display().to_string(),
            case_canonical: canonical.display().to_string(),
            case_hash: hash_label(fnv1a64(case_text.as_bytes())),
            end,
            checkpoint_every,
            precision: None,
            case_text: case_text.to_string(),
        }
    }

    /// The FNV-1a 64 hash of the case text.
    pub fn hash(&self) -> u64 {
        fnv1a64(self.case_text.as_bytes())
    }

    /// The manifest as RON text (the case text as a raw string, so it reads as the file did).
    pub fn render(&self) -> String {
        let pretty = ron::ser::PrettyConfig::new().escape_strings(false);
        // serialising plain strings, numbers and an option cannot fail
        let mut text = ron::ser::to_string_pretty(self, pretty).unwrap_or_default();
        text.push('\n');
        text
    }

    /// Writes `DIR/run.ron` atomically.
    pub fn write(&self, dir: &Path) -> std::io::Result<()> {
        write_atomic(&dir.join(MANIFEST_FILE), self.render().as_bytes())
    }

    /// Reads and checks `DIR/run.ron`.
    pub fn read(dir: &Path) -> Result<Self, ResumeError> {
        let path = dir.join(MANIFEST_FILE);
        let err = |message: String| ResumeError::File {
            path: path.display().to_string(),
            message,
        };
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(err(format!(
                    "not found: {} is not the output folder of an `sph run`",
                    dir.display()
                )))
            }
            Err(e) => return Err(err(e.to_string())),
        };
        let m: Self = ron::from_str(&text).map_err(|e| err(format!("not a valid run manifest: {e}")))?;
        if m.format != FORMAT {
            return Err(err(format!(
                "manifest format {}, this build reads format {FORMAT}",
                m.format
            )));
        }
        if m.case_hash != hash_label(m.hash()) {
            return Err(err(
                "case_hash does not match case_text: the manifest was edited or damaged".into(),
            ));
        }
        Ok(m)
    }

    /// Where the case file is now: `given` if set, else the canonical path if it exists, else the
    /// path as given (relative to the current folder). `None` when none exists.
    pub fn locate_case(&self, given: Option<&Path>) -> Option<PathBuf> {
        if let Some(p) = given {
            return p.is_file().then(|| p.to_path_buf());
        }
        [&self.case_canonical, &self.case]
            .into_iter()
            .map(PathBuf::from)
            .find(|p| p.is_file())
    }

    /// `Ok` when `text` is the case text the run started with; otherwise the first line that
    /// differs, as `line N: was `...`, now `...``.
    pub fn check_case_text(&self, text: &str) -> Result<(), String> {
        if text == self.case_text {
            return Ok(());
        }
        let (mut old, mut new) = (self.case_text.lines(), text.lines());
        for n in 1.. {
            match (old.next(), new.next()) {
                (Some(a), Some(b)) if a == b => continue,
                (None, None) => break,
                (a, b) => {
                    let show = |l: Option<&str>| {
                        l.map_or_else(|| "(end of file)".to_string(), |l| format!("`{}`", l.trim()))
                    };
                    return Err(format!("line {n}: was {}, now {}", show(a), show(b)));
                }
            }
        }
        // the texts differ only in line endings or a final newline
        Err("the line endings or the final newline changed".into())
    }
}

fn hash_label(h: u64) -> String {
    format!("fnv1a64:{h:016x}")
}

#[cfg(test)]
mod tests {
    use super::*;

    const CASE: &str = "(\n    name: \"q\", // a \"quoted\" r#\"raw\"# comment\n    dp: 0.02,\n)\n";

    #[test]
    fn round_trips_through_ron_with_quotes_in_the_case() {
        let dir = std::env::temp_dir().join(format!("sph-manifest-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let m = Manifest::new(Path::new("cases/q.ron"), CASE, "q", 1.5, Some(0.25));
        m.write(&dir).unwrap();
        let text = std::fs::read_to_string(dir.join(MANIFEST_FILE)).unwrap();
        // the case text is stored verbatim on its own lines, not escaped into one line
        assert!(text.contains("    dp: 0.02,\n"), "{text}");
        assert_eq!(Manifest::read(&dir).unwrap(), m);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn refuses_an_edited_case_text() {
        let dir = std::env::temp_dir().join(format!("sph-manifest-edit-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        Manifest::new(Path::new("q.ron"), CASE, "q", 1.0, None)
            .write(&dir)
            .unwrap();
        let path = dir.join(MANIFEST_FILE);
        let text = std::fs::read_to_string(&path)
            .unwrap()
            .replace("dp: 0.02", "dp: 0.01");
        std::fs::write(&path, text).unwrap();
        let e = Manifest::read(&dir).unwrap_err().to_string();
        assert!(e.contains("run.ron") && e.contains("case_hash"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn names_the_first_changed_line() {
        let m = Manifest::new(Path::new("q.ron"), CASE, "q", 1.0, None);
        assert_eq!(m.check_case_text(CASE), Ok(()));
        let e = m.check_case_text(&CASE.replace("0.02", "0.03")).unwrap_err();
        assert_eq!(e, "line 3: was `dp: 0.02,`, now `dp: 0.03,`");
        let e = m.check_case_text(&CASE.replace("\n)\n", "\n")).unwrap_err();
        assert_eq!(e, "line 4: was `)`, now (end of file)");
        let e = m.check_case_text(CASE.trim_end()).unwrap_err();
        assert!(e.contains("final newline"), "{e}");
    }
}
