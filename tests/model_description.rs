//! The committed `modelDescription/modelDescription.xml` must be exactly what
//! `drillsim::fmi::xml` generates from the variable table, and the generated document
//! must agree with the table (every variable once, outputs listed in ModelStructure).
//! Refresh: `cargo run --release -- fmu --write-generated`.

use drillsim::fmi::xml;
use drillsim::variables::{Causality, VARIABLES};

#[test]
fn committed_model_description_is_up_to_date() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    );
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    let generated = xml::model_description();
    if committed != generated {
        let line = committed
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or_else(|| "(lengths differ)".to_string(), |i| format!("{}", i + 1));
        panic!(
            "modelDescription/modelDescription.xml is stale (first difference at line {line}); \
             refresh it with `cargo run --release -- fmu --write-generated`"
        );
    }
}

#[test]
fn document_matches_the_variable_table() {
    let doc = xml::model_description();
    assert!(doc.contains(&format!("guid=\"{}\"", xml::guid())));
    assert!(doc.contains("modelIdentifier=\"DrillString\""));
    for flag in [
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canGetAndSetFMUstate=\"true\"",
        "canSerializeFMUstate=\"true\"",
        "canInterpolateInputs=\"true\"",
        "canBeInstantiatedOnlyOncePerProcess=\"false\"",
        "maxOutputDerivativeOrder=\"0\"",
        "canNotUseMemoryManagementFunctions=\"true\"",
    ] {
        assert!(doc.contains(flag), "missing {flag}");
    }
    for v in VARIABLES {
        let tag = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
        assert_eq!(doc.matches(&tag).count(), 1, "{}", v.name);
    }
    let outputs = VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Output)
        .count();
    // Each output once in <Outputs> and once in <InitialUnknowns>.
    assert_eq!(doc.matches("<Unknown index=").count(), 2 * outputs);
    for cat in ["logEvents", "logStatusError", "logAll"] {
        assert!(doc.contains(&format!("<Category name=\"{cat}\"")));
    }
}

/// The ranges of the table reach the document (`min`/`max` on each variable's type
/// element), `bit.profile` is an Enumeration with its items, and the header attributes the
/// issue asks for are there.
#[test]
fn ranges_enumerations_and_header_attributes_come_from_the_table() {
    let doc = xml::model_description();
    for attr in [
        "variableNamingConvention=\"structured\"",
        "author=\"",
        "license=\"",
        "generationDateAndTime=\"",
    ] {
        assert!(doc.contains(attr), "missing {attr}");
    }
    let element = |name: &str| {
        let at = doc
            .find(&format!("name=\"{name}\" valueReference="))
            .unwrap();
        let rest = &doc[at..];
        let open = rest.find("\n      <").unwrap();
        rest[open..rest.find("/>").unwrap()].to_string()
    };
    let mut with_range = 0;
    for v in VARIABLES {
        let e = element(v.name);
        if v.enumeration.is_some() {
            assert!(e.contains("<Enumeration declaredType="), "{}: {e}", v.name);
            continue;
        }
        if let Some(b) = v.range.min {
            let text = " min=\"";
            let at = e
                .find(text)
                .unwrap_or_else(|| panic!("{}: no min in {e}", v.name));
            let value: f64 = e[at + text.len()..]
                .split('"')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            assert_eq!(value, b.value, "{}", v.name);
            with_range += 1;
        }
        if let Some(b) = v.range.max {
            let at = e
                .find(" max=\"")
                .unwrap_or_else(|| panic!("{}: no max", v.name));
            let value: f64 = e[at + 6..].split('"').next().unwrap().parse().unwrap();
            assert_eq!(value, b.value, "{}", v.name);
        }
    }
    assert!(with_range > 30, "only {with_range} variables with a min");
    for item in drillsim::variables::BIT_PROFILES {
        assert!(doc.contains(&format!(
            "<Item name=\"{}\" value=\"{}\"",
            item.name, item.value
        )));
    }
}

/// Issue 12 item 9: no output depends directly on an input in step mode
/// (`dependencies=""` on every `ModelStructure/Outputs` entry); the initial unknowns keep
/// no `dependencies` attribute (in initialization they depend on the inputs).
#[test]
fn outputs_declare_no_direct_dependencies() {
    let doc = xml::model_description();
    let section = |name: &str| {
        let a = doc.find(&format!("<{name}>")).unwrap();
        let b = doc.find(&format!("</{name}>")).unwrap();
        doc[a..b].to_string()
    };
    let outputs = section("Outputs");
    let n = outputs.matches("<Unknown ").count();
    assert!(n > 20);
    assert_eq!(outputs.matches("dependencies=\"\"").count(), n);
    assert!(!section("InitialUnknowns").contains("dependencies"));
}

/// The committed FMI 3.0 `modelDescription/modelDescription3.xml` is what
/// `drillsim::fmi::fmi3::xml` generates from the same table: every variable once (plus the
/// independent `time`), the capability flags of the issue, the same ranges.
#[test]
fn fmi3_model_description_is_up_to_date_and_matches_the_table() {
    use drillsim::fmi::fmi3::xml as xml3;
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription3.xml"
    );
    let doc = xml3::model_description();
    assert_eq!(
        std::fs::read_to_string(path).unwrap_or_default(),
        doc,
        "modelDescription3.xml is stale: cargo run --release -- fmu --write-generated"
    );
    assert!(doc.contains("fmiVersion=\"3.0\""));
    assert!(doc.contains(&format!(
        "instantiationToken=\"{}\"",
        xml3::instantiation_token()
    )));
    for flag in [
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canGetAndSetFMUState=\"true\"",
        "canSerializeFMUState=\"true\"",
        "hasEventMode=\"true\"",
        "mightReturnEarlyFromDoStep=\"true\"",
        "variableNamingConvention=\"structured\"",
        "causality=\"independent\"",
    ] {
        assert!(doc.contains(flag), "missing {flag}");
    }
    for v in VARIABLES {
        let tag = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
        assert_eq!(doc.matches(&tag).count(), 1, "{}", v.name);
        if let (Some(b), None) = (v.range.min, v.enumeration) {
            let at = doc.find(&tag).unwrap();
            let line = doc[at..].lines().next().unwrap();
            assert!(
                line.contains(" min=\""),
                "{}: {line} (min {})",
                v.name,
                b.value
            );
        }
    }
    assert!(
        doc.contains("<Enumeration name=\"bit.profile\"")
            && doc.contains("<EnumerationType name=\"BitProfile\">")
    );
    let outputs = VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Output)
        .count();
    assert_eq!(doc.matches("dependencies=\"\"/>").count(), outputs);
}

/// `docs/variables.md` is what the table generates, and both FMUs carry the generated
/// `documentation/index.html` (stored, so its text is in the archive's bytes).
#[test]
fn documentation_comes_from_the_table() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/variables.md");
    assert_eq!(
        std::fs::read_to_string(path).unwrap_or_default(),
        drillsim::variables::docs::markdown(),
        "docs/variables.md is stale: cargo run --release -- fmu --write-generated"
    );
    for fmu in [
        drillsim::fmi::package::fmu(b"so").unwrap(),
        drillsim::fmi::package::fmu3(b"so").unwrap(),
    ] {
        let text = String::from_utf8_lossy(&fmu);
        assert!(text.contains("documentation/index.html"));
        for v in VARIABLES {
            assert!(
                text.contains(&format!("<td>{}</td><td>{}</td>", v.name, v.vr)),
                "{}",
                v.name
            );
        }
    }
}
