//! The FMU states of an instance of either FMI version: each state made by a get or a
//! deserialize is a boxed [`Snapshot`] of the slave, registered with the instance that
//! made it (`super::registry`); a pointer that is not in the registry is rejected (a
//! hash-set lookup), and freeing the instance frees the states the importer forgot. The
//! snapshot and its serialized form are in [`crate::cosim::snapshot`].
//!
//! The bodies of the get, set, free, size, serialize and deserialize functions are here
//! once, generic over [`StateAdapter`]; each version's exported function is its guard
//! around one of them (`api_state.rs`, `fmi3/api_state.rs`). A version seals its states
//! with its own token and may keep an adapter mode in them (FMI 3.0's event mode).

#![allow(unsafe_code)]

use super::adapter::{slice, slice_mut, Adapter};
use super::instance::FmiResult;
use super::registry::Registry;
pub use crate::cosim::snapshot::{Snapshot as FmuState, TAG, VERSION};
use std::ffi::c_void;

/// What the state functions need of an instance beyond [`Adapter`].
pub(crate) trait StateAdapter: Adapter {
    /// The token this version's states are sealed with (the GUID, the instantiation token).
    fn token() -> &'static str;
    /// The standard's name of the state argument (`FMUstate`, `FMUState`).
    const STATE: &'static str;
    /// The highest adapter mode a state of this version may carry.
    const MAX_ADAPTER_MODE: u8;
    /// The instance's registry of states.
    #[inline]
    fn registry(&mut self) -> &mut Registry {
        &mut self.core().states
    }
    /// The adapter's own mode to keep in a state taken now.
    fn adapter_mode(&self) -> u8;
    /// After a state was restored: the adapter's own mode from it.
    fn restored(&mut self, mode: u8);
}

/// The slave's state into a new FMU state, or into `*state` if it is one of this instance.
///
/// # Safety
/// `state` is NULL or points to a state pointer (FMI calling rules).
pub(crate) unsafe fn get<I: StateAdapter>(
    inst: &mut I,
    func: &str,
    state: *mut *mut c_void,
) -> FmiResult {
    if state.is_null() {
        return inst.fail(format_args!("{func}: {} is NULL", I::STATE));
    }
    let p = *state as *mut FmuState;
    let mode = inst.adapter_mode();
    if p.is_null() {
        let mut s = FmuState::of(inst.slave());
        s.set_adapter_mode(mode);
        *state = inst.registry().register(s) as *mut c_void;
    } else if inst.registry().contains(p) {
        (*p).update_from(inst.slave());
        (*p).set_adapter_mode(mode);
    } else {
        return inst.fail(format_args!(
            "{func}: *{} is not an FMU state of this instance",
            I::STATE
        ));
    }
    Ok(())
}

/// Restores a state of this instance.
///
/// # Safety
/// FMI calling rules.
pub(crate) unsafe fn set<I: StateAdapter>(
    inst: &mut I,
    func: &str,
    state: *mut c_void,
) -> FmiResult {
    let p = state as *mut FmuState;
    if !inst.registry().contains(p) {
        return inst.fail(format_args!("{func}: not an FMU state of this instance"));
    }
    (*p).restore(inst.slave());
    inst.restored((*p).adapter_mode());
    Ok(())
}

/// Frees a state and sets `*state` to NULL; a NULL state is ignored.
///
/// # Safety
/// `state` is NULL or points to a state pointer (FMI calling rules).
pub(crate) unsafe fn free<I: StateAdapter>(
    inst: &mut I,
    func: &str,
    state: *mut *mut c_void,
) -> FmiResult {
    if state.is_null() || (*state).is_null() {
        return Ok(());
    }
    if !inst.registry().free(*state as *mut FmuState) {
        return inst.fail(format_args!("{func}: not an FMU state of this instance"));
    }
    *state = std::ptr::null_mut();
    Ok(())
}

fn serialized<I: StateAdapter>(inst: &mut I, func: &str, state: *mut c_void) -> FmiResult<Vec<u8>> {
    let p = state as *mut FmuState;
    if !inst.registry().contains(p) {
        return inst.fail(format_args!("{func}: not an FMU state of this instance"));
    }
    // SAFETY: registered, so a live state.
    match unsafe { &*p }.serialize(I::token()) {
        Ok(bytes) => Ok(bytes),
        Err(e) => inst.fail(format_args!("{func}: {e}")),
    }
}

/// The size of a state serialized, into `*size`.
///
/// # Safety
/// `size` is NULL or writable (FMI calling rules).
pub(crate) unsafe fn size<I: StateAdapter>(
    inst: &mut I,
    func: &str,
    state: *mut c_void,
    size: *mut usize,
) -> FmiResult {
    if size.is_null() {
        return inst.fail(format_args!("{func}: size is NULL"));
    }
    *size = serialized(inst, func, state)?.len();
    Ok(())
}

/// A state serialized into `out[..size]`.
///
/// # Safety
/// A non-NULL `out` holds `size` writable bytes (FMI calling rules).
pub(crate) unsafe fn serialize<I: StateAdapter>(
    inst: &mut I,
    func: &str,
    state: *mut c_void,
    out: *mut u8,
    size: usize,
) -> FmiResult {
    let bytes = serialized(inst, func, state)?;
    if size < bytes.len() {
        return inst.fail(format_args!(
            "{func}: buffer of {size} bytes is too small ({} needed)",
            bytes.len()
        ));
    }
    slice_mut(inst, func, "serializedState", out, bytes.len())?.copy_from_slice(&bytes);
    Ok(())
}

/// A new state of this instance (or `*state`, if it is one) from serialized bytes.
///
/// # Safety
/// A non-NULL `bytes` holds `size` bytes; `state` is NULL or points to a state pointer.
pub(crate) unsafe fn deserialize<I: StateAdapter>(
    inst: &mut I,
    func: &str,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> FmiResult {
    if state.is_null() {
        return inst.fail(format_args!("{func}: {} is NULL", I::STATE));
    }
    let bytes = slice(inst, func, "serializedState", bytes, size)?;
    let s = match FmuState::deserialize(bytes, I::token()) {
        Ok(s) => s,
        Err(e) => return inst.fail(format_args!("{func}: {e}")),
    };
    if s.adapter_mode() > I::MAX_ADAPTER_MODE {
        return inst.fail(format_args!(
            "{func}: corrupt drillsim FMU state: unknown adapter mode {}",
            s.adapter_mode()
        ));
    }
    let old = *state as *mut FmuState;
    if inst.registry().contains(old) {
        *old = s;
    } else {
        *state = inst.registry().register(s) as *mut c_void;
    }
    Ok(())
}
