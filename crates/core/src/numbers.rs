//! Numbers in messages, in the style of C's `%g`: plain decimals for ordinary magnitudes,
//! exponent notation for very small and very large ones, so that an error about 1e-300
//! does not spell out 300 zeros. Unlike `%g` no digit is dropped: the shortest text that
//! reads back as the same `f64`, so a message quotes exactly the value it refused.

use std::fmt;

/// A number formatted for a message: `G(x)` in a `format!` (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct G(pub f64);

impl fmt::Display for G {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let a = x.abs();
        // `%g` switches to the exponent form below 1e-4 and from 10^precision on; at its
        // default precision of 6 a hookload of 1e8 N reads 1e+08: here 1e8.
        if a == 0.0 || !a.is_finite() || (1e-4..1e7).contains(&a) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::G;

    /// Short for every magnitude, `%g`'s switch points, and the same bits read back.
    #[test]
    fn numbers_are_short_and_exact() {
        let cases = [
            (0.0, "0"),
            (-0.0, "-0"),
            (1e-300, "1e-300"),
            (5e-324, "5e-324"),
            (1e-4, "0.0001"),
            (9.9e-5, "9.9e-5"),
            (420e3, "420000"),
            (9_999_999.0, "9999999"),
            (1e7, "1e7"),
            (-1e9, "-1e9"),
            (1e308, "1e308"),
            (f64::MAX, "1.7976931348623157e308"),
            (0.1 + 0.2, "0.30000000000000004"),
            (f64::INFINITY, "inf"),
        ];
        for (x, text) in cases {
            assert_eq!(G(x).to_string(), text);
            let back: f64 = G(x).to_string().parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{text}");
        }
        assert_eq!(G(f64::NAN).to_string(), "NaN");
    }
}
