//! The allowed values of a number in the variable table: the bounds that
//! `Params::validate` checks and the `min`/`max` of the model descriptions.

use crate::numbers::G;

/// One end of a range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    /// The value.
    pub value: f64,
    /// Whether the value itself is allowed (the model descriptions can only say
    /// inclusive: an exclusive bound appears there as the bound itself).
    pub inclusive: bool,
}

/// The allowed values of a number, with an optional reason shown with the error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower end.
    pub min: Option<Bound>,
    /// Upper end.
    pub max: Option<Bound>,
    /// Why the range is what it is (empty: obvious).
    pub why: &'static str,
}

impl Range {
    /// Every finite value.
    pub const ANY: Range = Range {
        min: None,
        max: None,
        why: "",
    };
    /// `> x`.
    pub const fn above(x: f64) -> Range {
        Range {
            min: Some(Bound {
                value: x,
                inclusive: false,
            }),
            ..Range::ANY
        }
    }
    /// `>= x`.
    pub const fn at_least(x: f64) -> Range {
        Range {
            min: Some(Bound {
                value: x,
                inclusive: true,
            }),
            ..Range::ANY
        }
    }
    /// `[a, b]`.
    pub const fn between(a: f64, b: f64) -> Range {
        Range {
            min: Some(Bound {
                value: a,
                inclusive: true,
            }),
            max: Some(Bound {
                value: b,
                inclusive: true,
            }),
            why: "",
        }
    }
    /// The same range with a reason.
    pub const fn because(self, why: &'static str) -> Range {
        Range { why, ..self }
    }

    /// The bounds a model description can declare, `(min, max)`: FMI's `min` and `max`
    /// are inclusive, so an exclusive bound is declared as the nearest value inside it
    /// (`> 0` as `min="5e-324"`, the smallest positive double), which the range accepts.
    pub fn declarable(&self) -> (Option<f64>, Option<f64>) {
        let inside = |b: Bound, up: bool| {
            if b.inclusive {
                b.value
            } else {
                next_toward(b.value, up)
            }
        };
        (
            self.min.map(|b| inside(b, true)),
            self.max.map(|b| inside(b, false)),
        )
    }

    /// Whether `x` lies in the range (NaN never does).
    #[inline]
    pub fn contains(&self, x: f64) -> bool {
        let lo = self
            .min
            .is_none_or(|b| x > b.value || (b.inclusive && x == b.value));
        let hi = self
            .max
            .is_none_or(|b| x < b.value || (b.inclusive && x == b.value));
        lo && hi && !x.is_nan()
    }

    /// The rule in words: "must be positive", "must lie in [0, 1]", ...
    pub fn rule(&self) -> String {
        let rule = match (self.min, self.max) {
            (None, None) => "must be a finite number".to_string(),
            (Some(b), None) if b.value == 0.0 && !b.inclusive => "must be positive".into(),
            (Some(b), None) if b.value == 0.0 => "must not be negative".into(),
            (Some(b), None) if b.inclusive => format!("must be at least {}", G(b.value)),
            (Some(b), None) => format!("must be above {}", G(b.value)),
            (None, Some(b)) => format!("must be at most {}", G(b.value)),
            (Some(a), Some(b)) => format!(
                "must lie in {}{}, {}{}",
                if a.inclusive { '[' } else { '(' },
                G(a.value),
                G(b.value),
                if b.inclusive { ']' } else { ')' }
            ),
        };
        if self.why.is_empty() {
            rule
        } else {
            format!("{rule} ({})", self.why)
        }
    }
}

/// The double next to finite `x`, above it (`up`) or below it (`f64::next_up`, stable only
/// since Rust 1.86, above this crate's 1.85).
fn next_toward(x: f64, up: bool) -> f64 {
    if x == 0.0 {
        let tiny = f64::from_bits(1);
        return if up { tiny } else { -tiny };
    }
    let bits = x.to_bits();
    // Away from zero is one more in the magnitude's bits, toward it one less.
    if (x > 0.0) == up {
        f64::from_bits(bits + 1)
    } else {
        f64::from_bits(bits - 1)
    }
}
