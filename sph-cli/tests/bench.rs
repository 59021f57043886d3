//! `sph bench`: a short run of the 2D dam break by this binary, in double and in single
//! precision, and by a baseline (this binary again), alternated; the table names all three,
//! gives positive rates and peak bytes, and the ratios.
//! A wrong option is refused with exit status 2 before anything runs.

mod common;

use common::sph_within;

#[test]
fn bench_times_this_build_against_a_baseline() {
    let cases = format!("{}/../cases", env!("CARGO_MANIFEST_DIR"));
    let exe = env!("CARGO_BIN_EXE_sph");
    let cwd = std::env::temp_dir();
    let out = sph_within(
        &cwd,
        &[
            "bench",
            "--only",
            "dambreak2d",
            "--end",
            "0.0005",
            "--rounds",
            "2",
            "--threads",
            "2",
            "--cases",
            &cases,
            "--baseline",
            exe,
        ],
        120.0,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("## dambreak2d (23018 particles"), "{text}");
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with("| baseline") || l.starts_with("| this build"))
        .collect();
    assert_eq!(rows.len(), 3, "{text}");
    for row in rows {
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        for rate in &cells[2..5] {
            let r: f64 = rate.parse().unwrap_or_else(|_| panic!("{row}"));
            assert!(r > 1e4, "{row}");
        }
        if cfg!(target_os = "linux") {
            // the peak resident memory over 23 018 particles: at least the state's arrays
            let peak: f64 = cells[5].parse().unwrap_or_else(|_| panic!("{row}"));
            assert!(peak > 150.0, "{row}");
        }
    }
    for p in ["double", "single"] {
        assert!(
            text.contains(&format!("this build, {p} against the baseline: ")),
            "{text}"
        );
    }
}

#[test]
fn bench_refuses_a_wrong_option_before_running() {
    let cwd = std::env::temp_dir();
    for (args, want) in [
        (vec!["bench", "--rounds", "0"], "--rounds 0"),
        (vec!["bench", "--only", "sloshing"], "--only sloshing"),
        (vec!["bench", "--end", "0"], "--end 0"),
        (vec!["bench", "--baseline", "/no/such/sph"], "no such file"),
        (vec!["bench", "--cases", "/no/such/cases"], "/no/such/cases"),
    ] {
        let out = sph_within(&cwd, &args, 30.0);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}
