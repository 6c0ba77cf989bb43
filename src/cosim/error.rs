//! Why a call on the co-simulation [`Slave`](super::Slave) was refused. Each error names
//! what the caller passed (the variable, the value, the time); the FMI adapters prefix the
//! function's name and map every one of them to their version's error status.

use crate::variables::VarType;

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
    #[error("{0}")]
    Model(#[from] crate::Error),
    /// An internal step failed; the slave is now in the error mode.
    #[error("from t = {from} s by {step} s failed at t = {reached} s: {source}; the instance is now in the error state (restore an FMU state or reset to go on)")]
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
