//! What an instance of either FMI version holds: its liveness mark, the importer's
//! [`Logger`], the co-simulation [`Slave`], the strings its last get of String values handed
//! out, and the registry of its FMU states. The FMI 2.0 [`super::instance::Instance`] is
//! this alone under its state machine; the FMI 3.0 [`super::fmi3::instance::Instance3`] adds
//! the importer's event-mode flags. [`super::adapter::Adapter`] reaches it through
//! `core()`.

use super::logger::Logger;
use super::registry::Registry;
use crate::cosim::{Slave, SlaveError};
use std::ffi::{c_char, CString};

/// The part of an instance both FMI versions have. `repr(C)`, its mark first, and first in
/// both versions' instances: [`InstanceCore::mark_at`] reads it from a pointer of either.
#[repr(C)]
pub struct InstanceCore {
    /// The version's mark while the instance lives, 0 once it is freed: a pointer to
    /// anything else, or to an instance of the other version, is rejected.
    magic: u64,
    /// Logger and categories.
    pub log: Logger,
    /// The co-simulation slave.
    pub slave: Slave,
    /// Strings handed out by the last get of String values.
    strings: Vec<CString>,
    /// FMU states created for this instance and not yet freed.
    pub(crate) states: Registry,
}

impl InstanceCore {
    /// A just-instantiated instance of the version whose mark is `magic`.
    pub fn new(magic: u64, log: Logger) -> Self {
        InstanceCore {
            magic,
            log,
            slave: Slave::new(),
            strings: Vec::new(),
            states: Registry::default(),
        }
    }

    /// The mark of the instance behind `c`, read alone (not the rest of the instance).
    ///
    /// # Safety
    /// `c` must point to an instance of either version (a live or a killed one).
    #[allow(unsafe_code)]
    pub(crate) unsafe fn mark_at(c: *const std::ffi::c_void) -> u64 {
        // SAFETY: every instance begins with its core, and the core with its mark.
        unsafe { std::ptr::read(c as *const u64) }
    }

    /// Marks the instance dead before it is dropped.
    pub fn kill(&mut self) {
        self.magic = 0;
    }

    /// Back to the just-instantiated state: default parameters, start inputs, no
    /// simulation, no strings handed out. Logging settings and FMU states stay.
    pub fn reset(&mut self) {
        self.slave.reset();
        self.strings.clear();
    }

    /// Logs the events of the last step in `logEvents` (if on).
    pub fn log_events(&mut self) {
        self.log.log_events(&self.slave);
    }

    /// The String values of `vrs` and their C pointers into `out`: the one body of
    /// `fmi2GetString` and `fmi3GetString`. The instance keeps the strings, so the pointers
    /// stay valid until its next get or reset. Set strings never hold NUL (they came from C
    /// strings).
    pub(crate) fn get_strings(
        &mut self,
        vrs: &[u32],
        out: &mut [*const c_char],
    ) -> Result<(), SlaveError> {
        self.strings.clear();
        for vr in vrs {
            let s = self.slave.get_string(*vr)?;
            self.strings.push(CString::new(s).unwrap_or_default());
        }
        for (o, s) in out.iter_mut().zip(self.strings.iter()) {
            *o = s.as_ptr();
        }
        Ok(())
    }
}
