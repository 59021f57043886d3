//! Moving wall groups: positions, velocities and mDBC ghost vectors from the motion laws.

use crate::error::SolverError;
use crate::solver_core::Core;
use sph_boundary::motion::{RigidPose, WallMotion};
use sph_kernels::Vector;

/// The half-width of the central difference that gives a moving wall's acceleration (s).
const ACC_EPS: f64 = 1e-5;

impl<V: Vector> Core<V> {
    /// Gives each wall group its motion law (`motions[g]` for group `g`; `None`: fixed) and
    /// places the walls at the current time. Fails when a wall particle names a group without
    /// an entry.
    pub fn set_wall_motion(&mut self, motions: Vec<Option<WallMotion>>) -> Result<(), SolverError> {
        if let Some(k) = self.walls.group.iter().position(|&g| g as usize >= motions.len()) {
            if motions.iter().any(Option::is_some) {
                return Err(SolverError::Setup {
                    reason: format!(
                        "wall particle {} belongs to group {}, but only {} motion entries were given",
                        self.walls.id[k],
                        self.walls.group[k],
                        motions.len()
                    ),
                });
            }
        }
        self.walls_move =
            self.wall_traits.present && !self.walls.is_empty() && motions.iter().any(Option::is_some);
        self.motions = motions;
        self.poses = Vec::with_capacity(self.motions.len());
        self.poses_around = (
            Vec::with_capacity(self.motions.len()),
            Vec::with_capacity(self.motions.len()),
        );
        if self.walls_move {
            self.walls.enable_motion();
            let (lo, hi) = (self.params.domain_min, self.params.domain_max);
            self.wall_grid.reserve(lo, hi, self.walls.len());
            self.move_walls(self.time)?;
        } else {
            // fixed walls were sorted once: their sort's second buffers are not needed again
            self.scratch.vec = Vec::new();
            self.scratch.real = Vec::new();
            self.scratch.wall_pos = Vec::new();
        }
        Ok(())
    }

    /// True when some wall group moves.
    pub fn walls_move(&self) -> bool {
        self.walls_move
    }

    /// Places every moving wall particle at time `t`: `x = p + R (x0 - p) + d`, velocity
    /// `d' + omega x (x - p - d)` (both the wall velocity and, for DBC, the velocity the fluid
    /// sees; mDBC sets the latter from it), ghost vector `R n0`, acceleration by a central
    /// difference (`update::place_walls`); then re-sorts the walls. Fixed
    /// groups are left as they are. A no-op when nothing moves.
    pub(crate) fn move_walls(&mut self, t: f64) -> Result<(), SolverError> {
        if !self.walls_move {
            return Ok(());
        }
        self.poses.clear();
        self.poses.extend(
            self.motions
                .iter()
                .map(|m| m.as_ref().map_or(RigidPose::REST, |m| m.pose(t))),
        );
        let pose_at = |t: f64, m: &Option<WallMotion>| m.as_ref().map_or(RigidPose::REST, |m| m.pose(t));
        self.poses_around.0.clear();
        self.poses_around
            .0
            .extend(self.motions.iter().map(|m| pose_at(t - ACC_EPS, m)));
        self.poses_around.1.clear();
        self.poses_around
            .1
            .extend(self.motions.iter().map(|m| pose_at(t + ACC_EPS, m)));
        crate::update::place_walls(
            &mut self.walls,
            &self.poses,
            (&self.poses_around.0, &self.poses_around.1),
            ACC_EPS,
            &self.motions,
        );
        self.sort_walls()
    }
}
