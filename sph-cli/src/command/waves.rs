//! `sph waves`: the wave flume's gauges window by window, from a run's probes.csv; with
//! `--spectrum GAUGE`, one gauge's wave spectrum and its sea state.

use super::fail;
use sph_plot::series_csv::SeriesTable;
use sph_studies::gauge_spectrum::{gauge_record, welch};
use sph_studies::validate::wave_windows::{render, wave_windows};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `sph waves`.
#[derive(clap::Args)]
pub struct WavesArgs {
    /// The probes.csv of a run of the flume with gauges eta_2, eta_4 to eta_8
    /// (cases/wave_flume2d_coarse.ron).
    csv: PathBuf,
    /// Window length (s); whole periods (2 s) keep the harmonics clean.
    #[arg(long, default_value_t = 20.0)]
    window: f64,
    /// Start of the first window (s); with --spectrum, of the record.
    #[arg(long, default_value_t = 20.0)]
    from: f64,
    /// Instead of the windows: the wave spectrum of this gauge's column (e.g. eta_4) by Welch's
    /// method, its H_m0, T_p and T_m01 (docs/theory.md section 12.9).
    #[arg(long, value_name = "GAUGE")]
    spectrum: Option<String>,
    /// With --spectrum: end of the record (s; default its last sample).
    #[arg(long)]
    to: Option<f64>,
    /// With --spectrum: samples per Welch segment (the resolution is 1 / (segment dt)).
    #[arg(long, default_value_t = 1024)]
    segment: usize,
    /// With --spectrum: the band of the moments, lowest frequency (Hz).
    #[arg(long, default_value_t = 0.0)]
    f_min: f64,
    /// With --spectrum: the band of the moments, highest frequency (Hz; default Nyquist's).
    #[arg(long)]
    f_max: Option<f64>,
    /// With --spectrum: write the spectrum (f, S) to this CSV file, which must not exist.
    #[arg(long, value_name = "CSV")]
    out: Option<PathBuf>,
}

/// Prints the markdown tables of the windows.
pub fn waves(args: WavesArgs) -> ExitCode {
    let table = match SeriesTable::read(&args.csv) {
        Ok(t) => t,
        Err(e) => return fail(&e.to_string()),
    };
    if let Some(gauge) = &args.spectrum {
        return match spectrum(&table, gauge, &args) {
            Ok(text) => {
                print!("{text}");
                ExitCode::SUCCESS
            }
            Err(e) => fail(&format!("{}: {e}", args.csv.display())),
        };
    }
    let WavesArgs {
        csv, window, from, ..
    } = args;
    match wave_windows(&table, from, window) {
        Ok(rows) => {
            print!("{}", render(&rows));
            ExitCode::SUCCESS
        }
        Err(e) => fail(&format!("{}: {e}", csv.display())),
    }
}

/// The spectrum of `gauge` and its sea state, as printed; the (f, S) table written to `--out`.
fn spectrum(table: &SeriesTable, gauge: &str, args: &WavesArgs) -> Result<String, String> {
    let (x, dt) = gauge_record(table, gauge, args.from, args.to.unwrap_or(f64::INFINITY))?;
    let s = welch(&x, dt, args.segment)?;
    let nyquist = 0.5 / dt;
    let f_max = args.f_max.unwrap_or(nyquist);
    let mut text = format!(
        "{gauge}: {} samples every {dt} s from {} s, {} segments of {} ({:.4} Hz apart)\n",
        x.len(),
        args.from,
        s.segments,
        args.segment,
        s.df
    );
    match s.sea_state(args.f_min, f_max) {
        Some(sea) => {
            let _ = writeln!(
                text,
                "over {} - {f_max:.4} Hz: H_m0 = {:.5} m, T_p = {:.4} s, T_m01 = {:.4} s",
                args.f_min, sea.hm0, sea.tp, sea.tm01
            );
        }
        None => {
            let _ = writeln!(text, "over {} - {f_max:.4} Hz: no energy", args.f_min);
        }
    }
    if let Some(out) = &args.out {
        let mut csv = String::from("f,S\n");
        for (j, d) in s.density.iter().enumerate() {
            let _ = writeln!(csv, "{},{d:e}", s.frequency(j));
        }
        write_new(out, &csv)?;
        let _ = writeln!(text, "spectrum written to {}", out.display());
    }
    Ok(text)
}

/// Writes `text` to `path`, which must not exist (a run never overwrites a file it did not make).
fn write_new(path: &std::path::Path, text: &str) -> Result<(), String> {
    use std::io::Write;
    let mut f = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)
        .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    f.write_all(text.as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}
