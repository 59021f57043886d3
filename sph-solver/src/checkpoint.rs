//! The solver's complete state as bytes, so a run can stop and resume bitwise identically.
//!
//! What is saved is everything a step reads that is not rebuilt from the case: time, step count,
//! the symplectic step limit, the Verlet counter and its level `n-1`, every fluid array in its
//! current (sorted) order with the excluded particles, and the wall arrays in their current order
//! (DBC densities; positions, velocities and ghost vectors of moving walls). Pressures,
//! accelerations, density rates, the diffusion gradients and mDBC's wall state are recomputed at
//! the next force evaluation; the neighbour grids are rebuilt by sorting the restored positions,
//! which are already sorted, so the order does not change. A resumed run therefore makes exactly
//! the same floating-point operations in the same order as an uninterrupted one.
//!
//! Layout (little endian): the magic `SPHSTATE`, a format version, the combination's description
//! and the constants `dp, h, c0, mass` (a checkpoint is refused by a solver that differs), then
//! the state.

use crate::body_force::BodyForce;
use crate::solver::Solver;
use crate::viscosity::Viscosity;
use sph_boundary::WallModel;
use sph_ddt::DensityDiffusion;
use sph_kernels::{Kernel, Vector};

const MAGIC: &[u8; 8] = b"SPHSTATE";
const VERSION: u32 = 2;

/// Why a checkpoint cannot be restored.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CheckpointError {
    /// Not a checkpoint, or cut short.
    #[error("not a complete solver checkpoint ({0})")]
    Corrupt(&'static str),
    /// Written by another format version.
    #[error("checkpoint format version {found}, this build reads {VERSION}")]
    Version {
        /// The version in the file.
        found: u32,
    },
    /// Written by a different case or combination.
    #[error("the checkpoint is of another case: {what} is {found}, this case has {expected}")]
    Mismatch {
        /// The differing item.
        what: &'static str,
        /// In the checkpoint.
        found: String,
        /// In this solver.
        expected: String,
    },
}

struct Writer<'a>(&'a mut Vec<u8>);

impl Writer<'_> {
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.0.extend_from_slice(s.as_bytes());
    }
    fn reals(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        for &x in v {
            self.f64(x);
        }
    }
    fn vectors<V: Vector<Real = f64>>(&mut self, v: &[V]) {
        self.u64(v.len() as u64);
        for x in v {
            for d in 0..V::DIM {
                self.f64(x.get(d));
            }
        }
    }
    fn u32s(&mut self, v: &[u32]) {
        self.u64(v.len() as u64);
        for &x in v {
            self.u32(x);
        }
    }
    fn flags(&mut self, v: &[bool]) {
        self.u64(v.len() as u64);
        self.0.extend(v.iter().map(|&b| b as u8));
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

type Read<T> = Result<T, CheckpointError>;

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Read<&[u8]> {
        let end = self
            .at
            .checked_add(n)
            .ok_or(CheckpointError::Corrupt("length overflow"))?;
        let s = self
            .bytes
            .get(self.at..end)
            .ok_or(CheckpointError::Corrupt("cut short"))?;
        self.at = end;
        Ok(s)
    }
    fn u32(&mut self) -> Read<u32> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }
    fn u64(&mut self) -> Read<u64> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    fn f64(&mut self) -> Read<f64> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    fn len(&mut self, expected: usize, what: &'static str) -> Read<usize> {
        let n = self.u64()?;
        if n != expected as u64 {
            return Err(CheckpointError::Mismatch {
                what,
                found: n.to_string(),
                expected: expected.to_string(),
            });
        }
        Ok(expected)
    }
    fn str(&mut self) -> Read<String> {
        let n = self.u64()? as usize;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| CheckpointError::Corrupt("text"))
    }
    fn reals(&mut self, out: &mut [f64], what: &'static str) -> Read<()> {
        self.len(out.len(), what)?;
        for x in out {
            *x = self.f64()?;
        }
        Ok(())
    }
    fn vectors<V: Vector<Real = f64>>(&mut self, out: &mut [V], what: &'static str) -> Read<()> {
        self.len(out.len(), what)?;
        for x in out {
            let mut c = [0.0; 3];
            for item in c.iter_mut().take(V::DIM) {
                *item = self.f64()?;
            }
            *x = V::from_f64_slice(&c);
        }
        Ok(())
    }
    fn u32s(&mut self, out: &mut [u32], what: &'static str) -> Read<()> {
        self.len(out.len(), what)?;
        for x in out {
            *x = self.u32()?;
        }
        Ok(())
    }
    fn flags(&mut self, out: &mut [bool], what: &'static str) -> Read<()> {
        self.len(out.len(), what)?;
        for x in out {
            *x = match self.take(1)?[0] {
                0 => false,
                1 => true,
                _ => return Err(CheckpointError::Corrupt("flag")),
            };
        }
        Ok(())
    }
}

impl<V, K, D, B, Vi, G> Solver<V, K, D, B, Vi, G>
where
    V: Vector<Real = f64>,
    K: Kernel,
    D: DensityDiffusion<V>,
    B: WallModel<V>,
    Vi: Viscosity<V>,
    G: BodyForce<V>,
{
    fn fingerprint(&self) -> (String, [f64; 4]) {
        let p = &self.params;
        (
            format!(
                "{}D {} {} {} {} {}",
                V::DIM,
                K::NAME,
                D::NAME,
                self.wall_model.name(),
                Vi::NAME,
                G::ACTIVE
            ),
            [p.dp, p.h, p.c0, p.mass],
        )
    }

    /// Appends the state to `out` (see the module documentation for what it holds).
    pub fn save_state(&self, out: &mut Vec<u8>) {
        let mut w = Writer(out);
        w.0.extend_from_slice(MAGIC);
        w.u32(VERSION);
        let (combo, constants) = self.fingerprint();
        w.str(&combo);
        w.reals(&constants);
        w.f64(self.time);
        w.u64(self.step);
        match self.dt_limit {
            Some(dt) => {
                w.u32(1);
                w.f64(dt);
            }
            None => {
                w.u32(0);
                w.f64(0.0);
            }
        }
        w.u32(self.verlet_count);
        w.f64(self.last_dt);
        w.u64(self.n_excluded_density as u64);
        w.u64(self.n_excluded_domain as u64);
        let f = &self.fluid;
        w.u64(f.n_active as u64);
        w.vectors(&f.pos);
        w.vectors(&f.vel);
        w.reals(&f.rho);
        w.u32s(&f.id);
        w.flags(&f.excluded);
        w.vectors(&f.pos_saved);
        w.vectors(&f.vel_saved);
        w.reals(&f.rho_saved);
        let k = &self.walls;
        w.vectors(&k.pos);
        w.vectors(&k.vel);
        w.reals(&k.rho);
        w.reals(&k.rho_saved);
        w.u32s(&k.id);
        w.vectors(&k.normal);
        w.vectors(&k.wall_vel);
        w.vectors(&k.pos0);
        w.vectors(&k.normal0);
        w.u32s(&k.group);
        w.vectors(&k.wall_acc);
    }

    /// Restores a state written by [`Solver::save_state`] of the same case. On an error the
    /// solver may hold a partly restored state and must not be stepped.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), CheckpointError> {
        let mut r = Reader { bytes, at: 0 };
        if r.take(8)? != MAGIC {
            return Err(CheckpointError::Corrupt("no SPHSTATE header"));
        }
        let version = r.u32()?;
        if version != VERSION {
            return Err(CheckpointError::Version { found: version });
        }
        let (combo, constants) = self.fingerprint();
        let found = r.str()?;
        if found != combo {
            return Err(CheckpointError::Mismatch {
                what: "the solver combination",
                found,
                expected: combo,
            });
        }
        let mut c = [0.0; 4];
        r.reals(&mut c, "the number of constants")?;
        if c != constants {
            return Err(CheckpointError::Mismatch {
                what: "(dp, h, c0, mass)",
                found: format!("{c:?}"),
                expected: format!("{constants:?}"),
            });
        }
        self.time = r.f64()?;
        self.step = r.u64()?;
        let has_limit = r.u32()?;
        let limit = r.f64()?;
        self.dt_limit = (has_limit == 1).then_some(limit);
        self.verlet_count = r.u32()?;
        self.last_dt = r.f64()?;
        self.n_excluded_density = r.u64()? as usize;
        self.n_excluded_domain = r.u64()? as usize;
        let f = &mut self.fluid;
        let n_active = r.u64()? as usize;
        if n_active > f.len() {
            return Err(CheckpointError::Corrupt("more active particles than particles"));
        }
        f.n_active = n_active;
        r.vectors(&mut f.pos, "the number of fluid particles")?;
        r.vectors(&mut f.vel, "the number of fluid particles")?;
        r.reals(&mut f.rho, "the number of fluid particles")?;
        r.u32s(&mut f.id, "the number of fluid particles")?;
        r.flags(&mut f.excluded, "the number of fluid particles")?;
        r.vectors(&mut f.pos_saved, "the number of fluid particles")?;
        r.vectors(&mut f.vel_saved, "the number of fluid particles")?;
        r.reals(&mut f.rho_saved, "the number of fluid particles")?;
        let k = &mut self.walls;
        r.vectors(&mut k.pos, "the number of wall particles")?;
        r.vectors(&mut k.vel, "the number of wall particles")?;
        r.reals(&mut k.rho, "the number of wall particles")?;
        r.reals(&mut k.rho_saved, "the number of wall particles")?;
        r.u32s(&mut k.id, "the number of wall particles")?;
        r.vectors(&mut k.normal, "the number of wall particles")?;
        r.vectors(&mut k.wall_vel, "the number of wall particles")?;
        r.vectors(&mut k.pos0, "the number of wall particles")?;
        r.vectors(&mut k.normal0, "the number of wall particles")?;
        r.u32s(&mut k.group, "the number of wall particles")?;
        r.vectors(&mut k.wall_acc, "the number of wall particles")?;
        if r.at != bytes.len() {
            return Err(CheckpointError::Corrupt("trailing bytes"));
        }
        // rebuild the grids from the restored (already sorted) order
        self.sort_walls()
            .map_err(|_| CheckpointError::Corrupt("wall positions"))?;
        self.sort_fluid()
            .map_err(|_| CheckpointError::Corrupt("fluid positions"))?;
        Ok(())
    }
}
