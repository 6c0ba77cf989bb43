//! `modelDescription.xml`, generated from the one variable table
//! ([`crate::variables::VARIABLES`]) and its [`crate::variables::UNITS`], and the GUID: a
//! hash of the same document generated without its `guid` attribute, so any change to a
//! variable, unit, default or flag gives a new GUID, and a binary only accepts the model
//! description it was built with (checked in `fmi2Instantiate`).
//!
//! The committed copy is `modelDescription/modelDescription.xml`; `tests/model_description.rs`
//! fails when it is stale (refresh: `cargo run --release -- fmu --write-generated`).

use super::instance::Category;
use crate::variables::{Causality, Start, VarType, Variable, UNITS, VARIABLES};
use std::fmt::Write;
use std::sync::OnceLock;

/// `modelIdentifier`: the binary's name inside the FMU, `binaries/linux64/DrillString.so`.
pub const MODEL_IDENTIFIER: &str = "DrillString";
/// `modelName`.
pub const MODEL_NAME: &str = "DrillString";

/// `author` of the model descriptions.
pub const AUTHOR: &str = "The drillsim authors";
/// `license` of the model descriptions: the crate's.
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");
/// `generationDateAndTime`: the date of the last change to the variable table or the
/// model description's generator, fixed (not the build's clock) so that the document,
/// and with it the GUID, is reproducible. Update it with the table.
pub const GENERATION_DATE: &str = "2026-12-23T00:00:00Z";

/// The GUID of this build's model description, e.g. `{1234abcd-...}`.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| hash_guid(generate(None).as_bytes()))
}

/// The complete `modelDescription.xml`.
pub fn model_description() -> String {
    generate(Some(guid()))
}

/// 128 bits from two FNV-1a 64 hashes with different offset bases, as a GUID string.
pub(crate) fn hash_guid(bytes: &[u8]) -> String {
    let fnv = |mut h: u64| {
        for b in bytes {
            h ^= *b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        h
    };
    let a = fnv(0xcbf2_9ce4_8422_2325);
    let b = fnv(0x6c62_272e_07bb_0142);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// XML attribute text.
pub(crate) fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A real as the shortest text that reads back to the same `f64` (Rust's `{:?}`, which
/// writes a valid `xs:double` for every finite value: `0.1`, `62090.0`, `1e-13`).
pub(crate) fn real(x: f64) -> String {
    assert!(x.is_finite(), "model description values are finite");
    format!("{x:?}")
}

fn attrs_of(v: &Variable) -> (&'static str, &'static str, Option<&'static str>) {
    // (causality, variability, initial)
    match (v.causality(), v.var_type()) {
        (Causality::Parameter, _) => ("parameter", "fixed", Some("exact")),
        (Causality::Input, _) => ("input", "continuous", None),
        (Causality::Output, VarType::Real) => ("output", "continuous", Some("calculated")),
        (Causality::Output, _) => ("output", "discrete", Some("calculated")),
    }
}

fn type_element(v: &Variable) -> String {
    let mut a = String::new();
    if let Some((type_name, _)) = v.enumeration {
        let _ = write!(a, " declaredType=\"{type_name}\"");
    }
    if v.var_type() == VarType::Real && !v.unit.is_empty() {
        let _ = write!(a, " unit=\"{}\"", esc(v.unit));
        if !v.display_unit.is_empty() {
            let _ = write!(a, " displayUnit=\"{}\"", esc(v.display_unit));
        }
    }
    if v.enumeration.is_none() && v.causality() != Causality::Output {
        a.push_str(&v.xml_range());
    }
    let start = match v.start {
        Start::Real(x) => Some(real(x)),
        Start::Int(x) => Some(x.to_string()),
        Start::Bool(x) => Some(x.to_string()),
        Start::Text(x) => Some(esc(x)),
        Start::None => None,
    };
    if let Some(s) = start {
        let _ = write!(a, " start=\"{s}\"");
    }
    let name = match (v.var_type(), v.enumeration) {
        (_, Some(_)) => "Enumeration",
        (VarType::Real, _) => "Real",
        (VarType::Integer, _) => "Integer",
        (VarType::Boolean, _) => "Boolean",
        (VarType::String, _) => "String",
    };
    format!("<{name}{a}/>")
}

/// `<UnitDefinitions>` (the same in both FMI versions).
pub(crate) fn unit_definitions(x: &mut String) {
    x.push_str("  <UnitDefinitions>\n");
    for u in UNITS {
        let _ = writeln!(x, "    <Unit name=\"{}\">", esc(u.name));
        let mut base = String::new();
        for (name, e) in ["kg", "m", "s", "rad"].iter().zip(u.base) {
            if e != 0 {
                let _ = write!(base, " {name}=\"{e}\"");
            }
        }
        let _ = writeln!(x, "      <BaseUnit{base}/>");
        for (name, factor) in u.display {
            let _ = writeln!(
                x,
                "      <DisplayUnit name=\"{}\" factor=\"{}\"/>",
                esc(name),
                real(*factor)
            );
        }
        x.push_str("    </Unit>\n");
    }
    x.push_str("  </UnitDefinitions>\n");
}

/// `<LogCategories>` (the same in both FMI versions).
pub(crate) fn log_categories(x: &mut String) {
    x.push_str("  <LogCategories>\n");
    for c in Category::ALL {
        let _ = writeln!(
            x,
            "    <Category name=\"{}\" description=\"{}\"/>",
            c.name(),
            esc(c.description())
        );
    }
    x.push_str("  </LogCategories>\n");
}

/// The XML declaration and the `fmiModelDescription` element's attributes, the same for
/// both FMI versions but for the version and the identity attribute (FMI 2.0's `guid`,
/// FMI 3.0's `instantiationToken`; absent while the identity is being hashed).
pub(crate) fn write_header(x: &mut String, fmi_version: &str, identity: (&str, Option<&str>)) {
    let version = env!("CARGO_PKG_VERSION");
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(x, "<fmiModelDescription\n  fmiVersion=\"{fmi_version}\"");
    let _ = writeln!(x, "  modelName=\"{MODEL_NAME}\"");
    if let (name, Some(value)) = identity {
        let _ = writeln!(x, "  {name}=\"{value}\"");
    }
    let _ = writeln!(
        x,
        "  description=\"{}\"",
        esc("Lumped axial-torsional drill-string dynamics: benchmark (BM) and downhole-regulator (DR) models")
    );
    let _ = writeln!(x, "  author=\"{}\"", esc(AUTHOR));
    let _ = writeln!(x, "  version=\"{version}\"");
    let _ = writeln!(x, "  license=\"{}\"", esc(LICENSE));
    let _ = writeln!(x, "  generationTool=\"drillsim {version}\"");
    let _ = writeln!(x, "  generationDateAndTime=\"{GENERATION_DATE}\"");
    x.push_str("  variableNamingConvention=\"structured\">\n");
}

/// The `<Item>` elements of an enumeration type, each line indented by `indent` (the one
/// element both FMI versions write alike).
pub(crate) fn enumeration_items(
    x: &mut String,
    items: &[crate::variables::EnumItem],
    indent: &str,
) {
    for i in items {
        let _ = writeln!(
            x,
            "{indent}<Item name=\"{}\" value=\"{}\" description=\"{}\"/>",
            esc(i.name),
            i.value,
            esc(i.description)
        );
    }
}

fn generate(guid: Option<&str>) -> String {
    let mut x = String::with_capacity(32 * 1024);
    write_header(&mut x, "2.0", ("guid", guid));
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{MODEL_IDENTIFIER}\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    \
         canInterpolateInputs=\"true\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    \
         canRunAsynchronuously=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
         canNotUseMemoryManagementFunctions=\"true\"\n    \
         canGetAndSetFMUstate=\"true\"\n    \
         canSerializeFMUstate=\"true\"\n    \
         providesDirectionalDerivative=\"true\"/>"
    );

    unit_definitions(&mut x);

    x.push_str("  <TypeDefinitions>\n");
    for v in VARIABLES {
        let Some((type_name, items)) = v.enumeration else {
            continue;
        };
        let _ = writeln!(
            x,
            "    <SimpleType name=\"{type_name}\">\n      <Enumeration>"
        );
        enumeration_items(&mut x, items, "        ");
        x.push_str("      </Enumeration>\n    </SimpleType>\n");
    }
    x.push_str("  </TypeDefinitions>\n");

    log_categories(&mut x);
    x.push_str("  <DefaultExperiment startTime=\"0.0\" stopTime=\"60.0\" stepSize=\"0.01\"/>\n");

    x.push_str("  <ModelVariables>\n");
    for (i, v) in VARIABLES.iter().enumerate() {
        let (causality, variability, initial) = attrs_of(v);
        let _ = write!(
            x,
            "    <!-- {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{}\"",
            i + 1,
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
        if let Some(init) = initial {
            let _ = write!(x, " initial=\"{init}\"");
        }
        let _ = writeln!(x, ">\n      {}\n    </ScalarVariable>", type_element(v));
    }
    x.push_str("  </ModelVariables>\n");

    // Outputs: the inputs each depends on directly (an output formed from an input,
    // `Variable::feedthrough`), as indices; the others `dependencies=""` (an input acts on
    // them through the dynamics, over a step). Initial unknowns: every output, with no
    // `dependencies` attribute (in initialization the stationary state depends on the
    // inputs and parameters directly).
    let index_of = |name: &str| {
        VARIABLES
            .iter()
            .position(|v| v.name == name)
            .map_or(0, |i| i + 1)
    };
    let outputs: Vec<(usize, &Variable)> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality() == Causality::Output)
        .map(|(i, v)| (i + 1, v))
        .collect();
    x.push_str("  <ModelStructure>\n    <Outputs>\n");
    for (i, v) in &outputs {
        let deps = crate::variables::direct_input(v)
            .map(|input| index_of(input.name).to_string())
            .unwrap_or_default();
        let _ = writeln!(x, "      <Unknown index=\"{i}\" dependencies=\"{deps}\"/>");
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for (i, _) in &outputs {
        let _ = writeln!(x, "      <Unknown index=\"{i}\"/>");
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_round_trip_and_are_valid_doubles() {
        for x in [1e-13, 62090.0, 0.1111, 9.549296585513721, 1e300, -2.5e-7] {
            let s = real(x);
            assert_eq!(s.parse::<f64>().unwrap(), x);
            assert!(!s.contains("inf") && !s.contains("NaN"));
        }
    }

    #[test]
    fn guid_is_stable_and_in_the_document() {
        assert_eq!(guid(), hash_guid(generate(None).as_bytes()));
        assert!(model_description().contains(&format!("guid=\"{}\"", guid())));
        assert_eq!(guid().len(), 38);
    }
}
