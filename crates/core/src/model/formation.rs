//! The rock under the bit (`docs/model.md` 5): homogeneous rock, or horizontal layers below a
//! top depth, optionally repeated. Each layer the bit spans owns the radial interval of the
//! blade points at its depths, found with the profile's inverse; the bit-rock laws then
//! use the layer-weighted sums of [`RockUnderBit`] (`super::rock`), so any number of layers
//! under the bit works, layers thinner than the bit height included.
//!
//! The parts: the layer stack and its hinted lookup ([`layers`]), the construction from a
//! JSON document ([`parse`]; from the parameters, `Formation::from_params` in
//! `super::params`), the sums in `super::rock`.
//!
//! Depths are measured down from the initial bit tip. Above `top` the homogeneous
//! `rock.*` applies (layer index -1); without `repeat` the last layer extends downward.

pub mod layers;
pub mod parse;

pub use super::rock::{LayerSpan, LayerSum, Rock, RockUnderBit};
pub use layers::Layered;

/// The formation the bit drills.
#[derive(Debug, Clone, PartialEq)]
pub enum Formation {
    /// One rock everywhere.
    Homogeneous(Rock),
    /// Layers.
    Layered(Layered),
}

impl Formation {
    /// Number of layers in the description (1 for homogeneous rock).
    pub fn layer_count(&self) -> usize {
        match self {
            Formation::Homogeneous(_) => 1,
            Formation::Layered(l) => l.len(),
        }
    }

    /// The rocks the bit may meet: the one rock, or the layers' and the rock above the
    /// formation's top (`above`).
    pub fn rocks<'a>(&'a self, above: &'a Rock) -> Vec<&'a Rock> {
        match self {
            Formation::Homogeneous(r) => vec![r],
            Formation::Layered(l) => std::iter::once(above).chain(l.rocks()).collect(),
        }
    }

    /// Whether the layer sequence repeats.
    pub fn repeats(&self) -> bool {
        matches!(self, Formation::Layered(l) if l.repeats())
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
            Formation::Layered(l) => l.for_each_span(tip, true, visit),
        }
    }

    /// The rock under the bit with its tip at `tip`. Adjacent layers of identical rock are
    /// merged first, so a bit wholly in one rock gets that rock's values exactly. O(1) while
    /// the tip stays in the layer of the last call (see [`layers`]).
    #[inline]
    pub fn under_bit(&self, tip: f64) -> RockUnderBit {
        match self {
            Formation::Homogeneous(rock) => RockUnderBit::homogeneous(*rock, 0),
            Formation::Layered(l) => l.under_bit(tip),
        }
    }

    /// The layer boundary (depth, m) through which a tip at `tip` entered its layer, moving
    /// `down` or up; `None` for homogeneous rock or where the layer has no such boundary.
    pub fn entered_through(&self, tip: f64, down: bool) -> Option<f64> {
        match self {
            Formation::Homogeneous(_) => None,
            Formation::Layered(l) => l.entered_through(tip, down),
        }
    }

    /// [`Formation::under_bit`] by the general sum with a binary search, without the hint:
    /// the reference for tests. The same bits.
    pub fn under_bit_uncached(&self, tip: f64) -> RockUnderBit {
        match self {
            Formation::Homogeneous(rock) => RockUnderBit::homogeneous(*rock, 0),
            Formation::Layered(l) => l.under_bit_uncached(tip),
        }
    }
}
