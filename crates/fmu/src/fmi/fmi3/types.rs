//! The FMI 3.0 platform types and status codes, spelled as in the standard's
//! `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h` (the generated C header takes them
//! from there). C enums are plain `c_int`, and `fmi3Boolean` (C `bool`) is a byte, so
//! that no value from C is undefined behaviour on the Rust side: any non-zero byte is true.

#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_void};

/// Opaque pointer to one FMU instance.
pub type fmi3Instance = *mut c_void;
/// Opaque pointer to the importer's environment, passed back to the callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state.
pub type fmi3FMUState = *mut c_void;
/// Value reference of a variable.
pub type fmi3ValueReference = u32;
/// Float32.
pub type fmi3Float32 = f32;
/// Float64.
pub type fmi3Float64 = f64;
/// Int8.
pub type fmi3Int8 = i8;
/// UInt8.
pub type fmi3UInt8 = u8;
/// Int16.
pub type fmi3Int16 = i16;
/// UInt16.
pub type fmi3UInt16 = u16;
/// Int32.
pub type fmi3Int32 = i32;
/// UInt32.
pub type fmi3UInt32 = u32;
/// Int64 (also the type of Enumeration variables).
pub type fmi3Int64 = i64;
/// UInt64.
pub type fmi3UInt64 = u64;
/// Boolean: C `bool`, read as a byte.
pub type fmi3Boolean = u8;
/// Character.
pub type fmi3Char = c_char;
/// NUL-terminated UTF-8 string.
pub type fmi3String = *const fmi3Char;
/// Byte of a serialized FMU state or a Binary.
pub type fmi3Byte = u8;
/// Binary value.
pub type fmi3Binary = *const fmi3Byte;
/// Clock (C `bool`).
pub type fmi3Clock = u8;
/// Status (a C enum).
pub type fmi3Status = c_int;
/// Dependency kind (a C enum).
pub type fmi3DependencyKind = c_int;
/// Interval qualifier (a C enum).
pub type fmi3IntervalQualifier = c_int;

/// All well.
pub const fmi3OK: fmi3Status = 0;
/// Something questionable, but the computation goes on.
pub const fmi3Warning: fmi3Status = 1;
/// The call was not carried out (a status query that cannot be answered).
pub const fmi3Discard: fmi3Status = 2;
/// The call failed; see the logger.
pub const fmi3Error: fmi3Status = 3;
/// The instance is unusable.
pub const fmi3Fatal: fmi3Status = 4;

/// `true`.
pub const fmi3True: fmi3Boolean = 1;
/// `false`.
pub const fmi3False: fmi3Boolean = 0;

/// The importer's logger.
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
/// Intermediate update (not used: `providesIntermediateUpdate="false"`).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
/// Clock update (Scheduled Execution, not provided).
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
/// Lock preemption (Scheduled Execution, not provided).
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
/// Unlock preemption (Scheduled Execution, not provided).
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
