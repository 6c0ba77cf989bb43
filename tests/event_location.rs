//! How well the FMI 3.0 early return locates each kind of event inside its internal step,
//! over many events: runs at an internal step `h` that return early at every event, each
//! event compared with the same event (same kind, nearest time) of a run at `h / 100`
//! restarted from the coarse run's state shortly before it; the located time's error is
//! compared with the error of the end of the internal step that saw it.

use drillsim::cosim::step::advance_to_event;
use drillsim::cosim::Slave;
use drillsim::outputs::EventKind;
use drillsim::Simulation;

const HOOKLOAD: u32 = 0;
const REGULATOR: u32 = 100;
const FORMATION: u32 = 126;
const SOLVER_STEP: u32 = 132;

/// A layered formation whose top the bit reaches within a second of the start.
const LAYERS: &str = r#"{"top": 0.004, "repeat": true, "layers": [
    {"thickness": 0.02, "epsilon": 200e6, "sigma": 200e6, "mu": 1.0},
    {"thickness": 0.03, "epsilon": 150e6, "sigma": 150e6, "mu": 0.75}]}"#;

/// One scenario: the model, the hookload, the formation, the simulated time.
#[derive(Clone, Copy, Debug)]
struct Scenario {
    regulator: bool,
    hookload: f64,
    formation: &'static str,
    duration: f64,
}

fn median(mut x: Vec<f64>) -> f64 {
    x.sort_by(f64::total_cmp);
    if x.is_empty() {
        f64::NAN
    } else {
        x[x.len() / 2]
    }
}

const KINDS: [EventKind; 7] = [
    EventKind::Stick,
    EventKind::Slip,
    EventKind::LiftOff,
    EventKind::TouchDown,
    EventKind::DocLimitReached,
    EventKind::DocLimitLeft,
    EventKind::LayerEntry,
];

fn scenarios() -> Vec<(&'static str, Scenario)> {
    vec![
        (
            "BM stick-slip",
            Scenario {
                regulator: false,
                hookload: 420e3,
                formation: "",
                duration: 6.0,
            },
        ),
        (
            "BM 300 kN",
            Scenario {
                regulator: false,
                hookload: 300e3,
                formation: "",
                duration: 6.0,
            },
        ),
        (
            "DR 300 kN",
            Scenario {
                regulator: true,
                hookload: 300e3,
                formation: "",
                duration: 6.0,
            },
        ),
        (
            "DR bounce 400 kN",
            Scenario {
                regulator: true,
                hookload: 400e3,
                formation: "",
                duration: 6.0,
            },
        ),
        (
            "DR bounce 380 kN",
            Scenario {
                regulator: true,
                hookload: 380e3,
                formation: "",
                duration: 6.0,
            },
        ),
        (
            "BM layered 300 kN",
            Scenario {
                regulator: false,
                hookload: 300e3,
                formation: LAYERS,
                duration: 6.0,
            },
        ),
    ]
}

/// The simulation of `scenario` at internal step `step`, initialized, hookload applied.
fn start(scenario: Scenario, step: f64) -> Simulation {
    let mut s = Slave::new();
    s.set::<f64>(&[SOLVER_STEP], |_| step).unwrap();
    s.set::<bool>(&[REGULATOR], |_| scenario.regulator).unwrap();
    s.set_strings(&[FORMATION], &[Some(scenario.formation)])
        .unwrap();
    s.enter_initialization().unwrap();
    s.exit_initialization().unwrap();
    s.set::<f64>(&[HOOKLOAD], |_| scenario.hookload).unwrap();
    // The input takes effect at the next step; a zero-length advance would not apply it.
    s.step_until(0.0, step, false).unwrap();
    s.simulation().unwrap().clone()
}

/// Per event of the run of `scenario` at internal step `step` (returning early at every
/// event): its kind, and the errors of its located time and of its step's end against the
/// same event in a run at `step / 100` restarted from the coarse run's state two internal
/// steps before the event's step end (so that the comparison sees the location, not the
/// trajectory's drift since the start). Events the fine run does not see within two steps
/// of the coarse one are left out.
fn local_errors(scenario: Scenario, step: f64) -> Vec<(EventKind, f64, f64)> {
    let mut sim = start(scenario, step);
    let mut out = Vec::new();
    loop {
        let from = sim.state().clone();
        let target = sim.target(scenario.duration, 0.0).unwrap();
        let Some((kind, located)) = advance_to_event(&mut sim, target, true).unwrap() else {
            return out;
        };
        let end = sim.time();
        // Replay from the last return to two steps before the event step's end.
        let mut replay = sim.clone();
        replay.set_state(&from).unwrap();
        while replay.time() + 2.5 * step < end {
            replay.step().unwrap();
        }
        let mut params = sim.params().clone();
        params.solver.step = step / 100.0;
        let mut fine = Simulation::from_parts(params, replay.state().clone()).unwrap();
        let mut best: Option<f64> = None;
        let target = fine.target(end + 2.0 * step, 0.0).unwrap();
        while !fine.reached(target) {
            fine.clear_events();
            match advance_to_event(&mut fine, target, true).unwrap() {
                Some((k, at))
                    if k == kind && best.is_none_or(|b| (at - end).abs() < (b - end).abs()) =>
                {
                    best = Some(at)
                }
                _ => {}
            }
        }
        if let Some(f) = best {
            out.push((kind, (located - f).abs(), (end - f).abs()));
        }
        sim.clear_events();
    }
}

/// Per kind, pooled over `runs`: (events, located median, located max, step end median,
/// step end max), s.
fn pooled(runs: &[Vec<(EventKind, f64, f64)>]) -> Vec<(EventKind, usize, f64, f64, f64, f64)> {
    let max = |v: &[f64]| v.iter().cloned().fold(0.0, f64::max);
    KINDS
        .iter()
        .filter_map(|&kind| {
            let of = || runs.iter().flatten().filter(move |x| x.0 == kind);
            let loc: Vec<f64> = of().map(|x| x.1).collect();
            let end: Vec<f64> = of().map(|x| x.2).collect();
            (!loc.is_empty()).then(|| {
                (
                    kind,
                    loc.len(),
                    median(loc.clone()),
                    max(&loc),
                    median(end.clone()),
                    max(&end),
                )
            })
        })
        .collect()
}

/// The measurement behind the table in docs/cosimulation.md section 3 (slow: run with
/// `--ignored --nocapture`; `STEPS=1e-3,5e-4` and `DURATION=20` choose the internal
/// steps and the simulated time of each run).
#[test]
#[ignore]
fn measure_event_location() {
    let steps: Vec<f64> = std::env::var("STEPS")
        .map(|v| v.split(',').map(|x| x.parse().unwrap()).collect())
        .unwrap_or(vec![1e-3, 5e-4, 1e-4]);
    let duration: f64 = std::env::var("DURATION").map_or(20.0, |v| v.parse().unwrap());
    println!(
        "| h (s) | event | n | located median | located max | step end median | step end max |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for step in steps {
        let runs: Vec<_> = scenarios()
            .into_iter()
            .map(|(_, mut scenario)| {
                scenario.duration = duration;
                local_errors(scenario, step)
            })
            .collect();
        for (kind, n, lm, lx, em, ex) in pooled(&runs) {
            println!(
                "| {step:e} | `{}` | {n} | {lm:.1e} | {lx:.1e} | {em:.1e} | {ex:.1e} |",
                kind.name()
            );
        }
    }
}

/// At the default internal step (2e-4 s), over the events of twenty simulated seconds of each
/// scenario, the median error of the located time is below the median error of the step's
/// end, for every kind of event but reaching the depth-of-cut limit, which is at the step's
/// end by construction (the body's velocity-level law closes the gap over the step), and so
/// located there: for that kind the median is the step end's. Each kind is seen at least ten
/// times, so that no single event decides.
#[test]
fn located_events_beat_the_step_end_at_the_default_step() {
    let step = Slave::new().params().solver.step;
    assert_eq!(step, 2e-4, "the default internal step");
    let runs: Vec<_> = scenarios()
        .into_iter()
        .map(|(_, mut scenario)| {
            scenario.duration = 20.0;
            local_errors(scenario, step)
        })
        .collect();
    let table = pooled(&runs);
    assert_eq!(table.len(), KINDS.len(), "every kind seen: {table:?}");
    for (kind, n, located, _, end, _) in table {
        println!(
            "{}: {n} events, located median {located:.2e} s, step end {end:.2e} s",
            kind.name()
        );
        assert!(n >= 10, "{kind:?}: {n} events");
        if kind == EventKind::DocLimitReached {
            assert!(located <= end, "{kind:?}: located {located} s, end {end} s");
        } else {
            assert!(located < end, "{kind:?}: located {located} s, end {end} s");
        }
    }
}
