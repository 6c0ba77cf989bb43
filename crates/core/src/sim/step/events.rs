//! Phase 5 of the step: the events the step brought (stick, slip, lift-off, touch-down,
//! depth-of-cut limit reached and left, layer entry, a solve at its sweep cap), read from
//! the flags before and after it, and the solver's counters.

use crate::outputs::{Event, EventKind, EventLog};
use crate::sim::report::Flags;
use crate::sim::SolverStats;
use crate::solver::SolveReport;

/// Records the events between the flags `before` and `after` a step that ended at `t_end`,
/// and counts its solve. Always inlined (as `WindowMeasures::add_beside`).
#[inline(always)]
pub(super) fn record(
    events: &mut EventLog,
    stats: &mut SolverStats,
    (before, after): (&Flags, &Flags),
    report: &SolveReport,
    t_end: f64,
) {
    let layer = after.layer;
    let changes = [
        (before.stuck, after.stuck, EventKind::Stick, EventKind::Slip),
        (
            before.off_bottom,
            after.off_bottom,
            EventKind::LiftOff,
            EventKind::TouchDown,
        ),
        (
            before.doc_limited,
            after.doc_limited,
            EventKind::DocLimitReached,
            EventKind::DocLimitLeft,
        ),
    ];
    for (was, is, on, off) in changes {
        events.push_change((was, is), (on, off), t_end, layer);
    }
    let mut push = |kind| {
        events.push(Event {
            kind,
            time: t_end,
            layer,
        })
    };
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
