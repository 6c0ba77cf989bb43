//! Averages from a settled state only (issue: "drop the transient, average over whole
//! layer pairs, and show that the averages are converged"). A run drops its transient,
//! then averages over a window that doubles until doubling it changes the average ROP,
//! efficiency and cutting force ratio by less than 1 %.

use super::relative_change;
use crate::error::Error;
use crate::measures::Summary;
use crate::scenario::Scenario;

/// Convergence threshold: doubling the window changes every measure by less than this.
pub const CONVERGED: f64 = 0.01;

/// Settled averages of one run.
#[derive(Debug, Clone)]
pub struct Settled {
    /// Measures over the final (longest) window.
    pub summary: Summary,
    /// Per-layer measures over the same window `(layer index, measures)`: over the same
    /// whole layer repetitions for a repeating formation.
    pub layers: Vec<(i32, Summary)>,
    /// Largest relative change of the measures when the window last doubled.
    pub change: f64,
    /// Whether that change is below [`CONVERGED`].
    pub converged: bool,
    /// Dropped transient, s.
    pub transient: f64,
    /// Final window: seconds, or whole layer repetitions for a repeating formation.
    pub window: f64,
    /// Whether `window` counts whole layer repetitions.
    pub by_periods: bool,
    /// Why the averages may not be trusted, as a run's summary says it
    /// ([`crate::driver::trust`]): the window before the last doubling is the final
    /// window's first half.
    pub warnings: Vec<String>,
}

fn trust(
    whole: &Summary,
    first_half: Option<&Summary>,
    sim: &crate::sim::Simulation,
) -> Vec<String> {
    crate::driver::trust::warnings(whole, first_half, sim.solver_stats())
}

fn change(a: &Summary, b: &Summary) -> f64 {
    relative_change(a.avg_rop, b.avg_rop)
        .max(relative_change(a.efficiency, b.efficiency))
        .max(relative_change(
            a.cutting_force_ratio,
            b.cutting_force_ratio,
        ))
}

/// Settles `scenario` (its duration is ignored): drops `transient` seconds, then averages
/// over `window` seconds, doubling up to `max_window` until converged. For a repeating
/// formation the window is instead `window` whole layer repetitions (the first partial one
/// dropped), doubling up to `max_window` repetitions, within `max_time` seconds.
pub fn settle(
    scenario: &Scenario,
    transient: f64,
    window: f64,
    max_window: f64,
    max_time: f64,
) -> Result<Settled, Error> {
    settle_until(
        scenario,
        transient,
        window,
        max_window,
        max_time,
        &crate::interrupt::NEVER,
    )
}

/// [`settle`] that ends with [`Error::Interrupted`] soon after `stop` is requested (polled
/// as the run advances); the same steps otherwise.
pub fn settle_until(
    scenario: &Scenario,
    transient: f64,
    window: f64,
    max_window: f64,
    max_time: f64,
    stop: &crate::interrupt::Stop,
) -> Result<Settled, Error> {
    let mut sim = scenario.build()?;
    sim.set_window(transient, f64::INFINITY);
    let a = scenario.params.bit.radius;
    let periodic = crate::model::Formation::from_params(&scenario.params)?.repeats();
    let snapshot = |sim: &crate::sim::Simulation| {
        let w = sim.window().expect("window set");
        // Whole layer pairs: the layers' measures over the same pairs as the average.
        let (s, layers) = if periodic {
            (
                w.whole_periods.summary(a),
                w.whole_period_layer_summaries(a),
            )
        } else {
            (w.total.summary(a), w.layer_summaries(a))
        };
        (s, layers)
    };
    let mut target = window;
    let mut previous: Option<Summary> = None;
    loop {
        // Reach the end of the current window.
        if periodic {
            while sim.window().expect("window set").periods < target as u32 {
                if sim.time() >= max_time {
                    let (summary, layers) = snapshot(&sim);
                    let change = previous
                        .as_ref()
                        .map_or(f64::INFINITY, |p| change(p, &summary));
                    let warnings = trust(&summary, previous.as_ref(), &sim);
                    return Ok(Settled {
                        warnings,
                        summary,
                        layers,
                        change,
                        converged: false,
                        transient,
                        window: target,
                        by_periods: true,
                    });
                }
                sim.advance_to_polling(sim.time() + 1.0, || stop.check())?;
            }
        } else {
            sim.advance_to_polling(transient + target, || stop.check())?;
        }
        let (summary, layers) = snapshot(&sim);
        if let Some(p) = &previous {
            let c = change(p, &summary);
            if c < CONVERGED || 2.0 * target > max_window {
                let warnings = trust(&summary, Some(p), &sim);
                return Ok(Settled {
                    warnings,
                    summary,
                    layers,
                    change: c,
                    converged: c < CONVERGED,
                    transient,
                    window: target,
                    by_periods: periodic,
                });
            }
        }
        previous = Some(summary);
        target *= 2.0;
    }
}

/// How finely [`settle_whole_cycles`] looks for a stick, s: a window's ends fall within
/// this of one.
pub const STICK_RESOLUTION: f64 = 0.01;

/// How long [`settle_whole_cycles`] waits for a stick past a window's length, in periods
/// of the torsional pendulum: a low-speed stick-slip cycle sticks for most of its period,
/// which can last several pendulum periods.
pub const STICK_WAIT: f64 = 4.0;

/// The starts of the bit's stick-slip cycles, read from a run's events: a stick that ends a
/// slip of at least `min_slip` s. With `min_slip` 0 every stick is one; above the few
/// milliseconds between a stick phase's re-sticks (the DR's bit chatters as it comes to
/// rest, 8-25 ms apart at 40 rpm), those are not.
pub(crate) struct Cycles {
    min_slip: f64,
    /// Since when the bit has turned, if it does.
    slipping_since: Option<f64>,
    /// Cycle starts seen so far.
    pub(crate) starts: u32,
}

impl Cycles {
    /// A watch from `sim`'s present state: a bit turning now counts as turning from now.
    pub(crate) fn new(sim: &crate::sim::Simulation, min_slip: f64) -> Self {
        Cycles {
            min_slip,
            slipping_since: (!sim.outputs().stuck).then(|| sim.time()),
            starts: 0,
        }
    }

    /// Reads and drains `sim`'s event log (the events since the last read, in order):
    /// whether a cycle started among them.
    fn read(&mut self, sim: &mut crate::sim::Simulation) -> bool {
        use crate::outputs::EventKind;
        let mut started = false;
        for e in sim.events().events() {
            match e.kind {
                EventKind::Slip => self.slipping_since = Some(e.time),
                EventKind::Stick => {
                    if self
                        .slipping_since
                        .is_some_and(|t| e.time - t >= self.min_slip)
                    {
                        self.starts += 1;
                        started = true;
                    }
                    self.slipping_since = None;
                }
                _ => {}
            }
        }
        sim.clear_events();
        started
    }

    /// Advances `sim` in pieces of `piece` (s) to `limit`, or until a cycle starts if
    /// `to_start` (then `true`, the start in the last piece). Each piece holds far fewer
    /// events than the log keeps ([`crate::outputs::EventLog::CAPACITY`]) at the pieces
    /// used here (a step, [`STICK_RESOLUTION`], 0.1 s).
    pub(crate) fn advance(
        &mut self,
        sim: &mut crate::sim::Simulation,
        limit: f64,
        piece: f64,
        to_start: bool,
        stop: &crate::interrupt::Stop,
    ) -> Result<bool, Error> {
        sim.clear_events();
        while sim.time() < limit {
            stop.check()?;
            let before = sim.time();
            sim.advance_to((sim.time() + piece).min(limit))?;
            let started = self.read(sim);
            if to_start && started {
                return Ok(true);
            }
            // A limit a few ulps past a step lands on that step: the time stops moving.
            if sim.time() <= before {
                break;
            }
        }
        Ok(false)
    }
}

/// Advances `sim` in pieces of [`STICK_RESOLUTION`] until the bit sticks (`true`) or the
/// time reaches `limit` (`false`).
fn advance_to_stick(
    sim: &mut crate::sim::Simulation,
    limit: f64,
    stop: &crate::interrupt::Stop,
) -> Result<bool, Error> {
    Cycles::new(sim, 0.0).advance(sim, limit, STICK_RESOLUTION, true, stop)
}

/// [`settle`] over whole stick-slip cycles: after the transient, the window opens at the
/// bit's next stick and every window closes at the first stick after its length, so a
/// periodic cycle's averages carry no partial cycle (which at 14 cycles a window is a few
/// percent). A run that does not stick within [`STICK_WAIT`] `period`s after the transient (steady,
/// oscillating, bouncing without stick) is averaged over plain time windows, as
/// [`settle`] does; so is a repeating formation (whole layer repetitions). `period` (the
/// torsional pendulum's, s) also bounds the wait for a stick past a window's length.
pub fn settle_whole_cycles(
    scenario: &Scenario,
    transient: f64,
    window: f64,
    max_window: f64,
    period: f64,
) -> Result<Settled, Error> {
    settle_whole_cycles_until(
        scenario,
        transient,
        window,
        max_window,
        period,
        &crate::interrupt::NEVER,
    )
}

/// [`settle_whole_cycles`] that ends with [`Error::Interrupted`] soon after `stop` is
/// requested; the same steps otherwise.
pub fn settle_whole_cycles_until(
    scenario: &Scenario,
    transient: f64,
    window: f64,
    max_window: f64,
    period: f64,
    stop: &crate::interrupt::Stop,
) -> Result<Settled, Error> {
    let plain = || settle_until(scenario, transient, window, max_window, f64::INFINITY, stop);
    if crate::model::Formation::from_params(&scenario.params)?.repeats() {
        return plain();
    }
    let mut sim = scenario.build()?;
    sim.advance_to_polling(transient, || stop.check())?;
    let sticks = advance_to_stick(&mut sim, transient + STICK_WAIT * period, stop)?;
    if !sticks {
        return plain();
    }
    let start = sim.time();
    sim.set_window(start, f64::INFINITY);
    let a = scenario.params.bit.radius;
    let mut target = window;
    let mut previous: Option<Summary> = None;
    loop {
        // The last wait for a stick may have run past this window's length already.
        if sim.time() < start + target {
            sim.advance_to_polling(start + target, || stop.check())?;
        }
        // A cycle still open at the window's length closes at its stick, within
        // [`STICK_WAIT`] pendulum periods; past that the window ends mid-cycle, and says so.
        let open_cycle = !advance_to_stick(&mut sim, start + target + STICK_WAIT * period, stop)?;
        let summary = sim.window().expect("window set").total.summary(a);
        let layers = sim.window().expect("window set").layer_summaries(a);
        if let Some(p) = &previous {
            let c = change(p, &summary);
            if c < CONVERGED || 2.0 * target > max_window {
                let mut warnings = trust(&summary, Some(p), &sim);
                if open_cycle {
                    warnings.push(format!(
                        "the window ends mid-cycle: no stick within {STICK_WAIT} pendulum periods ({:.1} s) after its length (a stick-slip cycle that long, or one that stopped sticking)",
                        STICK_WAIT * period
                    ));
                }
                return Ok(Settled {
                    warnings,
                    summary,
                    layers,
                    change: c,
                    converged: c < CONVERGED,
                    transient: start,
                    window: sim.time() - start,
                    by_periods: false,
                });
            }
        }
        previous = Some(summary);
        target *= 2.0;
    }
}
