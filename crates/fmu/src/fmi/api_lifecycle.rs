//! The exported FMI functions of an instance's life: platform and version, debug
//! logging, instantiate and free, setup, initialization, terminate and reset.

#![allow(non_snake_case, unsafe_code)]

use super::*;
use crate::fmi::adapter::Adapter;

/// `"default"`: the standard platform types.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    catch_unwind(|| c"default".as_ptr()).unwrap_or(std::ptr::null())
}

/// `"2.0"`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    catch_unwind(|| c"2.0".as_ptr()).unwrap_or(std::ptr::null())
}

/// Switches log categories on or off; `nCategories == 0` means all of them. Switching on
/// a list makes the listed categories the only ones (`logStatusError` included).
///
/// # Safety
/// FMI calling rules: `c` from `fmi2Instantiate`, `categories` holds `nCategories` strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    guard(c, F, mask::ANY_BUT_FATAL, |inst| {
        let on = loggingOn != fmi2False;
        let names = slice(
            inst,
            "fmi2SetDebugLogging",
            "categories",
            categories,
            nCategories,
        )?;
        if names.is_empty() {
            inst.core.log.choose(on, &Category::ALL);
            return Ok(());
        }
        let mut chosen = Vec::with_capacity(names.len());
        for &name in names {
            let name = text(name);
            match name.and_then(Category::by_name) {
                Some(cat) => chosen.push(cat),
                None => {
                    return inst.fail(format_args!(
                        "{F}: unknown log category {name:?} (logEvents, logStatusError, logAll)"
                    ))
                }
            }
        }
        inst.core.log.choose(on, &chosen);
        Ok(())
    })
}

/// Creates an instance; NULL (with a logged message) for a wrong GUID, Model Exchange,
/// or a NULL or empty instance name.
///
/// # Safety
/// FMI calling rules: strings NUL-terminated, `functions` NULL or a valid struct.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = (fmuResourceLocation, visible);
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let f = &*functions;
        let sink = match f.logger {
            Some(cb) => Sink::Fmi2(cb, f.componentEnvironment),
            None => Sink::None,
        };
        let fail = |msg: String| {
            let mut log = Logger::new(text(instanceName).unwrap_or(""), sink, false);
            log.log(
                fmi2Error,
                Category::StatusError,
                format_args!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        let name = match text(instanceName) {
            Some(n) if !n.is_empty() => n,
            _ => return fail("instanceName must be a non-empty UTF-8 string".into()),
        };
        if fmuType != fmi2CoSimulation {
            return fail(format!(
                "fmuType {fmuType}: this FMU supports only Co-Simulation (fmi2CoSimulation = 1)"
            ));
        }
        let expected = xml::guid();
        match text(fmuGUID) {
            Some(g) if g == expected => {}
            Some(g) => {
                return fail(format!(
                    "GUID {g} does not match this binary's model description {expected}"
                ))
            }
            None => return fail(format!("fmuGUID is NULL (expected {expected})")),
        }
        let log = Logger::new(name, sink, loggingOn != fmi2False);
        let mut inst = Box::new(Instance::new(log));
        inst.core
            .log
            .log(fmi2OK, Category::All, format_args!("fmi2Instantiate"));
        Box::into_raw(inst) as fmi2Component
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// Frees the instance and every FMU state it still owns. NULL is ignored.
///
/// # Safety
/// `c` from `fmi2Instantiate`, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let Some(inst) = instance(c) else { return };
        inst.core
            .log
            .log(fmi2OK, Category::All, format_args!("fmi2FreeInstance"));
        inst.core.states.free_all();
        inst.core.kill();
        drop(Box::from_raw(inst as *mut Instance));
    }));
}

/// Records the start time (FMU time = start time + simulated time) and, if defined, the
/// stop time: a step past it is an error. The tolerance is not used.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let _ = (toleranceDefined, tolerance);
    guard(c, "fmi2SetupExperiment", mask::INSTANTIATED, |inst| {
        let stop = (stopTimeDefined != fmi2False).then_some(stopTime);
        let r = inst.core.slave.setup_experiment(startTime, stop);
        inst.check("fmi2SetupExperiment", r)
    })
}

/// Enters initialization mode.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(
        c,
        "fmi2EnterInitializationMode",
        mask::INSTANTIATED,
        |inst| {
            let r = inst.core.slave.enter_initialization();
            inst.check("fmi2EnterInitializationMode", r)
        },
    )
}

/// Builds the simulation from the parameters and inputs set so far.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2ExitInitializationMode", mask::INIT, |inst| {
        let r = inst.core.slave.exit_initialization();
        inst.check("fmi2ExitInitializationMode", r)
    })
}

/// Ends the simulation; outputs stay readable.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Terminate", mask::STEP, |inst| {
        let r = inst.core.slave.terminate();
        inst.check("fmi2Terminate", r)
    })
}

/// Back to the just-instantiated state (default parameters, start inputs).
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Reset", mask::ANY_BUT_FATAL, |inst| {
        inst.core.reset();
        Ok(())
    })
}
