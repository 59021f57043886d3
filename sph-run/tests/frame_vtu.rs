//! An output file streamed from the solver's arrays ([`sph_solver::Simulation::frame`]) is byte
//! for byte the file rendered from a copy of the state ([`sph_solver::Simulation::snapshot`]),
//! in both encodings, in 2D and 3D, with walls (DBC and mDBC) and without; and the globals' kernel
//! sum ratio is the snapshot's; and the first time step's estimate leaves the state as built.

use sph_run::output::render_vtu;
use sph_solver::case::VtuEncoding;
use sph_solver::{build_simulation, parse_case};

fn case(dim: usize, boundary: &str, walls: bool) -> String {
    let (fluid, tank, g) = if dim == 2 {
        (
            "[0.0, 0.0], max: [0.3, 0.3]",
            "[0.0, 0.0], max: [0.8, 0.5]",
            "[0.0, -9.81]",
        )
    } else {
        (
            "[0.0, 0.0, 0.0], max: [0.2, 0.1, 0.2]",
            "[0.0, 0.0, 0.0], max: [0.4, 0.1, 0.3]",
            "[0.0, 0.0, -9.81]",
        )
    };
    let tanks = if walls {
        format!("tanks: [(min: {tank}, layers: 3, open_top: true)],")
    } else {
        String::new()
    };
    format!(
        r#"(
        name: "frame", dimension: {dim}, dp: 0.025, smoothing: CoefH(1.0), rho0: 1000.0,
        sound_speed: C0(20.0), gravity: {g}, kernel: WendlandC2,
        viscosity: Artificial(alpha: 0.02), ddt: (scheme: Fourtakas, delta: 0.1),
        boundary: {boundary}, time: (end: 1.0, output_interval: 0.5, cfl: 0.2),
        geometry: (fluid: [(min: {fluid}, hydrostatic: true)], {tanks}),
    )"#
    )
}

#[test]
fn a_streamed_frame_is_the_snapshot_byte_for_byte() {
    for dim in [2, 3] {
        for (boundary, walls) in [("Dbc", true), ("Mdbc()", true), ("Dbc", false)] {
            let src = case(dim, boundary, walls);
            let setup = parse_case(&src, "frame.ron", "frame").unwrap();
            let mut sim = build_simulation(&setup).unwrap();
            for _ in 0..20 {
                sim.step().unwrap();
            }
            let (frame, snap) = (sim.frame(), sim.snapshot());
            assert_eq!(frame.len(), snap.pos.len());
            assert!(frame.len() > 100, "{dim}D {boundary}: {} particles", frame.len());
            for e in [VtuEncoding::Binary, VtuEncoding::Ascii] {
                let (live, copy) = (render_vtu(&*frame, e), render_vtu(&snap, e));
                assert!(
                    live == copy,
                    "{dim}D {boundary} walls={walls} {e:?}: files differ"
                );
            }
            let ratio = frame.kernel_sum_ratio();
            assert!(ratio.is_some());
            assert_eq!(ratio, snap.kernel_sum_ratio(), "{dim}D {boundary}");
        }
    }
}

/// `sph run` checks the first time step on the solver it then runs, so the estimate (a force
/// evaluation, in which mDBC extrapolates the walls' densities and velocities from the fluid)
/// must leave the state as built: the first frame is that of a fresh build.
#[test]
fn the_first_step_estimate_leaves_the_state_as_built() {
    for dim in [2, 3] {
        for boundary in ["Dbc", "Mdbc()", "Mdbc(velocity: NoSlip)"] {
            let setup = parse_case(&case(dim, boundary, true), "frame.ron", "frame").unwrap();
            let mut sim = build_simulation(&setup).unwrap();
            let built = sim.snapshot();
            let dt = sim.estimate_time_step();
            assert!(dt > 0.0);
            assert!(
                sim.snapshot() == built,
                "{dim}D {boundary}: the estimate changed the state"
            );
            let mut fresh = build_simulation(&setup).unwrap();
            for _ in 0..5 {
                assert_eq!(sim.step().unwrap(), fresh.step().unwrap(), "{dim}D {boundary}");
            }
            assert!(sim.snapshot() == fresh.snapshot(), "{dim}D {boundary}");
        }
    }
}
