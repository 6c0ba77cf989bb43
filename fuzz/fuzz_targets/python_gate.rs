//! Issue 25, the Python face: the fuzzer's bytes as the scenario document the Python
//! package hands the library (`drillsim.simulate(...)` sends JSON text), with or without
//! `allow_large`. The library's gate answers before anything is allocated: a refusal
//! (a typed error) or an admitted run whose rows and steps are within the limits (unless
//! lifted), which then runs, briefly, without a panic. The row count the bindings reserve
//! for is the one the gate returned, so an admitted run can never ask for more.
#![no_main]

use drillsim::limits::{self, Allow};
use drillsim::scenario::Scenario;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&flags, text)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(text) else {
        return;
    };
    let allow = Allow::python(flags & 1 == 1);
    let Ok(scenario) = Scenario::parse(text) else {
        return; // refused with a field's name: the JSON fuzz target checks those
    };
    let Ok(rows) = limits::check_run(&scenario, allow) else {
        return;
    };
    if !allow.large {
        assert!(rows <= limits::run::MAX_ROWS, "{rows} rows admitted");
        assert!(limits::steps(&scenario) <= limits::run::MAX_STEPS);
    }
    // Every value an admitted input takes lies in its range.
    for (id, signal) in [
        (drillsim::variables::InputId::Hookload, &scenario.hookload),
        (drillsim::variables::InputId::TopdriveSpeed, &scenario.topdrive_speed),
    ] {
        assert!(limits::inputs::check_signal(id, signal, "input").is_ok());
    }
    // A short run: at most 2000 steps of it, and no panic.
    let mut short = scenario.clone();
    short.duration = short.duration.min(2000.0 * short.params.solver.step);
    short.output_interval = short.output_interval.min(short.duration);
    short.window = None;
    let _ = drillsim::driver::run_with(&short, |_, _| Ok(()));
});
