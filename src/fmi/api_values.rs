//! The exported get and set functions by value reference, for every FMI type.

#![allow(non_snake_case)]

use super::*;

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
