//! The refusal of a case too large to build, from its geometry before any particle exists.

use super::{count_items, memory, Case, CaseError, Checker, CylinderShape};

/// The case's size from its geometry, before any particle is built ([`count_items`]): refused
/// over `run_limits.max_particles`, over what the build's `u32` indices support, or when the
/// estimated memory ([`memory::estimated_bytes`]) exceeds the machine's available memory. The
/// error is at the item with the most particles.
pub(super) fn check_size(
    ck: &Checker<'_>,
    case: &Case,
    cylinders: &[CylinderShape],
    dim: usize,
    h: f64,
) -> Result<(), CaseError> {
    let dp = case.dp;
    let items = count_items(&case.geometry, cylinders, dp, dim);
    let total: f64 = items.iter().map(|i| i.count).sum();
    let Some(biggest) = items.iter().max_by(|a, b| a.count.total_cmp(&b.count)) else {
        return Ok(());
    };
    let bytes = memory::estimated_bytes(total, dim, case.precision, case.ddt.scheme, 2.0 * h / dp);
    let size = format!(
        "the case would build {} particles ({} of them in this item) at dp = {dp} m, about {} of memory",
        memory::format_count(total),
        memory::format_count(biggest.count),
        memory::format_bytes(bytes),
    );
    let max = case.run_limits.max_particles;
    if total > max as f64 {
        return Err(ck.fail(
            &biggest.field,
            format!("{size}: more than run_limits.max_particles = {max}; raise dp, shrink the item or raise the limit"),
        ));
    }
    // particle indices are u32, with room for the periodic images
    let supported = (u32::MAX / 2) as f64;
    if total >= supported {
        return Err(ck.fail(
            &biggest.field,
            format!(
                "{size}: more than this build supports ({supported} particles); raise dp or shrink the item"
            ),
        ));
    }
    if let Some(why) = memory::memory_shortfall(bytes, memory::available_memory()) {
        return Err(ck.fail(
            &biggest.field,
            format!(
                "the case would build {} particles at dp = {dp} m, {why}; raise dp or shrink the item",
                memory::format_count(total)
            ),
        ));
    }
    Ok(())
}
