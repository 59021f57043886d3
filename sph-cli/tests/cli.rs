//! The `sph` binary: exit codes and messages.

use std::process::Command;

fn sph() -> Command {
    Command::new(env!("CARGO_BIN_EXE_sph"))
}

fn case(name: &str) -> String {
    format!("{}/../cases/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn check_prints_the_figures_of_a_bundled_case() {
    let out = sph()
        .args(["check", &case("dambreak2d_coarse.ron")])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    for want in [
        "5000 fluid",
        "1518 wall",
        "h ",
        "c0",
        "mass",
        "first step",
        "steps to end",
    ] {
        assert!(text.contains(want), "missing `{want}` in\n{text}");
    }
}

#[test]
fn a_bad_case_exits_non_zero_with_its_location() {
    let dir = std::env::temp_dir().join(format!("sph-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.ron");
    let src = std::fs::read_to_string(case("dambreak2d_coarse.ron"))
        .unwrap()
        .replace("dp: 0.02,", "dp: -0.02,");
    std::fs::write(&path, src).unwrap();
    let out_dir = dir.join("run_out");
    let runs: [Vec<&str>; 2] = [
        vec!["check", path.to_str().unwrap()],
        vec![
            "run",
            path.to_str().unwrap(),
            "--quiet",
            "--out",
            out_dir.to_str().unwrap(),
        ],
    ];
    for args in runs {
        let sub = args[0];
        let out = sph().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{sub}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("bad.ron:7:5") && err.contains("`dp`"),
            "{sub}: {err}"
        );
    }
    // the refused run did no work: not even its output folder exists
    assert!(!out_dir.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn check_writes_the_normals_and_refuses_a_missing_folder() {
    let dir = std::env::temp_dir().join(format!("sph-cli-normals-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("n.vtu");
    let out = sph()
        .args([
            "check",
            &case("hydrostatic2d.ron"),
            "--normals",
            file.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    // hydrostatic2d: 528 wall particles, none buried; it uses DBC, so the note is printed
    for want in [
        file.to_str().unwrap(),
        "528 wall particles, 0 buried",
        "n-ghosts.vtu",
        "used only under mDBC",
    ] {
        assert!(text.contains(want), "missing `{want}` in\n{text}");
    }
    let vtu = std::fs::read_to_string(&file).unwrap();
    assert!(vtu.contains("NumberOfPoints=\"528\""));
    assert!(dir.join("n-ghosts.vtu").exists());
    // no temporary file is left behind by the atomic writes
    assert!(!dir.join("n.vtu.tmp").exists());

    let missing = dir.join("no_such_folder").join("n.vtu");
    let out = sph()
        .args([
            "check",
            &case("hydrostatic2d.ron"),
            "--normals",
            missing.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--normals") && err.contains("does not exist") && !err.contains("panicked"),
        "{err}"
    );
    // a folder given as the file
    let out = sph()
        .args([
            "check",
            &case("hydrostatic2d.ron"),
            "--normals",
            dir.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("is a folder"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
