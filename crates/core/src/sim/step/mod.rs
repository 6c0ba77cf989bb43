//! One Moreau-Jean midpoint step of length `h` from `(z, v)` (`docs/model.md` 7), one phase
//! per file, in this order:
//! 1. [`midpoint`]: positions to the midpoint `z_M = z + h/2 v`, the inputs there, the depth
//!    of cut from the rock surface and the bit-rock law;
//! 2. the pipe chain's whole step (`string.elements >= 2`, `sim/chain.rs`: it has no
//!    set-valued row, so its explicit midpoint update needs nothing of the contact solve),
//!    which gives the pull and torque of its last element on the collars at the midpoint;
//!    [`free_motion`]: the smooth forces on the bodies at `(t_M, z_M, v)`, the chain's
//!    included, and the free velocity `v_free = v + h M^-1 Q`;
//!    [`drive`] (a top drive with inertia only): the motor's new speed and the top
//!    drive's end angle, from the pipe's torque on it at the midpoint;
//! 3. [`contact`]: all set-valued impulses together on velocity level (the bit's cutting,
//!    contact and friction rows, `bit_rows`); at the depth-of-cut limit the contact row is
//!    the bit body's unilateral contact (`body_contact`), re-solved at most a few times
//!    until its reach covers the solved travel;
//! 4. [`commit`]: `v' = v_free + M^-1 W Lambda`, `z' = z_M + h/2 v'`, the energy ledger, the
//!    measures and the step's report for the outputs, checked finite before anything is
//!    kept;
//! 5. [`events`]: stick, slip, lift-off, touch-down, layer entry and solver-cap events, and
//!    the solver's counters;
//! 6. [`commit`]'s last part: the blade's sweep from the old to the new position cuts the
//!    rock surface (last: an out-of-line call, with nothing of the step live across it);
//! 7. [`wear`] (only with `bit.wear_coefficient > 0`): the wear flats grow by the friction
//!    work done on them, for the next step's laws.
//!
//! The outputs are formed from the kept state and the last step's report when a public
//! step or advance ends (`sim/report.rs`), not after every internal step.

mod commit;
mod contact;
mod drive;
mod events;
mod free_motion;
mod midpoint;
mod wear;

use super::{chain, Simulation};
use crate::error::Error;

impl Simulation {
    /// One Moreau-Jean midpoint step of length `h`, then the outputs. On a non-finite
    /// result the state is left as it was before the step.
    pub fn step_by(&mut self, h: f64) -> Result<(), Error> {
        self.internal_step(h)?;
        self.refresh_outputs()
    }

    /// One step of length `h` without forming the outputs (the state's outputs stay those
    /// of an earlier step until [`Simulation::refresh_outputs`]): the phases in order.
    pub(super) fn internal_step(&mut self, h: f64) -> Result<(), Error> {
        let (d, p) = (&self.derived, &self.params);
        let mut mid = midpoint::Midpoint::with_hints(d, &self.state, &mut self.input_hints, h);
        let next = &mut self.chain_next;
        let (now, m) = (&self.state.chain, &d.model);
        let link;
        let free = match d.chain.as_ref() {
            None => free_motion::FreeMotion::lumped(m, &mid, h),
            chain => {
                link = chain::step(
                    chain,
                    &mut self.chain_factors,
                    now,
                    next,
                    m,
                    h,
                    &mid.z_mid,
                    mid.phi_td_mid,
                    mid.hookload,
                );
                free_motion::FreeMotion::new(m, &mid, &link, h)
            }
        };
        let drive = d.drive.as_ref().map(|drive| {
            let load = drive::load_torque(&free, d.chain.is_some());
            (drive::advance(drive, &self.state, &mut mid, load, h), load)
        });
        let solved = contact::solve(d, p, &self.state, &mid, &free, h);
        let was_limited = self.flags.doc_limited;
        let (report, flags) = commit::end_step(
            d,
            &mut self.state,
            next,
            &mid,
            &free,
            &solved,
            drive,
            was_limited,
            h,
        )?;
        self.report = Some(report);
        let report = &report;
        events::record(
            &mut self.events,
            &mut self.stats,
            (&self.flags, &flags),
            &solved.report,
            self.state.time,
        );
        self.flags = flags;
        commit::cut_rock(&mut self.state, &mid.z);
        if self.derived.wear_rate.is_some() {
            let turned = self.state.position[crate::model::string::BIT_ANGLE]
                - mid.z[crate::model::string::BIT_ANGLE];
            let work = report.bit.tob_friction * turned;
            let abrasiveness = match &self.derived.homogeneous {
                Some((rock, _)) => rock.abrasiveness(),
                None => {
                    let depth = mid.z_mid[crate::model::string::BIT_AXIAL];
                    self.derived.formation.under_bit(depth).abrasiveness()
                }
            };
            wear::grow_flats(
                &mut self.derived,
                &self.params,
                &mut self.state,
                work,
                abrasiveness,
            );
        }
        Ok(())
    }
}
