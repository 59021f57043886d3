//! What a step does after its integrator's update: the damping zones' velocity relaxation
//! (`crate::damping`) and particle shifting (`crate::shifting`, docs/theory.md section 8.3).

use crate::damping::DampingZone;
use crate::particles::{FluidParticles, WallParticles};
use crate::shifting::{Shift, Shifting, ShiftingForm, DELTA_PLUS_R};
use crate::solver_core::Core;
use rayon::prelude::*;
use sph_kernels::{Kernel, KernelFn, Real, Vector};
use sph_neighbors::CellGrid;

impl<V: Vector> Core<V> {
    /// Sets the damping zones (none by default; a scene without them pays nothing).
    pub fn set_damping(&mut self, zones: Vec<DampingZone>) {
        self.damping = zones;
    }

    /// Multiplies each fluid velocity by the factors of the zones it is in, for a step `dt`.
    pub(crate) fn apply_damping(&mut self, dt: f64) {
        let n = self.fluid.n_active;
        crate::update::damp(&mut self.fluid, n, &self.damping, dt);
    }

    /// Turns particle shifting on (`Some`) or off; reserves its buffer, so a step allocates
    /// nothing.
    pub fn set_shifting(&mut self, shifting: Option<Shifting>) {
        self.shifting = shifting;
        if shifting.is_some() {
            self.shift.resize(self.fluid.len(), Shift::ZERO);
        }
    }

    /// Moves each active fluid particle by its shifting displacement for the step `dt` just
    /// taken (see the module documentation). A no-op without shifting.
    pub(crate) fn apply_shifting<K: Kernel>(&mut self, dt: V::Real, kernel: &KernelFn<K, V>) {
        let Some(settings) = self.shifting else {
            return;
        };
        let correct = settings.taylor_correction;
        let n = self.fluid.n_active;
        let (fluid, walls) = (&self.fluid, &self.walls);
        let (fgrid, wgrid) = (&self.fluid_grid, &self.wall_grid);
        let kernel = *kernel;
        let m = self.params.mass;
        let h = self.params.h;
        let law = match settings.form {
            ShiftingForm::Fickian => Law::Fickian {
                scale: V::Real::from_f64(settings.fickian_coefficient()) * h * dt,
            },
            ShiftingForm::DeltaPlus => {
                // CFL Ma (2h)^2 with CFL = dt c0 / h and Ma = U_max / c0
                let u_max = fluid.vel[..n]
                    .par_iter()
                    .map(|v| v.length())
                    .reduce(|| V::Real::ZERO, V::Real::max);
                Law::DeltaPlus {
                    scale: V::Real::from_f64(4.0) * h * u_max * dt,
                    r: V::Real::from_f64(DELTA_PLUS_R),
                    inv_w_dp: V::Real::ONE / kernel.value(self.params.dp),
                }
            }
        };
        let div_min = V::Real::from_f64(settings.div_min(V::DIM));
        self.shift.resize(fluid.len(), Shift::ZERO);
        let walls = if self.wall_traits.present {
            Some((wgrid, walls))
        } else {
            None
        };
        let shift = &mut self.shift[..n];
        if correct {
            shift_displacements::<V, K, true>(shift, fluid, fgrid, walls, &kernel, m, law, div_min);
        } else {
            shift_displacements::<V, K, false>(shift, fluid, fgrid, walls, &kernel, m, law, div_min);
        }
        let fluid = &mut self.fluid;
        fluid.pos[..n]
            .par_iter_mut()
            .zip(fluid.vel[..n].par_iter_mut())
            .zip(fluid.rho[..n].par_iter_mut())
            .zip(self.shift[..n].par_iter())
            .with_min_len(4096)
            .for_each(|(((x, v), rho), d)| {
                *x += d.dr.to_position();
                if correct {
                    *v += d.dv;
                    *rho += d.drho;
                }
            });
    }
}

/// The law's constants for one step.
#[derive(Clone, Copy)]
enum Law<R> {
    /// `delta r_a = -scale |v_a| grad C_a`, `scale = A h dt`.
    Fickian { scale: R },
    /// `delta r_a = -scale sum_b [1 + r (W_ab/W(dp))^4] V_b grad_a W_ab`,
    /// `scale = 4 h U_max dt`, `inv_w_dp = 1/W(dp)`.
    DeltaPlus { scale: R, r: R, inv_w_dp: R },
}

/// The shifting displacement of each active fluid particle (see the module documentation),
/// generic over the vector and the kernel only (compiled once per pair of them, not once per
/// solver: `crate::update`).
#[allow(clippy::too_many_arguments)]
fn shift_displacements<V: Vector, K: Kernel, const CORRECT: bool>(
    shift: &mut [Shift<V>],
    fluid: &FluidParticles<V>,
    fgrid: &CellGrid<V>,
    walls: Option<(&CellGrid<V>, &WallParticles<V>)>,
    kernel: &KernelFn<K, V>,
    m: V::Real,
    law: Law<V::Real>,
    div_min: V::Real,
) {
    let n = shift.len();
    shift
        .par_iter_mut()
        .enumerate()
        .with_min_len(512)
        .for_each(|(a, shift)| {
            let xa = fluid.pos[a];
            let (va, rho_a) = (fluid.vel[a], fluid.rho[a]);
            let mut grad_c = V::ZERO;
            let mut div_r = V::Real::ZERO;
            // grad v_a and grad rho_a, for the Taylor correction only
            let mut grad_v = V::MAT_ZERO;
            let mut grad_rho = V::ZERO;
            let mut add = |r_ab: V, r2: V::Real, vol: V::Real| {
                let r = r2.sqrt();
                let f = kernel.grad_factor(r);
                div_r -= r2 * f * vol;
                let weight = match law {
                    Law::Fickian { .. } => vol,
                    Law::DeltaPlus {
                        r: big_r, inv_w_dp, ..
                    } => {
                        let q = kernel.value(r) * inv_w_dp;
                        let q2 = q * q;
                        vol * (V::Real::ONE + big_r * q2 * q2)
                    }
                };
                grad_c += r_ab * (f * weight);
            };
            fgrid.for_each_neighbor(xa, &fluid.pos[..n], |b, r_ab, r2| {
                if b != a {
                    let vol = m / fluid.rho[b];
                    add(r_ab, r2, vol);
                    if CORRECT {
                        let grad_w = r_ab * (kernel.grad_factor(r2.sqrt()) * vol);
                        grad_v = grad_v + (fluid.vel[b] - va).outer(grad_w);
                        grad_rho += grad_w * (fluid.rho[b] - rho_a);
                    }
                }
            });
            if let Some((wgrid, walls)) = walls {
                wgrid.for_each_neighbor(xa, &walls.pos, |k, r_ak, r2| {
                    add(r_ak, r2, m / walls.rho[k]);
                });
            }
            let dr = if div_r < div_min {
                V::ZERO
            } else {
                match law {
                    Law::Fickian { scale } => grad_c * (-(scale * va.length())),
                    Law::DeltaPlus { scale, .. } => grad_c * (-scale),
                }
            };
            *shift = if CORRECT {
                Shift {
                    dr,
                    dv: V::mat_mul(grad_v, dr),
                    drho: grad_rho.dot(dr),
                }
            } else {
                Shift { dr, ..Shift::ZERO }
            };
        });
}
