//! Blocks of pairs: a particle's neighbour candidates gathered into structure-of-arrays buffers,
//! their terms computed in one loop with no dependence between iterations, which the compiler
//! turns into SIMD lanes (with the instruction set chosen at run time, [`Isa`]), then added to
//! the sums one by one in the order they were gathered.
//!
//! A block takes every candidate of a row of cells with its cut-off test as a flag: the
//! candidate is written at the block's end and the end moves on only where the flag is set, so
//! the scan has no branch per candidate. At a flush the block gathers the neighbours' fields by
//! index ([`NeighbourSource`]), computes the terms of all its pairs in lanes, and folds them
//! into the sums.
//!
//! The arithmetic of a pair is [`PairTerms::term`], the function the pair-by-pair path uses,
//! and the sums take the terms in the same order ([`PairSums::take`]), so a block computes
//! bitwise what a pair-by-pair loop does: SIMD lanes round each IEEE operation exactly as the
//! scalar unit does, and Rust never contracts `a * b + c` into a fused multiply-add on its own.

use crate::pair::{Centre, Neighbour, PairSums, PairTerm, PairTerms};
use crate::viscosity::Viscosity;
#[cfg(target_arch = "x86_64")]
use compaction::compact_avx2;
use compaction::{compact_scalar, IDX_LEN};
use sph_ddt::DensityDiffusion;
use sph_kernels::{with_kernel, AnyKernel, Components, Kernel, KernelFn, Real, Vector};
use sph_neighbors::CellGrid;
use std::sync::OnceLock;

mod compaction;
mod prepass;

pub(crate) use prepass::PrepassCentre;

/// Pairs per block: enough for the lanes to pay for the loops around them, few enough that the
/// buffers stay in the L1 cache (2D: about 20 neighbours a particle, 3D about 100).
pub(crate) const BLOCK: usize = 64;

/// The multiple of pairs a block's terms are computed for ([`PairBlock::compute`]): two vector
/// iterations of AVX2's lanes, 8 pairs of `f64` or 16 of `f32` (`64 / size_of::<R>()`). A larger
/// multiple computes more pairs that are never summed (3D's last block of a particle); a smaller
/// one leaves pairs to the scalar epilogue. [`BLOCK`] is a multiple of both.
const fn pad<R>() -> usize {
    64 / core::mem::size_of::<R>()
}
const _: () = assert!(BLOCK % pad::<f32>() == 0 && BLOCK % pad::<f64>() == 0);

/// The instruction set the pair arithmetic runs with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// The target's baseline: SSE2 on x86-64 (two `f64` lanes), NEON on aarch64.
    Baseline,
    /// x86-64 with AVX2, FMA and POPCNT (four `f64` lanes).
    #[cfg(target_arch = "x86_64")]
    Avx2,
}

impl Isa {
    /// The instruction set the solver uses on this processor: the widest compiled in that it
    /// has, unless the environment variable `SPH_ISA=baseline` asks for the baseline (to
    /// measure what the wider one gains). Detected once per process.
    pub fn current() -> Self {
        static ISA: OnceLock<Isa> = OnceLock::new();
        *ISA.get_or_init(|| {
            if std::env::var("SPH_ISA").is_ok_and(|v| v.eq_ignore_ascii_case("baseline")) {
                return Isa::Baseline;
            }
            Self::widest()
        })
    }

    /// The widest instruction set compiled in that this processor has.
    pub fn widest() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if std::is_x86_feature_detected!("avx2")
                && std::is_x86_feature_detected!("fma")
                && std::is_x86_feature_detected!("popcnt")
            {
                return Isa::Avx2;
            }
        }
        Isa::Baseline
    }

    /// Its name in reports.
    pub fn name(self) -> &'static str {
        match self {
            Isa::Baseline if cfg!(target_arch = "x86_64") => "SSE2",
            Isa::Baseline if cfg!(target_arch = "aarch64") => "NEON",
            Isa::Baseline => "baseline",
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => "AVX2+FMA",
        }
    }
}

/// `r2[j] = |x - row[j]|^2` for a row of at most [`BLOCK`] positions, in lanes: the difference
/// of the positions (double precision), then its square in `V`'s precision.
#[inline(always)]
fn distances<V: Vector>(r2: &mut [V::Real; BLOCK], x: V::Position, row: &[V::Position], isa: Isa) {
    match isa {
        Isa::Baseline => distances_lanes::<V>(r2, x, row),
        // SAFETY: `Isa::Avx2` is only chosen on a processor that has AVX2 and FMA.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { distances_avx2::<V>(r2, x, row) },
    }
}

/// [`distances_lanes`] compiled for AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn distances_avx2<V: Vector>(r2: &mut [V::Real; BLOCK], x: V::Position, row: &[V::Position]) {
    distances_lanes::<V>(r2, x, row)
}

/// The loop of [`distances`].
#[inline(always)]
fn distances_lanes<V: Vector>(r2: &mut [V::Real; BLOCK], x: V::Position, row: &[V::Position]) {
    for (d2, &xj) in r2.iter_mut().zip(row) {
        *d2 = V::from_position(x - xj).length_squared();
    }
}

/// Stores the components of `v` at `i` of per-component arrays. Written out rather than as a
/// loop over the components: a three-iteration loop left inside the pair loop is the one the
/// compiler vectorises (or not), instead of the pair loop.
#[inline(always)]
fn put<V: Vector>(arrays: &mut [[V::Real; BLOCK]; 3], i: usize, v: V) {
    arrays[0][i] = v.get(0);
    if V::DIM > 1 {
        arrays[1][i] = v.get(1);
    }
    if V::DIM > 2 {
        arrays[2][i] = v.get(2);
    }
}

/// Where a block's neighbours come from: the fluid or the walls.
pub(crate) trait NeighbourSource<V: Vector, G> {
    /// True for the walls: a block of them counts in [`PairSums::wall_pairs`].
    const WALL: bool;
    /// Neighbour `b`, and its density as the diffusion term takes it.
    fn neighbour(&self, b: usize) -> (Neighbour<V, G>, V::Real);
}

/// One particle's gathered neighbours and their terms (see the module).
pub(crate) struct PairBlock<V: Vector, G: Components<V::Real>> {
    len: usize,
    /// The neighbours' sorted indices; room past [`BLOCK`] for a compaction's overflow.
    idx: [u32; IDX_LEN],
    /// The squared distances of the candidates of a row being offered.
    candidate_r2: [V::Real; BLOCK],
    /// `r_ab`, one array per component (the first `V::DIM` used).
    r: [[V::Real; BLOCK]; 3],
    r2: [V::Real; BLOCK],
    vel: [[V::Real; BLOCK]; 3],
    rho: [V::Real; BLOCK],
    press: [V::Real; BLOCK],
    weight: [V::Real; BLOCK],
    rho_ddt: [V::Real; BLOCK],
    /// The neighbours' diffusion gradients, one array per component (nothing for a scheme
    /// without them): an array of vectors would be read with a stride, which keeps the
    /// compiler from putting the pairs in lanes.
    grad: G::Arrays<BLOCK>,
    /// The terms ([`PairTerm`]), one array per scalar.
    t_press: [[V::Real; BLOCK]; 3],
    t_visc: [[V::Real; BLOCK]; 3],
    t_cont: [V::Real; BLOCK],
    t_diff: [V::Real; BLOCK],
    t_vr: [V::Real; BLOCK],
}

impl<V: Vector, G: Components<V::Real> + Default> PairBlock<V, G> {
    /// An empty block.
    pub fn new() -> Self {
        let z = [V::Real::ZERO; BLOCK];
        Self {
            len: 0,
            idx: [0; IDX_LEN],
            candidate_r2: z,
            r: [z; 3],
            r2: z,
            vel: [z; 3],
            rho: z,
            press: z,
            weight: z,
            rho_ddt: z,
            grad: G::zeroed(),
            t_press: [z; 3],
            t_visc: [z; 3],
            t_cont: z,
            t_diff: z,
            t_vr: z,
        }
    }

    /// Offers the candidate `b` at offset `r_ab`, `r2 = |r_ab|^2`: it joins the block where
    /// `hit` (inside the support, and not the particle itself). Returns true when the block is
    /// full and must be flushed before the next candidate.
    #[inline(always)]
    pub fn offer(&mut self, b: usize, r_ab: V, r2: V::Real, hit: bool) -> bool {
        let i = self.len;
        self.idx[i] = b as u32;
        put(&mut self.r, i, r_ab);
        self.r2[i] = r2;
        self.len = i + hit as usize;
        self.len == BLOCK
    }

    /// Offers every particle of one row of cells (`row`, the positions of the sorted particles
    /// `start..start + row.len()`) as a candidate of the particle at `x`: each joins the block
    /// where it lies strictly within the cut-off (`|x - x_b|^2 < cutoff2`) and is not `skip`.
    /// The distances are computed in lanes, then the neighbours' indices written without a
    /// branch; the offsets are computed again when the block is flushed
    /// ([`PairBlock::fill_offsets`], with the same operations, so the same bits). A full block
    /// is passed to `flush` with the sums `S` (the force loop's [`PairSums`], or a kernel sum),
    /// which returns them with its pairs added.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn offer_row<S, F>(
        &mut self,
        mut sums: S,
        x: V::Position,
        row: &[V::Position],
        start: usize,
        cutoff2: V::Real,
        skip: usize,
        isa: Isa,
        mut flush: F,
    ) -> S
    where
        F: FnMut(&mut Self, S) -> S,
    {
        for (c, chunk) in row.chunks(BLOCK).enumerate() {
            distances::<V>(&mut self.candidate_r2, x, chunk, isa);
            let first = start + c * BLOCK;
            let n = chunk.len();
            // the block's end in a register: through `self.len` each candidate would wait for
            // the previous one's store
            let mut len = self.len;
            let mut next = 0;
            while next < n {
                let r2 = &self.candidate_r2;
                let done = match isa {
                    Isa::Baseline => compact_scalar(&mut self.idx, len, r2, next, n, first, skip, cutoff2),
                    // SAFETY: `Isa::Avx2` is only chosen on a processor with AVX2 and POPCNT;
                    // `n <= BLOCK` (a chunk) and `len < BLOCK` (a full block is flushed below)
                    #[cfg(target_arch = "x86_64")]
                    Isa::Avx2 => unsafe {
                        compact_avx2(&mut self.idx, len, r2, next, n, first, skip, cutoff2)
                    },
                };
                (len, next) = (done.len, done.next);
                if len >= BLOCK {
                    self.len = BLOCK;
                    sums = flush(self, sums);
                    // the hits past a full block start the next one
                    self.idx.copy_within(BLOCK..len, 0);
                    len -= BLOCK;
                }
            }
            self.len = len;
        }
        sums
    }

    /// The offsets `x - x_b` and their squares for the block's neighbours `b`, from the sorted
    /// `positions` (the block was filled by [`PairBlock::offer_row`]).
    #[inline(always)]
    pub fn fill_offsets(&mut self, x: V::Position, positions: &[V::Position]) {
        for i in 0..self.len {
            let r_ab = V::from_position(x - positions[self.idx[i] as usize]);
            put(&mut self.r, i, r_ab);
            self.r2[i] = r_ab.length_squared();
        }
    }

    /// Adds `w_b W(|r_ab|)` of the block's neighbours `b` to `sum`, one after another in the
    /// block's order, and empties the block (the kernel-sum densities, `kernel_sum_density.rs`):
    /// `w_b` from `weights`, or 1 (not multiplied) without. The kernel's values are computed first,
    /// in one loop without a dependence between its iterations.
    #[inline(always)]
    pub fn flush_kernel_sum<K: Kernel>(
        &mut self,
        mut sum: V::Real,
        kernel: &KernelFn<K, V>,
        weights: Option<&[V::Real]>,
    ) -> V::Real {
        let len = self.len;
        // the kernel's values go in the continuity term's array, which a kernel sum does not use
        for (w, &r2) in self.t_cont[..len].iter_mut().zip(&self.r2[..len]) {
            *w = kernel.value(r2.sqrt());
        }
        match weights {
            None => {
                for &w in &self.t_cont[..len] {
                    sum += w;
                }
            }
            Some(weights) => {
                for (&w, &b) in self.t_cont[..len].iter().zip(&self.idx[..len]) {
                    sum += weights[b as usize] * w;
                }
            }
        }
        self.len = 0;
        sum
    }

    /// Adds the block's pairs, neighbours from `src`, to `sums` and empties the block.
    /// `diffuse` says whether the diffusion term takes these pairs. The kernel is matched here,
    /// once per block: the pair arithmetic is compiled once per kernel, the loops around the
    /// blocks once for all three.
    #[inline(always)]
    pub fn flush<D, Vi, S>(
        &mut self,
        mut sums: PairSums<V>,
        pt: &PairTerms<V, AnyKernel<V>, D, Vi>,
        a: &Centre<V, G>,
        src: &S,
        diffuse: bool,
        isa: Isa,
    ) -> PairSums<V>
    where
        D: DensityDiffusion<V, Gradient = G>,
        Vi: Viscosity<V>,
        S: NeighbourSource<V, G>,
    {
        let len = self.len;
        if len == 0 {
            return sums;
        }
        for i in 0..len {
            let (b, rho_ddt) = src.neighbour(self.idx[i] as usize);
            put(&mut self.vel, i, b.vel);
            self.rho[i] = b.rho;
            self.press[i] = b.press;
            self.weight[i] = b.weight;
            self.rho_ddt[i] = rho_ddt;
            G::store(&mut self.grad, i, b.grad);
        }
        // the diffusion term is computed for every pair, and joins the sums only where
        // `diffuse` (`PairSums::take`): one copy of the pair loop instead of one per value of the
        // flag, for a term computed in vain on the wall pairs of a near-wall policy that keeps
        // walls out of it
        with_kernel!(&pt.kernel, k => {
            let pt = pt.with_kernel(*k);
            match isa {
                Isa::Baseline => self.compute_baseline(&pt, a),
                // SAFETY: `Isa::Avx2` is only chosen on a processor that has AVX2 and FMA
                // (`Isa::widest`).
                #[cfg(target_arch = "x86_64")]
                Isa::Avx2 => unsafe { self.compute_avx2(&pt, a) },
            }
        });
        self.len = 0;
        if S::WALL {
            sums.wall_pairs += len;
        }
        for i in 0..len {
            let t = PairTerm {
                press: V::from_fn(|d| self.t_press[d][i]),
                visc: V::from_fn(|d| self.t_visc[d][i]),
                cont: self.t_cont[i],
                diff: self.t_diff[i],
                vr: self.t_vr[i],
            };
            sums = sums.take::<D, Vi>(&t, diffuse);
        }
        sums
    }

    /// [`PairBlock::compute`] for the baseline, out of line as the AVX2 build is: one copy of
    /// the pair loop per combination of terms, not one per place the force loop flushes a block
    /// (compile time).
    #[inline(never)]
    fn compute_baseline<K, D, Vi>(&mut self, pt: &PairTerms<V, KernelFn<K, V>, D, Vi>, a: &Centre<V, G>)
    where
        K: Kernel,
        D: DensityDiffusion<V, Gradient = G>,
        Vi: Viscosity<V>,
    {
        self.compute(pt, a)
    }

    /// [`PairBlock::compute`] compiled for AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn compute_avx2<K, D, Vi>(&mut self, pt: &PairTerms<V, KernelFn<K, V>, D, Vi>, a: &Centre<V, G>)
    where
        K: Kernel,
        D: DensityDiffusion<V, Gradient = G>,
        Vi: Viscosity<V>,
    {
        self.compute(pt, a)
    }

    /// The terms of every pair in the block, the diffusion term included.
    #[inline(always)]
    fn compute<K, D, Vi>(&mut self, pt: &PairTerms<V, KernelFn<K, V>, D, Vi>, a: &Centre<V, G>)
    where
        K: Kernel,
        D: DensityDiffusion<V, Gradient = G>,
        Vi: Viscosity<V>,
    {
        // a whole number of vector iterations (`pad`): the entries past `len` hold an earlier block's
        // pairs (or the zeros of a new block), whose terms are computed and never summed, so the
        // pairs' own lanes are the same and the scalar epilogue the compiler adds for a short
        // trip count (most of a 2D particle's 20 to 30 pairs with 8 `f32` lanes unrolled twice)
        // does not run
        let len = self.len.next_multiple_of(pad::<V::Real>()).min(BLOCK);
        for i in 0..len {
            let b = Neighbour {
                vel: V::from_fn(|d| self.vel[d][i]),
                rho: self.rho[i],
                press: self.press[i],
                weight: self.weight[i],
                grad: G::load(&self.grad, i),
            };
            let r_ab = V::from_fn(|d| self.r[d][i]);
            let rho_ddt = self.rho_ddt[i];
            let t = pt.term(a, &b, pt.geometry(r_ab, self.r2[i]), rho_ddt);
            put(&mut self.t_press, i, t.press);
            put(&mut self.t_visc, i, t.visc);
            self.t_cont[i] = t.cont;
            self.t_diff[i] = t.diff;
            self.t_vr[i] = t.vr;
        }
    }
}

/// Offers the neighbours of `x` in `grid` (over the sorted `positions`), except `skip`, to
/// `block`, flushing it through `flush` whenever it fills and at the end: the candidates of each row of cells
/// with their cut-off test as a mask ([`PairBlock::offer_row`]), or on a periodic grid the
/// neighbours its query finds.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn offer_neighbours<V: Vector, G: Components<V::Real> + Default, S: Copy, F>(
    block: &mut PairBlock<V, G>,
    sums: S,
    grid: &CellGrid<V>,
    x: V::Position,
    positions: &[V::Position],
    skip: usize,
    isa: Isa,
    mut flush: F,
) -> S
where
    F: FnMut(&mut PairBlock<V, G>, S) -> S,
{
    let cutoff2 = grid.cutoff_squared();
    let mut flush_rows = |blk: &mut PairBlock<V, G>, s| {
        blk.fill_offsets(x, positions);
        flush(blk, s)
    };
    let rows = grid.fold_rows(x, sums, |s, start, end| {
        block.offer_row(
            s,
            x,
            &positions[start..end],
            start,
            cutoff2,
            skip,
            isa,
            &mut flush_rows,
        )
    });
    let rows = rows.map(|s| flush_rows(block, s));
    match rows {
        Some(sums) => sums,
        None => {
            let s = grid.fold_neighbors(x, positions, sums, |s, b, r_ab, r2| {
                if block.offer(b, r_ab, r2, b != skip) {
                    flush(block, s)
                } else {
                    s
                }
            });
            flush(block, s)
        }
    }
}

#[cfg(test)]
mod tests;
