//! Phase 1 of the step: positions to the midpoint, the inputs there, and the bit-rock law
//! from the depth of cut the rock surface gives.

use crate::inputs::RowHint;
use crate::model::bit_rock::{BitRockLaw, RockLaw};
use crate::model::coordinates::Coords;
use crate::model::string::{BIT_ANGLE, BIT_AXIAL};
use crate::sim::build::Derived;
use crate::sim::SimState;

/// The step's start and midpoint.
#[derive(Debug, Clone, Copy)]
pub(super) struct Midpoint {
    /// Time at the step's start, s.
    pub(super) t: f64,
    /// Time at the midpoint, s.
    pub(super) t_mid: f64,
    /// Hookload at the midpoint, N.
    pub(super) hookload: f64,
    /// Top-drive speed input at the midpoint, rad/s (a controller's set point).
    pub(super) topdrive_speed: f64,
    /// Positions at the start.
    pub(super) z: Coords,
    /// Velocities at the start.
    pub(super) v: Coords,
    /// Positions at the midpoint `z + h/2 v`.
    pub(super) z_mid: Coords,
    /// Top-drive angle at the midpoint, rad.
    pub(super) phi_td_mid: f64,
    /// Top-drive angle at the end, rad.
    pub(super) phi_td_end: f64,
    /// Where the bit tip is in the formation at the midpoint.
    pub(super) rock: RockPlace,
    /// Depth of cut per blade at the midpoint, m.
    pub(super) depth_of_cut: f64,
    /// The bit-rock law there.
    pub(super) law: BitRockLaw,
}

/// The part of [`RockUnderBit`](crate::model::formation::RockUnderBit) the step keeps past the law: where the tip is.
#[derive(Debug, Clone, Copy)]
pub(super) struct RockPlace {
    /// Index of the layer at the bit tip (see [`RockUnderBit::layer`](crate::model::formation::RockUnderBit::layer)).
    pub(super) layer: i32,
    /// Radius (over `a`) inside which the blade lies in the tip's layer.
    pub(super) boundary_radius: f64,
    /// Repetition of the layer sequence the tip is in.
    pub(super) period: i64,
}

impl Midpoint {
    /// The midpoint of a step of length `h` from the state `s`, its inputs looked up from
    /// the hints of the hookload and the top-drive speed.
    #[inline]
    pub(super) fn with_hints(
        d: &Derived,
        s: &SimState,
        [hookload_row, speed_row]: &mut [RowHint; 2],
        h: f64,
    ) -> Self {
        let t = s.time;
        let t_mid = t + 0.5 * h;
        let hookload = s.hookload.at_with(t_mid, hookload_row);
        // The quarter point first: the hint moves forward.
        let [speed_quarter, topdrive_speed] = s
            .topdrive_speed
            .at_two_with([t + 0.25 * h, t_mid], speed_row);
        let (z, v) = (Coords::from(s.position), Coords::from(s.velocity));
        let z_mid = z + v * (0.5 * h);
        // Exact for inputs linear over the step: the midpoint rule on each half. A top
        // drive with inertia moves with its own speed (its end angle comes with its new
        // speed, `drive.rs`).
        let (phi_td_mid, phi_td_end) = if d.drive.is_some() {
            let phi_td_mid = s.topdrive_angle + 0.5 * h * s.drive.speed;
            (phi_td_mid, phi_td_mid)
        } else {
            (
                s.topdrive_angle + 0.5 * h * speed_quarter,
                s.topdrive_angle + h * topdrive_speed,
            )
        };
        // Homogeneous rock: the lookup's answer and the laws' coefficients formed once
        // (read in place, not copied).
        let looked_up;
        let (rock, rock_law) = match &d.homogeneous {
            Some((rock, law)) => (rock, law),
            None => {
                let rock = d.formation.under_bit(z_mid[BIT_AXIAL]);
                looked_up = (rock, RockLaw::new(&d.bit, &rock));
                (&looked_up.0, &looked_up.1)
            }
        };
        let rock_ahead = s.surface.rock_ahead(z_mid[BIT_ANGLE]);
        let depth_of_cut = z_mid[BIT_AXIAL] - rock_ahead;
        let law = rock_law.bounded(depth_of_cut);
        Midpoint {
            t,
            t_mid,
            hookload,
            topdrive_speed,
            z,
            v,
            z_mid,
            phi_td_mid,
            phi_td_end,
            rock: RockPlace {
                layer: rock.layer,
                boundary_radius: rock.boundary_radius,
                period: rock.period,
            },
            depth_of_cut,
            law,
        }
    }
}
