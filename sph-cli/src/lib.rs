//! # sph-cli
//!
//! The `sph` command's library: checking a case ([`check()`]), running it to its end time
//! ([`run()`]) with a progress bar, the output files: one VTU per output time, a `.pvd` series
//! that ParaView opens, and a CSV of global quantities ([`output`]), and checkpoints with resume
//! ([`checkpoint`], [`resume`], [`runner::resume`]).
#![warn(missing_docs)]

pub mod check;
pub mod checkpoint;
pub mod output;
pub mod plot;
pub mod resume;
pub mod run_folder;
pub mod runner;
pub mod schedule;
pub mod signals;
pub mod study;
pub mod tradeoff;
pub mod validate;

pub use check::{check, check_run, CheckError, CheckReport};
pub use runner::{run, run_simulation, RunError, RunOptions, RunSummary};
