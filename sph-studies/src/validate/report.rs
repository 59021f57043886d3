//! The markdown report of `sph validate`.

use super::sections::link;
use super::{SceneResult, ValidateOptions};
use std::fmt::Write as _;

/// What the command does not run yet, and where those results are (kept in the report so that
/// nothing is left out silently).
const NOT_RUN: &[&str] = &[
    "Wave flume without its damping zone (the control of the reflection analysis): the ignored test `undamped_flume_reflects`, `cargo test --release -p sph-tests --test suite -- wave_flume:: --ignored --nocapture --test-threads 1`; docs/cases.md.",
    "Wave flume, the long setting (150 periods, `--end 300`): not run (about 6 h here).",
    "Sloshing, the long setting (60 s, `sph run cases/sloshing2d.ron --end 60`): docs/cases.md.",
    "Long still water (300 s) per density diffusion scheme: `sph still-water`, docs/ddt.md.",
    "Every scene in single precision (`precision: Single`): not run by this command yet (it builds every scene in double). The DBC still-water tank in single is a CI test, `single_precision_tank_holds_hydrostatic_pressure_and_rest` (mid-depth error 1.08 % against double's 1.19 %); the 300 s still water in single is docs/still-water-h10-single.md.",
];

/// Renders the report.
pub fn markdown(opts: &ValidateOptions, results: &[SceneResult]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# Validation\n");
    let _ = writeln!(
        md,
        "Written by `sph validate`; regenerate it, from the repository root, with\n\n```\n{}\n```\n",
        opts.command
    );
    let _ = writeln!(
        md,
        "Every row gives the measured value, the reference value and its source, and the error; where the project set a target for it, the target and whether it is met. Rows that miss their target are kept. The solver is deterministic, so the values do not depend on the machine; the wall times do (this machine's, with {} rayon threads).\n",
        rayon::current_num_threads()
    );
    let (all, met) = results
        .iter()
        .flat_map(|r| &r.rows)
        .filter_map(|r| r.met)
        .fold((0, 0), |(a, m), ok| (a + 1, m + ok as usize));
    let _ = writeln!(md, "**{met} of {all} targets met.**\n");
    for r in results {
        let _ = writeln!(md, "## {}\n", r.name.title());
        let _ = writeln!(md, "{} Wall time: {:.0} s.\n", r.about, r.seconds);
        let _ = writeln!(
            md,
            "| scene | metric | value | reference | source | error | target | met |"
        );
        let _ = writeln!(md, "|---|---|---|---|---|---|---|---|");
        for x in &r.rows {
            let met = match x.met {
                Some(true) => "yes",
                Some(false) => "**no**",
                None => "",
            };
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                x.scene, x.metric, x.value, x.reference, x.source, x.error, x.target, met
            );
        }
        let _ = writeln!(md);
        for (png, caption) in &r.plots {
            let _ = writeln!(md, "![{caption}]({})\n", link(&opts.report, png));
        }
    }
    let _ = writeln!(md, "## Not run by this command yet\n");
    for line in NOT_RUN {
        let _ = writeln!(md, "- {line}");
    }
    md
}

#[cfg(test)]
mod tests {
    use super::super::{Row, SceneName, SceneResult, ValidateOptions};
    use super::markdown;
    use std::path::PathBuf;

    fn row(met: Option<bool>) -> Row {
        Row {
            scene: "s".into(),
            metric: "m".into(),
            value: "1.1".into(),
            reference: "1.0".into(),
            source: "src".into(),
            error: "+10.00 %".into(),
            target: if met.is_some() {
                "within 5 %".into()
            } else {
                String::new()
            },
            met,
        }
    }

    #[test]
    fn every_row_is_kept_and_a_missed_target_is_marked() {
        let opts = ValidateOptions {
            cases_dir: PathBuf::from("cases"),
            refine: 1.0,
            scenes: vec![SceneName::Dambreak],
            report: PathBuf::from("docs/validation.md"),
            plot_dir: PathBuf::from("docs/validation"),
            command: "sph validate".into(),
        };
        let results = vec![SceneResult {
            name: SceneName::Dambreak,
            rows: vec![row(Some(false)), row(Some(true)), row(None)],
            plots: vec![(PathBuf::from("docs/validation/front.png"), "front".into())],
            seconds: 1.0,
            about: "about".into(),
        }];
        let md = markdown(&opts, &results);
        assert!(md.contains("**1 of 2 targets met.**"), "{md}");
        assert_eq!(
            md.matches("| s | m | 1.1 | 1.0 | src | +10.00 % |").count(),
            3,
            "{md}"
        );
        assert!(md.contains("| within 5 % | **no** |"), "{md}");
        assert!(md.contains("| within 5 % | yes |"), "{md}");
        // plots are linked relative to the report's folder
        assert!(md.contains("](validation/front.png)"), "{md}");
        assert!(md.contains("## Not run by this command yet"), "{md}");
    }
}
