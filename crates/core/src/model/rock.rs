//! The rock the bit-rock laws see (`docs/model.md` 5): one rock's properties, the part of
//! the bit in one layer, and the layer-weighted sums over the radial intervals each layer
//! owns under the bit ([`LayerSum`]), so that any number of layers under the bit works.
//! Plain data and arithmetic: the formation (`super::formation`) says which layers lie
//! under the bit, this file says how they add up.

use serde::{Deserialize, Serialize};

/// One rock's properties.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rock {
    /// Intrinsic specific energy `epsilon`, Pa.
    pub epsilon: f64,
    /// Wear-flat contact pressure `sigma`, Pa.
    pub sigma: f64,
    /// Wear-flat friction coefficient `mu`, -.
    pub mu: f64,
    /// Abrasiveness `A` of the rock to the cutters' wear flats, - (`docs/model.md` 12): the
    /// wear per unit friction work relative to the reference rock (1). Matters only with
    /// `bit.wear_coefficient > 0`.
    #[serde(default = "reference_abrasiveness")]
    pub abrasiveness: f64,
}

/// The reference rock's abrasiveness: a layer that does not give its own.
pub const fn reference_abrasiveness() -> f64 {
    1.0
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
    /// `sum_k A_k mu_k sigma_k (rho_hi^2 - rho_lo^2)`, Pa: the friction torque weighted by
    /// each layer's abrasiveness (the wear per unit friction work, `docs/model.md` 12).
    pub abrasion_torque: f64,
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
            abrasion_torque: rock.abrasiveness * (rock.mu * rock.sigma),
            layer,
            boundary_radius: 1.0,
            period: 0,
        }
    }

    /// The abrasiveness the flats' friction work sees, `A_bar = sum(A mu sigma rho^2) /
    /// sum(mu sigma rho^2)` (1 where nothing rubs).
    pub fn abrasiveness(&self) -> f64 {
        if self.mu_sigma_torque > 0.0 {
            self.abrasion_torque / self.mu_sigma_torque
        } else {
            1.0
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

/// The layer-weighted sums of [`RockUnderBit`], built span by span from the outer blade
/// (shallowest layer) inward. Adjacent spans of identical rock are merged before they are
/// weighted, so that a bit wholly in one rock gets exactly that rock's values however many
/// layer boundaries of equal rock it spans.
#[derive(Debug, Clone, Copy)]
pub struct LayerSum {
    sum: RockUnderBit,
    /// The run of identical rock not yet weighted: its rock and radial interval.
    run: Option<(Rock, f64, f64)>,
    /// The last span added (the tip's).
    last: Option<LayerSpan>,
}

impl Default for LayerSum {
    fn default() -> Self {
        LayerSum::new()
    }
}

impl LayerSum {
    /// No span yet.
    pub fn new() -> Self {
        LayerSum {
            sum: RockUnderBit {
                epsilon_axial: 0.0,
                epsilon_torque: 0.0,
                sigma_axial: 0.0,
                mu_sigma_torque: 0.0,
                abrasion_torque: 0.0,
                layer: 0,
                boundary_radius: 1.0,
                period: 0,
            },
            run: None,
            last: None,
        }
    }

    /// Weights `rock` over the radial interval `[lo, hi]`.
    #[inline]
    fn weigh(&mut self, rock: Rock, lo: f64, hi: f64) {
        let (d1, d2) = (hi - lo, hi * hi - lo * lo);
        self.sum.epsilon_axial += rock.epsilon * d1;
        self.sum.epsilon_torque += rock.epsilon * d2;
        self.sum.sigma_axial += rock.sigma * d1;
        self.sum.mu_sigma_torque += rock.mu * rock.sigma * d2;
        self.sum.abrasion_torque += rock.abrasiveness * (rock.mu * rock.sigma * d2);
    }

    /// Adds the next span inward (its `rho.1` is the previous span's `rho.0`).
    #[inline]
    pub fn add(&mut self, span: LayerSpan) {
        self.last = Some(span);
        let (lo, hi) = span.rho;
        self.run = match self.run {
            Some((rock, run_lo, run_hi)) if rock == span.rock && run_lo == hi => {
                Some((rock, lo, run_hi))
            }
            Some((rock, run_lo, run_hi)) => {
                self.weigh(rock, run_lo, run_hi);
                Some((span.rock, lo, hi))
            }
            None => Some((span.rock, lo, hi)),
        };
    }

    /// The sums, with the tip's layer and boundary radius from the last span and the
    /// repetition `period` the tip is in.
    #[inline]
    pub fn finish(mut self, period: i64) -> RockUnderBit {
        if let Some((rock, lo, hi)) = self.run {
            self.weigh(rock, lo, hi);
        }
        let tip = self.last.expect("some layer lies at the tip");
        self.sum.layer = tip.layer;
        self.sum.boundary_radius = tip.rho.1;
        self.sum.period = period;
        self.sum
    }
}
