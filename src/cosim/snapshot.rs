//! Snapshots of a slave, for FMU states: everything a slave holds (mode, parameters,
//! input lines, start and stop time and the whole [`Simulation`], rock surface included),
//! and their serialized form.
//!
//! Serialized layout: the 20-byte tag [`TAG`] and then CBOR (`ciborium`) of a record with
//! a format version and the model's GUID. CBOR keeps every `f64` exactly, infinities
//! included (the running measures start at +-inf), which JSON cannot. Deserializing checks
//! the tag, the version, the GUID and the parameters, so garbage or a blob of another
//! model gives an error message, never a crash.

use super::error::{SlaveError, SlaveResult};
use super::inputs::Inputs;
use super::{mode_name, Mode, Slave};
use crate::model::Params;
use crate::sim::{SimState, Simulation};
use serde::{Deserialize, Serialize};

/// Leading bytes of a serialized state.
pub const TAG: &[u8; 20] = b"drillsim-fmu2-state\n";
/// Version of the serialized record.
pub const VERSION: u32 = 1;

/// A saved slave.
#[derive(Debug, Clone)]
pub struct Snapshot {
    mode: Mode,
    params: Params,
    inputs: Inputs,
    start_time: f64,
    stop_time: Option<f64>,
    sim: Option<Simulation>,
}

#[derive(Serialize)]
struct RecordRef<'a> {
    version: u32,
    guid: &'a str,
    mode: Mode,
    params: &'a Params,
    inputs: &'a Inputs,
    start_time: f64,
    stop_time: Option<f64>,
    sim: Option<&'a SimState>,
}

#[derive(Deserialize)]
struct Record {
    version: u32,
    guid: String,
    mode: Mode,
    params: Params,
    inputs: Inputs,
    start_time: f64,
    stop_time: Option<f64>,
    sim: Option<SimState>,
}

fn corrupt(msg: impl std::fmt::Display) -> SlaveError {
    SlaveError::BadState(format!("corrupt drillsim FMU state: {msg}"))
}

/// Copies `from`'s simulation into `to`, reusing its buffers when the parameters match.
fn copy_sim(to: &mut Option<Simulation>, from: &Option<Simulation>) {
    match (to, from) {
        (Some(mine), Some(theirs)) if mine.params() == theirs.params() => {
            mine.set_state(theirs.state());
            mine.clear_events();
        }
        (mine, theirs) => mine.clone_from(theirs),
    }
}

impl Snapshot {
    /// Copies the slave.
    pub fn of(s: &Slave) -> Self {
        Snapshot {
            mode: s.mode,
            params: s.params.clone(),
            inputs: s.inputs,
            start_time: s.start_time,
            stop_time: s.stop_time,
            sim: s.sim.clone(),
        }
    }

    /// Overwrites `self` with the slave's current state, reusing buffers.
    pub fn update_from(&mut self, s: &Slave) {
        self.mode = s.mode;
        self.params.clone_from(&s.params);
        self.inputs = s.inputs;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        copy_sim(&mut self.sim, &s.sim);
    }

    /// Restores the slave to this state.
    pub fn restore(&self, s: &mut Slave) {
        s.mode = self.mode;
        s.params.clone_from(&self.params);
        s.inputs = self.inputs;
        s.start_time = self.start_time;
        s.stop_time = self.stop_time;
        copy_sim(&mut s.sim, &self.sim);
        if let Some(sim) = &mut s.sim {
            sim.clear_events();
        }
        s.invalidate_preview();
    }

    /// The serialized bytes.
    pub fn serialize(&self, guid: &str) -> SlaveResult<Vec<u8>> {
        let record = RecordRef {
            version: VERSION,
            guid,
            mode: self.mode,
            params: &self.params,
            inputs: &self.inputs,
            start_time: self.start_time,
            stop_time: self.stop_time,
            sim: self.sim.as_ref().map(|s| s.state()),
        };
        let mut bytes = TAG.to_vec();
        ciborium::into_writer(&record, &mut bytes)
            .map_err(|e| SlaveError::BadState(e.to_string()))?;
        Ok(bytes)
    }

    /// Rebuilds a snapshot from bytes made by [`Snapshot::serialize`] for the same model.
    pub fn deserialize(bytes: &[u8], guid: &str) -> SlaveResult<Snapshot> {
        let Some(body) = bytes.strip_prefix(TAG.as_slice()) else {
            return Err(SlaveError::BadState(
                "not a drillsim FMU state (missing format tag)".into(),
            ));
        };
        let r: Record = ciborium::from_reader(body).map_err(corrupt)?;
        if r.version != VERSION {
            return Err(SlaveError::BadState(format!(
                "FMU state format version {} is not supported (expected {VERSION})",
                r.version
            )));
        }
        if r.guid != guid {
            return Err(SlaveError::BadState(format!(
                "FMU state was saved by a model with GUID {} (this one is {guid})",
                r.guid
            )));
        }
        let inputs_ok = r
            .inputs
            .iter()
            .all(|s| s.value.is_finite() && s.slope.is_finite() && s.from.is_finite());
        if !inputs_ok || !r.start_time.is_finite() {
            return Err(corrupt("non-finite inputs or start time"));
        }
        let running = matches!(r.mode, Mode::Stepping | Mode::Terminated | Mode::Error);
        if running != r.sim.is_some() {
            return Err(corrupt(format!(
                "state {} with{} a simulation",
                mode_name(r.mode),
                if r.sim.is_some() { "" } else { "out" }
            )));
        }
        let sim = match r.sim {
            Some(state) => Some(
                Simulation::from_parts(r.params.clone(), state)
                    .map_err(|e| SlaveError::BadState(format!("FMU state does not fit: {e}")))?,
            ),
            None => None,
        };
        Ok(Snapshot {
            mode: r.mode,
            params: r.params,
            inputs: r.inputs,
            start_time: r.start_time,
            stop_time: r.stop_time,
            sim,
        })
    }
}
