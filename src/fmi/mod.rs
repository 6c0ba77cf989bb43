//! The FMI 2.0 Co-Simulation C API: every exported `fmi2*` function, and the only place
//! (with its submodules) that has `unsafe` and `extern "C"`.
//!
//! Each function checks its instance pointer, the instance's state against the function's
//! allowed-states mask ([`instance::mask`]), and its pointer arguments (NULL is an error
//! when the count is not 0), then runs inside `catch_unwind`: no panic crosses the C
//! boundary; a panic logs a message, moves the instance to the error state and returns
//! `fmi2Error` (NULL from `fmi2Instantiate`).
//!
//! - [`types`]: the FMI platform types, spelled as in the standard's headers;
//! - [`instance`]: one instance, its state machine, logger, get/set and stepping;
//! - [`state`]: FMU state copy, restore and serialization;
//! - [`xml`]: `modelDescription.xml` and the GUID;
//! - [`package`]: the `.fmu` archive.

#![allow(non_snake_case)]

pub mod instance;
pub mod package;
pub mod state;
pub mod types;
pub mod xml;

use instance::{mask, Category, FmiResult, Instance, Logger, Machine};
use state::FmuState;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use types::*;

/// The C header cbindgen generated from this module at build time (`build.rs`); the
/// committed `include/drillsim.h` must equal it (`tests/header.rs`).
pub const GENERATED_HEADER: &str = include_str!(concat!(env!("OUT_DIR"), "/drillsim.h"));

/// The instance behind `c`, if `c` is a live instance pointer.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    let p = c as *mut Instance;
    if p.is_null() {
        return None;
    }
    let inst = &mut *p;
    inst.is_live().then_some(inst)
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> &str {
    p.downcast_ref::<&str>()
        .copied()
        .or_else(|| p.downcast_ref::<String>().map(|s| s.as_str()))
        .unwrap_or("unknown panic")
}

/// Runs `f` on the instance behind `c` if `func` is allowed in its state.
fn guard(
    c: fmi2Component,
    func: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut Instance) -> FmiResult,
) -> fmi2Status {
    // SAFETY: the importer passes a pointer from fmi2Instantiate (or NULL).
    let Some(inst) = (unsafe { instance(c) }) else {
        return fmi2Error;
    };
    let r = catch_unwind(AssertUnwindSafe(|| {
        inst.check_state(func, allowed)?;
        inst.log.log(fmi2OK, Category::All, format_args!("{func}"));
        f(&mut *inst)
    }));
    match r {
        Ok(Ok(())) => fmi2OK,
        Ok(Err(status)) => status,
        Err(p) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.machine = Machine::Error;
                let _ = inst.fail::<()>(format_args!(
                    "{func}: internal error ({}); the instance is now in the error state",
                    panic_text(p.as_ref())
                ));
            }));
            fmi2Error
        }
    }
}

/// `p[..n]`, or an error if `p` is NULL and `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` readable values.
unsafe fn slice<'a, T>(
    inst: &mut Instance,
    func: &str,
    arg: &str,
    p: *const T,
    n: usize,
) -> FmiResult<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        inst.fail(format_args!("{func}: {arg} is NULL with {n} values"))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

/// `p[..n]` for writing, or an error if `p` is NULL and `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` writable values.
unsafe fn slice_mut<'a, T>(
    inst: &mut Instance,
    func: &str,
    arg: &str,
    p: *mut T,
    n: usize,
) -> FmiResult<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        inst.fail(format_args!("{func}: {arg} is NULL with {n} values"))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

/// A C string argument, or None if NULL or not UTF-8.
///
/// # Safety
/// A non-NULL `s` must be NUL-terminated.
unsafe fn text<'a>(s: fmi2String) -> Option<&'a str> {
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

/// `"default"`: the standard platform types.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    catch_unwind(|| c"default".as_ptr()).unwrap_or(std::ptr::null())
}

/// `"2.0"`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    catch_unwind(|| c"2.0".as_ptr()).unwrap_or(std::ptr::null())
}

/// Switches log categories on or off; `nCategories == 0` means all of them.
///
/// # Safety
/// FMI calling rules: `c` from `fmi2Instantiate`, `categories` holds `nCategories` strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    guard(c, F, mask::ANY_BUT_FATAL, |inst| {
        let on = loggingOn != fmi2False;
        let names = slice(
            inst,
            "fmi2SetDebugLogging",
            "categories",
            categories,
            nCategories,
        )?;
        if names.is_empty() {
            for cat in Category::ALL {
                inst.log.set_enabled(cat, on);
            }
            return Ok(());
        }
        let mut chosen = Vec::with_capacity(names.len());
        for &name in names {
            let name = text(name);
            match Category::ALL.iter().find(|c| Some(c.name()) == name) {
                Some(cat) => chosen.push(*cat),
                None => {
                    return inst.fail(format_args!(
                        "{F}: unknown log category {name:?} (logEvents, logStatusError, logAll)"
                    ))
                }
            }
        }
        for cat in chosen {
            inst.log.set_enabled(cat, on);
        }
        Ok(())
    })
}

/// Logs through the importer's logger before an instance exists.
unsafe fn log_without_instance(f: &fmi2CallbackFunctions, name: fmi2String, msg: &str) {
    if let Some(logger) = f.logger {
        let msg = CString::new(msg.replace('\0', "?")).unwrap_or_default();
        let name = if name.is_null() { c"".as_ptr() } else { name };
        logger(
            f.componentEnvironment,
            name,
            fmi2Error,
            c"logStatusError".as_ptr(),
            c"%s".as_ptr(),
            msg.as_ptr(),
        );
    }
}

/// Creates an instance; NULL (with a logged message) for a wrong GUID, Model Exchange,
/// or a NULL or empty instance name.
///
/// # Safety
/// FMI calling rules: strings NUL-terminated, `functions` NULL or a valid struct.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = (fmuResourceLocation, visible);
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let f = &*functions;
        let fail = |msg: String| {
            log_without_instance(f, instanceName, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        let name = match text(instanceName) {
            Some(n) if !n.is_empty() => n,
            _ => return fail("instanceName must be a non-empty UTF-8 string".into()),
        };
        if fmuType != fmi2CoSimulation {
            return fail(format!(
                "fmuType {fmuType}: this FMU supports only Co-Simulation (fmi2CoSimulation = 1)"
            ));
        }
        let expected = xml::guid();
        match text(fmuGUID) {
            Some(g) if g == expected => {}
            Some(g) => {
                return fail(format!(
                    "GUID {g} does not match this binary's model description {expected}"
                ))
            }
            None => return fail(format!("fmuGUID is NULL (expected {expected})")),
        }
        let name = CString::new(name).expect("from a C string");
        let log = Logger::new(
            name,
            f.logger,
            f.componentEnvironment,
            loggingOn != fmi2False,
        );
        let mut inst = Box::new(Instance::new(log));
        inst.log
            .log(fmi2OK, Category::All, format_args!("fmi2Instantiate"));
        Box::into_raw(inst) as fmi2Component
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// Frees the instance and every FMU state it still owns. NULL is ignored.
///
/// # Safety
/// `c` from `fmi2Instantiate`, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let Some(inst) = instance(c) else { return };
        inst.log
            .log(fmi2OK, Category::All, format_args!("fmi2FreeInstance"));
        inst.free_all_states();
        inst.kill();
        drop(Box::from_raw(inst as *mut Instance));
    }));
}

/// Records the start time (FMU time = start time + simulated time); tolerance and stop
/// time are not used.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let _ = (toleranceDefined, tolerance, stopTimeDefined, stopTime);
    guard(c, "fmi2SetupExperiment", mask::INSTANTIATED, |inst| {
        if !startTime.is_finite() {
            return inst.fail(format_args!(
                "fmi2SetupExperiment: startTime = {startTime} must be finite"
            ));
        }
        inst.start_time = startTime;
        Ok(())
    })
}

/// Enters initialization mode.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(
        c,
        "fmi2EnterInitializationMode",
        mask::INSTANTIATED,
        |inst| {
            inst.machine = Machine::InitializationMode;
            Ok(())
        },
    )
}

/// Builds the simulation from the parameters and inputs set so far.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2ExitInitializationMode", mask::INIT, |inst| {
        inst.exit_initialization()
    })
}

/// Ends the simulation; outputs stay readable.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Terminate", mask::STEP, |inst| {
        inst.machine = Machine::Terminated;
        Ok(())
    })
}

/// Back to the just-instantiated state (default parameters, start inputs).
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Reset", mask::ANY_BUT_FATAL, |inst| {
        inst.reset();
        Ok(())
    })
}

/// Shared body of `fmi2GetReal`, `fmi2GetInteger` and `fmi2GetBoolean`.
unsafe fn get<T>(
    c: fmi2Component,
    func: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    read: fn(&mut Instance, &[u32], &mut [T]) -> FmiResult,
) -> fmi2Status {
    guard(c, func, mask::GET, |inst| {
        let vrs = slice(inst, func, "vr", vr, nvr)?;
        let out = slice_mut(inst, func, "value", value, nvr)?;
        read(inst, vrs, out)
    })
}

/// Reads Real parameters, inputs and outputs.
///
/// # Safety
/// FMI calling rules: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get(c, "fmi2GetReal", vr, nvr, value, Instance::get_real)
}

/// Reads Integer parameters and outputs.
///
/// # Safety
/// FMI calling rules: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get(c, "fmi2GetInteger", vr, nvr, value, Instance::get_integer)
}

/// Reads Boolean parameters and outputs.
///
/// # Safety
/// FMI calling rules: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get(c, "fmi2GetBoolean", vr, nvr, value, Instance::get_boolean)
}

/// Reads String parameters; the strings stay valid until the next `fmi2GetString`.
///
/// # Safety
/// FMI calling rules: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guard(c, "fmi2GetString", mask::GET, |inst| {
        let vrs = slice(inst, "fmi2GetString", "vr", vr, nvr)?;
        let out = slice_mut(inst, "fmi2GetString", "value", value, nvr)?;
        let strings = inst.get_string(vrs)?;
        for (o, s) in out.iter_mut().zip(strings) {
            *o = s.as_ptr();
        }
        Ok(())
    })
}

/// Shared body of `fmi2SetReal`, `fmi2SetInteger` and `fmi2SetBoolean`.
unsafe fn set<T>(
    c: fmi2Component,
    func: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    write: fn(&mut Instance, &[u32], &[T]) -> FmiResult,
) -> fmi2Status {
    guard(c, func, mask::SET, |inst| {
        let vrs = slice(inst, func, "vr", vr, nvr)?;
        let values = slice(inst, func, "value", value, nvr)?;
        write(inst, vrs, values)
    })
}

/// Sets Real parameters (before initialization ends) and inputs; see [`instance`] for
/// how an input's derivative is reset.
///
/// # Safety
/// FMI calling rules: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set(c, "fmi2SetReal", vr, nvr, value, Instance::set_real)
}

/// Sets Integer parameters (before initialization ends).
///
/// # Safety
/// FMI calling rules: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set(c, "fmi2SetInteger", vr, nvr, value, Instance::set_integer)
}

/// Sets Boolean parameters (before initialization ends).
///
/// # Safety
/// FMI calling rules: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set(c, "fmi2SetBoolean", vr, nvr, value, Instance::set_boolean)
}

/// Sets String parameters (before initialization ends): `formation`.
///
/// # Safety
/// FMI calling rules: `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetString", mask::SET, |inst| {
        let vrs = slice(inst, "fmi2SetString", "vr", vr, nvr)?;
        let values = slice(inst, "fmi2SetString", "value", value, nvr)?;
        let texts: Vec<Option<&str>> = values.iter().map(|s| text(*s)).collect();
        inst.set_string(vrs, &texts)
    })
}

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
            *FMUstate = inst.register_state(FmuState::of(inst)) as fmi2FMUstate;
        } else if inst.is_registered(p) {
            (*p).update_from(inst);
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
        (*p).restore(inst);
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
    match unsafe { &*p }.serialize(xml::guid()) {
        Ok(bytes) => Ok(bytes),
        Err(e) => inst.fail(format_args!("{func}: {e}")),
    }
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
        let s = match FmuState::deserialize(bytes, xml::guid()) {
            Ok(s) => s,
            Err(e) => return inst.fail(format_args!("{F}: {e}")),
        };
        let old = *FMUstate as *mut FmuState;
        if inst.is_registered(old) {
            *old = s;
        } else {
            *FMUstate = inst.register_state(s) as fmi2FMUstate;
        }
        Ok(())
    })
}

/// Not provided (`providesDirectionalDerivative="false"`): fmi2Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let _ = (
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    );
    unsupported(
        c,
        "fmi2GetDirectionalDerivative",
        mask::GET,
        "providesDirectionalDerivative is false",
    )
}

/// Sets first derivatives of inputs (order 1 only); see [`instance`] for their lifetime.
///
/// # Safety
/// FMI calling rules: `vr`, `order` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    guard(c, F, mask::SET, |inst| {
        let vrs = slice(inst, "fmi2SetRealInputDerivatives", "vr", vr, nvr)?;
        let orders = slice(inst, "fmi2SetRealInputDerivatives", "order", order, nvr)?;
        let values = slice(inst, "fmi2SetRealInputDerivatives", "value", value, nvr)?;
        inst.set_input_derivatives(vrs, orders, values)
    })
}

/// Not provided (`maxOutputDerivativeOrder="0"`): fmi2Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    unsupported(
        c,
        "fmi2GetRealOutputDerivatives",
        mask::OUTPUT_DERIVATIVES,
        "maxOutputDerivativeOrder is 0",
    )
}

/// Advances from `currentCommunicationPoint` (the FMU's time) by `communicationStepSize`.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    guard(c, "fmi2DoStep", mask::STEP, |inst| {
        inst.log.log(
            fmi2OK,
            Category::All,
            format_args!(
                "fmi2DoStep(t = {currentCommunicationPoint}, h = {communicationStepSize})"
            ),
        );
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

/// Not provided (steps are synchronous): fmi2Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsupported(
        c,
        "fmi2CancelStep",
        mask::ANY_BUT_FATAL,
        "fmi2DoStep never returns fmi2Pending",
    )
}

/// Not provided (fmi2DoStep never returns fmi2Pending): fmi2Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let _ = (s, value);
    unsupported(
        c,
        "fmi2GetStatus",
        mask::STATUS,
        "fmi2DoStep never returns fmi2Pending",
    )
}

/// `fmi2LastSuccessfulTime`: the FMU's time; other kinds: fmi2Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    guard(c, F, mask::STATUS, |inst| {
        if s != fmi2LastSuccessfulTime {
            return inst.fail(format_args!(
                "{F}: status kind {s} not supported (only fmi2LastSuccessfulTime)"
            ));
        }
        if value.is_null() {
            return inst.fail(format_args!("{F}: value is NULL"));
        }
        *value = inst.start_time + inst.sim_time();
        Ok(())
    })
}

/// Not provided: fmi2Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let _ = (s, value);
    unsupported(c, "fmi2GetIntegerStatus", mask::STATUS, "no Integer status")
}

/// `fmi2Terminated`: always false (the FMU never asks to stop); other kinds: fmi2Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    guard(c, F, mask::STATUS, |inst| {
        if s != fmi2Terminated {
            return inst.fail(format_args!(
                "{F}: status kind {s} not supported (only fmi2Terminated)"
            ));
        }
        if value.is_null() {
            return inst.fail(format_args!("{F}: value is NULL"));
        }
        *value = fmi2False;
        Ok(())
    })
}

/// Not provided (fmi2DoStep never returns fmi2Pending): fmi2Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    let _ = (s, value);
    unsupported(
        c,
        "fmi2GetStringStatus",
        mask::STATUS,
        "fmi2DoStep never returns fmi2Pending",
    )
}
