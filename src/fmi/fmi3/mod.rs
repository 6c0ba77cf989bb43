//! The FMI 3.0 Co-Simulation C API (`DrillString3.fmu`): the second thin adapter over
//! the version-neutral [`crate::cosim::Slave`], beside the FMI 2.0 one, from the same
//! variable table and the same library. It shares the pointer helpers, the panic guard
//! and the logger of [`crate::fmi`].
//!
//! - Variables: Float64 (Real), Int32 (Integer), Int64 (the Enumeration `bit.profile`),
//!   Boolean and String; the independent variable `time` has value reference
//!   [`TIME_VR`].
//! - `hasEventMode` with `earlyReturnAllowed`: `fmi3DoStep` returns early at the end of
//!   the first internal step with a stick, slip, lift-off, touch-down, depth-of-cut
//!   limit reached or left, or layer entry,
//!   with `earlyReturn` and `lastSuccessfulTime` set (the event's time located inside the
//!   internal step is logged in `logEvents`).
//! - FMU states: get, set, serialize and deserialize, as in FMI 2.0.
//!
//! Every function checks its instance pointer and the state against its mask
//! ([`instance::mask3`]), then runs inside the panic guard: no panic crosses the C
//! boundary.

#![allow(non_snake_case, unsafe_code)]

mod api_derivatives;
mod api_lifecycle;
mod api_state;
mod api_step;
mod api_strings;
mod api_values;
pub mod instance;
pub mod types;
mod unsupported;
mod unsupported_me;
mod unsupported_types;
pub mod xml;

pub use api_derivatives::*;
pub use api_lifecycle::*;
pub use api_state::*;
pub use api_step::*;
pub use api_strings::*;
pub use api_values::*;
pub use unsupported::*;
pub use unsupported_me::*;
pub use unsupported_types::*;

use super::logger::{Category, Logger};
use super::quiet;
use instance::{mask3, FmiResult, Instance3};
use types::*;

/// Value reference of the independent variable `time`.
pub const TIME_VR: u32 = 999;

/// The instance behind `c`, if `c` is a live FMI 3.0 instance pointer.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi3InstantiateCoSimulation`, not freed.
unsafe fn instance<'a>(c: fmi3Instance) -> Option<&'a mut Instance3> {
    let p = c as *mut Instance3;
    if p.is_null() {
        return None;
    }
    let inst = &mut *p;
    inst.is_live().then_some(inst)
}

/// Runs `f` on the instance behind `c` if `func` is allowed in its state.
fn guard(
    c: fmi3Instance,
    func: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut Instance3) -> FmiResult,
) -> fmi3Status {
    // SAFETY: the importer passes a pointer from fmi3InstantiateCoSimulation (or NULL).
    let Some(inst) = (unsafe { instance(c) }) else {
        return fmi3Error;
    };
    let r = quiet::catch(|| {
        inst.check_state(func, allowed)?;
        inst.log.log(fmi3OK, Category::All, format_args!("{func}"));
        f(&mut *inst)
    });
    match r {
        Ok(Ok(())) => fmi3OK,
        Ok(Err(status)) => status,
        Err(p) => panicked(inst, func, p),
    }
}

/// After a panic inside `func`: the instance to the error state, the panic logged.
#[cold]
#[inline(never)]
fn panicked(inst: &mut Instance3, func: &str, p: Box<dyn std::any::Any + Send>) -> fmi3Status {
    let _ = quiet::catch(|| {
        inst.slave.mode = crate::cosim::Mode::Error;
        let _ = inst.fail::<()>(format_args!(
            "{func}: internal error ({}); the instance is now in the error state",
            super::panic_text(p.as_ref())
        ));
    });
    fmi3Error
}

/// The refusal of a NULL array argument `arg` of `func` with `n` values (kept out of
/// line: the checks of every call stay a compare and a branch).
#[cold]
#[inline(never)]
fn null_argument<R>(inst: &mut Instance3, func: &str, arg: &str, n: usize) -> FmiResult<R> {
    inst.fail(format_args!("{func}: {arg} is NULL with {n} values"))
}

/// `p[..n]`, or an error if `p` is NULL and `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` readable values.
unsafe fn slice<'a, T>(
    inst: &mut Instance3,
    func: &str,
    arg: &str,
    p: *const T,
    n: usize,
) -> FmiResult<&'a [T]> {
    match super::raw_slice(p, n) {
        Some(s) => Ok(s),
        None => null_argument(inst, func, arg, n),
    }
}

/// `p[..n]` for writing, or an error if `p` is NULL and `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` writable values.
unsafe fn slice_mut<'a, T>(
    inst: &mut Instance3,
    func: &str,
    arg: &str,
    p: *mut T,
    n: usize,
) -> FmiResult<&'a mut [T]> {
    match super::raw_slice_mut(p, n) {
        Some(s) => Ok(s),
        None => null_argument(inst, func, arg, n),
    }
}

/// Writes `x` through `p` if it is not NULL.
///
/// # Safety
/// A non-NULL `p` must be writable.
unsafe fn put<T>(p: *mut T, x: T) {
    if !p.is_null() {
        *p = x;
    }
}

fn unsupported(c: fmi3Instance, func: &'static str, why: &str) -> fmi3Status {
    guard(c, func, mask3::ANY, |inst| {
        inst.fail(format_args!("{func}: not supported ({why})"))
    })
}
