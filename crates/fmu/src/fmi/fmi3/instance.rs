//! One FMI 3.0 Co-Simulation instance: the shared [`InstanceCore`] (the slave, the logger,
//! the strings handed out, the FMU states), the importer's event-mode flags and the FMI 3.0 state
//! machine ([`Machine3`], with one allowed-states mask per function, [`mask3`]). Event
//! mode is the slave's stepping mode seen by an importer that uses it
//! (`eventModeUsed`): the slave itself knows no FMI states.

use super::super::instance_core::InstanceCore;
use super::super::logger::{Category, Logger};
use super::types::*;
use crate::cosim::Mode;

/// States of the FMI 3.0 Co-Simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Machine3 {
    /// After instantiation or reset.
    Instantiated,
    /// Between `fmi3EnterInitializationMode` and `fmi3ExitInitializationMode`.
    InitializationMode,
    /// Event mode (only with `eventModeUsed`).
    EventMode,
    /// Step mode: `fmi3DoStep`.
    StepMode,
    /// After `fmi3Terminate`.
    Terminated,
    /// After a failed step: get, FMU state, reset and free only.
    Error,
}

impl Machine3 {
    /// This state's bit in the masks.
    pub fn bit(self) -> u32 {
        1 << self as u32
    }
    /// The state's name for messages.
    pub fn name(self) -> &'static str {
        match self {
            Machine3::Instantiated => "Instantiated",
            Machine3::InitializationMode => "Initialization Mode",
            Machine3::EventMode => "Event Mode",
            Machine3::StepMode => "Step Mode",
            Machine3::Terminated => "Terminated",
            Machine3::Error => "Error",
        }
    }
}

/// Allowed-states masks of the FMI 3.0 functions.
pub mod mask3 {
    use super::Machine3::*;
    /// Instantiated.
    pub const INSTANTIATED: u32 = 1 << Instantiated as u32;
    /// Initialization Mode.
    pub const INIT: u32 = 1 << InitializationMode as u32;
    /// Event Mode.
    pub const EVENT: u32 = 1 << EventMode as u32;
    /// Step Mode.
    pub const STEP: u32 = 1 << StepMode as u32;
    /// Terminated.
    pub const TERMINATED: u32 = 1 << Terminated as u32;
    /// Error.
    pub const ERROR: u32 = 1 << Error as u32;
    /// Every state: debug logging, reset, FMU states, unsupported functions.
    pub const ANY: u32 = INSTANTIATED | INIT | EVENT | STEP | TERMINATED | ERROR;
    /// `fmi3Get*`: also in Instantiated, where parameters and inputs read their start
    /// values and outputs the preview of initialization (FMI 3.0 2.3.2 allows it, as the
    /// Reference FMUs do).
    pub const GET: u32 = INSTANTIATED | INIT | EVENT | STEP | TERMINATED | ERROR;
    /// `fmi3Set*` (per-variable rules on top).
    pub const SET: u32 = INSTANTIATED | INIT | EVENT | STEP;
    /// `fmi3GetDirectionalDerivative` (FMI 3.0 3.2 and 4.2: Initialization, Event and Step
    /// Mode, and Terminated; and Error, where the outputs stay readable).
    pub const DERIVATIVES: u32 = INIT | EVENT | STEP | TERMINATED | ERROR;
    /// `fmi3Terminate`.
    pub const TERMINATE: u32 = EVENT | STEP;
}

/// Marks a live FMI 3.0 instance.
const MAGIC3: u64 = 0x4452_494c_4c33_494d;

/// The FMI 2.0 adapter's result type serves: `fmi3Status` is `fmi2Status` (a C `int`).
pub use super::super::instance::FmiResult;

/// One FMI 3.0 instance: the shared core and the importer's event-mode flags.
#[repr(C)]
pub struct Instance3 {
    /// Logger, slave, strings and states.
    pub core: InstanceCore,
    /// The importer uses event mode (`eventModeUsed`).
    pub event_mode_used: bool,
    /// The importer allows early return (`earlyReturnAllowed`).
    pub early_return_allowed: bool,
    /// In event mode (with `eventModeUsed`, after initialization or an early return).
    pub in_event_mode: bool,
}

impl Instance3 {
    /// A just-instantiated instance.
    pub fn new(log: Logger, event_mode_used: bool, early_return_allowed: bool) -> Self {
        Instance3 {
            core: InstanceCore::new(MAGIC3, log),
            event_mode_used,
            early_return_allowed,
            in_event_mode: false,
        }
    }

    /// The FMI 3.0 state.
    pub fn machine(&self) -> Machine3 {
        match self.core.slave.mode() {
            Mode::Instantiated => Machine3::Instantiated,
            Mode::Initialization => Machine3::InitializationMode,
            Mode::Stepping if self.in_event_mode => Machine3::EventMode,
            Mode::Stepping => Machine3::StepMode,
            Mode::Terminated => Machine3::Terminated,
            Mode::Error => Machine3::Error,
        }
    }

    /// Logs an error in `logStatusError` and returns `Err(fmi3Error)`.
    pub fn fail<T>(&mut self, args: std::fmt::Arguments) -> FmiResult<T> {
        self.core.log.log(fmi3Error, Category::StatusError, args);
        Err(fmi3Error)
    }
}

impl crate::fmi::adapter::Adapter for Instance3 {
    const MAGIC: u64 = MAGIC3;
    fn core(&mut self) -> &mut InstanceCore {
        &mut self.core
    }
    fn state(&self) -> (u32, &'static str) {
        let m = self.machine();
        (m.bit(), m.name())
    }
    fn fail<T>(&mut self, args: std::fmt::Arguments) -> FmiResult<T> {
        Instance3::fail(self, args)
    }
}

/// A state's adapter mode: taken in event mode.
const IN_EVENT_MODE: u8 = 1;

impl crate::fmi::state::StateAdapter for Instance3 {
    fn token() -> &'static str {
        super::xml::instantiation_token()
    }
    const STATE: &'static str = "FMUState";
    const MAX_ADAPTER_MODE: u8 = IN_EVENT_MODE;
    fn adapter_mode(&self) -> u8 {
        if self.in_event_mode {
            IN_EVENT_MODE
        } else {
            0
        }
    }
    /// Back in event mode only if the state was, it steps, and the importer uses it.
    fn restored(&mut self, mode: u8) {
        self.in_event_mode = mode == IN_EVENT_MODE
            && self.core.slave.mode() == crate::cosim::Mode::Stepping
            && self.event_mode_used;
    }
}
