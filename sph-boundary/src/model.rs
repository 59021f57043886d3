//! The trait a wall boundary condition implements.

use core::fmt::Debug;
use sph_kernels::{Kernel, KernelFn, Vector};

/// Read access to the fluid around a point, as a wall model needs it (mDBC interpolates the fluid
/// at ghost nodes). The solver implements it over its neighbour grid.
pub trait FluidSampler<V: Vector>: Sync {
    /// `state = f(state, x - x_b, |x - x_b|^2, m_b, rho_b, v_b)` for every fluid particle `b`
    /// within the kernel support of `x`, starting from `init`; returns the last state. The sums
    /// are threaded through by value, not captured by reference, so that a sampler whose query
    /// is not fully inlined (the solver's grid, with its periodic branch) does not force them
    /// into memory (`sph_neighbors::CellGrid::fold_neighbors`). `x` is a position (double
    /// precision, [`Vector::Position`]); the offsets `x - x_b` are in `V`'s precision.
    fn fold_fluid_near<S, F>(&self, x: V::Position, init: S, f: F) -> S
    where
        S: Copy,
        F: FnMut(S, V, V::Real, V::Real, V::Real, V) -> S;
}

/// The wall particles' arrays that a wall model may update before a force evaluation.
#[derive(Debug)]
pub struct WallView<'a, V: Vector> {
    /// Positions (read only).
    pub pos: &'a [V::Position],
    /// Vectors from each wall particle to its ghost node, `x_g - x_k` (mDBC; zero where the
    /// case builder gave none).
    pub normal: &'a [V],
    /// The wall's own (prescribed) velocity at each wall particle.
    pub wall_vel: &'a [V],
    /// Densities.
    pub rho: &'a mut [V::Real],
    /// Velocities the fluid sees in its momentum and continuity equations.
    pub vel: &'a mut [V],
    /// The wall's own (prescribed) acceleration at each wall particle (mDBC's pressure cloning).
    pub wall_acc: &'a [V],
    /// The gravity vector `g`.
    pub gravity: V,
    /// Each wall particle's weight in the fluid equations: its mass counts as `weight m`
    /// (1; 0 for a particle the later mDBC variant switches off). Set by every `prepare`.
    pub weight: &'a mut [V::Real],
}

/// A wall boundary condition: what the wall particles' density is and how it evolves.
///
/// The solver asks three things of it: whether wall particles exist at all ([`WallModel::PRESENT`];
/// without walls every wall loop is compiled out), whether wall density follows a continuity
/// equation over fluid neighbours ([`WallModel::WALL_CONTINUITY`], DBC), and, before each force
/// evaluation, to [`WallModel::prepare`] the wall state (mDBC's ghost-node extrapolation plugs in
/// here, without touching the solver).
pub trait WallModel<V: Vector>: Copy + Send + Sync + Debug + 'static {
    /// Name used in reports.
    const NAME: &'static str;
    /// False for a scene without walls.
    const PRESENT: bool = true;
    /// True when `d rho_k / dt = sum_b m_b v_kb . grad_k W_kb` may be integrated for wall
    /// particles (the loop is compiled in); [`WallModel::integrates_continuity`] says whether this
    /// value does.
    const WALL_CONTINUITY: bool;

    /// The name of this value's model in reports ([`WallModel::NAME`] unless chosen at run time).
    fn name(&self) -> &'static str {
        Self::NAME
    }

    /// Whether this value integrates wall continuity (a runtime choice for [`crate::Walls`]; the
    /// const for every other model).
    #[inline(always)]
    fn integrates_continuity(&self) -> bool {
        Self::WALL_CONTINUITY
    }

    /// Sets the wall state from the fluid before a force evaluation (no-op for DBC).
    #[inline(always)]
    fn prepare<K: Kernel, S: FluidSampler<V>>(
        &self,
        _kernel: &KernelFn<K, V>,
        _walls: WallView<'_, V>,
        _fluid: &S,
    ) {
    }

    /// Whether the solver applies the no-penetration correction of the later mDBC variant
    /// ([`crate::no_penetration_push`]) to the fluid next to the walls.
    #[inline(always)]
    fn no_penetration(&self) -> bool {
        false
    }

    /// The density a wall particle keeps after an update (DBC clamps to at least `rho0`).
    fn admissible_density(&self, rho: V::Real) -> V::Real;
}
