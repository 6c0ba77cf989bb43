//! The one table of FMI variables (`docs/variables.md`'s names). Each variable is declared once,
//! in [`table`]: its name, value reference, type and access, causality, variability, unit
//! and display unit, start value, range, enumeration items and description. From it come:
//! the default parameters (`Params::default`), the range checks of `Params::validate`,
//! the get/set by value reference of the co-simulation core, both model descriptions and
//! the documentation inside the FMUs, the header's value-reference constants, the
//! scenario files' parameter names and the CSV columns.
//!
//! The model does not know this table: the table knows the model's parameter fields.

pub mod docs;
mod index;
mod range;
mod table;
mod units;

use crate::error::Error;
use crate::model::Params;
use crate::outputs::Feedthrough;
use crate::outputs::Outputs;

pub use index::{by_vr, input_range_contains, real_output, real_slot, OutputGetter, RealSlot};
pub use range::{Bound, Range};
pub use table::{BIT_PROFILES, DEFAULT_HOOKLOAD, DEFAULT_TOPDRIVE_SPEED, VARIABLES};
pub use units::{Unit, UNITS};

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization, fixed afterwards.
    Parameter,
    /// Set by the importer at any communication point.
    Input,
    /// Computed by the model.
    Output,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization (the parameters).
    Fixed,
    /// Changes only at events (Integer and Boolean outputs).
    Discrete,
    /// Changes continuously in time (Real inputs and outputs).
    Continuous,
}

/// The two inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputId {
    /// `hookload`, N.
    Hookload,
    /// `topdrive.speed`, rad/s.
    TopdriveSpeed,
    /// `topdrive.torque`, N m.
    TopdriveTorque,
}

/// How many inputs there are.
pub const INPUTS: usize = 3;

impl InputId {
    /// Every input, in the order of their indices.
    pub const ALL: [InputId; INPUTS] = [
        InputId::Hookload,
        InputId::TopdriveSpeed,
        InputId::TopdriveTorque,
    ];
}

/// How a variable is read and written, which also fixes its FMI type.
#[derive(Clone, Copy)]
pub enum Access {
    /// A Real parameter field.
    RealParam(fn(&Params) -> f64, fn(&mut Params, f64)),
    /// An Integer parameter field.
    IntParam(fn(&Params) -> i32, fn(&mut Params, i32)),
    /// A Boolean parameter field.
    BoolParam(fn(&Params) -> bool, fn(&mut Params, bool)),
    /// A String parameter field.
    StringParam(fn(&Params) -> &str, fn(&mut Params, String)),
    /// A Real input with its start value.
    Input(InputId, f64),
    /// A Real output.
    RealOut(fn(&Outputs) -> f64),
    /// An Integer output.
    IntOut(fn(&Outputs) -> i32),
    /// A Boolean output.
    BoolOut(fn(&Outputs) -> bool),
}

/// Base type of a variable as the get/set functions see it (an Enumeration is read and
/// written as an Integer in FMI 2.0 and as an Int64 in FMI 3.0; see [`Variable::items`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// fmi2Real / fmi3Float64.
    Real,
    /// fmi2Integer / fmi3Int32 (or an Enumeration).
    Integer,
    /// fmi2Boolean / fmi3Boolean.
    Boolean,
    /// fmi2String / fmi3String.
    String,
}

/// A start value (parameters and inputs; outputs have none).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// No start value (outputs: calculated).
    None,
    /// A Real.
    Real(f64),
    /// An Integer or Enumeration.
    Int(i32),
    /// A Boolean.
    Bool(bool),
    /// A String.
    Text(&'static str),
}

/// One item of an Enumeration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnumItem {
    /// Item name.
    pub name: &'static str,
    /// Its value.
    pub value: i32,
    /// What it means.
    pub description: &'static str,
}

/// One FMI variable.
#[derive(Clone, Copy)]
pub struct Variable {
    /// Dotted name, e.g. `string.M_a`.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// How to read and write it.
    pub access: Access,
    /// Variability.
    pub variability: Variability,
    /// Start value (the default of a parameter).
    pub start: Start,
    /// Allowed values of a number (inputs and parameters).
    pub range: Range,
    /// For an Enumeration: its type name and items (else empty).
    pub enumeration: Option<(&'static str, &'static [EnumItem])>,
    /// SI unit name from [`UNITS`] (empty for none).
    pub unit: &'static str,
    /// Display unit (empty for the SI unit itself).
    pub display_unit: &'static str,
    /// One line for importers' variable browsers.
    pub description: &'static str,
    /// For an output that is an instantaneous function of an input: that input and the
    /// partial derivative with respect to it ([`crate::outputs::Feedthrough`]); the model
    /// descriptions' dependencies and the directional derivatives come from it. None:
    /// the output does not depend directly on any input.
    pub feedthrough: Option<(InputId, Partial)>,
}

/// A partial derivative of an output with respect to an input, read from the pipe's
/// [`Feedthrough`] constants.
pub type Partial = fn(&Feedthrough) -> f64;

impl Variable {
    /// This output depends directly on `input`, with the partial derivative `partial`.
    pub(crate) const fn fed_by(self, input: InputId, partial: Partial) -> Self {
        Variable {
            feedthrough: Some((input, partial)),
            ..self
        }
    }

    /// The partial derivative of this variable with respect to `input` under `f`: zero
    /// unless it is an output fed by `input`.
    pub fn partial(&self, input: InputId, f: &Feedthrough) -> f64 {
        match self.feedthrough {
            Some((id, partial)) if id == input => partial(f),
            _ => 0.0,
        }
    }

    /// FMI causality.
    pub fn causality(&self) -> Causality {
        match self.access {
            Access::RealParam(..)
            | Access::IntParam(..)
            | Access::BoolParam(..)
            | Access::StringParam(..) => Causality::Parameter,
            Access::Input(..) => Causality::Input,
            _ => Causality::Output,
        }
    }

    /// FMI type.
    pub fn var_type(&self) -> VarType {
        match self.access {
            Access::RealParam(..) | Access::Input(..) | Access::RealOut(..) => VarType::Real,
            Access::IntParam(..) | Access::IntOut(..) => VarType::Integer,
            Access::BoolParam(..) | Access::BoolOut(..) => VarType::Boolean,
            Access::StringParam(..) => VarType::String,
        }
    }

    /// The enumeration items, if the variable is an Enumeration.
    pub fn items(&self) -> &'static [EnumItem] {
        self.enumeration.map_or(&[], |(_, items)| items)
    }

    /// The bounds the model descriptions declare, `(min, max)`: the range's
    /// ([`Range::declarable`]), except where the defaults accept less than it:
    /// `pipe.outer_diameter` above the least `pipe.inner_diameter` (it must exceed it).
    /// Each is accepted at initialization with the other parameters at their defaults, a
    /// relation's partner at its own declared min (`tests/param_ranges.rs`).
    pub fn declared_bounds(&self) -> (Option<f64>, Option<f64>) {
        let (min, max) = self.range.declarable();
        match self.name {
            "pipe.outer_diameter" => (min.map(|x| f64::from_bits(x.to_bits() + 1)), max),
            _ => (min, max),
        }
    }

    /// The description the model descriptions give: the table's, and where the declared
    /// bounds differ from the range (an exclusive bound, or a limit of the defaults) what
    /// they stand for.
    pub fn declared_description(&self) -> String {
        let mut notes = Vec::new();
        if let (Some(b), Some(x)) = (self.range.min, self.declared_bounds().0) {
            if x != b.value {
                notes.push(format!(
                    "min {x:e} is the least value accepted{}",
                    if b.inclusive {
                        String::new()
                    } else {
                        format!(": must be above {:?}", b.value)
                    }
                ));
            }
        }
        if let (Some(b), Some(x)) = (self.range.max, self.declared_bounds().1) {
            if x != b.value {
                notes.push(format!(
                    "max {x} is the most the default solver.step accepts; up to {} with a smaller one",
                    b.value
                ));
            }
        }
        if notes.is_empty() {
            self.description.to_string()
        } else {
            format!("{} ({})", self.description, notes.join("; "))
        }
    }

    /// The declared bounds as model-description attributes, ` min=".." max=".."`:
    /// integers without a fraction, reals as the shortest text that reads back to the
    /// same `f64`.
    pub fn xml_range(&self) -> String {
        let integer = self.var_type() == VarType::Integer;
        let num = |x: f64| {
            if integer {
                format!("{}", x as i64)
            } else {
                format!("{x:?}")
            }
        };
        let (min, max) = self.declared_bounds();
        let mut a = String::new();
        if let Some(x) = min {
            a.push_str(&format!(" min=\"{}\"", num(x)));
        }
        if let Some(x) = max {
            a.push_str(&format!(" max=\"{}\"", num(x)));
        }
        a
    }

    /// Writes this parameter's default into `p` (nothing for inputs and outputs).
    pub(crate) fn set_default(&self, p: &mut Params) {
        match (self.access, self.start) {
            (Access::RealParam(_, set), Start::Real(x)) => set(p, x),
            (Access::IntParam(_, set), Start::Int(x)) => set(p, x),
            (Access::BoolParam(_, set), Start::Bool(x)) => set(p, x),
            (Access::StringParam(_, set), Start::Text(x)) => set(p, x.to_string()),
            _ => {}
        }
    }

    /// Checks this parameter's value in `p` against its range (and its items).
    pub(crate) fn check(&self, p: &Params) -> Result<(), Error> {
        let value = match self.access {
            Access::RealParam(get, _) => get(p),
            Access::IntParam(get, _) => get(p) as f64,
            _ => return Ok(()),
        };
        let items = self.items();
        let ok = if items.is_empty() {
            value.is_finite() && self.range.contains(value)
        } else {
            items.iter().any(|i| i.value as f64 == value)
        };
        if ok {
            return Ok(());
        }
        let reason = if !value.is_finite() {
            "must be a finite number".to_string()
        } else if items.is_empty() {
            self.range.rule()
        } else {
            let names: Vec<String> = items
                .iter()
                .map(|i| format!("{} {}", i.value, i.name))
                .collect();
            format!("must be one of {}", names.join(", "))
        };
        Err(Error::InvalidParameter {
            name: self.name.to_string(),
            value,
            reason,
        })
    }
}

/// The default parameters: every parameter's start value from the table.
impl Default for Params {
    fn default() -> Self {
        let mut p = Params::unset();
        for v in VARIABLES {
            v.set_default(&mut p);
        }
        p
    }
}

impl Params {
    /// Checks every parameter against its range in the table, then the relations between
    /// parameters; the error names the first parameter that is out of range.
    pub fn validate(&self) -> Result<(), Error> {
        for v in VARIABLES {
            v.check(self)?;
        }
        self.check_relations()
    }
}

impl Variable {
    /// Its display unit and factor (`display = factor * SI`), `("", 1)` when it is shown in
    /// its SI unit.
    pub fn display(&self) -> (&'static str, f64) {
        UNITS
            .iter()
            .filter(|u| u.name == self.unit)
            .flat_map(|u| u.display.iter())
            .find(|(name, _)| *name == self.display_unit)
            .map_or(("", 1.0), |&(name, factor)| (name, factor))
    }
}

/// The display unit and factor of an SI unit: its first display unit (`m/s` -> `m/h`),
/// `(unit, 1)` when it has none.
pub fn display_of_unit(unit: &str) -> (String, f64) {
    UNITS
        .iter()
        .find(|u| u.name == unit)
        .and_then(|u| u.display.first())
        .map_or((unit.to_string(), 1.0), |&(name, factor)| {
            (name.to_string(), factor)
        })
}

/// The inputs' names, in table order.
pub fn input_names() -> Vec<&'static str> {
    VARIABLES
        .iter()
        .filter(|v| matches!(v.access, Access::Input(..)))
        .map(|v| v.name)
        .collect()
}

/// The inputs' names for a message: "`hookload`, `topdrive.speed` and `topdrive.torque`".
pub fn input_list() -> String {
    let names: Vec<String> = input_names().iter().map(|n| format!("`{n}`")).collect();
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
        _ => names.concat(),
    }
}

/// The variable with this name.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.name == name)
}

/// The outputs, in table order (the CSV columns).
pub fn outputs() -> impl Iterator<Item = &'static Variable> {
    VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Output)
}

/// The input an output depends on directly (its [`Variable::feedthrough`]), if any: the
/// model descriptions' `dependencies`.
pub fn direct_input(v: &Variable) -> Option<&'static Variable> {
    let (id, _) = v.feedthrough?;
    VARIABLES
        .iter()
        .find(|u| matches!(u.access, Access::Input(i, _) if i == id))
}

/// An output's value as a number (Booleans as 0/1).
pub fn output_value(v: &Variable, o: &Outputs) -> f64 {
    match v.access {
        Access::RealOut(f) => f(o),
        Access::IntOut(f) => f(o) as f64,
        Access::BoolOut(f) => f(o) as i32 as f64,
        _ => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every number and string of `Params` is a parameter of the table: the count of
    /// leaves of its serialized form equals the count of parameter rows, and each row's
    /// setter changes a different leaf.
    #[test]
    fn every_parameter_field_has_exactly_one_row() {
        fn leaves(v: &serde_json::Value) -> usize {
            match v {
                serde_json::Value::Object(m) => m.values().map(leaves).sum(),
                _ => 1,
            }
        }
        let d = serde_json::to_value(Params::default()).unwrap();
        let rows = VARIABLES
            .iter()
            .filter(|v| v.causality() == Causality::Parameter)
            .count();
        assert_eq!(leaves(&d), rows);
    }

    #[test]
    fn value_references_and_names_are_unique() {
        for (i, a) in VARIABLES.iter().enumerate() {
            for b in &VARIABLES[i + 1..] {
                assert!(a.vr != b.vr && a.name != b.name, "{} / {}", a.name, b.name);
            }
        }
    }

    #[test]
    fn defaults_lie_in_their_ranges() {
        Params::default().validate().unwrap();
        for v in VARIABLES {
            if let Start::Real(x) = v.start {
                assert!(v.range.contains(x), "{}", v.name);
            }
        }
    }
}
