//! The check, shared by the grid's property suites, that `CellGrid::fold_neighbors` visits the
//! same neighbours in the same order as `CellGrid::for_each_neighbor`.

use proptest::prelude::*;
use sph_kernels::Vector;
use sph_neighbors::CellGrid;

/// Folds a running hash of the sequence `(j, r^2)` over `x`'s neighbours and compares it, and
/// the count, with the same hash over `hits`, what `for_each_neighbor` yielded for `x`.
pub fn fold_agrees_with<V: Vector<Real = f64>>(
    grid: &CellGrid<V>,
    sorted: &[V],
    x: V,
    hits: &[(usize, V, f64)],
) -> Result<(), TestCaseError> {
    let step =
        |h: u64, j: usize, r2: f64| h.wrapping_mul(1_000_003) ^ (j as u64) ^ r2.to_bits().rotate_left(17);
    let folded = grid.fold_neighbors(x, sorted, (0usize, 0u64), |(c, h), j, _r, r2| {
        (c + 1, step(h, j, r2))
    });
    let expected = hits.iter().fold(0u64, |h, &(j, _, r2)| step(h, j, r2));
    prop_assert_eq!(
        folded,
        (hits.len(), expected),
        "fold_neighbors differs at x = {:?}",
        x
    );
    Ok(())
}
