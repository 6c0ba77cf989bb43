//! A layered formation from its JSON document (`docs/variables.md`, `formation`):
//! `{"top": m, "repeat": bool, "layers": [{"thickness": m, "epsilon": Pa, "sigma": Pa,
//! "mu": -}, ...]}`. Every rejection is an [`Error::Scenario`] naming the layer and the
//! field. The parameters' side (which rock lies above, which profile and height the bit
//! has) comes in as arguments, so that the formation knows nothing of `Params`.

use super::super::profile::Profile;
use super::super::rock::Rock;
use super::layers::{Layered, MAX_LAYERS_UNDER_BIT};
use super::Formation;
use crate::error::Error;
use serde_json::Value;

/// Largest depth (top, thickness) a formation may name, m: far beyond any well, and far
/// inside the range where depths keep millimetre precision.
const MAX_DEPTH: f64 = 1e6;

fn ferr(field: impl Into<String>, message: impl Into<String>) -> Error {
    Error::Scenario {
        field: field.into(),
        message: message.into(),
    }
}

fn field_number(
    obj: &serde_json::Map<String, Value>,
    path: &str,
    key: &str,
) -> Result<Option<f64>, Error> {
    match obj.get(key) {
        None => Ok(None),
        Some(v) => match v.as_f64() {
            Some(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(ferr(format!("{path}.{key}"), "must be a finite number")),
        },
    }
}

impl Formation {
    /// The layered formation the JSON document `doc` describes, under the homogeneous rock
    /// `above` (layer -1), for a bit of `profile` and height `bit_height` (m): thinner
    /// layers than `bit_height / 10 000` are refused.
    pub fn parse(
        doc: &str,
        above: Rock,
        profile: Profile,
        bit_height: f64,
    ) -> Result<Formation, Error> {
        let doc: Value = crate::json::parse(doc).map_err(|e| {
            ferr(
                "formation",
                format!(
                    "not valid JSON at line {} column {}: {e}",
                    e.line(),
                    e.column()
                ),
            )
        })?;
        let obj = doc.as_object().ok_or_else(|| {
            ferr(
                "formation",
                "must be an object {\"top\", \"repeat\", \"layers\"}",
            )
        })?;
        for key in obj.keys() {
            if !matches!(key.as_str(), "top" | "repeat" | "layers") {
                return Err(ferr(
                    format!("formation.{key}"),
                    "unknown field (expected top, repeat, layers)",
                ));
            }
        }
        let top = field_number(obj, "formation", "top")?.unwrap_or(0.0);
        if top.abs() > MAX_DEPTH {
            return Err(ferr(
                "formation.top",
                format!("must lie within +-{MAX_DEPTH} m of the initial bit tip"),
            ));
        }
        let repeat = match obj.get("repeat") {
            None => false,
            Some(Value::Bool(b)) => *b,
            Some(_) => return Err(ferr("formation.repeat", "must be true or false")),
        };
        let list = obj
            .get("layers")
            .ok_or_else(|| ferr("formation.layers", "missing: give at least one layer"))?
            .as_array()
            .ok_or_else(|| ferr("formation.layers", "must be an array of layers"))?;
        if list.is_empty() {
            return Err(ferr("formation.layers", "must hold at least one layer"));
        }
        let mut layers = Vec::with_capacity(list.len());
        for (i, layer) in list.iter().enumerate() {
            let path = format!("formation.layers[{i}]");
            let o = layer
                .as_object()
                .ok_or_else(|| ferr(&path, "must be an object"))?;
            for key in o.keys() {
                if !matches!(
                    key.as_str(),
                    "thickness" | "epsilon" | "sigma" | "mu" | "abrasiveness"
                ) {
                    return Err(ferr(
                        format!("{path}.{key}"),
                        "unknown field (expected thickness, epsilon, sigma, mu, abrasiveness)",
                    ));
                }
            }
            let get = |key: &str| -> Result<f64, Error> {
                field_number(o, &path, key)?.ok_or_else(|| ferr(format!("{path}.{key}"), "missing"))
            };
            let thickness = get("thickness")?;
            let rock = Rock {
                epsilon: get("epsilon")?,
                sigma: get("sigma")?,
                mu: get("mu")?,
                abrasiveness: field_number(o, &path, "abrasiveness")?
                    .unwrap_or(super::super::rock::reference_abrasiveness()),
            };
            if thickness > MAX_DEPTH {
                return Err(ferr(
                    format!("{path}.thickness"),
                    format!("must be at most {MAX_DEPTH} m"),
                ));
            }
            if thickness * MAX_LAYERS_UNDER_BIT <= bit_height {
                return Err(ferr(
                    format!("{path}.thickness"),
                    format!("must be positive and at least bit.height / {MAX_LAYERS_UNDER_BIT}"),
                ));
            }
            if rock.epsilon <= 0.0 {
                return Err(ferr(format!("{path}.epsilon"), "must be positive"));
            }
            if rock.sigma < 0.0 {
                return Err(ferr(format!("{path}.sigma"), "must not be negative"));
            }
            if rock.mu < 0.0 {
                return Err(ferr(format!("{path}.mu"), "must not be negative"));
            }
            if rock.abrasiveness < 0.0 {
                return Err(ferr(format!("{path}.abrasiveness"), "must not be negative"));
            }
            layers.push((thickness, rock));
        }
        Ok(Formation::Layered(Layered::new(
            top, repeat, layers, above, profile, bit_height,
        )))
    }
}
