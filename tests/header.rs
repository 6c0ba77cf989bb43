//! The committed C header `include/drillsim.h` must be exactly what cbindgen generates
//! from `crates/fmu/src/fmi` in this build (`crates/fmu/build.rs` writes it to `OUT_DIR`), and must declare every
//! FMI 2.0 Co-Simulation function. Refresh: `cargo run --release -- fmu --write-generated`.

use drillsim::fmi::GENERATED_HEADER;
use drillsim::variables::{docs::macro_name, VARIABLES};

const FMI2_CS_FUNCTIONS: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

fn first_difference(a: &str, b: &str) -> String {
    for (i, (x, y)) in a.lines().zip(b.lines()).enumerate() {
        if x != y {
            return format!("line {}:\n  committed: {x}\n  generated: {y}", i + 1);
        }
    }
    format!(
        "committed has {} lines, generated {}",
        a.lines().count(),
        b.lines().count()
    )
}

#[test]
fn committed_header_is_up_to_date() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/include/drillsim.h");
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == drillsim::fmi::header(),
        "include/drillsim.h is stale; refresh it with `cargo run --release -- fmu --write-generated`\nfirst difference at {}",
        first_difference(&committed, &drillsim::fmi::header())
    );
}

#[test]
fn header_declares_every_fmi2_function_with_fmi_types() {
    assert!(GENERATED_HEADER.contains("#include \"fmi2FunctionTypes.h\""));
    for f in FMI2_CS_FUNCTIONS {
        assert!(
            GENERATED_HEADER.contains(&format!(" {f}("))
                || GENERATED_HEADER.contains(&format!("*{f}(")),
            "{f} is not declared in the generated header"
        );
    }
    // The FMI types come from the standard's headers, never redefined here.
    assert!(
        !GENERATED_HEADER.contains("typedef"),
        "the header must not define types"
    );
    assert!(!GENERATED_HEADER.contains("#define fmi2"));
}

/// The header's constants come from the table: the GUID, the instantiation token and a
/// value-reference macro per variable.
#[test]
fn header_defines_the_guid_and_every_value_reference() {
    let h = drillsim::fmi::header();
    let guid = format!("#define DRILLSIM_GUID \"{}\"", drillsim::fmi::xml::guid());
    assert!(h.contains(&guid));
    let token = drillsim::fmi::fmi3::xml::instantiation_token();
    assert!(h.contains(&format!("#define DRILLSIM_INSTANTIATION_TOKEN \"{token}\"")));
    for v in VARIABLES {
        assert!(
            h.contains(&format!("#define {} {}u\n", macro_name(v.name), v.vr)),
            "{}",
            v.name
        );
    }
    assert!(h.trim_end().ends_with("#endif  /* DRILLSIM_H */"));
}
