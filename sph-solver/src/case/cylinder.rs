//! Circles (2D) and cylinders (3D) of wall particles: their rings, the fluid they displace or
//! hold, and their mDBC ghost-node candidates.
//!
//! `radius` is the wall surface `R`. Wall particles lie on concentric rings around the axis,
//! `dp` apart radially and `dp/2, 3dp/2, ...` from the surface on its wall side, like the layers
//! of a tank or a wall box:
//! - a solid obstacle (`inside: false`): rings at `R - (j + 1/2) dp`, `j < layers`; the fluid is
//!   outside. In 3D the ends are closed by `layers` caps at `min + dp/2, ...` and `max - dp/2, ...`,
//!   each a full disc of rings down to the axis, so no fluid can enter a hollow interior;
//! - a circular tank (`inside: true`): rings at `R + (j + 1/2) dp`; the fluid is inside. In 3D the
//!   ends are closed by `layers` caps at `min - dp/2, ...` and `max + dp/2, ...` (a closed can), full
//!   discs out to the outer ring `R + (layers - 1/2) dp`, which fill the rim corners as a tank's.
//!
//! A ring of radius `r` holds `max(1, round(2 pi r / dp))` particles equally spaced from angle 0
//! (the spacing along it is within a few per cent of `dp` once `r` is a few `dp`), and one of
//! `r < dp/2` is the single centre particle. In 3D the rings repeat along the axis on the box
//! lattice: centres at `min + dp/2, min + 3dp/2, ...` (the extent is a whole number of `dp`).
//!
//! Ghost nodes (English et al. 2022, mDBC; the surface `dp/2` beyond the last fluid-facing layer,
//! `|n_k|` twice the distance to it), with `rho_k` the distance from the axis and `e_r` the unit
//! radial vector:
//! - solid: `n_k = 2 (R - rho_k) e_r`, the mirror across the curved surface: the ghost node lies at
//!   `2R - rho_k` from the axis. In 3D the caps are flat faces, `n_k = -2 (a_k - min) e_a` and
//!   `2 (max - a_k) e_a`; the nearest face wins, tied faces (the rim) sum to the mirror through
//!   the rim edge, then every face follows by distance, as for a wall box
//!   ([`super::normals::box_candidates`]). A particle on the axis has no radial face: in 2D it
//!   has no candidate and [`super::normals::resolve_normals`] buries it (or mirrors it towards
//!   the nearest fluid site when the fluid is within `2h`);
//! - tank: `n_k = 2 (clamp(x_k) - x_k)`, `clamp` the nearest point of the fluid's cylinder
//!   `rho <= R, min <= a <= max`: `2 (R - rho_k) e_r` (inwards) on the side wall, axial in the
//!   caps, the mirror through the rim circle in the corners; then its radial and axial parts, as
//!   for a box tank ([`super::normals::tank_candidates`]).

use super::geometry::lattice_count;
use super::{CaseError, Checker, Cylinder};
use std::f64::consts::PI;

/// A cylinder from the case, checked and resolved for building.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CylinderShape {
    /// A point of the axis, padded to three components.
    pub centre: [f64; 3],
    /// The wall surface's radius `R` (m).
    pub radius: f64,
    /// Number of rings on the wall side of the surface.
    pub layers: u32,
    /// The fluid is inside (a circular tank), not outside (a solid obstacle).
    pub inside: bool,
    /// 3D: the axis and the extent `[min, max]` along it; `None` in 2D.
    pub axial: Option<(usize, f64, f64)>,
}

/// Particles of one ring of radius `r` around `c` in the plane of axes `plane`:
/// `max(1, round(2 pi r / dp))` equally spaced from angle 0, or the single centre particle `c`
/// when `r < dp/2`.
pub fn ring(c: &[f64; 3], r: f64, plane: [usize; 2], dp: f64, out: &mut Vec<[f64; 3]>) {
    if r < 0.5 * dp {
        out.push(*c);
        return;
    }
    let n = ((2.0 * PI * r / dp).round() as usize).max(1);
    for i in 0..n {
        let t = 2.0 * PI * i as f64 / n as f64;
        let mut p = *c;
        p[plane[0]] += r * t.cos();
        p[plane[1]] += r * t.sin();
        out.push(p);
    }
}

impl CylinderShape {
    /// Checks `geometry.cylinders[i]` (the error names the field) and resolves it.
    pub(super) fn from_case(
        ck: &Checker<'_>,
        i: usize,
        c: &Cylinder,
        dim: usize,
        dp: f64,
    ) -> Result<Self, CaseError> {
        let f = format!("geometry.cylinders[{i}]");
        ck.vector(&format!("{f}.centre"), &c.centre, dim)?;
        ck.positive(&format!("{f}.radius"), c.radius)?;
        if !c.inside && c.radius < 0.5 * dp {
            return Err(ck.fail(
                &format!("{f}.radius"),
                format!(
                    "a solid cylinder needs radius >= dp/2 = {} m: its first ring lies at radius - dp/2 (got {})",
                    0.5 * dp,
                    c.radius
                ),
            ));
        }
        if c.layers == 0 {
            return Err(ck.fail(
                &format!("{f}.layers"),
                "a cylinder needs at least one wall layer".into(),
            ));
        }
        let mut centre = [0.0; 3];
        centre[..dim].copy_from_slice(&c.centre);
        let axial = if dim == 2 {
            for (name, given) in [
                ("axis", c.axis.is_some()),
                ("min", c.min.is_some()),
                ("max", c.max.is_some()),
            ] {
                if given {
                    return Err(ck.fail(
                        &format!("{f}.{name}"),
                        "a 2D circle lies in the case's plane and has no axis or axial extent: remove the field"
                            .into(),
                    ));
                }
            }
            None
        } else {
            let axis = c.axis.unwrap_or(1);
            if axis > 2 {
                return Err(ck.fail(
                    &format!("{f}.axis"),
                    format!("must be 0 (x), 1 (y) or 2 (z) (got {axis})"),
                ));
            }
            let end = |name: &str, v: Option<f64>| match v {
                None => Err(ck.fail(
                    &format!("{f}.{name}"),
                    "a 3D cylinder needs its extent along the axis: give min and max".into(),
                )),
                Some(x) if !x.is_finite() => {
                    Err(ck.fail(&format!("{f}.{name}"), format!("must be finite (got {x})")))
                }
                Some(x) => Ok(x),
            };
            let (lo, hi) = (end("min", c.min)?, end("max", c.max)?);
            if hi <= lo {
                return Err(ck.fail(&format!("{f}.max"), format!("must exceed min ({hi} <= {lo})")));
            }
            let cells = (hi - lo) / dp;
            if (cells - cells.round()).abs() > 1e-6 * cells.max(1.0) {
                return Err(ck.fail(
                    &format!("{f}.max"),
                    format!(
                        "the cylinder's length ({} m) is not a whole number of dp = {dp} m ({cells:.4} dp); the end caps would not lie dp/2 inside their faces",
                        hi - lo
                    ),
                ));
            }
            Some((axis as usize, lo, hi))
        };
        Ok(Self {
            centre,
            radius: c.radius,
            layers: c.layers,
            inside: c.inside,
            axial,
        })
    }

    /// The two axes of the rings' plane: x and y in 2D; in 3D the two other than the axis, in
    /// increasing order.
    pub fn plane(&self) -> [usize; 2] {
        match self.axial {
            None => [0, 1],
            Some((0, ..)) => [1, 2],
            Some((1, ..)) => [0, 2],
            Some(_) => [0, 1],
        }
    }

    /// Distance `rho` of `x` from the axis and the unit radial vector `e_r` (zero on the axis).
    pub fn radial(&self, x: &[f64; 3]) -> (f64, [f64; 3]) {
        let [u, v] = self.plane();
        let (du, dv) = (x[u] - self.centre[u], x[v] - self.centre[v]);
        let rho = du.hypot(dv);
        let mut e = [0.0; 3];
        if rho > 0.0 {
            e[u] = du / rho;
            e[v] = dv / rho;
        }
        (rho, e)
    }

    /// Whether `x` lies strictly inside the surface: `rho < R` and, in 3D, strictly between the
    /// ends. For a solid, space no fluid reaches; for a tank, the space its fluid may occupy.
    pub fn within(&self, x: &[f64; 3]) -> bool {
        self.radial(x).0 < self.radius && self.axial.map_or(true, |(a, lo, hi)| x[a] > lo && x[a] < hi)
    }

    /// Whether the box `[lo, hi]` lies inside the tank's bounding box (`centre -+ R` in the
    /// plane, `[min, max]` along the axis), to `tol`: a fluid box in a circular tank.
    pub fn bounds_box(&self, lo: &[f64], hi: &[f64], tol: f64) -> bool {
        let inside = |d: usize, a: f64, b: f64| lo[d] >= a - tol && hi[d] <= b + tol;
        let [u, v] = self.plane();
        let (cu, cv, r) = (self.centre[u], self.centre[v], self.radius);
        inside(u, cu - r, cu + r)
            && inside(v, cv - r, cv + r)
            && self.axial.map_or(true, |(a, amin, amax)| inside(a, amin, amax))
    }

    /// Whether a fluid lattice point `x` is not created: for a solid, within `R + dp/2` of the
    /// axis and, in 3D, within `dp/2` beyond its ends (the fluid it displaces keeps `dp/2` from
    /// the surface, as beside a box); for a tank (applied to the fluid boxes inside its bounding
    /// box), farther than `R - dp/2` from the axis.
    pub fn drops(&self, x: &[f64; 3], dp: f64) -> bool {
        let eps = 1e-9 * dp;
        let rho = self.radial(x).0;
        if self.inside {
            rho > self.radius - 0.5 * dp + eps
        } else {
            rho < self.radius + 0.5 * dp - eps
                && self.axial.map_or(true, |(a, lo, hi)| {
                    x[a] > lo - 0.5 * dp + eps && x[a] < hi + 0.5 * dp - eps
                })
        }
    }

    /// Ring `j` of the side wall: `R - (j + 1/2) dp` (solid) or `R + (j + 1/2) dp` (tank).
    pub(super) fn side_radius(&self, j: u32, dp: f64) -> f64 {
        let off = (j as f64 + 0.5) * dp;
        if self.inside {
            self.radius + off
        } else {
            self.radius - off
        }
    }

    /// The side wall's rings around `c`: `layers` of them, stopping at the axis (the centre
    /// particle) when they reach it.
    fn side(&self, c: &[f64; 3], dp: f64, out: &mut Vec<[f64; 3]>) {
        for j in 0..self.layers {
            let r = self.side_radius(j, dp);
            if !self.rings_on(r, dp, c, out) {
                break;
            }
        }
    }

    /// A full disc around `c`: rings from `r0` down to the axis, `dp` apart.
    fn disc(&self, c: &[f64; 3], r0: f64, dp: f64, out: &mut Vec<[f64; 3]>) {
        let mut j = 0u32;
        while self.rings_on(r0 - j as f64 * dp, dp, c, out) {
            j += 1;
        }
    }

    /// Places the ring of radius `r` (nothing when `r < 0`, round-off aside); false once the
    /// axis is reached (no ring can follow inside it).
    fn rings_on(&self, r: f64, dp: f64, c: &[f64; 3], out: &mut Vec<[f64; 3]>) -> bool {
        if r < -1e-9 * dp {
            return false;
        }
        ring(c, r.max(0.0), self.plane(), dp, out);
        r >= 0.5 * dp
    }

    /// The cylinder's wall particles (see the module documentation).
    pub fn walls(&self, dp: f64, out: &mut Vec<[f64; 3]>) {
        let Some((a, lo, hi)) = self.axial else {
            self.side(&self.centre, dp, out);
            return;
        };
        let at = |s: f64| {
            let mut c = self.centre;
            c[a] = s;
            c
        };
        let n = lattice_count(lo, hi, dp);
        let layers = self.layers as usize;
        if self.inside {
            let cap_r = self.side_radius(self.layers - 1, dp);
            for i in (0..layers).rev() {
                self.disc(&at(lo - (i as f64 + 0.5) * dp), cap_r, dp, out);
            }
            for i in 0..n {
                self.side(&at(lo + (i as f64 + 0.5) * dp), dp, out);
            }
            for i in 0..layers {
                self.disc(&at(hi + (i as f64 + 0.5) * dp), cap_r, dp, out);
            }
        } else {
            let cap_r = self.side_radius(0, dp);
            for i in 0..n {
                let c = at(lo + (i as f64 + 0.5) * dp);
                if i < layers || i + layers >= n {
                    self.disc(&c, cap_r, dp, out);
                } else {
                    self.side(&c, dp, out);
                }
            }
        }
    }

    /// Candidate ghost-node vectors `n_k` of the wall particle at `x`, best first (see the module
    /// documentation); empty for a particle on the axis of a 2D solid.
    pub fn candidates(&self, x: &[f64; 3], dp: f64) -> Vec<[f64; 3]> {
        let (rho, e) = self.radial(x);
        let scaled = |v: [f64; 3], s: f64| v.map(|c| c * s);
        let axial_unit = |a: usize| {
            let mut u = [0.0; 3];
            u[a] = 1.0;
            u
        };
        if self.inside {
            let radial = if rho > self.radius {
                scaled(e, 2.0 * (self.radius - rho))
            } else {
                [0.0; 3]
            };
            let axial = match self.axial {
                Some((a, lo, hi)) => scaled(axial_unit(a), 2.0 * (x[a].clamp(lo, hi) - x[a])),
                None => [0.0; 3],
            };
            let both = [0, 1, 2].map(|d| radial[d] + axial[d]);
            let mut out = vec![both];
            if radial != [0.0; 3] && axial != [0.0; 3] {
                out.push(radial);
                out.push(axial);
            }
            return out;
        }
        let mut faces: Vec<(f64, [f64; 3])> = Vec::new();
        if rho > 1e-9 * dp {
            faces.push((self.radius - rho, scaled(e, 2.0 * (self.radius - rho))));
        }
        if let Some((a, lo, hi)) = self.axial {
            faces.push((x[a] - lo, scaled(axial_unit(a), -2.0 * (x[a] - lo))));
            faces.push((hi - x[a], scaled(axial_unit(a), 2.0 * (hi - x[a]))));
        }
        super::normals::nearest_then_all(faces, dp)
    }
}

#[cfg(test)]
#[path = "cylinder_tests.rs"]
pub(super) mod tests;
