//! The performance measures of `docs/model.md` 8 (paper 001 eqs. 19-24), accumulated step by
//! step over a time window: averages are integrals divided by the window's length.

use serde::{Deserialize, Serialize};

/// What one time step contributes to the measures.
#[derive(Debug, Clone, Copy, Default)]
pub struct StepRecord {
    /// Step length, s.
    pub dt: f64,
    /// Bit displacement over the step, m.
    pub drilled: f64,
    /// Cutting and friction parts of the weight and torque on bit during the step.
    pub wob_cutting: f64,
    /// Wear-flat contact force, N.
    pub wob_contact: f64,
    /// Cutting torque, N m.
    pub tob_cutting: f64,
    /// Friction torque, N m.
    pub tob_friction: f64,
    /// Work done on the rock at the bit during the step, J.
    pub bit_work: f64,
    /// Bit angular velocity at the end of the step, rad/s.
    pub bit_speed: f64,
    /// Top-drive speed at the step's midpoint, rad/s.
    pub topdrive_speed: f64,
    /// Applied weight `W_s - H_0` at the step's midpoint, N.
    pub applied_weight: f64,
    /// Torsionally stuck at the end of the step.
    pub stuck: bool,
    /// Off bottom during the step.
    pub off_bottom: bool,
    /// At the depth-of-cut limit during the step (at its midpoint).
    pub doc_limited: bool,
}

/// Integrals over a window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Measures {
    time: f64,
    drilled: f64,
    wob_cutting: f64,
    wob_contact: f64,
    tob_cutting: f64,
    tob_friction: f64,
    bit_work: f64,
    topdrive_speed: f64,
    applied_weight: f64,
    stuck_time: f64,
    off_bottom_time: f64,
    doc_limited_time: f64,
    /// Extremes of the bit speed; meaningful once `time > 0` (finite, so that the state
    /// serializes to any format).
    min_speed: f64,
    max_speed: f64,
}

impl Default for Measures {
    fn default() -> Self {
        Measures {
            time: 0.0,
            drilled: 0.0,
            wob_cutting: 0.0,
            wob_contact: 0.0,
            tob_cutting: 0.0,
            tob_friction: 0.0,
            bit_work: 0.0,
            topdrive_speed: 0.0,
            applied_weight: 0.0,
            stuck_time: 0.0,
            off_bottom_time: 0.0,
            doc_limited_time: 0.0,
            min_speed: 0.0,
            max_speed: 0.0,
        }
    }
}

/// The measures of one window, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Summary {
    /// Window length, s.
    pub duration: f64,
    /// Depth drilled in the window, m.
    pub drilled_depth: f64,
    /// Average rate of penetration `<U_b'>`, m/s.
    pub avg_rop: f64,
    /// Drilling efficiency `<T_c> / (<T_c> + <T_f>)`, -.
    pub efficiency: f64,
    /// Cutting force ratio `<W_c> / (<W_c> + <W_f>)`, -.
    pub cutting_force_ratio: f64,
    /// Contact force ratio `<W_f> / (<W_c> + <W_f>)`, -.
    pub contact_force_ratio: f64,
    /// Mechanical specific energy, Pa (`None` when nothing was drilled).
    pub mse: Option<f64>,
    /// Fraction of the time the bit is torsionally stuck, -.
    pub stick_fraction: f64,
    /// Fraction of the time the bit is off bottom, -.
    pub off_bottom_fraction: f64,
    /// Fraction of the time the depth of cut is at the limit `bit.doc_limit`, -.
    pub doc_limited_fraction: f64,
    /// Stick-slip severity `(max Phi_b' - min Phi_b') / (2 <Omega_0>)`, -.
    pub severity: f64,
    /// Mean applied weight `W_0 = W_s - H_0`, N.
    pub applied_weight: f64,
    /// Mean weight on bit `<W_c + W_f>`, N.
    pub mean_wob: f64,
    /// Mean torque on bit `<T_c + T_f>`, N m.
    pub mean_tob: f64,
    /// Mean top-drive speed, rad/s.
    pub mean_topdrive_speed: f64,
    /// Minimum and maximum bit speed, rad/s.
    pub min_bit_speed: f64,
    /// Maximum bit speed, rad/s.
    pub max_bit_speed: f64,
}

fn ratio(a: f64, b: f64) -> f64 {
    if a + b != 0.0 {
        a / (a + b)
    } else {
        0.0
    }
}

impl Measures {
    /// True when every integral (and extreme) is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        crate::outputs::all_finite([
            self.time,
            self.drilled,
            self.wob_cutting,
            self.wob_contact,
            self.tob_cutting,
            self.tob_friction,
            self.bit_work,
            self.topdrive_speed,
            self.applied_weight,
            self.stuck_time,
            self.off_bottom_time,
            self.doc_limited_time,
            self.min_speed,
            self.max_speed,
        ])
    }

    /// Adds one step.
    #[inline]
    pub fn add(&mut self, r: &StepRecord) {
        self.time += r.dt;
        self.drilled += r.drilled;
        self.wob_cutting += r.wob_cutting * r.dt;
        self.wob_contact += r.wob_contact * r.dt;
        self.tob_cutting += r.tob_cutting * r.dt;
        self.tob_friction += r.tob_friction * r.dt;
        self.bit_work += r.bit_work;
        self.topdrive_speed += r.topdrive_speed * r.dt;
        self.applied_weight += r.applied_weight * r.dt;
        if r.stuck {
            self.stuck_time += r.dt;
        }
        if r.off_bottom {
            self.off_bottom_time += r.dt;
        }
        if r.doc_limited {
            self.doc_limited_time += r.dt;
        }
        if self.time == r.dt {
            (self.min_speed, self.max_speed) = (r.bit_speed, r.bit_speed);
        } else {
            self.min_speed = self.min_speed.min(r.bit_speed);
            self.max_speed = self.max_speed.max(r.bit_speed);
        }
    }

    /// Adds another window's integrals (a later stretch of time).
    pub fn merge(&mut self, o: &Measures) {
        self.time += o.time;
        self.drilled += o.drilled;
        self.wob_cutting += o.wob_cutting;
        self.wob_contact += o.wob_contact;
        self.tob_cutting += o.tob_cutting;
        self.tob_friction += o.tob_friction;
        self.bit_work += o.bit_work;
        self.topdrive_speed += o.topdrive_speed;
        self.applied_weight += o.applied_weight;
        self.stuck_time += o.stuck_time;
        self.off_bottom_time += o.off_bottom_time;
        self.doc_limited_time += o.doc_limited_time;
        if o.time > 0.0 {
            if self.time == o.time {
                (self.min_speed, self.max_speed) = (o.min_speed, o.max_speed);
            } else {
                self.min_speed = self.min_speed.min(o.min_speed);
                self.max_speed = self.max_speed.max(o.max_speed);
            }
        }
    }

    /// Length of the window so far, s.
    pub fn duration(&self) -> f64 {
        self.time
    }

    /// Average rate of penetration so far, m/s (0 for an empty window).
    pub fn avg_rop(&self) -> f64 {
        if self.time > 0.0 {
            self.drilled / self.time
        } else {
            0.0
        }
    }

    /// Drilling efficiency so far (0 before any torque).
    pub fn efficiency(&self) -> f64 {
        ratio(self.tob_cutting, self.tob_friction)
    }

    /// Mechanical specific energy so far, Pa, given the bit radius; `None` before the bit
    /// has drilled forward.
    pub fn mse(&self, bit_radius: f64) -> Option<f64> {
        if self.drilled > 0.0 {
            Some(self.bit_work / (std::f64::consts::PI * bit_radius * bit_radius * self.drilled))
        } else {
            None
        }
    }

    /// All measures of the window.
    pub fn summary(&self, bit_radius: f64) -> Summary {
        let t = self.time;
        let avg = |x: f64| if t > 0.0 { x / t } else { 0.0 };
        let mean_speed = avg(self.topdrive_speed);
        let (min_s, max_s) = (self.min_speed, self.max_speed);
        Summary {
            duration: t,
            drilled_depth: self.drilled,
            avg_rop: self.avg_rop(),
            efficiency: self.efficiency(),
            cutting_force_ratio: ratio(self.wob_cutting, self.wob_contact),
            contact_force_ratio: ratio(self.wob_contact, self.wob_cutting),
            mse: self.mse(bit_radius),
            stick_fraction: avg(self.stuck_time),
            off_bottom_fraction: avg(self.off_bottom_time),
            doc_limited_fraction: avg(self.doc_limited_time),
            severity: if mean_speed != 0.0 {
                (max_s - min_s) / (2.0 * mean_speed.abs())
            } else {
                0.0
            },
            applied_weight: avg(self.applied_weight),
            mean_wob: avg(self.wob_cutting + self.wob_contact),
            mean_tob: avg(self.tob_cutting + self.tob_friction),
            mean_topdrive_speed: mean_speed,
            min_bit_speed: min_s,
            max_bit_speed: max_s,
        }
    }
}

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

/// While every step since a window was opened on a fresh simulation fell inside it, and in
/// one layer slot, the window's `total` and that slot's measures are the running measures
/// themselves (the same records added in the same order from zero): they are then not
/// added again each step but copied from the running measures when a step breaks that, and
/// whenever the window is read ([`WindowMeasures::settle`]). Only a saving, never a result:
/// not saved (a restored window adds every step) and not compared.
#[derive(Debug, Clone, Copy, Default)]
struct Shared {
    /// The total (and the slot) follow the running measures.
    active: bool,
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

    /// [`WindowMeasures::new`] on a simulation that has not stepped yet (its running
    /// measures empty): the window's total and slot follow the running measures while every
    /// step falls inside it in one slot (pass the running measures before each step to
    /// [`WindowMeasures::add_beside`], and settle before reading).
    pub fn from_the_start(start: f64, end: f64, layers: usize) -> Self {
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
        self.total = *running;
        if let Some(slot) = self.shared.slot {
            self.per_layer[slot] = *running;
        }
    }

    /// [`WindowMeasures::add`] beside the running measures `before` (as they were before
    /// this step): while the window follows them, nothing is added to its total and slot.
    #[inline]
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
            let slot = self.slot(layer);
            if inside && self.shared.slot.is_none_or(|s| s == slot) {
                self.shared.slot = Some(slot);
                self.track_periods(r, slot, period);
                return;
            }
            // The first step outside the window or in another slot: from here on the
            // window adds its own steps.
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
    #[inline]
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
