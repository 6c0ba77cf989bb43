//! The exported get and set functions by value reference, for every FMI type.

#![allow(non_snake_case, unsafe_code)]

use super::*;
use crate::cosim::values::Scalar;
use crate::fmi::adapter::Adapter;

/// Shared body of `fmi2GetReal`, `fmi2GetInteger` and `fmi2GetBoolean`: the slave's
/// generic get for the table type `S`, converted to the C type `T`.
unsafe fn get<S: Scalar, T>(
    c: fmi2Component,
    func: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: impl Fn(S) -> T,
) -> fmi2Status {
    guard(c, func, mask::GET, |inst| {
        let vrs = slice(inst, func, "vr", vr, nvr)?;
        let out = slice_mut(inst, func, "value", value, nvr)?;
        let r = inst.core.slave.get::<S>(vrs, |i, x| out[i] = convert(x));
        inst.check(func, r)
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
    get::<f64, _>(c, "fmi2GetReal", vr, nvr, value, |x| x)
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
    get::<i32, _>(c, "fmi2GetInteger", vr, nvr, value, |x| x)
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
    get::<bool, _>(c, "fmi2GetBoolean", vr, nvr, value, |x| x as fmi2Boolean)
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
        let r = inst.core.get_strings(vrs, out);
        inst.check("fmi2GetString", r)
    })
}

/// Shared body of `fmi2SetReal`, `fmi2SetInteger` and `fmi2SetBoolean`.
unsafe fn set<S: Scalar, T: Copy>(
    c: fmi2Component,
    func: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> S,
) -> fmi2Status {
    guard(c, func, mask::SET, |inst| {
        let vrs = slice(inst, func, "vr", vr, nvr)?;
        let values = slice(inst, func, "value", value, nvr)?;
        let r = inst.core.slave.set::<S>(vrs, |i| convert(values[i]));
        inst.check(func, r)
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
    set::<f64, _>(c, "fmi2SetReal", vr, nvr, value, |x| x)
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
    set::<i32, _>(c, "fmi2SetInteger", vr, nvr, value, |x| x)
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
    set::<bool, _>(c, "fmi2SetBoolean", vr, nvr, value, |x| x != fmi2False)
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
        let r = inst.core.slave.set_strings(vrs, &texts);
        inst.check("fmi2SetString", r)
    })
}
