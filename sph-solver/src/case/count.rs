//! Particle counts from the geometry alone, before anything is built: the case's size is known
//! (and a case too large for the machine refused) without allocating a particle.
//!
//! Every count is an `f64`, exact below 2^53 and never overflowing, so a `dp` of 1e-9 m or a
//! tank of 1e6 m gives a number (1e18, 1e24, ...) to refuse rather than a wrapped integer.

use super::box_shape::BoxShape;
use super::cylinder::CylinderShape;
use super::geometry::{lattice_count, TankLattice};
use super::Geometry;
use std::f64::consts::PI;

/// Rings beyond which a ring sum is taken from its closed form instead of walked (the walk is
/// exact; the closed form is within half a particle per ring). A cylinder of this many rings has
/// over 3 x 10^10 particles, more than the build supports, so the approximation only ever
/// measures a case that is refused.
const WALK_RINGS: f64 = 1e5;

/// What one item of the geometry would build.
#[derive(Clone, Debug, PartialEq)]
pub struct ItemCount {
    /// The item's field, e.g. `geometry.tanks[0]`, or its `.layers` when the item's count is
    /// driven by its layers (walls thicker than the space they hold).
    pub field: String,
    /// Its particles (an upper bound for fluid boxes that cylinders clip, see [`count_items`]).
    pub count: f64,
}

/// The particles of every item, in case-file order (fluid boxes, tanks, wall boxes,
/// cylinders). Fluid boxes count their whole lattice ([`lattice_count`] per axis): an upper bound
/// where solid cylinders or floating and rounded wall boxes displace fluid or a circular tank
/// clips the box, exact otherwise. Tanks ([`TankLattice::wall_count`]), wall boxes
/// ([`BoxShape::wall_count`]) and cylinders ([`cylinder_count`]) are exact.
pub fn count_items(geo: &Geometry, cylinders: &[CylinderShape], dp: f64, dim: usize) -> Vec<ItemCount> {
    let boxed = |lo: &[f64], hi: &[f64]| -> f64 {
        (0..dim).map(|d| lattice_count(lo[d], hi[d], dp) as f64).product()
    };
    let mut items = Vec::new();
    for (i, b) in geo.fluid.iter().enumerate() {
        items.push(ItemCount {
            field: format!("geometry.fluid[{i}]"),
            count: boxed(&b.min, &b.max),
        });
    }
    for (i, t) in geo.tanks.iter().enumerate() {
        let lat = TankLattice::new(&t.min, &t.max, dp, dim, t.layers, t.open_top);
        let thickness = t.layers as f64 * dp;
        let widest = (0..dim).map(|d| t.max[d] - t.min[d]).fold(0.0, f64::max);
        let field = format!("geometry.tanks[{i}]");
        items.push(ItemCount {
            field: if thickness > widest {
                format!("{field}.layers")
            } else {
                field
            },
            count: lat.wall_count(),
        });
    }
    for (i, w) in geo.walls.iter().enumerate() {
        items.push(ItemCount {
            field: format!("geometry.walls[{i}]"),
            count: BoxShape::of(w, dim).wall_count(dp),
        });
    }
    for (i, c) in cylinders.iter().enumerate() {
        let field = format!("geometry.cylinders[{i}]");
        let thick = c.layers as f64 * dp > c.radius;
        items.push(ItemCount {
            field: if thick { format!("{field}.layers") } else { field },
            count: cylinder_count(c, dp),
        });
    }
    items
}

/// The particles of [`CylinderShape::walls`], from its rings without building them: in 2D the
/// side's rings; in 3D, per slice of the axis lattice, the side's rings or a cap's disc.
pub fn cylinder_count(c: &CylinderShape, dp: f64) -> f64 {
    let side = side_count(c, dp);
    let Some((_, lo, hi)) = c.axial else {
        return side;
    };
    let n = lattice_count(lo, hi, dp) as f64;
    let layers = c.layers as f64;
    if c.inside {
        // `layers` discs at each end, out to the outer ring, and the side at every slice
        let cap = disc_count(c.side_radius(c.layers - 1, dp), dp);
        2.0 * layers * cap + n * side
    } else {
        // the first and last `layers` slices are discs out to the first ring
        let caps = n.min(2.0 * layers);
        caps * disc_count(c.side_radius(0, dp), dp) + (n - caps) * side
    }
}

/// Particles of a ring of radius `r` ([`super::ring`]): one when `r < dp/2`, else
/// `max(1, round(2 pi r / dp))`.
fn ring_count(r: f64, dp: f64) -> f64 {
    if r < 0.5 * dp {
        1.0
    } else {
        (2.0 * PI * r / dp).round().max(1.0)
    }
}

/// The side wall's particles: `layers` rings at `R -+ (j + 1/2) dp`, a solid's stopping at the
/// axis (the centre particle), as [`CylinderShape::walls`] places them.
fn side_count(c: &CylinderShape, dp: f64) -> f64 {
    let layers = c.layers as f64;
    if !c.inside {
        let estimate_r0 = c.radius - 0.5 * dp;
        return inward_count(|j| c.side_radius(j, dp), Some(c.layers), estimate_r0, dp);
    }
    if layers > WALK_RINGS {
        // sum of 2 pi r_j / dp over r_j = R + (j + 1/2) dp, j < layers
        return 2.0 * PI * (layers * c.radius / dp + 0.5 * layers * layers);
    }
    (0..c.layers).map(|j| ring_count(c.side_radius(j, dp), dp)).sum()
}

/// A full disc: rings from `r0` down to the axis, `dp` apart.
fn disc_count(r0: f64, dp: f64) -> f64 {
    inward_count(|j| r0 - j as f64 * dp, None, r0, dp)
}

/// Rings of radius `radius(j)` (`dp` apart, from `r0` inwards), at most `limit` of them, as
/// `CylinderShape::rings_on` places them: a ring for every `r >= -1e-9 dp` (the centre particle
/// below `dp/2`), stopping after the first below `dp/2`.
fn inward_count(radius: impl Fn(u32) -> f64, limit: Option<u32>, r0: f64, dp: f64) -> f64 {
    // rings of radius >= dp/2, then the centre particle
    let full = ((r0 - 0.5 * dp) / dp).floor() + 1.0;
    let rings = limit.map_or(full, |l| full.min(l as f64)).max(0.0);
    if rings > WALK_RINGS {
        // sum of 2 pi (r0 - j dp) / dp over j < rings, plus the centre
        return 2.0 * PI * (rings * r0 / dp - 0.5 * rings * (rings - 1.0)) + 1.0;
    }
    let mut total = 0.0;
    for j in 0..limit.unwrap_or(u32::MAX) {
        let r = radius(j);
        if r < -1e-9 * dp {
            break;
        }
        total += ring_count(r.max(0.0), dp);
        if r < 0.5 * dp {
            break;
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(radius: f64, layers: u32, inside: bool, axial: Option<(usize, f64, f64)>) -> CylinderShape {
        CylinderShape {
            centre: [0.3, 0.2, -0.1],
            radius,
            layers,
            inside,
            axial,
        }
    }

    /// The count equals the particles [`CylinderShape::walls`] builds, for solids and circular
    /// tanks, 2D and 3D, thin and thick (a solid whose layers reach its axis, so the rings stop
    /// at the centre particle), along each axis.
    #[test]
    fn cylinder_counts_equal_the_built_walls() {
        let dp = 0.02;
        let mut shapes = Vec::new();
        for inside in [false, true] {
            for (radius, layers) in [(0.1, 3), (0.25, 1), (0.05, 5), (0.011, 2), (0.3, 4)] {
                shapes.push(shape(radius, layers, inside, None));
                for axis in 0..3 {
                    shapes.push(shape(radius, layers, inside, Some((axis, 0.0, 0.2))));
                }
                shapes.push(shape(radius, layers, inside, Some((2, -0.1, -0.06))));
            }
        }
        for c in &shapes {
            let mut built = Vec::new();
            c.walls(dp, &mut built);
            assert_eq!(cylinder_count(c, dp), built.len() as f64, "{c:?}");
        }
    }

    /// A circular tank of radius 1e4 m at dp 0.05 in 3D (2e5 rings per disc, past the walk) is
    /// counted from the closed forms, without building a particle: each of the 6 discs holds about
    /// pi (R / dp)^2 = 1.26e11 particles, the side 2e5 slices of 3 rings of 1.26e6.
    #[test]
    fn a_huge_circular_tank_is_counted_from_the_closed_form() {
        let (r, dp) = (1e4, 0.05);
        let c = shape(r, 3, true, Some((2, 0.0, r)));
        let disc = std::f64::consts::PI * (r / dp).powi(2);
        let side = 2e5 * 3.0 * 2.0 * std::f64::consts::PI * r / dp;
        let want = 6.0 * disc + side;
        let got = cylinder_count(&c, dp);
        assert!((got - want).abs() < 1e-3 * want, "{got} vs {want}");
    }
}
