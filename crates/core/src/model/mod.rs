//! The physics: parameters, the generalized coordinates, the drill string's mechanics, the
//! bit-rock laws, the rock surface, the formation and the well. Pure functions and plain
//! data, no I/O, nothing of the solver or of the faces.

pub mod bha;
pub mod bit_rock;
pub mod coordinates;
pub mod formation;
pub mod params;
pub mod pipe;
pub mod profile;
mod relations;
pub mod rock;
pub mod stationary;
pub mod string;
pub mod surface;
pub mod survey;
pub mod topdrive;
pub mod wall;
pub mod well;

pub use bit_rock::{bit_rock_law, bounded_bit_rock_law, BitRockLaw};
pub use formation::{Formation, LayerSpan, Rock, RockUnderBit};
pub use params::Params;
pub use profile::Profile;
pub use stationary::{stationary, Stationary};
pub use string::StringModel;
pub use surface::Surface;
