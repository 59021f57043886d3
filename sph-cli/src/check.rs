//! `sph check`: what a case will run, before any work.

use crate::output::{write_normals_vtu, OutputError};
use sph_solver::case::BoundaryKind;
use sph_solver::{build_simulation, Setup, SolverError};
use std::fmt::Write;
use std::path::Path;

/// The figures `sph check` prints.
#[derive(Clone, Debug)]
pub struct CheckReport {
    /// Fluid particles.
    pub fluid: usize,
    /// Wall particles.
    pub walls: usize,
    /// Smoothing length (m).
    pub h: f64,
    /// Speed of sound (m/s).
    pub c0: f64,
    /// Particle mass.
    pub mass: f64,
    /// Estimated first step (s).
    pub dt_estimate: f64,
    /// End time divided by the first step.
    pub steps_estimate: f64,
    /// The compiled combination.
    pub combination: String,
}

/// Builds the simulation (which validates it fully) and estimates its first step.
pub fn check(setup: &Setup) -> Result<CheckReport, SolverError> {
    let mut sim = build_simulation(setup)?;
    let dt = sim.estimate_time_step();
    Ok(CheckReport {
        fluid: setup.particles.fluid_pos.len(),
        walls: setup.particles.wall_pos.len(),
        h: setup.h,
        c0: setup.c0,
        mass: setup.mass,
        dt_estimate: dt,
        steps_estimate: setup.case.time.end / dt,
        combination: sim.describe(),
    })
}

impl CheckReport {
    /// Human-readable lines.
    pub fn render(&self, setup: &Setup) -> String {
        let mut s = String::new();
        let c = &setup.case;
        let _ = writeln!(s, "case            {} ({}D)", c.name, setup.dim);
        let _ = writeln!(
            s,
            "particles       {} fluid, {} wall, {} total",
            self.fluid,
            self.walls,
            self.fluid + self.walls
        );
        if let BoundaryKind::Mdbc { .. } = c.boundary {
            let _ = writeln!(
                s,
                "mDBC normals    {} wall particles with a ghost node, {} buried (no fluid can reach them: rho0)",
                self.walls - setup.particles.buried_walls,
                setup.particles.buried_walls
            );
        }
        let _ = writeln!(s, "dp              {} m", c.dp);
        let _ = writeln!(s, "h               {:.6} m (h/dp = {:.4})", self.h, self.h / c.dp);
        let _ = writeln!(s, "c0              {:.4} m/s", self.c0);
        let _ = writeln!(
            s,
            "mass            {:.6e} kg{}",
            self.mass,
            if setup.dim == 2 { "/m" } else { "" }
        );
        let _ = writeln!(s, "solver          {}", self.combination);
        let _ = writeln!(s, "integrator      {:?}, CFL {}", c.integrator, c.time.cfl);
        let _ = writeln!(s, "first step      {:.4e} s (estimated)", self.dt_estimate);
        let _ = writeln!(
            s,
            "steps to end    about {:.0} (t_end = {} s, output every {} s: {} outputs)",
            self.steps_estimate,
            c.time.end,
            c.time.output_interval,
            (c.time.end / c.time.output_interval).round() as u64 + 1
        );
        s
    }
}

/// `sph check --normals PATH`: writes the wall particles' mDBC normals and ghost nodes to `PATH`
/// and the normals as segments beside it ([`write_normals_vtu`]), and returns the lines to print:
/// the paths written and, for a DBC case, that the normals (computed for every case) are used only
/// under mDBC.
pub fn export_normals(setup: &Setup, path: &Path) -> Result<String, OutputError> {
    let p = &setup.particles;
    let [normals, ghosts] = write_normals_vtu(path, p)?;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "normals written {} ({} wall particles, {} buried)",
        normals.display(),
        p.wall_pos.len(),
        p.buried_walls
    );
    let _ = writeln!(
        s,
        "ghost segments  {} ({} lines from a wall particle to its ghost node)",
        ghosts.display(),
        p.wall_pos.len() - p.buried_walls
    );
    if !matches!(setup.case.boundary, BoundaryKind::Mdbc { .. }) {
        let _ = writeln!(
            s,
            "note            this case uses DBC: the normals are computed for every case but used only under mDBC (boundary: Mdbc(...))"
        );
    }
    Ok(s)
}
