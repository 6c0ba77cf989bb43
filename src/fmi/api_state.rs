//! The exported FMU state functions: get, set, free, serialize and deserialize.

#![allow(non_snake_case, unsafe_code)]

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
        if FMUstate.is_null() {
            return inst.fail(format_args!("{F}: FMUstate is NULL"));
        }
        let p = *FMUstate as *mut FmuState;
        if p.is_null() {
            *FMUstate = inst.register_state(FmuState::of(&inst.slave)) as fmi2FMUstate;
        } else if inst.is_registered(p) {
            (*p).update_from(&inst.slave);
        } else {
            return inst.fail(format_args!(
                "{F}: *FMUstate is not an FMU state of this instance"
            ));
        }
        Ok(())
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
        let p = FMUstate as *mut FmuState;
        if !inst.is_registered(p) {
            return inst.fail(format_args!("{F}: not an FMU state of this instance"));
        }
        (*p).restore(&mut inst.slave);
        Ok(())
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
        if FMUstate.is_null() || (*FMUstate).is_null() {
            return Ok(());
        }
        if !inst.free_state(*FMUstate as *mut FmuState) {
            return inst.fail(format_args!("{F}: not an FMU state of this instance"));
        }
        *FMUstate = std::ptr::null_mut();
        Ok(())
    })
}

fn serialized(inst: &mut Instance, func: &str, s: fmi2FMUstate) -> FmiResult<Vec<u8>> {
    let p = s as *mut FmuState;
    if !inst.is_registered(p) {
        return inst.fail(format_args!("{func}: not an FMU state of this instance"));
    }
    // SAFETY: registered, so a live FmuState.
    let r = unsafe { &*p }.serialize(xml::guid());
    inst.check(func, r)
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
        if size.is_null() {
            return inst.fail(format_args!("{F}: size is NULL"));
        }
        *size = serialized(inst, F, FMUstate)?.len();
        Ok(())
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
        let bytes = serialized(inst, F, FMUstate)?;
        if size < bytes.len() {
            return inst.fail(format_args!(
                "{F}: buffer of {size} bytes is too small ({} needed)",
                bytes.len()
            ));
        }
        let out = slice_mut(
            inst,
            "fmi2SerializeFMUstate",
            "serializedState",
            serializedState as *mut u8,
            bytes.len(),
        )?;
        out.copy_from_slice(&bytes);
        Ok(())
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
        if FMUstate.is_null() {
            return inst.fail(format_args!("{F}: FMUstate is NULL"));
        }
        let bytes = slice(
            inst,
            "fmi2DeSerializeFMUstate",
            "serializedState",
            serializedState as *const u8,
            size,
        )?;
        let r = FmuState::deserialize(bytes, xml::guid());
        let s = inst.check(F, r)?;
        let old = *FMUstate as *mut FmuState;
        if inst.is_registered(old) {
            *old = s;
        } else {
            *FMUstate = inst.register_state(s) as fmi2FMUstate;
        }
        Ok(())
    })
}
