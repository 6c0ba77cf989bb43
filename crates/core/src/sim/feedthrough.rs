//! The outputs that are instantaneous functions of the inputs (`docs/cosimulation.md`,
//! "Directional derivatives"). Of all outputs only three read an input when they are
//! formed (`chain::outputs`): `pipe.speed_top` is the top-drive speed, and for the lumped
//! pipe (`string.elements = 1`) `pipe.speed_middle` is the mean of it and the collars'
//! speed and `surface.tension` is the hookload. Every other output is the state's
//! (positions, velocities, the top drive's angle, the pipe chain, the running measures and
//! energy) or the last step's (the bit's and the stabilizers' forces, impulses over the
//! step divided by it, and the flags of its contact solve).
//!
//! So when an input is set these three are formed again from the new signal (an importer
//! that sets an input and reads the outputs at the same communication point sees them
//! follow it), and their partial derivatives with respect to the inputs are the constants
//! of [`Feedthrough`] (`crates/core/src/outputs.rs`, beside the outputs it describes, so that the
//! variable table can name them without using the simulation): the Jacobian the FMUs' directional derivatives return.

use super::{chain, Simulation};
use crate::model::coordinates::Coords;
use crate::outputs::Feedthrough;

impl Simulation {
    /// The partial derivatives of the outputs with respect to the inputs that are not
    /// zero ([`Feedthrough`]): constants of the pipe's discretization.
    pub fn feedthrough(&self) -> Feedthrough {
        Feedthrough::of(self.derived.chain.is_none(), self.derived.drive.is_none())
    }

    /// Forms again the outputs that follow input `which` (0 hookload, 1 top-drive speed)
    /// directly, from its signal now, by the one formula of the outputs
    /// (`chain::outputs`), keeping every other output. Nothing to do while a step's
    /// outputs are pending: they are formed from the new signal.
    #[inline]
    pub(super) fn reform_feedthrough(&mut self, which: usize) {
        if self.report.is_some() {
            return;
        }
        let s = &self.state;
        let t = s.time;
        let (_, fresh) = chain::outputs(
            self.derived.chain.as_ref(),
            &s.chain,
            &self.derived.model,
            &self.params,
            &Coords::from(s.position),
            &Coords::from(s.velocity),
            s.topdrive_angle,
            self.topdrive_speed_now(),
            s.hookload.at(t),
        );
        let pipe = &mut self.state.outputs.pipe;
        if which == 0 {
            pipe.tension = fresh.tension;
        } else if which == 1 {
            (pipe.speed_top, pipe.speed_middle) = (fresh.speed_top, fresh.speed_middle);
        }
    }
}
