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
        // The declared bounds: the range's, an exclusive bound as the nearest value inside
        // it (tests/param_ranges.rs checks each is accepted and the next one out is not).
        let (min, max) = v.declared_bounds();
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
            assert_eq!(Some(value), min, "{}", v.name);
            assert!(
                value == b.value || !b.inclusive && value > b.value,
                "{}",
                v.name
            );
            with_range += 1;
        }
        if let Some(b) = v.range.max {
            let at = e
                .find(" max=\"")
                .unwrap_or_else(|| panic!("{}: no max", v.name));
            let value: f64 = e[at + 6..].split('"').next().unwrap().parse().unwrap();
            assert_eq!(Some(value), max, "{}", v.name);
            assert!(value <= b.value, "{}", v.name);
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

/// Issue 12 item 9, as issue 26 item 4 refines it: in step mode an output depends
/// directly only on the input it is formed from (`pipe.speed_top` and `pipe.speed_middle`
/// on `topdrive.speed`, `surface.tension` on `hookload`, by index), every other output
/// `dependencies=""`; the initial unknowns keep no `dependencies` attribute (in
/// initialization they depend on the inputs). `tests/directional_derivatives.rs` checks
/// each pair against the outputs' central differences.
#[test]
fn outputs_declare_only_their_direct_inputs() {
    let doc = xml::model_description();
    let section = |name: &str| {
        let a = doc.find(&format!("<{name}>")).unwrap();
        let b = doc.find(&format!("</{name}>")).unwrap();
        doc[a..b].to_string()
    };
    let outputs = section("Outputs");
    let n = outputs.matches("<Unknown ").count();
    assert!(n > 20);
    assert_eq!(outputs.matches("dependencies=\"\"").count(), n - 3);
    // Indices 1 and 2 are the inputs hookload and topdrive.speed.
    assert_eq!(outputs.matches("dependencies=\"1\"").count(), 1);
    assert_eq!(outputs.matches("dependencies=\"2\"").count(), 2);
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
    assert_eq!(doc.matches("dependencies=\"\"/>").count(), outputs - 3);
    assert!(doc.contains("providesDirectionalDerivatives=\"true\""));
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

/// Each FMU's `documentation/index.html` names the types as its own model description does
/// (FMI 3.0: Float64, Int32, ...) and writes each range as that model description's `min`
/// and `max` attributes, found on the variable's own element (FMI 3.0 also lists `time`).
#[test]
fn each_fmus_documentation_speaks_its_model_description() {
    use drillsim::variables::docs::{html, Fmi};
    use drillsim::variables::VarType;
    let cases = [
        (Fmi::V2, drillsim::fmi::xml::model_description()),
        (Fmi::V3, drillsim::fmi::fmi3::xml::model_description()),
    ];
    for (fmi, doc) in cases {
        let page = html("t", fmi);
        for v in VARIABLES {
            let tag = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
            let at = doc.find(&tag).unwrap();
            // The variable's element: to the end of its (FMI 2.0: inner) type element.
            let start = doc[..at].rfind('<').unwrap();
            let element = &doc[start..at + doc[at..].find("/>").unwrap()];
            let row_at = page
                .find(&format!("<tr><td>{}</td><td>{}</td>", v.name, v.vr))
                .unwrap();
            let row = &page[row_at..row_at + page[row_at..].find("</tr>").unwrap()];
            let cells: Vec<&str> = row
                .trim_start_matches("<tr><td>")
                .trim_end_matches("</td>")
                .split("</td><td>")
                .collect();
            let ty = match (fmi, v.var_type(), v.enumeration.is_some()) {
                (_, _, true) => "Enumeration",
                (Fmi::V2, VarType::Real, _) => "Real",
                (Fmi::V2, VarType::Integer, _) => "Integer",
                (Fmi::V3, VarType::Real, _) => "Float64",
                (Fmi::V3, VarType::Integer, _) => "Int32",
                (_, VarType::Boolean, _) => "Boolean",
                (_, VarType::String, _) => "String",
            };
            assert_eq!(cells[3], ty, "{}", v.name);
            assert!(
                element.contains(&format!("<{ty}")) || element.contains(&format!("{ty} ")),
                "{}: {element}",
                v.name
            );
            if v.enumeration.is_none() {
                for attr in cells[6].replace("&quot;", "\"").split_whitespace() {
                    assert!(
                        element.contains(&format!(" {attr}")),
                        "{}: {attr} not in {element}",
                        v.name
                    );
                }
                assert_eq!(
                    cells[6].is_empty(),
                    !element.contains(" min=") && !element.contains(" max="),
                    "{}",
                    v.name
                );
            }
        }
        assert_eq!(page.contains("<td>time</td><td>999</td>"), fmi == Fmi::V3);
    }
}
