//! The version-neutral co-simulation slave: everything an FMU instance does, without
//! knowing FMI. The FMI 2.0 and 3.0 adapters (`drillsim::fmi` and `drillsim::fmi::fmi3`, in
//! `crates/fmu`) map their calls, state masks, statuses and logging onto it.
//!
//! - a mode machine ([`Mode`]);
//! - the inputs keyed by id, with their interpolation ([`inputs`]);
//! - the preview: in initialization, outputs are those of the simulation that exit
//!   initialization would build from the current parameters and inputs (the stationary
//!   drilling state at t = 0); built once and reused until a parameter or input changes;
//! - exit initialization, which builds the [`Simulation`];
//! - `do_step`, which returns the events of the step to the caller ([`step`]);
//! - one generic get/set driven by the variable table ([`values`]), per value type
//!   ([`scalar`]);
//! - snapshots for FMU states ([`snapshot`]);
//! - the directional derivatives of the outputs with respect to the inputs
//!   ([`derivatives`]).
//!
//! Every call either does all it was asked or nothing: arguments are checked first, then
//! applied. Errors are typed ([`SlaveError`]); the slave holds no raw pointer and no
//! logger.

pub mod crc;
pub mod derivatives;
pub mod error;
pub mod inputs;
pub mod scalar;
pub mod snapshot;
pub mod step;
pub mod values;

pub use error::{SlaveError, SlaveResult};

use crate::model::Params;
use crate::outputs::Outputs;
use crate::sim::Simulation;
use crate::variables::InputId;
use error::bad;
use inputs::{start_inputs, Inputs};
use serde::{Deserialize, Serialize};

/// The slave's mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// Just created or reset: parameters and inputs may be set.
    Instantiated,
    /// In initialization: parameters and inputs may be set, outputs read (the preview).
    Initialization,
    /// Stepping: inputs may be set, steps taken, outputs read.
    Stepping,
    /// Terminated: outputs stay readable.
    Terminated,
    /// A step failed: only reads, snapshots and reset.
    Error,
}

/// One co-simulation slave.
#[derive(Debug, Clone)]
pub struct Slave {
    pub(crate) mode: Mode,
    pub(crate) params: Params,
    pub(crate) inputs: Inputs,
    /// Experiment start time: external time = start time + simulation time.
    pub(crate) start_time: f64,
    /// Experiment stop time, if defined: a step past it is refused.
    pub(crate) stop_time: Option<f64>,
    pub(crate) sim: Option<Simulation>,
    preview: Option<Simulation>,
}

impl Default for Slave {
    fn default() -> Self {
        Slave::new()
    }
}

impl Slave {
    /// A just-created slave: default parameters, inputs at their start values.
    pub fn new() -> Self {
        Slave {
            mode: Mode::Instantiated,
            params: Params::default(),
            inputs: start_inputs(),
            start_time: 0.0,
            stop_time: None,
            sim: None,
            preview: None,
        }
    }

    /// The mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Puts the slave in the error state: what an adapter does after a panic inside an
    /// exported function, so that only the calls the standard allows there are served.
    pub fn enter_error_state(&mut self) {
        self.mode = Mode::Error;
    }

    /// The experiment's start time (`fmi2SetupExperiment` / `fmi3EnterInitializationMode`), s.
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// The current parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The running simulation (from exit initialization on).
    pub fn simulation(&self) -> Option<&Simulation> {
        self.sim.as_ref()
    }

    /// Back to the just-created state.
    pub fn reset(&mut self) {
        *self = Slave::new();
    }

    /// The experiment's start and (optional) stop time, in the external time.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> SlaveResult {
        if !start.is_finite() {
            return Err(bad(format!(
                "startTime = {} must be finite",
                crate::numbers::G(start)
            )));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(bad(format!(
                    "stopTime = {} must be finite and not before startTime = {}",
                    crate::numbers::G(stop),
                    crate::numbers::G(start)
                )));
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        Ok(())
    }

    /// Enters initialization.
    pub fn enter_initialization(&mut self) -> SlaveResult {
        self.expect_mode(&[Mode::Instantiated])?;
        self.mode = Mode::Initialization;
        Ok(())
    }

    /// Builds the simulation (a bad parameter is an error naming it; the slave stays in
    /// initialization so that it can be corrected).
    pub fn exit_initialization(&mut self) -> SlaveResult {
        self.expect_mode(&[Mode::Initialization])?;
        let sim = match self.preview.take() {
            Some(sim) => sim,
            None => self.build()?,
        };
        self.sim = Some(sim);
        self.mode = Mode::Stepping;
        Ok(())
    }

    /// Ends the simulation; outputs stay readable.
    pub fn terminate(&mut self) -> SlaveResult {
        self.expect_mode(&[Mode::Stepping])?;
        self.mode = Mode::Terminated;
        Ok(())
    }

    /// External time now: start time + simulated time (the start time before
    /// initialization ends).
    #[inline]
    pub fn time(&self) -> f64 {
        self.start_time + self.sim_time()
    }

    /// Simulated time now (0 before initialization ends).
    #[inline]
    pub fn sim_time(&self) -> f64 {
        self.sim.as_ref().map_or(0.0, |s| s.time())
    }

    #[inline]
    fn expect_mode(&self, allowed: &[Mode]) -> SlaveResult {
        if allowed.contains(&self.mode) {
            Ok(())
        } else {
            Err(SlaveError::WrongMode {
                mode: mode_name(self.mode),
            })
        }
    }

    fn build(&self) -> Result<Simulation, crate::Error> {
        Slave::build_from(self.params.clone(), &self.inputs)
    }

    /// The simulation of `params` with the inputs `inputs` from t = 0.
    fn build_from(params: Params, inputs: &inputs::Inputs) -> Result<Simulation, crate::Error> {
        let mut sim = Simulation::new(
            params,
            inputs::slot(inputs, InputId::Hookload).signal(),
            inputs::slot(inputs, InputId::TopdriveSpeed).signal(),
        )?;
        sim.set_topdrive_torque(inputs::slot(inputs, InputId::TopdriveTorque).signal())?;
        Ok(sim)
    }

    /// The preview is stale once a parameter or input changes. (Tested first: while
    /// stepping there is none, and the assignment alone calls the drop of a simulation.)
    #[inline]
    pub(crate) fn invalidate_preview(&mut self) {
        if self.preview.is_some() {
            self.preview = None;
        }
    }

    /// The outputs now: of the simulation, or (before initialization ends) of the one
    /// initialization would build.
    pub fn outputs(&mut self) -> SlaveResult<Outputs> {
        self.prepare_outputs()?;
        Ok(*self.current_outputs().expect("prepared above"))
    }

    /// Input `id` set to the checked value `x` (finite, in range) from now on
    /// ([`InputSlot::set_value`](inputs::InputSlot::set_value)), its line passed to the
    /// running simulation. The line's three numbers are finite by construction (`x`
    /// checked, the slope 0 or a checked derivative, the start the simulated time), so it
    /// goes in as [`Simulation::set_finite_input_line`] takes it: the check a rig's set
    /// already made is not made again.
    #[inline(always)]
    pub(crate) fn write_input(&mut self, id: InputId, x: f64) -> SlaveResult {
        let Slave { inputs, sim, .. } = self;
        let slot = &mut inputs[id as usize];
        let Some(sim) = sim else {
            slot.set_value(0.0, x);
            return Ok(());
        };
        slot.set_value(sim.time(), x);
        sim.set_finite_input_line(id, (slot.value, slot.slope, slot.from))?;
        Ok(())
    }

    /// Passes input `id`'s line to the running simulation (inlined into the set: out of
    /// line its prologue and result cost as much as the write).
    #[inline(always)]
    fn apply_input(&mut self, id: InputId) -> SlaveResult {
        let inputs::InputSlot {
            value, slope, from, ..
        } = *inputs::slot(&self.inputs, id);
        let Some(sim) = &mut self.sim else {
            return Ok(());
        };
        match id {
            InputId::Hookload => sim.set_hookload_line(value, slope, from)?,
            InputId::TopdriveSpeed => sim.set_topdrive_speed_line(value, slope, from)?,
            InputId::TopdriveTorque => sim.set_topdrive_torque_line(value, slope, from)?,
        }
        Ok(())
    }
}

/// A mode's name in messages (the FMI 2.0 state names).
pub fn mode_name(m: Mode) -> &'static str {
    match m {
        Mode::Instantiated => "instantiated",
        Mode::Initialization => "initializationMode",
        Mode::Stepping => "stepComplete",
        Mode::Terminated => "terminated",
        Mode::Error => "error",
    }
}
