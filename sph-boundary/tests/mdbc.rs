//! mDBC's ghost-node interpolation (English et al. 2022, docs/theory.md section 7.2): exact for a
//! linear density field with a full stencil, and the specified fallbacks with a truncated one.

use glam::{DVec2, DVec3};
use sph_boundary::{
    ghost_interpolation, no_penetration_push, sample_ghost, FluidSampler, Mdbc, MdbcVelocity, PressureClone,
    WallModel, WallView,
};
use sph_kernels::{KernelFn, Vector, WendlandC2};

const RHO0: f64 = 1000.0;

/// Brute-force fluid: every particle within `2h` of the query point.
struct Cloud<V: Vector> {
    pos: Vec<V>,
    rho: Vec<f64>,
    vel: Vec<V>,
    mass: f64,
    h: f64,
}

impl<V: Vector<Real = f64, Position = V>> FluidSampler<V> for Cloud<V> {
    fn fold_fluid_near<S, F>(&self, x: V, init: S, mut f: F) -> S
    where
        S: Copy,
        F: FnMut(S, V, f64, f64, f64, V) -> S,
    {
        let mut state = init;
        for b in 0..self.pos.len() {
            let r = x - self.pos[b];
            let r2 = r.dot(r);
            if r2 < 4.0 * self.h * self.h {
                state = f(state, r, r2, self.mass, self.rho[b], self.vel[b]);
            }
        }
        state
    }
}

/// Fluid on a lattice of spacing `dp` filling `z > 0` (`n` points per axis, centred on x = 0),
/// with density `rho(x)` and velocity `vel(x)`.
fn half_space<V: Vector<Real = f64>>(
    n: usize,
    dp: f64,
    rho: impl Fn(V) -> f64,
    vel: impl Fn(V) -> V,
) -> Cloud<V> {
    let d = V::DIM;
    let mut pos = Vec::new();
    let total = n.pow(d as u32);
    for i in 0..total {
        let mut idx = [0usize; 3];
        let mut rest = i;
        for k in idx.iter_mut().take(d) {
            *k = rest % n;
            rest /= n;
        }
        let x = V::from_fn(|k| {
            if k == d - 1 {
                (idx[k] as f64 + 0.5) * dp
            } else {
                (idx[k] as f64 - (n as f64) / 2.0 + 0.5) * dp
            }
        });
        pos.push(x);
    }
    let rho_v: Vec<f64> = pos.iter().map(|&x| rho(x)).collect();
    let vel_v: Vec<V> = pos.iter().map(|&x| vel(x)).collect();
    Cloud {
        pos,
        rho: rho_v,
        vel: vel_v,
        mass: RHO0 * dp.powi(d as i32),
        h: 1.5 * dp,
    }
}

/// A wall particle at depth `dp/2` below the surface z = 0 has its ghost node at `dp/2` above;
/// with a full stencil (the ghost node's support lies in the fluid) and `rho = rho0 + G . x`, the
/// corrected interpolation is exact: `rho_k = rho0 + G . x_k` to round-off. Round-off: the
/// system's entries carry `eps` relative errors and its solution amplifies them by the condition
/// number: measured 9.5e-14 to 4.9e-13 of `|G| dp` for the three fields below (`--nocapture`
/// prints them); asserted below 1e-10, far under the `O(|G| h)` error of an uncorrected
/// interpolation.
fn linear_exact<V: Vector<Real = f64, Position = V>>(g: V) {
    let dp = 0.01;
    let cloud = half_space::<V>(16, dp, |x| RHO0 + g.dot(x), |_| V::ZERO);
    let kernel = KernelFn::<WendlandC2, V>::new(cloud.h);
    let x_k = V::from_fn(|k| if k == V::DIM - 1 { -2.5 * dp } else { 0.3 * dp });
    // mirror of x_k across z = 0: z_g = 2.5 dp < 2h = 3 dp, so the ghost's support is cut by the
    // surface z = 0 as at a real wall; "full stencil" means enough fluid for a regular A
    let n_k = V::from_fn(|k| if k == V::DIM - 1 { 5.0 * dp } else { 0.0 });
    let (rho, _, _) = ghost_interpolation(&kernel, x_k, n_k, &cloud, 1e-3).unwrap();
    let expected = RHO0 + g.dot(x_k);
    let err = (rho - expected).abs() / (g.length() * dp);
    eprintln!("{}D, G = {g:?}: error {err:e} of |G| dp", V::DIM);
    assert!(
        err < 1e-10,
        "{}D: rho_k = {rho}, expected {expected}, err {err:e}",
        V::DIM
    );
}

#[test]
fn linear_density_is_extrapolated_exactly_2d() {
    linear_exact(DVec2::new(30.0, -80.0));
    linear_exact(DVec2::new(0.0, 120.0));
}

#[test]
fn linear_density_is_extrapolated_exactly_3d() {
    linear_exact(DVec3::new(20.0, -10.0, -90.0));
}

/// A single row of fluid particles (a splash, a thin film) makes `A` singular in the vertical:
/// the interpolation falls back to Shepard, `sum m W / sum V W`, which for uniform density is
/// `rho0` exactly.
#[test]
fn truncated_stencil_falls_back_to_shepard() {
    let dp = 0.01;
    let h = 1.5 * dp;
    let pos: Vec<DVec2> = (0..8)
        .map(|i| DVec2::new((i as f64 - 3.5) * dp, 0.5 * dp))
        .collect();
    let n = pos.len();
    let cloud = Cloud {
        pos,
        rho: vec![1010.0; n],
        vel: vec![DVec2::new(0.2, 0.0); n],
        mass: RHO0 * dp * dp,
        h,
    };
    let kernel = KernelFn::<WendlandC2, DVec2>::new(h);
    let x_k = DVec2::new(0.0, -0.5 * dp);
    let n_k = DVec2::new(0.0, dp);
    let (rho, v_g, _) = ghost_interpolation(&kernel, x_k, n_k, &cloud, 1e-3).unwrap();
    // Shepard of m_b W over V_b W with V_b = m / 1010: exactly 1010 up to rounding
    assert!((rho - 1010.0).abs() < 1e-9, "{rho}");
    assert!((v_g - DVec2::new(0.2, 0.0)).length() < 1e-12);
}

/// No fluid within `2h` of the ghost node: no interpolation (`None`), and `prepare` sets `rho0`
/// and the wall velocity; wall particles without a normal are left at `rho0` too.
#[test]
fn no_fluid_gives_rest_density() {
    let dp = 0.01;
    let cloud = half_space::<DVec2>(8, dp, |_| 1005.0, |_| DVec2::new(0.1, 0.0));
    let kernel = KernelFn::<WendlandC2, DVec2>::new(cloud.h);
    let far = DVec2::new(10.0, -10.0);
    assert!(ghost_interpolation(&kernel, far, DVec2::new(0.0, dp), &cloud, 1e-3).is_none());
    let mdbc = Mdbc::new(RHO0, MdbcVelocity::NoSlip);
    let pos = [far, DVec2::new(0.0, -0.5 * dp), DVec2::new(0.0, -0.5 * dp)];
    let normal = [DVec2::new(0.0, dp), DVec2::new(0.0, dp), DVec2::ZERO];
    let wall_vel = [DVec2::ZERO; 3];
    let mut rho = [0.0; 3];
    let mut vel = [DVec2::ONE; 3];
    mdbc.prepare(
        &kernel,
        WallView {
            pos: &pos,
            normal: &normal,
            wall_vel: &wall_vel,
            rho: &mut rho,
            vel: &mut vel,
            wall_acc: &[DVec2::ZERO; 3],
            gravity: DVec2::new(0.0, -9.81),
            weight: &mut [0.5; 3],
        },
        &cloud,
    );
    assert_eq!(rho[0], RHO0);
    assert_eq!(vel[0], DVec2::ZERO);
    // submerged: the uniform 1005 is extrapolated (gradient 0) and no-slip mirrors the fluid's
    // velocity: 2 * 0 - 0.1
    assert!((rho[1] - 1005.0).abs() < 1e-9, "{}", rho[1]);
    assert!((vel[1] - DVec2::new(-0.1, 0.0)).length() < 1e-12, "{}", vel[1]);
    assert_eq!(rho[2], RHO0);
    assert_eq!(vel[2], DVec2::ZERO);
}

/// The velocity modes and the clamp: free-slip shows `v_g` with its normal part (relative to the
/// wall) reversed, the original mode the wall's own velocity; a fluid below `rho0` (tension at a free surface) never gives the wall less than
/// `rho0`.
#[test]
fn velocity_modes_and_clamp() {
    let dp = 0.01;
    let cloud = half_space::<DVec2>(12, dp, |_| 995.0, |_| DVec2::new(0.3, -0.2));
    let kernel = KernelFn::<WendlandC2, DVec2>::new(cloud.h);
    let pos = [DVec2::new(0.0, -0.5 * dp)];
    let normal = [DVec2::new(0.0, dp)];
    let wall_vel = [DVec2::new(0.05, 0.0)];
    for (mode, expected) in [
        (MdbcVelocity::Wall, DVec2::new(0.05, 0.0)),
        // tangential 0.3 kept, normal -0.2 (towards the wall) reversed: +0.2
        (MdbcVelocity::FreeSlip, DVec2::new(0.3, 0.2)),
        (MdbcVelocity::NoSlip, DVec2::new(0.1 - 0.3, 0.2)),
    ] {
        let (mut rho, mut vel) = ([0.0], [DVec2::ZERO]);
        Mdbc::new(RHO0, mode).prepare(
            &kernel,
            WallView {
                pos: &pos,
                normal: &normal,
                wall_vel: &wall_vel,
                rho: &mut rho,
                vel: &mut vel,
                wall_acc: &[DVec2::ZERO],
                gravity: DVec2::new(0.0, -9.81),
                weight: &mut [1.0],
            },
            &cloud,
        );
        assert!((vel[0] - expected).length() < 1e-12, "{mode:?}: {}", vel[0]);
        assert_eq!(rho[0], RHO0, "{mode:?}: clamped to rho0");
    }
}

/// The later variant on a hydrostatic half space: fluid at `rho(z)` with
/// `p(rho) = rho0 g (H - z)` (Tait inverted exactly), the wall particle `dp/2` below the surface
/// `z = 0` and its ghost node `dp/2` above. Pressure cloning adds `rho0 g dp` to the ghost node's
/// pressure, so `p_k = rho0 g (H + dp/2)`, up to the corrected interpolation's error on a field
/// that is not linear: it is exact for linear fields, so the error is at most
/// `1/2 max|rho''| (2h)^2` in density (every stencil point lies within `2h`), i.e.
/// `1/2 rho0 (k^2 / gamma) (1 - 1/gamma) (2h)^2 c0^2 = 0.65 Pa` in pressure here
/// (`k = rho0 g / B`); measured 6.2e-3 Pa. Without the cloned term the error would be
/// `rho0 g dp = 98 Pa`.
#[test]
fn pressure_clone_gives_the_hydrostatic_wall_pressure() {
    let dp = 0.01;
    let (g, depth, gamma, c0) = (9.81, 0.3, 7.0, 20.0);
    let b = RHO0 * c0 * c0 / gamma;
    let rho_of_p = |p: f64| RHO0 * (1.0 + p / b).powf(1.0 / gamma);
    let cloud = half_space::<DVec2>(20, dp, |x| rho_of_p(RHO0 * g * (depth - x.y)), |_| DVec2::ZERO);
    let kernel = KernelFn::<WendlandC2, DVec2>::new(cloud.h);
    let mut mdbc = Mdbc::new(RHO0, MdbcVelocity::NoSlip);
    mdbc.clone = Some(PressureClone::new(b, gamma, dp));
    let far = DVec2::new(10.0, -10.0);
    let pos = [DVec2::new(0.0, -0.5 * dp), far];
    let normal = [DVec2::new(0.0, dp), DVec2::new(0.0, dp)];
    let (mut rho, mut vel, mut weight) = ([0.0; 2], [DVec2::ONE; 2], [0.5; 2]);
    mdbc.prepare(
        &kernel,
        WallView {
            pos: &pos,
            normal: &normal,
            wall_vel: &[DVec2::ZERO; 2],
            rho: &mut rho,
            vel: &mut vel,
            wall_acc: &[DVec2::ZERO; 2],
            gravity: DVec2::new(0.0, -g),
            weight: &mut weight,
        },
        &cloud,
    );
    let p_k = b * ((rho[0] / RHO0).powf(gamma) - 1.0);
    let want = RHO0 * g * (depth + 0.5 * dp);
    let k = RHO0 * g / b;
    let bound = 0.5 * RHO0 * (k * k / gamma) * (1.0 - 1.0 / gamma) * (2.0 * cloud.h).powi(2) * c0 * c0;
    assert!(
        (p_k - want).abs() <= bound,
        "p_k = {p_k}, want {want} within {bound}"
    );
    assert_eq!(weight[0], 1.0);
    // no fluid near the ghost node: switched off, rho0, the wall's velocity
    assert_eq!((rho[1], vel[1], weight[1]), (RHO0, DVec2::ZERO, 0.0));
    // the condition number of a full stencil is modest; a ghost node at the fluid's edge, with
    // fluid on one side only, is worse conditioned than one inside
    let inside = sample_ghost(&kernel, DVec2::new(0.0, 0.1), Some(dp), &cloud).unwrap();
    let edge = sample_ghost(&kernel, DVec2::new(0.0, -0.012), Some(dp), &cloud).unwrap();
    assert!(inside.condition < 50.0, "{}", inside.condition);
    assert!(
        edge.condition > inside.condition,
        "{} vs {}",
        edge.condition,
        inside.condition
    );
}

/// The push: only for a first-layer wall particle close to an approaching fluid particle, and by
/// `(2.5 - 2 max(d_n/N, 0.25))` times the approach speed.
#[test]
fn no_penetration_push_rules() {
    let dp = 0.01;
    let n_k = DVec2::new(0.0, dp); // first layer: N = dp
                                   // a fluid particle at (x, z) dp with velocity v, against the wall particle at the origin
    let push = |x: f64, z: f64, v: DVec2, n_k: DVec2, v_wall: DVec2| {
        no_penetration_push(dp, DVec2::new(x, z) * dp, v, DVec2::ZERO, n_k, v_wall)
    };
    let (down, rest) = (DVec2::new(0.0, -1.0), DVec2::ZERO);
    // 0.5 dp above, moving down at 1 m/s: ratio 0.5, factor 1.5, push +1.5 m/s up
    let p = push(0.0, 0.5, DVec2::new(0.2, -1.0), n_k, rest).unwrap();
    assert!((p - DVec2::new(0.0, 1.5)).length() < 1e-12, "{p}");
    // closer than N/4: the factor stops at 2.0
    let p = push(0.0, 0.1, down, n_k, rest).unwrap();
    assert!((p - DVec2::new(0.0, 2.0)).length() < 1e-12, "{p}");
    // moving away, too far along the normal, too far away, or behind a second layer: no push
    assert!(push(0.0, 0.5, -down, n_k, rest).is_none());
    assert!(push(0.0, 0.8, down, n_k, rest).is_none());
    assert!(push(1.2, 0.5, down, n_k, rest).is_none());
    assert!(push(0.0, 0.5, down, 3.0 * n_k, rest).is_none());
    // relative to a moving wall: a wall rising at 2 m/s meets a particle falling at 1 m/s
    let p = push(0.0, 0.5, down, n_k, DVec2::new(0.0, 2.0)).unwrap();
    assert!((p - DVec2::new(0.0, 4.5)).length() < 1e-12, "{p}");
}

/// The wall's acceleration in pressure cloning: a floor accelerating upward at `a` feels the
/// effective gravity `g + a`, so its pressure exceeds the one at rest by `rho0 a dp` (ghost node
/// `dp` above the wall particle, `(g - a_k) . (x_k - x_g)`); an acceleration along the floor
/// changes nothing. Exact up to the Tait equation's round trip (1e-9 of `p_k` asserted).
#[test]
fn pressure_clone_adds_the_wall_acceleration() {
    let dp = 0.01;
    let (g, gamma, c0) = (9.81, 7.0, 20.0);
    let b = RHO0 * c0 * c0 / gamma;
    let cloud = half_space::<DVec2>(12, dp, |_| 1001.0, |_| DVec2::ZERO);
    let kernel = KernelFn::<WendlandC2, DVec2>::new(cloud.h);
    let mut mdbc = Mdbc::new(RHO0, MdbcVelocity::FreeSlip);
    mdbc.clone = Some(PressureClone::new(b, gamma, dp));
    let p_wall = |acc: DVec2| {
        let (mut rho, mut vel, mut weight) = ([0.0], [DVec2::ZERO], [0.0]);
        mdbc.prepare(
            &kernel,
            WallView {
                pos: &[DVec2::new(0.0, -0.5 * dp)],
                normal: &[DVec2::new(0.0, dp)],
                wall_vel: &[DVec2::ZERO],
                rho: &mut rho,
                vel: &mut vel,
                wall_acc: &[acc],
                gravity: DVec2::new(0.0, -g),
                weight: &mut weight,
            },
            &cloud,
        );
        b * ((rho[0] / RHO0).powf(gamma) - 1.0)
    };
    let (rest, up, along) = (
        p_wall(DVec2::ZERO),
        p_wall(DVec2::new(0.0, 2.0)),
        p_wall(DVec2::new(3.0, 0.0)),
    );
    assert!((up - rest - RHO0 * 2.0 * dp).abs() <= 1e-9 * up, "{up} - {rest}");
    assert!((along - rest).abs() <= 1e-9 * rest, "{along} vs {rest}");
    assert!(
        rest > RHO0 * g * dp,
        "the ghost's own pressure (rho = 1001) comes on top: {rest}"
    );
}
