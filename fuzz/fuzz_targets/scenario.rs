//! Bytes as a scenario document: `Scenario::parse` never panics, and a rejection is a
//! scenario error that names a field (or "(document)") with a message.
#![no_main]

use drillsim::scenario::Scenario;
use drillsim::Error;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Scenario::parse(text) {
        Ok(sc) => assert!(sc.params.validate().is_ok()),
        Err(Error::Scenario { field, message }) => {
            assert!(!field.is_empty() && !message.is_empty(), "empty field for {text}");
            if field != "(document)" {
                // The field starts with a top-level key of the document, or is a field
                // checked against the others.
                let doc: serde_json::Value = serde_json::from_str(text).expect("parsed");
                let known = ["duration", "output_interval", "window"].contains(&field.as_str());
                let in_doc = doc
                    .as_object()
                    .is_some_and(|m| m.keys().any(|k| field.starts_with(k.as_str())));
                assert!(known || in_doc, "field {field} not in {text}");
            }
        }
        Err(other) => panic!("not a scenario error: {other:?}"),
    }
});
