//! Events at every multiple of an interval (outputs, probe rows, checkpoints, samples), found by
//! index: the next event is `k * interval` with `k` computed from the time, never by repeated
//! addition, so a tiny interval or a long jump in time costs one division, not a loop.
//!
//! An event is due after the first step whose time reaches `k * interval` within a tolerance of
//! `1e-9 * interval` (a step shorter than that counts as landing on it); steps are not shortened
//! to land on event times.

/// The next event of a series at every multiple of `interval`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Every {
    interval: f64,
    next: u64,
}

impl Every {
    /// The series whose next event is the first multiple of `interval` after `time` (beyond the
    /// tolerance): at `time = 0`, the event at `interval`.
    pub fn after(interval: f64, time: f64) -> Self {
        let mut e = Self { interval, next: 1 };
        e.pass(time);
        e
    }

    /// The series resumed at a recorded next event time `next` (a multiple of `interval`, as
    /// [`Every::next_time`] gave it).
    pub fn resumed(interval: f64, next: f64) -> Self {
        let k = (next / interval).round();
        Self {
            interval,
            next: if k >= 1.0 { k as u64 } else { 1 },
        }
    }

    /// The time of the next event (s).
    pub fn next_time(&self) -> f64 {
        self.next as f64 * self.interval
    }

    fn eps(&self) -> f64 {
        1e-9 * self.interval
    }

    /// Whether a step that reached `time` makes the next event due.
    pub fn due(&self, time: f64) -> bool {
        time >= self.next_time() - self.eps()
    }

    /// Moves the next event past `time`: to the first multiple of the interval beyond
    /// `time + 1e-9 interval`.
    pub fn pass(&mut self, time: f64) {
        let limit = time + self.eps();
        let q = (limit / self.interval).floor();
        // the smallest k >= 1 with k interval > limit; the division can round across an integer,
        // so the candidate is corrected by one either way
        let mut k = if q.is_finite() && q >= 0.0 {
            (q as u64).saturating_add(1)
        } else if q < 0.0 {
            1
        } else {
            u64::MAX
        };
        if k > 1 && (k - 1) as f64 * self.interval > limit {
            k -= 1;
        }
        if k < u64::MAX && k as f64 * self.interval <= limit {
            k += 1;
        }
        self.next = self.next.max(k);
    }
}

#[cfg(test)]
mod tests {
    use super::Every;

    #[test]
    fn events_at_each_multiple_after_the_first_step_reaching_it() {
        let mut e = Every::after(0.01, 0.0);
        assert_eq!(e.next_time(), 0.01);
        assert!(!e.due(0.0099));
        assert!(e.due(0.01 - 1e-12), "within the tolerance");
        e.pass(0.0101);
        assert_eq!(e.next_time(), 0.02);
        // a long step skips events: the next one is after it
        e.pass(0.0551);
        assert!((e.next_time() - 0.06).abs() < 1e-15, "{}", e.next_time());
    }

    #[test]
    fn the_same_events_as_repeated_addition_over_a_long_run() {
        // the series a run of 10 000 outputs at 0.01 s makes by adding, against the index: the
        // same event every time, to within the sum's rounding drift (far below a millionth of
        // the interval)
        let (interval, mut added) = (0.01, 0.01);
        let mut e = Every::after(interval, 0.0);
        let mut t: f64 = 0.0;
        for _ in 0..10_000 {
            t += 0.0037;
            if t >= added - 1e-9 * interval {
                while added <= t + 1e-9 * interval {
                    added += interval;
                }
            }
            e.pass(t);
            assert!((e.next_time() - added).abs() < 1e-6 * interval, "at t = {t}");
        }
    }

    #[test]
    fn a_tiny_interval_or_a_huge_time_costs_no_loop() {
        let mut e = Every::after(1e-30, 0.0);
        e.pass(1.0);
        assert!(e.next_time() > 1.0 && e.next_time().is_finite());
        let mut e = Every::after(1e-300, 0.0);
        e.pass(1e10);
        assert_eq!(e.next, u64::MAX, "saturates");
        let e = Every::after(1e8, 0.0);
        assert!(!e.due(1.0));
    }

    #[test]
    fn resumes_at_the_recorded_event() {
        let mut e = Every::after(0.004, 0.0);
        e.pass(0.0301);
        let r = Every::resumed(0.004, e.next_time());
        assert_eq!(r, e);
    }
}
