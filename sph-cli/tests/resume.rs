//! `sph run --checkpoint-every`, `--resume DIR` and their refusals, through the `sph` binary: a run
//! stopped half-way and resumed ends with the same files, byte for byte, as the run uninterrupted.

mod common;

use common::{s, sph, stderr, PROBED as CASE};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// A fresh folder with the case file `tiny.ron` in it.
fn folder(tag: &str) -> PathBuf {
    common::folder_with(&format!("resume-{tag}"), CASE)
}

/// `sph run` into `out`, asserting success.
fn run_ok(args: &[&str]) -> String {
    let out = sph(args);
    let err = stderr(&out);
    assert!(out.status.success(), "sph {args:?} failed:\n{err}");
    err
}

/// The output files of a run folder (without the checkpoint and the manifest), by name.
fn outputs(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let name = p.file_name().unwrap().to_str().unwrap();
            name.ends_with(".vtu") || name.ends_with(".pvd") || name.ends_with(".csv")
        })
        .map(|p| {
            let name = p.file_name().unwrap().to_str().unwrap().to_string();
            (name, std::fs::read(&p).unwrap())
        })
        .collect()
}

/// The uninterrupted run, made once for all tests.
fn straight() -> &'static BTreeMap<String, Vec<u8>> {
    static A: OnceLock<BTreeMap<String, Vec<u8>>> = OnceLock::new();
    A.get_or_init(|| {
        let dir = folder("straight");
        let out = dir.join("a");
        run_ok(&["run", s(&dir.join("tiny.ron")), "--quiet", "--out", s(&out)]);
        let files = outputs(&out);
        let _ = std::fs::remove_dir_all(&dir);
        files
    })
}

/// Asserts that `dir` holds exactly the uninterrupted run's output files, byte for byte.
fn assert_same_as_straight(dir: &Path) {
    let a = straight();
    let b = outputs(dir);
    // t = 0, 0.01, ..., 0.06: 7 VTU, the PVD and the two CSV files
    assert_eq!(a.len(), 10, "{:?}", a.keys());
    assert_eq!(
        a.keys().collect::<Vec<_>>(),
        b.keys().collect::<Vec<_>>(),
        "the same files"
    );
    for (name, bytes) in a {
        assert!(bytes == &b[name], "{name} differs after the resume");
    }
}

fn rows(dir: &Path, file: &str) -> usize {
    std::fs::read_to_string(dir.join(file)).unwrap().lines().count() - 1
}

#[test]
fn a_run_stopped_half_way_and_resumed_ends_byte_identical() {
    let dir = folder("half");
    let (case, b) = (dir.join("tiny.ron"), dir.join("b"));
    let err = run_ok(&[
        "run",
        s(&case),
        "--quiet",
        "--out",
        s(&b),
        "--checkpoint-every",
        "0.015",
        "--stop-at",
        "0.03",
    ]);
    assert!(err.contains("interrupted"), "{err}");
    assert!(err.contains(&format!("sph run --resume {}", s(&b))), "{err}");
    assert!(b.join("checkpoint.bin").is_file() && b.join("run.ron").is_file());
    let temporaries = std::fs::read_dir(&b)
        .unwrap()
        .filter(|e| e.as_ref().unwrap().path().extension().is_some_and(|x| x == "tmp"))
        .count();
    assert_eq!(temporaries, 0, "no temporary file left");
    // stopped after t = 0.03: outputs 0 to 3, no extra output at the stop
    let half = outputs(&b);
    assert!(half.contains_key("tiny_0003.vtu") && !half.contains_key("tiny_0004.vtu"));
    assert_eq!(rows(&b, "tiny_globals.csv"), 4);
    for (name, bytes) in &half {
        if name.ends_with(".vtu") {
            assert!(bytes == &straight()[name], "{name} differs before the resume");
        }
    }
    let err = run_ok(&["run", "--resume", s(&b), "--quiet"]);
    assert!(err.contains("finished") && err.contains("resuming"), "{err}");
    assert_same_as_straight(&b);
    // a finished run with --checkpoint-every keeps its last checkpoint: resuming it again is a
    // no-op that leaves the files as they are
    let err = run_ok(&["run", "--resume", s(&b), "--quiet"]);
    assert!(err.contains("after 0 steps"), "{err}");
    assert_same_as_straight(&b);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_single_precision_run_resumes_in_single_precision() {
    let dir = folder("single");
    let (case, a, b) = (dir.join("tiny.ron"), dir.join("a"), dir.join("b"));
    let single = ["--precision", "single"];
    let err = run_ok(&[&["run", s(&case), "--quiet", "--out", s(&a)], &single[..]].concat());
    assert!(err.contains("single precision"), "{err}");
    let stop = ["--checkpoint-every", "0.015", "--stop-at", "0.03"];
    run_ok(
        &[
            &["run", s(&case), "--quiet", "--out", s(&b)],
            &single[..],
            &stop[..],
        ]
        .concat(),
    );
    let manifest = std::fs::read_to_string(b.join("run.ron")).unwrap();
    assert!(manifest.contains("precision: Some(Single)"), "{manifest}");
    // the resume takes the run's precision from run.ron, not the case's (double)
    let err = run_ok(&["run", "--resume", s(&b), "--quiet"]);
    assert!(err.contains("single precision"), "{err}");
    let (whole, resumed) = (outputs(&a), outputs(&b));
    assert_eq!(whole.len(), 10, "{:?}", whole.keys());
    for (name, bytes) in &whole {
        assert!(bytes == &resumed[name], "{name} differs after the resume");
    }
    // and single precision is another run than double's
    assert!(whole["tiny_0006.vtu"] != straight()["tiny_0006.vtu"]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn rows_and_files_written_after_the_checkpoint_before_a_crash_are_not_duplicated() {
    let dir = folder("crash");
    let (case, b) = (dir.join("tiny.ron"), dir.join("b"));
    let every = ["--checkpoint-every", "0.015"];
    run_ok(
        &[
            &["run", s(&case), "--quiet", "--out", s(&b), "--stop-at", "0.02"],
            &every[..],
        ]
        .concat(),
    );
    let early = std::fs::read(b.join("checkpoint.bin")).unwrap();
    // the run goes on to 0.045 s (outputs 3 and 4, probe rows and checkpoints after 0.02 s) ...
    run_ok(&["run", "--resume", s(&b), "--quiet", "--stop-at", "0.045"]);
    assert!(b.join("tiny_0004.vtu").exists());
    let (globals, probes) = (rows(&b, "tiny_globals.csv"), rows(&b, "probes.csv"));
    // ... and "crashes": only the checkpoint of 0.02 s survives, beside a half-written temporary
    std::fs::write(b.join("checkpoint.bin"), &early).unwrap();
    std::fs::write(b.join("checkpoint.bin.tmp"), &early[..early.len() / 2]).unwrap();
    let err = run_ok(&["run", "--resume", s(&b), "--quiet"]);
    assert!(
        err.contains("removed 2 outputs written after the checkpoint"),
        "{err}"
    );
    assert!(globals < rows(&b, "tiny_globals.csv") && probes < rows(&b, "probes.csv"));
    assert_same_as_straight(&b);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A run folder stopped at 0.02 s with a checkpoint, and a snapshot of its files.
fn stopped(tag: &str) -> (PathBuf, PathBuf, BTreeMap<String, Vec<u8>>) {
    let dir = folder(tag);
    let b = dir.join("b");
    run_ok(&[
        "run",
        s(&dir.join("tiny.ron")),
        "--quiet",
        "--out",
        s(&b),
        "--stop-at",
        "0.02",
    ]);
    let files = outputs(&b);
    (dir, b, files)
}

/// Asserts a refused resume: exit status 2, no panic, the message names `file` and says `what`,
/// and the folder's outputs are untouched.
fn assert_refused(b: &Path, before: &BTreeMap<String, Vec<u8>>, extra: &[&str], file: &str, what: &str) {
    let out = sph(&[&["run", "--resume", s(b), "--quiet"], extra].concat());
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        err.lines()
            .any(|l| l.starts_with("error: ") && l.contains(file) && l.contains(what)),
        "{err}"
    );
    assert!(&outputs(b) == before, "a refused resume changed the outputs");
}

#[test]
fn a_stop_without_checkpoint_every_still_resumes_and_refusals_change_nothing() {
    let (dir, b, before) = stopped("refuse");
    let case = dir.join("tiny.ron");
    // the case edited: refused, naming the case file and the changed line
    std::fs::write(&case, CASE.replace("dp: 0.02", "dp: 0.021")).unwrap();
    assert_refused(
        &b,
        &before,
        &[],
        s(&case),
        "line 4: was `dp: 0.02,`, now `dp: 0.021,`",
    );
    // the case file gone
    std::fs::remove_file(&case).unwrap();
    assert_refused(&b, &before, &[], "tiny.ron", "missing");
    // a case given on the command line that is not the run's
    let other = dir.join("other.ron");
    std::fs::write(&other, CASE.replace("end: 0.06", "end: 0.07")).unwrap();
    assert_refused(&b, &before, &[s(&other)], s(&other), "has changed");
    // the case moved: given explicitly, with the same text, the resume goes through
    let moved = dir.join("moved.ron");
    std::fs::write(&moved, CASE).unwrap();
    run_ok(&["run", "--resume", s(&b), s(&moved), "--quiet"]);
    assert_same_as_straight(&b);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_damaged_or_missing_checkpoint_is_refused_naming_the_file() {
    let (dir, b, before) = stopped("damaged");
    let ckpt = b.join("checkpoint.bin");
    let good = std::fs::read(&ckpt).unwrap();
    let name = s(&ckpt);
    std::fs::write(&ckpt, b"garbage, not a checkpoint").unwrap();
    assert_refused(&b, &before, &[], name, "SPHCHKPT");
    std::fs::write(&ckpt, &good[..good.len() / 2]).unwrap();
    assert_refused(&b, &before, &[], name, "checksum");
    let mut flipped = good.clone();
    flipped[good.len() / 3] ^= 1;
    std::fs::write(&ckpt, &flipped).unwrap();
    assert_refused(&b, &before, &[], name, "checksum");
    std::fs::write(&ckpt, &good).unwrap();
    // the globals CSV with other columns (a run started by another build): refused, untouched
    let globals = b.join("tiny_globals.csv");
    let text = String::from_utf8(before["tiny_globals.csv"].clone()).unwrap();
    let renamed = text.replacen("kernel_sum_ratio", "kernel_sum_ratiX", 1);
    assert_ne!(renamed, text, "the header has kernel_sum_ratio");
    std::fs::write(&globals, &renamed).unwrap();
    let mut other_columns = before.clone();
    other_columns.insert("tiny_globals.csv".into(), renamed.into_bytes());
    assert_refused(&b, &other_columns, &[], s(&globals), "other outputs");
    std::fs::write(&globals, text).unwrap();
    // the globals CSV cut since the checkpoint: refused before probes.csv is touched either
    std::fs::write(&globals, b"time\n").unwrap();
    let mut cut = before.clone();
    cut.insert("tiny_globals.csv".into(), b"time\n".to_vec());
    assert_refused(&b, &cut, &[], s(&globals), "cut or replaced");
    std::fs::remove_file(&ckpt).unwrap();
    assert_refused(&b, &cut, &[], name, "no checkpoint");
    // a folder that is not a run's at all
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let out = sph(&["run", "--resume", s(&empty)]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains(s(&empty.join("run.ron"))) && err.contains("not found"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_checkpoint_of_another_run_is_refused() {
    let (dir, b, before) = stopped("foreign");
    // a second run of a slightly different case, its checkpoint copied over the first one's
    let c = dir.join("c");
    let other = dir.join("other.ron");
    std::fs::write(
        &other,
        CASE.replace("name: \"tiny\"", "name: \"tiny\", rho0: 1001.0"),
    )
    .unwrap();
    run_ok(&["run", s(&other), "--quiet", "--out", s(&c), "--stop-at", "0.01"]);
    std::fs::copy(c.join("checkpoint.bin"), b.join("checkpoint.bin")).unwrap();
    assert_refused(&b, &before, &[], "checkpoint.bin", "another run");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_flag_values_and_flag_conflicts_exit_2() {
    let dir = folder("flags");
    let case = dir.join("tiny.ron");
    for (args, want) in [
        (vec!["--checkpoint-every", "0"], "--checkpoint-every 0"),
        (vec!["--checkpoint-every=-1"], "must be a positive time"),
        (vec!["--resume", s(&dir), "--out", s(&dir)], "cannot be used with"),
    ] {
        let out = sph(&[&["run", s(&case), "--quiet"], &args[..]].concat());
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(stderr(&out).contains(want), "{args:?}: {}", stderr(&out));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(unix)]
#[test]
fn ctrl_c_writes_a_checkpoint_exits_0_and_the_resume_ends_byte_identical() {
    let dir = folder("sigint");
    let b = dir.join("b");
    let child = Command::new(env!("CARGO_BIN_EXE_sph"))
        .args(["run", s(&dir.join("tiny.ron")), "--quiet", "--out", s(&b)])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // the second output (t = 0.01 s of 0.06 s) shows that the run, and its Ctrl-C handler, are up
    let t0 = std::time::Instant::now();
    while !b.join("tiny_0001.vtu").exists() && t0.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(
        err.contains("interrupted at t = "),
        "the run finished before Ctrl-C arrived:\n{err}"
    );
    assert!(
        err.contains(&format!("continue with: sph run --resume {}", s(&b))),
        "{err}"
    );
    assert!(b.join("checkpoint.bin").is_file());
    run_ok(&["run", "--resume", s(&b), "--quiet"]);
    assert_same_as_straight(&b);
    let _ = std::fs::remove_dir_all(&dir);
}
