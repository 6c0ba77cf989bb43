//! `drillsim study work-precision`: the error of the performance measures (average ROP,
//! drilling efficiency, stick fraction, stick-slip severity) against the CPU time that buys
//! it, over `solver.step` from 1e-2 to 1e-5 s, for BM and DR, in stick-slip and in steady
//! drilling, each against a reference run at a finer step. This module holds the cases and
//! the runs (the data path the tests use); [`report`] writes the tables, figures and text.

pub mod report;

use super::relative_change;
use super::settle::Cycles;
use crate::error::Error;
use crate::measures::Summary;
use crate::scenario::Scenario;
use crate::InputSignal;

const RPM: f64 = std::f64::consts::PI / 30.0;

/// The internal steps of the study, s: powers of 10 and their halves, coarse to fine.
pub const STEPS: [f64; 7] = [1e-2, 5e-3, 1e-3, 5e-4, 1e-4, 5e-5, 1e-5];
/// The reference run's step, s: four times finer than the finest studied step.
pub const REFERENCE_STEP: f64 = 2.5e-6;
/// Steps at or below this, s, make up the scatter floor of [`CaseData::floor`].
pub const FLOOR_STEP: f64 = 1e-4;
/// `string.D_ta` of the steady cases, N m s/rad: enough torsional damping above the
/// regulator that 150 rpm drills on the stationary state (the default, 50, sticks).
pub const STEADY_DAMPING: f64 = 350.0;
/// Top-drive speed of the steady cases after the ramp, rpm.
pub const STEADY_RPM: f64 = 150.0;
/// Top-drive speed of the DR stick-slip case, rpm: at 40 rpm the DR sticks about 23 % of
/// the time once the cycle has grown (at the default 80 rpm it starts as a torsional
/// oscillation without stick, see [`Regime::DefaultScenario`]).
pub const DR_STICK_SLIP_RPM: f64 = 40.0;

/// Which dynamics a case exercises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// Torsional stick-slip: a long window of the grown limit cycle.
    StickSlip,
    /// Steady drilling reached from a speed change: the top drive ramps from 80 to
    /// [`STEADY_RPM`] over the first second and the string settles on the stationary state.
    Steady,
    /// The default scenario's DR (420 kN, 80 rpm), the run most users start from: a
    /// torsional oscillation without stick over the first minute that grows into
    /// stick-slip by the study's window.
    DefaultScenario,
}

/// One case of the study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// DR (true) or BM.
    pub regulator: bool,
    /// The dynamics.
    pub regime: Regime,
}

/// The cases: BM and DR, each in stick-slip and in steady drilling, and the default DR.
pub const CASES: [Case; 5] = [
    Case {
        regulator: false,
        regime: Regime::StickSlip,
    },
    Case {
        regulator: true,
        regime: Regime::StickSlip,
    },
    Case {
        regulator: false,
        regime: Regime::Steady,
    },
    Case {
        regulator: true,
        regime: Regime::Steady,
    },
    Case {
        regulator: true,
        regime: Regime::DefaultScenario,
    },
];

impl Case {
    /// "BM stick-slip (80 rpm)", "DR steady", ...
    pub fn label(&self) -> String {
        format!(
            "{} {}",
            if self.regulator { "DR" } else { "BM" },
            match (self.regime, self.regulator) {
                (Regime::StickSlip, false) => "stick-slip (80 rpm)".to_string(),
                (Regime::StickSlip, true) => format!("stick-slip ({DR_STICK_SLIP_RPM} rpm)"),
                (Regime::Steady, _) => "steady".to_string(),
                (Regime::DefaultScenario, _) => "default (80 rpm)".to_string(),
            }
        )
    }

    /// The averaging window `(start, end)`, s. Stick-slip and default: the cycle grows
    /// for about 60 s (BM) and 90 s (DR) from the stationary start, so 90 s are dropped and
    /// about 120 s (tens of cycles) averaged, in whole cycles ([`Case::whole_cycles`]).
    /// Steady: the settled state is the same at every step (the discrete stationary state
    /// is the continuous one), so the window starts at 0 and the step's error is that of
    /// the transient after the speed change, over 40 s.
    pub fn window(&self) -> (f64, f64) {
        match self.regime {
            Regime::StickSlip | Regime::DefaultScenario => (90.0, 210.0),
            Regime::Steady => (0.0, 40.0),
        }
    }

    /// Whether the window is taken in whole stick-slip cycles: it opens at the first start
    /// of a cycle (a stick after a slip of at least [`MIN_SLIP`]) after [`Case::window`]'s
    /// start and closes at the first after the end (the first half at the first after the
    /// middle), each to the step. A window of a fixed length cuts a periodic cycle at a
    /// phase that moves with the step, and that part cycle, not the step's error, then set
    /// the stick-slip cases' finest errors.
    pub fn whole_cycles(&self) -> bool {
        self.regime != Regime::Steady
    }

    /// The case's scenario on top of `base`, at internal step `step`.
    pub fn scenario(&self, base: &Scenario, step: f64) -> Scenario {
        let mut sc = base.clone();
        sc.params.regulator.enabled = self.regulator;
        sc.params.solver.step = step;
        match self.regime {
            Regime::StickSlip if self.regulator => {
                sc.topdrive_speed = InputSignal::constant(DR_STICK_SLIP_RPM * RPM);
            }
            Regime::StickSlip | Regime::DefaultScenario => {}
            Regime::Steady => {
                sc.params.string.d_ta = STEADY_DAMPING;
                sc.topdrive_speed =
                    InputSignal::Table(vec![(0.0, 80.0 * RPM), (1.0, STEADY_RPM * RPM)]);
            }
        }
        let (start, end) = self.window();
        sc.duration = end + if self.whole_cycles() { CYCLE_WAIT } else { 0.0 };
        sc.window = Some((start, end));
        sc
    }
}

/// How long past a time a whole-cycle window waits for a cycle to start, s: ten of the
/// study's stick-slip periods (about 3 s). Where none starts, that end is where the wait
/// gave up, `CYCLE_WAIT` past the time ([`Point::whole_cycles`] false).
pub const CYCLE_WAIT: f64 = 30.0;

/// One run of a case at one step.
#[derive(Debug, Clone)]
pub struct Point {
    /// Internal step, s.
    pub step: f64,
    /// CPU time of the run (build and every step), s, on the clock of [`CLOCK`].
    pub cpu_seconds: f64,
    /// Internal steps taken.
    pub steps: u64,
    /// Measures over the whole window.
    pub summary: Summary,
    /// Measures over the window's first half: how far the window's own length limits the
    /// averages (the reference's change between the two is the floor of the study).
    pub first_half: Summary,
    /// The window as run, `(start, end)`, s: [`Case::window`]'s, or its whole cycles.
    pub window: (f64, f64),
    /// The stick-slip cycles the window holds ([`Cycles`], a stick after a slip of at
    /// least [`MIN_SLIP`]), where [`Point::whole_cycles`].
    pub cycles: u32,
    /// Whether each end of the window fell on a cycle's start ([`Case::whole_cycles`] and
    /// one came within [`CYCLE_WAIT`] of each time).
    pub whole_cycles: bool,
}

/// The clock that [`thread_cpu_seconds`] reads, as the report says it.
pub const CLOCK: &str = "CPU time of the thread that ran it (the `cpu-time` crate's thread clock, user + system): time the thread waited for a core on the shared machine is not counted, cache and frequency effects of the other load are";

/// CPU time consumed by the calling thread so far, s (`CLOCK_THREAD_CPUTIME_ID`).
pub fn thread_cpu_seconds() -> f64 {
    cpu_time::ThreadTime::now().as_duration().as_secs_f64()
}

/// Runs `case` on `base` at `step`, on the calling thread.
pub fn run_point(base: &Scenario, case: &Case, step: f64) -> Result<Point, Error> {
    let (start, end) = case.window();
    let middle = 0.5 * (start + end);
    let sc = case.scenario(base, step);
    let cpu0 = thread_cpu_seconds();
    let mut sim = sc.build()?;
    let never = &crate::interrupt::NEVER;
    let mut cycles = Cycles::new(&sim, MIN_SLIP);
    let mut whole = case.whole_cycles();
    // Each end at the cycle start that follows its time, found to the step (one step a
    // piece); else at the time itself, or where the wait for one gave up.
    let mut to_end = |sim: &mut crate::sim::Simulation, t: f64| {
        cycles.advance(sim, t, COUNT_PIECE, false, never)?;
        if whole && !cycles.advance(sim, t + CYCLE_WAIT, step, true, never)? {
            whole = false;
        }
        Ok::<u32, Error>(cycles.starts)
    };
    let before = to_end(&mut sim, start)?;
    let opened = sim.time();
    sim.set_window(opened, f64::INFINITY);
    to_end(&mut sim, middle)?;
    let first_half = sim.summary();
    let after = to_end(&mut sim, end)?;
    let summary = sim.summary();
    let cpu_seconds = thread_cpu_seconds() - cpu0;
    Ok(Point {
        step,
        cpu_seconds,
        steps: (sim.time() / step).round() as u64,
        summary,
        first_half,
        window: (opened, sim.time()),
        cycles: after - before,
        whole_cycles: whole,
    })
}

/// The shortest slip that ends in a new stick-slip cycle, s: far above the milliseconds
/// between the re-sticks of one stick phase, far below the cases' slip phases (about
/// 2.5 s of their 3 s cycles).
pub const MIN_SLIP: f64 = 0.5;

/// Simulated time between two reads of the event log away from a window's ends, s.
const COUNT_PIECE: f64 = 0.1;

/// The measures of the study, in the order of every table: name, unit, and whether its
/// error is relative (else absolute, for a fraction whose reference may be 0).
pub const MEASURES: [(&str, &str, bool); 4] = [
    ("average ROP", "m/h", true),
    ("efficiency", "-", true),
    ("stick fraction", "-", false),
    ("severity", "-", true),
];

/// The four measures of `s` in [`MEASURES`]' order (average ROP in m/h).
pub fn values(s: &Summary) -> [f64; 4] {
    [
        s.avg_rop * 3600.0,
        s.efficiency,
        s.stick_fraction,
        s.severity,
    ]
}

/// The errors of `s` against `reference`: relative `|a - b| / max(|a|, |b|)` for average
/// ROP, efficiency and severity, absolute for the stick fraction.
pub fn errors(s: &Summary, reference: &Summary) -> [f64; 4] {
    let (a, b) = (values(s), values(reference));
    std::array::from_fn(|k| {
        if MEASURES[k].2 {
            relative_change(a[k], b[k])
        } else {
            (a[k] - b[k]).abs()
        }
    })
}

/// The observed order of convergence between steps `h0 > h1` with errors `e0`, `e1`:
/// `ln(e0 / e1) / ln(h0 / h1)` (`None` when an error is 0).
pub fn observed_order(h0: f64, e0: f64, h1: f64, e1: f64) -> Option<f64> {
    (e0 > 0.0 && e1 > 0.0).then(|| (e0 / e1).ln() / (h0 / h1).ln())
}

/// The observed order from three runs at `h`, `h / r`, `h / r^2` without a reference
/// (Richardson): `ln(|a0 - a1| / |a1 - a2|) / ln r`.
pub fn richardson_order(r: f64, a: [f64; 3]) -> Option<f64> {
    observed_order(r, (a[0] - a[1]).abs(), 1.0, (a[1] - a[2]).abs())
}

/// A case's runs: the reference and one point per step of [`STEPS`].
#[derive(Debug, Clone)]
pub struct CaseData {
    /// The case.
    pub case: Case,
    /// The run at [`REFERENCE_STEP`].
    pub reference: Point,
    /// The runs at [`STEPS`], coarse to fine.
    pub points: Vec<Point>,
}

impl CaseData {
    /// The errors of every point against the reference.
    pub fn errors(&self) -> Vec<[f64; 4]> {
        self.points
            .iter()
            .map(|p| errors(&p.summary, &self.reference.summary))
            .collect()
    }

    /// The scatter floor of each measure: the largest error among the runs at steps of
    /// [`FLOOR_STEP`] and finer. Over a finite window of an irregular cycle every run is
    /// its own sample of the cycle, so these runs differ from the reference by about this
    /// much whatever the step; an error below it is not the step's.
    pub fn floor(&self) -> [f64; 4] {
        let e = self.errors();
        std::array::from_fn(|k| {
            self.points
                .iter()
                .zip(&e)
                .filter(|(p, _)| p.step <= FLOOR_STEP)
                .map(|(_, e)| e[k])
                .fold(0.0, f64::max)
        })
    }

    /// The largest step at which it and every finer step keep each of the first three
    /// measures (average ROP, efficiency, stick fraction) within `tolerance` of the
    /// reference, or within the case's [`CaseData::floor`] where that is larger (`None`:
    /// not even the finest).
    pub fn largest_step_within(&self, tolerance: f64) -> Option<f64> {
        let (e, floor) = (self.errors(), self.floor());
        let ok: Vec<bool> = e
            .iter()
            .map(|e| (0..3).all(|k| e[k] <= tolerance.max(floor[k])))
            .collect();
        (0..ok.len())
            .find(|&k| ok[k..].iter().all(|&b| b))
            .map(|k| self.points[k].step)
    }
}

/// Runs every case at every step and at the reference step, in parallel on all cores
/// unless `serial` (each run on one thread, so its thread CPU time is its own).
pub fn run_all(base: &Scenario, serial: bool) -> Result<Vec<CaseData>, Error> {
    let mut jobs: Vec<(usize, f64)> = Vec::new();
    for k in 0..CASES.len() {
        jobs.push((k, REFERENCE_STEP));
        jobs.extend(STEPS.iter().map(|&h| (k, h)));
    }
    let results = super::run_cases(&jobs, serial, "work-precision", |&(k, h)| {
        run_point(base, &CASES[k], h)
    });
    let mut results = results.into_iter();
    let mut out = Vec::new();
    for case in CASES {
        let reference = results.next().expect("one per job")?;
        let points = (0..STEPS.len())
            .map(|_| results.next().expect("one per job"))
            .collect::<Result<Vec<_>, _>>()?;
        out.push(CaseData {
            case,
            reference,
            points,
        });
    }
    Ok(out)
}
