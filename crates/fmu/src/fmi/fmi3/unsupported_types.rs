//! The FMI 3.0 get and set functions of the types this FMU has no variables of (Float32,
//! the 8-, 16- and unsigned integers, Binary): variable-less entries that behave as the
//! types it has do ([`no_variables`]): the state checked first, then the counts and the
//! pointers; no value references is OK, and any value reference is refused, naming the
//! variable's own type where it has one.

// The arguments are part of the C signature (and of the generated header), unused here.
#![allow(
    non_snake_case,
    unsafe_code,
    unused_variables,
    clippy::too_many_arguments
)]

use super::instance::mask3;
use super::types::*;
use super::{api_values::scalars, guard, null_argument};
use crate::variables::{by_vr, VarType};

/// A get (`get`: the `fmi3Get*` mask) or set of FMI 3.0 type `ty`, of which this FMU has
/// no variables: what every get and set checks, in the same order, then a refusal of the
/// first value reference, if any (a variable of another type, `time` or an unknown one).
fn no_variables(
    c: fmi3Instance,
    func: &'static str,
    get: bool,
    ty: &str,
    (vr, nvr, values_null, nvalues): (*const fmi3ValueReference, usize, bool, usize),
) -> fmi3Status {
    let allowed = if get { mask3::GET } else { mask3::SET };
    guard(c, func, allowed, |inst| {
        scalars(inst, func, nvr, nvalues)?;
        if nvr == 0 {
            return Ok(());
        }
        if vr.is_null() {
            return null_argument(inst, func, "valueReferences", nvr);
        }
        if values_null {
            return null_argument(inst, func, "values", nvr);
        }
        // SAFETY: not NULL, and by the calling rules it holds `nvr` references.
        let first = unsafe { *vr };
        let is = match by_vr(first) {
            _ if first == super::TIME_VR => "`time` is a Float64".to_string(),
            Some(v) => {
                let t = match (v.var_type(), v.enumeration.is_some()) {
                    (_, true) => "an Enumeration (Int64)",
                    (VarType::Real, _) => "a Float64",
                    (VarType::Integer, _) => "an Int32",
                    (VarType::Boolean, _) => "a Boolean",
                    (VarType::String, _) => "a String",
                };
                format!("`{}` is {t}", v.name)
            }
            None => format!("unknown value reference {first}"),
        };
        inst.fail(format_args!("{func}: {is}; this FMU has no {ty} variables"))
    })
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3GetFloat32",
        true,
        "Float32",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3GetInt8",
        true,
        "Int8",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3GetUInt8",
        true,
        "UInt8",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3GetInt16",
        true,
        "Int16",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3GetUInt16",
        true,
        "UInt16",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3GetUInt32",
        true,
        "UInt32",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3GetUInt64",
        true,
        "UInt64",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3GetBinary",
        true,
        "Binary",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3SetFloat32",
        false,
        "Float32",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3SetInt8",
        false,
        "Int8",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3SetUInt8",
        false,
        "UInt8",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3SetInt16",
        false,
        "Int16",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3SetUInt16",
        false,
        "UInt16",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3SetUInt32",
        false,
        "UInt32",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3SetUInt64",
        false,
        "UInt64",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}

/// No variables of this type: OK for none, else fmi3Error ([`no_variables`]).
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
    no_variables(
        instance,
        "fmi3SetBinary",
        false,
        "Binary",
        (valueReferences, nValueReferences, values.is_null(), nValues),
    )
}
