//! How long one particle file takes to render and write, in each encoding, for a snapshot of a
//! million and of ten million particles (synthetic values of a 3D lattice). A measurement, not a
//! check: run with
//!
//! ```text
//! cargo test --release -p sph-run --test vtu_write_speed -- --ignored --nocapture
//! ```
//!
//! docs/performance.md ("Output") quotes it.

use sph_run::output::{render_vtu, write_atomic};
use sph_solver::case::VtuEncoding;
use sph_solver::Snapshot;
use std::time::Instant;

fn lattice(n: usize) -> Snapshot {
    let side = (n as f64).cbrt().ceil() as usize;
    let at = |i: usize| {
        [
            (i % side) as f64 * 0.01,
            (i / side % side) as f64 * 0.01,
            (i / side / side) as f64 * 0.01,
        ]
    };
    Snapshot {
        time: 1.0,
        pos: (0..n).map(at).collect(),
        vel: (0..n).map(|i| [1e-3 * i as f64, -0.5, 0.25]).collect(),
        rho: (0..n).map(|i| 1000.0 + 1e-4 * (i % 977) as f64).collect(),
        press: (0..n).map(|i| 9810.0 * (i % 1013) as f64 / 1013.0).collect(),
        kind: (0..n).map(|i| u8::from(i % 10 == 0)).collect(),
        id: (0..n as u32).collect(),
        kernel_sum: (0..n).map(|i| 999.0 + 1e-3 * (i % 101) as f64).collect(),
    }
}

#[test]
#[ignore = "measurement for docs/performance.md"]
fn render_and_write_one_frame() {
    let dir = std::env::temp_dir().join(format!("sph-vtu-speed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for n in [1_000_000, 10_000_000] {
        let s = lattice(n);
        for e in [VtuEncoding::Binary, VtuEncoding::Ascii] {
            let t0 = Instant::now();
            let bytes = render_vtu(&s, e);
            let rendered = t0.elapsed().as_secs_f64();
            let path = dir.join("frame.vtu");
            write_atomic(&path, &bytes).unwrap();
            let total = t0.elapsed().as_secs_f64();
            eprintln!(
                "{n} particles, {e:?}: {:.1} MB, render {rendered:.2} s, render and write {total:.2} s",
                bytes.len() as f64 / 1e6
            );
            std::fs::remove_file(&path).unwrap();
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
