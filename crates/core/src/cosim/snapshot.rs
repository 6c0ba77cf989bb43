//! Snapshots of a slave, for FMU states: everything a slave holds (mode, parameters,
//! input lines, start and stop time and the whole [`Simulation`], rock surface included),
//! and their serialized form.
//!
//! Serialized layout: the 20-byte tag [`TAG`], CBOR (`ciborium`) of a record with a format
//! version and the model's GUID, and the CRC-32 of everything before it (4 bytes, little
//! endian). CBOR keeps every `f64` exactly, infinities included (the running measures
//! start at +-inf), which JSON cannot. The CRC refuses every single-bit flip and every
//! burst up to 32 bits; a blob that decodes is then checked for every invariant a running
//! slave keeps ([`check_invariants`]) before it is used, so garbage, a crafted record or a
//! blob of another model gives an error message, never a crash or a wrong result.

use super::crc::crc32;
use super::error::{SlaveError, SlaveResult};
use super::inputs::Inputs;
use super::{mode_name, Mode, Slave};
use crate::model::coordinates::{CONTRACTION, TABLE};
use crate::model::Params;
use crate::numbers::G;
use crate::sim::{SimState, Simulation};
use crate::variables::{Access, VARIABLES};
use serde::{Deserialize, Serialize};

/// Leading bytes of a serialized state.
pub const TAG: &[u8; 20] = b"drillsim-fmu2-state\n";
/// Version of the serialized record (3: the state holds the distributed pipe's nodes and
/// the outputs the pipe's).
pub const VERSION: u32 = 3;
/// Largest velocity a restored state may hold, m/s or rad/s: far above any drilling
/// motion (the top drive is limited to 100 rad/s).
pub const MAX_VELOCITY: f64 = 1e4;
/// Largest position a restored state may hold, m or rad.
pub const MAX_POSITION: f64 = 1e15;
/// How far beyond its stops a restored state's regulator contraction may lie, as a share
/// of `regulator.stroke`: the stops act at the velocity level (Moreau-Jean), so a tool
/// that hits one overshoots it by up to about a step's travel (1.3 mm of the default
/// 0.15 m stroke measured, under 1 %).
pub const CONTRACTION_SLACK: f64 = 0.1;

/// A saved slave.
#[derive(Debug, Clone)]
pub struct Snapshot {
    mode: Mode,
    params: Params,
    inputs: Inputs,
    start_time: f64,
    stop_time: Option<f64>,
    sim: Option<Simulation>,
    /// The taking adapter's own sub-mode, opaque to the slave (FMI 3.0: event mode).
    adapter_mode: u8,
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
    adapter_mode: u8,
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
    /// Absent in states saved before it existed: 0.
    #[serde(default)]
    adapter_mode: u8,
}

/// The checks a decoded state must pass: what a running slave always keeps true.
/// (`Simulation::from_parts` has checked the parameters, finiteness, the time and the
/// surface's cell count.)
fn check_invariants(
    mode: Mode,
    inputs: &Inputs,
    start_time: f64,
    stop_time: Option<f64>,
    sim: Option<&Simulation>,
) -> SlaveResult {
    if !start_time.is_finite() || stop_time.is_some_and(|t| !(t >= start_time && t.is_finite())) {
        return Err(corrupt(
            "start or stop time not finite, or stop before start",
        ));
    }
    let running = matches!(mode, Mode::Stepping | Mode::Terminated | Mode::Error);
    if running != sim.is_some() {
        return Err(corrupt(format!(
            "state {} with{} a simulation",
            mode_name(mode),
            if sim.is_some() { "" } else { "out" }
        )));
    }
    let now = sim.map_or(0.0, |s| s.time());
    for v in VARIABLES {
        let Access::Input(id, _) = v.access else {
            continue;
        };
        let slot = &inputs[id as usize];
        let ok = v.range.contains(slot.value)
            && slot.slope.is_finite()
            && slot.from.is_finite()
            && (0.0..=now).contains(&slot.from)
            && v.range.contains(slot.signal().at(now));
        if !ok {
            return Err(corrupt(format!(
                "input `{}` = {} + {} (t - {}): the value {}, the line finite from before now",
                v.name,
                slot.value,
                slot.slope,
                slot.from,
                v.range.rule()
            )));
        }
        if let Some(sim) = sim {
            if *sim.input(id) != slot.signal() {
                return Err(corrupt(format!(
                    "input `{}` of the simulation differs from its slot",
                    v.name
                )));
            }
        }
    }
    let Some(sim) = sim else {
        return Ok(());
    };
    let st = sim.state();
    let p = sim.params();
    if st.window.is_some() {
        return Err(corrupt("an FMU has no averaging window"));
    }
    for (i, coordinate) in TABLE.iter().enumerate() {
        let unit = coordinate.unit;
        for (what, x, max, per) in [
            ("position", st.position[i], MAX_POSITION, ""),
            ("velocity", st.velocity[i], MAX_VELOCITY, "/s"),
        ] {
            if !(x.abs() <= max) {
                return Err(corrupt(format!(
                    "the {what} of the {}, {} {unit}{per}, is out of bounds ({} {unit}{per})",
                    coordinate.name,
                    G(x),
                    G(max)
                )));
            }
        }
    }
    let bounded = |xs: &[f64], max: f64| xs.iter().all(|x| x.abs() <= max);
    let ch = &st.chain;
    if !bounded(&[st.topdrive_angle], MAX_POSITION)
        || !bounded(&ch.axial_velocity, MAX_VELOCITY)
        || !bounded(&ch.angular_velocity, MAX_VELOCITY)
        || !bounded(&ch.axial_position, MAX_POSITION)
        || !bounded(&ch.angle, MAX_POSITION)
    {
        return Err(corrupt(format!(
            "the top drive's angle or a pipe node's velocity or position is out of bounds \
             ({} m/s or rad/s, {} m or rad)",
            G(MAX_VELOCITY),
            G(MAX_POSITION)
        )));
    }
    // The regulator's contraction lies between its stops, up to the overshoot of the
    // velocity-level stop law (CONTRACTION_SLACK).
    let c = st.position[CONTRACTION];
    let stroke = p.regulator.stroke;
    let slack = CONTRACTION_SLACK * stroke;
    if p.regulator.enabled && !(-slack..=stroke + slack).contains(&c) {
        return Err(corrupt(format!(
            "a contraction of {} m outside the stops [0, {} m]",
            G(c),
            G(stroke)
        )));
    }
    let cell = 2.0 * std::f64::consts::PI / p.bit.blades as f64 / p.solver.surface_cells as f64;
    if (st.surface.cell() - cell).abs() > 1e-12 * cell {
        return Err(corrupt(format!(
            "surface cell of {} rad (expected {cell} rad)",
            st.surface.cell()
        )));
    }
    if !(0.0..=1.0).contains(&st.last_step) {
        return Err(corrupt(format!("last step of {} s", st.last_step)));
    }
    sim.check_outputs_of_state().map_err(corrupt)?;
    // A step's worth: the next internal step from the state keeps every velocity within
    // bounds (a twist of 1e15 rad or a stretched pipe would not; a running slave's states
    // all do). A step that fails is not held against the state: the slave's own next step
    // reports it. Only a stepping slave steps.
    if mode == Mode::Stepping {
        let mut probe = sim.clone();
        if probe.step().is_ok() {
            let after = probe.state();
            let fast = after
                .velocity
                .iter()
                .chain(&after.chain.axial_velocity)
                .chain(&after.chain.angular_velocity)
                .find(|v| v.abs() > MAX_VELOCITY);
            if let Some(v) = fast {
                return Err(corrupt(format!(
                    "one internal step from it reaches a velocity of {} (more than {}): its positions are not a drill string's",
                    G(*v),
                    G(MAX_VELOCITY)
                )));
            }
        }
    }
    Ok(())
}

fn corrupt(msg: impl std::fmt::Display) -> SlaveError {
    SlaveError::BadState(format!("corrupt drillsim FMU state: {msg}"))
}

/// Copies `from`'s simulation into `to`, reusing its buffers when the parameters match.
fn copy_sim(to: &mut Option<Simulation>, from: &Option<Simulation>) {
    match (to, from) {
        (Some(mine), Some(theirs)) if mine.params() == theirs.params() => {
            // The same parameters: the same chain and surface, and `theirs` is finite.
            mine.restore_state(theirs.state());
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
            adapter_mode: 0,
        }
    }

    /// The adapter's sub-mode saved with the snapshot (0 unless set).
    pub fn adapter_mode(&self) -> u8 {
        self.adapter_mode
    }

    /// Saves an adapter's sub-mode with the snapshot (FMI 3.0: 1 in event mode).
    pub fn set_adapter_mode(&mut self, mode: u8) {
        self.adapter_mode = mode;
    }

    /// Overwrites `self` with the slave's current state, reusing buffers.
    pub fn update_from(&mut self, s: &Slave) {
        self.mode = s.mode;
        self.params.clone_from(&s.params);
        self.inputs = s.inputs;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        copy_sim(&mut self.sim, &s.sim);
        self.adapter_mode = 0;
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
            adapter_mode: self.adapter_mode,
        };
        let mut bytes = TAG.to_vec();
        ciborium::into_writer(&record, &mut bytes)
            .map_err(|e| SlaveError::BadState(e.to_string()))?;
        let crc = crc32(&bytes);
        bytes.extend_from_slice(&crc.to_le_bytes());
        Ok(bytes)
    }

    /// Rebuilds a snapshot from bytes made by [`Snapshot::serialize`] for the same model.
    pub fn deserialize(bytes: &[u8], guid: &str) -> SlaveResult<Snapshot> {
        let Some(body) = bytes.strip_prefix(TAG.as_slice()) else {
            return Err(SlaveError::BadState(
                "not a drillsim FMU state (missing format tag)".into(),
            ));
        };
        let Some(split) = body.len().checked_sub(4) else {
            return Err(corrupt("truncated"));
        };
        let (body, sum) = body.split_at(split);
        let expected = u32::from_le_bytes(sum.try_into().expect("4 bytes"));
        if crc32(&bytes[..bytes.len() - 4]) != expected {
            return Err(corrupt("checksum mismatch (truncated or altered)"));
        }
        let mut rest = body;
        let r: Record = ciborium::from_reader(&mut rest).map_err(corrupt)?;
        if !rest.is_empty() {
            return Err(corrupt(format!("{} bytes after the record", rest.len())));
        }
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
        let sim = match r.sim {
            Some(state) => Some(
                Simulation::from_parts(r.params.clone(), state)
                    .map_err(|e| SlaveError::BadState(format!("FMU state does not fit: {e}")))?,
            ),
            None => {
                // Before initialization the ranges are not checked yet (that is the exit
                // of initialization's job), but every Real parameter must be finite, as
                // its own set would have required.
                for v in crate::variables::VARIABLES {
                    if let crate::variables::Access::RealParam(get, _) = v.access {
                        let x = get(&r.params);
                        if !x.is_finite() {
                            return Err(SlaveError::BadState(format!(
                                "FMU state does not fit: `{}` = {x}: must be finite",
                                v.name
                            )));
                        }
                    }
                }
                None
            }
        };
        check_invariants(r.mode, &r.inputs, r.start_time, r.stop_time, sim.as_ref())?;
        Ok(Snapshot {
            mode: r.mode,
            params: r.params,
            inputs: r.inputs,
            start_time: r.start_time,
            stop_time: r.stop_time,
            sim,
            adapter_mode: r.adapter_mode,
        })
    }
}
