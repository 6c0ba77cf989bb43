//! When a run's numbers cannot be trusted: the warnings every summary and sweep row
//! carries (`summary.json`'s `warnings`, printed by the command line), after those of
//! [`super::no_effect`] (parameters set without effect). Each names what it saw and why it
//! matters; none stops a run.
//!
//! - The contact solve stopped at its sweep cap on more than [`CAPPED_SHARE`] of the steps:
//!   its set-valued forces are not converged there.
//! - The bit was jammed (stuck under a pipe torque its laws cannot resist at rest) for more
//!   than [`FRACTION`] of the window: a defect of the model, not a drilling regime.
//! - The bit was off bottom for more than [`OFF_BOTTOM`] of the window: nothing was drilled
//!   (a hookload above the string's weight, or a bit that never lands).
//! - The bit turned faster than [`SPEED_MULTIPLE`] times the top drive's mean speed, either
//!   way: beyond any drilling motion.
//! - The window is not settled: over its first half the ROP differs from the whole
//!   window's by more than [`DRIFT`], or the stick fraction by more than [`DRIFT`], or the
//!   severity by more than twice [`DRIFT`] of itself (the start-up transient, or a cycle
//!   still growing, is inside it). Relative changes are taken against at least 1e-5 m/s of
//!   ROP and 0.02 of severity (a steady run's severity is round-off).

use crate::measures::Summary;
use crate::sim::SolverStats;

/// Share of steps at the sweep cap past which the solve is not trusted, -.
pub const CAPPED_SHARE: f64 = 1e-3;
/// A jammed time fraction above this is reported, -.
pub const FRACTION: f64 = 1e-3;
/// An off-bottom time fraction above this is "off bottom all window", -.
pub const OFF_BOTTOM: f64 = 0.99;
/// The bit's speed, over the top drive's mean, past which the motion is not drilling, -.
pub const SPEED_MULTIPLE: f64 = 10.0;
/// Relative change of the ROP (and absolute of the stick fraction) between the window's
/// first half and the whole of it past which the window is not settled, -.
pub const DRIFT: f64 = 0.05;

/// The warnings of a run with the window's measures `whole`, those of its first half
/// `first_half` (when the run reached the half), and the solver's counters.
pub fn warnings(whole: &Summary, first_half: Option<&Summary>, stats: SolverStats) -> Vec<String> {
    let mut out = Vec::new();
    if stats.steps > 0 {
        let share = stats.capped as f64 / stats.steps as f64;
        if share > CAPPED_SHARE {
            out.push(format!(
                "the contact solve stopped at its sweep cap (solver.max_iterations) in {:.2} % of the steps: its forces are not converged there",
                100.0 * share
            ));
        }
    }
    if whole.jammed_fraction > FRACTION {
        out.push(format!(
            "the bit is jammed {:.1} % of the window: stuck under a pipe torque its laws cannot resist at rest (a model defect, not a drilling regime)",
            100.0 * whole.jammed_fraction
        ));
    }
    if whole.off_bottom_fraction > OFF_BOTTOM {
        out.push(format!(
            "the bit is off bottom {:.1} % of the window: nothing is drilled (is the hookload above the string's weight?)",
            100.0 * whole.off_bottom_fraction
        ));
    }
    let top = whole.mean_topdrive_speed.abs();
    let fastest = whole.max_bit_speed.abs().max(whole.min_bit_speed.abs());
    if top > 0.0 && fastest > SPEED_MULTIPLE * top {
        out.push(format!(
            "the bit turns at up to {:.0} rpm, {:.0} times the top drive's mean: beyond any drilling motion",
            fastest * 30.0 / std::f64::consts::PI,
            fastest / top
        ));
    }
    if let Some(h) = first_half {
        // Relative to the whole window's, but not to less than a floor: a steady run's
        // severity and a resting bit's ROP are round-off, whose changes say nothing.
        let rop = relative(h.avg_rop, whole.avg_rop, 1e-5);
        let stick = (h.stick_fraction - whole.stick_fraction).abs();
        let severity = relative(h.severity, whole.severity, 0.02);
        if rop > DRIFT || stick > DRIFT || severity > 2.0 * DRIFT {
            out.push(format!(
                "the window is not settled: over its first half the ROP differs by {:.1} %, the stick fraction by {:.3} and the severity by {:.1} % from the whole window's (start the window later or run longer)",
                100.0 * rop,
                stick,
                100.0 * severity
            ));
        }
    }
    out
}

/// `|a - b| / max(|b|, floor)`.
fn relative(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}
