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
                    return Ok(Settled {
                        summary,
                        layers,
                        change,
                        converged: false,
                        transient,
                        window: target,
                        by_periods: true,
                    });
                }
                sim.advance_to(sim.time() + 1.0)?;
            }
        } else {
            sim.advance_to(transient + target)?;
        }
        let (summary, layers) = snapshot(&sim);
        if let Some(p) = &previous {
            let c = change(p, &summary);
            if c < CONVERGED || 2.0 * target > max_window {
                return Ok(Settled {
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
