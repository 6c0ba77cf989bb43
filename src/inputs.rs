//! Time-varying inputs (hookload, top-drive speed): a constant with an optional slope
//! (what an FMI importer sets, with `fmi2SetRealInputDerivatives`) or a piecewise-linear
//! table (what a scenario file gives). A zero-order hold is the same table with each
//! value repeated at the next row's time ([`InputSignal::held`]), so one representation
//! serves both and FMU states need no second kind.

use serde::{Deserialize, Serialize};

/// One input signal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum InputSignal {
    /// `value + slope * (t - from)`.
    Linear {
        /// Value at `from`.
        value: f64,
        /// First time derivative, per second.
        slope: f64,
        /// Reference time, s.
        from: f64,
    },
    /// Piecewise linear through `(t, value)` points sorted by time; held constant outside.
    Table(Vec<(f64, f64)>),
}

impl InputSignal {
    /// A constant signal.
    pub fn constant(value: f64) -> Self {
        InputSignal::Linear {
            value,
            slope: 0.0,
            from: 0.0,
        }
    }

    /// A zero-order hold through `(t, value)` points sorted by time: each value holds
    /// from its time until the next point's, where the next value takes over (at that
    /// instant already); the first value holds before the first point, the last after it.
    pub fn held(points: &[(f64, f64)]) -> Self {
        let mut table = Vec::with_capacity(2 * points.len());
        for (k, &(t, v)) in points.iter().enumerate() {
            if k > 0 {
                // The previous value up to this instant: a jump of zero duration, which
                // [`InputSignal::at`] never interpolates across (it takes the later row).
                table.push((t, points[k - 1].1));
            }
            table.push((t, v));
        }
        InputSignal::Table(table)
    }

    /// The value at time `t` (NaN for an empty table, which [`InputSignal::is_finite`]
    /// refuses before any use; a decoded state cannot make this panic).
    #[inline]
    pub fn at(&self, t: f64) -> f64 {
        match self {
            InputSignal::Linear { value, slope, from } => {
                if *slope == 0.0 {
                    *value
                } else {
                    value + slope * (t - from)
                }
            }
            InputSignal::Table(points) => {
                let k = points.partition_point(|p| p.0 <= t);
                if points.is_empty() {
                    f64::NAN
                } else if k == 0 {
                    points[0].1
                } else if k == points.len() {
                    points[k - 1].1
                } else {
                    let (t0, v0) = points[k - 1];
                    let (t1, v1) = points[k];
                    v0 + (v1 - v0) * (t - t0) / (t1 - t0)
                }
            }
        }
    }

    /// True if every value the signal can take is finite.
    pub fn is_finite(&self) -> bool {
        match self {
            InputSignal::Linear { value, slope, from } => {
                value.is_finite() && slope.is_finite() && from.is_finite()
            }
            InputSignal::Table(points) => {
                !points.is_empty() && points.iter().all(|p| p.0.is_finite() && p.1.is_finite())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_signal_steps_at_each_point_and_a_table_interpolates() {
        let points = [(0.0, 1.0), (1.0, 3.0), (2.0, -1.0)];
        let held = InputSignal::held(&points);
        let linear = InputSignal::Table(points.to_vec());
        for (t, hold, lin) in [
            (-1.0, 1.0, 1.0),
            (0.0, 1.0, 1.0),
            (0.5, 1.0, 2.0),
            (0.999, 1.0, 2.998),
            (1.0, 3.0, 3.0),
            (1.5, 3.0, 1.0),
            (2.0, -1.0, -1.0),
            (9.0, -1.0, -1.0),
        ] {
            assert_eq!(held.at(t), hold, "held at {t}");
            assert!((linear.at(t) - lin).abs() < 1e-12, "linear at {t}");
        }
    }

    #[test]
    fn an_empty_table_is_not_finite_and_reads_nan() {
        let empty = InputSignal::Table(Vec::new());
        assert!(!empty.is_finite());
        assert!(empty.at(1.0).is_nan());
    }
}
