//! Directional derivatives (`fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`):
//! `sensitivity = J seed`, `J` the partial derivatives of the unknowns with respect to
//! the knowns at the current communication point (FMI 2.0 2.1.9, FMI 3.0 2.2.11): in step
//! mode the unknowns are the Real outputs and the knowns the inputs, the state held, as
//! the standards define it for Co-Simulation (the derivative of the output function, not
//! of the step). The nonzero partial derivatives are the constants of
//! [`crate::outputs::Feedthrough`], declared per output in the variable table; every other
//! output does not depend directly on an input (`docs/cosimulation.md`).
//!
//! In initialization the initial unknowns are the stationary drilling state, which
//! depends on the inputs and parameters through its solve: those derivatives are not
//! provided, and a call is refused saying so.

use super::error::{bad, SlaveResult};
use super::values::lookup;
use super::{mode_name, Mode, Slave};
use crate::variables::{Access, Causality, InputId, VarType, Variable};

/// The input behind known `vr` (a Real input), or why it cannot be one.
fn known(vr: u32) -> SlaveResult<InputId> {
    let v = lookup(vr, VarType::Real)?;
    match v.access {
        Access::Input(id, _) => Ok(id),
        _ => Err(bad(format!(
            "known value reference {vr} (`{}`) is {}, not an input: in this mode the knowns are the inputs",
            v.name,
            causality_name(v)
        ))),
    }
}

/// The output behind unknown `vr` (a Real output), or why it cannot be one.
fn unknown(vr: u32) -> SlaveResult<&'static Variable> {
    let v = lookup(vr, VarType::Real)?;
    if v.causality() == Causality::Output {
        Ok(v)
    } else {
        Err(bad(format!(
            "unknown value reference {vr} (`{}`) is {}, not an output: in this mode the unknowns are the Real outputs",
            v.name,
            causality_name(v)
        )))
    }
}

/// The variable's causality with its article, for messages.
fn causality_name(v: &Variable) -> &'static str {
    match v.causality() {
        Causality::Parameter => "a parameter",
        Causality::Input => "an input",
        Causality::Output => "an output",
    }
}

impl Slave {
    /// `sensitivity[i] = sum_j d unknowns[i] / d knowns[j] * seed[j]` at the current
    /// communication point. The references and seeds are checked before anything is
    /// written: an unknown reference, an unknown that is not a Real output, a known that
    /// is not an input, a non-finite seed or (before initialization ends) the mode is
    /// refused, naming it.
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> SlaveResult {
        let Some(sim) = (match self.mode {
            Mode::Stepping | Mode::Terminated | Mode::Error => self.sim.as_ref(),
            _ => None,
        }) else {
            return Err(bad(format!(
                "not provided in state {}: there the unknowns are the stationary start, whose derivatives are not provided (call it after initialization)",
                mode_name(self.mode)
            )));
        };
        debug_assert!(seed.len() == knowns.len() && sensitivity.len() == unknowns.len());
        let mut inputs = Vec::with_capacity(knowns.len());
        for (j, (&vr, &s)) in knowns.iter().zip(seed).enumerate() {
            let id = known(vr)?;
            if !s.is_finite() {
                return Err(bad(format!(
                    "seed[{j}] = {s} (for known `{}`) must be finite",
                    lookup(vr, VarType::Real)?.name
                )));
            }
            inputs.push(id);
        }
        let mut outputs = Vec::with_capacity(unknowns.len());
        for &vr in unknowns {
            outputs.push(unknown(vr)?);
        }
        let f = sim.feedthrough();
        for (out, v) in sensitivity.iter_mut().zip(outputs) {
            *out = inputs
                .iter()
                .zip(seed)
                .map(|(&id, &s)| v.partial(id, &f) * s)
                .sum();
        }
        Ok(())
    }
}
