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

use super::adapter::{null_argument, slice, slice_mut};
use super::logger::{Category, Logger};
use super::quiet;
use instance::{mask3, FmiResult, Instance3};
use types::*;

/// Value reference of the independent variable `time`.
pub const TIME_VR: u32 = 999;

/// The FMI 3.0 instance behind `c` ([`super::adapter::instance`]).
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi3InstantiateCoSimulation`, not freed.
unsafe fn instance<'a>(c: fmi3Instance) -> Option<&'a mut Instance3> {
    super::adapter::instance(c)
}

/// [`super::adapter::guard`] on an FMI 3.0 instance.
#[inline(always)]
fn guard(
    c: fmi3Instance,
    func: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut Instance3) -> FmiResult,
) -> fmi3Status {
    super::adapter::guard(c, func, allowed, f)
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
