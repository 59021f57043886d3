//! Output files: VTU per output time (binary or ASCII, and read back by [`read_vtu`]), the PVD series, the CSV of global quantities, the CSV of
//! the probes, and the wall normals that `sph check --normals` writes.

mod append;
mod ascii_array;
mod normals_vtu;
mod probes;
mod pvd;
mod vtu;
mod vtu_read;

pub use append::check_length;
pub use normals_vtu::{ghosts_path, render_ghosts_vtu, render_normals_vtu, write_normals_vtu};
pub use probes::ProbeWriter;
pub use pvd::render_pvd;
pub use sph_atomic_write::{write_atomic, write_atomic_with};
pub use vtu::{render_vtu, write_vtu, BINARY_BYTES_PER_PARTICLE};
pub use vtu_read::{read_vtu, VtuArray, VtuFile};

use sph_solver::case::VtuEncoding;
use sph_solver::{Diagnostics, Frame};
use std::path::{Path, PathBuf};

/// Why output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file could not be written.
    #[error("writing {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// The CSV writer failed.
    #[error("writing {path}: {source}")]
    Csv {
        /// The file.
        path: String,
        /// The error.
        source: csv::Error,
    },
    /// The request or the data cannot be written as asked (a missing folder, mismatched arrays).
    #[error("{0}")]
    Invalid(String),
}

/// The columns of `NAME_globals.csv`, in order.
pub const GLOBALS_COLUMNS: [&str; 11] = [
    "time",
    "step",
    "dt",
    "kinetic_energy",
    "total_mass",
    "max_speed",
    "front_x",
    "active",
    "excluded_domain",
    "excluded_density",
    "kernel_sum_ratio",
];

/// Checks that the globals CSV at `path` has this build's header, so that a resumed run appends
/// rows with the columns the file already has (a run started by a build with other columns cannot
/// be continued by this one; its files are left as they are).
pub fn check_globals_header(path: &Path) -> Result<(), OutputError> {
    use std::io::BufRead;
    let file = std::fs::File::open(path).map_err(|source| OutputError::Io {
        path: path.display().to_string(),
        source,
    })?;
    let mut first = String::new();
    std::io::BufReader::new(file)
        .read_line(&mut first)
        .map_err(|source| OutputError::Io {
            path: path.display().to_string(),
            source,
        })?;
    let want = GLOBALS_COLUMNS.join(",");
    if first.trim_end() != want {
        return Err(OutputError::Invalid(format!(
            "{}: its columns are `{}`, this build writes `{want}`: the run was started by a build with other outputs and cannot be continued by this one",
            path.display(),
            first.trim_end()
        )));
    }
    Ok(())
}

/// Creates `path` for writing, refusing one that exists.
pub(crate) fn create_new(path: &Path) -> std::io::Result<std::fs::File> {
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)
}

/// Writes a run's outputs into one folder: `NAME_NNNN.vtu`, `NAME.pvd` (rewritten atomically after
/// every output, so it always lists exactly the files written) and `NAME_globals.csv` (one row per
/// output, flushed at once).
pub struct OutputWriter {
    dir: PathBuf,
    name: String,
    series: Vec<(f64, String)>,
    csv: csv::Writer<std::fs::File>,
    csv_path: PathBuf,
    encoding: VtuEncoding,
}

impl OutputWriter {
    /// Creates the folder and the CSV file with its header; the VTU files will be written in
    /// `encoding`. Refuses a folder that already holds
    /// files of a run ([`crate::run_folder::is_run_file`]): a run never writes over a file it did
    /// not create (`sph run` removes an earlier run's files first only with `--overwrite`).
    pub fn create(dir: &Path, name: &str, encoding: VtuEncoding) -> Result<Self, OutputError> {
        let io = |path: &Path| {
            let path = path.display().to_string();
            move |source| OutputError::Io { path, source }
        };
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        let taken = std::fs::read_dir(dir)
            .map_err(io(dir))?
            .flatten()
            .filter_map(|e| e.file_name().into_string().ok())
            .filter(|f| crate::run_folder::is_run_file(f, name))
            .min();
        if let Some(f) = taken {
            return Err(OutputError::Invalid(format!(
                "{}: holds {f} of an earlier run; a run writes only into a folder without one",
                dir.display()
            )));
        }
        let csv_path = dir.join(format!("{name}_globals.csv"));
        let file = create_new(&csv_path).map_err(io(&csv_path))?;
        let mut csv = csv::Writer::from_writer(file);
        let cerr = |p: &Path| {
            let path = p.display().to_string();
            move |source| OutputError::Csv { path, source }
        };
        csv.write_record(GLOBALS_COLUMNS).map_err(cerr(&csv_path))?;
        csv.flush().map_err(io(&csv_path))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            name: name.to_string(),
            series: Vec::new(),
            csv,
            csv_path,
            encoding,
        })
    }

    /// Reopens the outputs of an interrupted run at a checkpoint: `series` is every output
    /// written up to it and `csv_bytes` the length of the CSV then. The CSV is cut back to that
    /// length (rows written after the checkpoint are dropped, they will be written again), the
    /// PVD is rewritten to list `series`, and VTU files numbered after `series` (written after the
    /// checkpoint, before a crash) are removed; returns the writer and how many were removed.
    /// The VTU files that follow are written in `encoding`.
    pub fn reopen(
        dir: &Path,
        name: &str,
        encoding: VtuEncoding,
        series: Vec<(f64, String)>,
        csv_bytes: u64,
    ) -> Result<(Self, usize), OutputError> {
        let csv_path = dir.join(format!("{name}_globals.csv"));
        let file = append::reopen_at(&csv_path, csv_bytes)?;
        let w = Self {
            dir: dir.to_path_buf(),
            name: name.to_string(),
            series,
            csv: csv::Writer::from_writer(file),
            csv_path,
            encoding,
        };
        let pvd = w.pvd_path();
        write_atomic(&pvd, render_pvd(&w.series).as_bytes()).map_err(|source| OutputError::Io {
            path: pvd.display().to_string(),
            source,
        })?;
        let mut removed = 0;
        loop {
            let stale = w
                .dir
                .join(format!("{}_{:04}.vtu", w.name, w.series.len() + removed));
            match std::fs::remove_file(&stale) {
                Ok(()) => removed += 1,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => break,
                Err(source) => {
                    return Err(OutputError::Io {
                        path: stale.display().to_string(),
                        source,
                    })
                }
            }
        }
        Ok((w, removed))
    }

    /// Every output written, `(time, VTU file name)`, in order.
    pub fn series(&self) -> &[(f64, String)] {
        &self.series
    }

    /// The CSV's length in bytes (every row is flushed when written).
    pub fn csv_bytes(&self) -> Result<u64, OutputError> {
        append::length(self.csv.get_ref(), &self.csv_path)
    }

    /// Number of VTU files written.
    pub fn count(&self) -> usize {
        self.series.len()
    }

    /// The folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Path of the `.pvd` file.
    pub fn pvd_path(&self) -> PathBuf {
        self.dir.join(format!("{}.pvd", self.name))
    }

    /// Path of the CSV file.
    pub fn csv_path(&self) -> &Path {
        &self.csv_path
    }

    /// Writes one output: the VTU (streamed from the frame), then the updated PVD, then the CSV
    /// row.
    pub fn write(&mut self, frame: &dyn Frame, diag: &Diagnostics) -> Result<(), OutputError> {
        let file = format!("{}_{:04}.vtu", self.name, self.series.len());
        let path = self.dir.join(&file);
        let io = |path: &Path| {
            let path = path.display().to_string();
            move |source| OutputError::Io { path, source }
        };
        write_atomic_with(&path, |w| write_vtu(frame, self.encoding, w)).map_err(io(&path))?;
        self.series.push((frame.time(), file));
        let pvd = self.pvd_path();
        write_atomic(&pvd, render_pvd(&self.series).as_bytes()).map_err(io(&pvd))?;
        let d = diag;
        let cpath = self.csv_path.display().to_string();
        self.csv
            .write_record(&[
                format!("{:.9e}", d.time),
                d.step.to_string(),
                format!("{:.6e}", d.dt),
                format!("{:.9e}", d.kinetic_energy),
                format!("{:.9e}", d.total_mass),
                format!("{:.6e}", d.max_speed),
                format!("{:.6e}", d.front_x),
                d.active.to_string(),
                d.excluded_domain.to_string(),
                d.excluded_density.to_string(),
                frame
                    .kernel_sum_ratio()
                    .map_or(String::new(), |r| format!("{r:.9e}")),
            ])
            .map_err(|source| OutputError::Csv {
                path: cpath.clone(),
                source,
            })?;
        self.csv
            .flush()
            .map_err(|source| OutputError::Io { path: cpath, source })?;
        Ok(())
    }
}
