//! One Moreau-Jean midpoint step of length `h` from `(z, v)` (`docs/model.md` 7), one phase
//! per file, in this order:
//! 1. [`midpoint`]: positions to the midpoint `z_M = z + h/2 v`, the inputs there, the depth
//!    of cut from the rock surface and the bit-rock law;
//! 2. the pipe chain's whole step (`string.elements >= 2`, `sim/chain.rs`: it has no
//!    set-valued row, so its explicit midpoint update needs nothing of the contact solve),
//!    which gives the pull and torque of its last element on the collars at the midpoint;
//!    [`free_motion`]: the smooth forces on the bodies at `(t_M, z_M, v)`, the chain's
//!    included, and the free velocity `v_free = v + h M^-1 Q`;
//! 3. [`contact`]: all set-valued impulses together on velocity level; at the depth-of-cut
//!    limit the wear-flat row is the bit body's unilateral contact (exact gap rate,
//!    `body_contact`), re-solved at most a few times until its reach covers the solved travel;
//! 4. [`commit`]: `v' = v_free + M^-1 W Lambda`, `z' = z_M + h/2 v'`, the energy ledger, the
//!    measures and the step's report for the outputs, checked finite before anything is
//!    kept;
//! 5. [`events`]: stick, slip, lift-off, touch-down, layer entry and solver-cap events, and
//!    the solver's counters;
//! 6. [`commit`]'s last part: the blade's sweep from the old to the new position cuts the
//!    rock surface (last: an out-of-line call, with nothing of the step live across it).
//!
//! The outputs are formed from the kept state and the last step's report when a public
//! step or advance ends (`sim/report.rs`), not after every internal step.

mod commit;
mod contact;
mod events;
mod free_motion;
#[cfg(test)]
mod locked_tests;
mod midpoint;

use super::{chain, Simulation};
use crate::error::Error;
use crate::model::string::CONTRACTION;

impl Simulation {
    /// One Moreau-Jean midpoint step of length `h`, then the outputs. On a non-finite
    /// result the state is left as it was before the step.
    pub fn step_by(&mut self, h: f64) -> Result<(), Error> {
        self.internal_step(h)?;
        self.refresh_outputs()
    }

    /// One step of length `h` without forming the outputs (the state's outputs stay those
    /// of an earlier step until [`Simulation::refresh_outputs`]). The benchmark model is
    /// the DR with its regulator locked: for a lumped string (no pipe chain) whose lock
    /// holds its exact zeros ([`StringModel::exact_lock`](crate::model::StringModel), set
    /// only for a lumped string) and a state whose contraction and its rate are `+0.0`, the step is
    /// [`Simulation::step_as`]'s locked instance, which does not form the contraction's
    /// arithmetic (the same values, bit for bit); else its general one. (The chain's
    /// step, called from the general instance only, stays inlined there.)
    #[inline]
    pub(super) fn internal_step(&mut self, h: f64) -> Result<(), Error> {
        let (z, v) = (&self.state.position, &self.state.velocity);
        // A step of `h <= 0` (only `step_by` takes one) forms `dz_c = (+0.0) h` as
        // `-0.0`, which the ledger's zero sums may keep: the general instance takes it.
        if self.derived.model.exact_lock
            && (z[CONTRACTION].to_bits() | v[CONTRACTION].to_bits()) == 0
            && h > 0.0
        {
            self.locked_step(h)
        } else {
            self.general_step(h)
        }
    }

    /// [`Simulation::step_as`] with the regulator locked at `c = c' = +0.0`, for a lumped
    /// string.
    #[inline(never)]
    fn locked_step(&mut self, h: f64) -> Result<(), Error> {
        self.step_as::<true>(h)
    }

    /// [`Simulation::step_as`] for any model and state.
    #[inline(never)]
    fn general_step(&mut self, h: f64) -> Result<(), Error> {
        self.step_as::<false>(h)
    }

    /// The step, one source for both models. With `LOCKED` (the premise
    /// [`Simulation::internal_step`] checks) the contraction and its rate are `+0.0` at the
    /// start and stay so: its force is zero (`smooth_forces`), `M^-1` diagonal with a
    /// finite `(c, c)` entry, so `c'`'s free velocity is `+0.0 + (zeros)`, `+0.0`; the
    /// stops are inactive and the contraction's row of `M^-1 W` zero, so its end rate is
    /// `+0.0 + (zeros)`, `+0.0` again, wherever the impulses are finite (elsewhere the step
    /// fails in both instances: `contact/known_layout.rs`, `commit`); and
    /// `c = c_M + h/2 (+0.0) = +0.0` (for `h > 0`: `internal_step` checks it). Each phase
    /// writes those zeros as literals and drops the products with them (each says why the
    /// bits are the same).
    #[inline(always)]
    fn step_as<const LOCKED: bool>(&mut self, h: f64) -> Result<(), Error> {
        let (d, p) = (&self.derived, &self.params);
        let mid =
            midpoint::Midpoint::with_hints::<LOCKED>(d, &self.state, &mut self.input_hints, h);
        let next = &mut self.chain_next;
        let (now, m) = (&self.state.chain, &d.model);
        // A lumped string (`string.elements = 1`) has no chain: no call at all (an
        // out-of-line call that only returns still saves and restores registers).
        let link;
        let free = match d.chain.as_ref() {
            // The locked step is for a lumped string (`internal_step`).
            _ if LOCKED => free_motion::FreeMotion::lumped::<LOCKED>(m, &mid, h),
            None => free_motion::FreeMotion::lumped::<LOCKED>(m, &mid, h),
            chain => {
                link = chain::step(
                    chain,
                    now,
                    next,
                    m,
                    h,
                    &mid.z_mid,
                    mid.phi_td_mid,
                    mid.hookload,
                );
                free_motion::FreeMotion::new::<LOCKED>(m, &mid, &link, h)
            }
        };
        // The locked free motion declines a non-finite `h Q` (its zero products would be
        // NaNs): the general instance takes the whole step (nothing is kept yet; the input
        // hints it moved give the same values again).
        let Some(free) = free else {
            return self.general_step(h);
        };
        let solved = contact::solve::<LOCKED>(d, p, &self.state, &mid, &free, h);
        let (report, flags) =
            commit::end_step::<LOCKED>(d, &mut self.state, next, &mid, &free, &solved, h)?;
        self.report = Some(report);
        events::record(
            &mut self.events,
            &mut self.stats,
            (&self.flags, &flags),
            &solved.report,
            self.state.time,
        );
        self.flags = flags;
        commit::cut_rock(&mut self.state, &mid.z);
        Ok(())
    }
}
