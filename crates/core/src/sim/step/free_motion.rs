//! Phase 2 of the step: the smooth forces on the bodies at the midpoint and the free
//! velocity they give without any set-valued force. With a pipe chain its top node carries
//! the hookload and its last element pulls and turns the collars: `link` adds that to the
//! core's generalized force before the free velocity is formed.

use super::midpoint::Midpoint;
use crate::model::coordinates::Coords;
use crate::model::string::{SmoothForces, StringModel};
use crate::sim::chain::{Link, NO_CHAIN};

/// The smooth forces and the free motion of one step.
#[derive(Debug, Clone, Copy)]
pub(super) struct FreeMotion<'a> {
    /// Smooth generalized forces at the midpoint.
    pub(super) forces: SmoothForces,
    /// Free velocity `v + h M^-1 Q`.
    pub(super) v_free: Coords,
    /// The hookload on the core's upper body, N: all of it without a chain, none with one.
    pub(super) core_hookload: f64,
    /// The chain's midpoint forces on the collars and the top drive.
    pub(super) link: &'a Link,
}

impl<'a> FreeMotion<'a> {
    /// The free motion of a step of length `h` through the midpoint `mid`, with the pipe
    /// chain's forces `link`.
    #[inline]
    pub(super) fn new(m: &StringModel, mid: &Midpoint, link: &'a Link, h: f64) -> Self {
        let core_hookload = link.core_hookload(mid.hookload);
        let forces = link.load_core(m, core_forces(m, mid, core_hookload));
        Self::of_forces(m, mid, forces, core_hookload, link, h)
    }

    /// [`FreeMotion::new`] for a lumped string (`N = 1`, [`NO_CHAIN`]): all the hookload on
    /// the upper body, no force added.
    #[inline]
    pub(super) fn lumped(m: &StringModel, mid: &Midpoint, h: f64) -> FreeMotion<'static> {
        let forces = core_forces(m, mid, mid.hookload);
        FreeMotion::of_forces(m, mid, forces, mid.hookload, &NO_CHAIN, h)
    }

    /// The free velocity `v + h M^-1 Q` of the smooth forces, with what it was formed from.
    #[inline(always)]
    fn of_forces(
        m: &StringModel,
        mid: &Midpoint,
        forces: SmoothForces,
        core_hookload: f64,
        link: &'a Link,
        h: f64,
    ) -> Self {
        let v_free = mid.v + m.mass_inv * (forces.generalized * h);
        FreeMotion {
            forces,
            v_free,
            core_hookload,
            link,
        }
    }
}

/// The core's smooth forces at the midpoint with `core_hookload` on its upper body.
#[inline(always)]
fn core_forces(m: &StringModel, mid: &Midpoint, core_hookload: f64) -> SmoothForces {
    m.smooth_forces(&mid.z_mid, &mid.v, mid.phi_td_mid, core_hookload)
}
