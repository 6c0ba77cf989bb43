//! The one gate that every face (the command line, the Python package, the FMUs, the
//! stability map) passes before anything is allocated or run: the limits on a run's size
//! and a map's work, the inputs' declared ranges, the size caps of files and documents.
//! The faces call these checks; none keeps limits of its own, so none can bypass them.
//!
//! - [`run`]: output rows, internal steps, sweep grid points and a sweep's total steps,
//!   counted before a run starts;
//! - [`map`]: the stability map's grid, speeds, discretization and estimated work;
//! - [`inputs`]: every value an input signal takes lies in its variable's range;
//! - [`files`]: regular files only, read up to a cap; documents (JSON strings) capped.
//!
//! The last two are `crate::bounds`', re-exported: the scenario needs them below this
//! gate, which reads scenarios.
//!
//! Past a limit of size the error gives the count, the limit and the way past it, which
//! is the face's own: [`Allow`] carries whether the caller lifted the limits and how
//! (`--allow-large` on the command line, `allow_large=True` in Python).

pub mod map;
pub mod run;

pub use crate::bounds::files::{
    check_document, read_bytes, read_text, MAX_DOCUMENT_BYTES, MAX_INPUT_FILE_BYTES,
    MAX_LIBRARY_BYTES, MAX_SCENARIO_BYTES,
};
pub use crate::bounds::{files, inputs};
pub use map::check_map;
pub use run::{check_grid, check_run, check_sweep_work, steps};

use crate::error::Error;

/// Whether the caller lifted the limits on size, and the face's way of saying so.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Allow {
    /// The limits on size are lifted (the hard limits stay).
    pub large: bool,
    /// How the face lifts them, for the advice: `--allow-large`, `allow_large=True`.
    pub how: &'static str,
}

impl Allow {
    /// The command line's `--allow-large`.
    pub const fn cli(large: bool) -> Allow {
        Allow {
            large,
            how: "--allow-large",
        }
    }

    /// The Python package's `allow_large=True`.
    pub const fn python(large: bool) -> Allow {
        Allow {
            large,
            how: "allow_large=True",
        }
    }

    /// An [`Error::TooLarge`] that says how to go past the limit.
    pub(crate) fn too_large(
        &self,
        what: &str,
        count: impl ToString,
        limit: impl ToString,
    ) -> Error {
        Error::TooLarge {
            what: what.to_string(),
            count: count.to_string(),
            limit: limit.to_string(),
            advice: format!("pass {} to run it anyway", self.how),
        }
    }

    /// An [`Error::TooLarge`] past a hard limit, which nothing lifts: `why` says why.
    pub(crate) fn refused(
        &self,
        what: &str,
        count: impl ToString,
        limit: impl ToString,
        why: &str,
    ) -> Error {
        Error::TooLarge {
            what: what.to_string(),
            count: count.to_string(),
            limit: limit.to_string(),
            advice: format!("{why}, so not even {} runs it", self.how),
        }
    }
}
