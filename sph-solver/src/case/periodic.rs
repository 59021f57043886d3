//! Validation of the periodic axes against the particles built and the density diffusion.

use super::{BuiltParticles, Case, CaseError, Checker, DdtScheme, PeriodicSpec};

/// The periodic axes: each axis once and below the dimension, a period of a whole number of
/// `dp` and at least three kernel supports `2h` long (the neighbour grid's condition: the cells
/// `-1, 0, +1` must be distinct), with every particle inside `[min, max)`.
pub(super) fn check_periodic(
    ck: &Checker<'_>,
    periodic: &[PeriodicSpec],
    parts: &BuiltParticles,
    dim: usize,
    dp: f64,
    h: f64,
) -> Result<(), CaseError> {
    for (i, p) in periodic.iter().enumerate() {
        let f = format!("periodic[{i}]");
        if p.axis >= dim {
            return Err(ck.fail(
                &format!("{f}.axis"),
                format!("must be below the dimension {dim} (got {})", p.axis),
            ));
        }
        if let Some(j) = periodic[..i].iter().position(|q| q.axis == p.axis) {
            return Err(ck.fail(
                &format!("{f}.axis"),
                format!("axis {} is already periodic (periodic[{j}])", p.axis),
            ));
        }
        if !(p.min.is_finite() && p.max.is_finite() && p.max > p.min) {
            return Err(ck.fail(
                &format!("{f}.max"),
                format!("need finite min < max (got {} and {})", p.min, p.max),
            ));
        }
        let len = p.max - p.min;
        let cells = len / dp;
        if (cells - cells.round()).abs() > 1e-6 * cells.max(1.0) {
            return Err(ck.fail(
                &format!("{f}.max"),
                format!(
                    "the period ({len} m) is not a whole number of dp = {dp} m ({cells:.4} dp): the lattice would not join up across it"
                ),
            ));
        }
        if len < 3.0 * 2.0 * h {
            return Err(ck.fail(
                &format!("{f}.max"),
                format!(
                    "the period ({len} m) is shorter than three kernel supports (3 x 2h = {} m): a particle would see a neighbour through two images",
                    6.0 * h
                ),
            ));
        }
        let kinds = [("fluid", &parts.fluid_pos), ("wall", &parts.wall_pos)];
        for (kind, list) in kinds {
            if let Some(x) = list.iter().find(|x| !(x[p.axis] >= p.min && x[p.axis] < p.max)) {
                return Err(ck.fail(
                    &f,
                    format!(
                        "the {kind} particle at {:?} lies outside the period [{}, {}) along axis {}: boxes and walls must lie within it",
                        &x[..dim],
                        p.min,
                        p.max,
                        p.axis
                    ),
                ));
            }
        }
    }
    check_grid_cells(ck, periodic, parts, dim, h)
}

/// The neighbour grid the periodic axes make fits its cell limit
/// ([`sph_neighbors::DEFAULT_MAX_CELLS`]): cells of side `2h`, each periodic axis its period
/// long and the others the particles' extent, as `CellGrid::sort` counts them. A period too long
/// for it (a mistyped `1e9`) is refused here, naming the longest period, instead of by the first
/// sort.
fn check_grid_cells(
    ck: &Checker<'_>,
    periodic: &[PeriodicSpec],
    parts: &BuiltParticles,
    dim: usize,
    h: f64,
) -> Result<(), CaseError> {
    let Some((longest, p)) = periodic
        .iter()
        .enumerate()
        .max_by(|a, b| (a.1.max - a.1.min).total_cmp(&(b.1.max - b.1.min)))
    else {
        return Ok(());
    };
    let cell = 2.0 * h;
    let all = || parts.fluid_pos.iter().chain(&parts.wall_pos);
    let cells: f64 = (0..dim)
        .map(|d| match periodic.iter().find(|q| q.axis == d) {
            Some(q) => ((q.max - q.min) / cell).floor(),
            None => {
                let lo = all().map(|x| x[d]).fold(f64::INFINITY, f64::min);
                let hi = all().map(|x| x[d]).fold(f64::NEG_INFINITY, f64::max);
                if hi >= lo {
                    ((hi - lo) / cell).floor() + 1.0
                } else {
                    1.0
                }
            }
        })
        .product();
    let limit = sph_neighbors::DEFAULT_MAX_CELLS;
    if cells > limit as f64 {
        return Err(ck.fail(
            &format!("periodic[{longest}].max"),
            format!(
                "the period ({} m) makes a neighbour grid of {cells:.3e} cells of 2h = {cell} m, more than its limit of {limit}: shorten the period",
                p.max - p.min
            ),
        ));
    }
    Ok(())
}

/// Fourtakas's hydrostatic correction shifts each density by its height
/// (`sph_ddt::DensityDiffusion::diffused_density`), which a column wrapping on itself has no
/// single value of: with the term on and vertical gravity, the vertical axis cannot be periodic.
pub(super) fn check_periodic_diffusion(
    ck: &Checker<'_>,
    case: &Case,
    dim: usize,
    gravity: [f64; 3],
) -> Result<(), CaseError> {
    if matches!(case.ddt.scheme, DdtScheme::Fourtakas | DdtScheme::FourtakasFull)
        && case.ddt.delta() != 0.0
        && gravity[dim - 1] != 0.0
    {
        if let Some(i) = case.periodic.iter().position(|p| p.axis == dim - 1) {
            return Err(ck.fail(
                &format!("periodic[{i}].axis"),
                format!(
                    "the vertical axis {} cannot be periodic with {:?} diffusion and vertical gravity: its hydrostatic correction needs a column with a bottom and a top (use Molteni, Antuono or Green, or no vertical gravity)",
                    dim - 1,
                    case.ddt.scheme
                ),
            ));
        }
    }
    Ok(())
}
