//! Stopping a run from outside: Ctrl-C (SIGINT), SIGTERM and SIGHUP.
//!
//! The first signal asks the run to stop after the step in progress, which writes a checkpoint
//! (`sph run` then continues with `--resume`); a second one exits at once with status 130, so a
//! step that never ends (a hang) can still be left without SIGKILL. The checkpoint written last is
//! whole either way: checkpoints are written atomically.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// The exit status after a second signal (128 + SIGINT, as shells report an interrupted command).
pub const EXIT_AT_ONCE: i32 = 130;

/// Installs the handler: the first signal sets `stop` and says so on stderr; a second exits the
/// process at once. Only one handler can be installed per process.
pub fn install(stop: Arc<AtomicBool>) -> Result<(), String> {
    ctrlc::set_handler(move || {
        if stop.swap(true, Ordering::SeqCst) {
            eprintln!("\nsecond stop signal: exiting at once (the last checkpoint written is kept)");
            std::process::exit(EXIT_AT_ONCE);
        }
        eprintln!(
            "\nstopping after the step in progress and saving a checkpoint; signal again to exit at once"
        );
    })
    .map_err(|e| format!("cannot handle Ctrl-C and SIGTERM: {e}"))
}
