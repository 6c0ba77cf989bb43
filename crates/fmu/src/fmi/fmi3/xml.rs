//! The FMI 3.0 `modelDescription.xml` of `DrillString3.fmu`, from the same variable table
//! as FMI 2.0's, and its instantiation token (a hash of the document without it, as the
//! FMI 2.0 GUID is).

use super::TIME_VR;
use crate::fmi::xml::{
    enumeration_items, esc, hash_guid, log_categories, real, unit_definitions, write_header,
};
use crate::variables::{Causality, Start, VarType, Variability, Variable, VARIABLES};
use std::fmt::Write;
use std::sync::OnceLock;

/// `modelIdentifier`: the binary inside the FMU, `binaries/x86_64-linux/DrillString3.so`.
pub const MODEL_IDENTIFIER: &str = "DrillString3";
/// The FMI 3.0 platform tuple of the binary.
pub const PLATFORM: &str = "x86_64-linux";

/// The instantiation token of this build's FMI 3.0 model description.
pub fn instantiation_token() -> &'static str {
    static TOKEN: OnceLock<String> = OnceLock::new();
    TOKEN.get_or_init(|| hash_guid(generate(None).as_bytes()))
}

/// The complete FMI 3.0 `modelDescription.xml`.
pub fn model_description() -> String {
    generate(Some(instantiation_token()))
}

fn variable(x: &mut String, v: &Variable) {
    let element = match (v.var_type(), v.enumeration) {
        (_, Some(_)) => "Enumeration",
        (VarType::Real, _) => "Float64",
        (VarType::Integer, _) => "Int32",
        (VarType::Boolean, _) => "Boolean",
        (VarType::String, _) => "String",
    };
    let (causality, initial) = match v.causality() {
        Causality::Parameter => ("parameter", Some("exact")),
        Causality::Input => ("input", None),
        Causality::Output => ("output", Some("calculated")),
    };
    let variability = match v.variability {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    };
    let _ = write!(
        x,
        "    <{element} name=\"{}\" valueReference=\"{}\"",
        esc(v.name),
        v.vr
    );
    if !v.description.is_empty() {
        let _ = write!(x, " description=\"{}\"", esc(&v.declared_description()));
    }
    let _ = write!(
        x,
        " causality=\"{causality}\" variability=\"{variability}\""
    );
    if let Some(i) = initial {
        let _ = write!(x, " initial=\"{i}\"");
    }
    if let Some((type_name, _)) = v.enumeration {
        let _ = write!(x, " declaredType=\"{type_name}\"");
    }
    if v.var_type() == VarType::Real && !v.unit.is_empty() {
        let _ = write!(x, " unit=\"{}\"", esc(v.unit));
        if !v.display_unit.is_empty() {
            let _ = write!(x, " displayUnit=\"{}\"", esc(v.display_unit));
        }
    }
    if v.enumeration.is_none() && v.causality() != Causality::Output {
        x.push_str(&v.xml_range());
    }
    match v.start {
        Start::Real(s) => {
            let _ = writeln!(x, " start=\"{}\"/>", real(s));
        }
        Start::Int(s) => {
            let _ = writeln!(x, " start=\"{s}\"/>");
        }
        Start::Bool(s) => {
            let _ = writeln!(x, " start=\"{s}\"/>");
        }
        Start::Text(s) => {
            let _ = writeln!(
                x,
                ">\n      <Start value=\"{}\"/>\n    </{element}>",
                esc(s)
            );
        }
        Start::None => x.push_str("/>\n"),
    }
}

/// `solver.step`'s default: the `fixedInternalStepSize` declared (a parameter may change it;
/// the attribute is the step of an FMU run with the defaults).
fn default_step() -> f64 {
    match crate::variables::by_name("solver.step").map(|v| v.start) {
        Some(Start::Real(h)) => h,
        _ => unreachable!("solver.step is a Real parameter with a start value"),
    }
}

fn generate(token: Option<&str>) -> String {
    let mut x = String::with_capacity(32 * 1024);
    write_header(&mut x, "3.0", ("instantiationToken", token));
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{MODEL_IDENTIFIER}\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    \
         fixedInternalStepSize=\"{}\"\n    \
         canGetAndSetFMUState=\"true\"\n    \
         canSerializeFMUState=\"true\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
         providesDirectionalDerivatives=\"true\"\n    \
         providesAdjointDerivatives=\"false\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    \
         providesIntermediateUpdate=\"false\"\n    \
         mightReturnEarlyFromDoStep=\"true\"\n    \
         canReturnEarlyAfterIntermediateUpdate=\"false\"\n    \
         hasEventMode=\"true\"/>",
        real(default_step())
    );
    unit_definitions(&mut x);
    x.push_str("  <TypeDefinitions>\n");
    for v in VARIABLES {
        let Some((type_name, items)) = v.enumeration else {
            continue;
        };
        let _ = writeln!(x, "    <EnumerationType name=\"{type_name}\">");
        enumeration_items(&mut x, items, "      ");
        x.push_str("    </EnumerationType>\n");
    }
    x.push_str("  </TypeDefinitions>\n");
    log_categories(&mut x);
    x.push_str("  <DefaultExperiment startTime=\"0.0\" stopTime=\"60.0\" stepSize=\"0.01\"/>\n");
    x.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        x,
        "    <Float64 name=\"time\" valueReference=\"{TIME_VR}\" description=\"Simulation time\" causality=\"independent\" variability=\"continuous\" unit=\"s\"/>"
    );
    for v in VARIABLES {
        variable(&mut x, v);
    }
    x.push_str("  </ModelVariables>\n");
    // As in FMI 2.0: each output's direct inputs (`Variable::feedthrough`), by value
    // reference, the others `dependencies=""`; the initial unknowns (every output) have
    // no dependencies attribute.
    x.push_str("  <ModelStructure>\n");
    let outputs = || {
        VARIABLES
            .iter()
            .filter(|v| v.causality() == Causality::Output)
    };
    for v in outputs() {
        let deps = crate::variables::direct_input(v)
            .map(|input| input.vr.to_string())
            .unwrap_or_default();
        let _ = writeln!(
            x,
            "    <Output valueReference=\"{}\" dependencies=\"{deps}\"/>",
            v.vr
        );
    }
    for v in outputs() {
        let _ = writeln!(x, "    <InitialUnknown valueReference=\"{}\"/>", v.vr);
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
