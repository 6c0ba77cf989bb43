//! The measures over a time window (`docs/model.md` 8): in total, per layer and over whole
//! repetitions of a repeating layer sequence, added step by step beside the running
//! measures.

use super::{Measures, StepRecord, Summary, Times};
use serde::{Deserialize, Serialize};

/// The measures over a time window: in total, per layer of the formation's description
/// (slot 0 above the top, slot `k + 1` for layer `k`), and over whole repetitions of a
/// repeating layer sequence only (`docs/model.md` 8: whole layer pairs), the first partial
/// repetition and the last unfinished one left out. Fixed size whatever the duration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WindowMeasures {
    /// Window start, s.
    pub start: f64,
    /// Window end, s.
    pub end: f64,
    /// Over the whole window.
    pub total: Measures,
    /// Per layer slot.
    pub per_layer: Vec<Measures>,
    /// Over the whole repetitions completed so far.
    pub whole_periods: Measures,
    /// Number of whole repetitions in `whole_periods`.
    pub periods: u32,
    /// Per layer slot, over the same whole repetitions as `whole_periods`.
    pub whole_period_layers: Vec<Measures>,
    current_period: Measures,
    current_period_layers: Vec<Measures>,
    seen_period: Option<i64>,
    tracking: bool,
    #[serde(skip)]
    shared: Shared,
}

/// While the window's steps stay inside it and in one layer slot, its `total` is the
/// running measures less their value before its first step (the integrals' difference; its
/// times, summed here step by step, and the bit speed's extremes kept beside), and that
/// slot's measures are the total: they are then not
/// added each step but formed when a step breaks that (it leaves the window, or enters
/// another slot), and whenever the window is read ([`WindowMeasures::settle`]). A window
/// opened on a fresh simulation is so the running measures themselves, bit for bit; a
/// later one differs from the steps' own sum by the sums' round-off. Not saved (a restored
/// window adds every step) and not compared.
#[derive(Debug, Clone, Copy, Default)]
struct Shared {
    /// The total (and the slot) follow the running measures.
    active: bool,
    /// The running measures before the window's first step (none before it).
    base: Option<Measures>,
    /// The times of the window's steps.
    times: Times,
    /// The least and the greatest bit speed of the window's steps.
    extremes: Option<(f64, f64)>,
    /// The one slot the window's steps fell in so far (none before the first).
    slot: Option<usize>,
}

impl PartialEq for Shared {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl WindowMeasures {
    /// An empty window over `[start, end]` for a formation of `layers` layers.
    pub fn new(start: f64, end: f64, layers: usize) -> Self {
        WindowMeasures {
            start,
            end,
            total: Measures::default(),
            per_layer: vec![Measures::default(); layers + 1],
            whole_periods: Measures::default(),
            periods: 0,
            whole_period_layers: vec![Measures::default(); layers + 1],
            current_period: Measures::default(),
            current_period_layers: vec![Measures::default(); layers + 1],
            seen_period: None,
            tracking: false,
            shared: Shared::default(),
        }
    }

    /// [`WindowMeasures::new`] whose total and slot follow the running measures while its
    /// steps stay inside it in one slot ([`Shared`]): pass the running measures before
    /// each step to [`WindowMeasures::add_beside`], and settle before reading.
    pub fn following(start: f64, end: f64, layers: usize) -> Self {
        let mut w = WindowMeasures::new(start, end, layers);
        w.shared.active = true;
        w
    }

    /// Makes the total and the slot that follow the running measures `running` their
    /// values (before the window is read or saved).
    #[inline]
    pub fn settle(&mut self, running: &Measures) {
        if self.shared.active {
            self.copy_running(running);
        }
    }

    fn copy_running(&mut self, running: &Measures) {
        let Some(base) = &self.shared.base else {
            return;
        };
        self.total = running.since(base, &self.shared.times, self.shared.extremes);
        if let Some(slot) = self.shared.slot {
            self.per_layer[slot] = self.total;
        }
    }

    /// [`WindowMeasures::add`] beside the running measures `before` (as they were before
    /// this step): while the window follows them, nothing is added to its total and slot.
    /// Always inlined: the step's two instances (`sim/step/mod.rs`) both call it, and
    /// the inliner then left it a call.
    #[inline(always)]
    pub fn add_beside(
        &mut self,
        t: f64,
        r: &StepRecord,
        layer: i32,
        period: i64,
        before: &Measures,
    ) {
        if self.shared.active {
            let inside = t >= self.start && t <= self.end;
            if !inside && self.shared.base.is_none() {
                return; // before the window
            }
            let slot = self.slot(layer);
            if inside && self.shared.slot.is_none_or(|s| s == slot) {
                self.shared.base.get_or_insert(*before);
                self.shared.times.add(r);
                let speed = r.bit_speed;
                // As `Measures::add` keeps them: a NaN speed leaves them, ties keep the old.
                let (lo, hi) = self.shared.extremes.get_or_insert((speed, speed));
                if speed < *lo {
                    *lo = speed;
                }
                if speed > *hi {
                    *hi = speed;
                }
                self.shared.slot = Some(slot);
                self.track_periods(r, slot, period);
                return;
            }
            // The first step past the window or in another slot: from here on the window
            // adds its own steps.
            self.copy_running(before);
            self.shared.active = false;
        }
        self.add(t, r, layer, period);
    }

    fn slot(&self, layer: i32) -> usize {
        (layer + 1).clamp(0, self.per_layer.len() as i32 - 1) as usize
    }

    /// The measures of every layer slot the bit drilled in, as `(layer index, measures)`
    /// with -1 above the formation's top; `bit_radius` for the MSE.
    pub fn layer_summaries(&self, bit_radius: f64) -> Vec<(i32, Summary)> {
        self.per_layer
            .iter()
            .enumerate()
            .filter(|(_, m)| m.duration() > 0.0)
            .map(|(slot, m)| (slot as i32 - 1, m.summary(bit_radius)))
            .collect()
    }

    /// Like [`WindowMeasures::layer_summaries`], over the whole repetitions only: the same
    /// stretch of time as `whole_periods`, so that the layers' drilled depths and durations
    /// add up to its own.
    pub fn whole_period_layer_summaries(&self, bit_radius: f64) -> Vec<(i32, Summary)> {
        self.whole_period_layers
            .iter()
            .enumerate()
            .filter(|(_, m)| m.duration() > 0.0)
            .map(|(slot, m)| (slot as i32 - 1, m.summary(bit_radius)))
            .collect()
    }

    /// Adds a step whose midpoint is at `t`, drilled in layer `layer` of repetition `period`.
    /// Always inlined (as [`WindowMeasures::add_beside`]).
    #[inline(always)]
    pub fn add(&mut self, t: f64, r: &StepRecord, layer: i32, period: i64) {
        if t < self.start || t > self.end {
            return;
        }
        self.total.add(r);
        let slot = self.slot(layer);
        self.per_layer[slot].add(r);
        self.track_periods(r, slot, period);
    }

    /// The whole repetitions' part of [`WindowMeasures::add`].
    #[inline]
    fn track_periods(&mut self, r: &StepRecord, slot: usize, period: i64) {
        match self.seen_period {
            None => self.seen_period = Some(period),
            Some(p) if period > p => {
                if self.tracking {
                    self.whole_periods.merge(&self.current_period);
                    for (whole, current) in self
                        .whole_period_layers
                        .iter_mut()
                        .zip(&self.current_period_layers)
                    {
                        whole.merge(current);
                    }
                    self.periods += 1;
                }
                self.tracking = true;
                self.current_period = Measures::default();
                self.current_period_layers
                    .iter_mut()
                    .for_each(|m| *m = Measures::default());
                self.seen_period = Some(period);
            }
            Some(_) => {}
        }
        if self.tracking {
            self.current_period.add(r);
            self.current_period_layers[slot].add(r);
        }
    }
}
