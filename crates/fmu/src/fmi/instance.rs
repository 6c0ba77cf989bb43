//! One FMI 2.0 instance: the shared [`InstanceCore`] (the slave, the logger, the strings
//! handed out, the FMU states) and nothing else. The FMI 2.0
//! Co-Simulation state machine is the slave's mode seen through [`Machine`], with one
//! allowed-states bitmask per function ([`mask`]), as in the standard's state chart.
//!
//! A rejected call logs in category `logStatusError` and returns `fmi2Error`, leaving the
//! instance unchanged.

use super::instance_core::InstanceCore;
use super::logger::Logger;
use super::types::*;
use crate::cosim::Mode;

pub use super::logger::Category;

/// States of the FMI 2.0 Co-Simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Machine {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep`.
    StepComplete,
    /// After `fmi2Terminate`.
    Terminated,
    /// After a failed step: only get, FMU state, reset and free are allowed.
    Error,
    /// Unusable (not entered by this FMU, kept for completeness of the masks).
    Fatal,
}

impl Machine {
    /// This state's bit in the allowed-states masks.
    pub fn bit(self) -> u32 {
        1 << self as u32
    }
    /// The state's name for messages.
    pub fn name(self) -> &'static str {
        match self {
            Machine::Instantiated => "instantiated",
            Machine::InitializationMode => "initializationMode",
            Machine::StepComplete => "stepComplete",
            Machine::Terminated => "terminated",
            Machine::Error => "error",
            Machine::Fatal => "fatal",
        }
    }
    /// The FMI 2.0 state of a slave mode.
    pub fn of(mode: Mode) -> Machine {
        match mode {
            Mode::Instantiated => Machine::Instantiated,
            Mode::Initialization => Machine::InitializationMode,
            Mode::Stepping => Machine::StepComplete,
            Mode::Terminated => Machine::Terminated,
            Mode::Error => Machine::Error,
        }
    }
}

/// Allowed-states bitmasks, one per group of functions.
pub mod mask {
    use super::Machine::*;
    /// `instantiated`.
    pub const INSTANTIATED: u32 = 1 << Instantiated as u32;
    /// `initializationMode`.
    pub const INIT: u32 = 1 << InitializationMode as u32;
    /// `stepComplete`.
    pub const STEP: u32 = 1 << StepComplete as u32;
    /// `terminated`.
    pub const TERMINATED: u32 = 1 << Terminated as u32;
    /// `error`.
    pub const ERROR: u32 = 1 << Error as u32;
    /// `fatal`.
    pub const FATAL: u32 = 1 << Fatal as u32;
    /// Every state but fatal: debug logging, reset, FMU state functions.
    pub const ANY_BUT_FATAL: u32 = INSTANTIATED | INIT | STEP | TERMINATED | ERROR;
    /// Every state: `fmi2FreeInstance`.
    pub const ANY: u32 = ANY_BUT_FATAL | FATAL;
    /// `fmi2Get*` and `fmi2GetDirectionalDerivative`.
    pub const GET: u32 = INIT | STEP | TERMINATED | ERROR;
    /// `fmi2Set*` and `fmi2SetRealInputDerivatives` (per-variable rules on top).
    pub const SET: u32 = INSTANTIATED | INIT | STEP;
    /// `fmi2GetRealOutputDerivatives`.
    pub const OUTPUT_DERIVATIVES: u32 = STEP | TERMINATED | ERROR;
    /// `fmi2Get*Status`.
    pub const STATUS: u32 = STEP | TERMINATED;
}

/// Marks a live FMI 2.0 instance, to reject pointers that are not ours.
const MAGIC: u64 = 0x4452_494c_4c53_494d;

/// Result of an adapter operation (FMI 2.0 or 3.0, whose statuses are both a C `int`):
/// `Err` carries the status already logged.
pub type FmiResult<T = ()> = Result<T, fmi2Status>;

/// One FMI 2.0 instance: the shared core under the FMI 2.0 state machine.
#[repr(C)]
pub struct Instance {
    /// Logger, slave, strings and states.
    pub core: InstanceCore,
}

impl Instance {
    /// A just-instantiated instance.
    pub fn new(log: Logger) -> Self {
        Instance {
            core: InstanceCore::new(MAGIC, log),
        }
    }

    /// The FMI 2.0 state.
    pub fn machine(&self) -> Machine {
        Machine::of(self.core.slave.mode())
    }

    /// Logs an error in `logStatusError` and returns `Err(fmi2Error)`.
    pub fn fail<T>(&mut self, args: std::fmt::Arguments) -> FmiResult<T> {
        self.core.log.log(fmi2Error, Category::StatusError, args);
        Err(fmi2Error)
    }

    /// Logs a status query that cannot be answered (in `logStatusError`, with status
    /// `fmi2Discard`) and returns `Err(fmi2Discard)`, as the Reference-FMUs do.
    pub fn discard<T>(&mut self, args: std::fmt::Arguments) -> FmiResult<T> {
        self.core.log.log(fmi2Discard, Category::StatusError, args);
        Err(fmi2Discard)
    }
}

impl super::adapter::Adapter for Instance {
    const MAGIC: u64 = MAGIC;
    fn core(&mut self) -> &mut InstanceCore {
        &mut self.core
    }
    fn state(&self) -> (u32, &'static str) {
        let m = self.machine();
        (m.bit(), m.name())
    }
    fn fail<T>(&mut self, args: std::fmt::Arguments) -> FmiResult<T> {
        Instance::fail(self, args)
    }
}

impl super::state::StateAdapter for Instance {
    fn token() -> &'static str {
        super::xml::guid()
    }
    const STATE: &'static str = "FMUstate";
    const MAX_ADAPTER_MODE: u8 = 0;
    fn adapter_mode(&self) -> u8 {
        0
    }
    fn restored(&mut self, _mode: u8) {}
}
