//! One FMU instance: the calling-sequence state machine (one allowed-states bitmask per
//! function, as in the FMI 2.0 Co-Simulation state chart), the logger, parameters and
//! inputs by value reference, and the [`Simulation`] built at `fmi2ExitInitializationMode`.
//!
//! Every call either does all it was asked or nothing: arguments are checked first (value
//! references, types, causality, finite values), then applied. A rejected call logs in
//! category `logStatusError` and returns `fmi2Error`, leaving the instance unchanged.
//!
//! # Logging
//!
//! Categories `logEvents`, `logStatusError` and `logAll` (`logAll` includes the other
//! two). Error messages are not debug logging: `logStatusError` is on from
//! `fmi2Instantiate` whatever `loggingOn` says, and only an explicit
//! `fmi2SetDebugLogging(c, fmi2False, ...)` naming it (or all categories) silences it.
//! `loggingOn` switches `logEvents` and `logAll`. Messages go to the logger as the
//! argument of format `"%s"`.
//!
//! # Inputs and their derivatives
//!
//! Each input is the line `value + slope (t - from)` (an [`InputSignal::Linear`]).
//! - `fmi2SetReal` of an input starts a new line at the current time with the given
//!   value; its slope becomes 0 unless `fmi2SetRealInputDerivatives` was (or is, later)
//!   called for that input at the same communication point.
//! - `fmi2SetRealInputDerivatives` (order 1 only) sets the slope of the line from the
//!   current time on, keeping the input's current value.
//! - Derivatives belong to the communication step they were set for (the standard sets
//!   inputs and their derivatives "with respect to the beginning of a communication time
//!   step"): after each `fmi2DoStep` the marks are cleared, so the next `fmi2SetReal`
//!   without a derivative makes the input constant. An input not set at all keeps its line.
//!
//! # Outputs before initialization ends
//!
//! In initialization mode `fmi2Get*` of an output returns the values of the simulation
//! that `fmi2ExitInitializationMode` would build from the current parameters and inputs
//! (the stationary drilling state at t = 0); it is built once and reused until a parameter
//! or input changes. Invalid parameters make such a get fail with the parameter's name.

use super::state::FmuState;
use super::types::*;
use crate::inputs::InputSignal;
use crate::model::Params;
use crate::outputs::Outputs;
use crate::sim::Simulation;
use crate::variables::{self, Access, InputId, VarType, Variable, VARIABLES};
use serde::{Deserialize, Serialize};
use std::ffi::{CStr, CString};
use std::io::Write;

/// States of the FMI 2.0 Co-Simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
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

/// Log categories of `modelDescription.xml`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Stick, slip, lift-off, touch-down, layer entry, solver cap.
    Events = 0,
    /// Every rejected call and failed step.
    StatusError = 1,
    /// Every FMI call (a trace).
    All = 2,
}

impl Category {
    /// All categories in `LogCategories` order.
    pub const ALL: [Category; 3] = [Category::Events, Category::StatusError, Category::All];
    /// The name in `modelDescription.xml`.
    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::StatusError => "logStatusError",
            Category::All => "logAll",
        }
    }
    /// One line for `LogCategories`.
    pub fn description(self) -> &'static str {
        match self {
            Category::Events => "Stick, slip, lift-off, touch-down and layer entry of the bit",
            Category::StatusError => "Rejected calls and failed steps (on unless switched off)",
            Category::All => "Every FMI call",
        }
    }
    fn c_name(self) -> &'static CStr {
        match self {
            Category::Events => c"logEvents",
            Category::StatusError => c"logStatusError",
            Category::All => c"logAll",
        }
    }
}

/// The importer's logger and which categories are on. Messages are formatted into one
/// reused buffer and passed as the argument of format `"%s"`.
pub struct Logger {
    name: CString,
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    enabled: [bool; 3],
    buf: Vec<u8>,
}

impl Logger {
    /// A logger for instance `name`; `logStatusError` is on, the others follow `logging_on`.
    pub fn new(
        name: CString,
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        logging_on: bool,
    ) -> Self {
        Logger {
            name,
            callback,
            env,
            enabled: [logging_on, true, logging_on],
            buf: Vec::with_capacity(512),
        }
    }

    /// The instance name.
    pub fn instance_name(&self) -> &str {
        self.name.to_str().unwrap_or("?")
    }

    /// Switches one category on or off.
    pub fn set_enabled(&mut self, c: Category, on: bool) {
        self.enabled[c as usize] = on;
    }

    /// Whether messages of category `c` reach the logger (`logAll` includes the others).
    pub fn enabled(&self, c: Category) -> bool {
        self.callback.is_some()
            && (self.enabled[c as usize] || self.enabled[Category::All as usize])
    }

    /// Sends one message if its category is on.
    pub fn log(&mut self, status: fmi2Status, c: Category, args: std::fmt::Arguments) {
        let Some(callback) = self.callback else {
            return;
        };
        if !self.enabled(c) {
            return;
        }
        self.buf.clear();
        let _ = self.buf.write_fmt(args);
        for b in self.buf.iter_mut().filter(|b| **b == 0) {
            *b = b'?';
        }
        self.buf.push(0);
        // SAFETY: the importer's logger, called as the standard prescribes; every string
        // is NUL-terminated and the user message is an argument, never the format.
        unsafe {
            callback(
                self.env,
                self.name.as_ptr(),
                status,
                c.c_name().as_ptr(),
                c"%s".as_ptr(),
                self.buf.as_ptr() as *const std::ffi::c_char,
            );
        }
    }
}

/// One input's line `value + slope (t - from)` and whether its derivative was set at the
/// current communication point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputSlot {
    /// Value at `from`.
    pub value: f64,
    /// Slope, per second.
    pub slope: f64,
    /// Simulation time the line starts, s.
    pub from: f64,
    /// `fmi2SetRealInputDerivatives` was called since the last `fmi2DoStep`.
    pub derivative_set: bool,
}

impl InputSlot {
    fn start(value: f64) -> Self {
        InputSlot {
            value,
            slope: 0.0,
            from: 0.0,
            derivative_set: false,
        }
    }
    /// The signal for the core.
    pub fn signal(&self) -> InputSignal {
        InputSignal::Linear {
            value: self.value,
            slope: self.slope,
            from: self.from,
        }
    }
}

fn start_inputs() -> [InputSlot; 2] {
    let mut slots = [InputSlot::start(0.0); 2];
    for v in VARIABLES {
        if let Access::Input(id, start) = v.access {
            slots[id as usize] = InputSlot::start(start);
        }
    }
    slots
}

/// Marks a live instance, to reject pointers that are not ours.
const MAGIC: u64 = 0x4452_494c_4c53_494d;

/// Result of an internal operation: `Err` carries the status already logged.
pub type FmiResult<T = ()> = Result<T, fmi2Status>;

/// One FMU instance.
pub struct Instance {
    magic: u64,
    /// Logger and categories.
    pub log: Logger,
    /// State-machine state.
    pub machine: Machine,
    /// Current parameters.
    pub params: Params,
    /// Hookload and top-drive speed lines, indexed by [`InputId`].
    pub inputs: [InputSlot; 2],
    /// `startTime` of `fmi2SetupExperiment`: FMU time = start time + simulation time.
    pub start_time: f64,
    /// The running simulation, from `fmi2ExitInitializationMode` on.
    pub sim: Option<Simulation>,
    /// The simulation initialization would build now (for gets in initialization mode).
    preview: Option<Simulation>,
    /// Strings handed out by the last `fmi2GetString`.
    strings: Vec<CString>,
    /// FMU states created for this instance and not yet freed.
    pub(crate) states: Vec<*mut FmuState>,
}

impl Instance {
    /// A just-instantiated instance.
    pub fn new(log: Logger) -> Self {
        Instance {
            magic: MAGIC,
            log,
            machine: Machine::Instantiated,
            params: Params::default(),
            inputs: start_inputs(),
            start_time: 0.0,
            sim: None,
            preview: None,
            strings: Vec::new(),
            states: Vec::new(),
        }
    }

    /// Whether this looks like a live instance.
    pub fn is_live(&self) -> bool {
        self.magic == MAGIC
    }

    /// Marks the instance dead before it is dropped.
    pub fn kill(&mut self) {
        self.magic = 0;
    }

    /// Logs an error in `logStatusError` and returns `Err(fmi2Error)`.
    pub fn fail<T>(&mut self, args: std::fmt::Arguments) -> FmiResult<T> {
        self.log.log(fmi2Error, Category::StatusError, args);
        Err(fmi2Error)
    }

    /// Checks that `func` may be called in the current state.
    pub fn check_state(&mut self, func: &str, allowed: u32) -> FmiResult {
        if self.machine.bit() & allowed != 0 {
            return Ok(());
        }
        let state = self.machine.name();
        self.fail(format_args!("{func}: not allowed in state {state}"))
    }

    /// Back to the just-instantiated state: default parameters, start inputs, no
    /// simulation. Logging settings and FMU states stay.
    pub fn reset(&mut self) {
        self.machine = Machine::Instantiated;
        self.params = Params::default();
        self.inputs = start_inputs();
        self.start_time = 0.0;
        self.sim = None;
        self.preview = None;
        self.strings.clear();
    }

    /// Simulation time now (0 before initialization ends).
    pub fn sim_time(&self) -> f64 {
        self.sim.as_ref().map_or(0.0, |s| s.time())
    }

    /// The preview is stale once a parameter or input changes.
    pub fn invalidate_preview(&mut self) {
        self.preview = None;
    }

    fn build(&self) -> Result<Simulation, crate::Error> {
        Simulation::new(
            self.params.clone(),
            self.inputs[InputId::Hookload as usize].signal(),
            self.inputs[InputId::TopdriveSpeed as usize].signal(),
        )
    }

    /// `fmi2ExitInitializationMode`: builds the simulation (a bad parameter is an error
    /// naming it; the instance stays in initialization mode so it can be corrected).
    pub fn exit_initialization(&mut self) -> FmiResult {
        let sim = match self.preview.take() {
            Some(sim) => sim,
            None => match self.build() {
                Ok(sim) => sim,
                Err(e) => return self.fail(format_args!("fmi2ExitInitializationMode: {e}")),
            },
        };
        self.sim = Some(sim);
        self.machine = Machine::StepComplete;
        Ok(())
    }

    /// The outputs now: of the simulation, or (before initialization ends) of the one
    /// initialization would build.
    fn outputs(&mut self) -> FmiResult<Outputs> {
        if let Some(sim) = &self.sim {
            return Ok(*sim.outputs());
        }
        if self.preview.is_none() {
            match self.build() {
                Ok(sim) => self.preview = Some(sim),
                Err(e) => {
                    return self.fail(format_args!(
                        "outputs are not available before initialization: {e}"
                    ))
                }
            }
        }
        Ok(*self.preview.as_ref().expect("built above").outputs())
    }

    fn lookup(&mut self, func: &str, vr: u32, ty: VarType) -> FmiResult<&'static Variable> {
        match variables::by_vr(vr) {
            Some(v) if v.var_type() == ty => Ok(v),
            Some(v) => self.fail(format_args!(
                "{func}: value reference {vr} (`{}`) is of type {:?}, not {ty:?}",
                v.name,
                v.var_type()
            )),
            None => self.fail(format_args!("{func}: unknown value reference {vr}")),
        }
    }

    /// Parameters are fixed: settable only before initialization ends.
    fn check_parameter(&mut self, func: &str, v: &Variable) -> FmiResult {
        match self.machine {
            Machine::Instantiated | Machine::InitializationMode => Ok(()),
            m => self.fail(format_args!(
                "{func}: parameter `{}` is fixed and cannot be set in state {} (only before fmi2ExitInitializationMode)",
                v.name,
                m.name()
            )),
        }
    }

    fn not_settable(&mut self, func: &str, v: &Variable) -> FmiResult {
        self.fail(format_args!(
            "{func}: `{}` is an output and cannot be set",
            v.name
        ))
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> FmiResult {
        let mut outputs = None;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup("fmi2GetReal", *vr, VarType::Real)?;
            *slot = match v.access {
                Access::RealParam(get, _) => get(&self.params),
                Access::Input(id, _) => self.inputs[id as usize].signal().at(self.sim_time()),
                Access::RealOut(f) => f(&self.cached_outputs(&mut outputs)?),
                _ => unreachable!("a Real variable"),
            };
        }
        Ok(())
    }

    fn cached_outputs(&mut self, cache: &mut Option<Outputs>) -> FmiResult<Outputs> {
        if let Some(o) = cache {
            return Ok(*o);
        }
        let o = self.outputs()?;
        *cache = Some(o);
        Ok(o)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> FmiResult {
        let mut outputs = None;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup("fmi2GetInteger", *vr, VarType::Integer)?;
            *slot = match v.access {
                Access::IntParam(get, _) => get(&self.params),
                Access::IntOut(f) => f(&self.cached_outputs(&mut outputs)?),
                _ => unreachable!("an Integer variable"),
            };
        }
        Ok(())
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [fmi2Boolean]) -> FmiResult {
        let mut outputs = None;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup("fmi2GetBoolean", *vr, VarType::Boolean)?;
            let b = match v.access {
                Access::BoolParam(get, _) => get(&self.params),
                Access::BoolOut(f) => f(&self.cached_outputs(&mut outputs)?),
                _ => unreachable!("a Boolean variable"),
            };
            *slot = b as fmi2Boolean;
        }
        Ok(())
    }

    /// `fmi2GetString`: the strings stay valid until the next `fmi2GetString` on this
    /// instance, or until it is freed.
    pub fn get_string(&mut self, vrs: &[u32]) -> FmiResult<&[CString]> {
        let mut strings = std::mem::take(&mut self.strings);
        strings.clear();
        for vr in vrs {
            let v = match self.lookup("fmi2GetString", *vr, VarType::String) {
                Ok(v) => v,
                Err(e) => {
                    self.strings = strings;
                    return Err(e);
                }
            };
            let Access::StringParam(get, _) = v.access else {
                unreachable!("a String variable")
            };
            // Set strings never hold NUL (they came from C strings).
            strings.push(CString::new(get(&self.params)).unwrap_or_default());
        }
        self.strings = strings;
        Ok(&self.strings)
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        const F: &str = "fmi2SetReal";
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(F, *vr, VarType::Real)?;
            match v.access {
                Access::RealParam(..) => self.check_parameter(F, v)?,
                Access::Input(..) => {}
                _ => self.not_settable(F, v)?,
            }
            if !x.is_finite() {
                return self.fail(format_args!("{F}: `{}` = {x}: must be finite", v.name));
            }
        }
        for (vr, x) in vrs.iter().zip(values) {
            let v = variables::by_vr(*vr).expect("checked above");
            match v.access {
                Access::RealParam(_, set) => set(&mut self.params, *x),
                Access::Input(id, _) => {
                    let now = self.sim_time();
                    let slot = &mut self.inputs[id as usize];
                    slot.value = *x;
                    slot.from = now;
                    if !slot.derivative_set {
                        slot.slope = 0.0;
                    }
                    self.apply_input(id)?;
                }
                _ => unreachable!("checked above"),
            }
        }
        self.invalidate_preview();
        Ok(())
    }

    /// `fmi2SetRealInputDerivatives`: order 1 only.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> FmiResult {
        const F: &str = "fmi2SetRealInputDerivatives";
        for ((vr, order), x) in vrs.iter().zip(orders).zip(values) {
            let v = self.lookup(F, *vr, VarType::Real)?;
            if !matches!(v.access, Access::Input(..)) {
                return self.fail(format_args!("{F}: `{}` is not an input", v.name));
            }
            if *order != 1 {
                return self.fail(format_args!(
                    "{F}: `{}`: derivative order {order} is not supported (only 1)",
                    v.name
                ));
            }
            if !x.is_finite() {
                return self.fail(format_args!(
                    "{F}: derivative of `{}` = {x}: must be finite",
                    v.name
                ));
            }
        }
        let now = self.sim_time();
        for (vr, x) in vrs.iter().zip(values) {
            let Some(Access::Input(id, _)) = variables::by_vr(*vr).map(|v| v.access) else {
                unreachable!("checked above")
            };
            let slot = &mut self.inputs[id as usize];
            slot.value = slot.signal().at(now);
            slot.from = now;
            slot.slope = *x;
            slot.derivative_set = true;
            self.apply_input(id)?;
        }
        self.invalidate_preview();
        Ok(())
    }

    fn apply_input(&mut self, id: InputId) -> FmiResult {
        let signal = self.inputs[id as usize].signal();
        let Some(sim) = &mut self.sim else {
            return Ok(());
        };
        let r = match id {
            InputId::Hookload => sim.set_hookload(signal),
            InputId::TopdriveSpeed => sim.set_topdrive_speed(signal),
        };
        match r {
            Ok(()) => Ok(()),
            Err(e) => self.fail(format_args!("{e}")),
        }
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult {
        const F: &str = "fmi2SetInteger";
        for vr in vrs {
            let v = self.lookup(F, *vr, VarType::Integer)?;
            match v.access {
                Access::IntParam(..) => self.check_parameter(F, v)?,
                _ => self.not_settable(F, v)?,
            }
        }
        for (vr, x) in vrs.iter().zip(values) {
            if let Some(Access::IntParam(_, set)) = variables::by_vr(*vr).map(|v| v.access) {
                set(&mut self.params, *x);
            }
        }
        self.invalidate_preview();
        Ok(())
    }

    /// `fmi2SetBoolean`: any non-zero value is true.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[fmi2Boolean]) -> FmiResult {
        const F: &str = "fmi2SetBoolean";
        for vr in vrs {
            let v = self.lookup(F, *vr, VarType::Boolean)?;
            match v.access {
                Access::BoolParam(..) => self.check_parameter(F, v)?,
                _ => self.not_settable(F, v)?,
            }
        }
        for (vr, x) in vrs.iter().zip(values) {
            if let Some(Access::BoolParam(_, set)) = variables::by_vr(*vr).map(|v| v.access) {
                set(&mut self.params, *x != 0);
            }
        }
        self.invalidate_preview();
        Ok(())
    }

    /// `fmi2SetString`: `values` already decoded; `None` for a NULL or non-UTF-8 string.
    /// A non-empty `formation` must at least be a JSON object; the core validates the rest
    /// when initialization ends.
    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&str>]) -> FmiResult {
        const F: &str = "fmi2SetString";
        for (vr, s) in vrs.iter().zip(values) {
            let v = self.lookup(F, *vr, VarType::String)?;
            if !matches!(v.access, Access::StringParam(..)) {
                self.not_settable(F, v)?;
            }
            self.check_parameter(F, v)?;
            let Some(s) = s else {
                return self.fail(format_args!(
                    "{F}: value of `{}` is NULL or not UTF-8",
                    v.name
                ));
            };
            if v.name == "formation" && !s.trim().is_empty() {
                match serde_json::from_str::<serde_json::Value>(s) {
                    Ok(serde_json::Value::Object(_)) => {}
                    Ok(_) => {
                        return self.fail(format_args!(
                            "{F}: `formation` must be empty or a JSON object like {{\"layers\": [...]}}"
                        ))
                    }
                    Err(e) => {
                        return self.fail(format_args!(
                            "{F}: `formation` is not valid JSON (line {} column {}): {e}",
                            e.line(),
                            e.column()
                        ))
                    }
                }
            }
        }
        for (vr, s) in vrs.iter().zip(values) {
            if let (Some(Access::StringParam(_, set)), Some(s)) =
                (variables::by_vr(*vr).map(|v| v.access), s)
            {
                set(&mut self.params, s.to_string());
            }
        }
        self.invalidate_preview();
        Ok(())
    }

    /// `fmi2DoStep`: from `t` (must be the FMU's time) by `h >= 0`. A failing core step
    /// moves the instance to the error state.
    pub fn do_step(&mut self, t: f64, h: f64) -> FmiResult {
        const F: &str = "fmi2DoStep";
        let start = self.start_time;
        let Some(sim) = &self.sim else {
            return self.fail(format_args!("{F}: no simulation"));
        };
        let now = start + sim.time();
        if !t.is_finite() || !h.is_finite() || h < 0.0 {
            return self.fail(format_args!(
                "{F}: currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite, the step size not negative"
            ));
        }
        if (t - now).abs() > 1e-9 * t.abs().max(1.0) {
            return self.fail(format_args!(
                "{F}: currentCommunicationPoint = {t} s is not the FMU's time {now} s"
            ));
        }
        let sim = self.sim.as_mut().expect("checked above");
        let target = (t + h - start).max(sim.time());
        let result = sim.advance_to(target);
        self.log_events();
        match result {
            Ok(()) => {
                for slot in &mut self.inputs {
                    slot.derivative_set = false;
                }
                Ok(())
            }
            Err(e) => {
                self.machine = Machine::Error;
                let reached = start + self.sim_time();
                self.fail(format_args!(
                    "{F} from t = {t} s by {h} s failed at t = {reached} s: {e}; the instance is now in the error state (fmi2SetFMUstate or fmi2Reset to go on)"
                ))
            }
        }
    }

    /// Logs the core's events in `logEvents` (if on) and clears them.
    fn log_events(&mut self) {
        let Some(sim) = &mut self.sim else {
            return;
        };
        if self.log.enabled(Category::Events) {
            let start = self.start_time;
            for e in sim.events().events() {
                self.log.log(
                    fmi2OK,
                    Category::Events,
                    format_args!(
                        "t = {} s: {} (layer {})",
                        start + e.time,
                        e.kind.name(),
                        e.layer
                    ),
                );
            }
            let dropped = sim.events().dropped();
            if dropped > 0 {
                self.log.log(
                    fmi2OK,
                    Category::Events,
                    format_args!("{dropped} more events in this step were not recorded"),
                );
            }
        }
        sim.clear_events();
    }
}
