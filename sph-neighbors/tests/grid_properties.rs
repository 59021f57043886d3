//! Property tests of the cell-linked grid against a brute-force O(n^2) search.
//!
//! For every cloud: the set of pairs the grid yields equals the set `{(x, j) : j included,
//! |x - x_j|^2 < cell_size^2}` found by brute force, with the same `r_ab` and `r^2` (the
//! distance test is the same expression on both sides, so the comparison is exact, even for
//! pairs at exactly `cell_size`). Clouds: random 2D and 3D, particles exactly on cell faces (and
//! a few ulps off them), all in one cell, with excluded particles, with queries far outside the
//! grid, and queries from a second point set. Also: the returned order is a permutation, sorted
//! by cell (monotone cell index, stable within a cell), with the excluded particles at the end in
//! their previous order; sorting is repeatable and independent of the rayon thread count.

use glam::{DVec2, DVec3};
use proptest::prelude::*;
use sph_kernels::Vector;
use sph_neighbors::{permute, CellGrid, GridError};

mod fold_check;

// ---------------------------------------------------------------------------------------------
// helpers
// ---------------------------------------------------------------------------------------------

/// Old indices of the included particles strictly within `cs` of `x`, by brute force.
fn brute_force<V: Vector<Real = f64, Position = V>>(
    positions: &[V],
    excluded: Option<&[bool]>,
    cs: f64,
    x: V,
) -> Vec<usize> {
    let cs2 = cs * cs;
    (0..positions.len())
        .filter(|&j| !excluded.is_some_and(|e| e[j]))
        .filter(|&j| (x - positions[j]).length_squared() < cs2)
        .collect()
}

/// Old indices the grid yields for `x`, sorted; checks the arguments of every call on the way.
fn grid_query<V: Vector<Real = f64, Position = V>>(
    grid: &CellGrid<V>,
    sorted: &[V],
    order: &[u32],
    x: V,
) -> Result<Vec<usize>, TestCaseError> {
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
        prop_assert_eq!(r, x - sorted[j], "r_ab for j = {}", j);
        prop_assert_eq!(r2, r.length_squared(), "r^2 for j = {}", j);
        out.push(order[j] as usize);
    }
    out.sort_unstable();
    let n = out.len();
    out.dedup();
    prop_assert_eq!(n, out.len(), "a neighbour was yielded twice for x = {:?}", x);
    Ok(out)
}

/// The cell of `x` as the grid defines it (origin = lower corner of the included particles,
/// `floor((x - origin) / cell_size)` clamped into the grid), recomputed independently.
fn cell_of<V: Vector<Real = f64, Position = V>>(x: V, origin: V, cs: f64, dims: [usize; 3]) -> usize {
    let inv = 1.0 / cs;
    let mut c = [0usize; 3];
    for (d, cd) in c.iter_mut().enumerate().take(V::DIM) {
        let rel = (x.get(d) - origin.get(d)) * inv;
        *cd = (rel.floor().max(0.0) as usize).min(dims[d] - 1);
    }
    (c[2] * dims[1] + c[1]) * dims[0] + c[0]
}

/// Everything about one cloud: sort, check the permutation and its cell order, then compare
/// the neighbours of every particle and of every extra query point with brute force.
fn check_cloud<V: Vector<Real = f64, Position = V>>(
    positions: &[V],
    excluded: Option<&[bool]>,
    cs: f64,
    queries: &[V],
) -> Result<(), TestCaseError> {
    let n = positions.len();
    let is_excl = |i: usize| excluded.is_some_and(|e| e[i]);
    let mut grid = CellGrid::<V>::new(cs);
    let order = grid.sort(positions, excluded).unwrap().to_vec();
    prop_assert_eq!(grid.order(), &order[..]);

    // a permutation of 0..n
    prop_assert_eq!(order.len(), n);
    let mut seen = vec![false; n];
    for &o in &order {
        prop_assert!(
            (o as usize) < n && !seen[o as usize],
            "not a permutation: {:?}",
            order
        );
        seen[o as usize] = true;
    }

    // included first, excluded at the end in their previous order
    let n_active = (0..n).filter(|&i| !is_excl(i)).count();
    prop_assert_eq!(grid.n_active(), n_active);
    prop_assert!(order[..n_active].iter().all(|&o| !is_excl(o as usize)));
    let tail: Vec<u32> = (0..n as u32).filter(|&i| is_excl(i as usize)).collect();
    prop_assert_eq!(&order[n_active..], &tail[..]);

    // the grid spans the included particles: floor(extent / cs) + 1 cells per axis
    let dims = grid.dims();
    if n_active > 0 {
        let inc = || (0..n).filter(|&i| !is_excl(i)).map(|i| positions[i]);
        let lo = inc().fold(V::splat(f64::INFINITY), V::min_elem);
        let hi = inc().fold(V::splat(f64::NEG_INFINITY), V::max_elem);
        for (d, &nd) in dims.iter().enumerate() {
            let expect = if d < V::DIM {
                ((hi.get(d) - lo.get(d)) * (1.0 / cs)).floor() as usize + 1
            } else {
                1
            };
            prop_assert_eq!(nd, expect, "dims {:?} on axis {}", dims, d);
        }
        // sorted by cell, stable within a cell
        let cells: Vec<usize> = order[..n_active]
            .iter()
            .map(|&o| cell_of(positions[o as usize], lo, cs, dims))
            .collect();
        for k in 1..n_active {
            prop_assert!(
                cells[k - 1] < cells[k] || (cells[k - 1] == cells[k] && order[k - 1] < order[k]),
                "order not grouped by cell (stably) at {}: cells {} {}, old {} {}",
                k,
                cells[k - 1],
                cells[k],
                order[k - 1],
                order[k]
            );
        }
    }

    // reorder with the crate's permute and check it against the definition
    let mut sorted = positions.to_vec();
    let mut scratch = Vec::new();
    permute(&order, &mut sorted, &mut scratch);
    for (i, &o) in order.iter().enumerate() {
        // bit-wise: excluded particles may be NaN
        prop_assert_eq!(bits(sorted[i]), bits(positions[o as usize]));
    }

    // neighbours: every particle (included or not) and every extra point, against brute force
    for x in positions.iter().chain(queries.iter()) {
        let got = grid_query(&grid, &sorted, &order, *x)?;
        let want = brute_force(positions, excluded, cs, *x);
        prop_assert_eq!(&got, &want, "neighbours of {:?} (cell size {})", x, cs);
    }

    // sorting again, on the same grid and on a fresh one, gives the same permutation
    prop_assert_eq!(grid.sort(positions, excluded).unwrap(), &order[..]);
    let mut fresh = CellGrid::<V>::new(cs);
    prop_assert_eq!(fresh.sort(positions, excluded).unwrap(), &order[..]);
    Ok(())
}

/// The bits of the components, so that NaN positions compare equal to themselves.
fn bits<V: Vector<Real = f64, Position = V>>(x: V) -> [u64; 3] {
    x.to_xyz().map(f64::to_bits)
}

/// Moves `x` by `n` ulps (up for n > 0).
fn nudge(x: f64, n: i32) -> f64 {
    let mut x = x;
    for _ in 0..n.abs() {
        x = if n > 0 { next_up(x) } else { -next_up(-x) };
    }
    x
}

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

fn to_v<V: Vector<Real = f64, Position = V>>(p: &[[f64; 3]]) -> Vec<V> {
    p.iter().map(|c| V::from_f64_slice(c)).collect()
}

fn cloud(n: std::ops::Range<usize>) -> impl Strategy<Value = Vec<[f64; 3]>> {
    prop::collection::vec(prop::array::uniform3(-1.0..1.0f64), n)
}

/// A small deterministic generator for the large clouds of the thread-count test.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

// ---------------------------------------------------------------------------------------------
// the properties
// ---------------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Random 2D clouds, box half-side `extent`, any cell size from a fraction of the box to
    /// larger than it; extra query points around the cloud.
    #[test]
    fn random_2d_matches_brute_force(
        p in cloud(0..160),
        q in cloud(0..20),
        extent in 0.01..10.0f64,
        cs_rel in 0.02..1.5f64,
    ) {
        let pos: Vec<DVec2> = to_v::<DVec2>(&p).into_iter().map(|x| x * extent).collect();
        let queries: Vec<DVec2> = to_v::<DVec2>(&q).into_iter().map(|x| x * (1.3 * extent)).collect();
        check_cloud(&pos, None, cs_rel * extent, &queries)?;
    }

    /// Random 3D clouds.
    #[test]
    fn random_3d_matches_brute_force(
        p in cloud(0..160),
        q in cloud(0..20),
        extent in 0.01..10.0f64,
        cs_rel in 0.05..1.5f64,
        shift in prop::array::uniform3(-100.0..100.0f64),
    ) {
        let s = DVec3::from_array(shift);
        let pos: Vec<DVec3> = to_v::<DVec3>(&p).into_iter().map(|x| x * extent + s).collect();
        let queries: Vec<DVec3> = to_v::<DVec3>(&q).into_iter().map(|x| x * (1.3 * extent) + s).collect();
        check_cloud(&pos, None, cs_rel * extent, &queries)?;
    }

    /// Particles exactly on cell faces (integer multiples of the cell size, so pairs at exactly
    /// one cell size, which must not count, are common), some moved a few ulps off the face, some
    /// far from the coordinate origin (`big` cells away, where `x - origin` rounds more). This
    /// found pairs at a computed distance just below the cell size that rounding had put two
    /// cells apart (cs = 1/3, y = 1 and y = 4/3: distance 0.33333333333333326, cells 6 and 8).
    #[test]
    fn on_cell_faces_2d(
        k in prop::collection::vec((prop::array::uniform2(-4i32..=4), prop::array::uniform2(-2i32..=2)), 1..120),
        cs in prop_oneof![Just(0.1), Just(1.0 / 3.0), Just(1.0), Just(0.3), 1e-3..10.0f64],
        nudged in any::<bool>(),
        big in prop_oneof![Just(0i32), -10_000i32..10_000],
    ) {
        let pos: Vec<DVec2> = k
            .iter()
            .map(|(k, u)| {
                let c = |d: usize| nudge((k[d] + big) as f64 * cs, if nudged { u[d] } else { 0 });
                DVec2::new(c(0), c(1))
            })
            .collect();
        check_cloud(&pos, None, cs, &[])?;
    }

    #[test]
    fn on_cell_faces_3d(
        k in prop::collection::vec((prop::array::uniform3(-3i32..=3), prop::array::uniform3(-2i32..=2)), 1..120),
        cs in prop_oneof![Just(0.1), Just(1.0 / 3.0), Just(1.0), Just(0.3), 1e-3..10.0f64],
        nudged in any::<bool>(),
        big in prop_oneof![Just(0i32), -10_000i32..10_000],
    ) {
        let pos: Vec<DVec3> = k
            .iter()
            .map(|(k, u)| {
                let c = |d: usize| nudge((k[d] + big) as f64 * cs, if nudged { u[d] } else { 0 });
                DVec3::new(c(0), c(1), c(2))
            })
            .collect();
        check_cloud(&pos, None, cs, &[])?;
    }

    /// All particles in one cell (the box is smaller than a cell along each axis, though its
    /// diagonal is not, so brute force still rejects some pairs).
    #[test]
    fn all_in_one_cell(
        p in cloud(1..100),
        cs in 1e-3..10.0f64,
        three_d in any::<bool>(),
    ) {
        // side 0.999 cs: (hi - lo) / cs < 1 in every axis
        let scale = 0.999 * cs;
        let unit = |x: f64| 0.5 * (x + 1.0) * scale;
        if three_d {
            let pos: Vec<DVec3> = p.iter().map(|c| DVec3::new(unit(c[0]), unit(c[1]), unit(c[2]))).collect();
            check_cloud(&pos, None, cs, &[])?;
            let mut grid = CellGrid::<DVec3>::new(cs);
            grid.sort(&pos, None).unwrap();
            prop_assert_eq!(grid.dims(), [1, 1, 1]);
        } else {
            let pos: Vec<DVec2> = p.iter().map(|c| DVec2::new(unit(c[0]), unit(c[1]))).collect();
            check_cloud(&pos, None, cs, &[])?;
            let mut grid = CellGrid::<DVec2>::new(cs);
            grid.sort(&pos, None).unwrap();
            prop_assert_eq!(grid.dims(), [1, 1, 1]);
        }
    }

    /// Some particles excluded (including, possibly, all or none): they never appear, n_active
    /// counts the others, the excluded go to the end in their previous order. Excluded
    /// particles may sit anywhere, even far away or at a non-finite position, without
    /// widening the grid or making the sort fail.
    #[test]
    fn excluded_particles(
        p in prop::collection::vec((prop::array::uniform3(-1.0..1.0f64), 0u8..4), 0..150),
        cs in 0.05..1.0f64,
        three_d in any::<bool>(),
    ) {
        // tag 0: excluded at a normal place, 1: excluded far away / non-finite, 2-3: included
        let far = [f64::NAN, f64::INFINITY, 1e300, -1e300];
        let excluded: Vec<bool> = p.iter().map(|(_, t)| *t < 2).collect();
        let raw: Vec<[f64; 3]> = p
            .iter()
            .enumerate()
            .map(|(i, (c, t))| if *t == 1 { [far[i % 4]; 3] } else { *c })
            .collect();
        // queries from the normal places of all of them, excluded ones too
        let queries: Vec<[f64; 3]> = p.iter().map(|(c, _)| *c).collect();
        if three_d {
            check_cloud::<DVec3>(&to_v(&raw), Some(&excluded), cs, &to_v(&queries))?;
        } else {
            check_cloud::<DVec2>(&to_v(&raw), Some(&excluded), cs, &to_v(&queries))?;
        }
    }

    /// Query points far outside the grid (and non-finite ones): no neighbours, no panic.
    #[test]
    fn far_away_queries(
        p in cloud(1..80),
        cs in 0.05..1.0f64,
        dir in prop::array::uniform3(-1.0..1.0f64),
        dist in prop_oneof![3.0..100.0f64, Just(1e15), Just(1e300), Just(f64::MAX)],
    ) {
        let specials = [
            [f64::INFINITY; 3],
            [f64::NEG_INFINITY; 3],
            [f64::NAN; 3],
            [f64::INFINITY, 0.0, f64::NEG_INFINITY],
            [0.0, f64::NAN, 0.0],
        ];
        let mut queries: Vec<[f64; 3]> = specials.to_vec();
        // a point at `dist` cloud radii in some direction, and each axis on its own
        let norm = dir.iter().map(|d| d * d).sum::<f64>().sqrt().max(1e-3);
        queries.push(dir.map(|d| d / norm * dist));
        for a in 0..3 {
            let mut q = [0.0; 3];
            q[a] = dist;
            queries.push(q);
            q[a] = -dist;
            queries.push(q);
        }
        // the cloud fits in the cube [-1, 1]^3, within sqrt(3) of the origin, so every such
        // point is more than 3 - sqrt(3) > 1 > cs from it
        let pos2: Vec<DVec2> = to_v(&p);
        let pos3: Vec<DVec3> = to_v(&p);
        let mut g2 = CellGrid::<DVec2>::new(cs);
        let mut g3 = CellGrid::<DVec3>::new(cs);
        let o2 = g2.sort(&pos2, None).unwrap().to_vec();
        let o3 = g3.sort(&pos3, None).unwrap().to_vec();
        let (mut s2, mut s3, mut scratch2, mut scratch3) = (pos2.clone(), pos3.clone(), Vec::new(), Vec::new());
        permute(&o2, &mut s2, &mut scratch2);
        permute(&o3, &mut s3, &mut scratch3);
        for q in &queries {
            let (x2, x3) = (DVec2::from_f64_slice(q), DVec3::from_f64_slice(q));
            // 2D drops the third component, and the cloud's square reaches sqrt(2) from the
            // origin: test only points more than one (> cs) beyond it in the plane
            if x2.length() > 2f64.sqrt() + 1.0 || !x2.is_finite() {
                prop_assert!(grid_query(&g2, &s2, &o2, x2)?.is_empty(), "2D query {:?}", x2);
            }
            prop_assert!(grid_query(&g3, &s3, &o3, x3)?.is_empty(), "3D query {:?}", x3);
        }
        // and the full comparison on the same cloud, with points just outside the grid too
        let near: Vec<[f64; 3]> = (0..3).map(|a| { let mut q = [0.0; 3]; q[a] = 1.0 + 0.5 * cs; q }).collect();
        check_cloud::<DVec2>(&pos2, None, cs, &to_v(&near))?;
        check_cloud::<DVec3>(&pos3, None, cs, &to_v(&near))?;
    }

    /// Queries from a second point set (fluid particles looking up wall particles): the grid is
    /// built over the walls only, the fluid points lie anywhere around and inside them.
    #[test]
    fn cross_set_queries(
        walls in cloud(0..120),
        fluid in cloud(1..80),
        cs in 0.05..1.0f64,
        fluid_scale in 0.2..3.0f64,
        three_d in any::<bool>(),
        excl_walls in prop::collection::vec(any::<bool>(), 120),
    ) {
        // a wall: flattened in the vertical direction
        let walls: Vec<[f64; 3]> = walls.iter().map(|c| [c[0], c[1], 0.1 * c[2]]).collect();
        let fluid: Vec<[f64; 3]> = fluid.iter().map(|c| c.map(|x| x * fluid_scale)).collect();
        let excl = &excl_walls[..walls.len()];
        if three_d {
            check_cloud::<DVec3>(&to_v(&walls), None, cs, &to_v(&fluid))?;
            check_cloud::<DVec3>(&to_v(&walls), Some(excl), cs, &to_v(&fluid))?;
        } else {
            check_cloud::<DVec2>(&to_v(&walls), None, cs, &to_v(&fluid))?;
            check_cloud::<DVec2>(&to_v(&walls), Some(excl), cs, &to_v(&fluid))?;
        }
    }

    /// A grid reused for a different cloud (more or fewer particles and cells) and then for the
    /// first one again gives what a fresh grid gives: no state leaks between sorts.
    #[test]
    fn reuse_does_not_leak_state(
        a in cloud(0..120),
        b in cloud(0..120),
        cs_a in 0.05..1.0f64,
        scale_b in 0.1..5.0f64,
    ) {
        let pa: Vec<DVec3> = to_v(&a);
        let pb: Vec<DVec3> = to_v::<DVec3>(&b).into_iter().map(|x| x * scale_b).collect();
        let fresh_a = CellGrid::<DVec3>::new(cs_a).sort(&pa, None).unwrap().to_vec();
        let fresh_b = CellGrid::<DVec3>::new(cs_a).sort(&pb, None).unwrap().to_vec();
        let mut grid = CellGrid::<DVec3>::new(cs_a);
        prop_assert_eq!(grid.sort(&pa, None).unwrap(), &fresh_a[..]);
        prop_assert_eq!(grid.sort(&pb, None).unwrap(), &fresh_b[..]);
        prop_assert_eq!(grid.sort(&pa, None).unwrap(), &fresh_a[..]);
        // and the queries still agree with brute force after the reuse
        let mut sorted = pa.clone();
        permute(&fresh_a, &mut sorted, &mut Vec::new());
        for x in &pa {
            prop_assert_eq!(grid_query(&grid, &sorted, &fresh_a, *x)?, brute_force(&pa, None, cs_a, *x));
        }
    }
}

/// Same permutation, cells and neighbour lists with rayon pools of 1, 2 and 4 threads. The
/// clouds are large enough (> 4096 particles, the parallel chunk) for the work to be split.
#[test]
fn independent_of_thread_count() {
    fn run<V: Vector<Real = f64, Position = V>>(
        pos: &[V],
        excl: &[bool],
        cs: f64,
    ) -> (Vec<u32>, usize, [usize; 3], Vec<Vec<usize>>) {
        let mut grid = CellGrid::<V>::new(cs);
        let order = grid.sort(pos, Some(excl)).unwrap().to_vec();
        let mut sorted = pos.to_vec();
        let mut scratch = Vec::new();
        permute(&order, &mut sorted, &mut scratch);
        let lists = pos
            .iter()
            .step_by(97)
            .map(|&x| {
                let mut l = Vec::new();
                grid.for_each_neighbor(x, &sorted, |j, _, _| l.push(order[j] as usize));
                l
            })
            .collect();
        (order, grid.n_active(), grid.dims(), lists)
    }
    fn check<V: Vector<Real = f64, Position = V>>(seed: u64, n: usize) {
        let mut rng = Lcg(seed);
        let pos: Vec<V> = (0..n).map(|_| V::from_fn(|_| 10.0 * rng.next() - 5.0)).collect();
        let excl: Vec<bool> = (0..n).map(|_| rng.next() < 0.05).collect();
        let cs = 0.2 + 0.3 * rng.next();
        let results: Vec<_> = [1, 2, 4]
            .iter()
            .map(|&t| {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(t)
                    .build()
                    .unwrap()
                    .install(|| run(&pos, &excl, cs))
            })
            .collect();
        assert!(results[0].1 > 0 && results[0].1 < n);
        assert!(results[0].3.iter().any(|l| !l.is_empty()));
        for r in &results[1..] {
            assert_eq!(r.0, results[0].0, "permutation differs between thread counts");
            assert_eq!((r.1, r.2), (results[0].1, results[0].2));
            assert_eq!(r.3, results[0].3, "neighbour lists differ between thread counts");
        }
    }
    for seed in 1..=3 {
        check::<DVec2>(seed, 20_000);
        check::<DVec3>(seed + 100, 20_000);
    }
}

/// A non-finite included position is an error naming the first such particle; excluded it is
/// ignored.
#[test]
fn non_finite_positions() {
    let mut pos: Vec<DVec2> = (0..10).map(|i| DVec2::new(i as f64, 0.0)).collect();
    pos[7] = DVec2::new(f64::NAN, 0.0);
    pos[3] = DVec2::new(0.0, f64::INFINITY);
    let mut grid = CellGrid::<DVec2>::new(1.5);
    assert_eq!(grid.sort(&pos, None), Err(GridError::NonFinite { index: 3 }));
    let mut excl = vec![false; 10];
    excl[3] = true;
    assert_eq!(
        grid.sort(&pos, Some(&excl)),
        Err(GridError::NonFinite { index: 7 })
    );
    excl[7] = true;
    let order = grid.sort(&pos, Some(&excl)).unwrap().to_vec();
    assert_eq!(&order[8..], &[3, 7]);
    assert_eq!(grid.n_active(), 8);
}

/// More cells than the limit is an error, also when the cell count overflows `usize` (a
/// particle that flew far away in a blown-up run must not panic or wrap around).
#[test]
fn too_many_cells() {
    let pos: Vec<DVec2> = vec![DVec2::ZERO, DVec2::new(9.5, 9.5)];
    let mut grid = CellGrid::<DVec2>::new(1.0).with_max_cells(50);
    assert_eq!(
        grid.sort(&pos, None),
        Err(GridError::TooManyCells {
            cells: 100,
            limit: 50
        })
    );
    let mut grid = CellGrid::<DVec2>::new(1.0).with_max_cells(100);
    assert!(grid.sort(&pos, None).is_ok());

    for far in [1e7, 1e12, 1e300, f64::MAX] {
        let pos3 = vec![DVec3::ZERO, DVec3::splat(far)];
        let r = CellGrid::<DVec3>::new(1e-3).sort(&pos3, None).map(|o| o.len());
        assert!(
            matches!(r, Err(GridError::TooManyCells { .. })),
            "3D far = {far}: {r:?}"
        );
        let pos2 = vec![DVec2::ZERO, DVec2::splat(far)];
        let r = CellGrid::<DVec2>::new(1e-3).sort(&pos2, None).map(|o| o.len());
        assert!(
            matches!(r, Err(GridError::TooManyCells { .. })),
            "2D far = {far}: {r:?}"
        );
    }
}

/// Empty input, and all particles excluded: a valid empty grid, every query answers nothing.
#[test]
fn empty_and_all_excluded() {
    let mut grid = CellGrid::<DVec3>::new(0.5);
    assert!(grid.sort(&[], None).unwrap().is_empty());
    assert_eq!(grid.n_active(), 0);
    let mut none = true;
    grid.for_each_neighbor(DVec3::ZERO, &[], |_, _, _| none = false);
    assert!(none);

    let pos: Vec<DVec3> = (0..5).map(|i| DVec3::splat(i as f64 * 0.1)).collect();
    let order = grid.sort(&pos, Some(&[true; 5])).unwrap().to_vec();
    assert_eq!(order, vec![0, 1, 2, 3, 4]);
    assert_eq!(grid.n_active(), 0);
    for x in &pos {
        grid.for_each_neighbor(*x, &pos, |_, _, _| none = false);
    }
    assert!(none);
}
