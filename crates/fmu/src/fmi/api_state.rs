//! The exported FMU state functions: get, set, free, serialize and deserialize, each the
//! guard around its body in `super::state` (shared with FMI 3.0).

#![allow(non_snake_case, unsafe_code)]

use super::state as core;
use super::*;

/// Saves the instance's state into a new FMU state, or into `*FMUstate` if it is one.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    guard(c, F, mask::ANY_BUT_FATAL, |inst| {
        core::get(inst, F, FMUstate)
    })
}

/// Restores a state saved by `fmi2GetFMUstate` or `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    guard(c, F, mask::ANY_BUT_FATAL, |inst| {
        core::set(inst, F, FMUstate)
    })
}

/// Frees an FMU state and sets `*FMUstate` to NULL; a NULL state is ignored.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    guard(c, F, mask::ANY_BUT_FATAL, |inst| {
        core::free(inst, F, FMUstate)
    })
}

/// The size of the serialized FMU state.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    guard(c, F, mask::ANY_BUT_FATAL, |inst| {
        core::size(inst, F, FMUstate, size)
    })
}

/// Writes the serialized FMU state into `serializedState[..size]`.
///
/// # Safety
/// FMI calling rules: `serializedState` holds `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    guard(c, F, mask::ANY_BUT_FATAL, |inst| {
        core::serialize(inst, F, FMUstate, serializedState as *mut u8, size)
    })
}

/// Makes a new FMU state of this instance from serialized bytes.
///
/// # Safety
/// FMI calling rules: `serializedState` holds `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    guard(c, F, mask::ANY_BUT_FATAL, |inst| {
        core::deserialize(inst, F, serializedState as *const u8, size, FMUstate)
    })
}
