//! Stopping `sph run` from outside: SIGTERM saves a checkpoint like Ctrl-C, and a second signal
//! exits at once, even where no step ends (here: while a large case is still being set up).
#![cfg(unix)]

mod common;
use common::*;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn signal(pid: u32, name: &str) {
    let ok = Command::new("kill")
        .args([&format!("-{name}"), &pid.to_string()])
        .status()
        .unwrap()
        .success();
    assert!(ok, "kill -{name} {pid}");
}

fn wait_for(path: &Path) {
    let start = Instant::now();
    while !path.exists() {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "{} never appeared",
            path.display()
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn sigterm_stops_the_run_with_a_checkpoint_it_can_resume_from() {
    let dir = scratch("sigterm");
    let out = dir.join("d");
    let child = command(
        &dir,
        &["run", "tiny.ron", "--quiet", "--out", s(&out), "--end", "1000"],
    )
    .stdout(Stdio::piped())
    .stderr(Stdio::piped())
    .spawn()
    .unwrap();
    wait_for(&out.join("tiny_0002.vtu"));
    signal(child.id(), "TERM");
    let o = wait_within(child, 30.0, "the run after SIGTERM");
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("interrupted") && err.contains("sph run --resume"),
        "{err}"
    );
    assert!(out.join("checkpoint.bin").is_file());
    // and the run goes on from it
    let err = run_ok(&dir, &["run", "--resume", s(&out), "--quiet", "--end", "0.2"]);
    assert!(err.contains("resuming") && err.contains("finished"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_second_signal_exits_at_once() {
    let dir = scratch("twice");
    // about 2.2 million fluid particles: seconds of setup before the first step
    let big = tiny_with(
        "fluid: [(min: [0.0, 0.0], max: [0.2, 0.24], hydrostatic: true)],\n        tanks: [(min: [0.0, 0.0], max: [0.6, 0.4], layers: 2)],",
        "fluid: [(min: [0.0, 0.0], max: [1.5, 1.5])],",
    )
    .replace("dp: 0.02", "dp: 0.001");
    std::fs::write(dir.join("big.ron"), big).unwrap();
    let out = dir.join("d");
    let child = command(&dir, &["run", "big.ron", "--quiet", "--out", s(&out)])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(300));
    signal(child.id(), "INT");
    std::thread::sleep(Duration::from_millis(100));
    let second = Instant::now();
    signal(child.id(), "INT");
    let o = wait_within(child, 30.0, "the run after two signals");
    let took = second.elapsed();
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    assert!(
        took < Duration::from_secs(2),
        "exited {took:?} after the second signal"
    );
    assert!(stderr(&o).contains("exiting at once"), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&dir);
}
