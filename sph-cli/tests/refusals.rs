//! What `sph` refuses at once instead of hanging, exhausting the machine or giving a wrong result:
//! each with exit status 2, a message naming the problem, and no output written.

mod common;
use common::*;
use std::path::Path;

#[test]
fn more_threads_than_a_sane_multiple_of_the_cores_are_refused_at_once() {
    let dir = scratch("threads");
    let o = sph_within(&dir, &["run", "tiny.ron", "--quiet", "--threads", "100000"], 10.0);
    assert_refused(&o, &["--threads 100000", "per core"]);
    assert!(!dir.join("out").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn intervals_shorter_than_the_first_step_are_refused_by_check_and_run() {
    let dir = scratch("intervals");
    let probes = "    probes: (interval: 1e-30, pressure: [(name: \"p\", at: [0.1, 0.05])]),\n)";
    let cases = [
        (
            "output",
            tiny_with("output_interval: 0.01", "output_interval: 1e-30"),
            "time.output_interval = 1e-30",
        ),
        (
            "probe",
            tiny_with("\n)\n", &format!("\n{probes}\n")),
            "probes.interval = 1e-30",
        ),
    ];
    for (tag, text, words) in cases {
        let file = format!("{tag}.ron");
        std::fs::write(dir.join(&file), text).unwrap();
        for args in [
            vec!["check", file.as_str()],
            vec!["run", file.as_str(), "--quiet"],
        ] {
            let o = sph_within(&dir, &args, 20.0);
            assert_refused(&o, &[words, "shorter than the first time step"]);
        }
    }
    let o = sph_within(
        &dir,
        &["run", "tiny.ron", "--quiet", "--checkpoint-every", "1e-30"],
        20.0,
    );
    assert_refused(
        &o,
        &["--checkpoint-every = 1e-30", "shorter than the first time step"],
    );
    assert!(!dir.join("out").exists(), "nothing written");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_still_water_sample_shorter_than_the_first_step_is_refused() {
    let dir = scratch("sample");
    let case = format!("{}/../cases/still_water2d.ron", env!("CARGO_MANIFEST_DIR"));
    let out = dir.join("study");
    let report = dir.join("report.md");
    let o = sph_within(
        &dir,
        &[
            "still-water",
            "--case",
            &case,
            "--schemes",
            "none",
            "--end",
            "0.01",
            "--sample",
            "1e-30",
            "--out",
            s(&out),
            "--report",
            s(&report),
        ],
        60.0,
    );
    assert_refused(&o, &["--sample 1e-30", "shorter than the first time step"]);
    assert!(!report.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_run_of_more_steps_than_the_limit_is_refused_unless_the_limit_is_raised() {
    let dir = scratch("steps");
    // c0 = 1e12 m/s: a first step of about 1e-14 s, 6e12 steps to 0.06 s
    let text = tiny_with("CoefSound(coef: 20.0)", "C0(1e12)");
    std::fs::write(dir.join("fast.ron"), text).unwrap();
    for args in [vec!["check", "fast.ron"], vec!["run", "fast.ron", "--quiet"]] {
        let o = sph_within(&dir, &args, 20.0);
        assert_refused(&o, &["run_limits.max_steps = 1000000000", "--max-steps"]);
    }
    assert!(!dir.join("out").exists());
    let o = sph_within(&dir, &["check", "fast.ron", "--max-steps", "1e14"], 20.0);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("limit 100000000000000"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The time in the last row of a globals CSV.
fn last_time(csv: &Path) -> f64 {
    let text = std::fs::read_to_string(csv).unwrap();
    let last = text.lines().last().unwrap();
    last.split(',').next().unwrap().parse().unwrap()
}

#[test]
fn a_run_ends_at_its_end_time_whatever_the_output_interval() {
    let dir = scratch("end");
    for interval in ["1e8", "1e9"] {
        let text = tiny_with(
            "time: (end: 0.06, output_interval: 0.01)",
            &format!("time: (end: 0.02, output_interval: {interval})"),
        );
        std::fs::write(dir.join("long.ron"), text).unwrap();
        let out = dir.join(format!("o{interval}"));
        run_ok(&dir, &["run", "long.ron", "--quiet", "--out", s(&out)]);
        let t = last_time(&out.join("tiny_globals.csv"));
        assert!(
            t >= 0.02 * (1.0 - 1e-9),
            "interval {interval}: the run stopped at {t} s"
        );
        // the output at t = 0 and the one at the end
        assert!(out.join("tiny_0001.vtu").is_file() && !out.join("tiny_0002.vtu").exists());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_run_that_loses_more_than_the_limit_of_its_fluid_fails_and_keeps_its_outputs() {
    let dir = scratch("lost");
    // no tank: the water falls out of the domain's bottom, row by row (10 rows of 10)
    let text = r#"(
    name: "falling",
    dimension: 2,
    dp: 0.02,
    sound_speed: CoefSound(coef: 20.0),
    time: (end: 1.0, output_interval: 0.05),
    geometry: (fluid: [(min: [0.0, 0.0], max: [0.2, 0.2])]),
)
"#;
    std::fs::write(dir.join("falling.ron"), text).unwrap();
    let out = dir.join("d");
    let o = sph_within(&dir, &["run", "falling.ron", "--quiet", "--out", s(&out)], 120.0);
    assert_refused(
        &o,
        &[
            "of the 100 fluid particles are lost",
            "run_limits.max_lost_fraction = 0.1",
            "outputs written before stay valid",
        ],
    );
    // it stopped as the 11th particle left: the outputs before are there
    assert!(out.join("falling_0000.vtu").is_file());
    let t = last_time(&out.join("falling_globals.csv"));
    assert!(t < 1.0, "stopped early, at {t} s");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_output_path_that_is_an_input_is_refused() {
    let dir = scratch("in-out");
    let before = snapshot(&dir);
    let o = sph_within(&dir, &["check", "tiny.ron", "--normals", "tiny.ron"], 20.0);
    assert_refused(&o, &["--normals tiny.ron", "that is the input"]);
    assert_unchanged(&dir, &before);
    std::fs::write(dir.join("x.csv"), "time,a\n0,1\n1,2\n").unwrap();
    let before = snapshot(&dir);
    let o = sph_within(&dir, &["plot", "x.csv", "--out", "x.csv"], 20.0);
    assert_refused(&o, &["--out x.csv", "that is the input"]);
    // a hard link is the same file under another name
    std::fs::hard_link(dir.join("x.csv"), dir.join("y.png")).unwrap();
    let o = sph_within(&dir, &["plot", "x.csv", "--out", "y.png"], 20.0);
    assert_refused(&o, &["that is the input"]);
    std::fs::remove_file(dir.join("y.png")).unwrap();
    assert_unchanged(&dir, &before);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A run stopped at 0.03 s with a checkpoint, in `DIR/d`.
fn stopped(tag: &str) -> (std::path::PathBuf, std::path::PathBuf) {
    let dir = scratch(tag);
    let out = dir.join("d");
    run_ok(
        &dir,
        &[
            "run",
            "tiny.ron",
            "--quiet",
            "--out",
            s(&out),
            "--stop-at",
            "0.03",
        ],
    );
    (dir, out)
}

#[test]
fn a_resume_to_an_end_before_its_checkpoint_is_refused() {
    let (dir, out) = stopped("resume-end");
    let before = snapshot(&out);
    let o = sph_within(
        &dir,
        &["run", "--resume", s(&out), "--quiet", "--end", "0.01"],
        60.0,
    );
    assert_refused(&o, &["--end 0.01 lies before the checkpoint"]);
    assert_unchanged(&out, &before);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_resume_of_a_folder_with_a_missing_output_is_refused() {
    let (dir, out) = stopped("resume-vtu");
    std::fs::remove_file(out.join("tiny_0001.vtu")).unwrap();
    let before = snapshot(&out);
    let o = sph_within(&dir, &["run", "--resume", s(&out), "--quiet"], 60.0);
    assert_refused(&o, &["tiny_0001.vtu", "missing"]);
    assert_unchanged(&out, &before);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn studies_at_an_absurd_resolution_are_refused_before_any_particle_is_built() {
    let dir = scratch("studies");
    let cases = format!("{}/../cases", env!("CARGO_MANIFEST_DIR"));
    let still = format!("{cases}/still_water2d.ron");
    let (out, report, plots) = (dir.join("o"), dir.join("r.md"), dir.join("p"));
    let runs: [Vec<&str>; 2] = [
        vec![
            "still-water",
            "--case",
            &still,
            "--schemes",
            "none",
            "--dp",
            "1e-9",
            "--out",
            s(&out),
            "--report",
            s(&report),
        ],
        vec![
            "validate",
            "--scenes",
            "hydrostatic",
            "--refine",
            "1e6",
            "--cases",
            &cases,
            "--report",
            s(&report),
            "--plots",
            s(&plots),
        ],
    ];
    for args in runs {
        // no abort for want of memory (that would be a signal, not status 2), and no wait
        let o = sph_within(&dir, &args, 20.0);
        assert_refused(&o, &["particles"]);
        assert!(!report.exists(), "{args:?} wrote its report");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_run_that_reaches_the_step_limit_stops_with_its_state_saved() {
    let dir = scratch("step-limit");
    // the estimate (end over the first step) is below the steps the run takes, since the step
    // shrinks as the column collapses: a limit between the two passes the check and stops the run
    let o = sph_within(&dir, &["check", "tiny.ron"], 20.0);
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    let estimate: u64 = text
        .split("about ")
        .nth(1)
        .and_then(|r| r.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no estimate in\n{text}"));
    let straight = dir.join("straight");
    let err = run_ok(&dir, &["run", "tiny.ron", "--quiet", "--out", s(&straight)]);
    let steps: u64 = err
        .split(" after ")
        .nth(1)
        .and_then(|r| r.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no step count in\n{err}"));
    assert!(
        estimate + 1 < steps,
        "premise: estimate {estimate}, steps {steps}"
    );
    let limit = (estimate + 1).to_string();
    let out = dir.join("d");
    let o = sph_within(
        &dir,
        &[
            "run",
            "tiny.ron",
            "--quiet",
            "--out",
            s(&out),
            "--max-steps",
            &limit,
        ],
        60.0,
    );
    assert_refused(
        &o,
        &[
            &format!("reached run_limits.max_steps = {limit}"),
            "sph run --resume",
        ],
    );
    // raised, the run goes on to the same files as the run without a limit
    run_ok(
        &dir,
        &["run", "--resume", s(&out), "--quiet", "--max-steps", "1000000"],
    );
    let (a, b) = (snapshot(&straight), snapshot(&out));
    for (name, bytes) in &a {
        if name
            .extension()
            .is_some_and(|x| x == "vtu" || x == "csv" || x == "pvd")
        {
            assert!(b.get(name) == Some(bytes), "{} differs", name.display());
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
