//! The subcommands of `sph`, one module each: its arguments and what it does.

pub mod bench;
pub mod check;
pub mod plot;
pub mod run;
pub mod still_water;
pub mod tradeoff;
pub mod validate;
pub mod waves;

use std::process::ExitCode;

/// Says `error: MSG` on stderr; the exit status of a command refused or failed (2).
pub fn fail(msg: &str) -> ExitCode {
    eprintln!("error: {msg}");
    ExitCode::from(2)
}

/// The command line as `prefix` and the arguments after the program's name, without those equal
/// to `left_out`: the command a report quotes as the one that makes its data.
pub fn quoted_command(prefix: &str, left_out: &str) -> String {
    std::env::args()
        .skip(1)
        .filter(|a| a != left_out)
        .fold(String::from(prefix), |acc, a| acc + " " + &a)
}
