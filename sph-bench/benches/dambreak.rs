//! Throughput of one solver time step on the 2D dam break (`cases/dambreak2d.ron`: dp = 0.01 m,
//! a 1 m x 2 m column of 20,000 fluid particles, plus the tank's wall particles).
//!
//! Each benchmark builds the simulation from the case text, advances it 50 steps to get past the
//! start, and then measures `Simulation::step()`, one variable time step (neighbour search, force
//! evaluations, integration). The state is kept across iterations: the dam break simply keeps
//! going, which for the few hundred steps measured here changes little. Throughput is the number
//! of active fluid particles per step, so criterion reports fluid particle-steps per second.
//!
//! Benchmarks:
//! - `dambreak2d/symplectic`: the case as is (symplectic integrator, two force evaluations per step);
//! - `dambreak2d/verlet`: `integrator: Verlet` (one force evaluation per step);
//! - `dambreak2d/ddt_none`: symplectic without density diffusion (`ddt: (scheme: None, ...)`);
//! - `dambreak2d/ddt_molteni`, `ddt_fourtakas_full`, `ddt_ferrari`, `ddt_antuono`, `ddt_green`:
//!   symplectic with each other density diffusion scheme (the case's own is Fourtakas), for the
//!   cost of each scheme relative to `ddt_none`, measured in one run;
//! - `dambreak2d/mdbc`: the case with mDBC walls instead of DBC (relative to `symplectic`).
//!
//! Each step runs on a rayon worker (`rayon::scope`), as `sph run` drives the solver.
//!
//! Run with `cargo bench -p sph-bench --bench dambreak`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use sph_bench::{bundled_case, variant};
use sph_solver::{build_simulation, parse_case};

/// Steps taken before measuring, to get past the first (start-up) steps.
const WARM_STEPS: usize = 50;

fn bench_dambreak(c: &mut Criterion) {
    let path = bundled_case("dambreak2d.ron");
    let src =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let file = path.display().to_string();
    let variants = [
        ("symplectic", src.clone()),
        (
            "verlet",
            variant(&src, "integrator: Symplectic", "integrator: Verlet"),
        ),
        (
            "ddt_none",
            variant(
                &src,
                "ddt: (scheme: Fourtakas, delta: 0.1)",
                "ddt: (scheme: None, delta: 0.1)",
            ),
        ),
        (
            "ddt_molteni",
            variant(
                &src,
                "ddt: (scheme: Fourtakas, delta: 0.1)",
                "ddt: (scheme: Molteni, delta: 0.1)",
            ),
        ),
        (
            "ddt_fourtakas_full",
            variant(
                &src,
                "ddt: (scheme: Fourtakas, delta: 0.1)",
                "ddt: (scheme: FourtakasFull, delta: 0.1)",
            ),
        ),
        (
            "ddt_ferrari",
            variant(
                &src,
                "ddt: (scheme: Fourtakas, delta: 0.1)",
                "ddt: (scheme: Ferrari)",
            ),
        ),
        (
            "ddt_antuono",
            variant(
                &src,
                "ddt: (scheme: Fourtakas, delta: 0.1)",
                "ddt: (scheme: Antuono, delta: 0.1)",
            ),
        ),
        (
            "ddt_green",
            variant(
                &src,
                "ddt: (scheme: Fourtakas, delta: 0.1)",
                "ddt: (scheme: Green)",
            ),
        ),
        (
            "mdbc",
            variant(&src, "boundary: Dbc", "boundary: Mdbc(velocity: Wall)"),
        ),
    ];

    let mut group = c.benchmark_group("dambreak2d");
    group.sample_size(10);
    group.warm_up_time(Duration::from_secs(3));
    group.measurement_time(Duration::from_secs(10));
    for (id, text) in &variants {
        let setup = parse_case(text, &file, "dambreak2d")
            .unwrap_or_else(|e| panic!("dambreak2d/{id}: the case does not parse: {e}"));
        let mut sim = build_simulation(&setup)
            .unwrap_or_else(|e| panic!("dambreak2d/{id}: the simulation cannot be built: {e}"));
        for i in 0..WARM_STEPS {
            sim.step()
                .unwrap_or_else(|e| panic!("dambreak2d/{id}: warm-up step {i} failed: {e}"));
        }
        eprintln!(
            "dambreak2d/{id}: {} ({} fluid particles, t = {:.4e} s after {WARM_STEPS} steps)",
            sim.describe(),
            sim.active_fluid(),
            sim.time()
        );
        group.throughput(Throughput::Elements(sim.active_fluid() as u64));
        group.bench_function(*id, |b| {
            b.iter(|| {
                black_box(rayon::scope(|_| {
                    sim.step()
                        .unwrap_or_else(|e| panic!("dambreak2d/{id}: step failed: {e}"))
                }))
            })
        });
        eprintln!(
            "dambreak2d/{id}: t = {:.4e} s, max speed {:.3} m/s after measuring",
            sim.time(),
            sim.diagnostics().max_speed
        );
    }
    group.finish();
}

criterion_group!(benches, bench_dambreak);
criterion_main!(benches);
