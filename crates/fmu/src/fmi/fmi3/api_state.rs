//! The exported FMI 3.0 FMU-state functions: get, set, free, serialize and deserialize.
//! The states are the same snapshots as FMI 2.0's, sealed with FMI 3.0's
//! instantiation token, and remember whether they were taken in event mode: an FMU state
//! holds "all information required to continue the simulation" (FMI 3.0, 2.2.6.4), the
//! state machine's state included, so a restore lands in the mode the state was taken in
//! (Instantiated, Initialization, Event, Step Mode, Terminated or Error).

#![allow(non_snake_case, unsafe_code)]

use super::super::state as core;
use super::*;

/// Saves the instance's state (and whether it is in event mode) into a new FMU state, or
/// into `*FMUState` if it is one.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3GetFMUState";
    guard(instance, F, mask3::ANY, |inst| core::get(inst, F, FMUState))
}

/// Restores a state saved by `fmi3GetFMUState` or `fmi3DeserializeFMUState`, into the
/// mode it was taken in: event mode for a state taken there (step mode for an instance
/// created without `eventModeUsed`, which may not enter event mode).
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3SetFMUState";
    guard(instance, F, mask3::ANY, |inst| core::set(inst, F, FMUState))
}

/// Frees an FMU state and sets `*FMUState` to NULL; a NULL state is ignored.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3FreeFMUState";
    guard(instance, F, mask3::ANY, |inst| {
        core::free(inst, F, FMUState)
    })
}

/// The size of the serialized FMU state.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    guard(instance, F, mask3::ANY, |inst| {
        core::size(inst, F, FMUState, size)
    })
}

/// Writes the serialized FMU state into `serializedState[..size]`.
///
/// # Safety
/// FMI calling rules: `serializedState` holds `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializeFMUState";
    guard(instance, F, mask3::ANY, |inst| {
        core::serialize(inst, F, FMUState, serializedState, size)
    })
}

/// Makes a new FMU state of this instance (or refills `*FMUState`) from serialized bytes.
///
/// # Safety
/// FMI calling rules: `serializedState` holds `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3DeserializeFMUState";
    guard(instance, F, mask3::ANY, |inst| {
        core::deserialize(inst, F, serializedState, size, FMUState)
    })
}
