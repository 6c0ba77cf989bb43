//! The FMI 3.0 functions this FMU does not provide (Model Exchange, Scheduled Execution,
//! clocks, configuration mode, adjoint derivatives, the types it has no variables of): each logs
//! why and returns fmi3Error, after the same instance and state checks as every other
//! function (so that an importer can load every symbol of the standard).

// The arguments are part of the C signature (and of the generated header), unused here.
#![allow(
    non_snake_case,
    unsafe_code,
    unused_variables,
    clippy::too_many_arguments
)]

use super::types::*;
use super::unsupported;

/// Why they are refused (each shared by several functions).
const NO_CLOCKS: &str = "this FMU has no clocks";
const NO_DEPENDENCIES: &str = "providesPerElementDependencies is false";
const NO_ADJOINTS: &str = "providesAdjointDerivatives is false";

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    unsupported(instance, "fmi3GetClock", NO_CLOCKS)
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    unsupported(instance, "fmi3SetClock", NO_CLOCKS)
}

/// Not provided (providesPerElementDependencies is false): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetNumberOfVariableDependencies",
        NO_DEPENDENCIES,
    )
}

/// Not provided (providesPerElementDependencies is false): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetVariableDependencies", NO_DEPENDENCIES)
}

/// Not provided (providesAdjointDerivatives is false): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetAdjointDerivative", NO_ADJOINTS)
}

/// Not provided (this FMU has no structural parameters): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3EnterConfigurationMode",
        "this FMU has no structural parameters",
    )
}

/// Not provided (this FMU has no structural parameters): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3ExitConfigurationMode",
        "this FMU has no structural parameters",
    )
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    unsupported(instance, "fmi3GetIntervalDecimal", NO_CLOCKS)
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    unsupported(instance, "fmi3GetIntervalFraction", NO_CLOCKS)
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *mut fmi3Float64,
) -> fmi3Status {
    unsupported(instance, "fmi3GetShiftDecimal", NO_CLOCKS)
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    unsupported(instance, "fmi3GetShiftFraction", NO_CLOCKS)
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *const fmi3Float64,
) -> fmi3Status {
    unsupported(instance, "fmi3SetIntervalDecimal", NO_CLOCKS)
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    unsupported(instance, "fmi3SetIntervalFraction", NO_CLOCKS)
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *const fmi3Float64,
) -> fmi3Status {
    unsupported(instance, "fmi3SetShiftDecimal", NO_CLOCKS)
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    unsupported(instance, "fmi3SetShiftFraction", NO_CLOCKS)
}

/// Not provided (providesEvaluateDiscreteStates is false): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3EvaluateDiscreteStates",
        "providesEvaluateDiscreteStates is false",
    )
}

/// Not provided (maxOutputDerivativeOrder is 0): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetOutputDerivatives",
        "maxOutputDerivativeOrder is 0",
    )
}

/// Not provided (this FMU has no clocks): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64,
) -> fmi3Status {
    unsupported(instance, "fmi3ActivateModelPartition", NO_CLOCKS)
}
