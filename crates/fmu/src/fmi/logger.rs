//! The one logger of both FMI adapters: log categories, which of them are on, and the
//! importer's callback (FMI 2.0's variadic `fmi2CallbackLogger`, called with format
//! `"%s"`, or FMI 3.0's `fmi3LogMessageCallback`). Messages are formatted into one reused
//! buffer; NUL bytes become `?`.
//!
//! Categories `logEvents`, `logStatusError` and `logAll`. Error messages are not debug
//! logging: `logStatusError` is on from instantiation whatever `loggingOn` says, and only
//! an explicit call switching it off (by name or with all categories) silences it.

#![allow(unsafe_code)]

use super::types::*;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::io::Write;

/// Log categories of the model descriptions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Stick, slip, lift-off, touch-down, depth-of-cut limit reached or left, layer
    /// entry, solver cap.
    Events = 0,
    /// Every rejected call and failed step.
    StatusError = 1,
    /// Every FMI call (a trace).
    All = 2,
}

impl Category {
    /// All categories in `LogCategories` order.
    pub const ALL: [Category; 3] = [Category::Events, Category::StatusError, Category::All];
    /// The name in the model descriptions.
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
            Category::Events => "Stick, slip, lift-off, touch-down, depth-of-cut limit reached or left, and layer entry of the bit",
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
    /// The category named `name`.
    pub fn by_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// FMI 3.0's logger callback.
pub type Fmi3LogMessage =
    Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>;

/// Where messages go.
#[derive(Clone, Copy)]
pub enum Sink {
    /// Nowhere (no callback given).
    None,
    /// An FMI 2.0 logger: `(env, instance name, status, category, "%s", message)`.
    Fmi2(
        unsafe extern "C" fn(
            fmi2ComponentEnvironment,
            fmi2String,
            fmi2Status,
            fmi2String,
            fmi2String,
            ...
        ),
        fmi2ComponentEnvironment,
    ),
    /// An FMI 3.0 logger: `(env, status, category, message)`.
    Fmi3(
        unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char),
        *mut c_void,
    ),
}

/// Longest message passed to the importer, bytes (a longer one, such as an error that
/// echoes a huge JSON key, is cut at a character boundary and says how much was cut).
pub const MAX_MESSAGE: usize = 4096;

/// A formatter target that keeps the first [`MAX_MESSAGE`] bytes and counts the rest.
struct Capped<'a> {
    buf: &'a mut Vec<u8>,
    cut: usize,
}

impl std::fmt::Write for Capped<'_> {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        let room = MAX_MESSAGE.saturating_sub(self.buf.len());
        let mut take = s.len().min(room);
        while !s.is_char_boundary(take) {
            take -= 1;
        }
        self.buf.extend_from_slice(&s.as_bytes()[..take]);
        self.cut += s.len() - take;
        Ok(())
    }
}

/// The importer's logger and which categories are on.
pub struct Logger {
    name: CString,
    sink: Sink,
    enabled: [bool; 3],
    buf: Vec<u8>,
}

impl Logger {
    /// A logger for instance `name`; `logStatusError` is on, the others follow `logging_on`.
    pub fn new(name: &str, sink: Sink, logging_on: bool) -> Self {
        Logger {
            name: CString::new(name.replace('\0', "?")).unwrap_or_default(),
            sink,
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

    /// `fmiXSetDebugLogging`: `on` with a list makes the listed categories the only ones
    /// on; `off` switches the listed ones off and leaves the others.
    pub fn choose(&mut self, on: bool, listed: &[Category]) {
        for c in Category::ALL {
            if listed.contains(&c) {
                self.enabled[c as usize] = on;
            } else if on {
                self.enabled[c as usize] = false;
            }
        }
    }

    /// Whether messages of category `c` reach the logger (`logAll` includes the others).
    #[inline]
    pub fn enabled(&self, c: Category) -> bool {
        !matches!(self.sink, Sink::None)
            && (self.enabled[c as usize] || self.enabled[Category::All as usize])
    }

    /// Logs the events of `slave`'s last step in `logEvents` (if on), with the status OK
    /// (0 in FMI 2.0 and 3.0 alike), and how many the step could not record.
    #[inline]
    pub fn log_events(&mut self, slave: &crate::cosim::Slave) {
        if self.enabled(Category::Events) {
            self.send_events(slave);
        }
    }

    /// The events of [`Logger::log_events`].
    #[inline(never)]
    fn send_events(&mut self, slave: &crate::cosim::Slave) {
        let Some(events) = slave.events() else {
            return;
        };
        for e in events.events() {
            self.log(
                fmi2OK,
                Category::Events,
                format_args!(
                    "t = {} s: {} (layer {})",
                    slave.start_time() + e.time,
                    e.kind.name(),
                    e.layer
                ),
            );
        }
        let dropped = events.dropped();
        if dropped > 0 {
            self.log(
                fmi2OK,
                Category::Events,
                format_args!("{dropped} more events in this step were not recorded"),
            );
        }
    }

    /// Sends one message if its category is on (decided here, inlined into every call
    /// site: a call traced in `logAll` costs a few instructions while that is off).
    #[inline]
    pub fn log(&mut self, status: c_int, c: Category, args: std::fmt::Arguments) {
        if self.enabled(c) {
            self.send(status, c, args);
        }
    }

    /// Formats and sends one message.
    #[inline(never)]
    fn send(&mut self, status: c_int, c: Category, args: std::fmt::Arguments) {
        self.buf.clear();
        let mut w = Capped {
            buf: &mut self.buf,
            cut: 0,
        };
        let _ = std::fmt::Write::write_fmt(&mut w, args);
        let cut = w.cut;
        if cut > 0 {
            let _ = write!(self.buf, " ... [{cut} more bytes cut]");
        }
        for b in self.buf.iter_mut().filter(|b| **b == 0) {
            *b = b'?';
        }
        self.buf.push(0);
        let msg = self.buf.as_ptr() as *const c_char;
        // SAFETY: the importer's logger, called as its standard prescribes; every string
        // is NUL-terminated and the user message is an argument, never the format.
        unsafe {
            match self.sink {
                Sink::None => {}
                Sink::Fmi2(f, env) => f(
                    env,
                    self.name.as_ptr(),
                    status,
                    c.c_name().as_ptr(),
                    c"%s".as_ptr(),
                    msg,
                ),
                Sink::Fmi3(f, env) => f(env, status, c.c_name().as_ptr(), msg),
            }
        }
    }
}
