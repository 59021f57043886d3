//! Particle state as structure-of-arrays.

use crate::density_low::keeps_low_part;
use sph_kernels::{Real, Vector};

/// `n` zero low parts of the densities where `R` keeps them, none in double
/// (`density_low.rs`).
fn low_parts<R: Real>(n: usize) -> Vec<R> {
    if keeps_low_part::<R>() {
        vec![R::ZERO; n]
    } else {
        Vec::new()
    }
}

/// The fluid particles. After every sort, particles `0..n_active` are the active ones, ordered by
/// cell; excluded particles follow and are never touched again.
#[derive(Clone, Debug, Default)]
pub struct FluidParticles<V: Vector> {
    /// Positions `r`, in double precision whatever the arithmetic's ([`Vector::Position`]).
    pub pos: Vec<V::Position>,
    /// Velocities `v`.
    pub vel: Vec<V>,
    /// Densities `rho`.
    pub rho: Vec<V::Real>,
    /// Pressures `p(rho)`, refreshed at every force evaluation.
    pub press: Vec<V::Real>,
    /// Stable identifiers (the index at creation).
    pub id: Vec<u32>,
    /// Excluded (left the domain or the density limits).
    pub excluded: Vec<bool>,
    /// Accelerations `dv/dt` of the last force evaluation.
    pub acc: Vec<V>,
    /// Density rates `drho/dt` of the last force evaluation (continuity plus diffusion).
    pub drho: Vec<V::Real>,
    /// Saved positions (symplectic: level n).
    pub pos_saved: Vec<V::Position>,
    /// Saved velocities (symplectic: level n; Verlet: level n-1).
    pub vel_saved: Vec<V>,
    /// Saved densities (symplectic: level n; Verlet: level n-1).
    pub rho_saved: Vec<V::Real>,
    /// The low parts of `rho` (`density_low.rs`): in single precision, a particle's density is
    /// `rho + rho_lo`; empty in double.
    pub rho_lo: Vec<V::Real>,
    /// The low parts of `rho_saved`, as `rho_lo`.
    pub rho_saved_lo: Vec<V::Real>,
    /// Number of active particles.
    pub n_active: usize,
}

impl<V: Vector> FluidParticles<V> {
    /// Fluid particles at rest-or-moving initial state.
    pub fn new(pos: Vec<V::Position>, vel: Vec<V>, rho: Vec<V::Real>) -> Self {
        let n = pos.len();
        Self {
            press: vec![Default::default(); n],
            id: (0..n as u32).collect(),
            excluded: vec![false; n],
            acc: vec![V::ZERO; n],
            drho: vec![Default::default(); n],
            pos_saved: pos.clone(),
            vel_saved: vel.clone(),
            rho_saved: rho.clone(),
            rho_lo: low_parts::<V::Real>(n),
            rho_saved_lo: low_parts::<V::Real>(n),
            pos,
            vel,
            rho,
            n_active: n,
        }
    }

    /// Total number of particles, excluded ones included.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
}

/// The wall particles, sorted by cell (once for fixed walls, at every move for moving ones).
///
/// The arrays that only some scenes use are empty in the others, so a particle does not carry
/// them (120 B a wall particle in 3D): the ghost vectors `normal`, with mDBC only
/// ([`WallParticles::set_normals`]); `wall_vel` and `wall_acc`, with mDBC or moving walls;
/// `pos0`, and `normal0` with mDBC, with moving walls only ([`WallParticles::enable_motion`]).
#[derive(Clone, Debug, Default)]
pub struct WallParticles<V: Vector> {
    /// Positions (double precision, as the fluid's).
    pub pos: Vec<V::Position>,
    /// Velocities the fluid sees.
    pub vel: Vec<V>,
    /// Densities.
    pub rho: Vec<V::Real>,
    /// Pressures.
    pub press: Vec<V::Real>,
    /// Density rates (DBC continuity).
    pub drho: Vec<V::Real>,
    /// Saved densities (as for the fluid).
    pub rho_saved: Vec<V::Real>,
    /// The low parts of `rho` and `rho_saved`, as the fluid's; empty in double. Only DBC's
    /// continuity updates them (mDBC sets the densities from the fluid at every evaluation).
    pub rho_lo: Vec<V::Real>,
    /// The low parts of `rho_saved`.
    pub rho_saved_lo: Vec<V::Real>,
    /// Stable identifiers, numbered after the fluid's.
    pub id: Vec<u32>,
    /// Vector to each particle's mDBC ghost node (zero where there is none); empty without mDBC.
    pub normal: Vec<V>,
    /// The walls' own (prescribed) velocity; zero for fixed walls; empty for fixed DBC walls.
    pub wall_vel: Vec<V>,
    /// Positions as built (`t = 0` of the motion laws); empty for fixed walls.
    pub pos0: Vec<V::Position>,
    /// Ghost vectors as built; empty for fixed walls and without mDBC.
    pub normal0: Vec<V>,
    /// The wall group of each particle (index into the case's wall groups).
    pub group: Vec<u32>,
    /// The walls' own (prescribed) acceleration; zero for fixed walls (mDBC's pressure cloning);
    /// empty for fixed DBC walls.
    pub wall_acc: Vec<V>,
    /// Each particle's weight in the fluid equations (mass `weight m`): 1, or 0 where the later
    /// mDBC variant switched it off. Set by the wall model before every force evaluation.
    pub weight: Vec<V::Real>,
}

impl<V: Vector> WallParticles<V> {
    /// Wall particles at rest with density `rho`; ids start at `first_id`; without ghost vectors
    /// or motion.
    pub fn new(pos: Vec<V::Position>, rho: Vec<V::Real>, first_id: u32) -> Self {
        let n = pos.len();
        Self {
            vel: vec![V::ZERO; n],
            normal: Vec::new(),
            wall_vel: Vec::new(),
            press: vec![Default::default(); n],
            drho: vec![Default::default(); n],
            rho_saved: rho.clone(),
            rho_lo: low_parts::<V::Real>(n),
            rho_saved_lo: low_parts::<V::Real>(n),
            id: (first_id..first_id + n as u32).collect(),
            pos0: Vec::new(),
            normal0: Vec::new(),
            group: vec![0; n],
            wall_acc: Vec::new(),
            weight: vec![V::Real::ONE; n],
            pos,
            rho,
        }
    }

    /// Sets the mDBC ghost vectors, with the walls' own velocity and acceleration that mDBC reads
    /// (zero until the walls move).
    pub fn set_normals(&mut self, normal: Vec<V>) {
        self.normal = normal;
        self.give_own_motion();
        if !self.pos0.is_empty() {
            self.normal0.clone_from(&self.normal);
        }
    }

    /// Keeps the positions (and ghost vectors) as they are now as the built ones the motion laws
    /// start from, and gives the walls their own velocity and acceleration (zero until placed).
    /// Does nothing when they are set already.
    pub fn enable_motion(&mut self) {
        if !self.pos0.is_empty() || self.is_empty() {
            return;
        }
        self.pos0.clone_from(&self.pos);
        self.normal0.clone_from(&self.normal);
        self.give_own_motion();
    }

    /// The walls' own velocity and acceleration, zero, where they have none yet.
    fn give_own_motion(&mut self) {
        if self.wall_vel.is_empty() {
            self.wall_vel = vec![V::ZERO; self.len()];
            self.wall_acc = vec![V::ZERO; self.len()];
        }
    }

    /// Number of wall particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
}
