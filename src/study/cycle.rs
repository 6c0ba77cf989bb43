//! The torsional cycle of a run, for comparing strings: the bit speed's period, the mean
//! time between sticks and the stick-slip severity over a window after a transient.

use crate::error::Error;
use crate::outputs::EventKind;
use crate::scenario::Scenario;

/// The torsional cycle of one run: the bit speed's period (mean time between its upward
/// swings, sampled every 10 ms: from below its mean less a quarter of its range to above
/// the mean plus a quarter, so that the slip phase's faster ripple does not count), the mean
/// time between sticks, and the swing over twice the top-drive speed.
#[derive(Debug, Clone, Copy)]
pub struct Cycle {
    /// Period of the bit speed, s (NaN without two crossings).
    pub period: f64,
    /// Mean time between successive sticks, s (NaN without two sticks).
    pub stick_period: f64,
    /// Severity `(max - min bit speed) / (2 Omega_0)`.
    pub severity: f64,
}

/// The cycle of `sc` over `window` seconds after `transient` seconds (bit speed sampled
/// every 10 ms).
pub fn cycle(sc: &Scenario, transient: f64, window: f64) -> Result<Cycle, Error> {
    let mut sim = sc.build()?;
    sim.advance_to(transient)?;
    sim.set_window(transient, transient + window);
    sim.clear_events();
    let mut sticks = Vec::new();
    let mut speeds = Vec::new();
    for k in 1..=(window * 100.0).round() as usize {
        let t = transient + k as f64 * 0.01;
        sim.advance_to(t)?;
        speeds.push((t, sim.outputs().bit_speed));
        sticks.extend(
            sim.events()
                .events()
                .iter()
                .filter(|e| e.kind == EventKind::Stick)
                .map(|e| e.time),
        );
        sim.clear_events();
    }
    let mean_interval = |times: &[f64]| {
        if times.len() >= 2 {
            (times[times.len() - 1] - times[0]) / (times.len() - 1) as f64
        } else {
            f64::NAN
        }
    };
    let mean = speeds.iter().map(|s| s.1).sum::<f64>() / speeds.len() as f64;
    let (lo, hi) = speeds
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
            (a.min(s.1), b.max(s.1))
        });
    let band = 0.25 * (hi - lo);
    let mut armed = false;
    let mut ups = Vec::new();
    for &(t, w) in &speeds {
        if w < mean - band {
            armed = true;
        } else if armed && w > mean + band {
            armed = false;
            ups.push(t);
        }
    }
    Ok(Cycle {
        period: mean_interval(&ups),
        stick_period: mean_interval(&sticks),
        severity: sim.summary().severity,
    })
}
