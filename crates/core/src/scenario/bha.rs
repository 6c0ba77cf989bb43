//! The scenario's `bha` section: the string in dimensions, each given in SI (a number) or
//! with its unit (`"5 in"`, `"9843 ft"`, `"10 ppg"`, `"19.5 lbm/ft"`), from which
//! [`crate::model::bha`] derives the parameters.
//!
//! ```json
//! "bha": {"pipe": {"od": "5 in", "id": "4.276 in", "length": "9843 ft", "weight": "21.9 lbm/ft"},
//!         "collars_above": [{"od": "8 in", "id": "2.8125 in", "length": "400 ft"}],
//!         "collars_below": [{"od": "8 in", "id": "2.8125 in", "length": "90 ft"}],
//!         "bit": {"diameter": "12.25 in", "blades": 5}, "mud_density": "10 ppg"}
//! ```

use super::quantity::{self, Kind};
use super::{err, number, object};
use crate::error::Error;
use crate::model::bha::{Bha, Section, STABILIZER_UNDERGAUGE};
use crate::model::Params;
use crate::numbers::G;
use serde_json::{Map, Value};

const FIELDS: [&str; 7] = [
    "pipe",
    "collars_above",
    "collars_below",
    "bit",
    "stabilizer_diameter",
    "mud_density",
    "steel",
];
const SECTION_FIELDS: [&str; 5] = ["od", "id", "length", "mass_factor", "weight"];
const BIT_FIELDS: [&str; 2] = ["diameter", "blades"];
const STEEL_FIELDS: [&str; 3] = ["density", "shear_modulus", "youngs_modulus"];
/// The steel's shear modulus when the BHA does not give it, Pa (`docs/model.md` 9).
const SHEAR_MODULUS: f64 = 79.3e9;

/// The longest string or section a BHA takes, m.
const MAX_LENGTH: f64 = 20_000.0;
/// The largest mass over a section's body `rho A L` (heavy-weight pipe is about 1.6).
const MAX_MASS_FACTOR: f64 = 3.0;

/// Refuses `x` outside `[lo, hi]` (SI), naming `field`; `unit` ends the message.
fn within(field: &str, x: f64, lo: f64, hi: f64, unit: &str) -> Result<(), Error> {
    if !(lo..=hi).contains(&x) {
        return Err(err(
            field,
            format!("{} lies outside [{}, {}] {unit}", G(x), G(lo), G(hi)),
        ));
    }
    Ok(())
}

/// Refuses a member of `map` that is not in `known`, naming it and the known ones.
fn only(field: &str, map: &Map<String, Value>, known: &[&str]) -> Result<(), Error> {
    match map.keys().find(|k| !known.contains(&k.as_str())) {
        None => Ok(()),
        Some(k) => {
            let hint = crate::suggest::did_you_mean(k, known.iter().copied());
            Err(err(
                format!("{field}.{k}"),
                format!("unknown field{hint} (expected {})", known.join(", ")),
            ))
        }
    }
}

fn required<'a>(field: &str, map: &'a Map<String, Value>, key: &str) -> Result<&'a Value, Error> {
    map.get(key)
        .ok_or_else(|| err(format!("{field}.{key}"), "is required"))
}

fn positive(field: &str, v: &Value, kind: Kind) -> Result<f64, Error> {
    let x = quantity::parse(field, v, kind)?;
    if !(x > 0.0) {
        return Err(err(field, "must be positive"));
    }
    Ok(x)
}

fn section(field: &str, v: &Value, rho: f64, mass_factor: f64) -> Result<Section, Error> {
    let m = object(field, v)?;
    only(field, m, &SECTION_FIELDS)?;
    let outer_diameter = positive(
        &format!("{field}.od"),
        required(field, m, "od")?,
        Kind::Length,
    )?;
    let inner_diameter = match m.get("id") {
        Some(v) => quantity::parse(&format!("{field}.id"), v, Kind::Length)?,
        None => {
            return Err(err(
                format!("{field}.id"),
                "is required (0 for a solid bar)",
            ))
        }
    };
    if !(inner_diameter >= 0.0 && inner_diameter < outer_diameter) {
        return Err(err(
            format!("{field}.id"),
            "must lie in [0, od): the wall needs a thickness",
        ));
    }
    let length = positive(
        &format!("{field}.length"),
        required(field, m, "length")?,
        Kind::Length,
    )?;
    within(&format!("{field}.od"), outer_diameter, 0.01, 2.0, "m")?;
    within(
        &format!("{field}.length"),
        length,
        0.1,
        MAX_LENGTH,
        "m (the deepest wells are about 15 km)",
    )?;
    let mut s = Section {
        outer_diameter,
        inner_diameter,
        length,
        mass_factor,
    };
    match (m.get("mass_factor"), m.get("weight")) {
        (Some(_), Some(_)) => {
            return Err(err(
                format!("{field}.weight"),
                "give the mass factor or the weight per length, not both",
            ))
        }
        (Some(f), None) => {
            let f = number(&format!("{field}.mass_factor"), f)?;
            if !(f >= 1.0) {
                return Err(err(
                    format!("{field}.mass_factor"),
                    "must be at least 1 (the joints add mass to the body's)",
                ));
            }
            within(
                &format!("{field}.mass_factor"),
                f,
                1.0,
                MAX_MASS_FACTOR,
                "(joints and upsets add tens of percent)",
            )?;
            s.mass_factor = f;
        }
        (None, Some(w)) => {
            let f = format!("{field}.weight");
            let w = positive(&f, w, Kind::MassPerLength)?;
            let body = rho * s.area();
            if w < body {
                return Err(err(
                    f,
                    format!(
                        "{w:.3} kg/m is lighter than the body alone ({body:.3} kg/m from od, id and the steel): give the adjusted weight, joints included"
                    ),
                ));
            }
            s.mass_factor = w / body;
            if s.mass_factor > MAX_MASS_FACTOR {
                return Err(err(
                    f,
                    format!(
                        "{} kg/m is {} times the body's {body:.3} kg/m: at most {MAX_MASS_FACTOR} (joints and upsets add tens of percent)",
                        G(w),
                        G(s.mass_factor)
                    ),
                ));
            }
        }
        (None, None) => {}
    }
    Ok(s)
}

fn sections(field: &str, v: &Value, rho: f64) -> Result<Vec<Section>, Error> {
    let list = v
        .as_array()
        .ok_or_else(|| err(field, "must be an array of sections {od, id, length}"))?;
    if list.is_empty() {
        return Err(err(
            field,
            "needs at least one section: the model's upper and lower bodies are the collars",
        ));
    }
    list.iter()
        .enumerate()
        .map(|(i, s)| section(&format!("{field}[{i}]"), s, rho, 1.0))
        .collect()
}

/// The assembly of a `bha` section; the steel and mud it does not give are `params`'s.
pub fn parse(v: &Value, params: &Params) -> Result<Bha, Error> {
    let m = object("bha", v)?;
    only("bha", m, &FIELDS)?;
    let (mut rho, mut shear_modulus, mut youngs_modulus) = (
        params.string.steel_density,
        SHEAR_MODULUS,
        params.pipe.youngs_modulus,
    );
    if let Some(steel) = m.get("steel") {
        let s = object("bha.steel", steel)?;
        only("bha.steel", s, &STEEL_FIELDS)?;
        let get = |key: &str, kind: Kind, into: &mut f64| -> Result<(), Error> {
            if let Some(v) = s.get(key) {
                *into = positive(&format!("bha.steel.{key}"), v, kind)?;
            }
            Ok(())
        };
        get("density", Kind::Density, &mut rho)?;
        get("shear_modulus", Kind::Modulus, &mut shear_modulus)?;
        get("youngs_modulus", Kind::Modulus, &mut youngs_modulus)?;
        // Aluminium, titanium and steel strings all lie well inside these.
        within("bha.steel.density", rho, 1000.0, 20_000.0, "kg/m3")?;
        within("bha.steel.shear_modulus", shear_modulus, 1e9, 1e12, "Pa")?;
        within("bha.steel.youngs_modulus", youngs_modulus, 1e9, 1e12, "Pa")?;
    }
    // Without a mass factor or a weight the pipe keeps the parameter's (1.1 by default:
    // drill pipe has tool joints); a collar section has none.
    let pipe = section(
        "bha.pipe",
        required("bha", m, "pipe")?,
        rho,
        params.pipe.mass_factor,
    )?;
    let above = sections(
        "bha.collars_above",
        required("bha", m, "collars_above")?,
        rho,
    )?;
    let below = sections(
        "bha.collars_below",
        required("bha", m, "collars_below")?,
        rho,
    )?;
    let bit = object("bha.bit", required("bha", m, "bit")?)?;
    only("bha.bit", bit, &BIT_FIELDS)?;
    let bit_diameter = positive(
        "bha.bit.diameter",
        required("bha.bit", bit, "diameter")?,
        Kind::Length,
    )?;
    let blades = number("bha.bit.blades", required("bha.bit", bit, "blades")?)?;
    if !(blades >= 1.0 && blades <= 64.0 && blades.fract() == 0.0) {
        return Err(err(
            "bha.bit.blades",
            "must be a whole number of blades, 1 to 64",
        ));
    }
    // The bit drills the hole the string hangs in: wider than every tubular.
    let widest = above
        .iter()
        .chain(&below)
        .chain(std::iter::once(&pipe))
        .map(|s| s.outer_diameter)
        .fold(0.0, f64::max);
    let collars = above
        .iter()
        .chain(&below)
        .map(|s| s.outer_diameter)
        .fold(0.0, f64::max);
    if !(bit_diameter > widest) {
        return Err(err(
            "bha.bit.diameter",
            format!(
                "{} m must exceed the widest tubular's OD, {} m: the string hangs in the hole the bit drills",
                G(bit_diameter),
                G(widest)
            ),
        ));
    }
    let stabilizer_diameter = match m.get("stabilizer_diameter") {
        Some(v) => positive("bha.stabilizer_diameter", v, Kind::Length)?,
        None => (bit_diameter - STABILIZER_UNDERGAUGE).max(collars),
    };
    if !(stabilizer_diameter <= bit_diameter && stabilizer_diameter >= collars) {
        return Err(err(
            "bha.stabilizer_diameter",
            format!(
                "{} m must lie between the collars' OD, {} m, and the bit's diameter, {} m: a stabilizer stands off the collars and fits the hole",
                G(stabilizer_diameter),
                G(collars),
                G(bit_diameter)
            ),
        ));
    }
    let mud_density = match m.get("mud_density") {
        Some(v) => {
            let x = quantity::parse("bha.mud_density", v, Kind::Density)?;
            // The heaviest muds are about 2.6 sg (22 ppg); a mud as dense as the steel
            // would float the string.
            within(
                "bha.mud_density",
                x,
                0.0,
                3000.0_f64.min(0.9 * rho),
                "kg/m3",
            )?;
            x
        }
        None => params.mud_density,
    };
    Ok(Bha {
        pipe,
        above,
        below,
        bit_diameter,
        blades: blades as i32,
        stabilizer_diameter,
        mud_density,
        steel_density: rho,
        shear_modulus,
        youngs_modulus,
    })
}
