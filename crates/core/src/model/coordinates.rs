//! The lumped string's generalized coordinates `z` (`docs/model.md` 1): one table of them,
//! their indices, and the vector and matrix types every phase of the step is written in.
//! The step is generic in their number: its phases form `M^-1`, `W^T v` and `M^-1 W Lambda`
//! in these types and read a coordinate only by its index, so a new coordinate is a row
//! here, its inertia and forces in `model/string.rs`, and the columns of the rows that act
//! on it (ARCHITECTURE.md, "A coordinate").
//!
//! The feature `stand-in-coordinate` adds a fourth, free coordinate of unit mass that no
//! force and no row touches, first, ahead of the physical ones: every result must stay bit
//! for bit what it is without it (`crates/core/tests/stand_in_coordinate.rs`), which a
//! phase that reads a coordinate by a literal index, or sums over three, would not keep.

use nalgebra::{SMatrix, SVector};

/// One generalized coordinate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Coordinate {
    /// Its name, as a restored state's check names it (`cosim/snapshot.rs`).
    pub name: &'static str,
    /// Its unit (its velocity's: this per second).
    pub unit: &'static str,
}

/// The first physical coordinate's index: 0, or 1 behind the test's stand-in.
const FIRST: usize = if cfg!(feature = "stand-in-coordinate") {
    1
} else {
    0
};
/// Index of the bit's axial position `U_b` in `z`.
pub const BIT_AXIAL: usize = FIRST;
/// Index of the bit's angle `Phi_b` in `z`.
pub const BIT_ANGLE: usize = FIRST + 1;
/// Index of the regulator contraction `c` in `z` (held at 0 in the benchmark model).
pub const CONTRACTION: usize = FIRST + 2;
/// Index of the test's stand-in coordinate: first, so that a phase that reads a physical
/// coordinate by a literal index (0, 1, 2) reads the wrong one under the feature.
#[cfg(feature = "stand-in-coordinate")]
pub const STAND_IN: usize = 0;

/// The coordinates in the order of their indices.
pub const TABLE: &[Coordinate] = &[
    #[cfg(feature = "stand-in-coordinate")]
    Coordinate {
        name: "stand-in",
        unit: "m",
    },
    Coordinate {
        name: "bit axial position U_b",
        unit: "m",
    },
    Coordinate {
        name: "bit angle Phi_b",
        unit: "rad",
    },
    Coordinate {
        name: "regulator contraction c",
        unit: "m",
    },
];

/// The number of generalized coordinates.
pub const COORDINATES: usize = TABLE.len();

/// A vector over the coordinates: positions, velocities, generalized forces, a row's
/// column.
pub type Coords = SVector<f64, COORDINATES>;

/// A matrix over the coordinates: the mass matrix and its inverse.
pub type CoordMatrix = SMatrix<f64, COORDINATES, COORDINATES>;

/// The dot product of two vectors over the coordinates, summed in the coordinates' order
/// from the first: for three coordinates the order nalgebra's `dot` takes, where its
/// four-vector `dot` pairs them differently; a coordinate added at the end then adds an
/// exact zero wherever it does not act.
#[inline(always)]
pub fn dot<'a>(a: impl IntoIterator<Item = &'a f64>, b: impl IntoIterator<Item = &'a f64>) -> f64 {
    a.into_iter()
        .zip(b)
        .map(|(x, y)| x * y)
        .reduce(|sum, term| sum + term)
        .unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_indices_name_their_rows() {
        for (index, starts) in [(BIT_AXIAL, "bit axial"), (BIT_ANGLE, "bit angle")] {
            assert!(TABLE[index].name.starts_with(starts));
        }
        assert!(TABLE[CONTRACTION].name.starts_with("regulator contraction"));
        let indices = [
            #[cfg(feature = "stand-in-coordinate")]
            STAND_IN,
            BIT_AXIAL,
            BIT_ANGLE,
            CONTRACTION,
        ];
        assert_eq!(indices.to_vec(), (0..COORDINATES).collect::<Vec<_>>());
    }

    #[test]
    fn the_dot_product_sums_in_the_coordinates_order() {
        let (a, b) = (
            Coords::from_fn(|i, _| 0.1 + i as f64),
            Coords::from_fn(|i, _| 0.7 / (1.0 + i as f64)),
        );
        let mut sum = a[0] * b[0];
        for i in 1..COORDINATES {
            sum += a[i] * b[i];
        }
        assert_eq!(dot(&a, &b).to_bits(), sum.to_bits());
        let three = Coords::from_fn(|i, _| if i < 3 { a[i] } else { 0.0 });
        assert_eq!(
            dot(&three, &b).to_bits(),
            nalgebra::Vector3::new(a[0], a[1], a[2])
                .dot(&nalgebra::Vector3::new(b[0], b[1], b[2]))
                .to_bits()
        );
    }
}
