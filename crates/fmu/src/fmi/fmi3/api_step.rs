//! The exported FMI 3.0 `fmi3DoStep`, with early return at events.

#![allow(non_snake_case, unsafe_code)]

use super::*;
use crate::fmi::adapter::Adapter;

/// Advances from `currentCommunicationPoint` (the FMU's time) by `communicationStepSize`.
/// With `earlyReturnAllowed`, returns at the end of the first internal step with a stick,
/// slip, lift-off, touch-down, depth-of-cut limit reached or left, or layer entry:
/// `*earlyReturn` true and
/// `*lastSuccessfulTime` the time reached (with `eventModeUsed`, `*eventHandlingNeeded`
/// is then true). The event's time located inside the internal step is logged in
/// `logEvents`.
///
/// # Safety
/// FMI calling rules: each output pointer NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    const F: &str = "fmi3DoStep";
    guard(instance, F, mask3::STEP, |inst| {
        put(eventHandlingNeeded, fmi3False);
        put(terminateSimulation, fmi3False);
        put(earlyReturn, fmi3False);
        put(lastSuccessfulTime, inst.core.slave.time());
        let early = inst.early_return_allowed;
        let r = inst
            .core
            .slave
            .step_until(currentCommunicationPoint, communicationStepSize, early)
            .map(|s| (s.time, s.early_return, s.located));
        inst.core.log_events();
        let (time, returned_early, located) = inst.check(F, r)?;
        put(lastSuccessfulTime, time);
        if returned_early {
            put(earlyReturn, fmi3True);
            put(eventHandlingNeeded, inst.event_mode_used as u8);
            if let Some((kind, at)) = located {
                inst.core.log.log(
                    fmi3OK,
                    Category::Events,
                    format_args!(
                        "{F}: early return at t = {time} s: {} located at t = {at} s",
                        kind.name()
                    ),
                );
            }
        }
        Ok(())
    })
}
