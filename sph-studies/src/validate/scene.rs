//! Building a validation scene's [`Setup`] from a bundled case file or from case text, at a
//! chosen resolution and precision.

use sph_solver::case::{prepare, read_case, Case, Precision};
use sph_solver::Setup;
use std::path::Path;

/// How a scene is run against its case as written: its particle spacing divided by `refine`,
/// and its arithmetic in `precision`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variant {
    /// Divides the case's `dp` (1: as written).
    pub refine: f64,
    /// The arithmetic's precision, in place of the case's.
    pub precision: Precision,
}

impl Variant {
    /// The case as written, in double precision.
    pub const AS_WRITTEN: Variant = Variant {
        refine: 1.0,
        precision: Precision::Double,
    };

    /// The case at `dp / refine`, in double precision.
    pub fn refined(refine: f64) -> Variant {
        Variant {
            refine,
            ..Variant::AS_WRITTEN
        }
    }

    /// The edit of the parsed case; an error for a `refine` that is not a positive number.
    fn edit(self) -> Result<impl FnOnce(&mut Case), String> {
        let refine = self.refine;
        if !(refine.is_finite() && refine > 0.0) {
            return Err(format!("refine must be a positive number (got {refine})"));
        }
        Ok(move |case: &mut Case| {
            case.dp /= refine;
            case.precision = self.precision;
        })
    }
}

/// Parses case text and runs it as `variant` says, applying the text replacements
/// `(from, to)` first; every replacement must match.
pub fn from_text(
    src: &str,
    file: &str,
    name: &str,
    replace: &[(&str, &str)],
    variant: Variant,
) -> Result<Setup, String> {
    edited(src, file, name, replace, variant.edit()?)
}

/// Parses case text after the text replacements `(from, to)` (every one must match), lets `edit`
/// change the parsed case (its spacing, scheme, kernel, walls), and prepares it.
pub fn edited(
    src: &str,
    file: &str,
    name: &str,
    replace: &[(&str, &str)],
    edit: impl FnOnce(&mut Case),
) -> Result<Setup, String> {
    let mut src = src.to_string();
    for (from, to) in replace {
        if !src.contains(from) {
            return Err(format!("{file}: has no `{from}` to replace"));
        }
        src = src.replace(from, to);
    }
    let mut case = read_case(&src, file, name).map_err(|e| e.to_string())?;
    edit(&mut case);
    prepare(case, &src, file).map_err(|e| e.to_string())
}

/// Reads the case file `cases_dir/name` (see [`from_text`]).
pub fn bundled(
    cases_dir: &Path,
    name: &str,
    replace: &[(&str, &str)],
    variant: Variant,
) -> Result<Setup, String> {
    bundled_edited(cases_dir, name, replace, variant.edit()?)
}

/// Reads the case file `cases_dir/name` and prepares it as [`edited`] does.
pub fn bundled_edited(
    cases_dir: &Path,
    name: &str,
    replace: &[(&str, &str)],
    edit: impl FnOnce(&mut Case),
) -> Result<Setup, String> {
    let path = cases_dir.join(name);
    let src = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let stem = name.trim_end_matches(".ron");
    edited(&src, &path.display().to_string(), stem, replace, edit)
}

#[cfg(test)]
mod tests {
    use super::{from_text, Variant};
    use crate::validate::hydrostatic::tank_case;
    use sph_solver::case::Precision;

    #[test]
    fn refine_divides_dp_and_bad_input_is_an_error() {
        let case = tank_case("Dbc");
        let s = from_text(&case, "t.ron", "t", &[], Variant::refined(2.0)).unwrap();
        assert_eq!(s.case().dp, 0.025);
        assert_eq!(s.case().precision, Precision::Double);
        let e = from_text(
            &case,
            "t.ron",
            "t",
            &[("dp: 0.3", "dp: 0.2")],
            Variant::AS_WRITTEN,
        )
        .unwrap_err();
        assert!(e.contains("has no `dp: 0.3`"), "{e}");
        let e = from_text(&case, "t.ron", "t", &[], Variant::refined(0.0)).unwrap_err();
        assert!(e.contains("refine must be a positive number"), "{e}");
    }

    #[test]
    fn the_variant_sets_the_precision() {
        let single = Variant {
            refine: 1.0,
            precision: Precision::Single,
        };
        let s = from_text(&tank_case("Dbc"), "t.ron", "t", &[], single).unwrap();
        assert_eq!(s.case().precision, Precision::Single);
        assert_eq!(s.case().dp, 0.05);
    }
}
