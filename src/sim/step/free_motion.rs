//! Phase 2 of the step: the smooth forces on the bodies at the midpoint and the free
//! velocity they give without any set-valued force. Forces of further bodies coupled to the
//! lumped ones (a distributed pipe, say) belong here, added to `forces.generalized` before
//! the free velocity is formed.

use super::midpoint::Midpoint;
use crate::model::string::{SmoothForces, StringModel};
use nalgebra::Vector3;

/// The smooth forces and the free motion of one step.
#[derive(Debug, Clone, Copy)]
pub(super) struct FreeMotion {
    /// Smooth generalized forces at the midpoint.
    pub(super) forces: SmoothForces,
    /// Free velocity `v + h M^-1 Q`.
    pub(super) v_free: Vector3<f64>,
}

impl FreeMotion {
    /// The free motion of a step of length `h` through the midpoint `mid`.
    #[inline]
    pub(super) fn new(m: &StringModel, mid: &Midpoint, h: f64) -> Self {
        let forces = m.smooth_forces(
            &mid.z_mid,
            &mid.v,
            mid.phi_td_mid,
            mid.hookload,
            mid.law.wob_cutting,
        );
        let v_free = mid.v + m.mass_inv * (forces.generalized * h);
        FreeMotion { forces, v_free }
    }
}
