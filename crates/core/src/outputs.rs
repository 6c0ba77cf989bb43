//! What a simulation reports after each step (the FMI outputs of `docs/variables.md`, formed
//! when a step or an advance ends, not after every internal step), and the
//! events (stick, slip, lift-off, touch-down, depth-of-cut limit reached and left, layer
//! entry) that happened since last asked.

use serde::{Deserialize, Serialize};

/// The outputs after the last step, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Outputs {
    /// `bit.depth`: `U_b`, m.
    pub bit_depth: f64,
    /// `bit.rop`: `U_b'`, m/s.
    pub bit_rop: f64,
    /// `bit.speed`: `Phi_b'`, rad/s.
    pub bit_speed: f64,
    /// `bit.wob`: `W = W_c + W_f + W_body`, N.
    pub wob: f64,
    /// `bit.wob_cutting`: the cutters' axial force `W_c`, N.
    pub wob_cutting: f64,
    /// `bit.wob_contact`: the wear flats' contact force `W_f`, N.
    pub wob_contact: f64,
    /// `bit.wob_body`: the bit body's contact force at the depth-of-cut limit, N.
    #[serde(default)]
    pub wob_body: f64,
    /// `bit.tob`: `T = T_c + T_f + T_body`, N m.
    pub tob: f64,
    /// `bit.tob_cutting`: `T_c`, N m.
    pub tob_cutting: f64,
    /// `bit.tob_friction`: the wear flats' friction torque `T_f`, N m.
    pub tob_friction: f64,
    /// `bit.tob_body`: the bit body's torque (its friction and its normal force's torque on
    /// the rock's slope), N m.
    #[serde(default)]
    pub tob_body: f64,
    /// `bit.wearflat_current`: the wear flats' length now (`bit.wearflat` grown by wear), m.
    #[serde(default)]
    pub wearflat: f64,
    /// `bit.depth_of_cut`: `d` per blade, m (negative above the rock).
    pub depth_of_cut: f64,
    /// `bit.stuck`: torsional stick.
    pub stuck: bool,
    /// `bit.off_bottom`: the bit is above the rock (no contact).
    pub off_bottom: bool,
    /// `bit.doc_limited`: the depth of cut is at the limit `bit.doc_limit` (at the last
    /// step's midpoint): the cutting forces are saturated and the bit body rides on the rock.
    pub doc_limited: bool,
    /// `surface.torque`: `C_p (Phi_td - Phi_a)`, N m.
    pub surface_torque: f64,
    /// `topdrive.motor_torque`: the top drive's motor torque (the ideal source's: the
    /// surface torque), N m.
    pub motor_torque: f64,
    /// `regulator.contraction`: `c`, m.
    pub contraction: f64,
    /// `formation.layer`: layer index at the bit tip (-1 above the formation's top).
    pub layer: i32,
    /// `formation.boundary_radius`: radius (over `a`) inside which the blade is in the tip's
    /// layer; 1 when the whole bit is in it.
    pub boundary_radius: f64,
    /// `stabilizer.upper_axial`: axial friction force on the upper stabilizer (on `U`), N.
    pub stabilizer_upper_axial: f64,
    /// `stabilizer.upper_tangential`: tangential friction force on the upper stabilizer, N.
    pub stabilizer_upper_tangential: f64,
    /// `stabilizer.lower_axial`: axial friction force on the lower stabilizer (on `U_b`), N.
    pub stabilizer_lower_axial: f64,
    /// `stabilizer.lower_tangential`: tangential friction force on the lower stabilizer, N.
    pub stabilizer_lower_tangential: f64,
    /// `avg.rop`: average ROP since initialization, m/s.
    pub avg_rop: f64,
    /// `avg.efficiency`: drilling efficiency since initialization, -.
    pub avg_efficiency: f64,
    /// `avg.mse`: mechanical specific energy since initialization, Pa (0 until the bit
    /// has drilled).
    pub avg_mse: f64,
    /// `energy.input`: work of the top drive and of gravity less hookload, J.
    pub energy_input: f64,
    /// `energy.dissipated`: total dissipated, J.
    pub energy_dissipated: f64,
    /// `energy.stored`: kinetic plus elastic energy, J.
    pub energy_stored: f64,
    /// `surface.tension`, `pipe.*`: the pipe's top force, twist and velocities.
    pub pipe: PipeOutputs,
}

impl Outputs {
    /// True when every number is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        all_finite([
            self.bit_depth,
            self.bit_rop,
            self.bit_speed,
            self.wob,
            self.wob_cutting,
            self.wob_contact,
            self.wob_body,
            self.tob,
            self.tob_cutting,
            self.tob_friction,
            self.tob_body,
            self.wearflat,
            self.depth_of_cut,
            self.surface_torque,
            self.motor_torque,
            self.contraction,
            self.boundary_radius,
            self.stabilizer_upper_axial,
            self.stabilizer_upper_tangential,
            self.stabilizer_lower_axial,
            self.stabilizer_lower_tangential,
            self.avg_rop,
            self.avg_efficiency,
            self.avg_mse,
            self.energy_input,
            self.energy_dissipated,
            self.energy_stored,
        ]) && all_finite(self.pipe.values())
    }
}

/// True when every number is finite, without a branch per number.
#[inline]
pub fn all_finite<const N: usize>(values: [f64; N]) -> bool {
    all_finite_in(&values)
}

/// [`all_finite`] of a slice: the quick sum first ([`FiniteProbe`]), the exact test only
/// where it does not prove them finite.
#[inline]
pub fn all_finite_in(values: &[f64]) -> bool {
    FiniteProbe::default().plus(values).proves_finite() || exactly_finite(values)
}

/// The exact test: the sum of `x * 0` (0 for a finite `x`, NaN for an infinite or NaN one;
/// a NaN survives the sum, and no term can overflow) is 0 exactly when every value is
/// finite. Even and odd entries in two sums: one SSE2 instruction forms both.
#[inline]
pub fn exactly_finite(values: &[f64]) -> bool {
    let mut probe = [0.0_f64; 2];
    let mut pairs = values.chunks_exact(2);
    for pair in &mut pairs {
        probe[0] += pair[0] * 0.0;
        probe[1] += pair[1] * 0.0;
    }
    for x in pairs.remainder() {
        probe[0] += x * 0.0;
    }
    probe[0] + probe[1] == 0.0
}

/// The plain sum of values added in any number of slices, in two sums, one for the even and
/// one for the odd entries of each slice (independent sums that one SSE2 instruction forms
/// together). A finite sum proves every value finite: once a partial sum meets an infinity
/// or a NaN it stays infinite or NaN (`inf + x` is `inf` or NaN, NaN stays NaN). A sum that
/// is not finite may also be an overflow of finite values: [`exactly_finite`] then decides,
/// so that the quick test and the exact one always agree and the exact one runs only on
/// the rare step that is not finite (or carries numbers near `f64::MAX`).
#[derive(Debug, Clone, Copy, Default)]
pub struct FiniteProbe([f64; 2]);

impl FiniteProbe {
    /// The probe with the values of a slice added.
    #[inline]
    pub fn plus(mut self, values: &[f64]) -> Self {
        let probe = &mut self.0;
        let mut pairs = values.chunks_exact(2);
        for pair in &mut pairs {
            probe[0] += pair[0];
            probe[1] += pair[1];
        }
        for x in pairs.remainder() {
            probe[0] += x;
        }
        self
    }

    /// True when the sum is finite, which proves every value added finite (false says
    /// nothing for sure: see [`exactly_finite`]).
    #[inline]
    pub fn proves_finite(self) -> bool {
        (self.0[0] + self.0[1]).is_finite()
    }
}

/// What kind of event.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// The bit stopped turning.
    Stick,
    /// The bit started turning again.
    Slip,
    /// The bit left the rock.
    LiftOff,
    /// The bit came back onto the rock.
    TouchDown,
    /// The depth of cut reached the limit `bit.doc_limit` (`bit.doc_limited` became true):
    /// the bit body rides on the rock.
    DocLimitReached,
    /// The depth of cut left the limit (`bit.doc_limited` became false).
    DocLimitLeft,
    /// The bit tip entered another layer.
    LayerEntry,
    /// The prox solver stopped at its sweep cap before its tolerance.
    SolverCap,
}

impl EventKind {
    /// A word for logs.
    pub fn name(self) -> &'static str {
        match self {
            EventKind::Stick => "stick",
            EventKind::Slip => "slip",
            EventKind::LiftOff => "lift-off",
            EventKind::TouchDown => "touch-down",
            EventKind::DocLimitReached => "depth-of-cut limit reached",
            EventKind::DocLimitLeft => "depth-of-cut limit left",
            EventKind::LayerEntry => "layer entry",
            EventKind::SolverCap => "solver sweep cap reached",
        }
    }
}

/// One event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event {
    /// What happened.
    pub kind: EventKind,
    /// At the end of the step in which it happened, s.
    pub time: f64,
    /// Layer index at the bit tip then.
    pub layer: i32,
}

/// Events since the log was last drained, in a fixed buffer: nothing allocated per step.
#[derive(Debug, Clone)]
pub struct EventLog {
    events: [Event; EventLog::CAPACITY],
    len: usize,
    dropped: usize,
}

impl Default for EventLog {
    fn default() -> Self {
        EventLog {
            events: [Event {
                kind: EventKind::Stick,
                time: 0.0,
                layer: 0,
            }; EventLog::CAPACITY],
            len: 0,
            dropped: 0,
        }
    }
}

impl EventLog {
    /// Events kept between drains; more are counted as dropped.
    pub const CAPACITY: usize = 64;

    /// Records one event.
    #[inline]
    pub fn push(&mut self, e: Event) {
        if self.len < Self::CAPACITY {
            self.events[self.len] = e;
            self.len += 1;
        } else {
            self.dropped += 1;
        }
    }

    /// Records `on` or `off` at `time` where a flag changed from `before` to `now`.
    #[inline]
    pub fn push_change(
        &mut self,
        (before, now): (bool, bool),
        (on, off): (EventKind, EventKind),
        time: f64,
        layer: i32,
    ) {
        if now != before {
            let kind = if now { on } else { off };
            self.push(Event { kind, time, layer });
        }
    }

    /// The recorded events.
    pub fn events(&self) -> &[Event] {
        &self.events[..self.len]
    }

    /// How many did not fit.
    pub fn dropped(&self) -> usize {
        self.dropped
    }

    /// Forgets everything.
    pub fn clear(&mut self) {
        self.len = 0;
        self.dropped = 0;
    }
}

/// The pipe outputs (`docs/variables.md`): `pipe.*` and `surface.tension`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PipeOutputs {
    /// `surface.tension`: axial force in the top element, N (`N = 1`: the hookload).
    pub tension: f64,
    /// `pipe.twist`: `Phi_td - Phi_a`, rad.
    pub twist: f64,
    /// `pipe.speed_top`: angular velocity at the top (the top drive), rad/s.
    pub speed_top: f64,
    /// `pipe.speed_middle`: angular velocity at mid-length, rad/s.
    pub speed_middle: f64,
    /// `pipe.speed_bottom`: angular velocity at the bottom (the collars), rad/s.
    pub speed_bottom: f64,
    /// `pipe.velocity_top`: axial velocity at the top, m/s.
    pub velocity_top: f64,
    /// `pipe.velocity_middle`: axial velocity at mid-length, m/s.
    pub velocity_middle: f64,
    /// `pipe.velocity_bottom`: axial velocity at the bottom (the collars), m/s.
    pub velocity_bottom: f64,
    /// `pipe.wall_torque`: the wall's friction torque summed over the nodes, N m.
    #[serde(default)]
    pub wall_torque: f64,
    /// `pipe.wall_drag`: the wall's axial friction summed over the nodes (up), N.
    #[serde(default)]
    pub wall_drag: f64,
    /// `pipe.wall_normal_force`: the wall's normal force summed over the nodes, N.
    #[serde(default)]
    pub wall_normal_force: f64,
    /// `pipe.stuck_nodes`: pipe nodes stuck to the wall.
    #[serde(default)]
    pub stuck_nodes: i32,
}

impl PipeOutputs {
    /// The numbers, for finiteness checks.
    pub fn values(&self) -> [f64; 11] {
        [
            self.tension,
            self.twist,
            self.speed_top,
            self.speed_middle,
            self.speed_bottom,
            self.velocity_top,
            self.velocity_middle,
            self.velocity_bottom,
            self.wall_torque,
            self.wall_drag,
            self.wall_normal_force,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The quick sum and the exact test agree on every kind of value, the finite ones whose
    /// sum overflows included: those are finite, and must not read as an overflow.
    #[test]
    fn quick_and_exact_finiteness_agree() {
        let big = f64::MAX;
        let cases: [(&[f64], bool); 8] = [
            (&[1.0, -2.0, 3.5], true),
            (&[big, big, big, big], true),
            (&[big, -big, big], true),
            (&[1.0, f64::INFINITY, 2.0], false),
            (&[f64::INFINITY, f64::NEG_INFINITY], false),
            (&[0.0, f64::NAN], false),
            (&[big, big, f64::NAN], false),
            (&[0.0; 0], true),
        ];
        for (values, finite) in cases {
            assert_eq!(all_finite_in(values), finite, "{values:?}");
            assert_eq!(exactly_finite(values), finite, "{values:?}");
            let agrees = values.iter().all(|x| x.is_finite()) == finite;
            assert!(agrees, "{values:?}");
            // A sum that proves them finite never lies.
            if FiniteProbe::default().plus(values).proves_finite() {
                assert!(finite, "{values:?}");
            }
        }
        // Split over slices as the step's check adds them.
        let probe = FiniteProbe::default().plus(&[big, 1.0]).plus(&[big]);
        assert!(!probe.proves_finite() && exactly_finite(&[big, 1.0, big]));
    }

    /// The outputs are finite exactly when every number is, the pipe's included: one
    /// infinity or NaN in either part fails them, finite numbers near `f64::MAX` (whose
    /// quick sum overflows) in both parts pass.
    #[test]
    fn outputs_are_finite_exactly_when_every_number_is() {
        assert!(Outputs::default().is_finite());
        let mut big = Outputs::default();
        (big.wob, big.energy_stored) = (f64::MAX, f64::MAX);
        (big.pipe.tension, big.pipe.velocity_bottom) = (f64::MAX, f64::MAX);
        assert!(big.is_finite(), "finite numbers whose sum overflows");
        let outputs: [fn(&mut Outputs) -> &mut f64; 5] = [
            |o| &mut o.bit_depth,
            |o| &mut o.energy_stored,
            |o| &mut o.pipe.tension,
            |o| &mut o.pipe.speed_middle,
            |o| &mut o.pipe.velocity_bottom,
        ];
        for (k, field) in outputs.iter().enumerate() {
            for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
                for start in [Outputs::default(), big] {
                    let mut o = start;
                    *field(&mut o) = bad;
                    assert!(!o.is_finite(), "number {k} = {bad}");
                }
            }
        }
    }
}

/// The partial derivatives of the outputs that depend directly on an input, at any
/// state: every other (output, input) pair has a zero partial derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Feedthrough {
    /// `d pipe.speed_top / d topdrive.speed`: 1 for the ideal speed source, 0 for a top
    /// drive with inertia (its speed is a state).
    pub speed_top: f64,
    /// `d pipe.speed_middle / d topdrive.speed`: 1/2 for the lumped pipe (the mean of the
    /// top drive's and the collars' speed) under the ideal source, 0 for a chain (a node's
    /// own speed) or a top drive with inertia.
    pub speed_middle: f64,
    /// `d surface.tension / d hookload`: 1 for the lumped pipe (the tension is the
    /// hookload), 0 for a chain (the top element's spring).
    pub tension: f64,
}

impl Feedthrough {
    /// The partial derivatives of the lumped pipe (`lumped`, `string.elements = 1`) or of
    /// a pipe chain, under the ideal speed source (`ideal_drive`) or a top drive with
    /// inertia.
    pub fn of(lumped: bool, ideal_drive: bool) -> Self {
        let lumped_only = if lumped { 1.0 } else { 0.0 };
        let ideal = if ideal_drive { 1.0 } else { 0.0 };
        Feedthrough {
            speed_top: ideal,
            speed_middle: 0.5 * lumped_only * ideal,
            tension: lumped_only,
        }
    }
}
