//! The check, shared by the grid's property suites, that `CellGrid::fold_neighbors` visits the
//! same neighbours in the same order as `CellGrid::for_each_neighbor`, that the rows of
//! `CellGrid::fold_rows` hold them in that order, and that `CellGrid::displacement` gives
//! their offsets bit for bit.

use proptest::prelude::*;
use sph_kernels::Vector;
use sph_neighbors::CellGrid;

/// Folds a running hash of the sequence `(j, r^2)` over `x`'s neighbours and compares it, and
/// the count, with the same hash over `hits`, what `for_each_neighbor` yielded for `x`.
pub fn fold_agrees_with<V: Vector<Real = f64, Position = V>>(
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
    for &(j, r, _) in hits {
        let d = grid.displacement(x, sorted[j]);
        prop_assert!(
            (0..V::DIM).all(|k| d.get(k).to_bits() == r.get(k).to_bits()),
            "displacement {:?} != the query's {:?} for j = {}",
            d,
            r,
            j
        );
    }
    // the rows' candidates within the cut-off, in order, are the neighbours
    let cutoff2 = grid.cutoff_squared();
    let mut found = Vec::new();
    let rows = grid.fold_rows(x, (), |(), start, end| {
        for (k, &xj) in sorted[start..end].iter().enumerate() {
            let r2 = (x - xj).length_squared();
            if r2 < cutoff2 {
                found.push((start + k, r2.to_bits()));
            }
        }
    });
    match rows.map(|()| found) {
        Some(rows) => {
            let expected: Vec<(usize, u64)> = hits.iter().map(|&(j, _, r2)| (j, r2.to_bits())).collect();
            prop_assert_eq!(rows, expected, "fold_rows differs at x = {:?}", x);
        }
        None => prop_assert!(grid.any_periodic(), "fold_rows refused a grid without periods"),
    }
    Ok(())
}
