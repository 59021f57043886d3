//! One timed run of a `sph` binary as a child process: its speed as the run reports it and its
//! peak resident memory.

use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};

/// What one run of `sph run` measured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// Fluid and wall particles (`running NAME (F fluid, W wall particles)`).
    pub particles: u64,
    /// Steps taken.
    pub steps: u64,
    /// Fluid particle-steps per second over the run loop, as the run reports it.
    pub rate: f64,
    /// Peak resident memory of the child (bytes), where the platform reports it (Linux).
    pub peak_bytes: Option<u64>,
}

/// Runs `exe run CASE --out OUT --quiet [--threads N]` and reads what its last lines say.
pub fn run_once(
    exe: &Path,
    case: &Path,
    out: &Path,
    threads: Option<usize>,
    precision: Option<&str>,
) -> Result<Measured, String> {
    let mut cmd = Command::new(exe);
    cmd.arg("run").arg(case).arg("--out").arg(out).arg("--quiet");
    if let Some(p) = precision {
        cmd.arg("--precision").arg(p);
    }
    if let Some(t) = threads {
        cmd.arg("--threads").arg(t.to_string());
    }
    let mut child = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("{}: {e}", exe.display()))?;
    let mut text = String::new();
    if let Some(mut err) = child.stderr.take() {
        err.read_to_string(&mut text)
            .map_err(|e| format!("{}: reading its output: {e}", exe.display()))?;
    }
    let (ok, peak_bytes) = wait(child)?;
    if !ok {
        return Err(format!(
            "{} run {} failed:\n{text}",
            exe.display(),
            case.display()
        ));
    }
    parse(&text)
        .ok_or_else(|| format!("{}: no run summary in its output:\n{text}", exe.display()))
        .map(|(particles, steps, rate)| Measured {
            particles,
            steps,
            rate,
            peak_bytes,
        })
}

/// The particle count, steps and rate of a run's output: `running NAME (F fluid, W wall
/// particles) ...` and `finished at t = T s after N steps in S s (R particle-steps/s); ...`.
pub fn parse(text: &str) -> Option<(u64, u64, f64)> {
    let running = text.lines().find(|l| l.starts_with("running "))?;
    let inside = running.split_once('(')?.1;
    let mut words = inside.split_whitespace();
    let fluid: u64 = words.next()?.parse().ok()?;
    let wall: u64 = words.nth(1)?.parse().ok()?;
    let finished = text.lines().find(|l| l.starts_with("finished at "))?;
    let steps: u64 = finished
        .split_once(" after ")?
        .1
        .split_whitespace()
        .next()?
        .parse()
        .ok()?;
    let rate: f64 = finished
        .split_once(" s (")?
        .1
        .split_whitespace()
        .next()?
        .parse()
        .ok()?;
    Some((fluid + wall, steps, rate))
}

/// Waits for the child: whether it exited with status 0, and its peak resident memory.
#[cfg(target_os = "linux")]
fn wait(child: std::process::Child) -> Result<(bool, Option<u64>), String> {
    let pid = child.id() as libc::pid_t;
    let mut status = 0;
    // SAFETY: `rusage` is plain data that `wait4` fills; `pid` is this process's own child, not
    // yet waited for (the `Child` is dropped without waiting, which does not reap it)
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    drop(child);
    if r != pid {
        return Err(format!(
            "waiting for the run: {}",
            std::io::Error::last_os_error()
        ));
    }
    let ok = libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0;
    // `ru_maxrss` is in KiB on Linux
    Ok((ok, u64::try_from(usage.ru_maxrss).ok().map(|k| k * 1024)))
}

/// Waits for the child; the peak memory is not measured on this platform.
#[cfg(not(target_os = "linux"))]
fn wait(mut child: std::process::Child) -> Result<(bool, Option<u64>), String> {
    let status = child.wait().map_err(|e| format!("waiting for the run: {e}"))?;
    Ok((status.success(), None))
}

#[cfg(test)]
mod tests {
    use super::parse;

    /// The lines `sph run` prints, as in sph-cli/src/command/run.
    #[test]
    fn reads_the_run_summary() {
        let text = "running dambreak3d (1024000 fluid, 571308 wall particles) to t = 0.0001 s into /tmp/o (AVX2+FMA)\n\
                    finished at t = 0.0001 s after 4 steps in 37.8 s (1.084e5 particle-steps/s); 2 outputs in /tmp/o\n";
        assert_eq!(parse(text), Some((1_595_308, 4, 1.084e5)));
        assert_eq!(parse("running x (1 fluid, 2 wall particles)\n"), None);
        assert_eq!(parse(""), None);
    }
}
