//! Output files: every VTU parses as VTK XML with consistent arrays, the PVD lists every output,
//! the CSV has one row per output; a run that blows up keeps what it wrote valid.

use sph_run::output::read_vtu;
use sph_run::{run, RunError, RunOptions};
use sph_tests::{bundled, setup};
use std::path::Path;

fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("sph-tests-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Parses one VTU (either encoding) and checks its structure; returns the number of points.
fn check_vtu(path: &Path) -> usize {
    let bytes = std::fs::read(path).unwrap();
    let vtu = read_vtu(&bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let n = vtu.points;
    assert_eq!(vtu.cells, n);
    for a in &vtu.arrays {
        // the reader checks the point arrays' lengths; the vertex cells have one entry a point
        assert_eq!(
            a.values.len(),
            n * a.components,
            "array {} of {}",
            a.name,
            path.display()
        );
        assert!(
            a.values.iter().all(|v| v.is_finite()),
            "non-finite value in {}",
            a.name
        );
    }
    for want in [
        "Velocity",
        "Density",
        "Pressure",
        "Kind",
        "Id",
        "KernelSumDensity",
        "Points",
        "connectivity",
        "offsets",
        "types",
    ] {
        assert!(vtu.array(want).is_some(), "missing array {want}");
    }
    n
}

/// The files the PVD lists, checked to exist and parse.
fn check_series(dir: &Path, name: &str) -> Vec<String> {
    let pvd = std::fs::read_to_string(dir.join(format!("{name}.pvd"))).unwrap();
    let doc = roxmltree::Document::parse(&pvd).expect("the pvd is XML");
    let files: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("DataSet"))
        .map(|n| n.attribute("file").unwrap().to_string())
        .collect();
    for f in &files {
        check_vtu(&dir.join(f));
    }
    // and every VTU in the folder is listed
    let on_disk = std::fs::read_dir(dir)
        .unwrap()
        .filter(|e| e.as_ref().unwrap().path().extension().is_some_and(|x| x == "vtu"))
        .count();
    assert_eq!(
        on_disk,
        files.len(),
        "the pvd lists {} of {on_disk} vtu files",
        files.len()
    );
    files
}

const TINY: &str = r#"(
        name: "tiny", dimension: 2, dp: 0.05,
        sound_speed: CoefSound(coef: 20.0),
        time: (end: 0.05, output_interval: 0.01),
        geometry: (
            fluid: [(min: [0.0, 0.0], max: [0.5, 0.5], hydrostatic: true)],
            tanks: [(min: [0.0, 0.0], max: [0.5, 0.7], layers: 3)],
        ),
    )"#;

#[test]
fn run_writes_valid_vtu_pvd_and_csv() {
    let s = setup(TINY);
    let dir = temp_dir("output");
    let summary = run(
        s.clone(),
        &RunOptions {
            out_dir: dir.clone(),
            ..Default::default()
        },
    )
    .unwrap();
    let files = check_series(&dir, "tiny");
    // t = 0, 0.01, ..., 0.05
    assert_eq!(files.len(), 6);
    assert_eq!(summary.outputs, 6);
    let n = check_vtu(&dir.join(&files[0]));
    assert_eq!(n, s.particles().fluid_pos.len() + s.particles().wall_pos.len());
    let csv = std::fs::read_to_string(dir.join("tiny_globals.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 1 + 6);
    assert!(lines[0].starts_with("time,step,dt,kinetic_energy,total_mass,max_speed,front_x"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The same run written in both encodings: the binary file holds the solver's values to the
/// bit (they are the snapshot's `f64`s), the ASCII one the same values to 10 significant digits
/// (a relative difference of at most 5e-10, half a unit in the tenth digit), and the integer
/// arrays are equal.
#[test]
fn binary_and_ascii_vtu_hold_the_same_particles() {
    let binary = setup(TINY);
    let ascii = setup(&TINY.replace("time:", "output: (vtu: Ascii),\n        time:"));
    assert_eq!(ascii.case().output.vtu, sph_solver::case::VtuEncoding::Ascii);
    let mut read = Vec::new();
    for (tag, s) in [("vtu-binary", &binary), ("vtu-ascii", &ascii)] {
        let dir = temp_dir(tag);
        let opts = RunOptions {
            out_dir: dir.clone(),
            ..Default::default()
        };
        run(s.clone(), &opts).unwrap();
        let bytes = std::fs::read(dir.join("tiny_0005.vtu")).unwrap();
        read.push((bytes.clone(), read_vtu(&bytes).unwrap()));
        let _ = std::fs::remove_dir_all(&dir);
    }
    let ((bin_bytes, bin), (text_bytes, text)) = (&read[0], &read[1]);
    assert!(bin_bytes.windows(13).any(|w| w == b"<AppendedData"));
    assert!(!text_bytes.windows(13).any(|w| w == b"<AppendedData"));
    assert!(
        bin_bytes.len() < text_bytes.len(),
        "{} against {} bytes",
        bin_bytes.len(),
        text_bytes.len()
    );
    assert_eq!(bin.points, text.points);
    assert_eq!(bin.arrays.len(), text.arrays.len());
    for (b, t) in bin.arrays.iter().zip(&text.arrays) {
        assert_eq!(
            (&b.name, &b.section, &b.vtk_type),
            (&t.name, &t.section, &t.vtk_type)
        );
        assert_eq!(b.values.len(), t.values.len(), "{}", b.name);
        for (x, y) in b.values.iter().zip(&t.values) {
            if b.vtk_type == "Float64" {
                assert!((x - y).abs() <= 5e-10 * x.abs(), "{}: {x} against {y}", b.name);
            } else {
                assert_eq!(x, y, "{}", b.name);
            }
        }
    }
    // the fluid moved: the last output is not the initial lattice, so the comparison means
    // something (the speeds are not all zero)
    let speed = bin.array("Velocity").unwrap();
    assert!(speed.values.iter().any(|v| *v != 0.0));
}

#[test]
fn blow_up_stops_with_diagnosis_and_keeps_outputs() {
    // the coarse dam break with the lowest speed of sound a case may have, just above the
    // collapse's free-fall speed sqrt(2 g H) = 6.26 m/s (not the 10 times it WCSPH wants), the
    // largest CFL number, and neither viscosity nor density diffusion to damp the impact: the
    // run breaks down after the first outputs. The lost-fluid limit is lifted so that the
    // solver's own diagnosis is the one reported
    let s = bundled(
        "dambreak2d_coarse.ron",
        &[
            ("dp: 0.02,", "dp: 0.04,"),
            (
                "sound_speed: CoefSound(coef: 20.0, depth: 2.0)",
                "sound_speed: C0(6.3)",
            ),
            ("viscosity: Artificial(alpha: 0.02)", "viscosity: None"),
            ("ddt: (scheme: Fourtakas, delta: 0.1)", "ddt: (scheme: None)"),
            (
                "output_interval: 0.05, cfl: 0.2",
                "output_interval: 0.02, cfl: 1.0",
            ),
            ("time:", "run_limits: (max_lost_fraction: 1.0),\n    time:"),
        ],
    );
    let dir = temp_dir("blowup");
    let err = run(
        s.clone(),
        &RunOptions {
            out_dir: dir.clone(),
            ..Default::default()
        },
    )
    .unwrap_err();
    let msg = err.to_string();
    match err {
        RunError::Solver { source, outputs, .. } => {
            assert!(outputs >= 2, "outputs written before the failure: {outputs}");
            let text = source.to_string();
            assert!(
                text.contains("step ") && text.contains("t = ") && text.contains("particle"),
                "{text}"
            );
            let files = check_series(&dir, "dambreak2d_coarse");
            assert_eq!(files.len(), outputs);
        }
        other => panic!("expected a solver error, got {other}"),
    }
    assert!(msg.contains("stay valid"), "{msg}");
    let _ = std::fs::remove_dir_all(&dir);
}
