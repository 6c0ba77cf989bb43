//! The digests the core's regression guards record: FNV-1a over the bits of the values a
//! run passes through, in the order they are added. A change of one bit anywhere changes
//! the digest; a change that alters the round-off on purpose must regenerate the recorded
//! ones and say why.

use drillsim_core::model::coordinates::{BIT_ANGLE, BIT_AXIAL, CONTRACTION};
use drillsim_core::outputs::Outputs;
use drillsim_core::sim::SimState;
use drillsim_core::variables::{outputs, Access};

/// The physical coordinates in the order the digests were recorded in.
const PHYSICAL: [usize; 3] = [BIT_AXIAL, BIT_ANGLE, CONTRACTION];

/// An FNV-1a hash of `f64` bits.
pub struct Digest(pub u64);

impl Digest {
    /// The empty digest (FNV-1a's offset basis).
    pub fn new() -> Self {
        Digest(0xcbf29ce484222325)
    }

    /// Adds `x`'s eight bytes, least significant first.
    pub fn add(&mut self, x: f64) {
        for b in x.to_bits().to_le_bytes() {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x100000001b3);
        }
    }

    /// Adds every value of `xs` in order.
    pub fn extend<'a>(&mut self, xs: impl IntoIterator<Item = &'a f64>) {
        for x in xs {
            self.add(*x);
        }
    }

    /// Adds the three physical coordinates' positions, then their velocities, by their
    /// indices (a stand-in, `stand_in_coordinate.rs`, is not hashed).
    pub fn coordinates(&mut self, st: &SimState) {
        for z in [&st.position, &st.velocity] {
            self.extend(PHYSICAL.iter().map(|&i| &z[i]));
        }
    }

    /// Adds every Real output of the variable table, in the table's order: a new output
    /// joins the digest without a hand-kept list.
    #[allow(dead_code)] // stand_in_coordinate.rs keeps its own list (no stored energy)
    pub fn outputs(&mut self, o: &Outputs) {
        for v in outputs() {
            if let Access::RealOut(get) = v.access {
                self.add(get(o));
            }
        }
    }
}
