//! The FMI 3.0 get and set functions of the types this FMU has no variables of (Float32,
//! the 8-, 16- and unsigned integers, Binary): each logs why and returns fmi3Error, after
//! the same instance and state checks as every other function.

#![allow(non_snake_case, unsafe_code, clippy::too_many_arguments)]

use super::types::*;
use super::unsupported;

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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3GetFloat32",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3GetInt8",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3GetUInt8",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3GetInt16",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3GetUInt16",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3GetUInt32",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3GetUInt64",
        "this FMU has no variables of this type",
    )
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
    let _ = (
        valueReferences,
        nValueReferences,
        valueSizes,
        values,
        nValues,
    );
    unsupported(
        instance,
        "fmi3GetBinary",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3SetFloat32",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3SetInt8",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3SetUInt8",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3SetInt16",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3SetUInt16",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3SetUInt32",
        "this FMU has no variables of this type",
    )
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
    let _ = (valueReferences, nValueReferences, values, nValues);
    unsupported(
        instance,
        "fmi3SetUInt64",
        "this FMU has no variables of this type",
    )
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
    let _ = (
        valueReferences,
        nValueReferences,
        valueSizes,
        values,
        nValues,
    );
    unsupported(
        instance,
        "fmi3SetBinary",
        "this FMU has no variables of this type",
    )
}
