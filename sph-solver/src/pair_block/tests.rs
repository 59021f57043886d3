//! A block against the pair-by-pair loop it replaces: the same pairs, the same sums, bitwise.

use super::*;
use crate::eos::Tait;
use crate::viscosity::{Artificial, Laminar};
use glam::{DVec2, DVec3, Vec2, Vec3};
use proptest::prelude::Rng;
use proptest::test_runner::{RngAlgorithm, TestRng};
use sph_ddt::{Antuono, Fourtakas, NearWall};
use sph_kernels::{AnyKernel, BuiltinKernel};

/// A fixed pseudo-random sequence in `[0, 1)` (proptest's deterministic generator), so the
/// test needs no seed.
struct Random(TestRng);

impl Random {
    fn new() -> Self {
        Random(TestRng::deterministic_rng(RngAlgorithm::ChaCha))
    }

    fn next(&mut self) -> f64 {
        (self.0.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Neighbours with random fields, read through the block's source trait.
struct Fields<V: Vector, G> {
    vel: Vec<V>,
    rho: Vec<V::Real>,
    press: Vec<V::Real>,
    weight: Vec<V::Real>,
    rho_ddt: Vec<V::Real>,
    grad: Vec<G>,
}

impl<V: Vector, G: Copy> NeighbourSource<V, G> for Fields<V, G> {
    const WALL: bool = false;
    fn neighbour(&self, b: usize) -> (Neighbour<V, G>, V::Real) {
        let nb = Neighbour {
            vel: self.vel[b],
            rho: self.rho[b],
            press: self.press[b],
            weight: self.weight[b],
            grad: self.grad[b],
        };
        (nb, self.rho_ddt[b])
    }
}

/// A particle's position `x` and `n` candidates around it, in a cube of side `3 x 2h`: about a
/// sixth inside the support in 3D. Double precision whatever `V`'s, as the solver's positions.
fn candidates<V: Vector>(rng: &mut Random, n: usize, h: f64) -> (V::Position, Vec<V::Position>) {
    let x = V::Position::from_fn(|d| 0.1 * (d + 1) as f64);
    let pos = (0..n)
        .map(|_| x + V::Position::from_fn(|_| (rng.next() - 0.5) * 6.0 * h))
        .collect();
    (x, pos)
}

/// Offers `n` random candidates around `x` to a block in rows of the given lengths (longer
/// than a block, so it flushes inside a row), then the same candidates one by one to the
/// pair-by-pair loop, and compares the sums, for every kernel (the block matches the solver's,
/// [`PairBlock::flush`]) and every instruction set this processor has. The positions are double
/// precision whatever `V`'s (`Vector::Position`), as the solver's.
fn block_matches_pair_loop<V, D, Vi>(
    ddt: D,
    visc: Vi,
    rows: &[usize],
    grad: impl Fn(&mut Random) -> D::Gradient,
) where
    V: Vector,
    D: DensityDiffusion<V>,
    Vi: Viscosity<V>,
{
    for which in BuiltinKernel::ALL {
        let r = <V::Real as Real>::from_f64;
        let h = 0.03;
        let kernel = AnyKernel::<V>::new(which, r(h));
        let pt = PairTerms {
            kernel,
            eos: Tait::new(r(1000.0), r(40.0)),
            eta2: r(0.01 * h * h),
            ddt,
            visc,
        };
        let cutoff2 = kernel.support_squared();
        let mut rng = Random::new();
        let n: usize = rows.iter().sum();
        let (x, pos) = candidates::<V>(&mut rng, n, h);
        let f = Fields::<V, D::Gradient> {
            vel: (0..n).map(|_| V::from_fn(|_| r(rng.next() - 0.5))).collect(),
            rho: (0..n).map(|_| r(990.0 + 20.0 * rng.next())).collect(),
            press: (0..n).map(|_| r(1e4 * rng.next())).collect(),
            weight: (0..n).map(|_| r(0.5 + rng.next())).collect(),
            rho_ddt: (0..n).map(|_| r(990.0 + 20.0 * rng.next())).collect(),
            grad: (0..n).map(|_| grad(&mut rng)).collect(),
        };
        let centre = Centre {
            vel: V::from_fn(|_| r(0.1)),
            rho: r(1001.0),
            inv_rho: r(1.0) / r(1001.0),
            press: r(5e3),
            c: pt.eos.sound_speed(r(1001.0)),
            rho_ddt: r(1000.5),
            grad: grad(&mut rng),
        };
        let skip = 5;
        let mut expected = PairSums::ZERO;
        let mut pairs = 0;
        for (b, &xb) in pos.iter().enumerate() {
            let r_ab = V::from_position(x - xb);
            let r2 = r_ab.length_squared();
            if r2 < cutoff2 && b != skip {
                let (nb, rho_ddt) = f.neighbour(b);
                let t = with_kernel!(&kernel, k => {
                    let pt = pt.with_kernel(*k);
                    pt.term(&centre, &nb, pt.geometry(r_ab, r2), rho_ddt)
                });
                expected = expected.take::<D, Vi>(&t, true);
                pairs += 1;
            }
        }
        assert!(
            pairs > 2 * BLOCK,
            "{pairs} pairs: the block must fill and flush more than once"
        );
        let mut isas = vec![Isa::Baseline];
        if Isa::widest() != Isa::Baseline {
            isas.push(Isa::widest());
        }
        for isa in isas {
            let mut block = PairBlock::<V, D::Gradient>::new();
            let mut sums = PairSums::ZERO;
            let mut start = 0;
            let flush = |blk: &mut PairBlock<V, D::Gradient>, s| {
                blk.fill_offsets(x, &pos);
                blk.flush(s, &pt, &centre, &f, true, isa)
            };
            let mut flush = flush;
            for &len in rows {
                let row = &pos[start..start + len];
                sums = block.offer_row(sums, x, row, start, cutoff2, skip, isa, &mut flush);
                start += len;
            }
            sums = flush(&mut block, sums);
            let bits = |s: &PairSums<V>| {
                let bits = |x: V::Real| x.to_f64().to_bits();
                let mut v: Vec<u64> = (0..V::DIM).map(|d| bits(s.acc.get(d))).collect();
                v.extend([bits(s.cont), bits(s.diff), bits(s.vmax)]);
                v
            };
            assert_eq!(bits(&sums), bits(&expected), "{which:?} {isa:?}");
            assert!(expected.diff != V::Real::ZERO && expected.cont != V::Real::ZERO);
        }
    }
}

/// The 3D Fourtakas case of [`block_matches_pair_loop`], in `V`'s precision.
fn fourtakas_3d<V: Vector>() {
    let r = <V::Real as Real>::from_f64;
    let ddt = Fourtakas::new(
        r(0.1),
        r(0.03),
        r(40.0),
        r(1000.0),
        r(9.81),
        r(1000.0 * 1600.0 / 7.0),
        r(7.0),
        NearWall::SwitchOff,
    );
    let visc = Artificial {
        alpha: r(0.02),
        h: r(0.03),
    };
    block_matches_pair_loop::<V, _, _>(ddt, visc, &[150, 10, 0, 700, 90], |_| ());
}

#[test]
fn a_block_sums_bitwise_what_a_pair_loop_sums_3d_fourtakas() {
    fourtakas_3d::<DVec3>();
}

#[test]
fn a_block_sums_bitwise_what_a_pair_loop_sums_2d_antuono_laminar() {
    let ddt = Antuono::new(0.1, 0.03, 40.0, NearWall::SwitchOff);
    let visc = Laminar { nu0: 1e-6 };
    let grad = |r: &mut Random| DVec2::new(r.next() - 0.5, r.next() - 0.5);
    block_matches_pair_loop::<DVec2, _, _>(ddt, visc, &[700, 1, 63, 64, 65], grad);
}

#[test]
fn a_block_sums_bitwise_what_a_pair_loop_sums_3d_fourtakas_single() {
    fourtakas_3d::<Vec3>();
}

#[test]
fn a_block_sums_bitwise_what_a_pair_loop_sums_2d_antuono_laminar_single() {
    let ddt = Antuono::<f32>::new(0.1, 0.03, 40.0, NearWall::SwitchOff);
    let visc = Laminar { nu0: 1e-6 };
    let grad = |r: &mut Random| Vec2::new((r.next() - 0.5) as f32, (r.next() - 0.5) as f32);
    block_matches_pair_loop::<Vec2, _, _>(ddt, visc, &[700, 1, 63, 64, 65], grad);
}

/// The diffusion pre-pass through a block ([`PairBlock::flush_prepass`]) against the pair-by-pair
/// pre-pass: the same neighbours recorded in the same order, and bitwise the same gradient, for
/// every kernel and instruction set (as [`block_matches_pair_loop`]).
fn prepass_matches_pair_loop<V: Vector, D: DensityDiffusion<V>>(ddt: D, rows: &[usize]) {
    for which in BuiltinKernel::ALL {
        let r = <V::Real as Real>::from_f64;
        let h = 0.03;
        let kernel = AnyKernel::<V>::new(which, r(h));
        let cutoff2 = kernel.support_squared();
        let mut rng = Random::new();
        let n: usize = rows.iter().sum();
        let (x, pos) = candidates::<V>(&mut rng, n, h);
        let rho: Vec<V::Real> = (0..n).map(|_| r(990.0 + 20.0 * rng.next())).collect();
        let rho_ddt: Vec<V::Real> = (0..n).map(|_| r(990.0 + 20.0 * rng.next())).collect();
        let (mass, skip) = (r(0.4), 7);
        let centre = PrepassCentre {
            rho_ddt: r(1000.5),
            c: r(40.0),
        };
        with_kernel!(&kernel, k => {
            let pt = PairTerms {
                kernel: *k,
                eos: Tait::new(r(1000.0), r(40.0)),
                eta2: r(0.01 * h * h),
                ddt,
                visc: crate::viscosity::Inviscid,
            };
            let mut acc = D::Accumulator::default();
            let mut order = Vec::new();
            for (b, &xb) in pos.iter().enumerate() {
                let r_ab = V::from_position(x - xb);
                let r2 = r_ab.length_squared();
                if r2 < cutoff2 && b != skip {
                    let pair = pt.ddt_pair(&pt.geometry(r_ab, r2), centre.rho_ddt, centre.c, rho_ddt[b], rho[b]);
                    ddt.prepass_pair(&mut acc, &pair, mass / rho[b]);
                    order.push(b);
                }
            }
            let expected = ddt.prepass_finish(acc);
            assert!(order.len() > 2 * BLOCK, "{} pairs: the block must flush more than once", order.len());
            let bits = |g: &D::Gradient| -> Vec<u64> {
                (0..<D::Gradient as Components<V::Real>>::COUNT).map(|d| g.component(d).to_f64().to_bits()).collect()
            };
            assert!(bits(&expected).iter().any(|&b| b != 0), "a gradient to compare");
            let mut isas = vec![Isa::Baseline];
            if Isa::widest() != Isa::Baseline {
                isas.push(Isa::widest());
            }
            for isa in isas {
                let mut block = PairBlock::<V, D::Gradient>::new();
                let mut seen = Vec::new();
                let mut flush = |blk: &mut PairBlock<V, D::Gradient>, s| {
                    blk.fill_offsets(x, &pos);
                    let rho_b = |b: usize| (rho[b], rho_ddt[b]);
                    blk.flush_prepass(s, &pt, &centre, mass, rho_b, |k, b| seen.push((k, b)), isa)
                };
                let mut sums = (D::Accumulator::default(), 0);
                let mut start = 0;
                for &len in rows {
                    let row = &pos[start..start + len];
                    sums = block.offer_row(sums, x, row, start, cutoff2, skip, isa, &mut flush);
                    start += len;
                }
                sums = flush(&mut block, sums);
                assert_eq!(sums.1, order.len(), "{which:?} {isa:?}");
                let recorded: Vec<(usize, usize)> = order.iter().copied().enumerate().collect();
                assert_eq!(seen, recorded, "{which:?} {isa:?}");
                assert_eq!(bits(&ddt.prepass_finish(sums.0)), bits(&expected), "{which:?} {isa:?}");
            }
        });
    }
}

#[test]
fn the_prepass_in_a_block_sums_bitwise_what_a_pair_loop_sums_2d_antuono() {
    let ddt = Antuono::new(0.1, 0.03, 40.0, NearWall::SwitchOff);
    prepass_matches_pair_loop::<DVec2, _>(ddt, &[700, 1, 63, 64, 65]);
}

#[test]
fn the_prepass_in_a_block_sums_bitwise_what_a_pair_loop_sums_3d_green_single() {
    let ddt = sph_ddt::Green::<f32>::new(1.0, NearWall::SwitchOff);
    prepass_matches_pair_loop::<Vec3, _>(ddt, &[150, 10, 0, 700, 90]);
}
