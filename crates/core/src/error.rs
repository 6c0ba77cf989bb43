//! The crate's typed errors. Each one carries what a user needs to fix the input:
//! the FMI name of the parameter, the path of the scenario field, or the simulated time;
//! numbers in `%g` style ([`G`]).

use crate::numbers::G;

/// The message of a caught panic (its `&str` or `String` payload): what every face's
/// panic boundary reports (the FMI adapters, the CLI's writer thread, Python).
pub fn panic_text(p: &(dyn std::any::Any + Send)) -> &str {
    p.downcast_ref::<&str>()
        .copied()
        .or_else(|| p.downcast_ref::<String>().map(|s| s.as_str()))
        .unwrap_or("unknown panic")
}

/// Everything that can go wrong in building or stepping a simulation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A parameter is outside its physical range.
    #[error("parameter `{name}` = {}: {reason}", G(*value))]
    InvalidParameter {
        /// FMI name of the parameter.
        name: String,
        /// The rejected value.
        value: f64,
        /// What the range is.
        reason: String,
    },
    /// An input (hookload, top-drive speed) is not usable.
    #[error("input `{name}` = {}: {reason}", G(*value))]
    InvalidInput {
        /// FMI name of the input.
        name: String,
        /// The rejected value.
        value: f64,
        /// Why.
        reason: String,
    },
    /// A scenario or formation document is malformed; `field` is the JSON path.
    #[error("scenario field `{field}`: {message}")]
    Scenario {
        /// JSON path of the offending field, e.g. `inputs.hookload[2]`.
        field: String,
        /// What is wrong with it.
        message: String,
    },
    /// A command-line flag is malformed or names something unknown.
    #[error("flag `{flag}`: {message}")]
    Flag {
        /// The flag as given, e.g. `--vary hookload=1:2:x`.
        flag: String,
        /// What is wrong with it.
        message: String,
    },
    /// A run or sweep is past the command line's sane limits on its size.
    #[error("{what} is {count}, over the limit of {limit}: {advice}")]
    TooLarge {
        /// What was counted, e.g. "the number of output rows".
        what: String,
        /// The count, as text (it may not fit an integer).
        count: String,
        /// The limit.
        limit: String,
        /// How to proceed.
        advice: String,
    },
    /// The integration produced a non-finite value.
    #[error("non-finite {what} at t = {} s", G(*time))]
    NonFinite {
        /// Simulated time of the failure, s.
        time: f64,
        /// Which quantity went non-finite.
        what: &'static str,
    },
    /// A requested time lies before the current one.
    #[error("cannot step backward from t = {} s to t = {} s", G(*now), G(*target))]
    BackwardTime {
        /// Current time, s.
        now: f64,
        /// Requested time, s.
        target: f64,
    },
    /// The run was asked to stop ([`crate::interrupt::Stop`]).
    #[error("interrupted")]
    Interrupted,
    /// Reading or writing a file failed.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's message.
        message: String,
    },
}

/// An [`Error::Io`] for `path`: the one conversion the command line, the sweeps and the
/// studies use.
pub fn io_err(path: &std::path::Path, e: impl std::fmt::Display) -> Error {
    Error::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}
