//! Time-varying inputs (hookload, top-drive speed): a constant with an optional slope
//! (what an FMI importer sets, with `fmi2SetRealInputDerivatives`) or a piecewise-linear
//! table (what a scenario file gives).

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

    /// The value at time `t`.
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
                if k == 0 {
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
