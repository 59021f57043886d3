//! # sph-boundary
//!
//! Wall boundary conditions for SPH, behind one trait ([`WallModel`]) so that a solver generic
//! over it gets one loop per model and a scene without walls ([`NoWalls`]) has no wall code.
//!
//! - [`Dbc`]: dynamic boundary conditions (Crespo et al. 2007). Wall particles integrate
//!   `d rho_k/dt = sum_b m_b v_kb . grad_k W_kb` over fluid neighbours, `rho_k >= rho0`, and
//!   their pressure `p(rho_k)` from the equation of state repels the fluid.
//!
//! - [`Mdbc`]: modified DBC (English et al. 2022). Before each force evaluation, each wall
//!   particle's density is extrapolated from a first-order corrected interpolation of the fluid at
//!   its ghost node (mirrored across the wall surface), with Shepard and `rho0` fallbacks, and
//!   the velocity it shows the fluid follows [`MdbcVelocity`] (wall, no-slip, free-slip). It
//!   plugs in through [`WallModel::prepare`], which receives the kernel, the wall arrays
//!   ([`WallView`]) and a [`FluidSampler`] over the fluid. The later variant
//!   ([`PressureClone`], DualSPHysics 5.4's mDBC2) clones the ghost node's pressure to the wall
//!   with the hydrostatic difference, switches off wall particles with no fluid near, and may
//!   push approaching fluid back ([`no_penetration_push`]).
//!
//! ## Example
//! ```
//! use glam::DVec2;
//! use sph_boundary::{Dbc, WallModel};
//!
//! let dbc = Dbc { rho0: 1000.0 };
//! // a wall particle never goes below the reference density
//! assert_eq!(WallModel::<DVec2>::admissible_density(&dbc, 990.0), 1000.0);
//! assert!(<Dbc<f64> as WallModel<DVec2>>::WALL_CONTINUITY);
//! ```
#![warn(missing_docs)]

mod dbc;
mod ghost;
mod mdbc;
mod model;
pub mod motion;
mod small_system;
mod walls;

pub use dbc::{Dbc, NoWalls};
pub use ghost::{sample_ghost, GhostSample};
pub use mdbc::{ghost_interpolation, no_penetration_push, Mdbc, MdbcVelocity, PressureClone};
pub use model::{FluidSampler, WallModel, WallView};
pub use small_system::solve as solve_small_system;
pub use walls::Walls;
