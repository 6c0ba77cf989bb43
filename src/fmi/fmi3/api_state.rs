//! The exported FMI 3.0 FMU-state functions: get, set, free, serialize and deserialize.
//! The states are the same snapshots as FMI 2.0's, sealed with FMI 3.0's
//! instantiation token, and remember whether they were taken in event mode: an FMU state
//! holds "all information required to continue the simulation" (FMI 3.0, 2.2.6.4), the
//! state machine's state included, so a restore lands in the mode the state was taken in
//! (Instantiated, Initialization, Event, Step Mode, Terminated or Error).

#![allow(non_snake_case, unsafe_code)]

use super::super::state::FmuState;
use super::*;
use crate::cosim::Mode;

/// The snapshot's adapter mode of a state taken in event mode.
const IN_EVENT_MODE: u8 = 1;

/// The FMI 3.0 sub-mode of the slave's stepping mode, as saved in a snapshot.
fn adapter_mode(inst: &Instance3) -> u8 {
    if inst.in_event_mode {
        IN_EVENT_MODE
    } else {
        0
    }
}

/// Saves the instance's state into a new FMU state, or into `*FMUState` if it is one.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3GetFMUState";
    guard(instance, F, mask3::ANY, |inst| {
        if FMUState.is_null() {
            return inst.fail(format_args!("{F}: FMUState is NULL"));
        }
        let p = *FMUState as *mut FmuState;
        let mode = adapter_mode(inst);
        if p.is_null() {
            let mut s = FmuState::of(&inst.slave);
            s.set_adapter_mode(mode);
            *FMUState = inst.states.register(s) as fmi3FMUState;
        } else if inst.states.contains(p) {
            (*p).update_from(&inst.slave);
            (*p).set_adapter_mode(mode);
        } else {
            return inst.fail(format_args!(
                "{F}: *FMUState is not an FMU state of this instance"
            ));
        }
        Ok(())
    })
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
    guard(instance, F, mask3::ANY, |inst| {
        let p = FMUState as *mut FmuState;
        if !inst.states.contains(p) {
            return inst.fail(format_args!("{F}: not an FMU state of this instance"));
        }
        (*p).restore(&mut inst.slave);
        inst.in_event_mode = (*p).adapter_mode() == IN_EVENT_MODE
            && inst.slave.mode() == Mode::Stepping
            && inst.event_mode_used;
        Ok(())
    })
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
        if FMUState.is_null() || (*FMUState).is_null() {
            return Ok(());
        }
        if !inst.states.free(*FMUState as *mut FmuState) {
            return inst.fail(format_args!("{F}: not an FMU state of this instance"));
        }
        *FMUState = std::ptr::null_mut();
        Ok(())
    })
}

fn serialized(inst: &mut Instance3, func: &str, s: fmi3FMUState) -> FmiResult<Vec<u8>> {
    let p = s as *mut FmuState;
    if !inst.states.contains(p) {
        return inst.fail(format_args!("{func}: not an FMU state of this instance"));
    }
    // SAFETY: registered, so a live state.
    let r = unsafe { &*p }.serialize(xml::instantiation_token());
    inst.check(func, r)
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
        if size.is_null() {
            return inst.fail(format_args!("{F}: size is NULL"));
        }
        *size = serialized(inst, F, FMUState)?.len();
        Ok(())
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
        let bytes = serialized(inst, F, FMUState)?;
        if size < bytes.len() {
            return inst.fail(format_args!(
                "{F}: buffer of {size} bytes is too small ({} needed)",
                bytes.len()
            ));
        }
        let out = slice_mut(inst, F, "serializedState", serializedState, bytes.len())?;
        out.copy_from_slice(&bytes);
        Ok(())
    })
}

/// Makes a new FMU state of this instance from serialized bytes.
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
        if FMUState.is_null() {
            return inst.fail(format_args!("{F}: FMUState is NULL"));
        }
        let bytes = slice(inst, F, "serializedState", serializedState, size)?;
        let r = FmuState::deserialize(bytes, xml::instantiation_token());
        let s = inst.check(F, r)?;
        if s.adapter_mode() > IN_EVENT_MODE {
            return inst.fail(format_args!(
                "{F}: corrupt drillsim FMU state: unknown FMI 3.0 mode {}",
                s.adapter_mode()
            ));
        }
        let old = *FMUState as *mut FmuState;
        if inst.states.contains(old) {
            *old = s;
        } else {
            *FMUState = inst.states.register(s) as fmi3FMUState;
        }
        Ok(())
    })
}
