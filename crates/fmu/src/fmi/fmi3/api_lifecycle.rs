//! The exported FMI 3.0 functions of an instance's life: version, debug logging,
//! instantiate and free, initialization, event and step mode, terminate and reset.

#![allow(non_snake_case, unsafe_code)]

use super::super::logger::Sink;
use super::super::text;
use super::*;
use crate::fmi::adapter::Adapter;

/// `"3.0"`.
#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const std::ffi::c_char {
    quiet::catch(|| c"3.0".as_ptr()).unwrap_or(std::ptr::null())
}

/// Switches log categories on or off; `nCategories == 0` means all of them. Switching on
/// a list makes the listed categories the only ones.
///
/// # Safety
/// FMI calling rules: `categories` holds `nCategories` strings.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
    guard(instance, F, mask3::ANY, |inst| {
        let on = loggingOn != fmi3False;
        let names = slice(inst, F, "categories", categories, nCategories)?;
        let mut chosen = Vec::with_capacity(names.len());
        for &name in names {
            match text(name).and_then(Category::by_name) {
                Some(c) => chosen.push(c),
                None => {
                    return inst.fail(format_args!(
                        "{F}: unknown log category {:?} (logEvents, logStatusError, logAll)",
                        text(name)
                    ))
                }
            }
        }
        let listed: &[Category] = if chosen.is_empty() {
            &Category::ALL
        } else {
            &chosen
        };
        inst.core.log.choose(on, listed);
        Ok(())
    })
}

/// Creates a Co-Simulation instance; NULL (with a logged message) for a wrong
/// instantiation token or an empty instance name.
///
/// # Safety
/// FMI calling rules: strings NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let _ = (
        resourcePath,
        visible,
        requiredIntermediateVariables,
        intermediateUpdate,
    );
    quiet::catch(|| {
        let sink = match logMessage {
            Some(cb) => Sink::Fmi3(cb, instanceEnvironment),
            None => Sink::None,
        };
        let fail = |msg: String| {
            let mut log = Logger::new(text(instanceName).unwrap_or(""), sink, false);
            log.log(
                fmi3Error,
                Category::StatusError,
                format_args!("fmi3InstantiateCoSimulation: {msg}"),
            );
            std::ptr::null_mut()
        };
        let name = match text(instanceName) {
            Some(n) if !n.is_empty() => n,
            _ => return fail("instanceName must be a non-empty UTF-8 string".into()),
        };
        if nRequiredIntermediateVariables > 0 {
            return fail("intermediate variables are not provided".into());
        }
        let expected = xml::instantiation_token();
        match text(instantiationToken) {
            Some(g) if g == expected => {}
            Some(g) => {
                return fail(format!(
                "instantiationToken {g} does not match this binary's model description {expected}"
            ))
            }
            None => return fail(format!("instantiationToken is NULL (expected {expected})")),
        }
        let log = Logger::new(name, sink, loggingOn != fmi3False);
        let inst = Box::new(Instance3::new(
            log,
            eventModeUsed != fmi3False,
            earlyReturnAllowed != fmi3False,
        ));
        Box::into_raw(inst) as fmi3Instance
    })
    .unwrap_or(std::ptr::null_mut())
}

/// Not provided: NULL.
///
/// # Safety
/// None needed (nothing is read).
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = (
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
    );
    let _ = (instanceEnvironment, logMessage);
    std::ptr::null_mut()
}

/// Not provided: NULL.
///
/// # Safety
/// None needed (nothing is read).
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    clockUpdate: fmi3ClockUpdateCallback,
    lockPreemption: fmi3LockPreemptionCallback,
    unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = (
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
    );
    let _ = (
        instanceEnvironment,
        logMessage,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    );
    std::ptr::null_mut()
}

/// Frees the instance and every FMU state it still owns. NULL is ignored.
///
/// # Safety
/// `instance` from `fmi3InstantiateCoSimulation`, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    let _ = quiet::catch(|| {
        let Some(inst) = super::instance(instance) else {
            return;
        };
        inst.core.states.free_all();
        inst.core.kill();
        drop(Box::from_raw(inst as *mut Instance3));
    });
}

/// Enters initialization with the experiment's start and (optional) stop time.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    let _ = (toleranceDefined, tolerance);
    const F: &str = "fmi3EnterInitializationMode";
    guard(instance, F, mask3::INSTANTIATED, |inst| {
        let stop = (stopTimeDefined != fmi3False).then_some(stopTime);
        let r = inst.core.slave.setup_experiment(startTime, stop);
        inst.check(F, r)?;
        let r = inst.core.slave.enter_initialization();
        inst.check(F, r)
    })
}

/// Builds the simulation; to event mode if the importer uses it, else to step mode.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3ExitInitializationMode";
    guard(instance, F, mask3::INIT, |inst| {
        let r = inst.core.slave.exit_initialization();
        inst.check(F, r)?;
        inst.in_event_mode = inst.event_mode_used;
        Ok(())
    })
}

/// Step mode to event mode (only with `eventModeUsed`).
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3EnterEventMode";
    guard(instance, F, mask3::STEP, |inst| {
        if !inst.event_mode_used {
            return inst.fail(format_args!(
                "{F}: the instance was created without eventModeUsed"
            ));
        }
        inst.in_event_mode = true;
        Ok(())
    })
}

/// Event mode to step mode.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    guard(instance, "fmi3EnterStepMode", mask3::EVENT, |inst| {
        inst.in_event_mode = false;
        Ok(())
    })
}

/// Event mode: no discrete states of its own to update (the events are the bit's).
///
/// # Safety
/// FMI calling rules: each pointer NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    guard(instance, "fmi3UpdateDiscreteStates", mask3::EVENT, |_| {
        put(discreteStatesNeedUpdate, fmi3False);
        put(terminateSimulation, fmi3False);
        put(nominalsOfContinuousStatesChanged, fmi3False);
        put(valuesOfContinuousStatesChanged, fmi3False);
        put(nextEventTimeDefined, fmi3False);
        put(nextEventTime, 0.0);
        Ok(())
    })
}

/// Ends the simulation; outputs stay readable.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    guard(instance, "fmi3Terminate", mask3::TERMINATE, |inst| {
        inst.in_event_mode = false;
        let r = inst.core.slave.terminate();
        inst.check("fmi3Terminate", r)
    })
}

/// Back to the just-instantiated state.
///
/// # Safety
/// FMI calling rules.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    guard(instance, "fmi3Reset", mask3::ANY, |inst| {
        inst.core.reset();
        inst.in_event_mode = false;
        Ok(())
    })
}
