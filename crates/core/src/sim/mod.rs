//! The simulation: its state, stepping to a time with the last step shortened, energy
//! bookkeeping and the performance measures. Building one is in `build`, the Moreau-Jean
//! midpoint step (`docs/model.md` 7) in `step`, one phase per file, and the outputs in
//! `report`.
//!
//! `M`, `W` and `G = W^T M^-1 W` are constant and factored once; only a step at the
//! depth-of-cut limit turns the wear-flat column and forms its own `G` (on the stack). A
//! step allocates nothing.

use crate::energy::EnergyLedger;
use crate::error::Error;
use crate::inputs::{InputSignal, RowHint};
use crate::measures::{Summary, WindowMeasures};
use crate::model::formation::Formation;
use crate::model::stationary::{stationary, Stationary};
use crate::model::string::*;
use crate::model::Params;
use crate::outputs::{EventLog, Outputs};
use crate::variables::InputId;

mod bit_rows;
mod body_contact;
mod build;
mod chain;
mod chain_energy;
mod chain_implicit;
mod chain_profile;
pub use chain_profile::{profile_rows, PipeProfile, PROFILE_COLUMNS};
mod chain_wall;
pub mod clock;
mod feedthrough;
mod report;
mod rows;
mod state;
mod step;

pub use crate::outputs::Feedthrough;
pub use crate::outputs::PipeOutputs;
use build::{check_signal, Derived};
pub use chain::ChainState;
pub use clock::Target;
use report::{Flags, StepReport};
pub use state::SimState;

/// Fresh lookup hints for the state's hookload and top-drive speed.
fn input_hints(s: &SimState) -> [RowHint; 2] {
    [
        RowHint::for_signal(&s.hookload),
        RowHint::for_signal(&s.topdrive_speed),
    ]
}

/// Counters of the prox solver's work, for diagnostics and benchmarks.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SolverStats {
    /// Steps taken.
    pub steps: u64,
    /// Gauss-Seidel sweeps over all steps.
    pub sweeps: u64,
    /// Steps whose solve stopped at the sweep cap.
    pub capped: u64,
}

/// A running drill-string simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Params,
    derived: Derived,
    state: SimState,
    events: EventLog,
    stats: SolverStats,
    /// Scratch for the pipe chain's next state (`string.elements >= 2`), swapped in when a
    /// step commits: a step allocates nothing.
    chain_next: ChainState,
    /// The implicit pipe chain's elimination for the last step length (empty otherwise).
    chain_factors: chain_implicit::Factors,
    /// The report of the last internal step while its outputs are not yet formed (they
    /// are when a public step or advance ends).
    report: Option<StepReport>,
    /// The flags after the last step (or of the initial or restored outputs), for the
    /// next step's events.
    flags: Flags,
    /// Lookup hints of the hookload and the top-drive speed (renewed with the signals).
    input_hints: [RowHint; 2],
}

impl Simulation {
    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// The changing state.
    pub fn state(&self) -> &SimState {
        &self.state
    }
    /// Replaces the changing state; the parameters stay. Refuses (and keeps its own state)
    /// a state that cannot run under them: a non-finite number (a measure window may be
    /// open, its start `-inf`, its end `+inf`), a time a step no longer advances, a surface of another
    /// `solver.surface_cells`, a pipe chain that does not fit `string.elements`.
    pub fn set_state(&mut self, state: &SimState) -> Result<(), Error> {
        build::check_state(&self.params, &self.derived, state)?;
        self.restore_state(state);
        Ok(())
    }

    /// [`Simulation::set_state`] without its checks, for a state taken from a simulation of
    /// the same parameters (an FMU state restore: every state a simulation holds passed
    /// them, or was made by its steps, each checked finite), where a walk over every number
    /// would cost more than the restore.
    pub(crate) fn restore_state(&mut self, state: &SimState) {
        self.state.clone_from(state);
        if self.derived.wear_rate.is_some() {
            self.derived.set_wearflat(&self.params, state.wearflat);
        }
        self.report = None;
        self.flags = Flags::of_outputs(&state.outputs);
        self.input_hints = input_hints(&self.state);
        if self.state.surface.floor() == f64::NEG_INFINITY {
            // A deserialized state: its surface's depth bound was not saved.
            self.state.surface.refresh_floor();
        }
    }
    /// Whether the step solves small contact problems (the bit's rows and a regulator stop,
    /// below the depth-of-cut limit, no stabilizer friction) directly by their active set
    /// (the default) or always by the prox solve. Both give the same results to round-off;
    /// the switch is there to compare them.
    pub fn set_direct_solve(&mut self, direct: bool) {
        self.derived.direct_solve = direct;
    }
    /// The lumped mechanical model (`string.elements = 1`; for more elements the lumped
    /// model the chain refines: its weights are the whole string's).
    pub fn model(&self) -> &StringModel {
        self.derived.lumped()
    }
    /// The formation (for locating layer entries inside a step).
    pub fn formation(&self) -> &Formation {
        &self.derived.formation
    }
    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.state.time
    }
    /// The outputs after the last step.
    pub fn outputs(&self) -> &Outputs {
        &self.state.outputs
    }
    /// The energy ledger.
    pub fn energy(&self) -> &EnergyLedger {
        &self.state.energy
    }
    /// Events since the last [`Simulation::clear_events`].
    pub fn events(&self) -> &EventLog {
        &self.events
    }
    /// The prox solver's counters since construction.
    pub fn solver_stats(&self) -> SolverStats {
        self.stats
    }
    /// Forgets the recorded events.
    pub fn clear_events(&mut self) {
        self.events.clear();
    }
    /// The stationary state for the current inputs at the current time (homogeneous rock
    /// under the bit now).
    pub fn stationary_now(&self) -> Stationary {
        let t = self.state.time;
        let rock = self
            .derived
            .formation
            .under_bit(self.state.position[BIT_AXIAL]);
        stationary(
            &self.params,
            self.derived.lumped(),
            &rock,
            self.state.hookload.at(t),
            self.state.topdrive_speed.at(t),
        )
    }

    /// Replaces the hookload signal.
    #[inline]
    pub fn set_hookload(&mut self, s: InputSignal) -> Result<(), Error> {
        self.set_input(0, "hookload", s)
    }
    /// Replaces the top-drive speed signal.
    #[inline]
    pub fn set_topdrive_speed(&mut self, s: InputSignal) -> Result<(), Error> {
        self.set_input(1, "topdrive.speed", s)
    }
    /// Sets the hookload to the line `value + slope (t - from)`, N (what a co-simulation
    /// slave sets at every communication point): [`Simulation::set_hookload`] with an
    /// [`InputSignal::Linear`], written in place over a line.
    #[inline]
    pub fn set_hookload_line(&mut self, value: f64, slope: f64, from: f64) -> Result<(), Error> {
        self.set_line::<false>(0, "hookload", (value, slope, from))
    }
    /// Sets the top-drive speed to the line `value + slope (t - from)`, rad/s:
    /// [`Simulation::set_topdrive_speed`] with an [`InputSignal::Linear`].
    #[inline]
    pub fn set_topdrive_speed_line(
        &mut self,
        value: f64,
        slope: f64,
        from: f64,
    ) -> Result<(), Error> {
        self.set_line::<false>(1, "topdrive.speed", (value, slope, from))
    }
    /// Replaces the top drive's motor torque signal (`topdrive.mode = torque`).
    #[inline]
    pub fn set_topdrive_torque(&mut self, s: InputSignal) -> Result<(), Error> {
        self.set_input(2, "topdrive.torque", s)
    }
    /// Sets the motor torque to the line `value + slope (t - from)`, N m.
    #[inline]
    pub fn set_topdrive_torque_line(
        &mut self,
        value: f64,
        slope: f64,
        from: f64,
    ) -> Result<(), Error> {
        self.set_line::<false>(2, "topdrive.torque", (value, slope, from))
    }
    /// The top drive's speed now, rad/s: the input's under the ideal source, else the
    /// motor's.
    #[inline]
    pub(super) fn topdrive_speed_now(&self) -> f64 {
        let s = &self.state;
        if self.derived.drive.is_some() {
            s.drive.speed
        } else {
            s.topdrive_speed.at(s.time)
        }
    }
    /// Replaces input `which` (0 hookload, 1 top-drive speed, 2 motor torque; named `name`
    /// in an error).
    /// Out of line: [`Simulation::set_line`]'s rare way (a line over a table, or a
    /// non-finite line to refuse), kept out of the rig's every set.
    #[inline(never)]
    fn set_input(&mut self, which: usize, name: &str, s: InputSignal) -> Result<(), Error> {
        check_signal(name, &s)?;
        // The motor torque is read once per step, without a hint.
        if let Some(hint) = self.input_hints.get_mut(which) {
            *hint = RowHint::for_signal(&s);
        }
        *self.input_mut(which) = s;
        self.reform_feedthrough(which);
        Ok(())
    }
    /// [`Simulation::set_input`] with a line. Over a line, a finite one is written in
    /// place: no signal built and dropped, and the hint stays a line's (none) — the
    /// general way costs calls that a rig's every cycle would pay. `KNOWN_FINITE`: the
    /// caller has checked the line's numbers ([`Simulation::set_finite_input_line`]).
    #[inline]
    fn set_line<const KNOWN_FINITE: bool>(
        &mut self,
        which: usize,
        name: &str,
        (value, slope, from): (f64, f64, f64),
    ) -> Result<(), Error> {
        let finite = KNOWN_FINITE || (value.is_finite() && slope.is_finite() && from.is_finite());
        match self.input_mut(which) {
            InputSignal::Linear {
                value: v,
                slope: s,
                from: f,
            } if finite => {
                (*v, *s, *f) = (value, slope, from);
                self.reform_feedthrough(which);
                Ok(())
            }
            _ => self.set_input(which, name, InputSignal::Linear { value, slope, from }),
        }
    }
    /// Input `id` set to the line `value + slope (t - from)` whose numbers the caller
    /// knows to be finite (the co-simulation slave, which checked them): over a line,
    /// written in place without checking them again; over a table, the general way
    /// ([`Simulation::set_input`], which checks).
    #[inline]
    pub(crate) fn set_finite_input_line(
        &mut self,
        id: InputId,
        line: (f64, f64, f64),
    ) -> Result<(), Error> {
        debug_assert!(line.0.is_finite() && line.1.is_finite() && line.2.is_finite());
        let name = match id {
            InputId::Hookload => "hookload",
            InputId::TopdriveSpeed => "topdrive.speed",
            InputId::TopdriveTorque => "topdrive.torque",
        };
        self.set_line::<true>(id as usize, name, line)
    }
    /// Input `which`'s signal (0 hookload, 1 top-drive speed, 2 motor torque).
    #[inline]
    fn input_mut(&mut self, which: usize) -> &mut InputSignal {
        match which {
            0 => &mut self.state.hookload,
            1 => &mut self.state.topdrive_speed,
            _ => &mut self.state.topdrive_torque,
        }
    }
    /// The current hookload signal.
    pub fn hookload(&self) -> &InputSignal {
        &self.state.hookload
    }
    /// The current top-drive speed signal.
    pub fn topdrive_speed(&self) -> &InputSignal {
        &self.state.topdrive_speed
    }
    /// The current signal of input `id`.
    pub fn input(&self, id: InputId) -> &InputSignal {
        match id {
            InputId::Hookload => &self.state.hookload,
            InputId::TopdriveSpeed => &self.state.topdrive_speed,
            InputId::TopdriveTorque => &self.state.topdrive_torque,
        }
    }

    /// Averages the measures over `[start, end]` from now on (steps whose midpoint lies in it).
    pub fn set_window(&mut self, start: f64, end: f64) {
        let layers = self.derived.formation.layer_count();
        // The window's total follows the running measures while its steps stay inside it
        // in one layer (settled whenever the outputs are formed).
        self.state.window = Some(WindowMeasures::following(start, end, layers));
    }
    /// The window's measures, per layer and over whole repetitions included.
    pub fn window(&self) -> Option<&WindowMeasures> {
        self.state.window.as_ref()
    }
    /// Measures over the window, or since initialization if none was set.
    pub fn summary(&self) -> Summary {
        let a = self.params.bit.radius;
        match &self.state.window {
            Some(w) => w.total.summary(a),
            None => self.state.running.summary(a),
        }
    }
    /// Measures since initialization.
    pub fn running_summary(&self) -> Summary {
        self.state.running.summary(self.params.bit.radius)
    }

    /// Bytes held by the state, heap included, for checking that memory does not grow
    /// with simulated time.
    pub fn state_bytes(&self) -> usize {
        let table = |s: &InputSignal| match s {
            InputSignal::Table(points) => points.capacity() * std::mem::size_of::<(f64, f64)>(),
            InputSignal::Linear { .. } => 0,
        };
        std::mem::size_of::<SimState>()
            + self.state.surface.heap_bytes()
            + self.state.chain.heap_bytes()
            + table(&self.state.hookload)
            + table(&self.state.topdrive_speed)
            + table(&self.state.topdrive_torque)
    }

    /// Advances to time `target` with the internal step, on the grid of whole steps
    /// ([`clock`]): to the grid point within a few units in the last place of `target`, if
    /// there is one, else with the last step shortened (or stretched by at most a part in
    /// 1e9) to land exactly on `target`. The outputs are formed once, at the end (or after
    /// the last good step, on an error).
    pub fn advance_to(&mut self, target: f64) -> Result<(), Error> {
        self.advance_to_polling(target, || Ok(()))
    }

    /// [`Simulation::advance_to`] that calls `poll` every [`POLL_STEPS`] internal steps
    /// and stops with its error (an interrupt: the Python package's Ctrl-C), the outputs
    /// formed up to the last step. The steps are `advance_to`'s own, the same bits.
    #[inline]
    pub fn advance_to_polling(
        &mut self,
        target: f64,
        poll: impl FnMut() -> Result<(), Error>,
    ) -> Result<(), Error> {
        let target = self.target(target, 0.0)?;
        self.advance_to_target_polling(target, poll)
    }

    /// [`Simulation::advance_to`], a grid point within `slack` (s) more of `target` also
    /// taken for it: for a co-simulation master's time, which carries the rounding of its
    /// own sums ([`Simulation::target`]).
    pub fn advance_to_near(&mut self, target: f64, slack: f64) -> Result<(), Error> {
        let target = self.target(target, slack)?;
        self.advance_to_target(target)
    }

    /// Advances to `target` ([`Simulation::target`]), the outputs formed at the end.
    pub fn advance_to_target(&mut self, target: Target) -> Result<(), Error> {
        self.advance_to_target_polling(target, || Ok(()))
    }

    /// [`Simulation::advance_to_target`], polling as [`Simulation::advance_to_polling`].
    fn advance_to_target_polling(
        &mut self,
        target: Target,
        poll: impl FnMut() -> Result<(), Error>,
    ) -> Result<(), Error> {
        // The outputs are formed after a failed step too (up to the last good one); the
        // step's error wins. (A match, not `Result::and`: no drop of an Ok to call.)
        match self.internal_steps_to(target, poll) {
            Ok(()) => self.refresh_outputs(),
            Err(e) => {
                let _ = self.refresh_outputs();
                Err(e)
            }
        }
    }

    fn internal_steps_to(
        &mut self,
        target: Target,
        mut poll: impl FnMut() -> Result<(), Error>,
    ) -> Result<(), Error> {
        // A step `h` at least the spacing of doubles at the larger of |now| and |target|
        // moves every time between them (the spacing only shrinks toward 0), so it is
        // checked once here, and otherwise before every step.
        let end = self.target_time(target);
        let h = self.params.solver.step;
        let moves_all = h >= clock::spacing(self.state.time.abs().max(end.abs()));
        let mut steps: u32 = 0;
        while !self.reached(target) {
            steps = steps.wrapping_add(1);
            if steps % POLL_STEPS == 0 {
                poll()?;
            }
            if !moves_all {
                self.check_step_moves(self.state.time)?;
            }
            self.internal_step_toward(target)?;
        }
        Ok(())
    }

    /// One internal step of the nominal length, on the grid ([`clock`]).
    pub fn step(&mut self) -> Result<(), Error> {
        self.sync_clock();
        self.check_step_moves(self.state.time)?;
        self.whole_step()?;
        self.refresh_outputs()
    }
}

/// Internal steps between two polls of [`Simulation::advance_to_polling`]: about 2 ms of
/// stepping at 200 ns a step.
pub const POLL_STEPS: u32 = 1 << 13;
