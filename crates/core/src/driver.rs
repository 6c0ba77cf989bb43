//! The run driver that the command line, sweeps and studies share: a scenario stepped
//! through the communication points an FMI importer would use, a callback at each point,
//! and the run's report (summary, energy ledger, per-layer measures).

use crate::energy::EnergyLedger;
use crate::error::Error;
use crate::measures::Summary;
use crate::scenario::Scenario;
use crate::sim::Simulation;

mod bit_run;
pub mod no_effect;
pub mod trust;
pub use bit_run::{BitRun, StoppedBy};

/// The result of one run.
#[derive(Debug, Clone)]
pub struct RunReport {
    /// Measures over the scenario's window.
    pub summary: Summary,
    /// The energy ledger at the end.
    pub energy: EnergyLedger,
    /// The averaging window, s.
    pub window: (f64, f64),
    /// Measures per layer of the formation's description that the bit drilled in the
    /// window: `(layer index, measures)`, -1 above the formation's top.
    pub layers: Vec<(i32, Summary)>,
    /// Measures over the whole repetitions of a repeating formation: `(count, measures)`.
    pub whole_periods: Option<(u32, Summary)>,
    /// Wall time of the simulation, s.
    pub wall_seconds: f64,
    /// The bit run's report, with wear (`bit.wear_coefficient > 0`) or stopping rules.
    pub bit_run: Option<BitRun>,
    /// Why its numbers may not be trusted ([`trust`]); empty when nothing was seen.
    pub warnings: Vec<String>,
    /// The parameters the scenario's `bha` section derived (empty without one), and the
    /// string's buoyed weight, N.
    pub bha: (Vec<crate::model::bha::Derived>, f64),
    /// The pipe's profiles the scenario asked for, with the output instants they were
    /// taken at.
    pub profiles: Vec<(f64, crate::sim::PipeProfile)>,
}

/// How many communication points [`communication_points`] yields for `duration` and
/// `interval` (the output rows after the one at t = 0), or `None` when that count is not
/// a finite number representable as `u64`: the limits of the command line count rows
/// with this before anything runs.
pub fn communication_point_count(duration: f64, interval: f64) -> Option<u64> {
    let n = (duration / interval - 1e-9).ceil();
    // 2^64 as f64; `as u64` would saturate silently.
    (0.0..18_446_744_073_709_551_616.0)
        .contains(&n)
        .then_some(n as u64)
}

/// The communication points an FMI importer such as fmpy uses: `next = k * interval`,
/// reached as `t + (next - t)`, so that the command line and the FMU take identical steps.
pub fn communication_points(duration: f64, interval: f64) -> impl Iterator<Item = f64> {
    let n = communication_point_count(duration, interval).unwrap_or(u64::MAX);
    let mut t = 0.0;
    (1..=n).map(move |k| {
        let next = ((k as f64) * interval).min(duration);
        t += next - t;
        t
    })
}

/// Runs `scenario`, calling `row(time, sim)` at t = 0 and at every output point.
pub fn run_with(
    scenario: &Scenario,
    row: impl FnMut(f64, &Simulation) -> Result<(), Error>,
) -> Result<RunReport, Error> {
    run_until(scenario, &crate::interrupt::NEVER, row)
}

/// [`run_with`] that ends with [`Error::Interrupted`] soon after `stop` is requested (it
/// is polled at every output row and every [`crate::sim::POLL_STEPS`] internal steps);
/// the same steps otherwise.
pub fn run_until(
    scenario: &Scenario,
    stop: &crate::interrupt::Stop,
    mut row: impl FnMut(f64, &Simulation) -> Result<(), Error>,
) -> Result<RunReport, Error> {
    let start = std::time::Instant::now();
    stop.check()?;
    let mut sim = scenario.build()?;
    row(0.0, &sim)?;
    // Each profile at the first output instant at or after its time.
    let mut profiles = Vec::with_capacity(scenario.profiles.len());
    let mut take_profiles = |t: f64, sim: &Simulation| {
        while let Some(&wanted) = scenario.profiles.get(profiles.len()) {
            if wanted > t {
                break;
            }
            profiles.push((t, sim.profile().expect("checked: string.elements >= 2")));
        }
    };
    take_profiles(0.0, &sim);
    let mut watch = bit_run::Watch::new(scenario.stop, &sim);
    // The window's measures at its middle (the first output point past it): how far
    // its first half differs from the whole says whether it is settled.
    let (w0, w1) = scenario.window.unwrap_or((0.0, scenario.duration));
    let middle = 0.5 * (w0 + w1.min(scenario.duration));
    let mut first_half = None;
    for t in communication_points(scenario.duration, scenario.output_interval) {
        // Polled at every row too: rows closer than POLL_STEPS steps never reach a poll
        // inside the advance.
        stop.check()?;
        sim.advance_to_polling(t, || stop.check())?;
        row(t, &sim)?;
        take_profiles(t, &sim);
        if first_half.is_none() && t >= middle {
            first_half = Some(sim.summary());
        }
        if !scenario.stop.is_empty() && watch.ends_at(t, &sim) {
            break;
        }
    }
    let bit_run = (!scenario.stop.is_empty() || scenario.params.bit.wear_coefficient > 0.0)
        .then(|| watch.report(&sim));
    let a = scenario.params.bit.radius;
    let w = sim.window().expect("the scenario sets a window");
    let layers = w.layer_summaries(a);
    let whole_periods = (w.periods > 0).then(|| (w.periods, w.whole_periods.summary(a)));
    let summary = sim.summary();
    // A run stopped early by a rule has no settled second half to compare.
    let half = first_half.filter(|_| sim.time() >= w1.min(scenario.duration));
    let mut warnings = no_effect::warnings(scenario);
    warnings.extend(trust::warnings(&summary, half.as_ref(), sim.solver_stats()));
    Ok(RunReport {
        summary,
        energy: *sim.energy(),
        window: {
            let (a, b) = scenario.window.unwrap_or((0.0, scenario.duration));
            (a, b.min(sim.time()))
        },
        layers,
        whole_periods,
        wall_seconds: start.elapsed().as_secs_f64(),
        bit_run,
        warnings,
        bha: (scenario.bha.clone(), scenario.string_weight()),
        profiles,
    })
}
