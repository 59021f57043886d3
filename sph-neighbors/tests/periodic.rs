//! Periodic axes of the cell-linked grid, against a brute-force O(n^2) minimum-image search.
//!
//! The brute force tries every image `x_j + k L` (`k` in `{-1, 0, 1}` on each periodic axis, 0 on
//! the others) of every included particle and keeps those strictly within the cell size; it
//! never uses the grid's `L / 2` rule to pick the image. The displacement of image `k` is
//! computed as `(x - x_j) - k L` component by component, the same floating-point operations the
//! grid performs for that image, so neighbour sets and displacements are compared exactly (which
//! is stricter than the 1e-12 relative agreement asked for), even for pairs at exactly the cell
//! size. The brute force also asserts that at most one image of a particle is a neighbour (what
//! `n >= 3` cells per period guarantees). Queries from outside the periods are compared exactly
//! with the brute force at `wrap(q)`, and their displacements with the plain `q - x_j - k L` to
//! 1e-12 relative (there the arithmetic differs).
//!
//! Clouds: 2D and 3D, a random subset of periodic axes (none and all included), random periods
//! of 3 to 8 cells (3 often), particles exactly at `lo`, a few ulps above `lo`, a few ulps below
//! `hi`, on cell faces, and uniform; excluded particles anywhere (outside the periods too).

use glam::{DVec2, DVec3};
use proptest::prelude::*;
use sph_kernels::Vector;
use sph_neighbors::{permute, CellGrid, GridError};

mod fold_check;

// ---------------------------------------------------------------------------------------------
// helpers
// ---------------------------------------------------------------------------------------------

/// The period `(lo, hi)` of each axis, `None` where it is not periodic.
type Periods = [Option<(f64, f64)>; 3];

/// The next float above `x` (`f64::next_up` is newer than the crate's rust-version).
fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        x
    } else if x == 0.0 {
        f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

/// The next float below `x`.
fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// Moves `x` by `n` ulps (up for n > 0).
fn nudge(x: f64, n: i32) -> f64 {
    let mut x = x;
    for _ in 0..n.abs() {
        x = if n > 0 { next_up(x) } else { next_down(x) };
    }
    x
}

/// Every included particle with an image strictly within `cs` of `x`: `(old index, x - x_j - k L)`,
/// sorted by index. Fails if two images of one particle are neighbours.
fn brute_force<V: Vector<Real = f64, Position = V>>(
    positions: &[V],
    excluded: Option<&[bool]>,
    periods: &Periods,
    cs: f64,
    x: V,
) -> Result<Vec<(usize, V)>, TestCaseError> {
    let cs2 = cs * cs;
    let len = |d: usize| periods[d].map_or(0.0, |(lo, hi)| hi - lo);
    // the shifts: 3^DIM combinations, those with k != 0 on a non-periodic axis skipped
    let n_shift = 3usize.pow(V::DIM as u32);
    let mut out = Vec::new();
    for (j, &xj) in positions.iter().enumerate() {
        if excluded.is_some_and(|e| e[j]) {
            continue;
        }
        let mut found = 0;
        for s in 0..n_shift {
            let k = |d: usize| ((s / 3usize.pow(d as u32)) % 3) as i32 - 1;
            if (0..V::DIM).any(|d| k(d) != 0 && periods[d].is_none()) {
                continue;
            }
            let r = V::from_fn(|d| (x.get(d) - xj.get(d)) - k(d) as f64 * len(d));
            if r.length_squared() < cs2 {
                found += 1;
                out.push((j, r));
            }
        }
        prop_assert!(
            found <= 1,
            "{} images of particle {} within {} of {:?}",
            found,
            j,
            cs,
            x
        );
    }
    Ok(out)
}

/// What the grid yields for `x`: `(old index, r)` sorted by index; checks `j < n_active`, that
/// `r^2` is the squared length of `r`, and that no particle is yielded twice.
fn grid_query<V: Vector<Real = f64, Position = V>>(
    grid: &CellGrid<V>,
    sorted: &[V],
    order: &[u32],
    x: V,
) -> Result<Vec<(usize, V)>, TestCaseError> {
    let mut hits = Vec::new();
    grid.for_each_neighbor(x, sorted, |j, r, r2| hits.push((j, r, r2)));
    fold_check::fold_agrees_with(grid, sorted, x, &hits)?;
    let mut out = Vec::with_capacity(hits.len());
    for &(j, r, r2) in &hits {
        prop_assert!(
            j < grid.n_active(),
            "yielded j = {} >= n_active = {}",
            j,
            grid.n_active()
        );
        prop_assert_eq!(r2, r.length_squared(), "r^2 for j = {}", j);
        out.push((order[j] as usize, r));
    }
    out.sort_by_key(|h| h.0);
    for w in out.windows(2) {
        prop_assert!(w[0].0 != w[1].0, "particle {} yielded twice for {:?}", w[0].0, x);
    }
    Ok(out)
}

/// A grid of cell size `cs` with the given periods, sorted over `positions`.
fn periodic_grid<V: Vector<Real = f64, Position = V>>(
    positions: &[V],
    excluded: Option<&[bool]>,
    periods: &Periods,
    cs: f64,
) -> (CellGrid<V>, Vec<u32>, Vec<V>) {
    let mut grid = CellGrid::<V>::new(cs);
    for (d, p) in periods.iter().enumerate().take(V::DIM) {
        if let Some((lo, hi)) = *p {
            grid.set_periodic(d, lo, hi).unwrap();
        }
    }
    let order = grid.sort(positions, excluded).unwrap().to_vec();
    let mut sorted = positions.to_vec();
    permute(&order, &mut sorted, &mut Vec::new());
    (grid, order, sorted)
}

/// Sorts, then compares the neighbours of every particle (at its own position, which lies in
/// the periods) and of every query point with brute force.
fn check_cloud<V: Vector<Real = f64, Position = V>>(
    positions: &[V],
    excluded: Option<&[bool]>,
    periods: &Periods,
    cs: f64,
    queries: &[V],
) -> Result<(), TestCaseError> {
    let (grid, order, sorted) = periodic_grid(positions, excluded, periods, cs);
    let n_active = (0..positions.len())
        .filter(|&i| !excluded.is_some_and(|e| e[i]))
        .count();
    prop_assert_eq!(grid.n_active(), n_active);
    for (i, x) in positions.iter().enumerate() {
        if excluded.is_some_and(|e| e[i]) {
            continue;
        }
        let got = grid_query(&grid, &sorted, &order, *x)?;
        let want = brute_force(positions, excluded, periods, cs, *x)?;
        prop_assert_eq!(&got, &want, "neighbours of particle {} at {:?}, cs {}", i, x, cs);
    }
    for &q in queries {
        let w = grid.wrap(q);
        for (d, p) in periods.iter().enumerate().take(V::DIM) {
            match *p {
                Some((lo, hi)) => prop_assert!(lo <= w.get(d) && w.get(d) < hi, "wrap {:?} -> {:?}", q, w),
                None => prop_assert_eq!(w.get(d).to_bits(), q.get(d).to_bits()),
            }
        }
        let got = grid_query(&grid, &sorted, &order, q)?;
        let want = brute_force(positions, excluded, periods, cs, w)?;
        prop_assert_eq!(&got, &want, "neighbours of query {:?} (wrapped {:?})", q, w);
        // the displacement from the unwrapped query: q - x_j - k L with k the nearest integer
        // to (q - x_j) / L; wrap and subtraction each round by half an ulp of the coordinates
        // (a handful of operations), so 1e-12 of max(|q|, |lo|, |hi|), ~4500 ulps, is the
        // 1e-12 relative agreement asked for with a wide margin over the rounding
        for &(j, r) in &got {
            for (d, p) in periods.iter().enumerate().take(V::DIM) {
                let raw = q.get(d) - positions[j].get(d);
                let (naive, scale) = match *p {
                    Some((lo, hi)) => {
                        let len = hi - lo;
                        (
                            raw - (raw / len).round() * len,
                            q.get(d).abs().max(lo.abs()).max(hi.abs()),
                        )
                    }
                    None => (raw, q.get(d).abs()),
                };
                prop_assert!(
                    (r.get(d) - naive).abs() <= 1e-12 * scale.max(1.0),
                    "axis {}: grid {} vs q - x_j - kL = {} (query {:?}, particle {})",
                    d,
                    r.get(d),
                    naive,
                    q,
                    j
                );
            }
        }
    }
    Ok(())
}

/// One coordinate in `[lo, hi)` from a mode: uniform, exactly `lo`, `k` ulps above `lo`, `k`
/// ulps below `hi`, or on a cell face `lo + m L / n`.
fn coordinate(lo: f64, hi: f64, n: usize, u: f64, mode: u8, k: u32) -> f64 {
    let len = hi - lo;
    let v = match mode {
        0..=3 => lo + u * len,
        4 => lo,
        5 => nudge(lo, 1 + (k % 4) as i32),
        6 => nudge(hi, -1 - (k % 4) as i32),
        _ => lo + (k as usize % n) as f64 * (len / n as f64),
    };
    // lo + u L may round up to hi: the largest float below hi stands for it
    if v >= hi {
        next_down(hi)
    } else {
        v.max(lo)
    }
}

/// Raw material of one axis: `(lo, cells, fractional cell, periodic)`.
fn axis() -> impl Strategy<Value = (f64, usize, f64, bool)> {
    (
        -50.0..50.0f64,
        prop_oneof![Just(3usize), 3usize..9],
        1e-6..(1.0 - 1e-6),
        any::<bool>(),
    )
}

/// Raw material of one coordinate: `(u, mode, k)` for [`coordinate`].
type RawCoord = (f64, u8, u32);

/// Raw material of one particle: a coordinate per axis, and a tag (0, 1: excluded; see `run_case`).
type RawParticle = ([RawCoord; 3], u8);

/// Raw material of particles.
fn particles(n: std::ops::Range<usize>) -> impl Strategy<Value = Vec<RawParticle>> {
    prop::collection::vec(
        (prop::array::uniform3((0.0..1.0f64, 0u8..8, any::<u32>())), 0u8..8),
        n,
    )
}

/// Builds a cloud and its queries from the raw material and runs [`check_cloud`].
fn run_case<V: Vector<Real = f64, Position = V>>(
    axes: [(f64, usize, f64, bool); 3],
    cs: f64,
    raw: &[RawParticle],
    raw_q: &[[(f64, i32); 3]],
) -> Result<(), TestCaseError> {
    let mut periods: Periods = [None; 3];
    // the box of each axis: the period where periodic, the range the particles fill else
    let mut boxes = [(0.0, 0.0, 0usize); 3];
    for (d, &(lo, n, frac, periodic)) in axes.iter().enumerate().take(V::DIM) {
        let hi = lo + cs * (n as f64 + frac);
        boxes[d] = (lo, hi, n);
        if periodic {
            periods[d] = Some((lo, hi));
        }
    }
    // tag 0: excluded, somewhere far outside the box (even outside the periods); 1: excluded,
    // inside; else included
    let excluded: Vec<bool> = raw.iter().map(|(_, t)| *t < 2).collect();
    let positions: Vec<V> = raw
        .iter()
        .map(|(c, t)| {
            V::from_fn(|d| {
                let (lo, hi, n) = boxes[d];
                if *t == 0 {
                    hi + 1e3 * (1.0 + c[d].0)
                } else {
                    coordinate(lo, hi, n, c[d].0, c[d].1, c[d].2)
                }
            })
        })
        .collect();
    // queries: `m` periods away on periodic axes (m = 0: inside), and beyond the box on the
    // others (up to 2 box lengths either side, so often outside the grid)
    let queries: Vec<V> = raw_q
        .iter()
        .map(|q| {
            V::from_fn(|d| {
                let (lo, hi, _) = boxes[d];
                let (u, m) = q[d];
                let len = hi - lo;
                if periods[d].is_some() {
                    lo + u * len + m as f64 * len
                } else {
                    lo + (5.0 * u - 2.0) * len
                }
            })
        })
        .collect();
    let (grid, _, _) = periodic_grid(&positions, Some(&excluded), &periods, cs);
    for (d, &(lo, n, frac, _)) in axes.iter().enumerate().take(V::DIM) {
        if let Some((_, hi)) = periods[d] {
            // L / cs = n + frac with frac in [1e-6, 1 - 1e-6]: floor is n despite the rounding
            prop_assert_eq!(grid.dims()[d], n, "cells on periodic axis {} (frac {})", d, frac);
            prop_assert_eq!(grid.periodic(d), Some((lo, hi)));
        } else {
            prop_assert_eq!(grid.periodic(d), None);
        }
    }
    check_cloud(&positions, Some(&excluded), &periods, cs, &queries)
}

fn queries(n: std::ops::Range<usize>) -> impl Strategy<Value = Vec<[(f64, i32); 3]>> {
    prop::collection::vec(prop::array::uniform3((0.0..1.0f64, -3i32..=3)), n)
}

// ---------------------------------------------------------------------------------------------
// the properties
// ---------------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Random 2D clouds, random periodic axes (none, one or both).
    #[test]
    fn periodic_2d_matches_brute_force(
        a in prop::array::uniform3(axis()),
        cs in 0.01..5.0f64,
        p in particles(0..150),
        q in queries(0..20),
    ) {
        run_case::<DVec2>(a, cs, &p, &q)?;
    }

    /// Random 3D clouds, random periodic axes (none to all three).
    #[test]
    fn periodic_3d_matches_brute_force(
        a in prop::array::uniform3(axis()),
        cs in 0.01..5.0f64,
        p in particles(0..150),
        q in queries(0..20),
    ) {
        run_case::<DVec3>(a, cs, &p, &q)?;
    }

    /// Dense clouds in exactly three cells per periodic axis, all axes periodic: every cell is
    /// a neighbour cell of every other, in both directions; a pair must still come once, with
    /// its one image within the support.
    #[test]
    fn three_cells_all_periodic(
        lo in prop::array::uniform3(-50.0..50.0f64),
        frac in prop::array::uniform3(1e-6..(1.0 - 1e-6)),
        cs in 0.01..5.0f64,
        p in particles(1..120),
        q in queries(0..10),
        three_d in any::<bool>(),
    ) {
        let a = [0, 1, 2].map(|d| (lo[d], 3, frac[d], true));
        if three_d {
            run_case::<DVec3>(a, cs, &p, &q)?;
        } else {
            run_case::<DVec2>(a, cs, &p, &q)?;
        }
    }

    /// wrap: the result lies in [lo, hi), differs from x by a whole number of periods (to
    /// 1e-12 relative to |x|: the rounding of x - m L), keeps a value already inside, and is
    /// idempotent.
    #[test]
    fn wrap_properties(
        lo in -100.0..100.0f64,
        len in 1.0..50.0f64,
        x in prop_oneof![-1e4..1e4f64, -10.0..10.0f64],
        y in -1e6..1e6f64,
    ) {
        let hi = lo + len;
        let len = hi - lo;
        let mut grid = CellGrid::<DVec2>::new(len / 3.5);
        grid.set_periodic(0, lo, hi).unwrap();
        let w = grid.wrap(DVec2::new(x, y));
        prop_assert!(lo <= w.x && w.x < hi, "wrap({}) = {} outside [{}, {})", x, w.x, lo, hi);
        prop_assert_eq!(w.y.to_bits(), y.to_bits(), "non-periodic axis changed");
        let m = (x - w.x) / len;
        prop_assert!((m - m.round()).abs() * len <= 1e-12 * x.abs().max(hi.abs()).max(lo.abs()),
            "wrap({}) = {}: {} periods", x, w.x, m);
        prop_assert_eq!(grid.wrap(w), w);
        if lo <= x && x < hi {
            prop_assert_eq!(w.x.to_bits(), x.to_bits());
        }
    }
}

// ---------------------------------------------------------------------------------------------
// hand-made cases
// ---------------------------------------------------------------------------------------------

/// Exactly three cells (L = 3 cs, exact in binary), particles on the cell faces and just inside
/// both ends, all axes periodic and only one: the full comparison, and the cell counts.
#[test]
fn exactly_three_cells() {
    let (lo, hi, cs) = (-0.75, 0.75, 0.5);
    let coords = [lo, next_up(lo), -0.25, 0.0, 0.25, next_down(0.75), 0.7, -0.7];
    let pos2: Vec<DVec2> = coords
        .iter()
        .flat_map(|&x| coords.iter().map(move |&y| DVec2::new(x, y)))
        .collect();
    let mut pos3 = Vec::new();
    for &x in &coords {
        for &y in coords.iter().step_by(2) {
            for &z in coords.iter().skip(1).step_by(3) {
                pos3.push(DVec3::new(x, y, z));
            }
        }
    }
    for periods in [
        [Some((lo, hi)); 3],
        [Some((lo, hi)), None, None],
        [None, Some((lo, hi)), Some((lo, hi))],
    ] {
        check_cloud(&pos2, None, &periods, cs, &[DVec2::new(hi, 3.0 * hi)]).unwrap();
        check_cloud(&pos3, None, &periods, cs, &[DVec3::new(hi, lo, 5.0)]).unwrap();
        let (grid, _, _) = periodic_grid(&pos3, None, &periods, cs);
        for d in 0..3 {
            if periods[d].is_some() {
                assert_eq!(grid.dims()[d], 3, "axis {d} of {periods:?}");
            }
        }
    }
}

/// Hand-computed images: in a [0, 3)^2 box of three unit cells, (0.05, 0.05) and (2.95, 2.95)
/// are neighbours through the corner, r = (0.1, 0.1) (to rounding of 2.95: 1e-15); with only
/// x periodic they are not (|r_y| = 2.9); a pair across x alone has r = (-0.2, 0).
#[test]
fn images_across_the_corner() {
    let pos = vec![
        DVec2::new(0.05, 0.05),
        DVec2::new(2.95, 2.95),
        DVec2::new(2.85, 0.05),
    ];
    let mut grid = CellGrid::<DVec2>::new(1.0);
    grid.set_periodic(0, 0.0, 3.0).unwrap();
    grid.set_periodic(1, 0.0, 3.0).unwrap();
    let order = grid.sort(&pos, None).unwrap().to_vec();
    let mut sorted = pos.clone();
    permute(&order, &mut sorted, &mut Vec::new());
    let hits = |grid: &CellGrid<DVec2>, x: DVec2| {
        let mut h = Vec::new();
        grid.for_each_neighbor(x, &sorted, |j, r, r2| h.push((order[j], r, r2)));
        h.sort_by_key(|h| h.0);
        h
    };
    let h = hits(&grid, pos[0]);
    assert_eq!(h.len(), 3, "{h:?}");
    assert_eq!(h[0].1, DVec2::ZERO);
    assert!(
        (h[1].1 - DVec2::new(0.1, 0.1)).abs().max_element() < 1e-15,
        "{h:?}"
    );
    assert!(
        (h[2].1 - DVec2::new(0.2, 0.0)).abs().max_element() < 1e-15,
        "{h:?}"
    );
    assert_eq!(h[1].2, h[1].1.length_squared());
    // from the other side the displacement flips
    let h = hits(&grid, pos[1]);
    assert!(
        (h[0].1 - DVec2::new(-0.1, -0.1)).abs().max_element() < 1e-15,
        "{h:?}"
    );
    // a query three periods away sees the same
    let h2 = hits(&grid, pos[1] + DVec2::new(9.0, -6.0));
    assert_eq!(h2.len(), h.len());

    // only x periodic: (2.95, 2.95) is far in y
    grid.clear_periodic(1);
    assert_eq!(grid.periodic(1), None);
    assert_eq!(grid.periodic(0), Some((0.0, 3.0)));
    let order = grid.sort(&pos, None).unwrap().to_vec();
    let mut sorted = pos.clone();
    permute(&order, &mut sorted, &mut Vec::new());
    let mut h = Vec::new();
    grid.for_each_neighbor(pos[0], &sorted, |j, r, _| h.push((order[j], r)));
    h.sort_by_key(|h| h.0);
    assert_eq!(h.len(), 2, "{h:?}");
    assert_eq!(h[1].0, 2);
    assert!((h[1].1 - DVec2::new(0.2, 0.0)).abs().max_element() < 1e-15);
}

/// A small deterministic generator for the sweep below.
struct Lcg(u64);

impl Lcg {
    /// Uniform in [0, 1).
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform integer in [a, b).
    fn int(&mut self, a: usize, b: usize) -> usize {
        a + (self.next() * (b - a) as f64) as usize % (b - a)
    }
}

/// Pairs one support radius apart across the ends of the period, on cell faces and a few ulps
/// off them, in periods of exactly `n` support radii (cells as narrow as allowed), of 3 to 20
/// and of 1e3 to 1e5 cells. Across the period the displacement `fl(x - x_j) + L` carries the
/// rounding of `x - x_j ~ L`, up to `eps L / 2`: with the slack of the non-periodic query (a few
/// ulps of the cell coordinate of `x`, ~0 at `lo`) the grid missed such pairs, computed just
/// inside the support but two cells apart. About one long period in 300 at a random offset has
/// such a pair (a search in f64 arithmetic outside this crate), so 3000 are swept (about 10
/// such periods expected); the first case below is one of them, kept by hand.
#[test]
fn faces_across_the_period() {
    // found by the search: x = lo + 4 ulps, x_j = x - cs + L = 157024.63122545616, whose cell
    // coordinate rounds to 26478.999999999996 (cell n - 2), at computed distance
    // 5.894701398996403 < cs
    let (lo, cs) = (938.8328814101576, 5.894701398997167);
    let hi = lo + 26480.0 * cs;
    let mut grid = CellGrid::<DVec2>::new(cs);
    grid.set_periodic(0, lo, hi).unwrap();
    let x = nudge(lo, 4);
    let pos = vec![DVec2::new(x, 0.0), grid.wrap(DVec2::new(x - cs, 0.0))];
    assert_eq!(pos[1].x, 157024.63122545616);
    let periods = [Some((lo, hi)), None, None];
    check_cloud(&pos, None, &periods, cs, &[]).unwrap();
    let (grid, _, sorted) = periodic_grid(&pos, None, &periods, cs);
    assert_eq!(grid.dims()[0], 26480);
    let mut n = 0;
    grid.for_each_neighbor(pos[0], &sorted, |_, _, _| n += 1);
    assert_eq!(n, 2, "x and its neighbour across the period");

    let mut rng = Lcg(7);
    let mut pairs_found = 0;
    for case in 0..3500 {
        // 3000 long periods at a random offset (lo = 0 or -0.5 never showed the miss: the
        // rounding of x - x_j is then small), 500 short ones with more positions per period
        let long = case < 3000;
        let lo = match case % 3 {
            0 if !long => 0.0,
            1 if !long => -0.5,
            _ => 2e3 * rng.next() - 1e3,
        };
        let cs = if long {
            1e-3 + 10.0 * rng.next()
        } else {
            [0.1, 1.0 / 3.0, 0.3, 1e-3 + 10.0 * rng.next()][rng.int(0, 4)]
        };
        let n0 = if long {
            rng.int(1000, 100_000)
        } else {
            rng.int(3, 21)
        };
        let hi = lo + n0 as f64 * cs;
        let mut grid = CellGrid::<DVec2>::new(cs);
        // n0 cs may round below n0 support radii, leaving fewer than 3 cells
        if grid.set_periodic(0, lo, hi).is_err() {
            continue;
        }
        let w = (hi - lo) / n0 as f64;
        let faces = if long {
            vec![0, n0]
        } else {
            vec![0, 1, n0 - 2, n0 - 1, n0, rng.int(0, n0)]
        };
        let mut pos = Vec::new();
        for k in faces {
            for u in -3..=3 {
                let x = nudge(lo + k as f64 * w, u);
                for xj in [x - cs, x + cs] {
                    pos.push(grid.wrap(DVec2::new(x, 0.0)));
                    pos.push(grid.wrap(DVec2::new(nudge(xj, rng.int(0, 5) as i32 - 2), 0.0)));
                }
            }
        }
        let periods = [Some((lo, hi)), None, None];
        check_cloud(&pos, None, &periods, cs, &[])
            .unwrap_or_else(|e| panic!("case {case}: lo {lo}, hi {hi}, cs {cs}: {e}"));
        let (grid, _, sorted) = periodic_grid(&pos, None, &periods, cs);
        grid.for_each_neighbor(pos[0], &sorted, |_, r, _| pairs_found += (r.x != 0.0) as usize);
    }
    // the sweep is not vacuous: the particle at lo sees neighbours (most across the period)
    assert!(pairs_found > 3000, "{pairs_found}");
}

/// wrap at the edges of the period [-1, 2) (L = 3): lo stays, hi and lo - L become lo, the
/// float just below hi stays, the float just below lo becomes the float just below hi (exact:
/// -1 - 2^-52 + 3 = 2 - 2^-52), whole periods away is exact for these binary-exact values,
/// far-away values still land inside, and non-finite values pass through.
#[test]
fn wrap_edge_cases() {
    let mut grid = CellGrid::<DVec2>::new(1.0);
    grid.set_periodic(0, -1.0, 2.0).unwrap();
    let w = |x: f64| grid.wrap(DVec2::new(x, 123.0)).x;
    assert_eq!(w(-1.0), -1.0);
    assert_eq!(w(2.0), -1.0);
    assert_eq!(w(-4.0), -1.0);
    assert_eq!(w(next_down(2.0)), next_down(2.0));
    assert_eq!(w(next_down(-1.0)), next_down(2.0));
    assert_eq!(w(0.5 + 3.0 * 7.0), 0.5);
    assert_eq!(w(0.5 - 3.0 * 7.0), 0.5);
    for k in 1..6 {
        assert_eq!(w(2.0 + 3.0 * k as f64), -1.0, "hi + {k} L");
        assert_eq!(w(-1.0 - 3.0 * k as f64), -1.0, "lo - {k} L");
    }
    for x in [1e300, -1e300, f64::MAX, f64::MIN, 1e17, -1e17, 4.5e15] {
        let v = w(x);
        assert!((-1.0..2.0).contains(&v), "wrap({x}) = {v}");
    }
    assert!(w(f64::NAN).is_nan());
    assert_eq!(w(f64::INFINITY), f64::INFINITY);
    assert_eq!(w(f64::NEG_INFINITY), f64::NEG_INFINITY);
    // the non-periodic axis is left alone
    assert_eq!(grid.wrap(DVec2::new(0.0, 1e300)).y, 1e300);

    // [0, 1): -1e-17 is 1 - 1e-17 mod 1, which rounds to hi = 1: that is lo
    let mut grid = CellGrid::<DVec2>::new(0.25);
    grid.set_periodic(1, 0.0, 1.0).unwrap();
    assert_eq!(grid.wrap(DVec2::new(0.0, -1e-17)).y, 0.0);
    assert_eq!(grid.wrap(DVec2::new(0.0, -0.0)).y.to_bits(), (-0.0f64).to_bits());

    // no periodic axis: the identity
    let plain = CellGrid::<DVec3>::new(1.0);
    let x = DVec3::new(1e300, -5.0, 0.5);
    assert_eq!(plain.wrap(x), x);
}

/// set_periodic rejects what it cannot use, and leaves the axis as it was.
#[test]
fn set_periodic_errors() {
    let mut g2 = CellGrid::<DVec2>::new(1.0);
    assert_eq!(
        g2.set_periodic(2, 0.0, 5.0),
        Err(GridError::BadAxis { axis: 2, dim: 2 })
    );
    let mut g3 = CellGrid::<DVec3>::new(1.0);
    assert_eq!(
        g3.set_periodic(3, 0.0, 5.0),
        Err(GridError::BadAxis { axis: 3, dim: 3 })
    );
    assert!(g3.set_periodic(2, 0.0, 5.0).is_ok());
    assert_eq!(g3.periodic(2), Some((0.0, 5.0)));

    for (lo, hi) in [
        (1.0, 1.0),
        (2.0, 1.0),
        (f64::NAN, 5.0),
        (0.0, f64::INFINITY),
        (f64::NEG_INFINITY, 0.0),
    ] {
        let r = g2.set_periodic(0, lo, hi);
        assert!(
            matches!(r, Err(GridError::BadPeriod { axis: 0, .. })),
            "[{lo}, {hi}): {r:?}"
        );
        assert_eq!(g2.periodic(0), None);
    }

    // three cells of 1.0 need a period of 3.0: 2.999 is too short, 3.0 is enough
    assert_eq!(
        g2.set_periodic(1, 0.0, 2.999),
        Err(GridError::PeriodTooShort {
            axis: 1,
            length: 2.999,
            cell_size: 1.0
        })
    );
    assert_eq!(g2.periodic(1), None);
    assert!(g2.set_periodic(1, 0.0, 3.0).is_ok());
    // a failed call keeps the previous period
    assert!(g2.set_periodic(1, 0.0, 1.0).is_err());
    assert_eq!(g2.periodic(1), Some((0.0, 3.0)));
    // 0.3 / 0.1 is 2.9999999999999996 in f64: the float period is shorter than three cells
    let mut g = CellGrid::<DVec2>::new(0.1);
    assert!(matches!(
        g.set_periodic(0, 0.0, 0.3),
        Err(GridError::PeriodTooShort { .. })
    ));
    // a NaN cell size cannot tile a period
    let mut g = CellGrid::<DVec2>::new(f64::NAN);
    assert!(matches!(
        g.set_periodic(0, 0.0, 1.0),
        Err(GridError::PeriodTooShort { .. })
    ));
    // the error message says why
    let msg = GridError::PeriodTooShort {
        axis: 0,
        length: 2.0,
        cell_size: 1.0,
    }
    .to_string();
    assert!(msg.contains("fewer than 3 cells"), "{msg}");
}

/// sort rejects an included particle outside a period, naming the first one and the axis;
/// excluded ones may be anywhere; NaN is reported as non-finite; a periodic axis with too many
/// cells is TooManyCells.
#[test]
fn sort_errors() {
    let mut grid = CellGrid::<DVec2>::new(1.0);
    grid.set_periodic(1, 0.0, 4.0).unwrap();
    // axis 0 is not periodic: far values are fine there
    let mut pos: Vec<DVec2> = (0..10)
        .map(|i| DVec2::new(100.0 * i as f64, 0.3 * i as f64))
        .collect();
    assert!(grid.sort(&pos, None).is_ok());
    pos[4].y = 4.0; // = hi: outside
    pos[7].y = -1e-300;
    assert_eq!(
        grid.sort(&pos, None),
        Err(GridError::OutsidePeriod { index: 4, axis: 1 })
    );
    let mut excl = vec![false; 10];
    excl[4] = true;
    assert_eq!(
        grid.sort(&pos, Some(&excl)),
        Err(GridError::OutsidePeriod { index: 7, axis: 1 })
    );
    excl[7] = true;
    assert!(grid.sort(&pos, Some(&excl)).is_ok());
    assert_eq!(grid.n_active(), 8);
    // wrapping fixes it
    let wrapped: Vec<DVec2> = pos.iter().map(|&x| grid.wrap(x)).collect();
    assert!(grid.sort(&wrapped, None).is_ok());
    // NaN on the periodic axis: non-finite comes first
    pos[2].y = f64::NAN;
    assert_eq!(grid.sort(&pos, None), Err(GridError::NonFinite { index: 2 }));

    // 1000 x 1000 cells from the periods alone
    let mut grid = CellGrid::<DVec2>::new(1e-3).with_max_cells(1000);
    grid.set_periodic(0, 0.0, 1.0).unwrap();
    grid.set_periodic(1, 0.0, 1.0).unwrap();
    let r = grid.sort(&[DVec2::splat(0.5)], None).map(|o| o.len());
    assert!(
        matches!(r, Err(GridError::TooManyCells { limit: 1000, .. })),
        "{r:?}"
    );
}

/// Changing the periods discards the last sort (its cells no longer fit): queries find nothing
/// and do not panic until the next sort, which then agrees with brute force.
#[test]
fn set_periodic_discards_the_sort() {
    let pos: Vec<DVec3> = (0..64)
        .map(|i| DVec3::new((i % 4) as f64, ((i / 4) % 4) as f64, (i / 16) as f64) * 0.9)
        .collect();
    let mut grid = CellGrid::<DVec3>::new(1.0);
    let order = grid.sort(&pos, None).unwrap().to_vec();
    let mut sorted = pos.clone();
    permute(&order, &mut sorted, &mut Vec::new());
    let count = |g: &CellGrid<DVec3>, s: &[DVec3]| {
        let mut n = 0;
        for x in &pos {
            g.for_each_neighbor(*x, s, |_, _, _| n += 1);
        }
        n
    };
    assert!(count(&grid, &sorted) > 64);
    grid.set_periodic(0, 0.0, 3.6).unwrap();
    assert_eq!(grid.n_active(), 0);
    assert_eq!(count(&grid, &sorted), 0);
    grid.clear_periodic(0);
    assert_eq!(count(&grid, &sorted), 0);
    grid.set_periodic(2, 0.0, 3.6).unwrap();
    let periods = [None, None, Some((0.0, 3.6))];
    check_cloud(&pos, None, &periods, 1.0, &[]).unwrap();
    // clear_periodic of an axis that was not periodic (or does not exist) changes nothing
    let order = grid.sort(&pos, None).unwrap().to_vec();
    let mut sorted = pos.clone();
    permute(&order, &mut sorted, &mut Vec::new());
    let before = count(&grid, &sorted);
    grid.clear_periodic(0);
    grid.clear_periodic(7);
    assert_eq!(count(&grid, &sorted), before);
    assert_eq!(grid.n_active(), 64);
}
