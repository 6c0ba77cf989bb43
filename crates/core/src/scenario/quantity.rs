//! Quantities with their unit stated: a bare JSON number is SI, a string `"12.25 in"` names
//! its unit from a closed list per kind (never guessed). Units whose factor to SI is an exact
//! decimal (in, ft, mm, lbm) or a quotient of two (ppg, lbm/ft, psi) convert with one
//! rounding: `"5 in"` is the double nearest 0.127 m, the very value of the SI literal
//! `0.127`, and `"10 ppg"` the double nearest 1198.264 273 168 966... kg/m3.

use super::err;
use crate::error::Error;
use serde_json::Value;

/// What a field measures, and so which units it takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// m.
    Length,
    /// kg/m3.
    Density,
    /// kg/m.
    MassPerLength,
    /// Pa.
    Modulus,
}

/// A unit's factor to SI: `numerator / denominator`, each an exact decimal string.
struct Unit {
    name: &'static str,
    numerator: &'static str,
    denominator: &'static str,
}

const fn exact(name: &'static str, factor: &'static str) -> Unit {
    Unit {
        name,
        numerator: factor,
        denominator: "1",
    }
}

// The international inch, foot and pound (exact by definition); the US gallon is 231 in3.
const LENGTH: &[Unit] = &[
    exact("m", "1"),
    exact("mm", "0.001"),
    exact("cm", "0.01"),
    exact("in", "0.0254"),
    exact("ft", "0.3048"),
];
const DENSITY: &[Unit] = &[
    exact("kg/m3", "1"),
    exact("g/cm3", "1000"),
    exact("sg", "1000"),
    Unit {
        name: "ppg",
        numerator: "0.45359237",
        denominator: "0.003785411784",
    },
    Unit {
        name: "lbm/ft3",
        numerator: "0.45359237",
        denominator: "0.028316846592",
    },
];
const MASS_PER_LENGTH: &[Unit] = &[
    exact("kg/m", "1"),
    Unit {
        name: "lbm/ft",
        numerator: "0.45359237",
        denominator: "0.3048",
    },
];
// psi: a pound-force (0.45359237 kg x 9.80665 m/s2) on a square inch (0.00064516 m2).
const MODULUS: &[Unit] = &[
    exact("Pa", "1"),
    exact("MPa", "1e6"),
    exact("GPa", "1e9"),
    Unit {
        name: "psi",
        numerator: "4.4482216152605",
        denominator: "0.00064516",
    },
];

fn units(kind: Kind) -> &'static [Unit] {
    match kind {
        Kind::Length => LENGTH,
        Kind::Density => DENSITY,
        Kind::MassPerLength => MASS_PER_LENGTH,
        Kind::Modulus => MODULUS,
    }
}

/// A decimal `digits x 10^exponent`, read from text like `12.25` or `1e-3`.
fn decimal(text: &str) -> Option<(u128, i32)> {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], text[i + 1..].parse::<i32>().ok()?),
        None => (text, 0),
    };
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    if whole.is_empty() && fraction.is_empty()
        || !whole
            .chars()
            .chain(fraction.chars())
            .all(|c| c.is_ascii_digit())
        || whole.len() + fraction.len() > 30
    {
        return None;
    }
    let digits = format!("{whole}{fraction}").parse::<u128>().ok()?;
    Some((digits, exponent.checked_sub(fraction.len() as i32)?))
}

/// `value x numerator / denominator`, three decimals, correctly rounded: the product is
/// exact in integers, the quotient is long division to 40 digits with a sticky digit for
/// a non-zero remainder, and the parser rounds the decimal once.
fn convert(value: (u128, i32), numerator: (u128, i32), denominator: (u128, i32)) -> Option<f64> {
    let (a, b) = (value.0.checked_mul(numerator.0)?, denominator.0);
    let exponent = value
        .1
        .checked_add(numerator.1)?
        .checked_sub(denominator.1)?;
    let (whole, mut rest) = (a / b, a % b);
    let mut digits = String::with_capacity(48);
    for _ in 0..40 {
        rest *= 10;
        digits.push(char::from(b'0' + (rest / b) as u8));
        rest %= b;
    }
    if rest != 0 {
        digits.push('1');
    }
    format!("{whole}.{digits}e{exponent}").parse().ok()
}

/// The SI value of `v` (a number, SI; or a string `"<number> <unit>"`), for `field`.
pub fn parse(field: &str, v: &Value, kind: Kind) -> Result<f64, Error> {
    let table = units(kind);
    let names = || table.iter().map(|u| u.name).collect::<Vec<_>>().join(", ");
    let x = match v {
        Value::Number(n) => n
            .as_f64()
            .ok_or_else(|| err(field, "must be a finite number"))?,
        Value::String(s) => {
            let (number, unit) = s.trim().split_once(char::is_whitespace).ok_or_else(|| {
                err(
                    field,
                    format!(
                        "`{s}`: give a number and its unit, e.g. \"12.25 in\" (units: {})",
                        names()
                    ),
                )
            })?;
            let unit = unit.trim();
            let u = table.iter().find(|u| u.name == unit).ok_or_else(|| {
                err(
                    field,
                    format!("`{unit}` is not a unit of this field (units: {})", names()),
                )
            })?;
            let (sign, digits) = match number.strip_prefix('-') {
                Some(rest) => (-1.0, rest),
                None => (1.0, number),
            };
            let value = decimal(digits)
                .ok_or_else(|| err(field, format!("`{number}` is not a decimal number")))?;
            let factor = |d: &str| decimal(d).expect("a unit table factor");
            let si = convert(value, factor(u.numerator), factor(u.denominator));
            sign * si.ok_or_else(|| err(field, format!("`{number}` has too many digits")))?
        }
        other => {
            return Err(err(
                field,
                format!(
                    "must be a number (SI) or a string like \"12.25 in\", not {}",
                    super::kind(other)
                ),
            ))
        }
    };
    if !x.is_finite() {
        return Err(err(field, "must be finite"));
    }
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn exact_units_give_the_si_literal() {
        for (text, si) in [
            ("5 in", 0.127),
            ("12.25 in", 0.31115),
            ("9843 ft", 3000.1464),
            ("2.8125 in", 0.0714375),
            ("108.6 mm", 0.1086),
            ("1.2 sg", 1200.0),
            ("7.85 g/cm3", 7850.0),
            ("79.3 GPa", 79.3e9),
        ] {
            let kind = match text.rsplit(' ').next().unwrap() {
                "sg" | "g/cm3" => Kind::Density,
                "GPa" => Kind::Modulus,
                _ => Kind::Length,
            };
            assert_eq!(parse("f", &json!(text), kind).unwrap(), si, "{text}");
        }
    }

    #[test]
    fn quotient_units_are_correctly_rounded() {
        // 1 lbm/gal = 119.826 427 316 41 kg/m3 ; 1 psi = 6 894.757 293 168 4 Pa (exact decimal quotients).
        let ppg = parse("f", &json!("10 ppg"), Kind::Density).unwrap();
        assert_eq!(ppg, 1198.2642731689664);
        let psi = parse("f", &json!("1 psi"), Kind::Modulus).unwrap();
        assert_eq!(psi, 6894.757293168362);
        let w = parse("f", &json!("19.5 lbm/ft"), Kind::MassPerLength).unwrap();
        assert_eq!(w, 29.0191968996063);
    }

    #[test]
    fn units_are_never_guessed() {
        for bad in [
            "5", "5 inch", "5 In", "5 kg/m3", "in 5", "5.5.5 in", "1e999 in",
        ] {
            let e = parse("bha.pipe.od", &json!(bad), Kind::Length)
                .unwrap_err()
                .to_string();
            assert!(e.contains("bha.pipe.od"), "{bad}: {e}");
        }
        assert_eq!(parse("f", &json!(0.127), Kind::Length).unwrap(), 0.127);
        assert_eq!(parse("f", &json!("-1 in"), Kind::Length).unwrap(), -0.0254);
    }
}
