//! Case files: parsing (RON), validation with the field and its line, derived constants and the
//! particle geometry.

mod count;
mod cylinder;
mod flow_speed;
mod geometry;
mod locate;
pub mod memory;
mod motion;
pub mod normals;
mod overlaps;
mod probes;
mod run_name;
mod schema;
pub mod taylor_green;

#[cfg(test)]
mod periodic_tests;

pub use count::{count_items, cylinder_count, ItemCount};
pub use cylinder::{ring, CylinderShape};
pub use geometry::{fill_box, hydrostatic_density, lattice_count, tank_walls, BuiltParticles, TankLattice};
pub use locate::locate;
pub use run_name::{check_run_name, MAX_RUN_NAME_BYTES};
pub use schema::*;

use crate::params::Integrator;
use std::path::Path;

/// Why mDBC refuses a wall of one layer: fluid near it sees too little wall to be held off.
const MDBC_ONE_LAYER: &str = "mDBC needs at least 2 wall layers: with one, fluid goes through the wall (measured in tests/tests/extremes.rs: 90 of 800 particles through in a small dam break; 2 layers hold it); 3 fill the kernel support at h = 1.41 dp";

/// A case file that cannot be run, with where and why.
#[derive(Debug, thiserror::Error)]
pub enum CaseError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// The text is not a valid case (syntax, an unknown field or variant, a wrong type).
    #[error("{file}:{line}:{column}: {message}")]
    Parse {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What RON/serde said, naming the field or variant.
        message: String,
    },
    /// A value that is impossible, physically or geometrically.
    #[error("{file}:{}field `{field}`: {reason}", match .location { Some((l, c)) => format!("{l}:{c}: "), None => String::new() })]
    Invalid {
        /// File name.
        file: String,
        /// The field's path, e.g. `geometry.fluid[0].max`.
        field: String,
        /// Its line and column, when the file gives it explicitly.
        location: Option<(usize, usize)>,
        /// Why it cannot be run.
        reason: String,
    },
}

/// A validated case with its derived constants and its particles.
#[derive(Clone, Debug)]
pub struct Setup {
    /// The case as read.
    pub case: Case,
    /// 2 or 3.
    pub dim: usize,
    /// Smoothing length `h` (m).
    pub h: f64,
    /// Speed of sound `c0` (m/s).
    pub c0: f64,
    /// Particle mass `rho0 dp^d`.
    pub mass: f64,
    /// Tait constant `B = rho0 c0^2 / 7`.
    pub b: f64,
    /// Gravity, padded to three components.
    pub gravity: [f64; 3],
    /// Lower corner of the domain.
    pub domain_min: [f64; 3],
    /// Upper corner of the domain.
    pub domain_max: [f64; 3],
    /// The particles.
    pub particles: BuiltParticles,
    /// The wall groups (tanks, wall boxes, then cylinders, in case-file order); `particles.wall_group`
    /// indexes them.
    pub wall_groups: Vec<WallGroup>,
}

/// One wall item of the case: its name and its prescribed motion.
#[derive(Clone, Debug, PartialEq)]
pub struct WallGroup {
    /// The name given in the case, or `tanks[i]` / `walls[i]`.
    pub name: String,
    /// The motion law; `None` for a fixed wall.
    pub motion: Option<sph_boundary::motion::WallMotion>,
}

impl Setup {
    /// Magnitude of the vertical gravity, positive when it points down.
    pub fn g_down(&self) -> f64 {
        -self.gravity[self.dim - 1]
    }
}

/// Reads, parses and validates a case file.
pub fn load_case(path: &Path) -> Result<Setup, CaseError> {
    let src = std::fs::read_to_string(path).map_err(|source| CaseError::Io {
        path: path.display().to_string(),
        source,
    })?;
    let file = path.display().to_string();
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    parse_case(&src, &file, &stem)
}

/// Parses and validates case text; `file` names it in errors, `default_name` is used when the
/// case has no `name`.
pub fn parse_case(src: &str, file: &str, default_name: &str) -> Result<Setup, CaseError> {
    prepare(read_case(src, file, default_name)?, src, file)
}

/// Parses a case file's text into a [`Case`] without validating it (for callers that change
/// fields before [`prepare`]); an empty name becomes `default_name`, which must then pass
/// [`check_run_name`]. A UTF-8 byte-order mark (U+FEFF) at the start of the text is skipped;
/// it takes no column, so positions in errors stay those an editor shows.
pub fn read_case(src: &str, file: &str, default_name: &str) -> Result<Case, CaseError> {
    let src = src.strip_prefix('\u{feff}').unwrap_or(src);
    let mut case: Case = ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
        .from_str(src)
        .map_err(|e| CaseError::Parse {
            file: file.to_string(),
            line: e.position.line,
            column: e.position.col,
            message: e.code.to_string(),
        })?;
    if case.name.is_empty() {
        if let Err(why) = check_run_name(default_name) {
            return Err(CaseError::Invalid {
                file: file.to_string(),
                field: "name".into(),
                location: None,
                reason: format!(
                    "the case gives no `name`, so the run is named after the file's stem, which {why}: give the case a `name:`"
                ),
            });
        }
        case.name = default_name.to_string();
    }
    Ok(case)
}

struct Checker<'a> {
    src: &'a str,
    file: &'a str,
}

impl Checker<'_> {
    fn fail(&self, field: &str, reason: String) -> CaseError {
        CaseError::Invalid {
            file: self.file.to_string(),
            field: field.to_string(),
            location: locate(self.src, field),
            reason,
        }
    }

    fn positive(&self, field: &str, v: f64) -> Result<(), CaseError> {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(self.fail(field, format!("must be a finite number > 0 (got {v})")))
        }
    }

    fn vector(&self, field: &str, v: &[f64], dim: usize) -> Result<(), CaseError> {
        if v.len() != dim {
            return Err(self.fail(
                field,
                format!("needs {dim} components for a {dim}D case (got {})", v.len()),
            ));
        }
        if let Some(x) = v.iter().find(|x| !x.is_finite()) {
            return Err(self.fail(field, format!("has a non-finite component ({x})")));
        }
        Ok(())
    }

    fn boxed(&self, field: &str, lo: &[f64], hi: &[f64], dim: usize) -> Result<(), CaseError> {
        self.vector(&format!("{field}.min"), lo, dim)?;
        self.vector(&format!("{field}.max"), hi, dim)?;
        for d in 0..dim {
            if hi[d] <= lo[d] {
                return Err(self.fail(
                    &format!("{field}.max"),
                    format!("component {d} ({}) must exceed min ({})", hi[d], lo[d]),
                ));
            }
        }
        Ok(())
    }
}

fn pad(v: &[f64]) -> [f64; 3] {
    let mut o = [0.0; 3];
    o[..v.len().min(3)].copy_from_slice(&v[..v.len().min(3)]);
    o
}

/// Validates a parsed case and builds its particles.
pub fn prepare(mut case: Case, src: &str, file: &str) -> Result<Setup, CaseError> {
    let src = src.strip_prefix('\u{feff}').unwrap_or(src);
    let ck = Checker { src, file };
    if let Err(why) = check_run_name(&case.name) {
        return Err(ck.fail("name", format!("the case's name {why}")));
    }
    let dim = case.dimension as usize;
    if dim != 2 && dim != 3 {
        return Err(ck.fail("dimension", format!("must be 2 or 3 (got {})", case.dimension)));
    }
    ck.positive("dp", case.dp)?;
    let dp = case.dp;
    let h = match case.smoothing {
        Smoothing::CoefH(c) => {
            ck.positive("smoothing", c)?;
            c * (dim as f64).sqrt() * dp
        }
        Smoothing::HOverDp(r) => {
            ck.positive("smoothing", r)?;
            r * dp
        }
    };
    if h < 0.5 * dp || h > 4.0 * dp {
        return Err(ck.fail(
            "smoothing",
            format!(
                "h/dp = {:.3} is outside the usable range [0.5, 4] (too few or too many neighbours)",
                h / dp
            ),
        ));
    }
    ck.positive("rho0", case.rho0)?;
    let gravity = match &case.gravity {
        Some(g) => {
            ck.vector("gravity", g, dim)?;
            pad(g)
        }
        None => {
            let mut g = [0.0; 3];
            g[dim - 1] = -9.81;
            g
        }
    };
    let t = &case.time;
    ck.positive("time.end", t.end)?;
    ck.positive("time.output_interval", t.output_interval)?;
    if !(t.cfl > 0.0 && t.cfl <= 1.0) {
        return Err(ck.fail("time.cfl", format!("must lie in (0, 1] (got {})", t.cfl)));
    }
    if !(0.0..=1.0).contains(&case.ddt.delta()) {
        return Err(ck.fail(
            "ddt.delta",
            format!("must lie in [0, 1] (got {})", case.ddt.delta()),
        ));
    }
    match case.viscosity {
        ViscosityKind::Artificial { alpha } if !(alpha.is_finite() && alpha >= 0.0) => {
            return Err(ck.fail("viscosity", format!("alpha must be >= 0 (got {alpha})")));
        }
        ViscosityKind::Laminar { nu } if !(nu.is_finite() && nu >= 0.0) => {
            return Err(ck.fail("viscosity", format!("nu must be >= 0 (got {nu})")));
        }
        _ => {}
    }
    if let BoundaryKind::Mdbc {
        det_min,
        submerged_min,
        ..
    } = case.boundary
    {
        if let Some(d) = det_min {
            if !(d.is_finite() && d > 0.0 && d < 1.0) {
                return Err(ck.fail(
                    "boundary",
                    format!("det_min must lie in (0, 1): it is the smallest dimensionless |det A| (got {d})"),
                ));
            }
        }
        if let Some(v) = submerged_min {
            if !(v.is_finite() && (0.0..1.0).contains(&v)) {
                return Err(ck.fail(
                    "boundary",
                    format!("submerged_min must lie in [0, 1): a kernel sum is at most 1 (got {v})"),
                ));
            }
        }
        if let Some((_, true)) = case.boundary.mdbc_variant() {
            if case.integrator != Integrator::Symplectic {
                return Err(ck.fail(
                    "boundary",
                    "no_penetration corrects the symplectic corrector's update: it needs `integrator: Symplectic` (set `no_penetration: false` for Verlet)".to_string(),
                ));
            }
        }
    }
    if let Some(sh) = &case.shifting {
        if let (crate::shifting::ShiftingForm::DeltaPlus, Some(a)) = (sh.form, sh.coefficient) {
            return Err(ck.fail(
                "shifting",
                format!(
                    "coefficient {a} is the Fickian form's A; the DeltaPlus form has none (its size is CFL Ma (2h)^2): remove it"
                ),
            ));
        }
        if let Some(a) = sh.coefficient.filter(|a| !(a.is_finite() && *a >= 0.0)) {
            return Err(ck.fail(
                "shifting",
                format!("coefficient must be a finite number >= 0 (got {a})"),
            ));
        }
        if let Some(t) = sh.free_surface.filter(|t| !(t.is_finite() && *t >= 0.0)) {
            return Err(ck.fail(
                "shifting",
                format!("free_surface must be a finite number >= 0 (got {t})"),
            ));
        }
    }
    if !(case.background_pressure.is_finite() && case.background_pressure >= 0.0) {
        return Err(ck.fail(
            "background_pressure",
            format!("must be a finite number >= 0 (got {})", case.background_pressure),
        ));
    }
    let lim = case.limits;
    if !(lim.rho_min >= 0.5 * case.rho0
        && lim.rho_min < case.rho0
        && lim.rho_max > case.rho0
        && lim.rho_max <= 2.0 * case.rho0)
    {
        return Err(ck.fail(
            "limits",
            format!(
                "need 0.5 rho0 <= rho_min < rho0 < rho_max <= 2 rho0 (got {}, {}, {}); beyond [0.5, 2] rho0 a run stops as blown up",
                lim.rho_min, case.rho0, lim.rho_max
            ),
        ));
    }
    check_run_limits(&ck, &case.run_limits)?;

    for (i, z) in case.damping.iter().enumerate() {
        let f = format!("damping[{i}]");
        if z.axis >= dim {
            return Err(ck.fail(
                &format!("{f}.axis"),
                format!("must be below the dimension {dim} (got {})", z.axis),
            ));
        }
        if !(z.from.is_finite() && z.to.is_finite()) || z.from == z.to {
            return Err(ck.fail(
                &format!("{f}.to"),
                format!("from ({}) and to ({}) must be finite and differ", z.from, z.to),
            ));
        }
        if !(z.rate.is_finite() && z.rate >= 0.0) {
            return Err(ck.fail(
                &format!("{f}.rate"),
                format!("must be a finite number >= 0 (got {})", z.rate),
            ));
        }
    }

    // geometry
    let geo = &case.geometry;
    if geo.fluid.is_empty() {
        return Err(ck.fail("geometry.fluid", "no fluid box: a case needs fluid".into()));
    }
    for (i, fb) in geo.fluid.iter().enumerate() {
        let f = format!("geometry.fluid[{i}]");
        ck.boxed(&f, &fb.min, &fb.max, dim)?;
        if let Some(v) = &fb.velocity {
            ck.vector(&format!("{f}.velocity"), v, dim)?;
        }
        if let Some(u0) = fb.taylor_green {
            let field = format!("{f}.taylor_green");
            ck.positive(&field, u0)?;
            if fb.velocity.is_some() || fb.hydrostatic {
                return Err(ck.fail(
                    &field,
                    "a Taylor-Green vortex sets the velocity and the density: remove `velocity` and `hydrostatic`".into(),
                ));
            }
            let (lx, ly) = (fb.max[0] - fb.min[0], fb.max[1] - fb.min[1]);
            if (lx - ly).abs() > 1e-9 * lx {
                return Err(ck.fail(
                    &field,
                    format!("the vortex needs a box square in x-y (got {lx} x {ly} m)"),
                ));
            }
        }
    }
    for (i, tk) in geo.tanks.iter().enumerate() {
        let f = format!("geometry.tanks[{i}]");
        ck.boxed(&f, &tk.min, &tk.max, dim)?;
        for d in 0..dim {
            let cells = (tk.max[d] - tk.min[d]) / dp;
            if (cells - cells.round()).abs() > 1e-6 * cells.max(1.0) {
                return Err(ck.fail(
                    &format!("{f}.max"),
                    format!(
                        "the tank's extent along axis {d} ({} m) is not a whole number of dp = {dp} m ({cells:.4} dp); the wall lattice would not close",
                        tk.max[d] - tk.min[d]
                    ),
                ));
            }
        }
        if tk.layers == 0 {
            return Err(ck.fail(
                &format!("{f}.layers"),
                "a tank needs at least one wall layer".into(),
            ));
        }
        if tk.layers == 1 && matches!(case.boundary, BoundaryKind::Mdbc { .. }) {
            return Err(ck.fail(&format!("{f}.layers"), MDBC_ONE_LAYER.into()));
        }
    }
    for (i, wb) in geo.walls.iter().enumerate() {
        ck.boxed(&format!("geometry.walls[{i}]"), &wb.min, &wb.max, dim)?;
    }
    let cylinders = geo
        .cylinders
        .iter()
        .enumerate()
        .map(|(i, c)| CylinderShape::from_case(&ck, i, c, dim, dp))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(i) = geo.cylinders.iter().position(|c| c.layers == 1) {
        if matches!(case.boundary, BoundaryKind::Mdbc { .. }) {
            let f = format!("geometry.cylinders[{i}].layers");
            return Err(ck.fail(&f, MDBC_ONE_LAYER.into()));
        }
    }
    overlaps::check_fluid_boxes(&ck, &geo.fluid, dp, dim)?;
    check_size(&ck, &case, &cylinders, dim, h)?;
    let circular_tanks: Vec<&CylinderShape> = cylinders.iter().filter(|c| c.inside).collect();
    let solids: Vec<&CylinderShape> = cylinders.iter().filter(|c| !c.inside).collect();
    // fluid inside a tank: a box tank's inner box or a circular tank's bounding box
    let tol = 1e-9 * dp;
    let in_circular_tank = |fb: &FluidBox| -> Vec<&CylinderShape> {
        circular_tanks
            .iter()
            .copied()
            .filter(|c| c.bounds_box(&fb.min, &fb.max, tol))
            .collect()
    };
    if !geo.tanks.is_empty() || !circular_tanks.is_empty() {
        for (i, fb) in geo.fluid.iter().enumerate() {
            let inside = geo
                .tanks
                .iter()
                .any(|tk| (0..dim).all(|d| fb.min[d] >= tk.min[d] - tol && fb.max[d] <= tk.max[d] + tol));
            if !inside && in_circular_tank(fb).is_empty() {
                return Err(ck.fail(
                    &format!("geometry.fluid[{i}]"),
                    format!("the fluid box {:?}..{:?} is not inside any tank", fb.min, fb.max),
                ));
            }
        }
    }

    // speed of sound
    let fluid_lo = (0..dim)
        .map(|d| geo.fluid.iter().map(|b| b.min[d]).fold(f64::MAX, f64::min))
        .collect::<Vec<_>>();
    let fluid_hi = (0..dim)
        .map(|d| geo.fluid.iter().map(|b| b.max[d]).fold(f64::MIN, f64::max))
        .collect::<Vec<_>>();
    let g_down = -gravity[dim - 1];
    let g_mag = gravity.iter().map(|x| x * x).sum::<f64>().sqrt();
    let c0 = match case.sound_speed {
        SoundSpeed::C0(c) => {
            ck.positive("sound_speed", c)?;
            c
        }
        SoundSpeed::CoefSound { coef, depth } => {
            ck.positive("sound_speed", coef)?;
            let depth = depth.unwrap_or(fluid_hi[dim - 1] - fluid_lo[dim - 1]);
            ck.positive("sound_speed", depth)?;
            if g_mag == 0.0 {
                return Err(ck.fail(
                    "sound_speed",
                    "CoefSound needs gravity; give C0 for a case without".into(),
                ));
            }
            coef * (g_mag * depth).sqrt()
        }
    };
    flow_speed::check_sound_speed(&ck, geo, c0, g_mag, fluid_hi[dim - 1] - fluid_lo[dim - 1])?;
    let b = case.rho0 * c0 * c0 / crate::eos::GAMMA;
    let mass = case.rho0 * dp.powi(dim as i32);

    // particles
    let mut parts = BuiltParticles::default();
    for (i, fb) in geo.fluid.iter().enumerate() {
        let start = parts.fluid_pos.len();
        fill_box(&fb.min, &fb.max, dp, dim, &mut parts.fluid_pos);
        if parts.fluid_pos.len() == start {
            return Err(ck.fail(
                &format!("geometry.fluid[{i}]"),
                format!("the box is thinner than dp = {dp} along some axis and holds no particle"),
            ));
        }
        // solid cylinders displace the fluid; a circular tank clips the boxes inside it
        let clip: Vec<&CylinderShape> = solids.iter().copied().chain(in_circular_tank(fb)).collect();
        if !clip.is_empty() {
            let kept: Vec<[f64; 3]> = parts
                .fluid_pos
                .drain(start..)
                .filter(|p| !clip.iter().any(|c| c.drops(p, dp)))
                .collect();
            if kept.is_empty() {
                return Err(ck.fail(
                    &format!("geometry.fluid[{i}]"),
                    "every particle of the box lies inside a solid cylinder (within dp/2 of it) or outside the circular tank that bounds it".into(),
                ));
            }
            parts.fluid_pos.extend(kept);
        }
        let vel = fb.velocity.as_deref().map(pad).unwrap_or([0.0; 3]);
        let top = fb.max[dim - 1];
        for p in &parts.fluid_pos[start..] {
            let (rho, vel) = if let Some(u0) = fb.taylor_green {
                let side = fb.max[0] - fb.min[0];
                let (x, y) = (p[0] - fb.min[0], p[1] - fb.min[1]);
                let [u, v] = taylor_green::velocity(u0, side, x, y);
                let press = taylor_green::pressure(case.rho0, u0, side, x, y);
                if press <= -b {
                    return Err(ck.fail(
                        &format!("geometry.fluid[{i}].taylor_green"),
                        format!(
                            "U = {u0} m/s is too fast for c0 = {c0} m/s: the vortex's pressure {press:.1} Pa is below -B = {:.1} Pa, no density gives it",
                            -b
                        ),
                    ));
                }
                let rho = case.rho0 * (1.0 + press / b).powf(1.0 / crate::eos::GAMMA);
                (rho, [u, v, 0.0])
            } else if fb.hydrostatic && g_down > 0.0 {
                (hydrostatic_density(case.rho0, c0, g_down, top - p[dim - 1]), vel)
            } else {
                (case.rho0, vel)
            };
            parts.fluid_rho.push(rho);
            parts.fluid_vel.push(vel);
            parts.fluid_box.push(i);
        }
    }
    let mut candidates = Vec::new();
    let mut wall_groups = Vec::new();
    let motion_cx = motion::MotionContext {
        dim,
        gravity,
        fluid_depth: fluid_hi[dim - 1] - fluid_lo[dim - 1],
        base_dir: Path::new(file).parent().unwrap_or(Path::new("")),
    };
    let mut add_group = |field: String, name: &Option<String>, spec: &Option<MotionSpec>| {
        let motion = match spec {
            Some(m) => Some(motion::build_motion(
                &ck,
                &format!("{field}.motion"),
                m,
                &motion_cx,
            )?),
            None => None,
        };
        let name = match name {
            Some(n) if n.trim().is_empty() => {
                return Err(ck.fail(&format!("{field}.name"), "a name must not be empty".into()))
            }
            Some(n) => n.clone(),
            None => field.trim_start_matches("geometry.").to_string(),
        };
        wall_groups.push(WallGroup { name, motion });
        Ok(())
    };
    for (i, tk) in geo.tanks.iter().enumerate() {
        add_group(format!("geometry.tanks[{i}]"), &tk.name, &tk.motion)?;
    }
    for (i, wb) in geo.walls.iter().enumerate() {
        add_group(format!("geometry.walls[{i}]"), &wb.name, &wb.motion)?;
    }
    for (i, cy) in geo.cylinders.iter().enumerate() {
        add_group(format!("geometry.cylinders[{i}]"), &cy.name, &cy.motion)?;
    }
    for (i, g) in wall_groups.iter().enumerate() {
        if let Some(j) = wall_groups[..i].iter().position(|o| o.name == g.name) {
            return Err(ck.fail(
                "geometry",
                format!(
                    "wall groups {j} and {i} are both named `{}`: names must be unique",
                    g.name
                ),
            ));
        }
    }
    if wall_groups.len() > u16::MAX as usize {
        return Err(ck.fail(
            "geometry",
            format!(
                "{} wall items is more than this build supports",
                wall_groups.len()
            ),
        ));
    }
    let mut group = 0u16;
    for tk in &geo.tanks {
        let start = parts.wall_pos.len();
        tank_walls(
            &tk.min,
            &tk.max,
            dp,
            dim,
            tk.layers,
            tk.open_top,
            &mut parts.wall_pos,
        );
        for x in &parts.wall_pos[start..] {
            candidates.push(normals::tank_candidates(x, &tk.min, &tk.max, dim));
        }
        parts.wall_group.resize(parts.wall_pos.len(), group);
        group += 1;
    }
    for wb in &geo.walls {
        let start = parts.wall_pos.len();
        fill_box(&wb.min, &wb.max, dp, dim, &mut parts.wall_pos);
        // a box spanning a whole period continues across its ends: no faces there
        let (mut lo, mut hi) = (wb.min.clone(), wb.max.clone());
        for p in &case.periodic {
            if p.axis < dim && wb.min[p.axis] <= p.min + tol && wb.max[p.axis] >= p.max - tol {
                lo[p.axis] = f64::NEG_INFINITY;
                hi[p.axis] = f64::INFINITY;
            }
        }
        for x in &parts.wall_pos[start..] {
            candidates.push(normals::box_candidates(x, &lo, &hi, dim, dp));
        }
        parts.wall_group.resize(parts.wall_pos.len(), group);
        group += 1;
    }
    for c in &cylinders {
        let start = parts.wall_pos.len();
        c.walls(dp, &mut parts.wall_pos);
        for x in &parts.wall_pos[start..] {
            candidates.push(c.candidates(x, dp));
        }
        parts.wall_group.resize(parts.wall_pos.len(), group);
        group += 1;
    }
    let group_fields: Vec<String> = (0..geo.tanks.len())
        .map(|i| format!("geometry.tanks[{i}]"))
        .chain((0..geo.walls.len()).map(|i| format!("geometry.walls[{i}]")))
        .chain((0..geo.cylinders.len()).map(|i| format!("geometry.cylinders[{i}]")))
        .collect();
    overlaps::check_walls(&ck, &parts, &group_fields, dp, dim)?;
    overlaps::check_fluid_walls(&ck, &parts, dp, dim)?;
    // where fluid can ever be: inside a tank (open tops reach up) or a circular tank, or anywhere
    // without tanks; never inside a solid cylinder
    let reachable = |x: &[f64; 3]| {
        (geo.tanks.is_empty() && circular_tanks.is_empty()
            || geo.tanks.iter().any(|t| {
                (0..dim).all(|d| x[d] > t.min[d] && (x[d] < t.max[d] || (d == dim - 1 && t.open_top)))
            })
            || circular_tanks.iter().any(|c| c.within(x)))
            && !solids.iter().any(|c| c.within(x))
    };
    let report = normals::resolve_normals(&parts.wall_pos, &candidates, dp, h, dim, &reachable);
    parts.wall_normal = report.normal;
    parts.buried_walls = report.buried;
    if let (BoundaryKind::Mdbc { .. }, Some(&first)) = (case.boundary, report.exposed.first()) {
        let x = parts.wall_pos[first];
        return Err(ck.fail(
            "boundary",
            format!(
                "mDBC needs a ghost node in the fluid for every wall particle the fluid can reach, \
                 but {} wall particles have none (the first at {:?}): walls that touch other walls \
                 at an angle the builder cannot mirror through; separate them, or use Dbc",
                report.exposed.len(),
                &x[..dim],
            ),
        ));
    }

    // domain
    let (domain_min, domain_max) = match &case.domain {
        Some(dbox) => {
            ck.boxed("domain", &dbox.min, &dbox.max, dim)?;
            for p in &parts.fluid_pos {
                if (0..dim).any(|d| p[d] < dbox.min[d] || p[d] > dbox.max[d]) {
                    return Err(ck.fail(
                        "domain",
                        format!("fluid particle at {:?} lies outside the domain", &p[..dim]),
                    ));
                }
            }
            (pad(&dbox.min), pad(&dbox.max))
        }
        None => default_domain(&parts, dim, h),
    };
    let (mut domain_min, mut domain_max) = (domain_min, domain_max);
    check_periodic(&ck, &case.periodic, &parts, dim, dp, h)?;
    // Fourtakas's hydrostatic correction shifts each density by its height
    // (`sph_ddt::DensityDiffusion::diffused_density`), which a column wrapping on itself has no
    // single value of
    if matches!(case.ddt.scheme, DdtScheme::Fourtakas | DdtScheme::FourtakasFull)
        && case.ddt.delta() != 0.0
        && gravity[dim - 1] != 0.0
    {
        if let Some(i) = case.periodic.iter().position(|p| p.axis == dim - 1) {
            return Err(ck.fail(
                &format!("periodic[{i}].axis"),
                format!(
                    "the vertical axis {} cannot be periodic with {:?} diffusion and vertical gravity: its hydrostatic correction needs a column with a bottom and a top (use Molteni, Antuono or Green, or no vertical gravity)",
                    dim - 1,
                    case.ddt.scheme
                ),
            ));
        }
    }
    for p in &case.periodic {
        domain_min[p.axis] = p.min;
        domain_max[p.axis] = p.max;
    }
    if let Some(p) = &mut case.probes {
        let names: Vec<String> = wall_groups.iter().map(|g| g.name.clone()).collect();
        let span = (domain_min[dim - 1], domain_max[dim - 1]);
        probes::check_probes(&ck, p, &names, dim, span, dp, case.run_limits.max_particles)?;
    }
    let n_total = parts.fluid_pos.len() + parts.wall_pos.len();
    if n_total >= u32::MAX as usize / 2 {
        return Err(ck.fail(
            "dp",
            format!("{n_total} particles is more than this build supports"),
        ));
    }
    Ok(Setup {
        case,
        dim,
        h,
        c0,
        mass,
        b,
        gravity,
        domain_min,
        domain_max,
        particles: parts,
        wall_groups,
    })
}

/// The periodic axes: each axis once and below the dimension, a period of a whole number of
/// `dp` and at least three kernel supports `2h` long (the neighbour grid's condition: the cells
/// `-1, 0, +1` must be distinct), with every particle inside `[min, max)`.
fn check_periodic(
    ck: &Checker<'_>,
    periodic: &[PeriodicSpec],
    parts: &BuiltParticles,
    dim: usize,
    dp: f64,
    h: f64,
) -> Result<(), CaseError> {
    for (i, p) in periodic.iter().enumerate() {
        let f = format!("periodic[{i}]");
        if p.axis >= dim {
            return Err(ck.fail(
                &format!("{f}.axis"),
                format!("must be below the dimension {dim} (got {})", p.axis),
            ));
        }
        if let Some(j) = periodic[..i].iter().position(|q| q.axis == p.axis) {
            return Err(ck.fail(
                &format!("{f}.axis"),
                format!("axis {} is already periodic (periodic[{j}])", p.axis),
            ));
        }
        if !(p.min.is_finite() && p.max.is_finite() && p.max > p.min) {
            return Err(ck.fail(
                &format!("{f}.max"),
                format!("need finite min < max (got {} and {})", p.min, p.max),
            ));
        }
        let len = p.max - p.min;
        let cells = len / dp;
        if (cells - cells.round()).abs() > 1e-6 * cells.max(1.0) {
            return Err(ck.fail(
                &format!("{f}.max"),
                format!(
                    "the period ({len} m) is not a whole number of dp = {dp} m ({cells:.4} dp): the lattice would not join up across it"
                ),
            ));
        }
        if len < 3.0 * 2.0 * h {
            return Err(ck.fail(
                &format!("{f}.max"),
                format!(
                    "the period ({len} m) is shorter than three kernel supports (3 x 2h = {} m): a particle would see a neighbour through two images",
                    6.0 * h
                ),
            ));
        }
        let kinds = [("fluid", &parts.fluid_pos), ("wall", &parts.wall_pos)];
        for (kind, list) in kinds {
            if let Some(x) = list.iter().find(|x| !(x[p.axis] >= p.min && x[p.axis] < p.max)) {
                return Err(ck.fail(
                    &f,
                    format!(
                        "the {kind} particle at {:?} lies outside the period [{}, {}) along axis {}: boxes and walls must lie within it",
                        &x[..dim],
                        p.min,
                        p.max,
                        p.axis
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// The particles' bounds, widened by `2h` plus 10 % of the extent on every side and by half the
/// height above (room for splashes). Fluid leaving it is excluded.
fn default_domain(parts: &BuiltParticles, dim: usize, h: f64) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::MAX; 3];
    let mut hi = [f64::MIN; 3];
    for p in parts.fluid_pos.iter().chain(parts.wall_pos.iter()) {
        for d in 0..dim {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    for d in 0..dim {
        let ext = hi[d] - lo[d];
        lo[d] -= 2.0 * h + 0.1 * ext;
        hi[d] += 2.0 * h + if d == dim - 1 { 0.5 * ext } else { 0.1 * ext };
    }
    for d in dim..3 {
        lo[d] = 0.0;
        hi[d] = 0.0;
    }
    (lo, hi)
}

/// `run_limits`: at least one particle and one step, a lost fraction in `[0, 1]`.
fn check_run_limits(ck: &Checker<'_>, lim: &RunLimits) -> Result<(), CaseError> {
    if lim.max_particles < 1 {
        return Err(ck.fail(
            "run_limits.max_particles",
            "must be at least 1: a case has fluid (got 0)".into(),
        ));
    }
    if lim.max_steps < 1 {
        return Err(ck.fail(
            "run_limits.max_steps",
            "must be at least 1: a run takes a step (got 0)".into(),
        ));
    }
    let f = lim.max_lost_fraction;
    if !(f.is_finite() && (0.0..=1.0).contains(&f)) {
        return Err(ck.fail(
            "run_limits.max_lost_fraction",
            format!("must be a fraction of the fluid particles, in [0, 1] (got {f})"),
        ));
    }
    Ok(())
}

/// The case's size from its geometry, before any particle is built ([`count_items`]): refused
/// over `run_limits.max_particles`, over what the build's `u32` indices support, or when the
/// estimated memory ([`memory::estimated_bytes`]) exceeds the machine's available memory. The
/// error is at the item with the most particles.
fn check_size(
    ck: &Checker<'_>,
    case: &Case,
    cylinders: &[CylinderShape],
    dim: usize,
    h: f64,
) -> Result<(), CaseError> {
    let dp = case.dp;
    let items = count_items(&case.geometry, cylinders, dp, dim);
    let total: f64 = items.iter().map(|i| i.count).sum();
    let Some(biggest) = items.iter().max_by(|a, b| a.count.total_cmp(&b.count)) else {
        return Ok(());
    };
    let bytes = memory::estimated_bytes(total, dim, case.ddt.scheme, 2.0 * h / dp);
    let size = format!(
        "the case would build {} particles ({} of them in this item) at dp = {dp} m, about {} of memory",
        memory::format_count(total),
        memory::format_count(biggest.count),
        memory::format_bytes(bytes),
    );
    let max = case.run_limits.max_particles;
    if total > max as f64 {
        return Err(ck.fail(
            &biggest.field,
            format!("{size}: more than run_limits.max_particles = {max}; raise dp, shrink the item or raise the limit"),
        ));
    }
    // particle indices are u32, with room for the periodic images
    let supported = (u32::MAX / 2) as f64;
    if total >= supported {
        return Err(ck.fail(
            &biggest.field,
            format!(
                "{size}: more than this build supports ({supported} particles); raise dp or shrink the item"
            ),
        ));
    }
    if let Some(why) = memory::memory_shortfall(bytes, memory::available_memory()) {
        return Err(ck.fail(
            &biggest.field,
            format!(
                "the case would build {} particles at dp = {dp} m, {why}; raise dp or shrink the item",
                memory::format_count(total)
            ),
        ));
    }
    Ok(())
}
