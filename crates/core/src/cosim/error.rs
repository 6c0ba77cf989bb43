//! Why a call on the co-simulation [`Slave`](super::Slave) was refused. Each error names
//! what the caller passed (the variable, the value, the time); the FMI adapters prefix the
//! function's name and map every one of them to their version's error status.

use crate::numbers::G;
use crate::variables::{VarType, VARIABLES};

/// A model error in an FMU's words. The model names a mistake inside a document (a
/// formation, a profile table) by its path from the parameter, the way a scenario file
/// has it (`formation.layers[0].thickness`); an FMU has no scenario: the message names
/// the FMI variable and the place inside its value.
pub fn fmi_words(e: &crate::Error) -> String {
    let crate::Error::Scenario { field, message } = e else {
        return e.to_string();
    };
    // The longest variable name the path starts with, up to a `.` or `[`.
    let variable = VARIABLES
        .iter()
        .map(|v| v.name)
        .filter(|name| {
            field.strip_prefix(name).is_some_and(|rest| {
                rest.is_empty() || rest.starts_with('.') || rest.starts_with('[')
            })
        })
        .max_by_key(|name| name.len());
    match variable {
        Some(name) if field.len() > name.len() => {
            let inside = field[name.len()..].trim_start_matches('.');
            format!("variable `{name}`, at `{inside}` in its value: {message}")
        }
        Some(name) => format!("variable `{name}`: {message}"),
        None => format!("`{field}`: {message}"),
    }
}

/// A refused call. The slave is unchanged after every one of them except
/// [`SlaveError::StepFailed`], after which it is in [`Mode::Error`](super::Mode::Error).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SlaveError {
    /// The call is not allowed in the slave's mode.
    #[error("not allowed in state {mode}")]
    WrongMode {
        /// The mode's name as the FMI adapter spells it.
        mode: &'static str,
    },
    /// No variable has this value reference.
    #[error("unknown value reference {0}")]
    UnknownReference(u32),
    /// The variable exists but is of another type.
    #[error("value reference {vr} (`{name}`) is of type {actual:?}, not {asked:?}")]
    WrongType {
        /// Value reference.
        vr: u32,
        /// Its variable's name.
        name: &'static str,
        /// The variable's type.
        actual: VarType,
        /// The type the call is for.
        asked: VarType,
    },
    /// The variable cannot be set now (an output, or a parameter after initialization).
    #[error("`{name}` {why}")]
    NotSettable {
        /// The variable's name.
        name: &'static str,
        /// Why.
        why: String,
    },
    /// A value or argument is unusable: non-finite, out of range, malformed.
    #[error("{0}")]
    BadValue(String),
    /// A saved state does not decode, or breaks an invariant of the model.
    #[error("{0}")]
    BadState(String),
    /// The model refused (an invalid parameter at initialization, a bad input).
    #[error("{}", fmi_words(.0))]
    Model(#[from] crate::Error),
    /// An internal step failed; the slave is now in the error mode.
    #[error("from t = {} s by {} s failed at t = {} s: {}; the instance is now in the error state (restore an FMU state or reset to go on)", G(*from), G(*step), G(*reached), fmi_words(source))]
    StepFailed {
        /// Communication point of the step, s.
        from: f64,
        /// Communication step size, s.
        step: f64,
        /// Time reached before the failure, s.
        reached: f64,
        /// What failed.
        source: crate::Error,
    },
}

/// Result of a slave call.
pub type SlaveResult<T = ()> = Result<T, SlaveError>;

/// Shorthand for a [`SlaveError::BadValue`].
pub(crate) fn bad(msg: impl Into<String>) -> SlaveError {
    SlaveError::BadValue(msg.into())
}
