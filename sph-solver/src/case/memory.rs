//! The memory a case's run needs, estimated from its particle count before anything is built,
//! and the memory the machine has for it.

use super::{DdtScheme, Precision};

/// Bytes per particle of the solver's arrays (`sph-solver/src/particles.rs`, `solver.rs`) in
/// double precision, with `V` a vector of `dim` `f64` (`8 dim` bytes):
/// - the particle itself, taken as a wall particle's, the larger: position, velocity, ghost
///   vector, wall velocity and acceleration, built position and ghost vector (`7 V`), density,
///   pressure, density rate, saved density, weight (`5 x 8`), id and group (`2 x 4`): 216 B in
///   3D, 160 B in 2D (a fluid particle's `5 V + 4 x 8 + 4 + 1` is less);
/// - what the solver keeps beside each fluid particle: the diffusion gradient, the shift's
///   `delta r` and `delta v` (`3 V`), the shift's density (8), the sort's scratch index, order
///   and flag (`4 + 4 + 1`): 89 B in 3D, 65 B in 2D (all
///   counted, whether the scheme uses them or not; the sort's second vector and real buffers are
///   the accelerations and density rates, which hold nothing then);
/// - the cell grid's cell and order per particle (`2 x 4`);
/// - the output frame's kernel-sum density (8).
///
/// These sum to 321 B in 3D and 241 B in 2D. The case's built particles are not counted: the run
/// takes them out of the case as it builds the solver, and writes its output frames from the
/// solver's arrays without a copy. Measured in 3D (docs/performance.md, "Memory in 3D"): 184 B a
/// particle at 2.9 million particles with DBC, 212 B with mDBC, 206 B at 275 000 with DBC, where
/// the process's own 10 MB (program and threads) are 37 B a particle; a wall particle carries
/// the ghost vectors and the walls' own motion only with mDBC or moving walls, so the count
/// above is the largest.
///
/// In single precision the vectors are `4 dim` bytes and the reals 4, except the positions
/// (`x`, and a wall's built `x_0`), which stay `8 dim`; beside each fluid particle the sort
/// then keeps a positions' buffer of its own (`8 dim`: in double the accelerations serve), and
/// each particle the low parts of its density and saved density (`2 x 4`, `density_low.rs`):
/// 233 B in 3D, 177 B in 2D.
pub fn state_bytes(dim: usize, precision: Precision) -> f64 {
    let d = dim as f64;
    let (v, real) = match precision {
        Precision::Double => (8.0 * d, 8.0),
        Precision::Single => (4.0 * d, 4.0),
    };
    let x = 8.0 * d;
    let single = precision == Precision::Single;
    let sort_positions = if single { x } else { 0.0 };
    let density_low_parts = if single { 2.0 * real } else { 0.0 };
    let particle = 2.0 * x + 5.0 * v + 5.0 * real + density_low_parts + 2.0 * 4.0;
    let beside = 3.0 * v + real + 9.0 + sort_positions;
    let grid = 8.0;
    let frame = 8.0;
    particle + beside + grid + frame
}

/// Bytes per particle of the neighbour list Antuono and Green keep in 2D
/// (`sph-solver/src/neighbour_list.rs`): `stride` entries of a `u32` index, the stride
/// `ceil(1.5 x the lattice sites within 2h) + 4` where the fluid is not compressed
/// (docs/performance.md: 168 B per particle at `h = sqrt(2) dp`); zero in 3D, where the force
/// loop searches again instead (the list would be 1.06 KB a particle at `h = sqrt(3) dp`), and
/// for the schemes without it. A compressed region grows it later.
pub fn neighbour_list_bytes(dim: usize, scheme: DdtScheme, support_over_dp: f64) -> f64 {
    if !matches!(scheme, DdtScheme::Antuono | DdtScheme::Green) || !crate::neighbour_list::keeps_list(dim) {
        return 0.0;
    }
    let entry = std::mem::size_of::<u32>();
    crate::neighbour_list::initial_stride(dim, support_over_dp) as f64 * entry as f64
}

/// The estimated bytes of a run of `count` particles: `count` times [`state_bytes`] plus
/// [`neighbour_list_bytes`] (the list counted for every particle, walls too: an upper bound).
/// `support_over_dp` is the kernel support `2h` over `dp`.
pub fn estimated_bytes(
    count: f64,
    dim: usize,
    precision: Precision,
    scheme: DdtScheme,
    support_over_dp: f64,
) -> f64 {
    count * (state_bytes(dim, precision) + neighbour_list_bytes(dim, scheme, support_over_dp))
}

/// Why `bytes` do not fit in `available` (`None`: unknown, no check), else `None`.
pub fn memory_shortfall(bytes: f64, available: Option<u64>) -> Option<String> {
    let avail = available? as f64;
    (bytes > avail).then(|| {
        format!(
            "about {} of solver state, more than the {} of memory available (MemAvailable)",
            format_bytes(bytes),
            format_bytes(avail)
        )
    })
}

/// The memory available to a new process: `MemAvailable` of /proc/meminfo on Linux; `None`
/// elsewhere or when it cannot be read (the check is then skipped).
pub fn available_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    kib.checked_mul(1024)
}

/// `bytes` in B, KB, MB, GB or TB (powers of 1000), three significant figures; beyond, in
/// scientific notation.
pub fn format_bytes(bytes: f64) -> String {
    let units = ["B", "KB", "MB", "GB", "TB"];
    let mut v = bytes;
    for u in units {
        if v < 1000.0 {
            return format!("{v:.3} {u}");
        }
        v /= 1000.0;
    }
    format!("{bytes:.3e} B")
}

/// A particle count as an integer up to 10^15, in scientific notation beyond.
pub fn format_count(n: f64) -> String {
    if n < 1e15 {
        format!("{n:.0}")
    } else {
        format!("{n:.3e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The parts of the documentation: 216 + 89 + 8 + 8 B in 3D, 160 + 65 + 8 + 8 in 2D; in
    /// single precision 144 + 73 + 8 + 8 and 108 + 53 + 8 + 8.
    #[test]
    fn state_bytes_are_the_documented_sums() {
        assert_eq!(state_bytes(3, Precision::Double), 321.0);
        assert_eq!(state_bytes(2, Precision::Double), 241.0);
        assert_eq!(state_bytes(3, Precision::Single), 233.0);
        assert_eq!(state_bytes(2, Precision::Single), 177.0);
    }

    /// docs/performance.md's figures: 42 entries of 4 B in 2D at h = sqrt(2) dp (168 B); none in
    /// 3D (the list is not kept there) and none for Fourtakas.
    #[test]
    fn neighbour_list_matches_the_measured_figures() {
        let two = neighbour_list_bytes(2, DdtScheme::Antuono, 2.0 * 2f64.sqrt());
        assert_eq!(two, 42.0 * 4.0);
        assert_eq!(neighbour_list_bytes(2, DdtScheme::Green, 2.0 * 2f64.sqrt()), two);
        let three = neighbour_list_bytes(3, DdtScheme::Green, 2.0 * 3f64.sqrt());
        assert_eq!(three, 0.0);
        assert_eq!(
            neighbour_list_bytes(2, DdtScheme::Fourtakas, 2.0 * 2f64.sqrt()),
            0.0
        );
    }

    /// Twenty million 2D Antuono particles need about 8.2 GB (241 B + 168 B each): refused with
    /// 8 GB available, accepted with 9 GB, unchecked when the memory is unknown.
    #[test]
    fn shortfall_compares_with_the_available_memory() {
        let bytes = estimated_bytes(2e7, 2, Precision::Double, DdtScheme::Antuono, 2.0 * 2f64.sqrt());
        assert_eq!(bytes, 2e7 * (241.0 + 168.0));
        let why = memory_shortfall(bytes, Some(8_000_000_000)).expect("8.2 GB do not fit in 8");
        assert!(why.contains("8.180 GB") && why.contains("8.000 GB"), "{why}");
        assert_eq!(memory_shortfall(bytes, Some(9_000_000_000)), None);
        assert_eq!(memory_shortfall(bytes, None), None);
    }
}
