//! The rock under the bit (`docs/model.md` 5): homogeneous rock, or horizontal layers below a
//! top depth, optionally repeated. Each layer the bit spans owns the radial interval of the
//! blade points at its depths, found with the profile's inverse; the bit-rock laws then
//! use the layer-weighted sums of [`RockUnderBit`], so any number of layers under the bit
//! works, layers thinner than the bit height included.
//!
//! Depths are measured down from the initial bit tip. Above `top` the homogeneous
//! `rock.*` applies (layer index -1); without `repeat` the last layer extends downward.

use super::params::Params;
use super::profile::Profile;
use crate::error::Error;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// One rock's properties.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rock {
    /// Intrinsic specific energy `epsilon`, Pa.
    pub epsilon: f64,
    /// Wear-flat contact pressure `sigma`, Pa.
    pub sigma: f64,
    /// Wear-flat friction coefficient `mu`, -.
    pub mu: f64,
}

/// The rock properties integrated over the blade radius at one bit position: sums over
/// the radial intervals `[rho_lo, rho_hi]` each layer owns. For homogeneous rock these are
/// `epsilon`, `epsilon`, `sigma` and `mu sigma`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RockUnderBit {
    /// `sum_k epsilon_k (rho_hi - rho_lo)`, Pa: weights the axial cutting force.
    pub epsilon_axial: f64,
    /// `sum_k epsilon_k (rho_hi^2 - rho_lo^2)`, Pa: weights the cutting torque.
    pub epsilon_torque: f64,
    /// `sum_k sigma_k (rho_hi - rho_lo)`, Pa: weights the wear-flat force.
    pub sigma_axial: f64,
    /// `sum_k mu_k sigma_k (rho_hi^2 - rho_lo^2)`, Pa: weights the friction torque.
    pub mu_sigma_torque: f64,
    /// Index of the layer at the bit tip (-1 above the formation's top; 0 for homogeneous rock).
    pub layer: i32,
    /// Radius (over `a`) inside which the blade lies in the tip's layer: 0 as the tip
    /// enters a layer, 1 once the whole bit is in it.
    pub boundary_radius: f64,
    /// Repetition of the layer sequence the tip is in (0 without `repeat`, -1 above the top).
    pub period: i64,
}

impl RockUnderBit {
    /// The whole bit in one rock.
    pub fn homogeneous(rock: Rock, layer: i32) -> Self {
        RockUnderBit {
            epsilon_axial: rock.epsilon,
            epsilon_torque: rock.epsilon,
            sigma_axial: rock.sigma,
            mu_sigma_torque: rock.mu * rock.sigma,
            layer,
            boundary_radius: 1.0,
            period: 0,
        }
    }
}

/// The part of the bit in one layer at one bit position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayerSpan {
    /// Layer index (-1 above the top).
    pub layer: i32,
    /// Its rock.
    pub rock: Rock,
    /// Radial interval `[rho_lo, rho_hi]` of the blade in it.
    pub rho: (f64, f64),
}

/// Horizontal layers below a top depth.
#[derive(Debug, Clone, PartialEq)]
pub struct Layered {
    top: f64,
    repeat: bool,
    layers: Vec<(f64, Rock)>,
    /// Depth of each layer's top below `top`, and the period at the end.
    offsets: Vec<f64>,
    above: Rock,
    profile: Profile,
    height: f64,
}

/// The formation the bit drills.
#[derive(Debug, Clone, PartialEq)]
pub enum Formation {
    /// One rock everywhere.
    Homogeneous(Rock),
    /// Layers.
    Layered(Layered),
}

/// Fewest-thickness guard: at most this many layers under the bit at once.
const MAX_LAYERS_UNDER_BIT: f64 = 10_000.0;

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
    /// The formation of the parameters: homogeneous `rock.*` when `formation` is empty,
    /// else the layered formation its JSON describes. Errors name the layer and the field.
    pub fn from_params(params: &Params) -> Result<Formation, Error> {
        let above = Rock {
            epsilon: params.rock.epsilon,
            sigma: params.rock.sigma,
            mu: params.rock.mu,
        };
        if params.formation.trim().is_empty() {
            return Ok(Formation::Homogeneous(above));
        }
        let profile = Profile::from_params(params.bit.profile, &params.bit.profile_table)?;
        let doc: Value = serde_json::from_str(&params.formation).map_err(|e| {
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
                if !matches!(key.as_str(), "thickness" | "epsilon" | "sigma" | "mu") {
                    return Err(ferr(
                        format!("{path}.{key}"),
                        "unknown field (expected thickness, epsilon, sigma, mu)",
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
            };
            if thickness > MAX_DEPTH {
                return Err(ferr(
                    format!("{path}.thickness"),
                    format!("must be at most {MAX_DEPTH} m"),
                ));
            }
            if thickness * MAX_LAYERS_UNDER_BIT <= params.bit.height {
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
            layers.push((thickness, rock));
        }
        let mut offsets = Vec::with_capacity(layers.len() + 1);
        let mut depth = 0.0;
        offsets.push(0.0);
        for (t, _) in &layers {
            depth += t;
            offsets.push(depth);
        }
        Ok(Formation::Layered(Layered {
            top,
            repeat,
            layers,
            offsets,
            above,
            profile,
            height: params.bit.height,
        }))
    }

    /// Number of layers in the description (1 for homogeneous rock).
    pub fn layer_count(&self) -> usize {
        match self {
            Formation::Homogeneous(_) => 1,
            Formation::Layered(l) => l.layers.len(),
        }
    }

    /// Whether the layer sequence repeats.
    pub fn repeats(&self) -> bool {
        matches!(self, Formation::Layered(l) if l.repeat)
    }

    /// Visits the layers under a bit with its tip at `tip` (m below the initial tip), from
    /// the shallowest (outer blade) to the one at the tip, with the radii each owns.
    pub fn for_each_span(&self, tip: f64, mut visit: impl FnMut(LayerSpan)) -> i64 {
        match self {
            Formation::Homogeneous(rock) => {
                visit(LayerSpan {
                    layer: 0,
                    rock: *rock,
                    rho: (0.0, 1.0),
                });
                0
            }
            Formation::Layered(l) => l.for_each_span(tip, visit),
        }
    }

    /// The rock under the bit with its tip at `tip`. Adjacent layers of identical rock are
    /// merged first, so a bit wholly in one rock gets that rock's values exactly.
    #[inline]
    pub fn under_bit(&self, tip: f64) -> RockUnderBit {
        if let Formation::Homogeneous(rock) = self {
            return RockUnderBit::homogeneous(*rock, 0);
        }
        let mut sum = RockUnderBit {
            epsilon_axial: 0.0,
            epsilon_torque: 0.0,
            sigma_axial: 0.0,
            mu_sigma_torque: 0.0,
            layer: 0,
            boundary_radius: 1.0,
            period: 0,
        };
        let mut run: Option<(Rock, f64, f64)> = None;
        let add = |sum: &mut RockUnderBit, rock: Rock, lo: f64, hi: f64| {
            let (d1, d2) = (hi - lo, hi * hi - lo * lo);
            sum.epsilon_axial += rock.epsilon * d1;
            sum.epsilon_torque += rock.epsilon * d2;
            sum.sigma_axial += rock.sigma * d1;
            sum.mu_sigma_torque += rock.mu * rock.sigma * d2;
        };
        let mut last = None;
        let period = self.for_each_span(tip, |span| {
            last = Some(span);
            let (lo, hi) = span.rho;
            run = match run {
                Some((rock, run_lo, run_hi)) if rock == span.rock && run_lo == hi => {
                    Some((rock, lo, run_hi))
                }
                Some((rock, run_lo, run_hi)) => {
                    add(&mut sum, rock, run_lo, run_hi);
                    Some((span.rock, lo, hi))
                }
                None => Some((span.rock, lo, hi)),
            };
        });
        if let Some((rock, lo, hi)) = run {
            add(&mut sum, rock, lo, hi);
        }
        let tip_span = last.expect("some layer lies at the tip");
        sum.layer = tip_span.layer;
        sum.boundary_radius = tip_span.rho.1;
        sum.period = period;
        sum
    }
}

impl Layered {
    fn period(&self) -> f64 {
        *self.offsets.last().expect("at least one layer")
    }

    /// Segment `(index, top, bottom)` of layer `k` in repetition `p`.
    fn segment(&self, p: i64, k: usize) -> (f64, f64) {
        let base = self.top + p as f64 * self.period();
        let bottom = if k + 1 < self.layers.len() {
            base + self.offsets[k + 1]
        } else if self.repeat {
            // The very expression of the next repetition's top, so that the two meet exactly.
            self.top + (p + 1) as f64 * self.period()
        } else {
            f64::INFINITY
        };
        (base + self.offsets[k], bottom)
    }

    /// `(p, k)` of the layer containing depth `x` (below `top`).
    fn locate(&self, x: f64) -> (i64, usize) {
        let y = x - self.top;
        let (p, r) = if self.repeat {
            let p = (y / self.period()).floor();
            (p as i64, y - p * self.period())
        } else {
            (0, y)
        };
        let k = self.offsets[1..]
            .partition_point(|&o| o <= r)
            .min(self.layers.len() - 1);
        (p, k)
    }

    fn for_each_span(&self, tip: f64, mut visit: impl FnMut(LayerSpan)) -> i64 {
        let b = self.height;
        let shallowest = tip - b;
        let g = |depth: f64| self.profile.radius_below((tip - depth) / b);
        // Above the formation.
        if shallowest < self.top {
            let lo = g(self.top);
            visit(LayerSpan {
                layer: -1,
                rock: self.above,
                rho: (lo, 1.0),
            });
            if tip < self.top {
                return -1;
            }
        }
        let (mut p, mut k) = self.locate(shallowest.max(self.top));
        // At most MAX_LAYERS_UNDER_BIT layers fit under the bit (validated thicknesses);
        // the cap only bites where depths have lost their precision (a tip or top so far
        // out that a layer is below one ulp), and then the current layer counts as the tip's.
        let mut budget = MAX_LAYERS_UNDER_BIT as usize + 2 * self.layers.len() + 2;
        loop {
            let (top, bottom) = self.segment(p, k);
            let (lo, hi) = (g(bottom), g(top));
            budget -= 1;
            let at_tip = bottom > tip || budget == 0;
            if hi > lo || at_tip {
                visit(LayerSpan {
                    layer: k as i32,
                    rock: self.layers[k].1,
                    rho: (lo, hi),
                });
            }
            if at_tip {
                return p;
            }
            k += 1;
            if k == self.layers.len() {
                k = 0;
                p += 1;
            }
        }
    }
}
