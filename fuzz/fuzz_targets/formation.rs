//! Bytes as a formation document: `Formation::from_params` never panics, and a rejection
//! is a scenario error whose field starts with `formation`.
#![no_main]

use drillsim::model::{Formation, Params};
use drillsim::Error;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let mut p = Params::default();
    p.formation = text.to_string();
    match Formation::from_params(&p) {
        Ok(f) => {
            assert!(f.layer_count() >= 1);
            // Probing the rock under the bit at a few depths must not panic or hang.
            for tip in [-1.0, 0.0, 0.05, 0.3, 2.0, 100.0] {
                let r = f.under_bit(tip);
                assert!(r.boundary_radius >= 0.0 && r.boundary_radius <= 1.0);
            }
        }
        Err(Error::Scenario { field, message }) => {
            assert!(field.starts_with("formation"), "{field}");
            assert!(!message.is_empty());
        }
        Err(other) => panic!("not a scenario error: {other:?}"),
    }
});
