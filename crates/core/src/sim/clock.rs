//! The simulation's clock: the time as a whole number of internal steps from an origin,
//! `time = origin + steps * solver.step` (one product and one sum, never a running sum),
//! so that every way of reaching a grid point gives the same internal steps and the same
//! bits (docs/cosimulation.md 4).
//!
//! An advance ends at a [`Target`]: a point of the grid, when the requested time lies
//! within a few units in the last place (plus the caller's `slack`) of one, reached by
//! whole steps only; or any other time, reached with the last step shortened (or
//! stretched by at most a part in 1e9), where the grid starts anew (its origin that time,
//! no steps yet). A state whose time is not its grid's (made by [`Simulation::step_by`],
//! or restored from a state saved without a grid) starts a grid at its own time.

use super::Simulation;
use crate::error::Error;

/// Where an advance ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// The grid point this many whole steps from the grid's origin.
    Grid(u64),
    /// A time off the grid, s.
    Time(f64),
}

/// Units in the last place a requested time may lie from a grid point and still be it:
/// the rounding of an importer's `t + h`, `k h` or integer nanoseconds, a few ulps.
const SNAP_ULPS: f64 = 4.0;

impl Simulation {
    /// The end of an advance to simulated time `t`: the grid point within `slack` plus
    /// [`SNAP_ULPS`] units in the last place of `t`, if there is one (and the tolerance is
    /// under a quarter step, so that it is the only one); else `t` itself. Refuses a time
    /// before now (beyond that tolerance), or not finite.
    pub fn target(&mut self, t: f64, slack: f64) -> Result<Target, Error> {
        self.sync_clock();
        let (h, s) = (self.params.solver.step, &self.state);
        let backward = Error::BackwardTime {
            now: s.time,
            target: t,
        };
        if !t.is_finite() {
            return Err(backward);
        }
        let k = ((t - s.clock_origin) / h).round();
        if (0.0..9.0e15).contains(&k) {
            let grid = s.clock_origin + k * h;
            let tolerance = slack + SNAP_ULPS * spacing(t.abs().max(grid.abs()));
            if (t - grid).abs() <= tolerance && tolerance < 0.25 * h {
                let k = k as u64;
                return if k >= s.clock_steps {
                    Ok(Target::Grid(k))
                } else {
                    Err(backward)
                };
            }
        }
        if t < s.time {
            return Err(backward);
        }
        Ok(Target::Time(t))
    }

    /// Whether the simulation is at `target` (or past it).
    #[inline]
    pub fn reached(&self, target: Target) -> bool {
        match target {
            Target::Grid(k) => self.state.clock_steps >= k,
            Target::Time(t) => self.state.time >= t,
        }
    }

    /// The simulated time of `target`, s.
    pub fn target_time(&self, target: Target) -> f64 {
        match target {
            Target::Grid(k) => self.state.clock_origin + k as f64 * self.params.solver.step,
            Target::Time(t) => t,
        }
    }

    /// One internal step toward `target` (not reached yet), then the outputs.
    pub fn step_toward(&mut self, target: Target) -> Result<(), Error> {
        self.check_step_moves(self.state.time)?;
        self.internal_step_toward(target)?;
        self.refresh_outputs()
    }

    /// Refuses a step that cannot move the time `t` (its resolution coarsens as it grows:
    /// 2^40 s is 1e-4 s apart).
    #[inline]
    pub(super) fn check_step_moves(&self, t: f64) -> Result<(), Error> {
        if t + self.params.solver.step == t {
            return Err(Error::InvalidInput {
                name: "time".into(),
                value: t,
                reason: "too large for solver.step to advance it".into(),
            });
        }
        Ok(())
    }

    /// One internal step toward `target`, not reached yet: a whole step, or the last one
    /// to an off-grid time, shortened to land on it. The outputs are not formed.
    #[inline]
    pub(super) fn internal_step_toward(&mut self, target: Target) -> Result<(), Error> {
        let h = self.params.solver.step;
        match target {
            Target::Time(t) if t - self.state.time <= h * (1.0 + 1e-9) => {
                self.internal_step(t - self.state.time)?;
                let s = &mut self.state;
                (s.time, s.clock_origin, s.clock_steps) = (t, t, 0);
                Ok(())
            }
            _ => self.whole_step(),
        }
    }

    /// One internal step of the nominal length, on the grid.
    #[inline]
    pub(super) fn whole_step(&mut self) -> Result<(), Error> {
        let h = self.params.solver.step;
        self.internal_step(h)?;
        let s = &mut self.state;
        s.clock_steps += 1;
        s.time = s.clock_origin + s.clock_steps as f64 * h;
        Ok(())
    }

    /// Starts a grid at the current time if the time is not its grid's.
    #[inline]
    pub(super) fn sync_clock(&mut self) {
        let s = &mut self.state;
        if s.clock_origin + s.clock_steps as f64 * self.params.solver.step != s.time {
            (s.clock_origin, s.clock_steps) = (s.time, 0);
        }
    }
}

/// The distance from `x >= 0` to the next larger double.
#[inline]
pub(super) fn spacing(x: f64) -> f64 {
    f64::from_bits(x.to_bits() + 1) - x
}
