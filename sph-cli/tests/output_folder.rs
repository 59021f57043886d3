//! `sph run` never loses a finished run: a folder that holds one is refused (or emptied of it
//! with `--overwrite`), a case name is never a path, an input is never written over, and one
//! folder is held by one process at a time.

mod common;
use common::*;
use std::path::Path;
use std::time::{Duration, Instant};

fn vtus(dir: &Path) -> usize {
    std::fs::read_dir(dir)
        .unwrap()
        .filter(|e| e.as_ref().unwrap().path().extension().is_some_and(|x| x == "vtu"))
        .count()
}

#[test]
fn a_second_run_into_a_folder_that_holds_a_run_is_refused_and_changes_nothing() {
    let dir = scratch("again");
    let out = dir.join("d");
    let args = ["run", "tiny.ron", "--quiet", "--out", s(&out)];
    run_ok(&dir, &args);
    let before = snapshot(&out);
    let o = sph_within(&dir, &args, 60.0);
    assert_refused(
        &o,
        &[s(&out), "holds an earlier run", "sph run --resume", "--overwrite"],
    );
    assert_unchanged(&out, &before);
    // the default folder out/NAME likewise
    run_ok(&dir, &["run", "tiny.ron", "--quiet"]);
    let default = dir.join("out/tiny");
    let before = snapshot(&default);
    let o = sph_within(&dir, &["run", "tiny.ron", "--quiet"], 60.0);
    assert_refused(&o, &["out/tiny", "holds an earlier run"]);
    assert_unchanged(&default, &before);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn overwrite_removes_every_file_of_the_earlier_run_and_only_those() {
    let dir = scratch("overwrite");
    let out = dir.join("d");
    // the earlier run: 7 outputs and a checkpoint
    run_ok(
        &dir,
        &[
            "run",
            "tiny.ron",
            "--quiet",
            "--out",
            s(&out),
            "--checkpoint-every",
            "0.02",
        ],
    );
    assert_eq!(vtus(&out), 7);
    assert!(out.join("checkpoint.bin").is_file());
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    // the new run is shorter: 4 outputs, no checkpoint
    let err = run_ok(
        &dir,
        &[
            "run",
            "tiny.ron",
            "--quiet",
            "--out",
            s(&out),
            "--end",
            "0.03",
            "--overwrite",
        ],
    );
    assert!(err.contains("removed the"), "{err}");
    assert_eq!(vtus(&out), 4, "no VTU of the earlier run is left behind");
    assert!(!out.join("checkpoint.bin").exists(), "nor its checkpoint");
    assert_eq!(std::fs::read(out.join("notes.txt")).unwrap(), b"mine");
    // and what is there is exactly a fresh run's
    let fresh = dir.join("fresh");
    run_ok(
        &dir,
        &["run", "tiny.ron", "--quiet", "--out", s(&fresh), "--end", "0.03"],
    );
    let (a, b) = (snapshot(&out), snapshot(&fresh));
    for (name, bytes) in &b {
        if name != Path::new("run.ron") {
            assert!(a.get(name) == Some(bytes), "{} differs", name.display());
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_input_among_the_files_a_run_would_write_is_refused() {
    let dir = scratch("input");
    let out = dir.join("d");
    run_ok(&dir, &["run", "tiny.ron", "--quiet", "--out", s(&out)]);
    // the case file as the folder's own run.ron: --overwrite would delete it, the run rewrite it
    std::fs::write(out.join("run.ron"), TINY).unwrap();
    let before = snapshot(&out);
    let case = out.join("run.ron");
    let o = sph_within(
        &dir,
        &["run", s(&case), "--quiet", "--out", s(&out), "--overwrite"],
        60.0,
    );
    assert_refused(&o, &["is an input of this run"]);
    assert_unchanged(&out, &before);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_case_name_that_is_a_path_is_refused_before_any_file_is_written() {
    let dir = scratch("name");
    std::fs::create_dir_all(dir.join("victim")).unwrap();
    std::fs::write(dir.join("victim/small.pvd"), "another run's").unwrap();
    for name in ["../victim/small", "/", "..", "a/b", "a\\b", "tiny run"] {
        let text = tiny_with(r#"name: "tiny","#, &format!("name: {name:?},"));
        std::fs::write(dir.join("bad.ron"), text).unwrap();
        let before = snapshot(&dir);
        for args in [["run", "bad.ron", "--quiet"].as_slice(), &["check", "bad.ron"]] {
            let o = sph_within(&dir, args, 60.0);
            assert_refused(&o, &["bad.ron:2:", "`name`"]);
            assert_unchanged(&dir, &before);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn one_folder_is_held_by_one_process_and_a_killed_run_does_not_leave_it_locked() {
    let dir = scratch("lock");
    let out = dir.join("d");
    // a run that would take minutes
    let mut long = command(
        &dir,
        &["run", "tiny.ron", "--quiet", "--out", s(&out), "--end", "1000"],
    )
    .stderr(std::process::Stdio::null())
    .spawn()
    .unwrap();
    let start = Instant::now();
    while !out.join("tiny_0001.vtu").exists() {
        assert!(start.elapsed() < Duration::from_secs(60), "the run did not start");
        std::thread::sleep(Duration::from_millis(20));
    }
    for args in [
        vec!["run", "tiny.ron", "--quiet", "--out", s(&out), "--overwrite"],
        vec!["run", "--resume", s(&out), "--quiet"],
    ] {
        let o = sph_within(&dir, &args, 60.0);
        assert_refused(&o, &["in use by another sph process", "sph.lock"]);
    }
    assert!(long.try_wait().unwrap().is_none(), "the first run goes on");
    long.kill().unwrap();
    long.wait().unwrap();
    // the OS released the lock with the process
    run_ok(
        &dir,
        &[
            "run",
            "tiny.ron",
            "--quiet",
            "--out",
            s(&out),
            "--overwrite",
            "--end",
            "0.02",
        ],
    );
    assert_eq!(vtus(&out), 3);
    let _ = std::fs::remove_dir_all(&dir);
}
