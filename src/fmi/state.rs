//! FMU states: `fmi2GetFMUstate` / `fmi2SetFMUstate` copy everything an instance holds
//! (state machine, parameters, input lines, start time and the whole [`Simulation`], rock
//! surface included), and their serialized form.
//!
//! Serialized layout: the 20-byte tag [`TAG`] and then CBOR (`ciborium`) of a record with
//! a format version and the model's GUID. CBOR keeps every `f64` exactly, infinities
//! included (the running measures start at +-inf), which JSON cannot. Deserializing checks
//! the tag, the version, the GUID and the parameters, so garbage or a blob of another
//! model gives an error message, never a crash.
//!
//! Every state is registered with the instance that made it; a pointer that is not in the
//! registry is rejected, and `fmi2FreeInstance` frees the states the importer forgot.

use super::instance::{InputSlot, Instance, Machine};
use crate::model::Params;
use crate::sim::{SimState, Simulation};
use serde::{Deserialize, Serialize};

/// Leading bytes of a serialized state.
pub const TAG: &[u8; 20] = b"drillsim-fmu2-state\n";
/// Version of the serialized record.
pub const VERSION: u32 = 1;

/// A saved FMU state.
#[derive(Clone)]
pub struct FmuState {
    machine: Machine,
    params: Params,
    inputs: [InputSlot; 2],
    start_time: f64,
    sim: Option<Simulation>,
}

#[derive(Serialize)]
struct RecordRef<'a> {
    version: u32,
    guid: &'a str,
    machine: Machine,
    params: &'a Params,
    inputs: &'a [InputSlot; 2],
    start_time: f64,
    sim: Option<&'a SimState>,
}

#[derive(Deserialize)]
struct Record {
    version: u32,
    guid: String,
    machine: Machine,
    params: Params,
    inputs: [InputSlot; 2],
    start_time: f64,
    sim: Option<SimState>,
}

impl FmuState {
    /// Copies the instance.
    pub fn of(inst: &Instance) -> Self {
        FmuState {
            machine: inst.machine,
            params: inst.params.clone(),
            inputs: inst.inputs,
            start_time: inst.start_time,
            sim: inst.sim.clone(),
        }
    }

    /// Overwrites `self` with the instance's current state, reusing buffers.
    pub fn update_from(&mut self, inst: &Instance) {
        self.machine = inst.machine;
        self.params.clone_from(&inst.params);
        self.inputs = inst.inputs;
        self.start_time = inst.start_time;
        match (&mut self.sim, &inst.sim) {
            (Some(mine), Some(theirs)) if mine.params() == theirs.params() => {
                mine.set_state(theirs.state());
                mine.clear_events();
            }
            (mine, theirs) => mine.clone_from(theirs),
        }
    }

    /// Restores the instance to this state.
    pub fn restore(&self, inst: &mut Instance) {
        inst.machine = self.machine;
        inst.params.clone_from(&self.params);
        inst.inputs = self.inputs;
        inst.start_time = self.start_time;
        match (&mut inst.sim, &self.sim) {
            (Some(now), Some(saved)) if now.params() == saved.params() => {
                now.set_state(saved.state());
                now.clear_events();
            }
            (now, saved) => now.clone_from(saved),
        }
        inst.invalidate_preview();
    }

    /// The serialized bytes.
    pub fn serialize(&self, guid: &str) -> Result<Vec<u8>, String> {
        let record = RecordRef {
            version: VERSION,
            guid,
            machine: self.machine,
            params: &self.params,
            inputs: &self.inputs,
            start_time: self.start_time,
            sim: self.sim.as_ref().map(|s| s.state()),
        };
        let mut bytes = TAG.to_vec();
        ciborium::into_writer(&record, &mut bytes).map_err(|e| e.to_string())?;
        Ok(bytes)
    }

    /// Rebuilds a state from bytes made by [`FmuState::serialize`] for the same model.
    pub fn deserialize(bytes: &[u8], guid: &str) -> Result<FmuState, String> {
        let Some(body) = bytes.strip_prefix(TAG.as_slice()) else {
            return Err("not a drillsim FMU state (missing format tag)".into());
        };
        let r: Record =
            ciborium::from_reader(body).map_err(|e| format!("corrupt drillsim FMU state: {e}"))?;
        if r.version != VERSION {
            return Err(format!(
                "FMU state format version {} is not supported (expected {VERSION})",
                r.version
            ));
        }
        if r.guid != guid {
            return Err(format!(
                "FMU state was saved by a model with GUID {} (this one is {guid})",
                r.guid
            ));
        }
        let inputs_ok = r
            .inputs
            .iter()
            .all(|s| s.value.is_finite() && s.slope.is_finite() && s.from.is_finite());
        if !inputs_ok || !r.start_time.is_finite() {
            return Err("corrupt drillsim FMU state: non-finite inputs or start time".into());
        }
        let running = matches!(
            r.machine,
            Machine::StepComplete | Machine::Terminated | Machine::Error
        );
        if running != r.sim.is_some() || r.machine == Machine::Fatal {
            return Err(format!(
                "corrupt drillsim FMU state: state {} with{} a simulation",
                r.machine.name(),
                if r.sim.is_some() { "" } else { "out" }
            ));
        }
        let sim = match r.sim {
            Some(state) => Some(
                Simulation::from_parts(r.params.clone(), state)
                    .map_err(|e| format!("FMU state does not fit: {e}"))?,
            ),
            None => None,
        };
        Ok(FmuState {
            machine: r.machine,
            params: r.params,
            inputs: r.inputs,
            start_time: r.start_time,
            sim,
        })
    }
}

impl Instance {
    /// Registers a new state and returns its pointer.
    pub(crate) fn register_state(&mut self, s: FmuState) -> *mut FmuState {
        let p = Box::into_raw(Box::new(s));
        self.states.push(p);
        p
    }

    /// Whether `p` is a state of this instance that was not freed yet.
    pub(crate) fn is_registered(&self, p: *mut FmuState) -> bool {
        !p.is_null() && self.states.contains(&p)
    }

    /// Frees a registered state; false if it is not one of ours.
    pub(crate) fn free_state(&mut self, p: *mut FmuState) -> bool {
        match self.states.iter().position(|q| *q == p) {
            Some(i) => {
                self.states.swap_remove(i);
                // SAFETY: registered, so from Box::into_raw and not yet freed.
                drop(unsafe { Box::from_raw(p) });
                true
            }
            None => false,
        }
    }

    /// Frees every state still registered (at `fmi2FreeInstance`).
    pub(crate) fn free_all_states(&mut self) {
        for p in std::mem::take(&mut self.states) {
            // SAFETY: as in free_state.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}
