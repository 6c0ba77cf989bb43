//! The exported stepping functions: input derivatives, doStep, and the status queries
//! (with the functions this FMU does not provide, which log and return fmi2Error) and
//! the directional derivatives. A
//! status query this FMU cannot answer (it never returns fmi2Pending or fmi2Discard from
//! fmi2DoStep) logs why and returns fmi2Discard, as the Reference-FMUs do.

#![allow(non_snake_case, unsafe_code)]

use super::*;
use crate::fmi::adapter::Adapter;

/// The directional derivative `dvUnknown = J dvKnown` of Real outputs with respect to
/// inputs at the current communication point ([`crate::cosim::derivatives`]); in
/// initializationMode of the stationary start, with respect to inputs and Real parameters
/// (central differences of its solve).
///
/// # Safety
/// FMI calling rules: `vUnknown_ref` and `dvUnknown` hold `nUnknown` elements,
/// `vKnown_ref` and `dvKnown` hold `nKnown`.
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
    const F: &str = "fmi2GetDirectionalDerivative";
    guard(c, F, mask::GET, |inst| {
        let unknowns = slice(inst, F, "vUnknown_ref", vUnknown_ref, nUnknown)?;
        let knowns = slice(inst, F, "vKnown_ref", vKnown_ref, nKnown)?;
        let seed = slice(inst, F, "dvKnown", dvKnown, nKnown)?;
        let out = slice_mut(inst, F, "dvUnknown", dvUnknown, nUnknown)?;
        let r = inst
            .core
            .slave
            .directional_derivative(unknowns, knowns, seed, out);
        inst.check(F, r)
    })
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
        let r = inst.core.slave.set_input_derivatives(vrs, orders, values);
        inst.check(F, r)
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
    let trace = |log: &mut Logger| {
        log.log(
            fmi2OK,
            Category::All,
            format_args!(
                "fmi2DoStep(t = {currentCommunicationPoint}, h = {communicationStepSize})"
            ),
        )
    };
    guard_traced(c, "fmi2DoStep", mask::STEP, trace, |inst| {
        let r = inst
            .core
            .slave
            .do_step(currentCommunicationPoint, communicationStepSize)
            .map(|_| ());
        inst.core.log_events();
        inst.check("fmi2DoStep", r)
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

/// Never answerable (fmi2DoStep never returns fmi2Pending): fmi2Discard.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let _ = value;
    const F: &str = "fmi2GetStatus";
    guard(c, F, mask::STATUS, |inst| {
        inst.discard(format_args!(
            "{F}: status kind {s}: can only be asked after fmi2DoStep returned fmi2Pending, which it never does"
        ))
    })
}

/// `fmi2LastSuccessfulTime`: the FMU's time; other kinds: fmi2Discard.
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
            return inst.discard(format_args!(
                "{F}: status kind {s} not supported (only fmi2LastSuccessfulTime)"
            ));
        }
        if value.is_null() {
            return inst.fail(format_args!("{F}: value is NULL"));
        }
        *value = inst.core.slave.time();
        Ok(())
    })
}

/// No Integer status: fmi2Discard.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let _ = value;
    const F: &str = "fmi2GetIntegerStatus";
    guard(c, F, mask::STATUS, |inst| {
        inst.discard(format_args!(
            "{F}: status kind {s}: this FMU has no Integer status"
        ))
    })
}

/// `fmi2Terminated`: always false (the FMU never asks to stop); other kinds: fmi2Discard.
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
            return inst.discard(format_args!(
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

/// Never answerable (fmi2DoStep never returns fmi2Pending): fmi2Discard.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    let _ = value;
    const F: &str = "fmi2GetStringStatus";
    guard(c, F, mask::STATUS, |inst| {
        inst.discard(format_args!(
            "{F}: status kind {s}: can only be asked after fmi2DoStep returned fmi2Pending, which it never does"
        ))
    })
}
