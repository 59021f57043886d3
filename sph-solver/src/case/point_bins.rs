//! Points binned in cubic cells, for the set-up's searches for a point near another (overlapping
//! items, mDBC's ghost nodes in walls): each cell's points are one range of an index array, found
//! by the cell's integer coordinates in a hash map.
//!
//! A case of ten million particles has millions of wall particles, most in a cell of their own:
//! a growable list per cell would be an allocation each, and the standard library's keyed hash
//! (SipHash, built to resist chosen keys, which a lattice of cells is not) took 13 % of `sph
//! check`'s time on a 2.9 M particle case (docs/performance.md, "Scale in 3D"). The cells here are
//! counted, then filled, in two passes over the points, and hashed with a multiplicative mix.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hash, Hasher};

/// A cell's integer coordinates (`floor(x_d / size)`; zero past the dimension).
#[derive(Clone, Copy, PartialEq, Eq)]
struct Cell([i64; 3]);

impl Hash for Cell {
    /// One 64-bit word per cell: each coordinate times a different odd constant (the high bits
    /// of a product depend on all of the factor's bits, and a hash table takes its tag from the
    /// high bits), folded so that the low bits, which pick the bucket, depend on the high ones.
    fn hash<H: Hasher>(&self, state: &mut H) {
        let [x, y, z] = self.0.map(|c| c as u64);
        let h = x.wrapping_mul(0x9E37_79B9_7F4A_7C15)
            ^ y.wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
            ^ z.wrapping_mul(0x1656_67B1_9E37_79F9);
        state.write_u64(h ^ (h >> 29));
    }
}

/// The hasher of [`Cell`]: the word its `hash` writes, as it is.
#[derive(Default)]
struct CellHasher(u64);

impl Hasher for CellHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        // only `write_u64` is used by `Cell`; anything else is folded in byte by byte
        for &b in bytes {
            self.0 = (self.0.rotate_left(8) ^ u64::from(b)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = v;
    }
}

/// Points binned in cells of side `size` (see the module).
pub(super) struct PointBins {
    size: f64,
    dim: usize,
    /// The points' indices, cell by cell, ascending within a cell.
    order: Vec<usize>,
    /// Each occupied cell's range `start..start + len` of `order`.
    cells: HashMap<Cell, (usize, usize), BuildHasherDefault<CellHasher>>,
}

impl PointBins {
    /// Bins `points` (their first `dim` coordinates) in cells of side `size`: the points of
    /// each cell counted, the cells given consecutive ranges, then the ranges filled in the
    /// points' order.
    pub fn new(points: &[[f64; 3]], size: f64, dim: usize) -> Self {
        let mut bins = Self {
            size,
            dim,
            order: vec![0; points.len()],
            cells: HashMap::default(),
        };
        for p in points {
            bins.cells.entry(bins.cell(p)).or_insert((0, 0)).1 += 1;
        }
        let mut start = 0;
        for range in bins.cells.values_mut() {
            let count = range.1;
            *range = (start, 0);
            start += count;
        }
        for (i, p) in points.iter().enumerate() {
            let cell = bins.cell(p);
            if let Some(range) = bins.cells.get_mut(&cell) {
                bins.order[range.0 + range.1] = i;
                range.1 += 1;
            }
        }
        bins
    }

    /// The cell of `p`.
    fn cell(&self, p: &[f64; 3]) -> Cell {
        let mut k = [0i64; 3];
        for d in 0..self.dim {
            k[d] = (p[d] / self.size).floor() as i64;
        }
        Cell(k)
    }

    /// The first of the binned `points` strictly closer than `limit` to `p` for which `take`
    /// holds, with its distance: the `3^dim` cells around `p`'s, the last axis outermost,
    /// points in ascending order within a cell. `limit` must not exceed the cell size.
    pub fn near(
        &self,
        points: &[[f64; 3]],
        p: &[f64; 3],
        limit: f64,
        take: impl Fn(usize) -> bool,
    ) -> Option<(usize, f64)> {
        let Cell(k) = self.cell(p);
        let range = |d: usize| if d < self.dim { -1i64..=1 } else { 0..=0 };
        for dz in range(2) {
            for dy in range(1) {
                for dx in range(0) {
                    let cell = Cell([k[0] + dx, k[1] + dy, k[2] + dz]);
                    let Some(&(start, len)) = self.cells.get(&cell) else {
                        continue;
                    };
                    for &w in &self.order[start..start + len] {
                        let q = &points[w];
                        let r2: f64 = (0..self.dim).map(|d| (p[d] - q[d]).powi(2)).sum();
                        if r2 < limit * limit && take(w) {
                            return Some((w, r2.sqrt()));
                        }
                    }
                }
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against brute force on a jittered lattice with coincident and close points: the same
    /// first point (in the search's cell order) and distance, for every point and both
    /// dimensions.
    #[test]
    fn near_finds_what_brute_force_finds() {
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for dim in [2, 3] {
            let dp = 0.1;
            let mut pts: Vec<[f64; 3]> = Vec::new();
            for _ in 0..600 {
                let mut p = [0.0; 3];
                for c in p.iter_mut().take(dim) {
                    *c = (next() - 0.5) * 1.2;
                }
                pts.push(p);
            }
            // coincident and near-coincident copies, and points on cell faces
            pts.push(pts[3]);
            pts.push([pts[10][0] + 1e-4, pts[10][1], pts[10][2]]);
            pts.push([0.2, -0.3, if dim == 3 { 0.1 } else { 0.0 }]);
            pts.push([0.2 + 0.04, -0.3, if dim == 3 { 0.1 } else { 0.0 }]);
            let bins = PointBins::new(&pts, dp, dim);
            let limit = 0.05;
            let mut found = 0;
            for (i, p) in pts.iter().enumerate() {
                let got = bins.near(&pts, p, limit, |j| j < i);
                let close: Vec<usize> = (0..i)
                    .filter(|&j| (0..dim).map(|d| (p[d] - pts[j][d]).powi(2)).sum::<f64>() < limit * limit)
                    .collect();
                match got {
                    None => assert!(close.is_empty(), "{dim}D point {i}: missed {close:?}"),
                    Some((j, r)) => {
                        assert!(close.contains(&j), "{dim}D point {i}: {j} is not within {limit}");
                        let r2: f64 = (0..dim).map(|d| (p[d] - pts[j][d]).powi(2)).sum();
                        assert_eq!(r, r2.sqrt());
                        found += 1;
                    }
                }
            }
            assert!(found >= 4, "{dim}D: the test must have close pairs ({found})");
        }
    }
}
