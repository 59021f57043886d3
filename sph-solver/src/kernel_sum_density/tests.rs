//! The kernel sums of a frame, taken in blocks, against the one-point query they replace: the
//! same bits for every particle, with walls (weighted), in 2D and 3D, with every kernel, and on
//! a periodic grid (where the blocks take the periodic query's neighbours).

use crate::case::{parse_case, Setup};
use crate::dispatch::{fluid_of, params_of, walls_of};
use crate::viscosity::Artificial;
use crate::Solver;
use glam::{DVec2, DVec3};
use sph_boundary::{Dbc, Walls};
use sph_ddt::NoDiffusion;
use sph_kernels::{with_kernel, BuiltinKernel, Real, Vector};

/// A dam break in a tank, `dimension` 2 or 3.
fn dam_break(dimension: usize) -> Setup {
    let text = if dimension == 2 {
        r#"(dimension: 2, dp: 0.05, sound_speed: CoefSound(coef: 20.0),
            time: (end: 1.0, output_interval: 1.0),
            geometry: (fluid: [(min: [0.0, 0.0], max: [0.4, 0.6], hydrostatic: true)],
                       tanks: [(min: [0.0, 0.0], max: [1.2, 0.8], layers: 3)]))"#
    } else {
        r#"(dimension: 3, dp: 0.05, sound_speed: CoefSound(coef: 20.0),
            gravity: [0.0, 0.0, -9.81],
            time: (end: 1.0, output_interval: 1.0),
            geometry: (fluid: [(min: [0.0, 0.0, 0.0], max: [0.3, 0.3, 0.4], hydrostatic: true)],
                       tanks: [(min: [0.0, 0.0, 0.0], max: [0.8, 0.3, 0.5], layers: 3)]))"#
    };
    parse_case(text, "dam.ron", "dam").expect("the test case parses")
}

/// `kernel_sum_densities` against `kernel_sum_density_at` at every particle, after `steps`
/// steps of the case with `kernel` (the particles off their lattice), and with every third wall
/// particle's weight 0.5 and every fifth 0 (mDBC's weights).
fn blocks_match_points<V: Vector>(
    s: &Setup,
    kernel: BuiltinKernel,
    steps: usize,
    periodic: &[(usize, f64, f64)],
) {
    let g: Vec<f64> = s.gravity().to_vec();
    let mut solver = Solver::<V, NoDiffusion, Walls<V::Real>, Artificial<V::Real>>::new(
        params_of(s),
        kernel,
        NoDiffusion,
        Walls::Dbc(Dbc {
            rho0: V::Real::from_f64(s.case().rho0),
        }),
        Artificial {
            alpha: V::Real::from_f64(0.02),
            h: V::Real::from_f64(s.h()),
        },
        V::from_f64_slice(&g),
        fluid_of(s),
        walls_of(s),
    )
    .expect("the solver builds");
    if !periodic.is_empty() {
        solver.core_mut().set_periodic(periodic).expect("the periods fit");
    }
    for _ in 0..steps {
        solver.step().expect("the test case steps");
    }
    let core = solver.core_mut();
    for (k, w) in core.walls.weight.iter_mut().enumerate() {
        if k % 5 == 0 {
            *w = V::Real::ZERO;
        } else if k % 3 == 0 {
            *w = V::Real::from_f64(0.5);
        }
    }
    let core = solver.core();
    let any = *solver.kernel();
    let blocks = with_kernel!(&any, k => core.kernel_sum_densities(k));
    let n = core.fluid.n_active;
    let points: Vec<_> = core.fluid.pos[..n]
        .iter()
        .chain(core.wall_pos())
        .copied()
        .collect();
    assert_eq!(blocks.len(), points.len());
    assert!(
        core.wall_pos().len() > 100 || !periodic.is_empty(),
        "walls in the sums"
    );
    for (i, &x) in points.iter().enumerate() {
        let one = with_kernel!(&any, k => core.kernel_sum_density_at(k, x)).to_f64();
        assert_eq!(
            blocks[i].to_bits(),
            one.to_bits(),
            "{kernel:?}: particle {i}: {} against {one}",
            blocks[i]
        );
        assert!(one > 0.0);
    }
}

#[test]
fn kernel_sums_in_blocks_are_the_one_point_sums_2d() {
    let s = dam_break(2);
    for kernel in BuiltinKernel::ALL {
        blocks_match_points::<DVec2>(&s, kernel, 20, &[]);
    }
    blocks_match_points::<glam::Vec2>(&s, BuiltinKernel::WendlandC2, 20, &[]);
}

#[test]
fn kernel_sums_in_blocks_are_the_one_point_sums_3d() {
    let s = dam_break(3);
    blocks_match_points::<DVec3>(&s, BuiltinKernel::WendlandC2, 10, &[]);
}

#[test]
fn kernel_sums_in_blocks_are_the_one_point_sums_periodic() {
    let text = r#"(dimension: 2, dp: 0.05, sound_speed: C0(10.0), gravity: [0.0, 0.0],
        time: (end: 1.0, output_interval: 1.0),
        periodic: [(axis: 0, min: 0.0, max: 1.0), (axis: 1, min: 0.0, max: 1.0)],
        geometry: (fluid: [(min: [0.0, 0.0], max: [1.0, 1.0], taylor_green: 1.0)]))"#;
    let s = parse_case(text, "tg.ron", "tg").expect("the test case parses");
    blocks_match_points::<DVec2>(&s, BuiltinKernel::WendlandC2, 20, &[(0, 0.0, 1.0), (1, 0.0, 1.0)]);
}
