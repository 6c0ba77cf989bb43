//! Phase 5 of the step: the events the step brought (stick, slip, lift-off, touch-down,
//! layer entry, a solve at its sweep cap), read from the outputs before and after it, and
//! the solver's counters.

use crate::outputs::{Event, EventKind, EventLog, Outputs};
use crate::sim::SolverStats;
use crate::solver::SolveReport;

/// Records the events between the outputs `before` and `after` of a step that ended at
/// `t_end`, and counts its solve.
#[inline]
pub(super) fn record(
    events: &mut EventLog,
    stats: &mut SolverStats,
    before: &Outputs,
    after: &Outputs,
    report: &SolveReport,
    t_end: f64,
) {
    let layer = after.layer;
    let mut push = |kind| {
        events.push(Event {
            kind,
            time: t_end,
            layer,
        })
    };
    if after.stuck != before.stuck {
        push(if after.stuck {
            EventKind::Stick
        } else {
            EventKind::Slip
        });
    }
    if after.off_bottom != before.off_bottom {
        push(if after.off_bottom {
            EventKind::LiftOff
        } else {
            EventKind::TouchDown
        });
    }
    if after.layer != before.layer {
        push(EventKind::LayerEntry);
    }
    stats.steps += 1;
    stats.sweeps += report.sweeps as u64;
    if !report.converged {
        stats.capped += 1;
        push(EventKind::SolverCap);
    }
}
