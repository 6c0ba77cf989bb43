//! The bounds on raw material, below the scenario that is made of it: the caps on the files
//! and documents a face reads ([`files`]) and the inputs' declared ranges ([`inputs`]). The
//! gate over whole runs and maps (`crate::limits`, above the scenario and the driver)
//! re-exports them, so every face still passes one gate; the scenario reads its file and
//! checks its signals here without going through that gate's circle.

pub mod files;
pub mod inputs;

pub use files::{
    check_document, read_bytes, read_text, MAX_DOCUMENT_BYTES, MAX_INPUT_FILE_BYTES,
    MAX_LIBRARY_BYTES, MAX_SCENARIO_BYTES,
};
