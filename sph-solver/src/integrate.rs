//! Time integration: symplectic position Verlet and Verlet (`sph-formulas.md` section 5).

use crate::body_force::BodyForce;
use crate::error::SolverError;
use crate::params::Integrator;
use crate::solver::Solver;
use crate::update;
use crate::viscosity::Viscosity;
use sph_boundary::WallModel;
use sph_ddt::DensityDiffusion;
use sph_kernels::{Kernel, Real, Vector};

/// What one step did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepReport {
    /// The step used (s).
    pub dt: f64,
    /// Simulated time after the step (s).
    pub time: f64,
    /// Steps taken so far.
    pub step: u64,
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
    /// Advances the state by one variable time step.
    pub fn step(&mut self) -> Result<StepReport, SolverError> {
        let dt = match self.params.integrator {
            Integrator::Symplectic => self.step_symplectic()?,
            Integrator::Verlet => self.step_verlet()?,
        };
        if !self.damping.is_empty() {
            self.apply_damping(dt.to_f64());
        }
        self.apply_shifting(dt);
        self.time += dt.to_f64();
        self.step += 1;
        self.last_dt = dt.to_f64();
        // moving walls end the step where the motion law puts them at the new time
        self.move_walls(self.time)?;
        self.check_state()?;
        self.sort_fluid()?;
        if self.fluid.n_active == 0 {
            return Err(SolverError::NoFluidLeft {
                step: self.step,
                time: self.time,
            });
        }
        Ok(StepReport {
            dt: self.last_dt,
            time: self.time,
            step: self.step,
        })
    }

    /// The step the next call to [`Solver::step`] would start from, estimated by a force
    /// evaluation at the current state (for `sph check`).
    pub fn estimate_time_step(&mut self) -> f64 {
        let s = self.evaluate();
        let dt = self.time_step(&s);
        dt.to_f64()
    }

    fn checked_dt(&self, dt: V::Real, argmax: usize) -> Result<V::Real, SolverError> {
        // written so that a NaN step fails too
        if dt.is_nan() || dt < self.params.dt_min {
            let id = self.fluid.id.get(argmax).copied().unwrap_or(u32::MAX);
            return Err(SolverError::TimeStepCollapse {
                step: self.step,
                time: self.time,
                dt: dt.to_f64(),
                dt_min: self.params.dt_min.to_f64(),
                id,
            });
        }
        Ok(dt)
    }

    /// Symplectic position Verlet. Predictor with the derivatives at `n`:
    /// `r^{n+1/2} = r^n + dt/2 v^n`, `v^{n+1/2} = v^n + dt/2 a^n`, `rho^{n+1/2} = rho^n + dt/2 D^n`;
    /// corrector with the derivatives at `n+1/2`: `v^{n+1} = v^n + dt a^{n+1/2}`,
    /// `r^{n+1} = r^n + dt/2 (v^n + v^{n+1})`, `rho^{n+1} = rho^n (2 - eps)/(2 + eps)`,
    /// `eps = -(D/rho)^{n+1/2} dt`. The step is the smaller of this evaluation's and the previous
    /// corrector's (as DualSPHysics). With the later mDBC variant's no-penetration correction,
    /// the particles it pushes (at `n+1/2`) get `v^{n+1} = v^n + push`, `r^{n+1} = r^n + dt v^{n+1}`
    /// instead (`crate::no_penetration`).
    fn step_symplectic(&mut self) -> Result<V::Real, SolverError> {
        let s = self.evaluate();
        let mut dt = self.time_step(&s);
        if let Some(limit) = self.dt_limit {
            dt = dt.min(limit);
        }
        let dt = self.checked_dt(dt, s.argmax_acc)?;
        let half = dt * V::Real::from_f64(0.5);
        update::symplectic_predict(&mut self.fluid, half);
        if B::WALL_CONTINUITY && self.wall_model.integrates_continuity() {
            update::wall_predict(&mut self.walls, self.wall_model, half);
        }
        self.move_walls(self.time + half.to_f64())?;
        self.sort_fluid()?;
        let s2 = self.evaluate();
        self.dt_limit = Some(self.time_step(&s2));
        let no_pen = B::PRESENT && self.wall_model.no_penetration();
        if no_pen {
            let dp = self.params.dp;
            crate::no_penetration::pushes(
                &mut self.no_pen_push,
                &self.fluid,
                &self.walls,
                &self.wall_grid,
                dp,
            );
        }
        update::symplectic_correct(&mut self.fluid, dt);
        if no_pen {
            crate::no_penetration::apply(&mut self.fluid, &self.no_pen_push, dt);
        }
        if B::WALL_CONTINUITY && self.wall_model.integrates_continuity() {
            update::wall_correct(&mut self.walls, self.wall_model, dt);
        }
        Ok(dt)
    }

    /// Verlet: `v^{n+1} = v^{n-1} + 2 dt a^n`, `r^{n+1} = r^n + dt v^n + dt^2/2 a^n`,
    /// `rho^{n+1} = rho^{n-1} + 2 dt D^n`; every `verlet_euler_every` steps (and at the first step,
    /// where no level `n-1` exists) an Euler step `v^{n+1} = v^n + dt a^n`,
    /// `rho^{n+1} = rho^n + dt D^n` decouples the two interleaved solutions.
    fn step_verlet(&mut self) -> Result<V::Real, SolverError> {
        let s = self.evaluate();
        let dt = self.checked_dt(self.time_step(&s), s.argmax_acc)?;
        let euler = self.step == 0 || self.verlet_count + 1 >= self.params.verlet_euler_every;
        self.verlet_count = if euler { 0 } else { self.verlet_count + 1 };
        update::verlet_update(&mut self.fluid, dt, euler);
        if B::WALL_CONTINUITY && self.wall_model.integrates_continuity() {
            update::wall_verlet(&mut self.walls, self.wall_model, dt, euler);
        }
        Ok(dt)
    }
}
