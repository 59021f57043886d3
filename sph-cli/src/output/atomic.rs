//! Writing a file so that a crash never leaves it half-written.

use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` through a temporary file `PATH.tmp` in the same folder: written,
/// synced (`sync_all`), renamed over `path`, then the folder synced so the rename itself survives
/// a power cut (on Unix). Readers see either the old file or the complete new one; a crash
/// mid-write leaves the old file intact and at most a stale `PATH.tmp`. On an error the temporary
/// file is removed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = std::path::PathBuf::from(tmp);
    let written = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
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
        assert!(!dir.join("f.bin.tmp").exists());
        // a failed write (the target is a folder) keeps nothing half-done and removes the temporary
        let sub = dir.join("sub");
        std::fs::create_dir_all(sub.join("x")).unwrap();
        assert!(write_atomic(&sub, b"x").is_err());
        assert!(!dir.join("sub.tmp").exists());
        assert!(sub.join("x").is_dir());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
