//! `sph`: check and run SPH case files.
//!
//! The command line only: arguments (clap), the progress bar (indicatif) and the stop signals
//! (ctrlc). Running and writing a case is `sph-run`'s, drawing `sph-plot`'s, the studies
//! `sph-studies`'.

mod choices;
mod command;
mod limits;
mod progress_bar;
mod signals;
mod threads;

use clap::{Parser, Subcommand};
use command::bench::BenchArgs;
use command::check::CheckArgs;
use command::plot::PlotArgs;
use command::run::RunArgs;
use command::still_water::StillWaterArgs;
use command::tradeoff::TradeoffArgs;
use command::validate::ValidateArgs;
use command::waves::WavesArgs;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "sph",
    version,
    about = "Weakly-compressible SPH for free-surface flows"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a case and print particle counts, h, c0, mass, the first step and the step count.
    Check(CheckArgs),
    /// Run a case to its end time, or continue a run from its checkpoint (--resume DIR).
    ///
    /// The run writes DIR/run.ron (the case and settings) at its start and DIR/checkpoint.bin
    /// every --checkpoint-every seconds of simulated time and when stopped with Ctrl-C; then
    /// `sph run --resume DIR` continues it, ending bitwise identical to an uninterrupted run.
    Run(RunArgs),
    /// Hold still water with every density diffusion scheme and compare them: spurious speeds,
    /// pressure error against rho0 g (H - z), plots and a markdown report (docs/ddt.md).
    StillWater(StillWaterArgs),
    /// Draw columns of a CSV that `sph run` wrote (OUT/probes.csv, OUT/NAME_globals.csv)
    /// against time, as a PNG line plot.
    Plot(PlotArgs),
    /// Run the validation scenes (still water under DBC and mDBC, the dam break, the standing
    /// wave, the sloshing tank, the Taylor-Green vortex, the wave flume: about 40 min on 2
    /// cores) and write the report with its reference values, sources, errors and plots
    /// (docs/validation.md).
    Validate(ValidateArgs),
    /// The speed/accuracy trade study: every DDT scheme x DBC/mDBC x Wendland C2/C4 x two
    /// spacings on still water, the dam break and the wave flume; cost against error, Pareto
    /// plots, docs/tradeoff.md. Runs only what the CSVs in --out lack (about 3 h on 2 cores in all).
    Tradeoff(TradeoffArgs),
    /// The wave flume's gauges window by window, from a run's probes.csv: each gauge's
    /// first-harmonic height and mean level, each gauge pair's incident height and reflection
    /// coefficient (Goda & Suzuki), the period at 6 m; markdown tables on stdout.
    Waves(WavesArgs),
    /// Time the 2D dam break and a 3D dam break of a million fluid particles as `sph run` runs
    /// them, in turn with a baseline binary (--baseline): fluid particle-steps per second, peak
    /// bytes per particle and the ratio, as markdown (docs/performance.md).
    Bench(BenchArgs),
}

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Check(args) => command::check::check(args),
        Command::Run(args) => command::run::run(args),
        Command::StillWater(args) => command::still_water::still_water(args),
        Command::Plot(args) => command::plot::plot(args),
        Command::Validate(args) => command::validate::validate(args),
        Command::Tradeoff(args) => command::tradeoff::tradeoff(args),
        Command::Waves(args) => command::waves::waves(args),
        Command::Bench(args) => command::bench::bench(args),
    }
}
