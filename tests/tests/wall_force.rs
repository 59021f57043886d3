//! The force probe on a wall group (issue 5 item 4): still water in a tank pushes on the tank
//! with its weight.
//!
//! Expected: at rest the fluid's momentum balance is `sum_b m a_b = M g + F_walls->fluid = 0`
//! (the fluid-fluid terms cancel pairwise), so the force of the fluid on the tank is `F = M g`:
//! `F_y = -M g`, `M` the fluid's mass (kg/m in 2D), and `F_x = 0` by symmetry. The residual
//! motion of the settled water makes `sum_b m a_b` small but not zero: 1 % is allowed.

use sph_solver::build_simulation;
use sph_tests::setup;

fn tank(boundary: &str) -> String {
    format!(
        r#"(
    dimension: 2, dp: 0.02,
    sound_speed: CoefSound(coef: 20.0),
    viscosity: Artificial(alpha: 0.02),
    ddt: (scheme: Fourtakas, delta: 0.1),
    boundary: {boundary},
    time: (end: 1.0, output_interval: 1.0),
    geometry: (
        fluid: [(min: [0.0, 0.0], max: [0.4, 0.2], hydrostatic: true)],
        tanks: [(name: "tank", min: [0.0, 0.0], max: [0.4, 0.3], layers: 3)],
        walls: [(name: "lid", min: [0.5, 0.4], max: [0.6, 0.46])],
    ),
    probes: (interval: 0.1, force: [(name: "F", group: "tank"), (name: "L", group: "lid")]),
)"#
    )
}

#[test]
fn still_water_pushes_on_its_tank_with_its_weight() {
    for boundary in ["Dbc", "Mdbc(velocity: Wall)"] {
        let s = setup(&tank(boundary));
        let probes = s.case.probes.clone().unwrap();
        let weight = s.particles.fluid_pos.len() as f64 * s.mass * 9.81;
        let mut sim = build_simulation(&s).unwrap();
        let mut row = Vec::new();
        let mut worst = 0.0f64;
        let mut next = 0.5;
        while sim.time() < s.case.time.end {
            sim.step().unwrap_or_else(|e| panic!("{boundary}: {e}"));
            if sim.time() >= next {
                next += 0.1;
                sim.sample_probes(&probes, &mut row);
                let f: Vec<f64> = row.iter().map(|v| v.unwrap()).collect();
                // F.x, F.y, L.x, L.y
                assert!(f[0].abs() < 1e-6 * weight, "{boundary}: F_x = {} N/m", f[0]);
                let err = (-f[1] - weight) / weight;
                worst = worst.max(err.abs());
                // the lid, a wall box far from the water, feels nothing
                assert_eq!((f[2], f[3]), (0.0, 0.0), "{boundary}: the lid");
            }
        }
        println!(
            "{boundary}: weight {weight:.3} N/m, force on the tank within {:.3} % of it",
            100.0 * worst
        );
        assert!(
            worst < 0.01,
            "{boundary}: F_y is {:.3} % from -M g",
            100.0 * worst
        );
    }
}

#[test]
fn an_unknown_group_or_a_taken_column_is_named() {
    let text = tank("Dbc");
    let err = |src: String| match sph_solver::parse_case(&src, "f.ron", "f") {
        Err(e) => e.to_string(),
        Ok(_) => panic!("accepted"),
    };
    let e = err(text.replace(r#"group: "lid""#, r#"group: "paddle""#));
    assert!(
        e.contains("probes.force[1].group") && e.contains("`tank`, `lid`"),
        "{e}"
    );
    let e = err(text.replace(r#"(name: "L", "#, r#"(name: "F", "#));
    assert!(
        e.contains("probes.force[1].name") && e.contains("`F.x` is already taken"),
        "{e}"
    );
}
