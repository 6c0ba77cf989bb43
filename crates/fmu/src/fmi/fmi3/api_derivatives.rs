//! The exported FMI 3.0 `fmi3GetDirectionalDerivative` (`providesDirectionalDerivatives`;
//! the adjoint derivatives are not provided).

#![allow(non_snake_case, unsafe_code)]

use super::*;
use crate::fmi::adapter::Adapter;

/// The directional derivative `sensitivity = J seed` of Float64 outputs with respect to
/// inputs at the current communication point ([`crate::cosim::derivatives`]); in
/// Initialization Mode of the stationary start, with respect to inputs and Real parameters
/// (central differences of its solve). Every
/// variable is a scalar: `nSeed` must be `nKnowns` and `nSensitivity` `nUnknowns`.
///
/// # Safety
/// FMI calling rules: `unknowns` and `sensitivity` hold `nUnknowns` elements, `knowns`
/// and `seed` hold `nKnowns`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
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
    const F: &str = "fmi3GetDirectionalDerivative";
    guard(instance, F, mask3::DERIVATIVES, |inst| {
        if nSeed != nKnowns || nSensitivity != nUnknowns {
            return inst.fail(format_args!(
                "{F}: nSeed = {nSeed} for nKnowns = {nKnowns} and nSensitivity = {nSensitivity} for nUnknowns = {nUnknowns}: all variables are scalars, so each count must equal its partner"
            ));
        }
        let unknowns = slice(inst, F, "unknowns", unknowns, nUnknowns)?;
        let knowns = slice(inst, F, "knowns", knowns, nKnowns)?;
        let seed = slice(inst, F, "seed", seed, nSeed)?;
        let out = slice_mut(inst, F, "sensitivity", sensitivity, nSensitivity)?;
        let r = inst
            .core
            .slave
            .directional_derivative(unknowns, knowns, seed, out);
        inst.check(F, r)
    })
}
