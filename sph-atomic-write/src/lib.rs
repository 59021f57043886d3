//! # sph-atomic-write
//!
//! Writing a file so that a crash never leaves it half-written ([`write_atomic`]): the SPH run's
//! output files, checkpoints and manifests (`sph-run`), the plotter's PNG files (`sph-plot`) and
//! the studies' reports all go through it, so a reader sees either the old file or the new one.
//!
//! ```
//! use sph_atomic_write::write_atomic;
//!
//! let dir = std::env::temp_dir().join(format!("sph-atomic-write-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).unwrap();
//! let path = dir.join("globals.csv");
//! write_atomic(&path, b"time,steps\n0,0\n").unwrap();
//! write_atomic(&path, b"time,steps\n0,0\n0.1,250\n").unwrap(); // replaces it whole
//! assert_eq!(std::fs::read(&path).unwrap(), b"time,steps\n0,0\n0.1,250\n");
//! // nothing else is left in the folder: the temporary file was renamed over the old one
//! assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
//! # std::fs::remove_dir_all(&dir).unwrap();
//! ```
#![warn(missing_docs)]

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Writes `bytes` to `path` through a temporary file in the same folder ([`temporary_path`],
/// unique to this process and call): written, synced (`sync_all`), renamed over `path`, then the
/// folder synced so the rename itself survives a power cut (on Unix). Readers see either the old
/// file or the complete new one; a crash mid-write leaves the old file intact and at most a stale
/// temporary. Two processes writing the same path never share a temporary. On an error the
/// temporary file is removed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// [`write_atomic`] for a file written piece by piece: `write` fills the temporary file through a
/// buffer (1 MiB), so a large file is never held whole in memory. An error from `write` is
/// returned as it is, the temporary file removed and `path` left as it was.
pub fn write_atomic_with(
    path: &Path,
    write: impl FnOnce(&mut BufWriter<File>) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let tmp = temporary_path(path);
    let written = (|| {
        let f = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)?;
        let mut w = BufWriter::with_capacity(1 << 20, f);
        write(&mut w)?;
        let f = w.into_inner().map_err(|e| e.into_error())?;
        f.sync_all()?;
        drop(f);
        std::fs::rename(&tmp, path)
    })();
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written?;
    sync_folder(path)
}

/// The temporary file beside `path` that [`write_atomic`] writes first: `PATH.PID-N.tmp`, with
/// this process's id and a counter, so no two writers (threads or processes) share one.
pub fn temporary_path(path: &Path) -> PathBuf {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(format!(".{}-{n}.tmp", std::process::id()));
    PathBuf::from(tmp)
}

/// Syncs the folder holding `path`, which makes a rename into it durable.
#[cfg(unix)]
fn sync_folder(path: &Path) -> std::io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    std::fs::File::open(dir)?.sync_all()
}

/// Folders cannot be opened as files here; the rename is as durable as the platform makes it.
#[cfg(not(unix))]
fn sync_folder(_path: &Path) -> std::io::Result<()> {
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::write_atomic;

    #[test]
    fn replaces_the_file_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("sph-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("f.bin");
        write_atomic(&path, b"old").unwrap();
        write_atomic(&path, b"new contents").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new contents");
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(left, vec![std::ffi::OsString::from("f.bin")], "no temporary left");
        // a failed write (the target is a folder) keeps nothing half-done and removes the temporary
        let sub = dir.join("sub");
        std::fs::create_dir_all(sub.join("x")).unwrap();
        assert!(write_atomic(&sub, b"x").is_err());
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2, "only f.bin and sub");
        assert!(sub.join("x").is_dir());
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// A writer that fails half way leaves the old file whole and no temporary.
    #[test]
    fn a_failed_piecewise_write_keeps_the_old_file() {
        use std::io::Write;
        let dir = std::env::temp_dir().join(format!("sph-atomic-with-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("frame.vtu");
        super::write_atomic_with(&path, |w| w.write_all(b"whole")).unwrap();
        let failed = super::write_atomic_with(&path, |w| {
            w.write_all(&[7u8; 3 << 20])?;
            Err(std::io::Error::other("the frame could not be read"))
        });
        assert_eq!(failed.unwrap_err().to_string(), "the frame could not be read");
        assert_eq!(std::fs::read(&path).unwrap(), b"whole");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "no temporary left");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn temporaries_are_unique_to_the_process_and_the_call() {
        let p = std::path::Path::new("/x/run.pvd");
        let (a, b) = (super::temporary_path(p), super::temporary_path(p));
        assert_ne!(a, b);
        let a = a.to_str().unwrap();
        assert!(a.starts_with("/x/run.pvd.") && a.ends_with(".tmp"), "{a}");
        assert!(a.contains(&format!(".{}-", std::process::id())), "{a}");
    }
}
