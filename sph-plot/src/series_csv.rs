//! Time series from the CSV files `sph run` writes (`probes.csv`, `NAME_globals.csv`), drawn as
//! PNG line plots by `sph plot`.
//!
//! Both files have a header whose first column is `time`, then one column per quantity; an
//! empty field is a missing value (a dry probe), read as NaN, which breaks the plotted line.

use crate::{write_line_plot, LinePlot, PlotError, Series};
use std::path::Path;

/// Why a series could not be read or drawn.
#[derive(Debug, thiserror::Error)]
pub enum SeriesError {
    /// The file could not be opened or parsed as CSV.
    #[error("{path}: {reason}")]
    Read {
        /// The file.
        path: String,
        /// What went wrong (with the line where the CSV reader gives one).
        reason: String,
    },
    /// A column asked for is not in the header.
    #[error("{path}: no column `{column}`; the file has {available}")]
    NoColumn {
        /// The file.
        path: String,
        /// The column asked for.
        column: String,
        /// The columns the file has, comma-separated.
        available: String,
    },
    /// The plot could not be drawn or written.
    #[error(transparent)]
    Plot(#[from] PlotError),
}

/// The columns of a time-series CSV: the header and, per column, its values (NaN where empty).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SeriesTable {
    /// Column names, `time` first.
    pub header: Vec<String>,
    /// `columns[j][i]`: row `i` of column `j`.
    pub columns: Vec<Vec<f64>>,
}

impl SeriesTable {
    /// Reads a CSV with a header line. Empty fields read as NaN; a field that is not a number,
    /// or a row with the wrong number of fields, is an error naming its line.
    pub fn read(path: &Path) -> Result<Self, SeriesError> {
        let fail = |reason: String| SeriesError::Read {
            path: path.display().to_string(),
            reason,
        };
        let mut reader = csv::Reader::from_path(path).map_err(|e| fail(e.to_string()))?;
        let header: Vec<String> = reader
            .headers()
            .map_err(|e| fail(e.to_string()))?
            .iter()
            .map(|s| s.trim().to_string())
            .collect();
        let mut columns = vec![Vec::new(); header.len()];
        for (row, record) in reader.records().enumerate() {
            let record = record.map_err(|e| fail(e.to_string()))?;
            for (j, field) in record.iter().enumerate() {
                let field = field.trim();
                let v = if field.is_empty() {
                    f64::NAN
                } else {
                    field.parse::<f64>().map_err(|_| {
                        fail(format!(
                            "line {}: column `{}` holds `{field}`, not a number",
                            row + 2,
                            header[j]
                        ))
                    })?
                };
                columns[j].push(v);
            }
        }
        Ok(Self { header, columns })
    }

    /// The values of column `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.header
            .iter()
            .position(|h| h == name)
            .map(|j| self.columns[j].as_slice())
    }
}

/// What `sph plot` draws.
#[derive(Clone, Debug, Default)]
pub struct SeriesPlotOptions {
    /// The columns to draw against the first column (`time`); empty: every column.
    pub columns: Vec<String>,
    /// Title (default: the file name).
    pub title: Option<String>,
    /// Label of the y axis (default: the column names).
    pub y_label: Option<String>,
    /// Label of the x axis (default: the first column's name with `(s)`, as for time). For a
    /// CSV whose first column is not the time (a profile along `z`).
    pub x_label: Option<String>,
    /// Only rows with `from <= t <= to`.
    pub from: Option<f64>,
    /// See `from`.
    pub to: Option<f64>,
    /// Image size in pixels.
    pub size: (u32, u32),
}

/// Draws columns of a time-series CSV against its first column into a PNG; returns the number
/// of points drawn per series.
pub fn plot_series_csv(csv: &Path, png: &Path, opts: &SeriesPlotOptions) -> Result<Vec<usize>, SeriesError> {
    let table = SeriesTable::read(csv)?;
    let path = csv.display().to_string();
    let names: Vec<String> = if opts.columns.is_empty() {
        table.header.iter().skip(1).cloned().collect()
    } else {
        opts.columns.clone()
    };
    let time = table.columns.first().cloned().unwrap_or_default();
    let (from, to) = (
        opts.from.unwrap_or(f64::NEG_INFINITY),
        opts.to.unwrap_or(f64::INFINITY),
    );
    let mut series = Vec::new();
    for name in &names {
        let values = table.column(name).ok_or_else(|| SeriesError::NoColumn {
            path: path.clone(),
            column: name.clone(),
            available: table
                .header
                .iter()
                .skip(1)
                .cloned()
                .collect::<Vec<_>>()
                .join(", "),
        })?;
        let points: Vec<(f64, f64)> = time
            .iter()
            .zip(values)
            .filter(|(t, _)| **t >= from && **t <= to)
            .map(|(t, v)| (*t, *v))
            .collect();
        series.push(Series {
            label: name.clone(),
            points,
        });
    }
    let counts = series
        .iter()
        .map(|s| s.points.iter().filter(|p| p.1.is_finite()).count())
        .collect();
    let plot = LinePlot {
        title: opts.title.clone().unwrap_or_else(|| {
            csv.file_name()
                .map(|f| f.to_string_lossy().into_owned())
                .unwrap_or_default()
        }),
        x_label: opts
            .x_label
            .clone()
            .unwrap_or_else(|| table.header.first().map_or("time".into(), |h| format!("{h} (s)"))),
        y_label: opts.y_label.clone().unwrap_or_else(|| names.join(", ")),
        log_y: false,
        series,
        reference: None,
    };
    write_line_plot(png, &plot, opts.size)?;
    Ok(counts)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A folder of one test's files, removed when the test ends (passed or failed).
    struct Scratch(std::path::PathBuf);

    impl Scratch {
        fn new(test: &str) -> Self {
            let dir = std::env::temp_dir().join(format!("sph-series-{}-{test}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            Scratch(dir)
        }

        fn file(&self, name: &str, text: &str) -> std::path::PathBuf {
            let p = self.0.join(name);
            std::fs::write(&p, text).unwrap();
            p
        }
    }

    impl Drop for Scratch {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    #[test]
    fn empty_fields_are_missing_values_and_bad_ones_name_their_line() {
        let dir = Scratch::new("fields");
        let p = dir.file("a.csv", "time,p,g\n0,1.5,\n0.1,2.5,0.3\n");
        let t = SeriesTable::read(&p).unwrap();
        assert_eq!(t.header, ["time", "p", "g"]);
        assert_eq!(t.column("p").unwrap(), [1.5, 2.5]);
        let g = t.column("g").unwrap();
        assert!(g[0].is_nan() && g[1] == 0.3);
        let bad = dir.file("b.csv", "time,p\n0,1\n0.1,x\n");
        let e = SeriesTable::read(&bad).unwrap_err().to_string();
        assert!(
            e.contains("line 3") && e.contains("`p`") && e.contains("`x`"),
            "{e}"
        );
    }

    #[test]
    fn plots_the_columns_asked_for_and_names_a_missing_one() {
        let text: String = std::iter::once("time,a,b\n".to_string())
            .chain((0..50).map(|i| {
                let t = 0.1 * i as f64;
                format!(
                    "{t},{},{}\n",
                    t.sin(),
                    if i % 10 == 0 {
                        String::new()
                    } else {
                        t.cos().to_string()
                    }
                )
            }))
            .collect();
        let dir = Scratch::new("plots");
        let p = dir.file("c.csv", &text);
        let png = p.with_extension("png");
        let opts = SeriesPlotOptions {
            columns: vec!["a".into(), "b".into()],
            from: Some(1.0),
            size: (640, 400),
            ..Default::default()
        };
        // rows t = 1.0 .. 4.9: 40 of a; b is missing at t = 1, 2, 3, 4
        let counts = plot_series_csv(&p, &png, &opts).unwrap();
        assert_eq!(counts, [40, 36]);
        assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
        let opts = SeriesPlotOptions {
            columns: vec!["c".into()],
            size: (640, 400),
            ..Default::default()
        };
        let e = plot_series_csv(&p, &png, &opts).unwrap_err().to_string();
        assert!(e.contains("no column `c`") && e.contains("a, b"), "{e}");
    }
}
