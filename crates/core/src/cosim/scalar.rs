//! The value types of the slave's generic get and set ([`Scalar`]): how each finds the
//! variable of a value reference, reads it, checks a value for it and writes it. Real goes
//! through the compiler-built slots of [`crate::variables::real_slot`] (a rig reads and
//! writes Reals every cycle: a load and a branch per value); Integer and Boolean through
//! the table's row. A refused fast check falls back to the full one, which names the
//! reason.

use super::error::{bad, SlaveError, SlaveResult};
use super::values::lookup;
use super::{Mode, Slave};
use crate::outputs::Outputs;
use crate::variables::{
    input_range_contains, real_output, real_slot, Access, RealSlot, VarType, VARIABLES,
};

/// A value type of the get/set functions: Real (`f64`), Integer (`i32`), Boolean (`bool`).
/// Each takes a value reference and finds its variable itself: Real through the
/// compiler-built [`RealSlot`]s (a rig reads and writes Reals every cycle), the others
/// through the table's row.
pub trait Scalar: Copy + std::fmt::Display {
    /// The table type it reads and writes.
    const TYPE: VarType;
    /// The getter of the output of this type behind `vr`, if it is one (what a rig reads
    /// every cycle; None, the default, where only [`Scalar::read`] knows the way).
    fn output_getter(_vr: u32) -> Option<fn(&Outputs) -> Self> {
        None
    }
    /// Reads the variable behind `vr` (`outputs` gives the outputs; present whenever the
    /// variable is one); refused if no variable of this type has `vr`.
    fn read(slave: &Slave, vr: u32, outputs: Option<&Outputs>) -> SlaveResult<Self>;
    /// Checks, before anything is written, that `x` may be written to `vr` now: a
    /// variable of this type, settable in the slave's mode, and a valid value.
    fn check(slave: &Slave, vr: u32, x: Self) -> SlaveResult;
    /// Writes a checked value.
    fn write(slave: &mut Slave, vr: u32, x: Self) -> SlaveResult;
}

impl Scalar for f64 {
    const TYPE: VarType = VarType::Real;
    #[inline]
    fn output_getter(vr: u32) -> Option<fn(&Outputs) -> f64> {
        real_output(vr)
    }
    /// An output through its getter alone ([`real_output`]: a load, a test and a call;
    /// what a rig reads every cycle); the rest out of line.
    #[inline]
    fn read(slave: &Slave, vr: u32, outputs: Option<&Outputs>) -> SlaveResult<f64> {
        if let (Some(get), Some(outputs)) = (real_output(vr), outputs) {
            return Ok(get(outputs));
        }
        read_real(slave, real_slot(vr), vr, outputs)
    }
    /// The rules of [`check_real`], with the common case (a valid value for an input or
    /// a parameter that is settable now) decided from the slot alone.
    #[inline]
    fn check(slave: &Slave, vr: u32, x: f64) -> SlaveResult {
        let fine = match real_slot(vr) {
            RealSlot::Input { id, .. } => {
                matches!(
                    slave.mode,
                    Mode::Instantiated | Mode::Initialization | Mode::Stepping
                ) && x.is_finite()
                    && input_range_contains(id, x)
            }
            RealSlot::Param { .. } => {
                matches!(slave.mode, Mode::Instantiated | Mode::Initialization) && x.is_finite()
            }
            RealSlot::Output { .. } | RealSlot::NotReal => false,
        };
        if fine {
            Ok(())
        } else {
            check_real(slave, vr, x)
        }
    }
    /// An input in line (what a rig writes every cycle: [`Slave::write_input`]); a
    /// parameter out of line.
    #[inline]
    fn write(slave: &mut Slave, vr: u32, x: f64) -> SlaveResult {
        match real_slot(vr) {
            RealSlot::Input { id, .. } => slave.write_input(id, x),
            slot => write_param(slave, slot, x),
        }
    }
}

/// Writes a checked value to the Real parameter of `slot`.
#[inline(never)]
fn write_param(slave: &mut Slave, slot: RealSlot, x: f64) -> SlaveResult {
    match slot {
        RealSlot::Param { row } => match VARIABLES[row as usize].access {
            Access::RealParam(_, set) => set(&mut slave.params, x),
            _ => unreachable!("a Real parameter's row"),
        },
        _ => unreachable!("checked settable"),
    }
    Ok(())
}

/// A Real read through `slot` (the slot of `vr`).
#[inline(never)]
fn read_real(
    slave: &Slave,
    slot: RealSlot,
    vr: u32,
    outputs: Option<&Outputs>,
) -> SlaveResult<f64> {
    match slot {
        RealSlot::Output { get, .. } => Ok(get(outputs.expect(OUTPUTS_READY))),
        RealSlot::Input { id, .. } => Ok(slave.inputs[id as usize].signal().at(slave.sim_time())),
        RealSlot::Param { row } => match VARIABLES[row as usize].access {
            Access::RealParam(get, _) => Ok(get(&slave.params)),
            _ => unreachable!("a Real parameter's row"),
        },
        RealSlot::NotReal => Err(refusal(vr, VarType::Real)),
    }
}

/// The full check of a Real set, with the reason of a refusal: a Real variable,
/// settable now ([`Slave::check_settable`]), finite, and for an input inside its range
/// (parameters are checked when initialization ends, with the relations between them).
#[cold]
fn check_real(slave: &Slave, vr: u32, x: f64) -> SlaveResult {
    let v = lookup(vr, VarType::Real)?;
    slave.check_settable(v)?;
    if !x.is_finite() {
        return Err(bad(format!("`{}` = {x}: must be finite", v.name)));
    }
    // Inputs are checked now (their range is part of the interface).
    if matches!(v.access, Access::Input(..)) && !v.range.contains(x) {
        return Err(bad(format!(
            "`{}` = {}: {}",
            v.name,
            crate::numbers::G(x),
            v.range.rule()
        )));
    }
    Ok(())
}

/// Why no variable of type `ty` has `vr`: [`lookup`]'s refusal.
#[cold]
fn refusal(vr: u32, ty: VarType) -> SlaveError {
    match lookup(vr, ty) {
        Err(e) => e,
        Ok(v) => unreachable!("`{}` is of type {ty:?}", v.name),
    }
}

impl Scalar for i32 {
    const TYPE: VarType = VarType::Integer;
    fn read(slave: &Slave, vr: u32, outputs: Option<&Outputs>) -> SlaveResult<i32> {
        match lookup(vr, Self::TYPE)?.access {
            Access::IntParam(get, _) => Ok(get(&slave.params)),
            Access::IntOut(f) => Ok(f(outputs.expect(OUTPUTS_READY))),
            _ => unreachable!("an Integer variable"),
        }
    }
    fn check(slave: &Slave, vr: u32, _: i32) -> SlaveResult {
        slave.check_settable(lookup(vr, Self::TYPE)?)
    }
    fn write(slave: &mut Slave, vr: u32, x: i32) -> SlaveResult {
        if let Access::IntParam(_, set) = lookup(vr, Self::TYPE)?.access {
            set(&mut slave.params, x);
        }
        Ok(())
    }
}

impl Scalar for bool {
    const TYPE: VarType = VarType::Boolean;
    fn read(slave: &Slave, vr: u32, outputs: Option<&Outputs>) -> SlaveResult<bool> {
        match lookup(vr, Self::TYPE)?.access {
            Access::BoolParam(get, _) => Ok(get(&slave.params)),
            Access::BoolOut(f) => Ok(f(outputs.expect(OUTPUTS_READY))),
            _ => unreachable!("a Boolean variable"),
        }
    }
    fn check(slave: &Slave, vr: u32, _: bool) -> SlaveResult {
        slave.check_settable(lookup(vr, Self::TYPE)?)
    }
    fn write(slave: &mut Slave, vr: u32, x: bool) -> SlaveResult {
        if let Access::BoolParam(_, set) = lookup(vr, Self::TYPE)?.access {
            set(&mut slave.params, x);
        }
        Ok(())
    }
}

/// [`Slave::get`] hands the outputs to every read of an output.
const OUTPUTS_READY: &str = "get prepares the outputs before reading an output";
