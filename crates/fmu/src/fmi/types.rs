//! The FMI 2.0 platform types, status codes and callback struct, spelled as in the
//! standard's `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h` so that the generated C
//! header uses the standard's own type names (cbindgen is told not to emit these: C code
//! gets them from the FMI headers, which the generated header includes).
//!
//! C enums (`fmi2Status`, `fmi2Type`, `fmi2StatusKind`) are plain `c_int` here: a value
//! from C outside the enum's range must not be undefined behaviour on the Rust side.

#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// Opaque pointer to one FMU instance.
pub type fmi2Component = *mut c_void;
/// Opaque pointer to the importer's environment, passed back to the logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// Value reference of a variable.
pub type fmi2ValueReference = c_uint;
/// Real.
pub type fmi2Real = f64;
/// Integer.
pub type fmi2Integer = c_int;
/// Boolean (`fmi2True` 1, `fmi2False` 0).
pub type fmi2Boolean = c_int;
/// Character.
pub type fmi2Char = c_char;
/// NUL-terminated UTF-8 string.
pub type fmi2String = *const fmi2Char;
/// Byte of a serialized FMU state.
pub type fmi2Byte = c_char;
/// Status returned by every function (a C enum).
pub type fmi2Status = c_int;
/// Model Exchange or Co-Simulation (a C enum).
pub type fmi2Type = c_int;
/// Which status `fmi2Get*Status` asks for (a C enum).
pub type fmi2StatusKind = c_int;

/// All well.
pub const fmi2OK: fmi2Status = 0;
/// Something questionable, but the computation goes on.
pub const fmi2Warning: fmi2Status = 1;
/// The step was not completed.
pub const fmi2Discard: fmi2Status = 2;
/// The call failed; see the logger.
pub const fmi2Error: fmi2Status = 3;
/// The instance is unusable.
pub const fmi2Fatal: fmi2Status = 4;
/// An asynchronous step is running (not used).
pub const fmi2Pending: fmi2Status = 5;

/// `fmi2Type` Model Exchange (not provided).
pub const fmi2ModelExchange: fmi2Type = 0;
/// `fmi2Type` Co-Simulation.
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2StatusKind`: status of an asynchronous `fmi2DoStep`.
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// `fmi2StatusKind`: pending message.
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// `fmi2StatusKind`: last time reached by `fmi2DoStep`.
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// `fmi2StatusKind`: whether the slave wants to end the simulation.
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// The importer's logger: a C variadic function, called with format `"%s"`.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// The importer's allocator (not used: `canNotUseMemoryManagementFunctions`).
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// The importer's deallocator (not used).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// Asynchronous step completion (not used).
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// The callbacks passed to `fmi2Instantiate`, laid out as in `fmi2FunctionTypes.h`.
#[repr(C)]
#[allow(non_snake_case)]
pub struct fmi2CallbackFunctions {
    /// Logger.
    pub logger: fmi2CallbackLogger,
    /// Allocator.
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Deallocator.
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Asynchronous step completion.
    pub stepFinished: fmi2StepFinished,
    /// Passed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}
