//! Builds particles from the case's boxes: no external case generator.

/// Particles as built from a case, in `f64` with unused components zero.
#[derive(Clone, Debug, Default)]
pub struct BuiltParticles {
    /// Fluid positions.
    pub fluid_pos: Vec<[f64; 3]>,
    /// Fluid velocities.
    pub fluid_vel: Vec<[f64; 3]>,
    /// Fluid densities.
    pub fluid_rho: Vec<f64>,
    /// Which fluid box each fluid particle came from.
    pub fluid_box: Vec<usize>,
    /// Wall positions.
    pub wall_pos: Vec<[f64; 3]>,
    /// Vector from each wall particle to its mDBC ghost node (see [`super::normals`]; zero for
    /// buried particles).
    pub wall_normal: Vec<[f64; 3]>,
    /// Index into [`super::Setup::wall_groups`] of each wall particle.
    pub wall_group: Vec<u16>,
    /// Wall particles no fluid can reach (no ghost node; they keep `rho0` under mDBC).
    pub buried_walls: usize,
}

/// Number of lattice points of spacing `dp` with centres `dp/2` inside `[lo, hi]`.
/// A tolerance of 1e-6 dp absorbs round-off in `(hi - lo)/dp`.
pub fn lattice_count(lo: f64, hi: f64, dp: f64) -> usize {
    let n = ((hi - lo) / dp + 1e-6).floor();
    if n > 0.0 {
        n as usize
    } else {
        0
    }
}

/// Lattice points `lo + dp/2 + i dp` filling the box `[lo, hi]` in `dim` dimensions.
pub fn fill_box(lo: &[f64], hi: &[f64], dp: f64, dim: usize, out: &mut Vec<[f64; 3]>) {
    let mut n = [1usize; 3];
    for d in 0..dim {
        n[d] = lattice_count(lo[d], hi[d], dp);
    }
    for k in 0..n[2] {
        for j in 0..n[1] {
            for i in 0..n[0] {
                let idx = [i, j, k];
                let mut p = [0.0; 3];
                for d in 0..dim {
                    p[d] = lo[d] + dp * (0.5 + idx[d] as f64);
                }
                out.push(p);
            }
        }
    }
}

/// Wall particles of a tank with inner box `[lo, hi]`: `layers` layers at `dp/2, 3dp/2, ...`
/// outside each face, corners filled; with `open_top`, nothing above `hi` in the vertical axis
/// (the side walls end at the tank's top).
pub fn tank_walls(
    lo: &[f64],
    hi: &[f64],
    dp: f64,
    dim: usize,
    layers: u32,
    open_top: bool,
    out: &mut Vec<[f64; 3]>,
) {
    let t = layers as f64 * dp;
    let mut olo = [0.0; 3];
    let mut ohi = [0.0; 3];
    for d in 0..dim {
        olo[d] = lo[d] - t;
        ohi[d] = hi[d] + t;
    }
    if open_top {
        ohi[dim - 1] = hi[dim - 1];
    }
    let mut all = Vec::new();
    // the outer lattice is aligned with the inner one: it starts `layers` spacings below
    fill_box(&olo[..dim], &ohi[..dim], dp, dim, &mut all);
    let eps = 1e-9 * dp;
    for p in all {
        let inside = (0..dim).all(|d| p[d] > lo[d] + eps && p[d] < hi[d] - eps);
        if !inside {
            out.push(p);
        }
    }
}

/// Hydrostatic density `rho0 (1 + rho0 g depth / B)^(1/gamma)` with `B = rho0 c0^2 / gamma`.
pub fn hydrostatic_density(rho0: f64, c0: f64, g: f64, depth: f64) -> f64 {
    let gamma = crate::eos::GAMMA;
    let b = rho0 * c0 * c0 / gamma;
    rho0 * (1.0 + rho0 * g * depth / b).powf(1.0 / gamma)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_fill_counts_and_offsets() {
        let mut v = Vec::new();
        fill_box(&[0.0, 0.0], &[1.0, 2.0], 0.1, 2, &mut v);
        assert_eq!(v.len(), 10 * 20);
        assert!((v[0][0] - 0.05).abs() < 1e-12 && (v[0][1] - 0.05).abs() < 1e-12);
        let last = v.last().unwrap();
        assert!((last[0] - 0.95).abs() < 1e-12 && (last[1] - 1.95).abs() < 1e-12);
    }

    #[test]
    fn tank_layers_and_open_top() {
        // 1 x 1 box, dp 0.1, 2 layers, open top: bottom 14 x 2, two sides 2 x 10
        let mut v = Vec::new();
        tank_walls(&[0.0, 0.0], &[1.0, 1.0], 0.1, 2, 2, true, &mut v);
        assert_eq!(v.len(), 14 * 2 + 2 * 2 * 10);
        assert!(v.iter().all(|p| p[1] < 1.0));
        let mut closed = Vec::new();
        tank_walls(&[0.0, 0.0], &[1.0, 1.0], 0.1, 2, 2, false, &mut closed);
        assert_eq!(closed.len(), 14 * 14 - 10 * 10);
    }
}
