//! Times one density diffusion scheme against another on the same case, in one process, in
//! alternating blocks of steps: the two solvers run one after the other every few tens of
//! milliseconds, so a disturbance on a shared machine (another tenant, a frequency change) falls
//! on both and cancels in the ratio of each round, where timing separate processes one after the
//! other lets it fall on one of them.
//!
//! ```text
//! cargo build --release -p sph-solver --example step_time_paired
//! target/release/examples/step_time_paired cases/dambreak2d_coarse.ron None Fourtakas 200 10
//! ```
//! Arguments: the case, the base scheme, the scheme compared (each `NAME` or `NAME:DELTA`), the number of rounds and the steps
//! per block. Each round runs four blocks in the order base, other, other, base (a trend within
//! the round, such as the flow speeding up, cancels to first order), and its ratio is the other
//! scheme's two blocks over the base's. Both solvers start from the case's initial state, are
//! warmed by 25 steps first, and advance step by step together, so each round compares the same
//! stage of the flow. One rayon thread (a fifth argument gives another number). Printed: every
//! round's ratio, then their median, quartiles and mean, the total time of each scheme, and the
//! pairs within the support `2h` of each solver's last state (the work of a step grows with them).
//! A seventh argument, a second case file, gives the compared scheme that case instead (the same
//! case with other walls, for instance, to time mDBC against DBC).
//! docs/performance.md gives the runs.

use sph_solver::case::{DdtScheme, DdtSettings};
use sph_solver::{build_simulation, load_case, parse_case};
use std::process::ExitCode;
use std::time::Instant;

/// `NAME` or `NAME:DELTA`: a scheme, and a `delta` other than its default.
fn scheme_named(spec: &str) -> Option<DdtSettings> {
    let (name, delta) = match spec.split_once(':') {
        Some((name, delta)) => (name, Some(delta.parse::<f64>().ok()?)),
        None => (spec, None),
    };
    let scheme = DdtScheme::ALL
        .into_iter()
        .find(|s| format!("{s:?}").eq_ignore_ascii_case(name))?;
    Some(DdtSettings {
        scheme,
        delta,
        ..DdtSettings::default()
    })
}

/// The value at fraction `q` of the sorted `v` (linear between neighbours).
fn quantile(v: &[f64], q: f64) -> f64 {
    let x = q * (v.len() - 1) as f64;
    let (i, f) = (x.floor() as usize, x - x.floor());
    if i + 1 < v.len() {
        v[i] * (1.0 - f) + v[i + 1] * f
    } else {
        v[i]
    }
}

/// Fluid-fluid and fluid-wall pairs closer than `support` in a snapshot (brute force, once at
/// the end: the work a step does grows with them).
fn pairs_within(snap: &sph_solver::Snapshot, support: f64) -> (usize, usize) {
    let fluid: Vec<usize> = (0..snap.kind.len())
        .filter(|&i| snap.kind[i] == sph_solver::KIND_FLUID)
        .collect();
    let (mut fluid_pairs, mut wall_pairs) = (0, 0);
    for &a in &fluid {
        for b in 0..snap.pos.len() {
            if a == b || (snap.kind[b] == sph_solver::KIND_FLUID && b < a) {
                continue;
            }
            let r2: f64 = (0..3).map(|k| (snap.pos[a][k] - snap.pos[b][k]).powi(2)).sum();
            if r2 < support * support {
                if snap.kind[b] == sph_solver::KIND_FLUID {
                    fluid_pairs += 1;
                } else {
                    wall_pairs += 1;
                }
            }
        }
    }
    (fluid_pairs, wall_pairs)
}

fn run(args: &[String]) -> Result<(), String> {
    if args.len() < 6 {
        return Err(
            "usage: step_time_paired CASE BASE_SCHEME SCHEME ROUNDS STEPS_PER_BLOCK [THREADS [OTHER_CASE]]"
                .into(),
        );
    }
    let base = scheme_named(&args[2]).ok_or(format!("unknown scheme {:?}", args[2]))?;
    let other = scheme_named(&args[3]).ok_or(format!("unknown scheme {:?}", args[3]))?;
    let number = |i: usize, what: &str| {
        args[i].parse::<usize>().ok().filter(|&n| n > 0).ok_or(format!(
            "{what} must be a positive whole number, got {:?}",
            args[i]
        ))
    };
    let rounds = number(4, "ROUNDS")?;
    let block = number(5, "STEPS_PER_BLOCK")?;
    let threads = if args.len() > 6 { number(6, "THREADS")? } else { 1 };
    let other_case = args.get(7).unwrap_or(&args[1]);
    let with_scheme = |path: &String, ddt: DdtSettings| -> Result<_, String> {
        let setup = load_case(std::path::Path::new(path)).map_err(|e| e.to_string())?;
        let mut case = setup.case().clone();
        case.ddt = ddt;
        let text = ron::to_string(&case).map_err(|e| e.to_string())?;
        parse_case(&text, path, &case.name).map_err(|e| e.to_string())
    };
    let (setup_base, setup_other) = (with_scheme(&args[1], base)?, with_scheme(other_case, other)?);
    let (base, other) = (&args[2], &args[3]);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| e.to_string())?;
    pool.install(|| -> Result<(), String> {
        let mut sims = [
            build_simulation(&setup_base).map_err(|e| e.to_string())?,
            build_simulation(&setup_other).map_err(|e| e.to_string())?,
        ];
        for sim in &mut sims {
            for _ in 0..25 {
                sim.step().map_err(|e| e.to_string())?;
            }
        }
        let mut time_block = |i: usize| -> Result<f64, String> {
            let start = Instant::now();
            for _ in 0..block {
                sims[i].step().map_err(|e| e.to_string())?;
            }
            Ok(start.elapsed().as_secs_f64())
        };
        let mut ratios = Vec::with_capacity(rounds);
        let (mut total_base, mut total_other) = (0.0, 0.0);
        for round in 0..rounds {
            let b1 = time_block(0)?;
            let o1 = time_block(1)?;
            let o2 = time_block(1)?;
            let b2 = time_block(0)?;
            total_base += b1 + b2;
            total_other += o1 + o2;
            let ratio = (o1 + o2) / (b1 + b2);
            println!(
                "round {round} base {:.3} ms/step {other} {:.3} ms/step ratio {ratio:.4}",
                (b1 + b2) / (2 * block) as f64 * 1e3,
                (o1 + o2) / (2 * block) as f64 * 1e3
            );
            ratios.push(ratio);
        }
        let mean = ratios.iter().sum::<f64>() / rounds as f64;
        ratios.sort_by(f64::total_cmp);
        let steps = (2 * block * rounds) as f64;
        println!(
            "{other} / {base}: median {:.4}, quartiles {:.4} {:.4}, mean {mean:.4}, \
             total time ratio {:.4} ({rounds} rounds of 2 x {block} steps each, {threads} thread(s); \
             {base} {:.3} ms/step, {other} {:.3} ms/step; t = {:.4} s and {:.4} s)",
            quantile(&ratios, 0.5),
            quantile(&ratios, 0.25),
            quantile(&ratios, 0.75),
            total_other / total_base,
            total_base / steps * 1e3,
            total_other / steps * 1e3,
            sims[0].time(),
            sims[1].time(),
        );
        for (name, sim, setup) in [(base, &sims[0], &setup_base), (other, &sims[1], &setup_other)] {
            let (ff, fw) = pairs_within(&sim.snapshot(), 2.0 * setup.h());
            println!("{name} at the end: {ff} fluid-fluid and {fw} fluid-wall pairs within 2h");
        }
        Ok(())
    })
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(2)
        }
    }
}
