//! One force evaluation: pressures, the wall model, the diffusion pre-pass, wall continuity and
//! the fluid's momentum and continuity equations, as gather loops.
//!
//! For each fluid particle `a` (`sph-formulas.md` section 2):
//! - continuity `drho_a/dt = sum_b m_b v_ab . grad_a W_ab + D_a` (the DualSPHysics form);
//! - momentum `dv_a/dt = -sum_b m_b ((p_a + p_b)/(rho_a rho_b) + Pi_ab) grad_a W_ab + g`;
//!
//! summed over fluid and wall neighbours `b`. Each particle sums over its own neighbours and
//! writes only its own entries, so the result does not depend on the number of threads.

use crate::body_force::BodyForce;
use crate::neighbour_list::initial_stride;
use crate::particles::{FluidParticles, WallParticles};
use crate::solver::{EvalStats, Solver};
use crate::viscosity::{ViscPair, Viscosity};
use rayon::prelude::*;
use sph_boundary::{FluidSampler, WallModel, WallView};
use sph_ddt::{DdtPair, DensityDiffusion, NearWall};
use sph_kernels::{Kernel, KernelFn, Real, Vector};
use sph_neighbors::CellGrid;

/// The fluid seen by a wall model (mDBC's ghost nodes read it).
struct FluidNeighbourhood<'a, V: Vector> {
    grid: &'a CellGrid<V>,
    pos: &'a [V],
    rho: &'a [V::Real],
    vel: &'a [V],
    mass: V::Real,
}

impl<V: Vector> FluidSampler<V> for FluidNeighbourhood<'_, V> {
    #[inline(always)]
    fn fold_fluid_near<S, F>(&self, x: V, init: S, mut f: F) -> S
    where
        S: Copy,
        F: FnMut(S, V, V::Real, V::Real, V::Real, V) -> S,
    {
        self.grid.fold_neighbors(x, self.pos, init, |s, b, r, r2| {
            f(s, r, r2, self.mass, self.rho[b], self.vel[b])
        })
    }
}

/// The sums of one fluid particle's force loop over its neighbours, each without the particle
/// mass `m`, which multiplies it once at the end (one multiplication a particle instead of
/// three a pair, and one value fewer held through the pair loop).
#[derive(Clone, Copy)]
struct PairSums<V: Vector> {
    /// `dv_a/dt` without gravity, over `m`.
    acc: V,
    /// The continuity sum over `m`.
    cont: V::Real,
    /// The diffusion sum without the scheme's coefficient and the mass.
    diff: V::Real,
    /// `max_b |v_ab . r_ab / (r^2 + eta^2)|`, for the time step.
    vmax: V::Real,
    /// Whether any wall particle is within the support.
    has_wall: bool,
}

/// `max(m, x)` where a NaN `x` leaves `m`, as `f64::max` would, in one comparison (`f64::max`
/// also handles a NaN `m`, which the running maximum, starting at 0, never is: six instructions
/// instead of one on x86-64).
#[inline(always)]
fn larger<R: Real>(m: R, x: R) -> R {
    if x > m {
        x
    } else {
        m
    }
}

/// Minimum chunk of particles per rayon task.
const MIN_CHUNK: usize = 256;

impl<V, K, D, B, Vi, G> Solver<V, K, D, B, Vi, G>
where
    V: Vector,
    K: Kernel,
    D: DensityDiffusion<V>,
    B: WallModel<V>,
    Vi: Viscosity<V>,
    G: BodyForce<V>,
{
    /// Evaluates `dv/dt` and `drho/dt` for the fluid (and `drho/dt` for DBC walls) at the current
    /// state, which must be sorted.
    pub(crate) fn evaluate(&mut self) -> EvalStats<V::Real> {
        let n = self.fluid.n_active;
        let eos = self.eos;
        let m = self.params.mass;
        let eta2 = self.params.eta2;
        let kernel = self.kernel;

        // pressures from the equation of state
        crate::update::pressures::<V>(&mut self.fluid.press[..n], &self.fluid.rho[..n], eos);
        if B::PRESENT {
            let sampler = FluidNeighbourhood {
                grid: &self.fluid_grid,
                pos: &self.fluid.pos,
                rho: &self.fluid.rho,
                vel: &self.fluid.vel,
                mass: m,
            };
            let w = &mut self.walls;
            self.wall_model.prepare(
                &kernel,
                WallView {
                    pos: &w.pos,
                    normal: &w.normal,
                    wall_vel: &w.wall_vel,
                    rho: &mut w.rho,
                    vel: &mut w.vel,
                    wall_acc: &w.wall_acc,
                    gravity: self.body.acceleration(),
                    weight: &mut w.weight,
                },
                &sampler,
            );
            crate::update::pressures::<V>(&mut w.press, &w.rho, eos);
        }

        let ddt = self.ddt;
        // the densities the diffusion term takes, once per particle (Fourtakas's first-order
        // hydrostatic shift); the other schemes take the densities themselves
        if D::SHIFTS_DENSITY {
            let fluid = &self.fluid;
            self.ddt_rho.resize(fluid.len(), V::Real::ZERO);
            self.ddt_rho[..n]
                .par_iter_mut()
                .zip(fluid.rho[..n].par_iter().zip(fluid.pos[..n].par_iter()))
                .with_min_len(MIN_CHUNK)
                .for_each(|(d, (&rho, x))| *d = ddt.diffused_density(rho, x.vertical()));
        }
        let ddt_rho: &[V::Real] = if D::SHIFTS_DENSITY {
            &self.ddt_rho[..n]
        } else {
            &[]
        };
        let fluid = &self.fluid;
        let fgrid = &self.fluid_grid;
        let wgrid = &self.wall_grid;

        // diffusion pre-pass (renormalised gradients), only for the schemes that need one; it
        // records each particle's fluid neighbours for the force loop (`neighbour_list.rs`),
        // and runs again with a larger stride where a particle had more than the list held
        if D::NEEDS_PREPASS {
            self.ddt_gradient.resize(fluid.len(), Default::default());
            let support_over_dp = (kernel.support() / self.params.dp).to_f64();
            self.neighbours
                .prepare(n, initial_stride(V::DIM, support_over_dp));
            loop {
                let most = self.ddt_gradient[..n]
                    .par_iter_mut()
                    .zip(self.neighbours.slots(n))
                    .enumerate()
                    .with_min_len(MIN_CHUNK)
                    .map(|(a, (g, mut slot))| {
                        let xa = fluid.pos[a];
                        let rho_a = fluid.rho[a];
                        let rho_ddt_a = if D::SHIFTS_DENSITY { ddt_rho[a] } else { rho_a };
                        let init = (D::Accumulator::default(), 0usize);
                        let (acc, seen) =
                            fgrid.fold_neighbors(xa, &fluid.pos[..n], init, |(mut acc, k), b, r_ab, r2| {
                                if b == a {
                                    return (acc, k);
                                }
                                slot.record(k, b, r_ab);
                                let rho_b = fluid.rho[b];
                                let inv_r2_eta2 = V::Real::ONE / (r2 + eta2);
                                let pair = DdtPair {
                                    r_ab,
                                    r2,
                                    inv_r2_eta2,
                                    f_ab: kernel.grad_factor(r2.sqrt()),
                                    rho_a: rho_ddt_a,
                                    rho_b: if D::SHIFTS_DENSITY { ddt_rho[b] } else { rho_b },
                                    c_a: eos.sound_speed(rho_a),
                                    c_b: eos.sound_speed(rho_b),
                                };
                                ddt.prepass_pair(&mut acc, &pair, m / rho_b);
                                (acc, k + 1)
                            });
                        *g = ddt.prepass_finish(acc);
                        slot.finish(seen)
                    })
                    .max()
                    .unwrap_or(0);
                if most <= self.neighbours.stride() {
                    break;
                }
                self.neighbours.grow(n, most);
            }
        }
        let ddt_grad: &[D::Gradient] = if D::NEEDS_PREPASS {
            &self.ddt_gradient[..n]
        } else {
            &[]
        };

        // DBC: wall continuity over fluid neighbours
        if B::WALL_CONTINUITY && self.wall_model.integrates_continuity() {
            wall_continuity(&mut self.walls, fluid, n, fgrid, &kernel, m);
        }
        let w = &self.walls;
        let (wpos, wvel, wrho, wpress, wweight) =
            (&w.pos[..], &w.vel[..], &w.rho[..], &w.press[..], &w.weight[..]);

        let gravity = self.body.acceleration();
        let visc = self.viscosity;
        let near_wall = ddt.near_wall();
        let ddt_scale = ddt.coefficient() * m;
        let neighbours = &self.neighbours;
        let f = &mut self.fluid;
        // slices of the active fluid, all of length n: the pair loop indexes them with the
        // neighbour's index, which the query takes from `pos`, and they are one pointer each in
        // the closure (a `&Vec` is a pointer to the pointer)
        let (pos, vel, rho, press) = (&f.pos[..n], &f.vel[..n], &f.rho[..n], &f.press[..n]);
        let ddt_rho: &[V::Real] = if D::SHIFTS_DENSITY {
            &self.ddt_rho[..n]
        } else {
            &[]
        };
        let zero = V::Real::ZERO;
        let init = || (zero, zero, usize::MAX);
        let (max_acc2, max_visc, argmax) = f.acc[..n]
            .par_iter_mut()
            .zip(f.drho[..n].par_iter_mut())
            .enumerate()
            .with_min_len(MIN_CHUNK)
            .map(|(a, (acc_a, drho_a))| {
                let (xa, va, rho_a, p_a) = (pos[a], vel[a], rho[a], press[a]);
                let rho_ddt_a = if D::SHIFTS_DENSITY { ddt_rho[a] } else { rho_a };
                let c_a = eos.sound_speed(rho_a);
                let inv_rho_a = V::Real::ONE / rho_a;
                // the sums over the neighbours, threaded through the queries by value so that
                // they stay in registers (`CellGrid::fold_neighbors`)
                let mut sums = PairSums {
                    acc: V::ZERO,
                    cont: zero,
                    diff: zero,
                    vmax: zero,
                    has_wall: false,
                };
                let ga = if D::NEEDS_PREPASS {
                    ddt_grad[a]
                } else {
                    Default::default()
                };
                if B::PRESENT {
                    sums = wgrid.fold_neighbors(xa, wpos, sums, |mut s, k, r_ab, r2| {
                        s.has_wall = true;
                        let (vk, rho_k, p_k) = (wvel[k], wrho[k], wpress[k]);
                        // a wall particle the later mDBC variant switched off has no mass;
                        // its mass over the fluid's, `w_k`, stands for the mass in the sums,
                        // which are multiplied by `m` once at the end
                        let w_k = wweight[k];
                        let inv_rho_k = V::Real::ONE / rho_k;
                        let f_ab = kernel.grad_factor(r2.sqrt());
                        let grad = r_ab * f_ab;
                        let v_ab = va - vk;
                        let vr = v_ab.dot(r_ab);
                        let inv = V::Real::ONE / (r2 + eta2);
                        let vr_over = vr * inv;
                        s.vmax = larger(s.vmax, vr_over.abs());
                        s.cont += w_k * vr * f_ab;
                        s.acc -= grad * (w_k * (p_a + p_k) * inv_rho_a * inv_rho_k);
                        if Vi::ACTIVE {
                            let c_k = eos.sound_speed(rho_k);
                            s.acc += visc.acceleration(&ViscPair {
                                r_ab,
                                v_ab,
                                grad,
                                vr_over_r2: vr_over,
                                inv_r2_eta2: inv,
                                rho_a,
                                rho_b: rho_k,
                                c_a,
                                c_b: c_k,
                                m_b: w_k,
                            });
                        }
                        if D::ACTIVE && near_wall == NearWall::AllPairs {
                            let pair = DdtPair {
                                r_ab,
                                r2,
                                inv_r2_eta2: inv,
                                f_ab,
                                rho_a: rho_ddt_a,
                                rho_b: ddt.diffused_density(rho_k, wpos[k].vertical()),
                                c_a,
                                c_b: eos.sound_speed(rho_k),
                            };
                            s.diff += ddt.pair_unscaled(&pair, &ga, &Default::default()) * (w_k * inv_rho_k);
                        }
                        s
                    });
                }
                let ddt_on = D::ACTIVE && !(sums.has_wall && near_wall == NearWall::SwitchOff);
                let pair = |mut s: PairSums<V>, b: usize, r_ab: V, r2: V::Real| {
                    if b == a {
                        return s;
                    }
                    let (vb, rho_b, p_b) = (vel[b], rho[b], press[b]);
                    let inv_rho_b = V::Real::ONE / rho_b;
                    let f_ab = kernel.grad_factor(r2.sqrt());
                    let grad = r_ab * f_ab;
                    let v_ab = va - vb;
                    let vr = v_ab.dot(r_ab);
                    let inv = V::Real::ONE / (r2 + eta2);
                    let vr_over = vr * inv;
                    s.vmax = larger(s.vmax, vr_over.abs());
                    s.cont += vr * f_ab;
                    s.acc -= grad * ((p_a + p_b) * inv_rho_a * inv_rho_b);
                    if Vi::ACTIVE {
                        s.acc += visc.acceleration(&ViscPair {
                            r_ab,
                            v_ab,
                            grad,
                            vr_over_r2: vr_over,
                            inv_r2_eta2: inv,
                            rho_a,
                            rho_b,
                            c_a,
                            c_b: eos.sound_speed(rho_b),
                            m_b: V::Real::ONE,
                        });
                    }
                    // computed for every pair and dropped at the end where the near-wall policy
                    // switches the term off: cheaper than a branch per pair
                    if D::ACTIVE {
                        let gb = if D::NEEDS_PREPASS {
                            ddt_grad[b]
                        } else {
                            Default::default()
                        };
                        let pair = DdtPair {
                            r_ab,
                            r2,
                            inv_r2_eta2: inv,
                            f_ab,
                            rho_a: rho_ddt_a,
                            rho_b: if D::SHIFTS_DENSITY { ddt_rho[b] } else { rho_b },
                            c_a,
                            c_b: eos.sound_speed(rho_b),
                        };
                        s.diff += ddt.pair_unscaled(&pair, &ga, &gb) * inv_rho_b;
                    }
                    s
                };
                // the pre-pass's list holds this query's pairs, offsets and order
                let sums = if D::NEEDS_PREPASS {
                    neighbours.neighbours(a).iter().fold(sums, |s, &(b, r_ab)| {
                        pair(s, b as usize, r_ab, r_ab.length_squared())
                    })
                } else {
                    fgrid.fold_neighbors(xa, pos, sums, pair)
                };
                let mut acc = sums.acc * m;
                if G::ACTIVE {
                    acc += gravity;
                }
                *acc_a = acc;
                // D_a = coefficient m sum_b pair_unscaled / rho_b (sph_ddt::DensityDiffusion)
                *drho_a = if ddt_on {
                    m * sums.cont + ddt_scale * sums.diff
                } else {
                    m * sums.cont
                };
                (acc.length_squared(), sums.vmax, a)
            })
            .reduce(init, |x, y| {
                // the larger acceleration wins; ties go to the lower index, so the result is
                // independent of how rayon splits the work
                let pick = if y.0 > x.0 || (y.0 == x.0 && y.2 < x.2) {
                    y
                } else {
                    x
                };
                (pick.0, x.1.max(y.1), pick.2)
            });
        EvalStats {
            max_acc: max_acc2.sqrt(),
            max_visc,
            argmax_acc: argmax,
        }
    }

    /// The variable time step `dt = CFL min(sqrt(h / max|f_a|), h / (c0 + h max_ab |v_ab . r_ab /
    /// (r^2 + eta^2)|))` (`sph-formulas.md` section 5).
    pub(crate) fn time_step(&self, s: &EvalStats<V::Real>) -> V::Real {
        let h = self.params.h;
        let dt_f = if s.max_acc > V::Real::ZERO {
            (h / s.max_acc).sqrt()
        } else {
            V::Real::from_f64(f64::MAX)
        };
        let dt_cv = h / (self.params.c0 + h * s.max_visc);
        self.params.cfl * dt_f.min(dt_cv)
    }
}

/// DBC's wall continuity, `drho_k/dt = sum_b m_b (v_k - v_b) . grad_k W_kb` over the fluid
/// neighbours `b` of each wall particle `k`; generic over the vector and the kernel only
/// (compiled once per pair of them, not once per solver: `crate::update`).
fn wall_continuity<V: Vector, K: Kernel>(
    w: &mut WallParticles<V>,
    fluid: &FluidParticles<V>,
    n: usize,
    fgrid: &CellGrid<V>,
    kernel: &KernelFn<K, V>,
    m: V::Real,
) {
    let (wpos, wvel) = (&w.pos, &w.vel);
    w.drho
        .par_iter_mut()
        .enumerate()
        .with_min_len(MIN_CHUNK)
        .for_each(|(k, dr)| {
            let (xk, vk) = (wpos[k], wvel[k]);
            let zero = V::Real::ZERO;
            *dr = fgrid.fold_neighbors(xk, &fluid.pos[..n], zero, |sum, b, r_kb, r2| {
                let f_kb = kernel.grad_factor(r2.sqrt());
                sum + m * (vk - fluid.vel[b]).dot(r_kb) * f_kb
            });
        });
}
