//! The solver: one monomorphised type per combination of kernel, diffusion, walls, viscosity and
//! body force.

use crate::body_force::BodyForce;
use crate::eos::Tait;
use crate::error::SolverError;
use crate::neighbour_list::NeighbourList;
use crate::params::Params;
use crate::particles::{FluidParticles, WallParticles};
use crate::viscosity::Viscosity;
use sph_boundary::motion::{RigidPose, WallMotion};
use sph_boundary::WallModel;
use sph_ddt::DensityDiffusion;
use sph_kernels::{Kernel, KernelFn, Real, Vector};
use sph_neighbors::{permute, CellGrid};

/// Scratch buffers reused by every sort, so that a time step allocates nothing.
#[derive(Clone, Debug, Default)]
pub(crate) struct Scratch<V: Vector> {
    pub vec: Vec<V>,
    pub real: Vec<V::Real>,
    pub index: Vec<u32>,
    pub flag: Vec<bool>,
    pub order: Vec<u32>,
}

/// Extremes of one force evaluation, for the variable time step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct EvalStats<R> {
    /// `max_a |f_a|`.
    pub max_acc: R,
    /// `max_ab |v_ab . r_ab / (r^2 + eta^2)|`.
    pub max_visc: R,
    /// Index (sorted order) of the particle with the largest acceleration.
    pub argmax_acc: usize,
}

/// A weakly-compressible SPH solver for one combination of kernel `K`, density diffusion `D`,
/// wall model `B`, viscosity `Vi` and body force `G` in the dimension of `V`.
///
/// Every combination is its own type, so each inner loop is compiled for exactly the terms the
/// scene uses.
#[derive(Debug)]
pub struct Solver<V, K, D, B, Vi, G>
where
    V: Vector,
    K: Kernel,
    D: DensityDiffusion<V>,
    B: WallModel<V>,
    Vi: Viscosity<V>,
    G: BodyForce<V>,
{
    pub(crate) params: Params<V>,
    pub(crate) kernel: KernelFn<K, V>,
    pub(crate) eos: Tait<V::Real>,
    pub(crate) ddt: D,
    pub(crate) wall_model: B,
    pub(crate) viscosity: Vi,
    pub(crate) body: G,
    pub(crate) fluid: FluidParticles<V>,
    pub(crate) walls: WallParticles<V>,
    pub(crate) fluid_grid: CellGrid<V>,
    pub(crate) wall_grid: CellGrid<V>,
    pub(crate) ddt_gradient: Vec<D::Gradient>,
    /// The fluid densities as the diffusion term takes them
    /// (`DensityDiffusion::diffused_density`), for the schemes that shift them only.
    pub(crate) ddt_rho: Vec<V::Real>,
    /// The fluid neighbours the pre-pass records for the force loop (schemes with a pre-pass).
    pub(crate) neighbours: NeighbourList<V>,
    pub(crate) scratch: Scratch<V>,
    pub(crate) time: f64,
    pub(crate) step: u64,
    /// Symplectic: the corrector's step limit of the previous step.
    pub(crate) dt_limit: Option<V::Real>,
    /// Verlet: steps since the last Euler step.
    pub(crate) verlet_count: u32,
    pub(crate) last_dt: f64,
    pub(crate) n_excluded_density: usize,
    pub(crate) n_excluded_domain: usize,
    /// The motion law of each wall group (`None`: fixed).
    pub(crate) motions: Vec<Option<WallMotion>>,
    /// Each group's pose at the last move (scratch, reused).
    pub(crate) poses: Vec<RigidPose>,
    /// The poses at `t -+ ACC_EPS` (moving walls' accelerations).
    pub(crate) poses_around: (Vec<RigidPose>, Vec<RigidPose>),
    /// The no-penetration pushes of the current step (later mDBC variant; empty otherwise).
    pub(crate) no_pen_push: Vec<Option<V>>,
    /// True when some wall group moves.
    pub(crate) walls_move: bool,
    /// Damping zones (empty: none).
    pub(crate) damping: Vec<crate::damping::DampingZone>,
    /// Particle shifting (`None`: off).
    pub(crate) shifting: Option<crate::shifting::Shifting>,
    /// Shifting displacements (scratch, one per fluid particle when shifting is on).
    pub(crate) shift: Vec<crate::shifting::Shift<V>>,
}

impl<V, K, D, B, Vi, G> Solver<V, K, D, B, Vi, G>
where
    V: Vector,
    K: Kernel,
    D: DensityDiffusion<V>,
    B: WallModel<V>,
    Vi: Viscosity<V>,
    G: BodyForce<V>,
{
    /// A solver over the given particles. Walls are sorted by cell once (they are fixed).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        params: Params<V>,
        ddt: D,
        wall_model: B,
        viscosity: Vi,
        body: G,
        fluid: FluidParticles<V>,
        walls: WallParticles<V>,
    ) -> Result<Self, SolverError> {
        let kernel = KernelFn::<K, V>::new(params.h);
        let cell = kernel.support();
        let n = fluid.len();
        let mut s = Self {
            eos: Tait::new(params.rho0, params.c0).with_background(params.background_pressure),
            kernel,
            ddt,
            wall_model,
            viscosity,
            body,
            fluid,
            walls,
            fluid_grid: CellGrid::new(cell),
            wall_grid: CellGrid::new(cell),
            ddt_gradient: if D::NEEDS_PREPASS {
                vec![Default::default(); n]
            } else {
                Vec::new()
            },
            ddt_rho: if D::SHIFTS_DENSITY {
                vec![V::Real::ZERO; n]
            } else {
                Vec::new()
            },
            neighbours: NeighbourList::default(),
            scratch: Scratch::default(),
            time: 0.0,
            step: 0,
            dt_limit: None,
            verlet_count: 0,
            last_dt: 0.0,
            n_excluded_density: 0,
            n_excluded_domain: 0,
            motions: Vec::new(),
            poses: Vec::new(),
            poses_around: (Vec::new(), Vec::new()),
            no_pen_push: Vec::new(),
            walls_move: false,
            damping: Vec::new(),
            shifting: None,
            shift: Vec::new(),
            params,
        };
        let (lo, hi) = (s.params.domain_min, s.params.domain_max);
        s.fluid_grid.reserve(lo, hi, n);
        s.sort_walls()?;
        s.sort_fluid()?;
        Ok(s)
    }

    /// The run's constants.
    pub fn params(&self) -> &Params<V> {
        &self.params
    }

    /// The fluid particles (`0..n_active` active).
    pub fn fluid(&self) -> &FluidParticles<V> {
        &self.fluid
    }

    /// The wall particles.
    pub fn walls(&self) -> &WallParticles<V> {
        &self.walls
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps taken.
    pub fn step_count(&self) -> u64 {
        self.step
    }

    /// The equation of state.
    pub fn eos(&self) -> &Tait<V::Real> {
        &self.eos
    }

    /// The kernel.
    pub fn kernel(&self) -> &KernelFn<K, V> {
        &self.kernel
    }

    pub(crate) fn sort_walls(&mut self) -> Result<(), SolverError> {
        if !B::PRESENT || self.walls.is_empty() {
            return Ok(());
        }
        if self.wall_grid.any_periodic() {
            let grid = &self.wall_grid;
            self.walls.pos.iter_mut().for_each(|x| *x = grid.wrap(*x));
        }
        let order = self
            .wall_grid
            .sort(&self.walls.pos, None)
            .map_err(|source| SolverError::Grid {
                step: self.step,
                time: self.time,
                source,
            })?;
        let w = &mut self.walls;
        let sc = &mut self.scratch;
        // the order is copied into scratch (not a fresh Vec): moving walls sort every step
        sc.order.clear();
        sc.order.extend_from_slice(order);
        let order = &sc.order;
        permute(order, &mut w.pos, &mut sc.vec);
        permute(order, &mut w.vel, &mut sc.vec);
        permute(order, &mut w.normal, &mut sc.vec);
        permute(order, &mut w.wall_vel, &mut sc.vec);
        permute(order, &mut w.rho, &mut sc.real);
        permute(order, &mut w.rho_saved, &mut sc.real);
        permute(order, &mut w.id, &mut sc.index);
        permute(order, &mut w.pos0, &mut sc.vec);
        permute(order, &mut w.normal0, &mut sc.vec);
        permute(order, &mut w.group, &mut sc.index);
        permute(order, &mut w.wall_acc, &mut sc.vec);
        permute(order, &mut w.weight, &mut sc.real);
        Ok(())
    }

    /// Marks particles outside the domain as excluded, sorts the fluid by cell and reorders every
    /// per-particle array.
    pub(crate) fn sort_fluid(&mut self) -> Result<(), SolverError> {
        let (lo, hi) = (self.params.domain_min, self.params.domain_max);
        let f = &mut self.fluid;
        if self.fluid_grid.any_periodic() {
            // a particle that crossed a period's end re-enters at the other
            crate::update::wrap_periodic(&mut f.pos[..f.n_active], &self.fluid_grid);
        }
        for i in 0..f.n_active {
            let x = f.pos[i];
            let mut outside = false;
            for d in 0..V::DIM {
                // a NaN position also fails both comparisons and is caught by the checks
                outside |= x.get(d) < lo.get(d) || x.get(d) > hi.get(d);
            }
            if outside && x.is_finite() && !f.excluded[i] {
                f.excluded[i] = true;
                self.n_excluded_domain += 1;
            }
        }
        let (step, time) = (self.step, self.time);
        let order = self
            .fluid_grid
            .sort(&f.pos, Some(&f.excluded))
            .map_err(|source| match source {
                sph_neighbors::GridError::NonFinite { index } => SolverError::NonFinite {
                    step,
                    time,
                    id: f.id[index],
                    field: "position",
                },
                source => SolverError::Grid { step, time, source },
            })?;
        let sc = &mut self.scratch;
        sc.order.clear();
        sc.order.extend_from_slice(order);
        let order = &sc.order;
        permute(order, &mut f.pos, &mut sc.vec);
        permute(order, &mut f.vel, &mut sc.vec);
        permute(order, &mut f.pos_saved, &mut sc.vec);
        permute(order, &mut f.vel_saved, &mut sc.vec);
        permute(order, &mut f.rho, &mut sc.real);
        permute(order, &mut f.rho_saved, &mut sc.real);
        permute(order, &mut f.id, &mut sc.index);
        permute(order, &mut f.excluded, &mut sc.flag);
        f.n_active = self.fluid_grid.n_active();
        Ok(())
    }

    /// Checks the fluid after a step: non-finite values stop the run; densities outside the
    /// exclusion limits mark the particle excluded (the next sort removes it); densities beyond
    /// `[0.5, 2] rho0` stop the run.
    pub(crate) fn check_state(&mut self) -> Result<(), SolverError> {
        let (step, time) = (self.step, self.time);
        let rho0 = self.params.rho0;
        let half = V::Real::from_f64(0.5);
        let two = V::Real::from_f64(2.0);
        let f = &mut self.fluid;
        for i in 0..f.n_active {
            let id = f.id[i];
            let non_finite = |field| SolverError::NonFinite {
                step,
                time,
                id,
                field,
            };
            if !f.pos[i].is_finite() {
                return Err(non_finite("position"));
            }
            if !f.vel[i].is_finite() {
                return Err(non_finite("velocity"));
            }
            let rho = f.rho[i];
            if !rho.is_finite() {
                return Err(non_finite("density"));
            }
            if rho < rho0 * half || rho > rho0 * two {
                return Err(SolverError::DensityOutOfRange {
                    step,
                    time,
                    id,
                    rho: rho.to_f64(),
                    rho0: rho0.to_f64(),
                });
            }
            if rho < self.params.rho_min || rho > self.params.rho_max {
                f.excluded[i] = true;
                self.n_excluded_density += 1;
            }
        }
        if B::WALL_CONTINUITY && self.wall_model.integrates_continuity() {
            if let Some(k) = self.walls.rho.iter().position(|r| !r.is_finite()) {
                return Err(SolverError::NonFinite {
                    step,
                    time,
                    id: self.walls.id[k],
                    field: "wall density",
                });
            }
        }
        Ok(())
    }
}
