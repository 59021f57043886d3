//! Wall boxes, square or with rounded edges (a ship section's bilges): their particles, the fluid
//! they displace, their volume and their mDBC ghost-node candidates.
//!
//! A box `[lo, hi]` with `corner_radius: R` has its four edges in one plane (x-z in 2D; in 3D the
//! two axes other than `corner_axis`) rounded to circular arcs of radius `R`. In that plane the
//! surface is the set of points at distance `R` from the *core* rectangle `[lo + R, hi - R]`; a
//! point `x` lies in a *corner* when both its plane coordinates lie outside the core's span, and
//! there `d` is its distance from the corner's arc centre `c` (the core's nearest corner) and
//! `e = (x - c) / d` the unit vector from it.
//!
//! The particles stay on the box's lattice (`dp/2` inside its faces, as a square box's), so the
//! body sits on the fluid's lattice, and the arc divides the lattice's sites between the body and
//! the fluid: a corner keeps the sites with `d <= R`, as a face keeps those inside it, and a
//! rounded box displaces the fluid boxes it lies in (like a floating box), the fluid keeping the
//! sites outside the surface (beyond the box grown by `dp/2`, and in a corner `d > R`). So no
//! site is left empty and each particle's cell of `dp^2` makes the body's area on average: the
//! rounded section's `(hi_u - lo_u)(hi_v - lo_v) - (4 - pi) R^2` (times the length along the axis
//! in 3D), which is the box's volume. (Keeping only the sites `dp/2` inside the arc, as its
//! distance from a flat face suggests, would take a strip of about `dp/2` off the arcs: the body
//! then floats deeper than its section gives.)
//!
//! Ghost nodes (English et al. 2022, mDBC; docs/theory.md): in a corner the arc is the nearest
//! surface and the mirror across it is radial, as for a solid circle ([`super::cylinder`]):
//! `n_k = 2 max(R - d, dp/2) e`. The surface a particle mirrors through lies at least `dp/2`
//! beyond it, as a flat face lies beyond its outer layer, so the ghost node is at least `dp` from
//! the particle; for the particles within `dp/2` of the arc that surface lies up to `dp/2`
//! outside it (the arc of sites is a staircase, the arc itself only its mean). In 3D the end
//! faces along the axis compete with it, the nearest winning and tied faces summing, then every
//! face by distance. Elsewhere the candidates are a square box's
//! ([`super::normals::box_candidates`]).

use super::geometry::{fill_box, lattice_count};
use super::{normals, pad, Case, WallBox};
use std::f64::consts::PI;

/// The rounding of a box's edges in one plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rounding {
    /// The arcs' radius `R` (m).
    pub radius: f64,
    /// The two axes of the plane the arcs lie in.
    pub plane: [usize; 2],
}

/// A wall box from the case, resolved for building: its corners padded to three components and
/// its rounding, if any.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxShape {
    /// Lower corner, padded with zeros.
    pub lo: [f64; 3],
    /// Upper corner, padded with zeros.
    pub hi: [f64; 3],
    /// Number of axes used.
    pub dim: usize,
    /// The rounded edges; `None` for a square box.
    pub rounding: Option<Rounding>,
}

/// The plane of the rounded edges: x and z (axes 0 and 1) in 2D; in 3D the two axes other than
/// `axis`, in increasing order.
pub fn rounding_plane(dim: usize, axis: usize) -> [usize; 2] {
    match (dim, axis) {
        (2, _) => [0, 1],
        (_, 0) => [1, 2],
        (_, 1) => [0, 2],
        _ => [0, 1],
    }
}

impl BoxShape {
    /// The shape of wall box `wb` (already checked: a radius of at least `dp/2` and at most half
    /// the box's smaller side in its plane, and in 3D an axis).
    pub fn of(wb: &WallBox, dim: usize) -> Self {
        let rounding = wb.corner_radius.map(|radius| Rounding {
            radius,
            plane: rounding_plane(dim, wb.corner_axis.unwrap_or(1) as usize),
        });
        Self {
            lo: pad(&wb.min),
            hi: pad(&wb.max),
            dim,
            rounding,
        }
    }

    /// `(d, e)` for a point in a corner (see the module documentation); `None` where either plane
    /// coordinate lies within the core's span, or the box is square.
    pub fn corner(&self, x: &[f64; 3]) -> Option<(f64, [f64; 3])> {
        let Rounding { radius, plane } = self.rounding?;
        let mut off = [0.0; 3];
        for &a in &plane {
            // max then min, not clamp: an unchecked radius over half the side must not panic
            let c = x[a].max(self.lo[a] + radius).min(self.hi[a] - radius);
            if c == x[a] {
                return None;
            }
            off[a] = x[a] - c;
        }
        let d = off[plane[0]].hypot(off[plane[1]]);
        Some((d, off.map(|o| o / d)))
    }

    /// Whether a site at `d` from a corner's arc centre belongs to the body: `d <= R`, to
    /// `1e-9 dp` (a site on the arc is the body's).
    fn inside_arc(&self, d: f64, dp: f64) -> bool {
        d <= self.rounding.map_or(0.0, |r| r.radius) + 1e-9 * dp
    }

    /// The box's wall particles appended to `out`: its lattice, less the corners' sites beyond
    /// `R` from their arc centre.
    pub fn walls(&self, dp: f64, out: &mut Vec<[f64; 3]>) {
        let start = out.len();
        fill_box(&self.lo, &self.hi, dp, self.dim, out);
        if self.rounding.is_some() {
            let mut k = start;
            for i in start..out.len() {
                let x = out[i];
                if self.corner(&x).map_or(true, |(d, _)| self.inside_arc(d, dp)) {
                    out[k] = x;
                    k += 1;
                }
            }
            out.truncate(k);
        }
    }

    /// The number of particles [`Self::walls`] builds, without building them: the lattice's, less
    /// the corners' sites it drops (each of the four corner squares walked once, per slice along
    /// the axis in 3D).
    pub fn wall_count(&self, dp: f64) -> f64 {
        let n = |d: usize| lattice_count(self.lo[d], self.hi[d], dp) as f64;
        let all: f64 = (0..self.dim).map(n).product();
        let Some(Rounding { radius, plane }) = self.rounding else {
            return all;
        };
        let mut dropped = 0.0;
        let [u, v] = plane;
        // the lattice points of the plane that lie within `radius` of a face on both axes
        let near = |a: usize| -> Vec<f64> {
            (0..lattice_count(self.lo[a], self.hi[a], dp))
                .map(|i| self.lo[a] + (i as f64 + 0.5) * dp)
                .filter(|&s| s < self.lo[a] + radius || s > self.hi[a] - radius)
                .collect()
        };
        for &su in &near(u) {
            for &sv in &near(v) {
                let mut x = [0.0; 3];
                x[u] = su;
                x[v] = sv;
                if self.corner(&x).is_some_and(|(d, _)| !self.inside_arc(d, dp)) {
                    dropped += 1.0;
                }
            }
        }
        let slices: f64 = (0..self.dim).filter(|&d| d != u && d != v).map(n).product();
        all - dropped * slices
    }

    /// Whether a fluid lattice point `x` is not created because the box displaces it: inside the
    /// box grown by `dp/2` (to `tol`) and, in a corner, a site of the body (`d <= R`).
    pub fn displaces(&self, x: &[f64; 3], dp: f64, tol: f64) -> bool {
        let grow = 0.5 * dp - tol;
        (0..self.dim).all(|d| x[d] > self.lo[d] - grow && x[d] < self.hi[d] + grow)
            && self.corner(x).map_or(true, |(d, _)| self.inside_arc(d, dp))
    }

    /// The box's volume (m^3; m^2 per metre of width in 2D): the section's area less the four
    /// corners' `(1 - pi/4) R^2`, times the length along the axis in 3D.
    pub fn volume(&self) -> f64 {
        let whole: f64 = (0..self.dim).map(|d| self.hi[d] - self.lo[d]).product();
        let Some(Rounding { radius, plane }) = self.rounding else {
            return whole;
        };
        let width = |a: usize| self.hi[a] - self.lo[a];
        let section = width(plane[0]) * width(plane[1]);
        whole * (section - (4.0 - PI) * radius * radius) / section
    }

    /// Candidate ghost-node vectors of the wall particle at `x`, best first (see the module
    /// documentation). `lo` and `hi` are the box's faces, infinite along an axis it spans
    /// periodically (no face there; a rounded box never spans one in its plane).
    pub fn candidates(&self, x: &[f64; 3], lo: &[f64], hi: &[f64], dp: f64) -> Vec<[f64; 3]> {
        let (Some((d, e)), Some(Rounding { radius, plane })) = (self.corner(x), self.rounding) else {
            return normals::box_candidates(x, lo, hi, self.dim, dp);
        };
        let gap = (radius - d).max(0.5 * dp);
        let mut faces = vec![(gap, e.map(|c| 2.0 * gap * c))];
        for a in (0..self.dim).filter(|a| !plane.contains(a)) {
            normals::push_axis_faces(x, lo, hi, a, &mut faces);
        }
        normals::nearest_then_all(faces, dp)
    }
}

/// The wall boxes that displace the fluid boxes they lie in: those that float, and those with
/// rounded edges (whose corners the fluid fills).
pub(super) fn displacing_boxes(case: &Case, dim: usize) -> Vec<BoxShape> {
    case.geometry
        .walls
        .iter()
        .filter(|w| w.floating.is_some() || w.corner_radius.is_some())
        .map(|w| BoxShape::of(w, dim))
        .collect()
}

#[cfg(test)]
#[path = "box_shape_tests.rs"]
mod tests;
