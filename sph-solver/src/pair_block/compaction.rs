//! The compaction of a row's candidates: the indices of those inside the cut-off written one
//! after another at the end of a block, in the row's order.
//!
//! Both versions write the same indices in the same order, so a block holds the same pairs
//! whichever runs: the scalar one writes every candidate's index and moves the end by its test,
//! with no branch; the AVX2 one tests eight candidates at once (a lane mask), and writes the
//! indices of the hits with one store, permuted into place by a table.

use super::BLOCK;
use sph_kernels::Real;

/// Room in a block's index array: a block holds [`BLOCK`] pairs, and a compaction of eight
/// candidates may write up to seven past a full block (carried over to the next one).
pub(super) const IDX_LEN: usize = BLOCK + LANES;

/// Candidates tested at once by [`compact_avx2`].
const LANES: usize = 8;

/// What one call of a compaction leaves: the block's new length (at least [`BLOCK`] when the
/// block filled, and then the indices past `BLOCK` belong to the next block) and the first
/// candidate not yet offered.
pub(super) struct Compacted {
    pub(super) len: usize,
    pub(super) next: usize,
}

/// Offers candidates `j = next..n` of a row (`r2[j]` their squared distances, `first + j` their
/// sorted indices) to the block whose end is `len`: `first + j` is written at the end and the
/// end moves on where `r2[j] < cutoff2` and `first + j != skip`. Stops when the block is full
/// (`len == BLOCK`) or the candidates run out.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn compact_scalar<R: Real>(
    idx: &mut [u32; IDX_LEN],
    mut len: usize,
    r2: &[R; BLOCK],
    mut next: usize,
    n: usize,
    first: usize,
    skip: usize,
    cutoff2: R,
) -> Compacted {
    while next < n {
        let b = first + next;
        idx[len] = b as u32;
        len += ((r2[next] < cutoff2) & (b != skip)) as usize;
        next += 1;
        if len == BLOCK {
            break;
        }
    }
    Compacted { len, next }
}

/// [`compact_scalar`] eight candidates at a time: the cut-off test as a lane mask (`<` ordered,
/// so a NaN distance is no hit, as in the scalar test), the particle itself cleared from it,
/// and the hits' indices stored at once, permuted by [`PACK`]. Stops once the block holds
/// [`BLOCK`] pairs or more (up to `BLOCK + 7`; the caller carries the rest over).
///
/// # Safety
/// The processor must have AVX2 and POPCNT (`Isa::Avx2`). `n <= BLOCK`, `len < BLOCK`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,popcnt")]
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn compact_avx2<R: Real>(
    idx: &mut [u32; IDX_LEN],
    mut len: usize,
    r2: &[R; BLOCK],
    mut next: usize,
    n: usize,
    first: usize,
    skip: usize,
    cutoff2: R,
) -> Compacted {
    use std::arch::x86_64::*;
    debug_assert!(n <= BLOCK && len < BLOCK);
    while next < n {
        // `next` is a multiple of 8 below `n <= BLOCK`, so the eight loads stay in `r2`; the
        // entries past `n` hold older distances and are masked off below
        let mut mask = if R::SINGLE {
            let p = r2.as_ptr().cast::<f32>().add(next);
            let hit =
                _mm256_cmp_ps::<_CMP_LT_OQ>(_mm256_loadu_ps(p), _mm256_set1_ps(cutoff2.to_f64() as f32));
            _mm256_movemask_ps(hit) as u32
        } else {
            let p = r2.as_ptr().cast::<f64>().add(next);
            let c = _mm256_set1_pd(cutoff2.to_f64());
            let lo = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(_mm256_loadu_pd(p), c)) as u32;
            let hi = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(_mm256_loadu_pd(p.add(4)), c)) as u32;
            lo | hi << 4
        };
        let rest = n - next;
        if rest < LANES {
            mask &= (1 << rest) - 1;
        }
        let b = first + next;
        let own = skip.wrapping_sub(b);
        if own < LANES {
            mask &= !(1 << own);
        }
        let lanes = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(PACK[mask as usize] as i64));
        let hits = _mm256_add_epi32(lanes, _mm256_set1_epi32(b as i32));
        // `len < BLOCK`, so the eight stored lanes end within `IDX_LEN`
        _mm256_storeu_si256(idx.as_mut_ptr().add(len).cast::<__m256i>(), hits);
        len += mask.count_ones() as usize;
        next += LANES;
        if len >= BLOCK {
            break;
        }
    }
    Compacted {
        len,
        next: next.min(n),
    }
}

/// For each mask of eight lanes, the positions of its set bits, lowest first, one per byte
/// (little-endian: the first set bit's position in the lowest byte); the remaining bytes 0.
#[cfg(target_arch = "x86_64")]
static PACK: [u64; 256] = pack_table();

#[cfg(target_arch = "x86_64")]
const fn pack_table() -> [u64; 256] {
    let mut table = [0u64; 256];
    let mut mask = 0;
    while mask < 256 {
        let (mut packed, mut k, mut lane) = (0u64, 0, 0);
        while lane < 8 {
            if mask & (1 << lane) != 0 {
                packed |= (lane as u64) << (8 * k);
                k += 1;
            }
            lane += 1;
        }
        table[mask] = packed;
        mask += 1;
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Every hit's index, in order, by the definition: what a full compaction of the row must
    /// leave in the block (and its overflow), whatever the version.
    fn hits<R: Real>(r2: &[R; BLOCK], n: usize, first: usize, skip: usize, cutoff2: R) -> Vec<u32> {
        (0..n)
            .filter(|&j| r2[j] < cutoff2 && first + j != skip)
            .map(|j| (first + j) as u32)
            .collect()
    }

    /// Runs `compact` over a row from a block holding `len0` pairs, emptying the block whenever
    /// it fills (and carrying the overflow over, as `PairBlock::offer_row` does); returns the
    /// indices written after the first `len0`.
    fn run(
        compact: impl Fn(&mut [u32; IDX_LEN], usize, usize) -> Compacted,
        len0: usize,
        n: usize,
    ) -> Vec<u32> {
        let mut idx = [u32::MAX; IDX_LEN];
        let (mut len, mut next, mut out) = (len0, 0, Vec::new());
        let mut base = len0;
        while next < n {
            let done = compact(&mut idx, len, next);
            assert!(done.next > next || done.len >= BLOCK, "no progress");
            (len, next) = (done.len, done.next);
            if len >= BLOCK {
                out.extend_from_slice(&idx[base..BLOCK]);
                idx.copy_within(BLOCK..len, 0);
                len -= BLOCK;
                base = 0;
            }
        }
        out.extend_from_slice(&idx[base..len]);
        out
    }

    fn check<R: Real>(d: &[f64], len0: usize, n: usize, first: usize, skip: usize) {
        let mut r2 = [R::ZERO; BLOCK];
        for (r, &v) in r2.iter_mut().zip(d) {
            *r = R::from_f64(v);
        }
        let cutoff2 = R::from_f64(0.5);
        let expected = hits(&r2, n, first, skip, cutoff2);
        let scalar = run(
            |i, l, j| compact_scalar(i, l, &r2, j, n, first, skip, cutoff2),
            len0,
            n,
        );
        assert_eq!(scalar, expected, "scalar");
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("popcnt") {
            // SAFETY: the processor has AVX2 and POPCNT; `n <= BLOCK` and `len < BLOCK`
            let avx2 = run(
                |i, l, j| unsafe { compact_avx2(i, l, &r2, j, n, first, skip, cutoff2) },
                len0,
                n,
            );
            assert_eq!(avx2, expected, "AVX2");
        }
    }

    proptest! {
        /// Both versions write the hits of a row in order, in both precisions, from any fill of
        /// the block, with the particle itself anywhere (or nowhere) in the row and NaN
        /// distances counted as misses.
        #[test]
        fn both_versions_write_the_hits_in_order(
            d in prop::collection::vec(prop_oneof![8 => 0.0..1.0f64, 1 => Just(f64::NAN)], BLOCK),
            len0 in 0..BLOCK,
            n in 0..=BLOCK,
            first in 0usize..1000,
            skip_at in 0usize..(BLOCK + 8),
        ) {
            let skip = first + skip_at;
            check::<f64>(&d, len0, n, first, skip);
            check::<f32>(&d, len0, n, first, skip);
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_table_packs_the_set_lanes_lowest_first() {
        assert_eq!(PACK[0b0000_0000], 0);
        assert_eq!(PACK[0b1000_0001], 0x0700);
        assert_eq!(PACK[0b1111_1111], 0x0706_0504_0302_0100);
        assert_eq!(PACK[0b0010_0100], 0x0502);
    }
}
