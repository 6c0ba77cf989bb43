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
                row_value(points, points.partition_point(|p| p.0 <= t), t)
            }
        }
    }

    /// [`InputSignal::at`] with a hint for a table: `row`, kept by the caller between
    /// calls, is the last lookup's row count `k` (the rows at or before its time), and is
    /// updated. It is taken where it (or the next row) still answers, checked with the very
    /// comparisons that define `k`: for a table sorted by time (see
    /// [`InputSignal::is_sorted`]; only such a table may be given a hint) exactly one `k`
    /// passes, the one the binary search finds, so the value is the same bits. A wrong
    /// hint costs the binary search. Steps move forward by less than a row mostly, so the
    /// lookup is O(1) where a long table (an input file's) takes ~13 halvings.
    #[inline]
    pub fn at_hinted(&self, t: f64, row: &mut usize) -> f64 {
        match self {
            InputSignal::Table(points) => table_at_hinted(points, t, row),
            _ => self.at(t),
        }
    }

    /// True for a constant with slope and for a table whose times do not decrease (every
    /// table a scenario, an input file or [`InputSignal::held`] makes): the signals whose
    /// lookup may take a hint ([`InputSignal::at_hinted`]).
    pub fn is_sorted(&self) -> bool {
        match self {
            InputSignal::Linear { .. } => true,
            InputSignal::Table(points) => points.windows(2).all(|w| w[0].0 <= w[1].0),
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

/// A lookup hint for one signal, kept beside it by its user (not part of the signal, so
/// neither saved nor compared): none for a constant (nothing to look up) and for a table
/// not sorted by time, which always takes the binary search.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RowHint(Option<usize>);

impl RowHint {
    /// A fresh hint for `signal`.
    pub fn for_signal(signal: &InputSignal) -> Self {
        let table = matches!(signal, InputSignal::Table(_));
        RowHint((table && signal.is_sorted()).then_some(0))
    }
}

impl InputSignal {
    /// [`InputSignal::at`], from `hint` where it may take one (the same bits either way).
    /// Always inlined: the step's two instances (`sim/step/mod.rs`) both call it, and the
    /// inliner then left it a call.
    #[inline(always)]
    pub fn at_with(&self, t: f64, hint: &mut RowHint) -> f64 {
        // The signal's kind first: a line (what the default scenario and an importer set)
        // never reads the hint.
        match (self, &mut hint.0) {
            (InputSignal::Linear { .. }, _) => self.at(t),
            (InputSignal::Table(points), Some(row)) => table_at_hinted(points, t, row),
            (InputSignal::Table(_), None) => self.at(t),
        }
    }
}

impl InputSignal {
    /// [`InputSignal::at_with`] at `t0`, then at `t1` (the same bits, the same hint
    /// updates): a constant is tested once and answers both. Always inlined (as
    /// [`InputSignal::at_with`]).
    #[inline(always)]
    pub fn at_two_with(&self, [t0, t1]: [f64; 2], hint: &mut RowHint) -> [f64; 2] {
        match (self, &mut hint.0) {
            (InputSignal::Linear { value, slope, .. }, _) if *slope == 0.0 => [*value; 2],
            (InputSignal::Table(points), Some(row)) => [
                table_at_hinted(points, t0, row),
                table_at_hinted(points, t1, row),
            ],
            _ => [self.at(t0), self.at(t1)],
        }
    }
}

/// [`InputSignal::at_hinted`] of a table.
#[inline]
fn table_at_hinted(points: &[(f64, f64)], t: f64, row: &mut usize) -> f64 {
    let n = points.len();
    // The binary search's own predicate (a NaN time is at or before no row).
    let at_or_before = |p: &(f64, f64)| p.0 <= t;
    let answers = |k: usize| {
        k <= n && (k == 0 || at_or_before(&points[k - 1])) && (k == n || !at_or_before(&points[k]))
    };
    let k = if answers(*row) {
        *row
    } else if answers(*row + 1) {
        *row + 1
    } else {
        points.partition_point(at_or_before)
    };
    *row = k;
    row_value(points, k, t)
}

/// The value of a table at time `t` with `k` rows at or before it (NaN for an empty table).
#[inline]
fn row_value(points: &[(f64, f64)], k: usize, t: f64) -> f64 {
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
    fn a_hinted_lookup_equals_the_binary_search_bit_for_bit() {
        // A held table (repeated times), a linear one, times forward in small and large
        // strides, backward, before the first row, after the last, and a stale hint.
        let rows: Vec<(f64, f64)> = (0..50).map(|i| (0.1 * i as f64, (i * i) as f64)).collect();
        for signal in [InputSignal::held(&rows), InputSignal::Table(rows.clone())] {
            assert!(signal.is_sorted());
            let mut row = 0;
            let mut times: Vec<f64> = (0..2000).map(|i| -0.3 + 3e-3 * i as f64).collect();
            times.extend([5.5, 4.9, 0.2, 0.1, 0.1, -1.0, 3.0, 3.0 + 1e-17, 2.0]);
            for t in times {
                let (hinted, searched) = (signal.at_hinted(t, &mut row), signal.at(t));
                assert_eq!(hinted.to_bits(), searched.to_bits(), "at {t}");
            }
            row = 1_000;
            assert_eq!(signal.at_hinted(1.05, &mut row), signal.at(1.05));
        }
        assert!(!InputSignal::Table(vec![(1.0, 0.0), (0.0, 1.0)]).is_sorted());
    }

    #[test]
    fn two_lookups_at_once_equal_two_in_turn_bit_for_bit() {
        let rows: Vec<(f64, f64)> = (0..20).map(|i| (0.1 * i as f64, (i * i) as f64)).collect();
        let signals = [
            InputSignal::constant(3.5),
            InputSignal::Linear {
                value: 2.0,
                slope: -0.3,
                from: 0.7,
            },
            InputSignal::held(&rows),
            InputSignal::Table(rows.clone()),
            InputSignal::Table(vec![(1.0, 0.0), (0.0, 1.0)]),
        ];
        for signal in signals {
            let (mut one, mut two) = (RowHint::for_signal(&signal), RowHint::for_signal(&signal));
            for i in 0..300 {
                let t = -0.2 + 8e-3 * i as f64;
                let times = [t + 1e-3, t + 2e-3];
                let pair = signal.at_two_with(times, &mut two);
                let apart = times.map(|t| signal.at_with(t, &mut one));
                assert_eq!(pair.map(f64::to_bits), apart.map(f64::to_bits), "at {t}");
                assert_eq!(one, two);
            }
        }
    }

    #[test]
    fn an_empty_table_is_not_finite_and_reads_nan() {
        let empty = InputSignal::Table(Vec::new());
        assert!(!empty.is_finite());
        assert!(empty.at(1.0).is_nan());
    }
}
