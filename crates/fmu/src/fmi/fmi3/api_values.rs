//! The exported FMI 3.0 get and set functions of the types this FMU has: Float64 (Real
//! variables and the independent variable `time`), Int32 (Integer), Int64 (the
//! Enumeration) and Boolean (String: `api_strings`). Each is the slave's generic get/set of
//! the table.

#![allow(non_snake_case, unsafe_code, clippy::too_many_arguments)]

use super::*;
use crate::cosim::values::Scalar;
use crate::fmi::adapter::Adapter;
use crate::variables::{self, VarType};

/// Checks that `nValues` matches `nValueReferences` (every variable here is a scalar).
pub(super) fn scalars(inst: &mut Instance3, func: &str, nvr: usize, nvalues: usize) -> FmiResult {
    if nvr == nvalues {
        Ok(())
    } else {
        inst.fail(format_args!(
            "{func}: nValues = {nvalues} but nValueReferences = {nvr} (all variables are scalars)"
        ))
    }
}

/// Refuses an Enumeration through Int32 and anything else through Int64.
fn check_enumerations(inst: &mut Instance3, func: &str, vrs: &[u32], want: bool) -> FmiResult {
    for &vr in vrs {
        if let Some(v) = variables::by_vr(vr) {
            if v.var_type() == VarType::Integer && v.enumeration.is_some() != want {
                let (is, use_) = if want {
                    ("an Int32", "fmi3GetInt32/fmi3SetInt32")
                } else {
                    ("an Enumeration", "fmi3GetInt64/fmi3SetInt64")
                };
                return inst.fail(format_args!("{func}: `{}` is {is}: use {use_}", v.name));
            }
        }
    }
    Ok(())
}

/// How one FMI 3.0 numeric type maps onto a table type `S`: the functions' names, whether
/// it carries the Enumerations (`Some(true)`), the other integers (`Some(false)`) or
/// neither, the conversions both ways (`None`: out of the table type's range) and, for
/// Float64, the independent variable `time`.
struct Typed<S, T> {
    get: &'static str,
    set: &'static str,
    enums: Option<bool>,
    to_c: fn(S) -> T,
    from_c: fn(T) -> Option<S>,
    time: Option<fn(f64) -> T>,
}

const FLOAT64: Typed<f64, fmi3Float64> = Typed {
    get: "fmi3GetFloat64",
    set: "fmi3SetFloat64",
    enums: None,
    to_c: |x| x,
    from_c: Some,
    time: Some(|t| t),
};
const INT32: Typed<i32, fmi3Int32> = Typed {
    get: "fmi3GetInt32",
    set: "fmi3SetInt32",
    enums: Some(false),
    to_c: |x| x,
    from_c: Some,
    time: None,
};
const INT64: Typed<i32, fmi3Int64> = Typed {
    get: "fmi3GetInt64",
    set: "fmi3SetInt64",
    enums: Some(true),
    to_c: i64::from,
    from_c: |x| i32::try_from(x).ok(),
    time: None,
};
const BOOLEAN: Typed<bool, fmi3Boolean> = Typed {
    get: "fmi3GetBoolean",
    set: "fmi3SetBoolean",
    enums: None,
    to_c: |x| x as u8,
    from_c: |x| Some(x != 0),
    time: None,
};

/// The body of every numeric get: checks, then the table's values converted (`time` one
/// by one where it is asked for).
unsafe fn get<S: Scalar, T>(
    c: fmi3Instance,
    ty: &Typed<S, T>,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    nvalues: usize,
) -> fmi3Status {
    let func = ty.get;
    guard(c, func, mask3::GET, |inst| {
        scalars(inst, func, nvr, nvalues)?;
        let vrs = slice(inst, func, "valueReferences", vr, nvr)?;
        let out = slice_mut(inst, func, "values", value, nvr)?;
        if let Some(want) = ty.enums {
            check_enumerations(inst, func, vrs, want)?;
        }
        match ty.time {
            Some(time) if vrs.contains(&TIME_VR) => {
                for (vr, o) in vrs.iter().zip(out.iter_mut()) {
                    if *vr == TIME_VR {
                        *o = time(inst.core.slave.time());
                    } else {
                        let r = inst
                            .core
                            .slave
                            .get::<S>(std::slice::from_ref(vr), |_, x| *o = (ty.to_c)(x));
                        inst.check(func, r)?;
                    }
                }
                Ok(())
            }
            _ => {
                let r = inst.core.slave.get::<S>(vrs, |i, x| out[i] = (ty.to_c)(x));
                inst.check(func, r)
            }
        }
    })
}

/// The body of every numeric set: checks, conversions (all or nothing), then the table.
unsafe fn set<S: Scalar, T: Copy>(
    c: fmi3Instance,
    ty: &Typed<S, T>,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T,
    nvalues: usize,
) -> fmi3Status {
    let func = ty.set;
    guard(c, func, mask3::SET, |inst| {
        scalars(inst, func, nvr, nvalues)?;
        let vrs = slice(inst, func, "valueReferences", vr, nvr)?;
        let values = slice(inst, func, "values", value, nvr)?;
        if let Some(want) = ty.enums {
            check_enumerations(inst, func, vrs, want)?;
        }
        // Every value converts, or nothing is set; then each is converted again as the
        // slave takes it (no copy of the values: a set allocates nothing).
        for (&x, &r) in values.iter().zip(vrs) {
            if (ty.from_c)(x).is_none() {
                return inst.fail(format_args!("{func}: value for {r} out of range"));
            }
        }
        let r = inst
            .core
            .slave
            .set::<S>(vrs, |i| (ty.from_c)(values[i]).expect("converted above"));
        inst.check(func, r)
    })
}

/// Reads Float64 variables (Real parameters, inputs and outputs; `time`).
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    get(
        instance,
        &FLOAT64,
        valueReferences,
        nValueReferences,
        values,
        nValues,
    )
}

/// Reads Int32 variables.
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    get(
        instance,
        &INT32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
    )
}

/// Reads Int64 variables: the Enumeration `bit.profile`.
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    get(
        instance,
        &INT64,
        valueReferences,
        nValueReferences,
        values,
        nValues,
    )
}

/// Reads Boolean variables.
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    get(
        instance,
        &BOOLEAN,
        valueReferences,
        nValueReferences,
        values,
        nValues,
    )
}

/// Sets Float64 parameters (before initialization ends) and inputs.
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    set(
        instance,
        &FLOAT64,
        valueReferences,
        nValueReferences,
        values,
        nValues,
    )
}

/// Sets Int32 parameters (before initialization ends).
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    set(
        instance,
        &INT32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
    )
}

/// Sets the Enumeration `bit.profile` (before initialization ends).
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    set(
        instance,
        &INT64,
        valueReferences,
        nValueReferences,
        values,
        nValues,
    )
}

/// Sets Boolean parameters (before initialization ends).
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    set(
        instance,
        &BOOLEAN,
        valueReferences,
        nValueReferences,
        values,
        nValues,
    )
}
