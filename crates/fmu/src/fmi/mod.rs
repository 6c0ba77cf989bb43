//! The FMI 2.0 Co-Simulation C API: a thin adapter over the version-neutral
//! [`crate::cosim::Slave`]; with the FMI 3.0 adapter [`fmi3`] (which shares this module's
//! pointer helpers, panic guard and [`logger`]), the only place that has `unsafe` and
//! `extern "C"`. What every exported function of both versions shares (the instance
//! lookup, the state-mask and panic guard, the pointer checks) is `adapter`'s; the functions
//! themselves are in `api_lifecycle`, `api_values`, `api_state` and `api_step`, re-exported
//! here.
//!
//! Each function checks its instance pointer, the instance's state against the function's
//! allowed-states mask ([`instance::mask`]), and its pointer arguments (NULL is an error
//! when the count is not 0), then runs inside `catch_unwind`: no panic crosses the C
//! boundary; a panic logs a message, moves the instance to the error state and returns
//! `fmi2Error` (NULL from `fmi2Instantiate`).
//!
//! - [`types`]: the FMI platform types, spelled as in the standard's headers;
//! - [`instance`]: one instance (slave, logger, state registry) and its state masks;
//! - [`logger`]: the one logger of both FMI versions;
//! - [`state`]: the registry of FMU states;
//! - [`xml`]: `modelDescription.xml` and the GUID;
//! - [`package`]: the `.fmu` archive.

#![allow(non_snake_case, unsafe_code)]

mod adapter;
mod api_lifecycle;
mod api_state;
mod api_step;
mod api_values;
pub mod fmi3;
pub mod instance;
pub mod instance_core;
pub mod logger;
pub mod package;
pub(crate) mod quiet;
pub(crate) mod registry;
pub mod state;
pub mod types;
pub mod xml;

use adapter::{slice, slice_mut};
use instance::{mask, Category, FmiResult, Instance};
use logger::{Logger, Sink};
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use types::*;

pub use api_lifecycle::*;
pub use api_state::*;
pub use api_step::*;
pub use api_values::*;

/// The C header cbindgen generated from this module at build time (`build.rs`): the
/// functions. [`header`] adds the constants of the variable table.
pub const GENERATED_HEADER: &str = include_str!(concat!(env!("OUT_DIR"), "/drillsim.h"));

/// `include/drillsim.h`: the generated functions and, before the include guard's end,
/// the GUID, the FMI 3.0 instantiation token and every variable's value reference as
/// macros, so that a C program needs nothing else to find them (`tests/header.rs`
/// compares the committed file with this).
pub fn header() -> String {
    let end = "#endif  /* DRILLSIM_H */";
    let body = GENERATED_HEADER
        .trim_end()
        .strip_suffix(end)
        .unwrap_or(GENERATED_HEADER);
    format!(
        "{body}/* From the variable table (crates/core/src/variables): the model descriptions' GUID (FMI 2.0)\n \
         * and instantiation token (FMI 3.0), and the value reference of every variable. */\n\
         #define DRILLSIM_GUID \"{}\"\n\
         #define DRILLSIM_INSTANTIATION_TOKEN \"{}\"\n\
         #define DRILLSIM_VR_TIME {}u\n{}\n{end}\n",
        xml::guid(),
        fmi3::xml::instantiation_token(),
        fmi3::TIME_VR,
        crate::variables::docs::c_macros()
    )
}

/// The FMI 2.0 instance behind `c` ([`adapter::instance`]).
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    adapter::instance(c)
}

/// [`adapter::guard`] on an FMI 2.0 instance.
#[inline(always)]
fn guard(
    c: fmi2Component,
    func: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut Instance) -> FmiResult,
) -> fmi2Status {
    adapter::guard(c, func, allowed, f)
}

/// [`adapter::guard_traced`] on an FMI 2.0 instance.
#[inline(always)]
fn guard_traced(
    c: fmi2Component,
    func: &'static str,
    allowed: u32,
    trace: impl FnOnce(&mut Logger),
    f: impl FnOnce(&mut Instance) -> FmiResult,
) -> fmi2Status {
    adapter::guard_traced(c, func, allowed, trace, f)
}

/// `p[..n]`; None if `p` is NULL and `n > 0` (NULL with `n == 0` is the empty slice).
///
/// # Safety
/// A non-NULL `p` must point to `n` readable values.
pub(crate) unsafe fn raw_slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

/// `p[..n]` for writing; None if `p` is NULL and `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` writable values.
pub(crate) unsafe fn raw_slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

/// A C string argument, or None if NULL or not UTF-8.
///
/// # Safety
/// A non-NULL `s` must be NUL-terminated.
pub(crate) unsafe fn text<'a>(s: *const c_char) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        CStr::from_ptr(s).to_str().ok()
    }
}

fn unsupported(c: fmi2Component, func: &'static str, allowed: u32, why: &str) -> fmi2Status {
    guard(c, func, allowed, |inst| {
        inst.fail(format_args!("{func}: not supported ({why})"))
    })
}
