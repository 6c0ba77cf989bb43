//! Directional derivatives (`fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`):
//! `sensitivity = J seed`, `J` the partial derivatives of the unknowns with respect to
//! the knowns at the current communication point (FMI 2.0 2.1.9, FMI 3.0 2.2.11): in step
//! mode the unknowns are the Real outputs and the knowns the inputs, the state held, as
//! the standards define it for Co-Simulation (the derivative of the output function, not
//! of the step). The nonzero partial derivatives are the constants of
//! [`crate::outputs::Feedthrough`], declared per output in the variable table; every other
//! output does not depend directly on an input (`docs/cosimulation.md`).
//!
//! In initialization the initial unknowns are the outputs of the stationary drilling state
//! the simulation will start from (the preview), which depends on the inputs and the Real
//! parameters through its solve: their partial derivatives are the central differences of
//! that solve, rebuilt at each known `v +- dv` (`dv = 1e-6 max(|v|, 1e-3)`; one-sided where
//! a side is refused, at a bound of the known's range). The stationary state is smooth in
//! them but at the depth-of-cut limit's onset and where the tool leaves a stop: there the
//! difference is the mean of the two one-sided slopes.

use super::error::{bad, SlaveResult};
use super::inputs;
use super::values::lookup;
use super::{mode_name, Mode, Slave};
use crate::outputs::Outputs;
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

/// `seed[j]`, the seed of known `v`, must be finite.
fn finite_seed(j: usize, s: f64, v: &Variable) -> SlaveResult {
    if s.is_finite() {
        Ok(())
    } else {
        Err(bad(format!(
            "seed[{j}] = {s} (for known `{}`) must be finite",
            v.name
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
        if self.mode == Mode::Initialization {
            return self.initial_derivative(unknowns, knowns, seed, sensitivity);
        }
        let Some(sim) = (match self.mode {
            Mode::Stepping | Mode::Terminated | Mode::Error => self.sim.as_ref(),
            _ => None,
        }) else {
            return Err(bad(format!(
                "not provided in state {}: the unknowns are defined from initialization on",
                mode_name(self.mode)
            )));
        };
        debug_assert!(seed.len() == knowns.len() && sensitivity.len() == unknowns.len());
        let mut inputs = Vec::with_capacity(knowns.len());
        for (j, (&vr, &s)) in knowns.iter().zip(seed).enumerate() {
            let id = known(vr)?;
            finite_seed(j, s, lookup(vr, VarType::Real)?)?;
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

    /// [`Slave::directional_derivative`] in initialization: central differences of the
    /// stationary start (the preview) in each known with a nonzero seed, an input or a Real
    /// parameter. Every reference and seed is checked, and every difference formed, before
    /// anything is written.
    fn initial_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> SlaveResult {
        let mut outputs = Vec::with_capacity(unknowns.len());
        for &vr in unknowns {
            let Access::RealOut(get) = unknown(vr)?.access else {
                unreachable!("a Real output")
            };
            outputs.push(get);
        }
        let mut columns = Vec::with_capacity(knowns.len());
        for (j, (&vr, &s)) in knowns.iter().zip(seed).enumerate() {
            let v = lookup(vr, VarType::Real)?;
            if !matches!(v.access, Access::Input(..) | Access::RealParam(..)) {
                return Err(bad(format!(
                    "known value reference {vr} (`{}`) is {}: in initialization the knowns are the inputs and the Real parameters",
                    v.name,
                    causality_name(v)
                )));
            }
            finite_seed(j, s, v)?;
            columns.push(v);
        }
        let mut result = vec![0.0; unknowns.len()];
        for (v, &s) in columns.into_iter().zip(seed) {
            if s == 0.0 {
                continue;
            }
            let column = self.initial_column(v, &outputs)?;
            for (r, d) in result.iter_mut().zip(column) {
                *r += d * s;
            }
        }
        sensitivity.copy_from_slice(&result);
        Ok(())
    }

    /// The partial derivatives of `outputs` of the stationary start with respect to the
    /// known `v`, by central differences (one-sided where one side is refused).
    fn initial_column(
        &self,
        v: &Variable,
        outputs: &[fn(&Outputs) -> f64],
    ) -> SlaveResult<Vec<f64>> {
        let now = self.value_of(v);
        let dv = 1e-6 * now.abs().max(1e-3);
        let at = |x: f64| -> Option<Vec<f64>> {
            let sim = self.build_with(v, x)?;
            Some(outputs.iter().map(|get| get(sim.outputs())).collect())
        };
        let (plus, minus) = (at(now + dv), at(now - dv));
        let (hi, lo, width) = match (plus, minus) {
            (Some(p), Some(m)) => (p, m, 2.0 * dv),
            (Some(p), None) => (p, at(now).ok_or_else(|| self.refused_at(v, now))?, dv),
            (None, Some(m)) => (at(now).ok_or_else(|| self.refused_at(v, now))?, m, dv),
            (None, None) => return Err(self.refused_at(v, now)),
        };
        Ok(hi.iter().zip(&lo).map(|(a, b)| (a - b) / width).collect())
    }

    fn refused_at(&self, v: &Variable, x: f64) -> super::error::SlaveError {
        bad(format!(
            "the stationary start cannot be formed near `{}` = {}: no derivative with respect to it",
            v.name,
            crate::numbers::G(x)
        ))
    }

    /// The current value of a Real input (at the start) or parameter.
    fn value_of(&self, v: &Variable) -> f64 {
        match v.access {
            Access::Input(id, _) => inputs::slot(&self.inputs, id).signal().at(0.0),
            Access::RealParam(get, _) => get(&self.params),
            _ => unreachable!("checked to be an input or a Real parameter"),
        }
    }

    /// The simulation initialization would build with the known `v` at `x` (`None` where
    /// it refuses `x`: outside an input's range, or a parameter the model refuses).
    fn build_with(&self, v: &Variable, x: f64) -> Option<crate::Simulation> {
        let (mut params, mut inputs) = (self.params.clone(), self.inputs);
        match v.access {
            Access::Input(id, _) => {
                if !v.range.contains(x) {
                    return None;
                }
                // The line moved so that it passes through `x` at the start.
                let slot = &mut inputs[id as usize];
                slot.value += x - slot.signal().at(0.0);
            }
            Access::RealParam(_, set) => set(&mut params, x),
            _ => unreachable!("checked to be an input or a Real parameter"),
        }
        Slave::build_from(params, &inputs).ok()
    }
}
