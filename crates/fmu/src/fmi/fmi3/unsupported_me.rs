//! The FMI 3.0 Model Exchange functions (not provided): each logs why and returns
//! fmi3Error, after the same instance and state checks as every other function.

// The arguments are part of the C signature (and of the generated header), unused here.
#![allow(
    non_snake_case,
    unsafe_code,
    unused_variables,
    clippy::too_many_arguments
)]

use super::types::*;
use super::unsupported;

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3EnterContinuousTimeMode",
        "Model Exchange is not provided",
    )
}

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3CompletedIntegratorStep",
        "Model Exchange is not provided",
    )
}

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    unsupported(instance, "fmi3SetTime", "Model Exchange is not provided")
}

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3SetContinuousStates",
        "Model Exchange is not provided",
    )
}

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetContinuousStateDerivatives",
        "Model Exchange is not provided",
    )
}

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetEventIndicators",
        "Model Exchange is not provided",
    )
}

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetContinuousStates",
        "Model Exchange is not provided",
    )
}

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetNominalsOfContinuousStates",
        "Model Exchange is not provided",
    )
}

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetNumberOfEventIndicators",
        "Model Exchange is not provided",
    )
}

/// Not provided (Model Exchange is not provided): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetNumberOfContinuousStates",
        "Model Exchange is not provided",
    )
}
