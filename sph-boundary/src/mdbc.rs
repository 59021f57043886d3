//! Modified dynamic boundary conditions (English et al. 2022).

use crate::ghost::{sample_ghost, GhostSample};
use crate::model::{FluidSampler, WallModel, WallView};
use rayon::prelude::*;
use sph_kernels::{Kernel, KernelFn, Real, Vector};

/// The velocity a wall particle shows the fluid under mDBC.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MdbcVelocity {
    /// The wall's own velocity (English et al. 2022, the original mDBC).
    #[default]
    Wall,
    /// No-slip: `v_k = 2 v_wall - v_g`, the fluid velocity at the ghost node mirrored about the
    /// wall's (the wall sees a linear velocity profile through zero at its surface).
    NoSlip,
    /// Free-slip: the ghost velocity with its normal component mirrored,
    /// `v_k = v_g - 2 ((v_g - v_wall) . e) e`, `e = n_k / |n_k|` (the tangential part of `v_g`
    /// kept, the normal part relative to the wall reversed). The reference's literal `v_k = v_g`
    /// lets the fluid approach the wall unopposed: in the dam break a particle crossed the floor's
    /// first wall layer at t = 0.15 s (`tests/mdbc_dambreak.rs`).
    FreeSlip,
}

/// mDBC, English et al. (2022), Comput. Part. Mech. 9, doi 10.1007/s40571-021-00403-3
/// (docs/theory.md section 7.2).
///
/// Each wall particle `k` has a ghost node `x_g = x_k + n_k` inside the fluid, `n_k` pointing from
/// `k` to its mirror image across the wall surface (the surface lies `dp/2` outside the last
/// fluid-facing wall layer; the case builder computes `n_k`). Before each force evaluation the
/// fluid is sampled at the ghost node ([`sample_ghost`](crate::sample_ghost): the first-order
/// corrected system for `rho_g` and `grad rho_g`, the Shepard density and velocity, the kernel
/// sum `sum_b V_b W`).
///
/// **The original** ([`Mdbc::clone`] `= None`): `rho_k = rho_g + (x_k - x_g) . grad rho_g`.
/// Fallbacks: where `|det A| < det_min` (dimensionless; 1e-3 as DualSPHysics) the Shepard value
/// `rho_k = sum_b m_b W / sum_b V_b W`; with no fluid within `2h` of the ghost node, `rho0`.
/// The result is clamped to `rho_k >= rho0` as for DBC (walls never pull fluid), and, where the
/// kernel sum is below `submerged_min` (0 disables it), the wall particle keeps `rho0`.
///
/// **The later variant** ([`PressureClone`], DualSPHysics 5.4's "mDBC2"): see there.
///
/// The velocity the fluid sees ([`MdbcVelocity`]) uses the Shepard velocity `v_g`.
/// Wall particles without a normal (`n_k = 0`) keep `rho0` and the wall's velocity.
#[derive(Clone, Copy, Debug)]
pub struct Mdbc<R> {
    /// Reference density `rho0`.
    pub rho0: R,
    /// Smallest `|det A|` for the corrected interpolation (1e-3).
    pub det_min: R,
    /// Smallest ghost-node kernel sum for a wall particle to count as submerged (0: off; the
    /// original variant only).
    pub submerged_min: R,
    /// The velocity mode.
    pub velocity: MdbcVelocity,
    /// The later variant's pressure cloning and switch-off; `None` for the original.
    pub clone: Option<PressureClone<R>>,
    /// The later variant's no-penetration correction of the fluid velocity next to the wall
    /// ([`no_penetration_push`]); the solver applies it in the symplectic corrector.
    pub no_penetration: bool,
}

/// The later mDBC variant (DualSPHysics 5.4, "mDBC2"; its source `JSphCpu_mdbc.cpp`,
/// `InteractionMdbc2CorrectionT2` and `Mdbc2PressClone`), for a wall particle `k` whose ghost
/// node has fluid within its support:
///
/// 1. the ghost density `rho_g`: where the kernel sum `sum_b V_b W < kernel_sum_min` (0.1) the
///    Shepard density, at least `rho0`; else, where `|det A| >= det_min` and the scaled condition
///    number `dp^2 ||A||_inf ||A^-1||_inf <= cond_max` (50), the corrected `rho_g` (not
///    extrapolated); else the Shepard density;
/// 2. pressure cloning: `p_k = p(rho_g) + rho0 (g - a_k) . (x_k - x_g)`, the hydrostatic (and
///    inertial, `a_k` the wall's acceleration) pressure difference between the ghost node and the
///    wall particle, and `rho_k` the density of `p_k` under the Tait equation,
///    `rho_k = rho0 (1 + p_k / B)^(1/gamma)` (DualSPHysics linearises both ways,
///    `p = c0^2 (rho - rho0)`; the exact inverse keeps `p(rho_k) = p_k` for our Tait pressure).
///    No clamp to `rho0`: a wall may pull the fluid as the fluid pulls itself. Where
///    `1 + p_k / B <= 0.001` (a suction near the Tait equation's limit), `rho_k` stops there;
/// 3. a wall particle with no fluid within its ghost node's support is switched off: its mass
///    counts as zero in every fluid equation (`weight` 0), its density is `rho0`.
#[derive(Clone, Copy, Debug)]
pub struct PressureClone<R> {
    /// The Tait constant `B = c0^2 rho0 / gamma`.
    pub b: R,
    /// The Tait exponent `gamma`.
    pub gamma: R,
    /// The particle spacing (scales the condition number).
    pub dp: R,
    /// Largest scaled condition number for the corrected density (50).
    pub cond_max: R,
    /// Smallest kernel sum for the corrected density (0.1).
    pub kernel_sum_min: R,
}

impl<R: Real> PressureClone<R> {
    /// DualSPHysics's thresholds for a Tait equation `(B, gamma)` and spacing `dp`.
    pub fn new(b: R, gamma: R, dp: R) -> Self {
        Self {
            b,
            gamma,
            dp,
            cond_max: R::from_f64(50.0),
            kernel_sum_min: R::from_f64(0.1),
        }
    }

    /// `rho_k` for the wall particle from what its ghost node saw (step 1 and 2 above);
    /// `gn = (g - a_k) . (x_k - x_g)`.
    pub fn wall_density<V: Vector<Real = R>>(&self, s: &GhostSample<V>, rho0: R, det_min: R, gn: R) -> R {
        let rho_g = if s.kernel_sum < self.kernel_sum_min {
            s.shepard_rho.max(rho0)
        } else {
            match s.corrected {
                Some((rho, _)) if s.det.abs() >= det_min && s.condition <= self.cond_max => rho,
                _ => s.shepard_rho,
            }
        };
        let p_g = self.b * ((rho_g / rho0).powf(self.gamma) - R::ONE);
        let p_k = p_g + rho0 * gn;
        let ratio = (R::ONE + p_k / self.b).max(R::from_f64(1e-3));
        rho0 * ratio.powf(R::ONE / self.gamma)
    }
}

/// The no-penetration push of a first-layer wall particle `k` on a fluid particle `a` (DualSPHysics
/// 5.4, `MDBC2_NoPen`, in its fluid-boundary interaction): with `N = |n_k|`, `e = n_k / N`,
/// `d_n = e . (x_a - x_k)` and `u = (v_a - v_wall) . e`, the wall acts when `k` is in the first
/// layer (`N < 1.75 dp`), `|x_a - x_k| < 1.25 dp`, `d_n < 0.75 N` and `a` approaches (`u < 0`):
/// it returns `-(2.5 - 2 max(d_n / N, 0.25)) u e`, the velocity change that removes the
/// approach (and reverses part of it the closer `a` is). The solver averages the pushes over the
/// walls that act and sets `v_a^{n+1} = v_a^n + <push>`, `x_a^{n+1} = x_a^n + dt v_a^{n+1}` in the
/// symplectic corrector.
#[inline(always)]
pub fn no_penetration_push<V: Vector>(
    dp: V::Real,
    x_a: V::Position,
    v_a: V,
    x_k: V::Position,
    n_k: V,
    v_wall: V,
) -> Option<V> {
    let n2 = n_k.dot(n_k);
    let r = V::from_position(x_a - x_k);
    let lim = V::Real::from_f64(1.25) * dp;
    if n2 <= V::Real::ZERO || r.dot(r) >= lim * lim {
        return None;
    }
    let big_n = n2.sqrt();
    if big_n >= V::Real::from_f64(1.75) * dp {
        return None;
    }
    let e = n_k * (V::Real::ONE / big_n);
    let d_n = e.dot(r);
    let u = (v_a - v_wall).dot(e);
    if d_n >= V::Real::from_f64(0.75) * big_n || u >= V::Real::ZERO {
        return None;
    }
    let ratio = (d_n / big_n).max(V::Real::from_f64(0.25));
    let factor = V::Real::from_f64(2.5) - V::Real::from_f64(2.0) * ratio;
    Some(e * (-factor * u))
}

impl<R: Real> Mdbc<R> {
    /// The original mDBC with DualSPHysics's determinant threshold and no submersion switch-off.
    pub fn new(rho0: R, velocity: MdbcVelocity) -> Self {
        Self {
            rho0,
            det_min: R::from_f64(1e-3),
            submerged_min: R::ZERO,
            velocity,
            clone: None,
            no_penetration: false,
        }
    }

    /// The velocity a submerged wall particle shows the fluid.
    #[inline(always)]
    fn shown_velocity<V: Vector<Real = R>>(&self, v_wall: V, v_g: V, n_k: V) -> V {
        match self.velocity {
            MdbcVelocity::Wall => v_wall,
            MdbcVelocity::NoSlip => v_wall * R::from_f64(2.0) - v_g,
            MdbcVelocity::FreeSlip => {
                let e = n_k * (R::ONE / n_k.dot(n_k).sqrt());
                v_g - e * (R::from_f64(2.0) * (v_g - v_wall).dot(e))
            }
        }
    }
}

/// What the ghost node of one wall particle sees, for the original variant:
/// `(rho_k, v_g, sum_b V_b W)` before the clamp and the velocity mode; `None` when no fluid
/// particle is within the kernel support.
#[inline(always)]
pub fn ghost_interpolation<V: Vector, K: Kernel, S: FluidSampler<V>>(
    kernel: &KernelFn<K, V>,
    x_k: V::Position,
    n_k: V,
    fluid: &S,
    det_min: V::Real,
) -> Option<(V::Real, V, V::Real)> {
    let s = sample_ghost(kernel, x_k + n_k.to_position(), None, fluid)?;
    Some((extrapolated_density(&s, n_k, det_min), s.velocity, s.kernel_sum))
}

/// The original variant's `rho_k`: `rho_g + (x_k - x_g) . grad rho_g = rho_g - n_k . grad rho_g`
/// where `|det A| >= det_min`, the Shepard density otherwise.
#[inline(always)]
fn extrapolated_density<V: Vector>(s: &GhostSample<V>, n_k: V, det_min: V::Real) -> V::Real {
    match s.corrected {
        Some((rho_g, grad)) if s.det.abs() >= det_min => rho_g - n_k.dot(grad),
        _ => s.shepard_rho,
    }
}

impl<V: Vector> WallModel<V> for Mdbc<V::Real> {
    const NAME: &'static str = "mDBC";
    const WALL_CONTINUITY: bool = false;

    fn prepare<K: Kernel, S: FluidSampler<V>>(
        &self,
        kernel: &KernelFn<K, V>,
        walls: WallView<'_, V>,
        fluid: &S,
    ) {
        let model = *self;
        let (pos, normal, wall_vel, wall_acc, g) = (
            walls.pos,
            walls.normal,
            walls.wall_vel,
            walls.wall_acc,
            walls.gravity,
        );
        walls
            .rho
            .par_iter_mut()
            .zip(walls.vel.par_iter_mut())
            .zip(walls.weight.par_iter_mut())
            .enumerate()
            .with_min_len(128)
            .for_each(|(k, ((rho, vel), weight))| {
                let (x_k, n_k, v_wall) = (pos[k], normal[k], wall_vel[k]);
                let mut out = (model.rho0, v_wall, V::Real::ONE);
                if n_k.dot(n_k) > V::Real::ZERO {
                    // one gather per wall particle, whichever the variant (one inlined copy of
                    // the neighbour loop: two made the closure a call per neighbour)
                    let x_g = x_k + n_k.to_position();
                    let sample = sample_ghost(kernel, x_g, model.clone.map(|pc| pc.dp), fluid);
                    match (model.clone, sample) {
                        (None, Some(s)) => {
                            if s.kernel_sum >= model.submerged_min {
                                let rho_k = extrapolated_density(&s, n_k, model.det_min);
                                let v = model.shown_velocity(v_wall, s.velocity, n_k);
                                out = (rho_k.max(model.rho0), v, V::Real::ONE);
                            }
                        }
                        (Some(pc), Some(s)) => {
                            // (g - a_k) . (x_k - x_g), x_k - x_g = -n_k
                            let gn = -(g - wall_acc[k]).dot(n_k);
                            let rho_k = pc.wall_density(&s, model.rho0, model.det_min, gn);
                            out = (rho_k, model.shown_velocity(v_wall, s.velocity, n_k), V::Real::ONE);
                        }
                        (Some(_), None) => out.2 = V::Real::ZERO,
                        (None, None) => {}
                    }
                }
                *rho = out.0;
                *vel = out.1;
                *weight = out.2;
            });
    }

    fn no_penetration(&self) -> bool {
        self.no_penetration
    }

    #[inline(always)]
    fn admissible_density(&self, rho: V::Real) -> V::Real {
        rho.max(self.rho0)
    }
}
