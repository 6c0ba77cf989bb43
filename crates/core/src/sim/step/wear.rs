//! Phase 7 of the step, only with `bit.wear_coefficient > 0`: the wear flats grow by the
//! friction work done on them this step (`docs/model.md` 12), and the bit's laws take the
//! new length for the next step. The step itself used the length it started with: the
//! flats change by a few parts in 1e9 of their length per step, and the ledger books the
//! friction work the step did with the laws it solved, so the energy balance stays exact.

use crate::model::Params;
use crate::sim::build::Derived;
use crate::sim::SimState;

/// Grows the flats of `s` by the friction work `work` (J) done on them in rock of
/// abrasiveness `abrasiveness`: `l^2 += rate A work` (the worn prism's volume grows with
/// the work, Archard), then re-forms the bit's laws.
#[inline]
pub(super) fn grow_flats(
    d: &mut Derived,
    p: &Params,
    s: &mut SimState,
    work: f64,
    abrasiveness: f64,
) {
    let Some(rate) = d.wear_rate else { return };
    if work > 0.0 {
        let l = s.wearflat;
        s.wearflat = (l * l + rate * abrasiveness * work).sqrt();
        d.set_wearflat(p, s.wearflat);
    }
}
