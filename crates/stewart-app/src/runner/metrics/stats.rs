//! Running RMS, largest and last magnitude of a series, accumulated one
//! value at a time so that nothing of a run need be kept.

/// RMS, largest magnitude and last magnitude of the values pushed so far.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    sum_of_squares: f64,
    max: f64,
    last: f64,
    count: usize,
}

impl Stats {
    /// Adds one value.
    pub fn push(&mut self, value: f64) {
        self.sum_of_squares += value * value;
        self.max = self.max.max(value.abs());
        self.last = value.abs();
        self.count += 1;
    }

    /// `(rms, max, final)`; zeros when nothing was pushed.
    pub fn summary(&self) -> (f64, f64, f64) {
        if self.count == 0 {
            return (0.0, 0.0, 0.0);
        }
        (
            (self.sum_of_squares / self.count as f64).sqrt(),
            self.max,
            self.last,
        )
    }

    /// How many values were pushed.
    pub fn count(&self) -> usize {
        self.count
    }

    /// RMS of the values; zero when nothing was pushed.
    pub fn rms(&self) -> f64 {
        self.summary().0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summarises_as_the_whole_series_would() {
        let values = [0.3, -1.2, 0.5, -0.1];
        let mut s = Stats::default();
        assert_eq!(s.summary(), (0.0, 0.0, 0.0));
        for v in values {
            s.push(v);
        }
        let rms = (values.iter().map(|v| v * v).sum::<f64>() / 4.0).sqrt();
        assert_eq!(s.summary(), (rms, 1.2, 0.1));
    }
}
