//! `sph bench`: the 2D dam break and a 3D dam break of a million fluid particles, each run a few
//! times as `sph run` runs it, alternated with a baseline binary where one is given (this
//! machine's timings drift by 10-15 % between runs, so only runs alternated in one sitting are
//! compared). This build runs each in double and in single precision (the baseline as it runs
//! the case: in double, and without `--precision`, which a build before it does not know).
//! Prints fluid particle-steps per second, peak bytes per particle and each ratio against the
//! baseline, as markdown.

mod child;

use super::fail;
use crate::choices::PrecisionChoice;
use child::{run_once, Measured};
use sph_solver::case::Precision;
use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `sph bench`.
#[derive(clap::Args)]
pub struct BenchArgs {
    /// Another `sph` binary (a build of an earlier commit) run in turn with this one.
    #[arg(long)]
    baseline: Option<PathBuf>,
    /// Runs of each benchmark by each binary.
    #[arg(long, default_value_t = 3)]
    rounds: usize,
    /// Threads of each run (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// The folder of the bundled cases.
    #[arg(long, default_value = "cases")]
    cases: PathBuf,
    /// Only the benchmark of this name (`dambreak2d` or `dambreak3d_1m`).
    #[arg(long)]
    only: Option<String>,
    /// End time of every benchmark's run instead of its own (s), for a quick look.
    #[arg(long)]
    end: Option<f64>,
    /// Only this precision of this build (default: both).
    #[arg(long)]
    precision: Option<PrecisionChoice>,
}

/// A binary that is run, and the precision it is asked for (`None`: the case's, double).
struct Runner {
    label: &'static str,
    exe: PathBuf,
    precision: Option<&'static str>,
}

/// One benchmark: a bundled case, the changes to its text, its end time.
struct Bench {
    name: &'static str,
    file: &'static str,
    changes: &'static [(&'static str, &'static str)],
    end: f64,
}

/// The 2D dam break as bundled (20 000 fluid particles, Fourtakas, DBC, symplectic, Wendland C2)
/// to 0.03 s (about 940 steps); the 3D dam break at dp = 0.005 m (1 024 000 fluid and 571 308
/// wall particles) to 0.0002 s (8 steps). Each writes its first and last frame only.
const BENCHES: [Bench; 2] = [
    Bench {
        name: "dambreak2d",
        file: "dambreak2d.ron",
        changes: &[("output_interval: 0.02", "output_interval: 1000.0")],
        end: 0.03,
    },
    Bench {
        name: "dambreak3d_1m",
        file: "dambreak3d.ron",
        changes: &[
            ("dp: 0.04", "dp: 0.005"),
            ("output_interval: 0.05", "output_interval: 1000.0"),
        ],
        end: 0.0002,
    },
];

/// Runs the benchmarks and prints their table.
pub fn bench(args: BenchArgs) -> ExitCode {
    match run_benches(&args) {
        Ok(report) => {
            print!("{report}");
            ExitCode::SUCCESS
        }
        Err(e) => fail(&e),
    }
}

fn run_benches(args: &BenchArgs) -> Result<String, String> {
    if args.rounds == 0 {
        return Err("--rounds 0: give at least one round".into());
    }
    if let Some(e) = args.end.filter(|e| !(e.is_finite() && *e > 0.0)) {
        return Err(format!("--end {e}: must be a positive time in seconds"));
    }
    let this = std::env::current_exe().map_err(|e| format!("finding this program: {e}"))?;
    let mut binaries = Vec::new();
    if let Some(b) = &args.baseline {
        if !b.is_file() {
            return Err(format!("--baseline {}: no such file", b.display()));
        }
        binaries.push(Runner {
            label: "baseline",
            exe: b.clone(),
            precision: None,
        });
    }
    for (p, label, flag) in [
        (Precision::Double, "this build, double", "double"),
        (Precision::Single, "this build, single", "single"),
    ] {
        if args.precision.map_or(true, |c| c.0 == p) {
            binaries.push(Runner {
                label,
                exe: this.clone(),
                precision: Some(flag),
            });
        }
    }
    let benches: Vec<&Bench> = BENCHES
        .iter()
        .filter(|b| args.only.as_deref().map_or(true, |o| o == b.name))
        .collect();
    if benches.is_empty() {
        return Err(format!(
            "--only {}: the benchmarks are dambreak2d and dambreak3d_1m",
            args.only.as_deref().unwrap_or("")
        ));
    }
    let work = std::env::temp_dir().join(format!("sph-bench-{}", std::process::id()));
    std::fs::create_dir_all(&work).map_err(|e| format!("{}: {e}", work.display()))?;
    let result = measure_all(args, &benches, &binaries, &work);
    let _ = std::fs::remove_dir_all(&work);
    let measured = result?;
    Ok(render(args, &benches, &binaries, &measured))
}

/// `measured[bench][binary]`: the runs, alternated binary by binary within each round.
fn measure_all(
    args: &BenchArgs,
    benches: &[&Bench],
    binaries: &[Runner],
    work: &Path,
) -> Result<Vec<Vec<Vec<Measured>>>, String> {
    let mut all = Vec::new();
    for b in benches {
        let case = write_case(args, b, work)?;
        let mut runs = vec![Vec::new(); binaries.len()];
        for round in 0..args.rounds {
            for (i, r) in binaries.iter().enumerate() {
                let out = work.join(format!("{}-{round}-{i}", b.name));
                eprintln!("{} round {}/{}: {}", b.name, round + 1, args.rounds, r.label);
                let m = run_once(&r.exe, &case, &out, args.threads, r.precision);
                let _ = std::fs::remove_dir_all(&out);
                runs[i].push(m?);
            }
        }
        all.push(runs);
    }
    Ok(all)
}

/// The benchmark's case file in `work`: the bundled text with its changes and end time.
fn write_case(args: &BenchArgs, b: &Bench, work: &Path) -> Result<PathBuf, String> {
    let path = args.cases.join(b.file);
    let mut text = std::fs::read_to_string(&path).map_err(|e| {
        format!(
            "{}: {e} (give the bundled cases' folder with --cases)",
            path.display()
        )
    })?;
    let end_field = text
        .split_once("time: (end: ")
        .and_then(|(_, rest)| rest.split_once(','))
        .map(|(end, _)| format!("time: (end: {end},"))
        .ok_or_else(|| format!("{}: no `time: (end: ...,` to change", path.display()))?;
    let end = args.end.unwrap_or(b.end);
    let mut changes: Vec<(String, String)> = vec![(end_field, format!("time: (end: {end:?},"))];
    changes.extend(b.changes.iter().map(|(f, t)| (f.to_string(), t.to_string())));
    for (from, to) in &changes {
        if !text.contains(from.as_str()) {
            return Err(format!("{}: no `{from}` to change", path.display()));
        }
        text = text.replacen(from.as_str(), to, 1);
    }
    let case = work.join(b.file);
    std::fs::write(&case, text).map_err(|e| format!("{}: {e}", case.display()))?;
    Ok(case)
}

/// Minimum, median (the upper middle value for an even count) and maximum.
fn spread(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[0], v[v.len() / 2], v[v.len() - 1])
}

fn render(
    args: &BenchArgs,
    benches: &[&Bench],
    binaries: &[Runner],
    measured: &[Vec<Vec<Measured>>],
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "SIMD: {}; threads: {}; {} rounds, alternated",
        sph_solver::Isa::current().name(),
        args.threads.map_or("all cores".to_string(), |t| t.to_string()),
        args.rounds
    );
    for (b, runs) in benches.iter().zip(measured) {
        let first = &runs[0][0];
        let _ = writeln!(
            s,
            "\n## {} ({} particles, {} steps a run)\n",
            b.name, first.particles, first.steps
        );
        let _ = writeln!(
            s,
            "| binary | fluid particle-steps/s: min | median | max | peak bytes a particle |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|");
        let mut medians = Vec::new();
        for (runner, r) in binaries.iter().zip(runs) {
            let (lo, mid, hi) = spread(r.iter().map(|m| m.rate).collect());
            medians.push((lo, mid));
            let peak = r
                .iter()
                .filter_map(|m| m.peak_bytes)
                .max()
                .map_or("not measured".to_string(), |p| {
                    format!("{:.0}", p as f64 / first.particles as f64)
                });
            let _ = writeln!(
                s,
                "| {} ({}) | {lo:.4e} | {mid:.4e} | {hi:.4e} | {peak} |",
                runner.label,
                runner.exe.display()
            );
        }
        if args.baseline.is_some() {
            let (base_lo, base_mid) = medians[0];
            for (runner, &(lo, mid)) in binaries.iter().zip(&medians).skip(1) {
                let _ = writeln!(
                    s,
                    "\n{} against the baseline: {:.3}x (medians), {:.3}x (minimums)",
                    runner.label,
                    mid / base_mid,
                    lo / base_lo
                );
            }
        }
    }
    s
}
