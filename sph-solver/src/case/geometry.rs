//! Builds particles from the case's boxes: no external case generator.

/// Particles as built from a case, in `f64` with unused components zero.
#[derive(Clone, Debug, Default)]
pub struct BuiltParticles {
    /// Fluid positions.
    pub fluid_pos: Vec<[f64; 3]>,
    /// Fluid velocities.
    pub fluid_vel: Vec<[f64; 3]>,
    /// Fluid densities.
    pub fluid_rho: Vec<f64>,
    /// Which fluid box each fluid particle came from.
    pub fluid_box: Vec<usize>,
    /// Wall positions.
    pub wall_pos: Vec<[f64; 3]>,
    /// Vector from each wall particle to its mDBC ghost node (see [`super::normals`]; zero for
    /// buried particles).
    pub wall_normal: Vec<[f64; 3]>,
    /// Index into [`super::Setup::wall_groups`] of each wall particle.
    pub wall_group: Vec<u16>,
    /// Wall particles no fluid can reach (no ghost node; they keep `rho0` under mDBC).
    pub buried_walls: usize,
}

/// Number of lattice points of spacing `dp` with centres `dp/2` inside `[lo, hi]`.
/// A tolerance of 1e-6 dp absorbs round-off in `(hi - lo)/dp`.
pub fn lattice_count(lo: f64, hi: f64, dp: f64) -> usize {
    let n = ((hi - lo) / dp + 1e-6).floor();
    if n > 0.0 {
        n as usize
    } else {
        0
    }
}

/// Lattice points `lo + dp/2 + i dp` filling the box `[lo, hi]` in `dim` dimensions.
pub fn fill_box(lo: &[f64], hi: &[f64], dp: f64, dim: usize, out: &mut Vec<[f64; 3]>) {
    let mut n = [1usize; 3];
    for d in 0..dim {
        n[d] = lattice_count(lo[d], hi[d], dp);
    }
    for k in 0..n[2] {
        for j in 0..n[1] {
            for i in 0..n[0] {
                let idx = [i, j, k];
                let mut p = [0.0; 3];
                for d in 0..dim {
                    p[d] = lo[d] + dp * (0.5 + idx[d] as f64);
                }
                out.push(p);
            }
        }
    }
}

/// Wall particles of a tank with inner box `[lo, hi]`: `layers` layers at `dp/2, 3dp/2, ...`
/// outside each face, corners filled; with `open_top`, nothing above `hi` in the vertical axis
/// (the side walls end at the tank's top).
///
/// The walls are the points of the outer lattice (the inner one continued `layers` spacings
/// out, `olo + dp (1/2 + i)`, `olo = lo - layers dp`, in [`fill_box`]'s order: x fastest) that
/// are not strictly inside the inner box (by `1e-9 dp`). Only those are visited: along each axis
/// the interior indices are one contiguous range ([`TankLattice`]), and the rows inside it in
/// the other axes skip it, so the cost is that of the walls, never of the interior.
pub fn tank_walls(
    lo: &[f64],
    hi: &[f64],
    dp: f64,
    dim: usize,
    layers: u32,
    open_top: bool,
    out: &mut Vec<[f64; 3]>,
) {
    let lat = TankLattice::new(lo, hi, dp, dim, layers, open_top);
    let [n0, n1, n2] = lat.n;
    let inside = |d: usize, i: usize| i >= lat.interior[d].0 && i < lat.interior[d].1;
    let point = |idx: [usize; 3]| {
        let mut p = [0.0; 3];
        for d in 0..dim {
            p[d] = lat.olo[d] + dp * (0.5 + idx[d] as f64);
        }
        p
    };
    let (a0, b0) = lat.interior[0];
    for k in 0..n2 {
        for j in 0..n1 {
            if inside(1, j) && inside(2, k) {
                // a row through the interior: only its two ends are wall
                out.extend((0..a0.min(n0)).map(|i| point([i, j, k])));
                out.extend((b0.max(a0).min(n0)..n0).map(|i| point([i, j, k])));
            } else {
                out.extend((0..n0).map(|i| point([i, j, k])));
            }
        }
    }
}

/// A tank's outer lattice: its corner, its size and, per axis, the range of indices strictly
/// inside the inner box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TankLattice {
    /// Lower corner of the outer box, `lo - layers dp` (padded with zeros).
    pub olo: [f64; 3],
    /// Lattice points per axis of the outer box (1 beyond `dim`).
    pub n: [usize; 3],
    /// Per axis, the indices `a..b` whose coordinate lies strictly inside `(lo, hi)` by
    /// `1e-9 dp` (`0..1` beyond `dim`, so that the other axes decide alone).
    pub interior: [(usize, usize); 3],
}

impl TankLattice {
    /// The lattice of [`tank_walls`]'s tank. Allocates nothing; `O(log n)` per axis.
    pub fn new(lo: &[f64], hi: &[f64], dp: f64, dim: usize, layers: u32, open_top: bool) -> Self {
        let t = layers as f64 * dp;
        let mut olo = [0.0; 3];
        let mut ohi = [0.0; 3];
        for d in 0..dim {
            olo[d] = lo[d] - t;
            ohi[d] = hi[d] + t;
        }
        if open_top {
            ohi[dim - 1] = hi[dim - 1];
        }
        let eps = 1e-9 * dp;
        let mut n = [1usize; 3];
        let mut interior = [(0usize, 1usize); 3];
        for d in 0..dim {
            n[d] = lattice_count(olo[d], ohi[d], dp);
            let x = |i: usize| olo[d] + dp * (0.5 + i as f64);
            // the coordinate never decreases with i, so each test flips once: bisect for it
            let a = first_index(n[d], |i| x(i) > lo[d] + eps);
            let b = first_index(n[d], |i| x(i) >= hi[d] - eps);
            interior[d] = (a, b.max(a));
        }
        Self { olo, n, interior }
    }

    /// Number of wall points: the outer lattice's less the interior's, summed as the slabs
    /// `prod_{e<d} m_e (n_d - m_d) prod_{e>d} n_e` (`m` the interior sizes) so that no term
    /// cancels; in `f64`, exact below 2^53 and never overflowing.
    pub fn wall_count(&self) -> f64 {
        let m: [f64; 3] = std::array::from_fn(|d| {
            let (a, b) = self.interior[d];
            b.min(self.n[d]).saturating_sub(a) as f64
        });
        let n = self.n.map(|n| n as f64);
        (0..3)
            .map(|d| m[..d].iter().product::<f64>() * (n[d] - m[d]) * n[d + 1..].iter().product::<f64>())
            .sum()
    }
}

/// The first `i` in `0..n` for which `test` holds, `test` false then true along `0..n`;
/// `n` when it never holds.
fn first_index(n: usize, test: impl Fn(usize) -> bool) -> usize {
    let (mut lo, mut hi) = (0usize, n);
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if test(mid) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    lo
}

/// Hydrostatic density `rho0 (1 + rho0 g depth / B)^(1/gamma)` with `B = rho0 c0^2 / gamma`.
pub fn hydrostatic_density(rho0: f64, c0: f64, g: f64, depth: f64) -> f64 {
    let gamma = crate::eos::GAMMA;
    let b = rho0 * c0 * c0 / gamma;
    rho0 * (1.0 + rho0 * g * depth / b).powf(1.0 / gamma)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_fill_counts_and_offsets() {
        let mut v = Vec::new();
        fill_box(&[0.0, 0.0], &[1.0, 2.0], 0.1, 2, &mut v);
        assert_eq!(v.len(), 10 * 20);
        assert!((v[0][0] - 0.05).abs() < 1e-12 && (v[0][1] - 0.05).abs() < 1e-12);
        let last = v.last().unwrap();
        assert!((last[0] - 0.95).abs() < 1e-12 && (last[1] - 1.95).abs() < 1e-12);
    }

    #[test]
    fn tank_layers_and_open_top() {
        // 1 x 1 box, dp 0.1, 2 layers, open top: bottom 14 x 2, two sides 2 x 10
        let mut v = Vec::new();
        tank_walls(&[0.0, 0.0], &[1.0, 1.0], 0.1, 2, 2, true, &mut v);
        assert_eq!(v.len(), 14 * 2 + 2 * 2 * 10);
        assert!(v.iter().all(|p| p[1] < 1.0));
        let mut closed = Vec::new();
        tank_walls(&[0.0, 0.0], &[1.0, 1.0], 0.1, 2, 2, false, &mut closed);
        assert_eq!(closed.len(), 14 * 14 - 10 * 10);
    }

    /// The tank walls as built before they skipped the interior: the whole outer lattice, less
    /// the points strictly inside the inner box. Kept as the reference the new walk must equal.
    fn tank_walls_reference(
        lo: &[f64],
        hi: &[f64],
        dp: f64,
        dim: usize,
        layers: u32,
        open_top: bool,
    ) -> Vec<[f64; 3]> {
        let t = layers as f64 * dp;
        let mut olo = [0.0; 3];
        let mut ohi = [0.0; 3];
        for d in 0..dim {
            olo[d] = lo[d] - t;
            ohi[d] = hi[d] + t;
        }
        if open_top {
            ohi[dim - 1] = hi[dim - 1];
        }
        let mut all = Vec::new();
        fill_box(&olo[..dim], &ohi[..dim], dp, dim, &mut all);
        let eps = 1e-9 * dp;
        all.into_iter()
            .filter(|p| !(0..dim).all(|d| p[d] > lo[d] + eps && p[d] < hi[d] - eps))
            .collect()
    }

    /// Tanks in 2D and 3D, open and closed, 1 to 5 layers, with corners off the origin and
    /// spacings that are not binary fractions: the walk gives the reference's points bit for
    /// bit, in its order, and [`TankLattice::wall_count`] counts them.
    #[test]
    fn tank_walls_equal_the_whole_lattice_reference() {
        let tanks: [(&[f64], &[f64], f64); 7] = [
            (&[0.0, 0.0], &[1.6, 0.8], 0.02),
            (&[-0.2, 0.0], &[12.0, 1.2], 0.02),
            (&[-0.21, 0.0], &[12.0, 1.2375], 0.04125),
            (&[0.1, -0.3], &[0.4, 0.0], 0.1),
            (&[0.0, 0.0, 0.0], &[1.6, 0.67, 0.6], 0.0335),
            (&[-0.5, 0.25, 1.0], &[0.5, 0.75, 1.3], 0.05),
            (&[0.0, 0.0, 0.0], &[0.3, 0.3, 0.3], 0.1),
        ];
        let mut checked = 0;
        for (lo, hi, dp) in tanks {
            let dim = lo.len();
            for layers in [1, 2, 3, 5] {
                for open_top in [true, false] {
                    let want = tank_walls_reference(lo, hi, dp, dim, layers, open_top);
                    let mut got = Vec::new();
                    tank_walls(lo, hi, dp, dim, layers, open_top, &mut got);
                    let bits =
                        |v: &[[f64; 3]]| -> Vec<[u64; 3]> { v.iter().map(|p| p.map(f64::to_bits)).collect() };
                    assert_eq!(
                        bits(&got),
                        bits(&want),
                        "{lo:?}..{hi:?} dp {dp} layers {layers} open {open_top}"
                    );
                    let count = TankLattice::new(lo, hi, dp, dim, layers, open_top).wall_count();
                    assert_eq!(count, want.len() as f64);
                    checked += want.len();
                }
            }
        }
        assert!(
            checked > 100_000,
            "the configurations cover {checked} wall points"
        );
    }

    /// A tank of 2^40 dp a side (binary fractions, so every size is exact) is counted without
    /// building anything: an open top with 2 layers has the outer lattice 2^40 + 4 wide and
    /// 2^40 + 2 high around a 2^40 x 2^40 interior, so 4 (2^40 + 2) + 2 x 2^40 wall points.
    #[test]
    fn a_huge_tank_is_counted_without_building_it() {
        let side = 1048576.0; // 2^20 m
        let dp = 1.0 / 1048576.0; // 2^-20 m
        let lat = TankLattice::new(&[0.0, 0.0], &[side, side], dp, 2, 2, true);
        let n = 2f64.powi(40);
        assert_eq!(lat.n[..2], [(n + 4.0) as usize, (n + 2.0) as usize]);
        assert_eq!(lat.wall_count(), 4.0 * (n + 2.0) + 2.0 * n);
    }
}
