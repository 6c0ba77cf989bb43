//! The exported FMI 3.0 String get and set (the String parameters): text through the
//! slave's table, the returned strings held by the instance until the next get.

#![allow(non_snake_case, unsafe_code)]

use super::super::text;
use super::api_values::scalars;
use super::*;
use crate::fmi::adapter::Adapter;

/// Reads String parameters; the strings stay valid until the next `fmi3GetString`.
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetString";
    guard(instance, F, mask3::GET, |inst| {
        scalars(inst, F, nValueReferences, nValues)?;
        let vrs = slice(
            inst,
            F,
            "valueReferences",
            valueReferences,
            nValueReferences,
        )?;
        let out = slice_mut(inst, F, "values", values, nValueReferences)?;
        let r = inst.core.get_strings(vrs, out);
        inst.check(F, r)
    })
}

/// Sets String parameters (before initialization ends).
///
/// # Safety
/// FMI calling rules: the arrays hold their counts.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetString";
    guard(instance, F, mask3::SET, |inst| {
        scalars(inst, F, nValueReferences, nValues)?;
        let vrs = slice(
            inst,
            F,
            "valueReferences",
            valueReferences,
            nValueReferences,
        )?;
        let values = slice(inst, F, "values", values, nValueReferences)?;
        let texts: Vec<Option<&str>> = values.iter().map(|s| text(*s)).collect();
        let r = inst.core.slave.set_strings(vrs, &texts);
        inst.check(F, r)
    })
}
