//! Get and set by value reference, one generic pair driven by the variable table: a
//! [`Scalar`] type says which table accesses it reads and writes; the table row says the
//! rest (causality, whether settable now, the value's checks).
//!
//! A set checks every value reference and value first, then applies them all: a refused
//! set leaves the slave unchanged. Parameters are settable only before initialization
//! ends; inputs at any time before termination; outputs never.

use super::error::{bad, SlaveError, SlaveResult};
use super::{Mode, Slave};
use crate::outputs::Outputs;
use crate::variables::{self, Access, VarType, Variable};

pub use super::scalar::Scalar;

/// The variable behind `vr` (the table's value-reference index), if it is of type `ty`.
pub fn lookup(vr: u32, ty: VarType) -> SlaveResult<&'static Variable> {
    match variables::by_vr(vr) {
        Some(v) if v.var_type() == ty => Ok(v),
        Some(v) => Err(SlaveError::WrongType {
            vr,
            name: v.name,
            actual: v.var_type(),
            asked: ty,
        }),
        None => Err(SlaveError::UnknownReference(vr)),
    }
}

fn is_output(v: &Variable) -> bool {
    matches!(
        v.access,
        Access::RealOut(..) | Access::IntOut(..) | Access::BoolOut(..)
    )
}

impl Slave {
    /// Whether `v` may be set now.
    pub(super) fn check_settable(&self, v: &Variable) -> SlaveResult {
        if is_output(v) {
            return Err(SlaveError::NotSettable {
                name: v.name,
                why: "is an output and cannot be set".into(),
            });
        }
        let ok = match v.access {
            Access::Input(..) => matches!(
                self.mode,
                Mode::Instantiated | Mode::Initialization | Mode::Stepping
            ),
            _ => matches!(self.mode, Mode::Instantiated | Mode::Initialization),
        };
        if ok {
            Ok(())
        } else {
            Err(SlaveError::NotSettable {
                name: v.name,
                why: format!(
                    "is fixed and cannot be set in state {} (only before initialization ends)",
                    super::mode_name(self.mode)
                ),
            })
        }
    }

    /// Reads `vrs` and hands each value to `put(index, value)`; an unknown reference or
    /// one of another type stops it with an error (the values handed so far are then
    /// undefined, as FMI has them). The outputs are borrowed once for the call, never
    /// copied per value; before initialization ends they are the preview's, built first if
    /// an output is asked for.
    pub fn get<T: Scalar>(&mut self, vrs: &[u32], mut put: impl FnMut(usize, T)) -> SlaveResult {
        if self.sim.is_none() {
            let mut any_output = false;
            for &vr in vrs {
                any_output |= is_output(lookup(vr, T::TYPE)?);
            }
            if any_output {
                self.prepare_outputs()?;
            }
        }
        let slave = &*self;
        let outputs = slave.current_outputs();
        // A rig reads outputs: while every reference is one, a getter call each, in a
        // loop that carries nothing for the other kinds or for an error (which would
        // cost it registers, spilled around every call); the first other reference
        // hands the rest to the general loop.
        if let Some(o) = outputs {
            for (i, &vr) in vrs.iter().enumerate() {
                match T::output_getter(vr) {
                    Some(get) => put(i, get(o)),
                    None => return slave.get_each(vrs, i, put),
                }
            }
            return Ok(());
        }
        slave.get_each(vrs, 0, put)
    }

    /// [`Slave::get`]'s general loop, from `vrs[first]` on.
    #[inline(never)]
    fn get_each<T: Scalar>(
        &self,
        vrs: &[u32],
        first: usize,
        mut put: impl FnMut(usize, T),
    ) -> SlaveResult {
        let outputs = self.current_outputs();
        for (i, &vr) in vrs.iter().enumerate().skip(first) {
            put(i, T::read(self, vr, outputs)?);
        }
        Ok(())
    }

    /// Makes [`Slave::current_outputs`] available: before initialization ends, builds
    /// the preview (the simulation exit initialization would build) unless it is current.
    pub(crate) fn prepare_outputs(&mut self) -> SlaveResult {
        if self.sim.is_none() && self.preview.is_none() {
            let sim = self.build().map_err(|e| {
                bad(format!(
                    "outputs are not available before initialization: {}",
                    super::error::fmi_words(&e)
                ))
            })?;
            self.preview = Some(sim);
        }
        Ok(())
    }

    /// The outputs now, by reference: of the simulation, else of the preview (once
    /// [`Slave::prepare_outputs`] has built it).
    pub(crate) fn current_outputs(&self) -> Option<&Outputs> {
        self.sim
            .as_ref()
            .or(self.preview.as_ref())
            .map(|s| s.outputs())
    }

    /// Sets `vrs[i]` to `value(i)`: all or nothing.
    pub fn set<T: Scalar>(&mut self, vrs: &[u32], value: impl Fn(usize) -> T) -> SlaveResult {
        for (i, &vr) in vrs.iter().enumerate() {
            T::check(self, vr, value(i))?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            T::write(self, vr, value(i))?;
        }
        self.invalidate_preview();
        Ok(())
    }

    /// A String parameter.
    pub fn get_string(&self, vr: u32) -> SlaveResult<&str> {
        let v = lookup(vr, VarType::String)?;
        let Access::StringParam(get, _) = v.access else {
            unreachable!("a String variable")
        };
        Ok(get(&self.params))
    }

    /// Sets String parameters; `None` for a value that is not a string (NULL or not
    /// UTF-8). A non-empty `formation` must at least be a JSON object, a `well.survey` an
    /// array; the model validates
    /// the rest when initialization ends.
    pub fn set_strings(&mut self, vrs: &[u32], values: &[Option<&str>]) -> SlaveResult {
        for (vr, s) in vrs.iter().zip(values) {
            let v = lookup(*vr, VarType::String)?;
            self.check_settable(v)?;
            let Some(s) = s else {
                return Err(bad(format!("value of `{}` is NULL or not UTF-8", v.name)));
            };
            // Capped before anything reads it: a document is at most a scenario file's size.
            crate::limits::check_document(v.name, s).map_err(SlaveError::Model)?;
            if v.name == "well.survey" && !s.trim().is_empty() {
                if !matches!(crate::json::parse(s), Ok(serde_json::Value::Array(_))) {
                    return Err(bad(
                        "`well.survey` must be empty or a JSON array like [[md, inclination, azimuth], ...]",
                    ));
                }
            }
            if v.name == "formation" && !s.trim().is_empty() {
                match crate::json::parse(s) {
                    Ok(serde_json::Value::Object(_)) => {}
                    Ok(_) => {
                        return Err(bad(
                            "`formation` must be empty or a JSON object like {\"layers\": [...]}",
                        ))
                    }
                    Err(e) => {
                        return Err(bad(format!(
                            "`formation` is not valid JSON (line {} column {}): {e}",
                            e.line(),
                            e.column()
                        )))
                    }
                }
            }
        }
        for (vr, s) in vrs.iter().zip(values) {
            if let (Ok(v), Some(s)) = (lookup(*vr, VarType::String), s) {
                if let Access::StringParam(_, set) = v.access {
                    set(&mut self.params, s.to_string());
                }
            }
        }
        self.invalidate_preview();
        Ok(())
    }

    /// First derivatives of inputs (order 1 only), from the current time on.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> SlaveResult {
        for ((vr, order), x) in vrs.iter().zip(orders).zip(values) {
            let v = lookup(*vr, VarType::Real)?;
            if !matches!(v.access, Access::Input(..)) {
                return Err(bad(format!("`{}` is not an input", v.name)));
            }
            self.check_settable(v)?;
            if *order != 1 {
                return Err(bad(format!(
                    "`{}`: derivative order {order} is not supported (only 1)",
                    v.name
                )));
            }
            if !x.is_finite() {
                return Err(bad(format!(
                    "derivative of `{}` = {x}: must be finite",
                    v.name
                )));
            }
        }
        let now = self.sim_time();
        for (vr, x) in vrs.iter().zip(values) {
            let Some(Access::Input(id, _)) = variables::by_vr(*vr).map(|v| v.access) else {
                unreachable!("checked above")
            };
            self.inputs[id as usize].set_slope(now, *x);
            self.apply_input(id)?;
        }
        self.invalidate_preview();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::VARIABLES;

    /// Every value reference of the table finds its own row, with its own type; asked as
    /// another type it is refused naming both; a reference no row has is refused.
    #[test]
    fn every_reference_maps_to_its_row_and_unknown_ones_are_refused() {
        let types = [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ];
        for v in VARIABLES {
            let found = lookup(v.vr, v.var_type()).expect("its own type");
            assert!(std::ptr::eq(found, v), "{}", v.name);
            for ty in types.into_iter().filter(|&t| t != v.var_type()) {
                match lookup(v.vr, ty) {
                    Err(SlaveError::WrongType { vr, asked, .. }) => {
                        assert_eq!((vr, asked), (v.vr, ty))
                    }
                    other => panic!("{} as {ty:?}: {:?}", v.name, other.map(|v| v.name)),
                }
            }
        }
        let known: Vec<u32> = VARIABLES.iter().map(|v| v.vr).collect();
        for vr in (0..1000).chain([u32::MAX]).filter(|vr| !known.contains(vr)) {
            for ty in types {
                assert!(
                    matches!(lookup(vr, ty), Err(SlaveError::UnknownReference(r)) if r == vr),
                    "vr {vr}"
                );
            }
        }
    }

    /// A get of every Real output at once gives the outputs' own values, in the asked
    /// order; one unknown reference among them fails the get, after the values before it.
    #[test]
    fn get_reads_the_outputs_and_refuses_an_unknown_reference_first() {
        let mut slave = Slave::new();
        slave.enter_initialization().unwrap();
        slave.exit_initialization().unwrap();
        slave.do_step(0.0, 0.05).unwrap();
        let outputs = slave.outputs().unwrap();
        let reals: Vec<&Variable> = VARIABLES
            .iter()
            .filter(|v| is_output(v) && v.var_type() == VarType::Real)
            .rev()
            .collect();
        let vrs: Vec<u32> = reals.iter().map(|v| v.vr).collect();
        let mut got = vec![f64::NAN; vrs.len()];
        slave.get::<f64>(&vrs, |i, x| got[i] = x).unwrap();
        for (v, x) in reals.iter().zip(&got) {
            let Access::RealOut(f) = v.access else {
                unreachable!()
            };
            assert_eq!(x.to_bits(), f(&outputs).to_bits(), "{}", v.name);
        }
        let mut with_unknown = vrs.clone();
        with_unknown.insert(3, 9_999);
        let mut written = 0;
        let r = slave.get::<f64>(&with_unknown, |_, _| written += 1);
        assert!(matches!(r, Err(SlaveError::UnknownReference(9_999))));
        assert_eq!(written, 3);
        // Before initialization ends the outputs are the preview's, built on demand.
        let mut fresh = Slave::new();
        let mut rop = f64::NAN;
        fresh.get::<f64>(&[201], |_, x| rop = x).unwrap();
        assert!(rop > 0.0, "the stationary ROP of the preview: {rop}");
    }

    /// A set of both inputs while stepping passes each as the line the slot holds (value
    /// from now on, slope 0), over a line in place and over a table (a restored state's)
    /// the general way; a refused set (out of range, NaN) changes neither input.
    #[test]
    fn setting_inputs_passes_their_lines_over_lines_and_tables() {
        use crate::inputs::InputSignal;
        let mut slave = Slave::new();
        slave.enter_initialization().unwrap();
        slave.exit_initialization().unwrap();
        let t = slave.do_step(0.0, 0.01).unwrap().time;
        let sim = slave.sim.as_mut().unwrap();
        sim.set_topdrive_speed(InputSignal::Table(vec![(0.0, 1.0), (1.0, 2.0)]))
            .unwrap();
        slave.set::<f64>(&[0, 1], |i| [300e3, 5.0][i]).unwrap();
        let sim = slave.simulation().unwrap();
        let now = sim.time();
        for (signal, x) in [(sim.hookload(), 300e3), (sim.topdrive_speed(), 5.0)] {
            match signal {
                InputSignal::Linear { value, slope, from } => {
                    assert_eq!((*value, *slope, *from), (x, 0.0, now))
                }
                other => panic!("not a line: {other:?}"),
            }
        }
        for bad in [2e8, f64::NAN] {
            assert!(slave.set::<f64>(&[1, 0], |i| [4.0, bad][i]).is_err());
            let sim = slave.simulation().unwrap();
            assert_eq!(
                (sim.hookload().at(t), sim.topdrive_speed().at(t)),
                (300e3, 5.0)
            );
        }
    }
}
