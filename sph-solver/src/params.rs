//! The numbers a run is defined by, derived once from the case.

use sph_kernels::Vector;

/// Time integration scheme.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Integrator {
    /// Symplectic position Verlet: two force evaluations per step (the default).
    #[default]
    Symplectic,
    /// Verlet with an Euler step every [`Params::verlet_euler_every`] steps: one force
    /// evaluation per step (DualSPHysics's default).
    Verlet,
}

/// Physical and numerical constants of a run.
#[derive(Clone, Copy, Debug)]
pub struct Params<V: Vector> {
    /// Particle spacing `dp` (m).
    pub dp: V::Real,
    /// Smoothing length `h` (m).
    pub h: V::Real,
    /// Reference density `rho0` (kg/m^3).
    pub rho0: V::Real,
    /// Reference sound speed `c0` (m/s).
    pub c0: V::Real,
    /// Particle mass `m = rho0 dp^d` (kg, or kg/m in 2D).
    pub mass: V::Real,
    /// Regularisation `eta^2 = 0.01 h^2`.
    pub eta2: V::Real,
    /// Courant number of the variable step.
    pub cfl: V::Real,
    /// Smallest admissible step `CFL h / (4 c0)`: a step below it means the run is breaking down.
    pub dt_min: V::Real,
    /// Fluid particles whose density leaves `[rho_min, rho_max]` are excluded (DualSPHysics
    /// RhopOutMin/Max).
    pub rho_min: V::Real,
    /// Upper density limit.
    pub rho_max: V::Real,
    /// Fluid particles leaving the box `[domain_min, domain_max]` are excluded.
    pub domain_min: V::Position,
    /// Upper corner of the domain.
    pub domain_max: V::Position,
    /// The integrator.
    pub integrator: Integrator,
    /// Verlet: an Euler step every this many steps (40 in DualSPHysics).
    pub verlet_euler_every: u32,
    /// Background pressure `p_b` added by the equation of state (Pa, 0 for free-surface flows;
    /// see [`crate::Tait`]).
    pub background_pressure: V::Real,
}
