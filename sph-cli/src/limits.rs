//! The flags that raise (or lower) a case's `run_limits`, and loading a case under them.

/// Flags that raise (or lower) the case's `run_limits`.
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct LimitArgs {
    /// Refuse a case of more particles than this (default: the case's run_limits.max_particles,
    /// 50 000 000 unless it says otherwise).
    #[arg(long, value_name = "N", value_parser = count)]
    pub max_particles: Option<u64>,
    /// Refuse a run of more steps than this, estimated from the first step (default: the case's
    /// run_limits.max_steps, 1e9 unless it says otherwise).
    #[arg(long, value_name = "N", value_parser = count)]
    pub max_steps: Option<u64>,
}

impl LimitArgs {
    fn apply(&self, limits: &mut sph_solver::case::RunLimits) {
        if let Some(n) = self.max_particles {
            limits.max_particles = n;
        }
        if let Some(n) = self.max_steps {
            limits.max_steps = n;
        }
    }
}

/// A count of at least 1, written as an integer or in exponent form (`1e10`).
fn count(s: &str) -> Result<u64, String> {
    if let Ok(n) = s.parse::<u64>() {
        return if n >= 1 {
            Ok(n)
        } else {
            Err("must be at least 1".into())
        };
    }
    match s.parse::<f64>() {
        Ok(x) if x >= 1.0 && x < u64::MAX as f64 && x.fract() == 0.0 => Ok(x as u64),
        _ => Err(format!("{s:?} is not a whole number between 1 and {}", u64::MAX)),
    }
}

/// Reads and validates a case file with `limits` applied to its run_limits and `end`, when
/// given, as its end time: the changed case is validated like the file.
pub fn load_case_with(
    path: &std::path::Path,
    limits: &LimitArgs,
    end: Option<f64>,
    precision: Option<sph_solver::case::Precision>,
) -> Result<(String, sph_solver::Setup), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let file = path.display().to_string();
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut case = sph_solver::case::read_case(&text, &file, &stem).map_err(|e| e.to_string())?;
    limits.apply(&mut case.run_limits);
    if let Some(end) = end {
        case.time.end = end;
    }
    if let Some(p) = precision {
        case.precision = p;
    }
    let setup = sph_solver::case::prepare(case, &text, &file).map_err(|e| e.to_string())?;
    Ok((text, setup))
}
