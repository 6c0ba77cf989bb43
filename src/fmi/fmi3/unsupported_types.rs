//! The FMI 3.0 get and set functions of the types this FMU has no variables of (Float32,
//! the 8-, 16- and unsigned integers, Binary): each logs why and returns fmi3Error, after
//! the same instance and state checks as every other function.

// The arguments are part of the C signature (and of the generated header), unused here.
#![allow(
    non_snake_case,
    unsafe_code,
    unused_variables,
    clippy::too_many_arguments
)]

use super::types::*;
use super::unsupported;

/// Why each of these is refused.
const NO_VARIABLES: &str = "this FMU has no variables of this type";

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetFloat32", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetInt8", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetUInt8", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetInt16", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetUInt16", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetUInt32", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetUInt64", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetBinary", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3SetFloat32", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3SetInt8", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3SetUInt8", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3SetInt16", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3SetUInt16", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3SetUInt32", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3SetUInt64", NO_VARIABLES)
}

/// Not provided (this FMU has no variables of this type): fmi3Error.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3SetBinary", NO_VARIABLES)
}
