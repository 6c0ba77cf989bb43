//! A random driver of the FMI C API, shared by `tests/fmi_fuzz.rs` (a seeded PRNG) and
//! the `cargo fuzz` target `fuzz/fuzz_targets/fmi_calls.rs` (the fuzzer's bytes).
//!
//! It calls the crate's `fmi2*` functions in random order with random value references,
//! values (NaN, +-inf, huge, negative), NULL pointers (with `n == 0` and `n > 0`), random
//! formation strings, random step times and sizes, and FMU states (saved, foreign, fake,
//! serialized into random or short buffers, deserialized from truncated or mutated bytes),
//! and checks after each call:
//! - the status is an `fmi2Status` value, and only `fmi2OK` or `fmi2Error` (this FMU
//!   never answers anything else, and never `fmi2Fatal`), or `fmi2Discard` from a status
//!   query it cannot answer;
//! - a call the instance's state does not allow is refused (`fmi2Error`, a "not allowed in
//!   state" message): the driver keeps its own model of the state machine and checks it;
//! - every `fmi2Error` logged a message in `logStatusError` (unless the driver switched
//!   that category off, in which case nothing may be logged as an error);
//! - a rejected set leaves the parameters as they were;
//! - `fmi2Reset` always succeeds (an instance in the error state recovers);
//! - every output read after a successful call is finite;
//! - no call panics inside the library (a caught panic is logged as "internal error").
//!
//! Never passed: freed or foreign instance pointers and buffers shorter than the count
//! given, which the FMI standard makes the importer's responsibility (undefined behaviour
//! in any FMU).

#![allow(dead_code)]

pub mod three;

use drillsim::fmi::instance::{mask, Machine};
use drillsim::fmi::types::*;
use drillsim::fmi::*;
use drillsim::variables::{Access, VarType, VARIABLES};
use std::cell::{Cell, RefCell};
use std::ffi::{c_char, c_int, c_void, CStr, CString};

/// Where the randomness comes from.
pub trait Source {
    /// 64 random bits (0 when a byte source is exhausted).
    fn bits(&mut self) -> u64;
    /// Whether the source has nothing left (a byte source); a PRNG never ends.
    fn exhausted(&self) -> bool {
        false
    }
}

/// SplitMix64: a tiny, good-enough PRNG with a fixed seed.
pub struct SplitMix(pub u64);

impl Source for SplitMix {
    fn bits(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

/// The fuzzer's bytes, 8 at a time (zeros once they run out).
pub struct Bytes<'a>(pub &'a [u8]);

impl Source for Bytes<'_> {
    fn bits(&mut self) -> u64 {
        let n = self.0.len().min(8);
        let mut b = [0u8; 8];
        b[..n].copy_from_slice(&self.0[..n]);
        self.0 = &self.0[n..];
        u64::from_le_bytes(b)
    }
    fn exhausted(&self) -> bool {
        self.0.is_empty()
    }
}

/// Convenience draws on a [`Source`].
pub struct Rng<'a>(pub &'a mut dyn Source);

impl Rng<'_> {
    /// Uniform in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.0.bits() % n as u64) as usize
    }
    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        (self.0.bits() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
    /// One of `items`.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.0.bits() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A Real: special values, huge and tiny ones, negatives, or the variable's default
    /// scaled by a random factor.
    pub fn real(&mut self, default: f64) -> f64 {
        match self.below(10) {
            0 => self.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -f64::NAN]),
            1 => self.pick(&[0.0, -0.0, 1e300, -1e300, f64::MAX, f64::MIN, 1e-300, -1.0]),
            2 => self.pick(&[f64::MIN_POSITIVE, 5e-324, -5e-324, 1e20, -1e20, 0.5]),
            3 => -default * self.unit() * 10.0,
            _ => default * (0.5 + self.unit()),
        }
    }
    /// An Integer, valid-looking or not.
    pub fn integer(&mut self) -> i32 {
        match self.below(4) {
            0 => self.pick(&[i32::MIN, i32::MAX, -1, 0, 1, 2, 3, 4, 5, 16, 200, 4096]),
            1 => self.0.bits() as i32,
            _ => self.below(8) as i32 - 1,
        }
    }
}

/// Bounds that keep the run time finite: values that are valid but make a step
/// arbitrarily slow (a tiny internal step, millions of sweeps or cells) are replaced.
/// These are work, not errors; docs/hardening.md explains them.
fn tame_real(name: &str, x: f64) -> f64 {
    match name {
        "solver.step" if x > 0.0 && x < 5e-5 => 1e-4,
        _ => x,
    }
}
fn tame_int(name: &str, x: i32) -> i32 {
    match name {
        "solver.max_iterations" if x > 1000 => 200,
        "solver.surface_cells" if x > 1 << 16 => 4096,
        _ => x,
    }
}

/// What the logger saw for one instance.
#[derive(Default)]
pub struct Env {
    /// Messages with status fmi2Error.
    pub errors: Cell<u64>,
    /// All messages.
    pub messages: Cell<u64>,
    /// Messages in category `logAll`.
    pub log_all: Cell<u64>,
    /// Messages in category `logEvents`.
    pub log_events: Cell<u64>,
    /// Length of the longest message, bytes.
    pub longest: Cell<usize>,
    /// The messages of category `logEvents`.
    pub events: RefCell<Vec<String>>,
    /// The last error message.
    pub last_error: RefCell<String>,
    /// Messages that broke the contract (format not "%s", NULL or non-UTF-8 text).
    pub malformed: Cell<u64>,
    /// Error messages that report a caught panic.
    pub panics: Cell<u64>,
}

/// The logger, declared with the six arguments the library passes (format `"%s"` and
/// one string). Stable Rust cannot define a C-variadic function; on the SysV x86-64 and
/// AArch64 Linux ABIs a variadic call with these pointer/int arguments passes them in the
/// same registers as this non-variadic function receives them.
unsafe extern "C" fn logger6(
    env: *mut c_void,
    name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    text: *const c_char,
) {
    let env = &*(env as *const Env);
    env.messages.set(env.messages.get() + 1);
    let ok = !name.is_null()
        && !category.is_null()
        && !format.is_null()
        && CStr::from_ptr(format).to_bytes() == b"%s"
        && !text.is_null();
    if !ok {
        env.malformed.set(env.malformed.get() + 1);
        return;
    }
    let Ok(text) = CStr::from_ptr(text).to_str() else {
        env.malformed.set(env.malformed.get() + 1);
        return;
    };
    match CStr::from_ptr(category).to_bytes() {
        b"logAll" => env.log_all.set(env.log_all.get() + 1),
        b"logEvents" => {
            env.log_events.set(env.log_events.get() + 1);
            env.events.borrow_mut().push(text.to_string());
        }
        _ => {}
    }
    env.longest.set(env.longest.get().max(text.len()));
    if status == fmi2Error {
        env.errors.set(env.errors.get() + 1);
        if text.contains("internal error") {
            env.panics.set(env.panics.get() + 1);
        }
        *env.last_error.borrow_mut() = text.to_string();
    }
}

/// The logger as the FMI callback type.
pub fn logger() -> fmi2CallbackLogger {
    type L6 = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    // SAFETY: see `logger6` (same registers for these arguments on the tested ABIs).
    Some(unsafe {
        std::mem::transmute::<
            L6,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(logger6)
    })
}

/// A Co-Simulation instance named `name` of this build's FMU, logging into `env` through
/// [`logger`] (no logger when `env` is None), with debug logging off. The one
/// instantiation the tests share.
pub fn instantiate(name: &CStr, env: Option<&Env>) -> fmi2Component {
    instantiate_logging(name, env, false)
}

/// [`instantiate`] with `loggingOn` given.
pub fn instantiate_logging(name: &CStr, env: Option<&Env>, logging_on: bool) -> fmi2Component {
    let cb = fmi2CallbackFunctions {
        logger: env.and(logger()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: env.map_or(std::ptr::null_mut(), |e| e as *const Env as *mut c_void),
    };
    let guid = CString::new(xml::guid()).unwrap();
    // SAFETY: valid strings and callbacks; the FMU copies what it keeps.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            fmi2False,
            logging_on as fmi2Boolean,
        )
    };
    assert!(!c.is_null(), "fmi2Instantiate returned NULL");
    c
}

/// An instance (no logger) set up at `start` and initialized, or None if either call was refused.
pub fn initialized(name: &CStr, start: f64) -> Option<fmi2Component> {
    let c = instantiate(name, None);
    // SAFETY: a live instance.
    unsafe {
        let ok = fmi2SetupExperiment(c, fmi2False, 0.0, start, fmi2False, 0.0) == fmi2OK
            && fmi2EnterInitializationMode(c) == fmi2OK
            && fmi2ExitInitializationMode(c) == fmi2OK;
        if ok {
            Some(c)
        } else {
            fmi2FreeInstance(c);
            None
        }
    }
}

/// The Real output `name`.
pub fn real(c: fmi2Component, name: &str) -> f64 {
    let vr = drillsim::variables::by_name(name).expect("a variable").vr;
    let mut x = f64::NAN;
    // SAFETY: a live instance, one value reference, one value.
    assert_eq!(unsafe { fmi2GetReal(c, &vr, 1, &mut x) }, fmi2OK);
    x
}

/// The instance's current state, serialized (the state itself is freed).
pub fn serialized(c: fmi2Component) -> Vec<u8> {
    // SAFETY: a live instance; the buffer holds the size asked for.
    unsafe {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2OK);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut n), fmi2OK);
        let mut bytes = vec![0u8; n];
        let out = bytes.as_mut_ptr() as *mut fmi2Byte;
        assert_eq!(fmi2SerializeFMUstate(c, s, out, n), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2OK);
        bytes
    }
}

/// The driver's view of the state machine: the crate's states, or not known until probed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Model {
    Known(Machine),
    Unknown,
}

/// One live instance and what the driver knows about it.
struct Slot {
    c: fmi2Component,
    env: Box<Env>,
    /// Logging categories on (logEvents, logStatusError, logAll), as the driver set them.
    categories: [bool; 3],
    machine: Model,
    /// FMU states of this instance and the state machine each saved.
    states: Vec<(fmi2FMUstate, Model)>,
    /// Whether the importer gave a logger.
    has_logger: bool,
    /// Restored from a mutated serialized state that the library accepted (its state
    /// machine is then found by probing; every other check stays on).
    tainted: bool,
}

impl Slot {
    fn errors_logged(&self) -> bool {
        self.has_logger && (self.categories[1] || self.categories[2])
    }
}

/// Statistics of one run.
#[derive(Debug, Default, Clone)]
pub struct Stats {
    /// Calls made.
    pub calls: u64,
    /// Calls that returned fmi2OK.
    pub ok: u64,
    /// Calls that returned fmi2Error.
    pub errors: u64,
    /// Instances created.
    pub instances: u64,
    /// Successful fmi2DoStep calls.
    pub steps: u64,
    /// Output reads checked finite.
    pub output_reads: u64,
    /// Times the instance was found in the error state after a failed step.
    pub error_states: u64,
    /// Successful deserializations.
    pub deserialized: u64,
    /// Mutated serialized states the library accepted.
    pub accepted_mutations: u64,
}

/// The driver: live instances, serialized blobs, and the checks.
pub struct Driver {
    slots: Vec<Slot>,
    /// Serialized FMU states (from any instance) and the machine each holds.
    blobs: Vec<(Vec<u8>, Model)>,
    guid: CString,
    /// Statistics.
    pub stats: Stats,
    /// Panics the library caught and logged (each is a bug to report, not a crash).
    pub panics: Vec<String>,
    max_instances: usize,
}

const STATUSES: [fmi2Status; 6] = [
    fmi2OK,
    fmi2Warning,
    fmi2Discard,
    fmi2Error,
    fmi2Fatal,
    fmi2Pending,
];

fn real_vars() -> impl Iterator<Item = &'static drillsim::variables::Variable> {
    VARIABLES.iter().filter(|v| v.var_type() == VarType::Real)
}

fn default_real(vr: u32) -> f64 {
    let p = drillsim::Params::default();
    match drillsim::variables::by_vr(vr).map(|v| v.access) {
        Some(Access::RealParam(get, _)) => get(&p),
        Some(Access::Input(_, start)) => start,
        _ => 1.0,
    }
}

/// A formation document: valid, wrong in one field, or broken JSON.
pub fn formation_text(r: &mut Rng) -> String {
    let num = |r: &mut Rng, typical: f64| -> String {
        match r.below(8) {
            0 => r
                .pick(&[
                    "-1", "0", "1e308", "-1e308", "\"soft\"", "null", "true", "[]",
                ])
                .to_string(),
            1 => format!("{:e}", typical * (r.unit() * 4.0 - 1.0)),
            _ => format!("{:e}", typical * (0.2 + 2.0 * r.unit())),
        }
    };
    let mut layers = Vec::new();
    for _ in 0..1 + r.below(4) {
        let mut fields = vec![
            format!("\"thickness\": {}", num(r, 0.3)),
            format!("\"epsilon\": {}", num(r, 150e6)),
            format!("\"sigma\": {}", num(r, 150e6)),
            format!("\"mu\": {}", num(r, 0.75)),
        ];
        if r.chance(0.1) {
            fields.swap_remove(r.below(4));
        }
        if r.chance(0.05) {
            fields.push("\"thicknes\": 1".into());
        }
        layers.push(format!("{{{}}}", fields.join(", ")));
    }
    let top = match r.below(20) {
        0 => r.pick(&["-1e20", "1e20", "-1e300", "1e6"]).to_string(),
        _ => format!("{:.3}", r.unit() * 2.0 - 0.5),
    };
    let repeat = r.pick(&["true", "false", "1"]);
    let mut doc = format!(
        "{{\"top\": {top}, \"repeat\": {repeat}, \"layers\": [{}]}}",
        layers.join(", ")
    );
    match r.below(10) {
        0 => {
            let cut = r.below(doc.len());
            doc.truncate(cut);
        }
        1 => {
            doc = r
                .pick(&[
                    "",
                    "  ",
                    "[]",
                    "42",
                    "\"x\"",
                    "{}",
                    "{\"layers\": []}",
                    "{\"layers\": 3}",
                    "{\"top\": 1}",
                    "nul",
                    "{\"a\":",
                ])
                .to_string()
        }
        2 => doc = doc.replace(':', ""),
        _ => {}
    }
    doc
}

/// A bit profile table: valid, or not.
fn profile_text(r: &mut Rng) -> String {
    r.pick(&[
        "[[0,0],[1,1]]",
        "[[0,0],[0.5,0.2],[1,1]]",
        "[[0,0],[0.5,0.7],[0.4,0.8],[1,1]]",
        "[[0,0]]",
        "[[0,0],[1,1e400]]",
        "nonsense",
        "",
        "[[0,0],[0.5],[1,1]]",
    ])
    .to_string()
}

impl Driver {
    /// A driver that keeps at most `max_instances` instances alive at once.
    pub fn new(max_instances: usize) -> Self {
        Driver {
            slots: Vec::new(),
            blobs: Vec::new(),
            guid: CString::new(xml::guid()).unwrap(),
            stats: Stats::default(),
            panics: Vec::new(),
            max_instances,
        }
    }

    /// Checks one returned status of instance `i` (`before` = its error count before the
    /// call): a valid status, OK or Error, and an Error was logged (if logging is on).
    fn check(&mut self, i: usize, what: &str, status: fmi2Status, before: u64) -> bool {
        self.stats.calls += 1;
        assert!(STATUSES.contains(&status), "{what}: status {status}");
        assert!(
            status == fmi2OK
                || status == fmi2Error
                || (status == fmi2Discard && what.contains("Status")),
            "{what}: status {status} (this FMU answers only OK or Error, and Discard to a status query it cannot answer)"
        );
        let s = &self.slots[i];
        let logged = s.env.errors.get() - before;
        assert_eq!(s.env.malformed.get(), 0, "{what}: malformed log message");
        if status == fmi2Error {
            self.stats.errors += 1;
            if s.errors_logged() {
                assert!(logged >= 1, "{what}: fmi2Error without a log message");
            } else {
                assert_eq!(
                    logged, 0,
                    "{what}: an error was logged with logStatusError off"
                );
            }
        } else {
            self.stats.ok += 1;
            assert_eq!(
                logged,
                0,
                "{what}: fmi2OK but an error was logged: {}",
                s.env.last_error.borrow()
            );
        }
        if s.env.panics.get() > 0 {
            self.panics
                .push(format!("{what}: {}", s.env.last_error.borrow()));
            s.env.panics.set(0);
        }
        status == fmi2OK
    }

    /// Whether the model says `allowed` (a crate mask) admits the instance's state; None
    /// if the state is not known.
    fn allowed(&self, i: usize, allowed: u32) -> Option<bool> {
        match self.slots[i].machine {
            Model::Known(m) => Some(m.bit() & allowed != 0),
            Model::Unknown => None,
        }
    }

    /// A refused call in a state that does not allow it must say so.
    fn check_refusal(&self, i: usize, what: &str, status: fmi2Status, allowed: u32) {
        if self.allowed(i, allowed) == Some(false) {
            assert_eq!(
                status, fmi2Error,
                "{what} in state {:?} must be refused",
                self.slots[i].machine
            );
            if self.slots[i].errors_logged() {
                let msg = self.slots[i].env.last_error.borrow();
                assert!(msg.contains("not allowed in state"), "{what}: {msg}");
            }
        }
    }

    fn errors(&self, i: usize) -> u64 {
        self.slots[i].env.errors.get()
    }

    /// Finds the state of an instance the model lost track of, with calls whose masks
    /// tell the states apart and that change nothing.
    fn probe(&mut self, i: usize) {
        let c = self.slots[i].c;
        let mut t = 0.0;
        let b = self.errors(i);
        let st = unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t) };
        self.check(i, "probe fmi2GetRealStatus", st, b);
        let m = if st == fmi2OK {
            // StepComplete or Terminated: setting no input derivative is allowed only in
            // the first (and changes nothing).
            let b = self.errors(i);
            let st = unsafe {
                fmi2SetRealInputDerivatives(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null(),
                )
            };
            self.check(i, "probe fmi2SetRealInputDerivatives", st, b);
            if st == fmi2OK {
                Machine::StepComplete
            } else {
                Machine::Terminated
            }
        } else {
            // Instantiated, InitializationMode or Error: reading a parameter is not
            // allowed in the first; writing it back (unchanged) only in the second.
            let vr = 101;
            let mut x = 0.0;
            let b = self.errors(i);
            let st = unsafe { fmi2GetReal(c, &vr, 1, &mut x) };
            self.check(i, "probe fmi2GetReal", st, b);
            if st != fmi2OK {
                Machine::Instantiated
            } else {
                let b = self.errors(i);
                let st = unsafe { fmi2SetReal(c, &vr, 1, &x) };
                self.check(i, "probe fmi2SetReal", st, b);
                if st == fmi2OK {
                    Machine::InitializationMode
                } else {
                    Machine::Error
                }
            }
        };
        if m == Machine::Error {
            self.stats.error_states += 1;
        }
        self.slots[i].machine = Model::Known(m);
    }

    /// Reads every output (Real, Integer, Boolean) and checks the Reals are finite.
    fn check_outputs(&mut self, i: usize, after: &str) {
        let c = self.slots[i].c;
        let vrs: Vec<u32> = real_vars()
            .filter(|v| matches!(v.access, Access::RealOut(_)))
            .map(|v| v.vr)
            .collect();
        let mut out = vec![0.0; vrs.len()];
        let b = self.errors(i);
        let st = unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check_refusal(i, "fmi2GetReal(outputs)", st, mask::GET);
        if self.check(i, "fmi2GetReal(outputs)", st, b) {
            self.stats.output_reads += 1;
            for (vr, x) in vrs.iter().zip(&out) {
                if !x.is_finite() {
                    let name = drillsim::variables::by_vr(*vr).unwrap().name;
                    self.non_finite(i, &format!("after {after}: output {name} = {x}"));
                }
            }
        }
    }

    /// Instantiates (sometimes with bad arguments, which must give NULL and, with a
    /// logger, a message).
    fn instantiate(&mut self, r: &mut Rng) {
        let env = Box::<Env>::default();
        let with_logger = r.chance(0.95);
        let cb = fmi2CallbackFunctions {
            logger: if with_logger { logger() } else { None },
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*env as *const Env as *mut c_void,
        };
        let logging_on = r.chance(0.3);
        let bad_guid = c"{00000000-0000-0000-0000-000000000000}";
        let kind = r.below(12);
        let (name, ty, guid, functions): (
            *const c_char,
            c_int,
            *const c_char,
            *const fmi2CallbackFunctions,
        ) = match kind {
            0 => (std::ptr::null(), fmi2CoSimulation, self.guid.as_ptr(), &cb),
            1 => (c"".as_ptr(), fmi2CoSimulation, self.guid.as_ptr(), &cb),
            2 => (c"x".as_ptr(), fmi2ModelExchange, self.guid.as_ptr(), &cb),
            3 => (c"x".as_ptr(), r.integer(), self.guid.as_ptr(), &cb),
            4 => (c"x".as_ptr(), fmi2CoSimulation, bad_guid.as_ptr(), &cb),
            5 => (c"x".as_ptr(), fmi2CoSimulation, std::ptr::null(), &cb),
            6 => (
                c"x".as_ptr(),
                fmi2CoSimulation,
                self.guid.as_ptr(),
                std::ptr::null(),
            ),
            _ => (c"fuzz".as_ptr(), fmi2CoSimulation, self.guid.as_ptr(), &cb),
        };
        let c = unsafe {
            fmi2Instantiate(
                name,
                ty,
                guid,
                c"file:///nowhere".as_ptr(),
                functions,
                fmi2False,
                logging_on as c_int,
            )
        };
        self.stats.calls += 1;
        let valid = kind >= 7 || (kind == 3 && ty == fmi2CoSimulation);
        if !valid {
            assert!(
                c.is_null(),
                "fmi2Instantiate with bad arguments (case {kind}) must give NULL"
            );
            if with_logger && kind != 6 {
                assert_eq!(
                    env.errors.get(),
                    1,
                    "a refused fmi2Instantiate logs one error"
                );
            }
            return;
        }
        assert!(!c.is_null(), "fmi2Instantiate with good arguments");
        self.stats.instances += 1;
        let categories = [logging_on, true, logging_on];
        self.slots.push(Slot {
            c,
            env,
            categories,
            machine: Model::Known(Machine::Instantiated),
            states: Vec::new(),
            has_logger: with_logger,
            tainted: false,
        });
    }

    fn free(&mut self, i: usize) {
        let s = self.slots.swap_remove(i);
        // States not freed here are freed with the instance (leak-checked under valgrind
        // by the C test; here it must simply not crash).
        unsafe { fmi2FreeInstance(s.c) };
        self.stats.calls += 1;
    }

    /// Frees every instance.
    pub fn finish(&mut self) {
        while !self.slots.is_empty() {
            self.free(0);
        }
        unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
    }

    /// Random value references: valid ones of the wanted type, of another type, unknown.
    fn vrs(&self, r: &mut Rng, ty: VarType, n: usize) -> Vec<u32> {
        (0..n)
            .map(|_| match r.below(10) {
                0 => r.pick(&[u32::MAX, 99, 137, 226, 300, 1000]),
                1 => r.pick(VARIABLES).vr,
                _ => {
                    let of: Vec<u32> = VARIABLES
                        .iter()
                        .filter(|v| v.var_type() == ty)
                        .map(|v| v.vr)
                        .collect();
                    r.pick(&of)
                }
            })
            .collect()
    }

    /// Number of values for a get/set, and whether to pass NULL for the arrays.
    fn count(r: &mut Rng) -> (usize, bool, bool) {
        let n = match r.below(6) {
            0 => 0,
            1 => 1 + r.below(40),
            _ => 1 + r.below(3),
        };
        (n, r.chance(0.05), r.chance(0.05))
    }

    /// A non-finite output or input: always a failure (`Simulation::new` and every step
    /// refuse a non-finite state or output, whatever the parameters).
    fn non_finite(&mut self, i: usize, what: &str) {
        panic!("{what}; parameters and inputs: {}", self.describe(i));
    }

    /// The parameters and inputs that differ from their defaults, for failure messages.
    fn describe(&self, i: usize) -> String {
        let c = self.slots[i].c;
        let p = drillsim::Params::default();
        let mut out = Vec::new();
        for v in VARIABLES {
            let vr = v.vr;
            unsafe {
                match v.access {
                    Access::RealParam(get, _) => {
                        let mut x = 0.0;
                        fmi2GetReal(c, &vr, 1, &mut x);
                        if x.to_bits() != get(&p).to_bits() {
                            out.push(format!("{} = {x:e}", v.name));
                        }
                    }
                    Access::Input(..) => {
                        let mut x = 0.0;
                        fmi2GetReal(c, &vr, 1, &mut x);
                        out.push(format!("{} = {x:e}", v.name));
                    }
                    Access::IntParam(get, _) => {
                        let mut x = 0;
                        fmi2GetInteger(c, &vr, 1, &mut x);
                        if x != get(&p) {
                            out.push(format!("{} = {x}", v.name));
                        }
                    }
                    Access::BoolParam(get, _) => {
                        let mut x = 0;
                        fmi2GetBoolean(c, &vr, 1, &mut x);
                        if (x != 0) != get(&p) {
                            out.push(format!("{} = {x}", v.name));
                        }
                    }
                    Access::StringParam(..) => {
                        let mut x = std::ptr::null();
                        fmi2GetString(c, &vr, 1, &mut x);
                        if !x.is_null() && !CStr::from_ptr(x).to_bytes().is_empty() {
                            out.push(format!("{} = {:?}", v.name, CStr::from_ptr(x)));
                        }
                    }
                    _ => {}
                }
            }
        }
        out.join(", ")
    }

    /// Snapshot of all Real/Integer/Boolean parameters (only where gets are allowed).
    fn param_snapshot(&mut self, i: usize) -> Option<Vec<u64>> {
        if self.allowed(i, mask::GET) != Some(true) {
            return None;
        }
        let c = self.slots[i].c;
        let mut all = Vec::new();
        for v in VARIABLES {
            let vr = v.vr;
            let bits = match v.access {
                Access::RealParam(..) | Access::Input(..) => {
                    let mut x = 0.0;
                    let st = unsafe { fmi2GetReal(c, &vr, 1, &mut x) };
                    assert_eq!(st, fmi2OK);
                    x.to_bits()
                }
                Access::IntParam(..) => {
                    let mut x = 0;
                    assert_eq!(unsafe { fmi2GetInteger(c, &vr, 1, &mut x) }, fmi2OK);
                    x as u64
                }
                Access::BoolParam(..) => {
                    let mut x = 0;
                    assert_eq!(unsafe { fmi2GetBoolean(c, &vr, 1, &mut x) }, fmi2OK);
                    x as u64
                }
                _ => continue,
            };
            all.push(bits);
        }
        Some(all)
    }

    /// One random call.
    pub fn step(&mut self, r: &mut Rng) {
        if self.slots.is_empty() || (self.slots.len() < self.max_instances && r.chance(0.01)) {
            self.instantiate(r);
            return;
        }
        let i = r.below(self.slots.len());
        if self.slots[i].machine == Model::Unknown {
            self.probe(i);
        }
        let c = self.slots[i].c;
        let b = self.errors(i);
        let which = r.below(100);
        match which {
            0 => self.free(i),
            1..=3 => {
                // Debug logging.
                let on = r.chance(0.7);
                let names: [*const c_char; 5] = [
                    c"logEvents".as_ptr(),
                    c"logStatusError".as_ptr(),
                    c"logAll".as_ptr(),
                    c"logNothing".as_ptr(),
                    std::ptr::null(),
                ];
                let n = r.below(4);
                let chosen: Vec<usize> = (0..n)
                    .map(|_| {
                        if r.chance(0.85) {
                            r.below(3)
                        } else {
                            3 + r.below(2)
                        }
                    })
                    .collect();
                let ptrs: Vec<*const c_char> = chosen.iter().map(|&k| names[k]).collect();
                let null = r.chance(0.1);
                let p = if null {
                    std::ptr::null()
                } else {
                    ptrs.as_ptr()
                };
                let st = unsafe { fmi2SetDebugLogging(c, on as c_int, n, p) };
                self.check_refusal(i, "fmi2SetDebugLogging", st, mask::ANY_BUT_FATAL);
                if self.check(i, "fmi2SetDebugLogging", st, b) {
                    let s = &mut self.slots[i];
                    if n == 0 {
                        s.categories = [on; 3];
                    } else {
                        // On: the listed categories become the only ones.
                        for k in 0..3 {
                            if chosen.contains(&k) {
                                s.categories[k] = on;
                            } else if on {
                                s.categories[k] = false;
                            }
                        }
                    }
                } else {
                    assert!(
                        null && n > 0
                            || chosen.iter().any(|&k| k >= 3)
                            || self.allowed(i, mask::ANY_BUT_FATAL) == Some(false),
                        "fmi2SetDebugLogging with good arguments failed"
                    );
                }
            }
            4..=5 => {
                let t = if r.chance(0.8) {
                    // Huge start times too (issue 12 item 5): epoch seconds, beyond 2^53 s.
                    r.pick(&[0.0, 10.0, -5.0, 1e6, 1.7e9, 1e17, 1e300])
                } else {
                    r.real(1.0)
                };
                let stop_defined = r.below(2) as c_int;
                let stop = r.real(10.0);
                let st = unsafe {
                    fmi2SetupExperiment(c, r.below(2) as c_int, 1e-6, t, stop_defined, stop)
                };
                self.check_refusal(i, "fmi2SetupExperiment", st, mask::INSTANTIATED);
                self.check(i, "fmi2SetupExperiment", st, b);
                if st == fmi2Error && self.allowed(i, mask::INSTANTIATED) == Some(true) {
                    let bad_stop = stop_defined != 0 && !(stop.is_finite() && stop >= t);
                    assert!(!t.is_finite() || bad_stop);
                }
            }
            6..=8 => {
                let st = unsafe { fmi2EnterInitializationMode(c) };
                self.check_refusal(i, "fmi2EnterInitializationMode", st, mask::INSTANTIATED);
                if self.check(i, "fmi2EnterInitializationMode", st, b) {
                    self.slots[i].machine = Model::Known(Machine::InitializationMode);
                }
            }
            9..=12 => {
                let st = unsafe { fmi2ExitInitializationMode(c) };
                self.check_refusal(i, "fmi2ExitInitializationMode", st, mask::INIT);
                if self.check(i, "fmi2ExitInitializationMode", st, b) {
                    self.slots[i].machine = Model::Known(Machine::StepComplete);
                    self.slots[i].tainted = false;
                    self.check_outputs(i, "fmi2ExitInitializationMode");
                } else if self.allowed(i, mask::INIT) == Some(true) {
                    // Bad parameters: still in initialization mode, so they can be fixed;
                    // unless the library caught a panic (then the error state).
                    self.slots[i].machine = Model::Unknown;
                }
            }
            13 => {
                let st = unsafe { fmi2Terminate(c) };
                self.check_refusal(i, "fmi2Terminate", st, mask::STEP);
                if self.check(i, "fmi2Terminate", st, b) {
                    self.slots[i].machine = Model::Known(Machine::Terminated);
                }
            }
            14..=15 => {
                let st = unsafe { fmi2Reset(c) };
                assert_eq!(st, fmi2OK, "fmi2Reset must always recover the instance");
                self.check(i, "fmi2Reset", st, b);
                self.slots[i].machine = Model::Known(Machine::Instantiated);
                self.slots[i].tainted = false;
            }
            16..=27 => self.gets(r, i),
            28..=45 => self.sets(r, i),
            46..=59 => self.fmu_states(r, i),
            60..=64 => self.unsupported(r, i),
            _ => self.do_step(r, i),
        }
    }

    fn gets(&mut self, r: &mut Rng, i: usize) {
        let c = self.slots[i].c;
        let b = self.errors(i);
        let (n, null_vr, null_val) = Self::count(r);
        let kind = r.below(4);
        let ty = [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ][kind];
        let vrs = self.vrs(r, ty, n);
        let vp = if null_vr {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let (name, st) = unsafe {
            match kind {
                0 => {
                    let mut out = vec![0.0; n];
                    let op = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let st = fmi2GetReal(c, vp, n, op);
                    if st == fmi2OK {
                        for (vr, x) in vrs.iter().zip(&out) {
                            let v = drillsim::variables::by_vr(*vr).unwrap();
                            if matches!(v.access, Access::RealOut(_) | Access::Input(..))
                                && !self.slots[i].tainted
                                && !x.is_finite()
                            {
                                self.non_finite(i, &format!("fmi2GetReal: {} = {x}", v.name));
                            }
                        }
                    }
                    ("fmi2GetReal", st)
                }
                1 => {
                    let mut out = vec![0; n];
                    let op = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    ("fmi2GetInteger", fmi2GetInteger(c, vp, n, op))
                }
                2 => {
                    let mut out = vec![7; n];
                    let op = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let st = fmi2GetBoolean(c, vp, n, op);
                    if st == fmi2OK {
                        assert!(out.iter().all(|&x| x == 0 || x == 1));
                    }
                    ("fmi2GetBoolean", st)
                }
                _ => {
                    let mut out = vec![std::ptr::null(); n];
                    let op = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let st = fmi2GetString(c, vp, n, op);
                    if st == fmi2OK {
                        for p in &out {
                            assert!(!p.is_null());
                            assert!(CStr::from_ptr(*p).to_str().is_ok());
                        }
                    }
                    ("fmi2GetString", st)
                }
            }
        };
        self.check_refusal(i, name, st, mask::GET);
        let ok = self.check(i, name, st, b);
        if !ok && n == 0 && self.allowed(i, mask::GET) == Some(true) {
            panic!("{name} of nothing must succeed");
        }
    }

    fn sets(&mut self, r: &mut Rng, i: usize) {
        let c = self.slots[i].c;
        let (n, null_vr, null_val) = Self::count(r);
        let kind = r.pick(&[0, 0, 0, 1, 2, 3, 4]);
        let ty = [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
            VarType::Real,
        ][kind];
        let mut vrs = self.vrs(r, ty, n);
        // Mostly one parameter or input at a time, so that some sets succeed.
        if n > 0 && r.chance(0.5) {
            let of: Vec<u32> = VARIABLES
                .iter()
                .filter(|v| {
                    v.var_type() == ty
                        && !matches!(
                            v.access,
                            Access::RealOut(_) | Access::IntOut(_) | Access::BoolOut(_)
                        )
                })
                .map(|v| v.vr)
                .collect();
            vrs.iter_mut().for_each(|vr| *vr = r.pick(&of));
        }
        let vp = if null_vr {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let before = self.param_snapshot(i);
        let b = self.errors(i);
        let (name, st) = unsafe {
            match kind {
                0 => {
                    let vals: Vec<f64> = vrs
                        .iter()
                        .map(|&vr| {
                            let name = drillsim::variables::by_vr(vr).map_or("", |v| v.name);
                            tame_real(
                                name,
                                if r.chance(0.5) {
                                    default_real(vr) * (0.8 + 0.4 * r.unit())
                                } else {
                                    r.real(default_real(vr))
                                },
                            )
                        })
                        .collect();
                    let pv = if null_val {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    ("fmi2SetReal", fmi2SetReal(c, vp, n, pv))
                }
                1 => {
                    let vals: Vec<i32> = vrs
                        .iter()
                        .map(|&vr| {
                            tame_int(
                                drillsim::variables::by_vr(vr).map_or("", |v| v.name),
                                r.integer(),
                            )
                        })
                        .collect();
                    let pv = if null_val {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    ("fmi2SetInteger", fmi2SetInteger(c, vp, n, pv))
                }
                2 => {
                    let vals: Vec<c_int> = vrs
                        .iter()
                        .map(|_| r.pick(&[0, 1, 2, -1, c_int::MAX]))
                        .collect();
                    let pv = if null_val {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    ("fmi2SetBoolean", fmi2SetBoolean(c, vp, n, pv))
                }
                3 => {
                    let texts: Vec<CString> = vrs
                        .iter()
                        .map(|&vr| {
                            let t = if vr == 136 {
                                profile_text(r)
                            } else {
                                formation_text(r)
                            };
                            CString::new(t).unwrap()
                        })
                        .collect();
                    let bad_utf8 = c"\xff\xfe{".as_ptr();
                    let ptrs: Vec<*const c_char> = texts
                        .iter()
                        .map(|t| match r.below(30) {
                            0 => std::ptr::null(),
                            1 => bad_utf8,
                            _ => t.as_ptr(),
                        })
                        .collect();
                    let pv = if null_val {
                        std::ptr::null()
                    } else {
                        ptrs.as_ptr()
                    };
                    ("fmi2SetString", fmi2SetString(c, vp, n, pv))
                }
                _ => {
                    let orders: Vec<c_int> =
                        vrs.iter().map(|_| r.pick(&[1, 1, 1, 0, 2, -1])).collect();
                    let vals: Vec<f64> = vrs
                        .iter()
                        .map(|_| {
                            if r.chance(0.7) {
                                r.unit() - 0.5
                            } else {
                                r.real(1.0)
                            }
                        })
                        .collect();
                    let po = if r.chance(0.05) {
                        std::ptr::null()
                    } else {
                        orders.as_ptr()
                    };
                    let pv = if null_val {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    (
                        "fmi2SetRealInputDerivatives",
                        fmi2SetRealInputDerivatives(c, vp, n, po, pv),
                    )
                }
            }
        };
        self.check_refusal(i, name, st, mask::SET);
        if !self.check(i, name, st, b) {
            if let Some(before) = before {
                let after = self.param_snapshot(i).unwrap();
                assert_eq!(before, after, "a rejected {name} changed the instance");
            }
        } else if n == 0 {
            // Nothing set: fine in every state that allows sets.
        }
    }

    fn fmu_states(&mut self, r: &mut Rng, i: usize) {
        let c = self.slots[i].c;
        let b = self.errors(i);
        let fake = 0x1000 as fmi2FMUstate;
        // A state of this instance (with its index), of another one, a fake pointer or NULL.
        let pick_state = |d: &Self, r: &mut Rng| -> (fmi2FMUstate, Option<usize>) {
            let own = &d.slots[i].states;
            match r.below(10) {
                0 => (std::ptr::null_mut(), None),
                1 => (fake, None),
                2 => {
                    let other = r.below(d.slots.len());
                    match d.slots[other].states.first() {
                        Some(&(p, _)) if other != i => (p, None),
                        _ => (fake, None),
                    }
                }
                _ if !own.is_empty() => {
                    let k = r.below(own.len());
                    (own[k].0, Some(k))
                }
                _ => (std::ptr::null_mut(), None),
            }
        };
        let any = self.allowed(i, mask::ANY_BUT_FATAL) != Some(false);
        match r.below(7) {
            0 | 1 => {
                // Get: a new state, or overwrite one of ours (or a bad one).
                let (mut p, mine) = if r.chance(0.6) {
                    (std::ptr::null_mut(), None)
                } else {
                    pick_state(self, r)
                };
                let was = p;
                let null_arg = r.chance(0.05);
                let st = unsafe {
                    fmi2GetFMUstate(
                        c,
                        if null_arg {
                            std::ptr::null_mut()
                        } else {
                            &mut p
                        },
                    )
                };
                self.check_refusal(i, "fmi2GetFMUstate", st, mask::ANY_BUT_FATAL);
                if self.check(i, "fmi2GetFMUstate", st, b) {
                    assert!(!null_arg && !p.is_null());
                    let m = if self.slots[i].tainted {
                        Model::Unknown
                    } else {
                        self.slots[i].machine
                    };
                    let states = &mut self.slots[i].states;
                    match mine {
                        Some(k) => {
                            assert_eq!(p, was);
                            states[k].1 = m;
                        }
                        None => {
                            assert!(
                                was.is_null(),
                                "fmi2GetFMUstate accepted a state that is not this instance's"
                            );
                            states.push((p, m));
                        }
                    }
                } else {
                    assert!(
                        null_arg || (mine.is_none() && !was.is_null()) || !any,
                        "fmi2GetFMUstate failed"
                    );
                }
            }
            2 => {
                let (p, mine) = pick_state(self, r);
                let st = unsafe { fmi2SetFMUstate(c, p) };
                self.check_refusal(i, "fmi2SetFMUstate", st, mask::ANY_BUT_FATAL);
                if self.check(i, "fmi2SetFMUstate", st, b) {
                    let k =
                        mine.expect("fmi2SetFMUstate accepted a state that is not this instance's");
                    let m = self.slots[i].states[k].1;
                    self.slots[i].machine = m;
                    self.slots[i].tainted = m == Model::Unknown;
                    if m == Model::Unknown {
                        self.probe(i);
                    }
                    if self.allowed(i, mask::GET) == Some(true) {
                        self.check_outputs(i, "fmi2SetFMUstate");
                    }
                } else {
                    assert!(
                        mine.is_none() || !any,
                        "fmi2SetFMUstate of our own state failed"
                    );
                }
            }
            3 => {
                let (mut p, mine) = pick_state(self, r);
                let was = p;
                let st = unsafe { fmi2FreeFMUstate(c, &mut p) };
                self.check_refusal(i, "fmi2FreeFMUstate", st, mask::ANY_BUT_FATAL);
                if self.check(i, "fmi2FreeFMUstate", st, b) {
                    assert!(p.is_null());
                    assert!(
                        mine.is_some() || was.is_null(),
                        "fmi2FreeFMUstate freed a state that is not ours"
                    );
                    if let Some(k) = mine {
                        self.slots[i].states.swap_remove(k);
                    }
                } else {
                    assert!(mine.is_none() || !any);
                }
            }
            4 | 5 => {
                let (p, mine) = pick_state(self, r);
                let mut size = 0usize;
                let null_size = r.chance(0.05);
                let st = unsafe {
                    fmi2SerializedFMUstateSize(
                        c,
                        p,
                        if null_size {
                            std::ptr::null_mut()
                        } else {
                            &mut size
                        },
                    )
                };
                self.check_refusal(i, "fmi2SerializedFMUstateSize", st, mask::ANY_BUT_FATAL);
                if !self.check(i, "fmi2SerializedFMUstateSize", st, b) {
                    assert!(null_size || mine.is_none() || !any);
                    return;
                }
                let k = mine.expect("the size of a state that is not ours");
                assert!(size > drillsim::fmi::state::TAG.len());
                let cap = match r.below(5) {
                    0 => r.below(size),
                    1 => 0,
                    _ => size + r.below(3),
                };
                let mut buf = vec![0u8; cap.max(1)];
                let null_buf = r.chance(0.05);
                let bp = if null_buf {
                    std::ptr::null_mut()
                } else {
                    buf.as_mut_ptr() as *mut fmi2Byte
                };
                let b = self.errors(i);
                let st = unsafe { fmi2SerializeFMUstate(c, p, bp, cap) };
                self.check_refusal(i, "fmi2SerializeFMUstate", st, mask::ANY_BUT_FATAL);
                if self.check(i, "fmi2SerializeFMUstate", st, b) {
                    assert!(cap >= size && !null_buf);
                    buf.truncate(size);
                    let m = self.slots[i].states[k].1;
                    self.blobs.push((buf, m));
                    if self.blobs.len() > 16 {
                        self.blobs.remove(0);
                    }
                } else {
                    assert!(cap < size || null_buf || !any);
                }
            }
            _ => {
                // Deserialize: an intact blob, a truncated, bit-flipped or CBOR-mutated
                // one, or garbage; into a new state or over one of ours (or a bad pointer).
                let (bytes, machine, intact) = self.blob(r);
                let (mut p, mine) = if r.chance(0.2) {
                    pick_state(self, r)
                } else {
                    (std::ptr::null_mut(), None)
                };
                let null_buf = r.chance(0.05);
                let bp = if null_buf {
                    std::ptr::null()
                } else {
                    bytes.as_ptr() as *const fmi2Byte
                };
                let null_out = r.chance(0.03);
                let st = unsafe {
                    fmi2DeSerializeFMUstate(
                        c,
                        bp,
                        bytes.len(),
                        if null_out {
                            std::ptr::null_mut()
                        } else {
                            &mut p
                        },
                    )
                };
                self.check_refusal(i, "fmi2DeSerializeFMUstate", st, mask::ANY_BUT_FATAL);
                if self.check(i, "fmi2DeSerializeFMUstate", st, b) {
                    self.stats.deserialized += 1;
                    if !intact {
                        self.stats.accepted_mutations += 1;
                    }
                    let m = if intact { machine } else { Model::Unknown };
                    let states = &mut self.slots[i].states;
                    match mine {
                        Some(k) => {
                            assert_eq!(p, states[k].0, "overwritten in place");
                            states[k].1 = m;
                        }
                        None => {
                            assert!(!states.iter().any(|s| s.0 == p));
                            states.push((p, m));
                        }
                    }
                } else if intact && !null_buf && !null_out && any && !bytes.is_empty() {
                    panic!(
                        "an intact serialized state was refused: {}",
                        self.slots[i].env.last_error.borrow()
                    );
                }
            }
        }
    }

    /// Bytes to deserialize, the machine they hold, and whether they are intact.
    fn blob(&mut self, r: &mut Rng) -> (Vec<u8>, Model, bool) {
        if self.blobs.is_empty() || r.chance(0.1) {
            let n = r.below(64);
            let mut v: Vec<u8> = (0..n).map(|_| r.0.bits() as u8).collect();
            if r.chance(0.5) {
                let mut t = drillsim::fmi::state::TAG.to_vec();
                t.extend(v);
                v = t;
            }
            return (v, Model::Unknown, false);
        }
        let (mut bytes, m) = self.blobs[r.below(self.blobs.len())].clone();
        match r.below(5) {
            0 => (bytes, m, true),
            1 => {
                bytes.truncate(r.below(bytes.len()));
                (bytes, m, false)
            }
            2 => {
                for _ in 0..1 + r.below(4) {
                    let k = r.below(bytes.len());
                    bytes[k] ^= 1 << r.below(8);
                }
                (bytes, m, false)
            }
            _ => (mutate_cbor(r, &bytes), m, false),
        }
    }

    fn unsupported(&mut self, r: &mut Rng, i: usize) {
        let c = self.slots[i].c;
        let b = self.errors(i);
        let vr = [0u32, 1];
        let ord = [1, 1];
        let mut out = [0.0; 2];
        let kind = r.pick(&[0, 1, 2, 3, 4, 5, 6, 7, 7, 8, 8]);
        let (name, st, allowed) = unsafe {
            match kind {
                0 => (
                    "fmi2GetDirectionalDerivative",
                    fmi2GetDirectionalDerivative(
                        c,
                        vr.as_ptr(),
                        2,
                        vr.as_ptr(),
                        2,
                        out.as_ptr(),
                        out.as_mut_ptr(),
                    ),
                    mask::GET,
                ),
                1 => (
                    "fmi2GetRealOutputDerivatives",
                    fmi2GetRealOutputDerivatives(c, vr.as_ptr(), 2, ord.as_ptr(), out.as_mut_ptr()),
                    mask::OUTPUT_DERIVATIVES,
                ),
                2 => ("fmi2CancelStep", fmi2CancelStep(c), mask::ANY_BUT_FATAL),
                3 => {
                    let mut s = 0;
                    (
                        "fmi2GetStatus",
                        fmi2GetStatus(c, r.integer(), &mut s),
                        mask::STATUS,
                    )
                }
                4 => {
                    let mut s = 0;
                    (
                        "fmi2GetIntegerStatus",
                        fmi2GetIntegerStatus(c, r.integer(), &mut s),
                        mask::STATUS,
                    )
                }
                5 => {
                    let mut s = std::ptr::null();
                    (
                        "fmi2GetStringStatus",
                        fmi2GetStringStatus(c, r.integer(), &mut s),
                        mask::STATUS,
                    )
                }
                6 => {
                    let mut s = 7;
                    let kind = if r.chance(0.7) {
                        fmi2Terminated
                    } else {
                        r.integer()
                    };
                    let p = if r.chance(0.1) {
                        std::ptr::null_mut()
                    } else {
                        &mut s
                    };
                    let st = fmi2GetBooleanStatus(c, kind, p);
                    if st == fmi2OK {
                        assert_eq!(s, fmi2False);
                    }
                    ("fmi2GetBooleanStatus", st, mask::STATUS)
                }
                _ => {
                    let mut t = f64::NAN;
                    let kind = if r.chance(0.8) {
                        fmi2LastSuccessfulTime
                    } else {
                        r.integer()
                    };
                    let p = if r.chance(0.1) {
                        std::ptr::null_mut()
                    } else {
                        &mut t
                    };
                    let st = fmi2GetRealStatus(c, kind, p);
                    if st == fmi2OK {
                        assert!(t.is_finite());
                    }
                    ("fmi2GetRealStatus", st, mask::STATUS)
                }
            }
        };
        self.check_refusal(i, name, st, allowed);
        let ok = self.check(i, name, st, b);
        if kind <= 5 {
            // Not supported; or, for the directional derivative (kind 0), refused for
            // its unknowns, which are the inputs and not outputs.
            assert!(!ok, "{name} is refused");
        }
    }

    fn do_step(&mut self, r: &mut Rng, i: usize) {
        let c = self.slots[i].c;
        // The FMU's time (or something else, sometimes).
        let mut now = 0.0;
        let st = unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut now) };
        let b0 = self.errors(i);
        let _ = b0;
        if st != fmi2OK {
            now = r.pick(&[0.0, 1.0]);
        }
        self.stats.calls += 1;
        let t = match r.below(12) {
            0 => r.real(1.0),
            1 => now + 1.0,
            _ => now,
        };
        let h = match r.below(13) {
            0 => r.real(0.01),
            1 => 0.0,
            2 => r.unit() * 0.3,
            // Subnormal and tiny steps (issue 12 item 6).
            3 => r.pick(&[5e-324, 1e-310, 1e-300, 1e-12]),
            _ => r.pick(&[1e-5, 1e-3, 0.01, 0.02]),
        };
        // Bounded work per call (a huge step is valid, just long).
        let h = if h.is_finite() && h > 0.5 { 0.5 } else { h };
        let b = self.errors(i);
        let st = unsafe { fmi2DoStep(c, t, h, r.below(2) as c_int) };
        self.check_refusal(i, "fmi2DoStep", st, mask::STEP);
        if self.check(i, "fmi2DoStep", st, b) {
            self.stats.steps += 1;
            self.check_outputs(i, "fmi2DoStep");
        } else if self.allowed(i, mask::STEP) == Some(true) || self.slots[i].tainted {
            // Bad arguments leave it in stepComplete; a failed step moves it to error.
            self.slots[i].machine = Model::Unknown;
        }
    }
}

/// The serialized state with one CBOR number replaced by NaN, an infinity, a huge or a
/// negative value, or one array shortened (the record still decodes; its content is bad),
/// sealed with a valid checksum.
fn mutate_cbor(r: &mut Rng, bytes: &[u8]) -> Vec<u8> {
    use ciborium::Value;
    let tag = drillsim::fmi::state::TAG;
    let Ok(mut v) = ciborium::from_reader::<Value, _>(&bytes[tag.len()..]) else {
        return bytes.to_vec();
    };
    fn count(v: &Value) -> usize {
        1 + match v {
            Value::Array(a) => a.iter().map(count).sum(),
            Value::Map(m) => m.iter().map(|(_, x)| count(x)).sum(),
            _ => 0,
        }
    }
    /// The `k`-th node in pre-order.
    fn nth<'a>(v: &'a mut Value, k: &mut usize) -> Option<&'a mut Value> {
        if *k == 0 {
            return Some(v);
        }
        *k -= 1;
        match v {
            Value::Array(a) => a.iter_mut().find_map(|x| nth(x, k)),
            Value::Map(m) => m.iter_mut().find_map(|(_, x)| nth(x, k)),
            _ => None,
        }
    }
    let mut k = r.below(count(&v));
    let choice = r.below(6);
    let truncate_at = r.0.bits() as usize;
    let node = nth(&mut v, &mut k).expect("k < count");
    match node {
        Value::Float(_) | Value::Integer(_) => {
            *node = match choice {
                0 => Value::Float(f64::NAN),
                1 => Value::Float(f64::INFINITY),
                2 => Value::Float(-1e300),
                3 => Value::Integer((-1i64).into()),
                4 => Value::Float(1e17),
                _ => Value::Text("x".into()),
            }
        }
        Value::Array(a) if !a.is_empty() => {
            let n = truncate_at % a.len();
            a.truncate(n);
        }
        Value::Text(t) => t.push('x'),
        _ => *node = Value::Null,
    }
    let mut out = tag.to_vec();
    ciborium::into_writer(&v, &mut out).unwrap();
    seal(out)
}

/// `tag + CBOR` with the checksum the library appends (so that a crafted record reaches
/// the invariant checks instead of stopping at the checksum).
pub fn seal(mut bytes: Vec<u8>) -> Vec<u8> {
    let crc = drillsim::fmi::package::crc32(&bytes);
    bytes.extend_from_slice(&crc.to_le_bytes());
    bytes
}
