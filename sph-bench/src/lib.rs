//! What the solver's benchmarks share: the bundled case files and their variants.
//!
//! The benchmarks themselves are in `benches/` (run with `cargo bench -p sph-bench`). They live in
//! this package, not in `sph-solver`, so that criterion is not compiled by the workspace's test
//! command (`cargo test` builds a package's dev-dependencies for its unit tests; this package has
//! none).

#![warn(missing_docs)]

use std::path::PathBuf;

/// The path of a bundled case, `cases/<name>` at the repository root.
pub fn bundled_case(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../cases")
        .join(name)
}

/// The case text `src` with `from` replaced by `to`.
///
/// # Panics
/// If `from` is not in `src`, so that a changed case file cannot silently turn a variant into a
/// copy of the base case.
pub fn variant(src: &str, from: &str, to: &str) -> String {
    assert!(src.contains(from), "the case no longer contains `{from}`");
    src.replace(from, to)
}
