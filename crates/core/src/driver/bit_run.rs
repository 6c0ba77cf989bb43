//! A bit run's stopping rules, checked at every output point, and its report: footage,
//! time, average ROP, the wear flats before and after, energy per metre and what stopped
//! it (`docs/model.md` 14).

use crate::scenario::StopRules;
use crate::sim::Simulation;
use serde::Serialize;
use std::collections::VecDeque;

/// What ended a bit run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StoppedBy {
    /// The run's duration.
    Duration,
    /// `stop.wearflat`.
    Wearflat,
    /// `stop.drilled`.
    Drilled,
    /// `stop.rop_floor`.
    RopFloor,
}

/// The report of a bit run (in `summary.json`'s `bit_run`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BitRun {
    /// Drilled length, m: the bit's depth at the end less at the start.
    pub footage: f64,
    /// Simulated time, s.
    pub time: f64,
    /// Average ROP over the run, m/s.
    pub avg_rop: f64,
    /// Wear-flat length at the start, m.
    pub wearflat_initial: f64,
    /// Wear-flat length at the end, m.
    pub wearflat_final: f64,
    /// Work done at the bit (cutting, the flats' contact and friction, the body) per metre
    /// drilled, J/m (`None` when nothing was drilled).
    pub bit_energy_per_metre: Option<f64>,
    /// Work of the top drive per metre drilled, J/m.
    pub topdrive_energy_per_metre: Option<f64>,
    /// The rule that ended the run.
    pub stopped_by: StoppedBy,
}

/// The rules' watcher over one run.
pub(super) struct Watch {
    rules: StopRules,
    start_depth: f64,
    start_wearflat: f64,
    /// `(time, depth)` at the output points of the ROP floor's trailing window.
    trail: VecDeque<(f64, f64)>,
    pub(super) stopped_by: StoppedBy,
}

impl Watch {
    pub(super) fn new(rules: StopRules, sim: &Simulation) -> Watch {
        Watch {
            rules,
            start_depth: sim.outputs().bit_depth,
            start_wearflat: sim.state().wearflat,
            trail: VecDeque::new(),
            stopped_by: StoppedBy::Duration,
        }
    }

    /// Checks the rules at output time `t`; true when one ends the run.
    pub(super) fn ends_at(&mut self, t: f64, sim: &Simulation) -> bool {
        let depth = sim.outputs().bit_depth;
        let r = self.rules;
        if r.wearflat.is_some_and(|l| sim.state().wearflat >= l) {
            self.stopped_by = StoppedBy::Wearflat;
        } else if r.drilled.is_some_and(|x| depth - self.start_depth >= x) {
            self.stopped_by = StoppedBy::Drilled;
        } else if let Some(floor) = r.rop_floor {
            let window = r.rop_window();
            self.trail.push_back((t, depth));
            // Keep the newest point at or before `t - window` as the window's start.
            while self.trail.len() > 1 && self.trail[1].0 <= t - window {
                self.trail.pop_front();
            }
            let (t0, d0) = self.trail[0];
            if t - t0 >= window && (depth - d0) / (t - t0) < floor {
                self.stopped_by = StoppedBy::RopFloor;
            }
        }
        self.stopped_by != StoppedBy::Duration
    }

    /// The run's report at its end.
    pub(super) fn report(&self, sim: &Simulation) -> BitRun {
        let footage = sim.outputs().bit_depth - self.start_depth;
        let time = sim.time();
        let e = sim.energy();
        let per_metre = |work: f64| (footage > 0.0).then(|| work / footage);
        BitRun {
            footage,
            time,
            avg_rop: footage / time,
            wearflat_initial: self.start_wearflat,
            wearflat_final: sim.state().wearflat,
            bit_energy_per_metre: per_metre(e.cutting + e.wearflat),
            topdrive_energy_per_metre: per_metre(e.topdrive),
            stopped_by: self.stopped_by,
        }
    }
}
