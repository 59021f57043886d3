//! Particle shifting (`sph-solver/src/shifting.rs`): its sign and its value.
//!
//! Expected (Lind et al. 2012, in DualSPHysics's form): after a step every particle moves by
//! `delta r_a = -A h |v_a| dt grad C_a`, `grad C_a = sum_b (m / rho_b) grad_a W_ab`. A particle
//! pushed towards its upper neighbour has more neighbours above, so `grad C` points up and the
//! shift pulls it back down.
//!
//! Two runs of one step from the same state differ only by the shift (it is applied after the
//! integrator, from the positions, velocities and densities it leaves), so the shift is the
//! difference of their positions; it is checked against `grad C` summed here, independently of
//! the solver, from the run without shifting, with Wendland C2 written out.

use sph_solver::{build_simulation, Snapshot, KIND_FLUID};
use sph_tests::setup;

const DP: f64 = 0.05;

fn stream(shifting: &str) -> sph_solver::Setup {
    let mut s = setup(&format!(
        r#"(
    dimension: 2, dp: {DP}, sound_speed: C0(20.0), gravity: [0.0, 0.0],
    viscosity: Artificial(alpha: 0.0), ddt: (scheme: None),
    time: (end: 0.1, output_interval: 0.1),
    periodic: [(axis: 0, min: 0.0, max: 1.0), (axis: 1, min: 0.0, max: 1.0)],
    geometry: (fluid: [(min: [0.0, 0.0], max: [1.0, 1.0], velocity: [1.0, 0.0])]),
    {shifting}
)"#
    ));
    // the particle nearest the centre, pushed 0.2 dp up towards its upper neighbour
    let k = s
        .particles
        .fluid_pos
        .iter()
        .position(|p| (p[0] - 0.475).abs() < 1e-9 && (p[1] - 0.475).abs() < 1e-9)
        .unwrap();
    s.particles.fluid_pos[k][1] += 0.2 * DP;
    s
}

fn after_one_step(s: &sph_solver::Setup) -> (Snapshot, f64) {
    let mut sim = build_simulation(s).unwrap();
    sim.step().unwrap();
    (sim.snapshot(), sim.diagnostics().dt)
}

fn find(snap: &Snapshot, id: u32) -> usize {
    (0..snap.id.len())
        .find(|&i| snap.id[i] == id && snap.kind[i] == KIND_FLUID)
        .unwrap()
}

#[test]
fn shifting_pulls_a_crowded_particle_back_by_a_h_v_dt_grad_c() {
    let plain = stream("");
    let shifted = stream("shifting: (coefficient: 2.0),");
    let id = plain
        .particles
        .fluid_pos
        .iter()
        .position(|p| (p[0] - 0.475).abs() < 1e-9 && (p[1] - 0.485).abs() < 1e-9)
        .unwrap() as u32;
    let (a, dt) = after_one_step(&plain);
    let (b, dt_b) = after_one_step(&shifted);
    assert_eq!(dt, dt_b, "the first step is the same");
    let (ia, ib) = (find(&a, id), find(&b, id));
    let shift = [b.pos[ib][0] - a.pos[ia][0], b.pos[ib][1] - a.pos[ia][1]];

    // grad C from the run without shifting: Wendland C2 in 2D, h = sqrt(2) dp (CoefH 1),
    // dW/dr = -5 alpha q (1 - q/2)^3 / h, alpha = 7 / (4 pi h^2); the particle is far from the
    // period's ends, so plain differences are the minimum images
    let h = 2f64.sqrt() * DP;
    let alpha = 7.0 / (4.0 * std::f64::consts::PI * h * h);
    let m = 1000.0 * DP * DP;
    let x = a.pos[ia];
    let mut grad_c = [0.0f64; 2];
    for j in 0..a.pos.len() {
        let r = [x[0] - a.pos[j][0], x[1] - a.pos[j][1]];
        let d = (r[0] * r[0] + r[1] * r[1]).sqrt();
        let q = d / h;
        if j == ia || q >= 2.0 {
            continue;
        }
        let dw = -5.0 * alpha * q * (1.0 - q / 2.0).powi(3) / h;
        let vol = m / a.rho[j];
        grad_c[0] += vol * dw * r[0] / d;
        grad_c[1] += vol * dw * r[1] / d;
    }
    let speed = (a.vel[ia][0].powi(2) + a.vel[ia][1].powi(2)).sqrt();
    let want = [
        -2.0 * h * speed * dt * grad_c[0],
        -2.0 * h * speed * dt * grad_c[1],
    ];
    println!("shift {shift:?}, expected {want:?} (grad C = {grad_c:?}, |v| = {speed}, dt = {dt})");
    // the sign: crowded above, pulled down
    assert!(grad_c[1] > 0.0 && shift[1] < 0.0, "{shift:?}");
    // the value, to round-off of the position differences (positions ~0.5 m)
    let scale = want[1].abs();
    for d in 0..2 {
        assert!(
            (shift[d] - want[d]).abs() < 1e-9 * scale.max(1e-300) + 1e-15,
            "component {d}: {shift:?} against {want:?}"
        );
    }
}
