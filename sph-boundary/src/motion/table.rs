//! A translation given as a table of times and displacements.

/// A displacement law `d(t)` given at times `t_0 < t_1 < ...` and interpolated linearly between
/// them; before `t_0` the group holds `d(t_0)`, after the last time the last row, both at rest.
/// The velocity is the slope of the segment `t` lies in (at a row, the segment that starts
/// there).
#[derive(Clone, Debug, PartialEq)]
pub struct MotionTable {
    times: Vec<f64>,
    displacements: Vec<[f64; 3]>,
}

/// Why a table cannot be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TableError {
    /// Fewer than one row.
    #[error("the table has no rows")]
    Empty,
    /// Times and displacement counts differ.
    #[error("{times} times but {displacements} displacements")]
    Mismatch {
        /// Number of times.
        times: usize,
        /// Number of displacements.
        displacements: usize,
    },
    /// A value is NaN or infinite.
    #[error("row {row} has a non-finite value")]
    NonFinite {
        /// 0-based row.
        row: usize,
    },
    /// Times do not increase.
    #[error("row {row}: time {time} does not exceed the previous row's {previous}")]
    NotIncreasing {
        /// 0-based row.
        row: usize,
        /// Its time.
        time: f64,
        /// The previous time.
        previous: f64,
    },
}

impl MotionTable {
    /// A table from its rows: times strictly increasing, every value finite.
    pub fn new(times: Vec<f64>, displacements: Vec<[f64; 3]>) -> Result<Self, TableError> {
        if times.is_empty() {
            return Err(TableError::Empty);
        }
        if times.len() != displacements.len() {
            return Err(TableError::Mismatch {
                times: times.len(),
                displacements: displacements.len(),
            });
        }
        for (row, (t, d)) in times.iter().zip(&displacements).enumerate() {
            if !t.is_finite() || d.iter().any(|x| !x.is_finite()) {
                return Err(TableError::NonFinite { row });
            }
            if row > 0 && *t <= times[row - 1] {
                return Err(TableError::NotIncreasing {
                    row,
                    time: *t,
                    previous: times[row - 1],
                });
            }
        }
        Ok(Self { times, displacements })
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// True when there are no rows (never, for a table built by [`MotionTable::new`]).
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Displacement and velocity at `t`.
    pub fn at(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let n = self.times.len();
        if n == 1 || t <= self.times[0] {
            return (self.displacements[0], [0.0; 3]);
        }
        if t >= self.times[n - 1] {
            return (self.displacements[n - 1], [0.0; 3]);
        }
        // the segment [t_i, t_{i+1}) holding t
        let i = self.times.partition_point(|&x| x <= t) - 1;
        let (t0, t1) = (self.times[i], self.times[i + 1]);
        let (d0, d1) = (self.displacements[i], self.displacements[i + 1]);
        let s = (t - t0) / (t1 - t0);
        let d = [0, 1, 2].map(|k| d0[k] + s * (d1[k] - d0[k]));
        let v = [0, 1, 2].map(|k| (d1[k] - d0[k]) / (t1 - t0));
        (d, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_holds() {
        let t = MotionTable::new(
            vec![0.0, 1.0, 3.0],
            vec![[0.0; 3], [0.2, 0.0, 0.0], [0.2, 0.0, 0.4]],
        )
        .unwrap();
        assert_eq!(t.at(-1.0), ([0.0; 3], [0.0; 3]));
        let (d, v) = t.at(0.5);
        assert!((d[0] - 0.1).abs() < 1e-15 && (v[0] - 0.2).abs() < 1e-15);
        let (d, v) = t.at(2.0);
        assert!((d[2] - 0.2).abs() < 1e-15 && (v[2] - 0.2).abs() < 1e-15 && v[0] == 0.0);
        assert_eq!(t.at(5.0), ([0.2, 0.0, 0.4], [0.0; 3]));
    }

    #[test]
    fn refuses_bad_rows() {
        assert_eq!(MotionTable::new(vec![], vec![]), Err(TableError::Empty));
        assert!(matches!(
            MotionTable::new(vec![0.0, 0.0], vec![[0.0; 3]; 2]),
            Err(TableError::NotIncreasing { row: 1, .. })
        ));
        assert!(matches!(
            MotionTable::new(vec![0.0, f64::NAN], vec![[0.0; 3]; 2]),
            Err(TableError::NonFinite { row: 1 })
        ));
        assert!(matches!(
            MotionTable::new(vec![0.0], vec![[0.0; 3]; 2]),
            Err(TableError::Mismatch { .. })
        ));
    }
}
