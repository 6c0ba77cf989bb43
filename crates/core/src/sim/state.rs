//! The changing state of a simulation: everything an FMU state must hold, and its
//! finiteness check.

use super::chain::ChainState;
use crate::energy::EnergyLedger;
use crate::inputs::InputSignal;
use crate::measures::{Measures, WindowMeasures};
use crate::model::coordinates::COORDINATES;
use crate::model::string::N_CONTACTS;
use crate::model::surface::Surface;
use crate::model::topdrive::DriveState;
use crate::outputs::Outputs;
use serde::{Deserialize, Serialize};

/// The part of a simulation that changes as it runs: everything an FMU state must hold.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimState {
    /// Simulated time, s: `clock_origin + clock_steps * solver.step` on the grid of
    /// whole internal steps (`sim/clock.rs`).
    pub time: f64,
    /// Where the grid of whole internal steps starts, s (0, or the last time an advance
    /// ended off the grid).
    #[serde(default)]
    pub clock_origin: f64,
    /// Whole internal steps since `clock_origin`.
    #[serde(default)]
    pub clock_steps: u64,
    /// Generalized positions `[U_b, Phi_b, c]`.
    pub position: [f64; COORDINATES],
    /// Generalized velocities.
    pub velocity: [f64; COORDINATES],
    /// Top-drive angle `Phi_td`, rad.
    pub topdrive_angle: f64,
    /// The rock surface under one blade sector.
    pub surface: Surface,
    /// Last step's impulses (the solver's warm start), N s.
    pub impulses: [f64; N_CONTACTS],
    /// Length of the last step, s.
    pub last_step: f64,
    /// Hookload signal.
    pub hookload: InputSignal,
    /// Top-drive speed signal.
    pub topdrive_speed: InputSignal,
    /// The top drive's motor torque signal (`topdrive.mode = torque`).
    #[serde(default = "no_torque")]
    pub topdrive_torque: InputSignal,
    /// The top drive's motor (`topdrive.mode` controller or torque; else unused).
    #[serde(default)]
    pub drive: DriveState,
    /// Energy ledger (its stored energy formed with the outputs).
    pub energy: EnergyLedger,
    /// Measures since initialization.
    pub running: Measures,
    /// Measures over the chosen window.
    pub window: Option<WindowMeasures>,
    /// Outputs after the last step (formed when a step or an advance ends).
    pub outputs: Outputs,
    /// The distributed pipe's nodes (empty for `string.elements = 1`).
    pub chain: ChainState,
    /// The wear flats' length now, m: `bit.wearflat` at the start, grown by wear
    /// (`docs/model.md` 12).
    pub wearflat: f64,
}

/// The motor torque input of a state saved before it existed: none.
fn no_torque() -> InputSignal {
    InputSignal::constant(0.0)
}

impl SimState {
    /// True when every number of the state is finite (the measures' integrals included),
    /// but for a measure window's bounds, which may be open: its end `+inf` (the studies
    /// measure from a start to whenever the run stops), its start `-inf`.
    pub fn is_finite(&self) -> bool {
        // The serialized form lists every number (CBOR keeps NaN apart from None).
        ciborium::value::Value::serialized(self).is_ok_and(|v| state_finite(&v))
    }
}

/// [`all_finite`] of the serialized state `v`, its window's start allowed to be `-inf`
/// and its end `+inf`.
fn state_finite(v: &ciborium::value::Value) -> bool {
    use ciborium::value::Value;
    let Value::Map(fields) = v else {
        return all_finite(v);
    };
    fields.iter().all(|(k, v)| match (k.as_text(), v) {
        (Some("window"), Value::Map(window)) => window.iter().all(|(k, v)| {
            let open = match k.as_text() {
                Some("start") => f64::NEG_INFINITY,
                Some("end") => f64::INFINITY,
                _ => f64::NAN,
            };
            v.as_float() == Some(open) || all_finite(k) && all_finite(v)
        }),
        _ => all_finite(k) && all_finite(v),
    })
}

fn all_finite(v: &ciborium::value::Value) -> bool {
    use ciborium::value::Value;
    match v {
        Value::Float(x) => x.is_finite(),
        Value::Array(a) => a.iter().all(all_finite),
        Value::Map(m) => m.iter().all(|(k, v)| all_finite(k) && all_finite(v)),
        Value::Tag(_, v) => all_finite(v),
        _ => true,
    }
}
