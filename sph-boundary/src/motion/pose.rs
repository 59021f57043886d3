//! A rigid pose: rotation about a pivot, displacement, and their rates.

/// The placement of a rigid wall group at one instant: `x = p + R (x0 - p) + d`,
/// `v = d' + omega x (x - p - d)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidPose {
    /// Rotation matrix `R` (rows).
    pub rotation: [[f64; 3]; 3],
    /// Pivot `p`.
    pub pivot: [f64; 3],
    /// Displacement `d`.
    pub displacement: [f64; 3],
    /// Velocity `d'`.
    pub velocity: [f64; 3],
    /// Angular velocity `omega`.
    pub angular_velocity: [f64; 3],
}

const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl RigidPose {
    /// No motion.
    pub const REST: RigidPose = RigidPose {
        rotation: IDENTITY,
        pivot: [0.0; 3],
        displacement: [0.0; 3],
        velocity: [0.0; 3],
        angular_velocity: [0.0; 3],
    };

    /// A pure translation by `d` with velocity `v`.
    pub fn translation(d: [f64; 3], v: [f64; 3]) -> Self {
        RigidPose {
            displacement: d,
            velocity: v,
            ..Self::REST
        }
    }

    /// A rotation by `theta` about the unit `axis` through `pivot`, turning at `rate` (rad/s):
    /// Rodrigues' formula `R = I + sin(theta) K + (1 - cos(theta)) K^2`, `K` the cross-product
    /// matrix of the axis.
    pub fn rotation(pivot: [f64; 3], axis: [f64; 3], theta: f64, rate: f64) -> Self {
        let [x, y, z] = axis;
        let k = [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]];
        let (s, c) = theta.sin_cos();
        let mut r = IDENTITY;
        for (i, row) in r.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                let k2 = (0..3).map(|m| k[i][m] * k[m][j]).sum::<f64>();
                *e += s * k[i][j] + (1.0 - c) * k2;
            }
        }
        RigidPose {
            rotation: r,
            pivot,
            angular_velocity: axis.map(|a| a * rate),
            ..Self::REST
        }
    }

    /// `R v`.
    pub fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        let r = &self.rotation;
        [0, 1, 2].map(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
    }

    /// Where the point built at `x0` is: `p + R (x0 - p) + d`.
    pub fn apply(&self, x0: [f64; 3]) -> [f64; 3] {
        let rel = [0, 1, 2].map(|i| x0[i] - self.pivot[i]);
        let r = self.rotate(rel);
        [0, 1, 2].map(|i| self.pivot[i] + r[i] + self.displacement[i])
    }

    /// The velocity of the group's point now at `x`: `d' + omega x (x - p - d)`.
    pub fn velocity_at(&self, x: [f64; 3]) -> [f64; 3] {
        let rel = [0, 1, 2].map(|i| x[i] - self.pivot[i] - self.displacement[i]);
        let w = cross(self.angular_velocity, rel);
        [0, 1, 2].map(|i| self.velocity[i] + w[i])
    }
}
