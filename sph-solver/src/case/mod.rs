//! Case files, read in three stages: parsing (RON) into a [`Case`] ([`read_case`]), validation
//! of its settings and geometry with the field and its line, and the build of its derived
//! constants, particles and domain into a read-only [`Setup`] ([`prepare`]).

mod box_shape;
mod build;
mod checker;
mod count;
mod cylinder;
mod damping_zones;
mod domain;
mod error;
mod floating;
mod flow_speed;
mod fluid;
mod geometry;
mod initial_state;
mod limits;
mod locate;
pub mod memory;
mod models;
mod motion;
pub mod normals;
mod overlaps;
mod parse;
mod periodic;
mod point_bins;
mod probes;
pub use probes::velocity_suffixes;
mod run_name;
mod schema;
mod settings;
mod setup;
mod shapes;
mod size;
mod sound;
pub mod taylor_green;
mod validate;
mod wall_groups;
mod walls;

#[cfg(test)]
mod periodic_tests;

pub use box_shape::{rounding_plane, BoxShape, Rounding};
use checker::{pad, Checker};
pub use count::{count_items, cylinder_count, ItemCount};
pub use cylinder::{ring, CylinderShape};
pub use error::CaseError;
pub use geometry::{fill_box, hydrostatic_density, lattice_count, tank_walls, BuiltParticles, TankLattice};
pub use initial_state::{FluidState, InitialStateError};
pub use locate::locate;
pub use parse::read_case;
pub use run_name::{check_run_name, MAX_RUN_NAME_BYTES};
pub use schema::*;
pub use setup::{Setup, WallGroup};

use std::path::Path;

/// Reads, parses and validates a case file.
pub fn load_case(path: &Path) -> Result<Setup, CaseError> {
    load_case_with(path, |_| {})
}

/// Reads and parses a case file, applies `change` to the parsed [`Case`] (a caller's
/// overrides: another scheme, other limits), then validates and builds it: a changed case is
/// checked like the file.
pub fn load_case_with(path: &Path, change: impl FnOnce(&mut Case)) -> Result<Setup, CaseError> {
    let src = std::fs::read_to_string(path).map_err(|source| CaseError::Io {
        path: path.display().to_string(),
        source,
    })?;
    let file = path.display().to_string();
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut case = read_case(&src, &file, &stem)?;
    change(&mut case);
    prepare(case, &src, &file)
}

/// Parses and validates case text; `file` names it in errors, `default_name` is used when the
/// case has no `name`.
pub fn parse_case(src: &str, file: &str, default_name: &str) -> Result<Setup, CaseError> {
    prepare(read_case(src, file, default_name)?, src, file)
}

/// Validates a parsed case and builds its particles: the only way to a [`Setup`]. `src` is the
/// text `case` was read from (errors give the line of the field they name) and `file` its name.
pub fn prepare(case: Case, src: &str, file: &str) -> Result<Setup, CaseError> {
    let src = src.strip_prefix('\u{feff}').unwrap_or(src);
    let ck = Checker { src, file };
    let checked = validate::validate(&ck, &case)?;
    build::build(&ck, case, checked)
}
