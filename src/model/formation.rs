//! The rock under the bit: what the bit-rock laws need to know of the formation at one
//! position of the bit tip. Homogeneous rock is the one-layer case; the layered
//! formations of `MODEL.md` 5 plug in behind the same [`RockUnderBit`].

use super::params::RockParams;

/// One rock layer's properties.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rock {
    /// Intrinsic specific energy `epsilon`, Pa.
    pub epsilon: f64,
    /// Wear-flat contact pressure `sigma`, Pa.
    pub sigma: f64,
    /// Wear-flat friction coefficient `mu`, -.
    pub mu: f64,
}

impl From<&RockParams> for Rock {
    fn from(r: &RockParams) -> Self {
        Rock {
            epsilon: r.epsilon,
            sigma: r.sigma,
            mu: r.mu,
        }
    }
}

/// The rock properties integrated over the blade radius at one bit position
/// (`MODEL.md` 5): sums over the radial intervals `[rho_lo, rho_hi]` each layer owns.
/// For homogeneous rock these are `epsilon`, `epsilon`, `sigma` and `mu sigma`.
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
    /// Index of the layer at the bit tip (0 for homogeneous rock).
    pub layer: i32,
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
        }
    }
}

/// The formation the bit drills.
#[derive(Debug, Clone, PartialEq)]
pub enum Formation {
    /// One rock everywhere.
    Homogeneous(Rock),
}

impl Formation {
    /// The rock under the bit with its tip at `tip_depth` (m below the initial tip).
    #[inline]
    pub fn under_bit(&self, _tip_depth: f64) -> RockUnderBit {
        match self {
            Formation::Homogeneous(rock) => RockUnderBit::homogeneous(*rock, 0),
        }
    }
}
