//! The rule for a case's `name`: the CLI uses it as a path component (`out/NAME`, `NAME.pvd`,
//! `NAME_globals.csv`), so it must be one plain file name that cannot climb out of the output
//! folder or name another one.

/// Longest name accepted, in bytes: room for the suffixes the CLI adds within the 255 bytes most
/// file systems allow in one component.
pub const MAX_RUN_NAME_BYTES: usize = 100;

/// Whether `name` is usable as a run's name: non-empty, at most [`MAX_RUN_NAME_BYTES`] bytes,
/// only ASCII letters, digits, `-`, `_` and `.`, and neither `.` nor `..`. The error says which
/// part of the rule fails and why; the CLI reuses this on names read back from a run folder.
pub fn check_run_name(name: &str) -> Result<(), String> {
    if name.is_empty() {
        return Err("is empty: a run needs a name for its output folder and files".into());
    }
    if name.len() > MAX_RUN_NAME_BYTES {
        return Err(format!(
            "is {} bytes long; at most {MAX_RUN_NAME_BYTES} are allowed (it names the output folder and its files)",
            name.len()
        ));
    }
    if name == "." || name == ".." {
        return Err(format!(
            "{name:?} names a folder, not a file: the output would be written outside its own folder"
        ));
    }
    if let Some(c) = name
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.')))
    {
        return Err(format!(
            "{name:?} contains {c:?}: a name is one file-name component of letters, digits, `-`, `_` and `.` only (it is used as a path: out/NAME, NAME.pvd)"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bundled cases' names and ordinary ones pass.
    #[test]
    fn plain_names_pass() {
        for ok in ["dambreak2d", "wave_flume2d_coarse", "run-1.5", "a", "..a", "a.."] {
            assert_eq!(check_run_name(ok), Ok(()), "{ok}");
        }
        assert_eq!(
            check_run_name(&"x".repeat(100)),
            Ok(()),
            "100 bytes is the limit itself"
        );
    }

    /// Each way out of the output folder, and each character outside the set, is refused with
    /// what is wrong.
    #[test]
    fn path_like_names_are_refused() {
        let cases = [
            ("", "is empty"),
            (".", "names a folder"),
            ("..", "names a folder"),
            ("../victim/small", "contains '/'"),
            ("/", "contains '/'"),
            ("a\\b", "contains '\\\\'"),
            ("a b", "contains ' '"),
            ("caf\u{e9}", "contains '\u{e9}'"),
            ("a\0", "contains '\\0'"),
        ];
        for (bad, why) in cases {
            let e = check_run_name(bad).expect_err(bad);
            assert!(e.contains(why), "{bad:?}: {e}");
        }
        let long = check_run_name(&"x".repeat(101)).unwrap_err();
        assert!(long.contains("101 bytes"), "{long}");
    }
}
