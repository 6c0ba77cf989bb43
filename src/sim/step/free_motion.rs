//! Phase 2 of the step: the smooth forces on the bodies at the midpoint and the free
//! velocity they give without any set-valued force. With a pipe chain its top node carries
//! the hookload and its last element pulls and turns the collars: `link` adds that to the
//! core's generalized force before the free velocity is formed.

use super::midpoint::Midpoint;
use crate::model::string::{SmoothForces, StringModel};
use crate::sim::chain::{Link, NO_CHAIN};
use nalgebra::Vector3;

/// The smooth forces and the free motion of one step.
#[derive(Debug, Clone, Copy)]
pub(super) struct FreeMotion<'a> {
    /// Smooth generalized forces at the midpoint.
    pub(super) forces: SmoothForces,
    /// Free velocity `v + h M^-1 Q`.
    pub(super) v_free: Vector3<f64>,
    /// The hookload on the core's upper body, N: all of it without a chain, none with one.
    pub(super) core_hookload: f64,
    /// The chain's midpoint forces on the collars and the top drive.
    pub(super) link: &'a Link,
}

impl<'a> FreeMotion<'a> {
    /// The free motion of a step of length `h` through the midpoint `mid`, with the pipe
    /// chain's forces `link` (`LOCKED`: see [`FreeMotion::of_forces`]; `None` only there).
    #[inline]
    pub(super) fn new<const LOCKED: bool>(
        m: &StringModel,
        mid: &Midpoint,
        link: &'a Link,
        h: f64,
    ) -> Option<Self> {
        let core_hookload = link.core_hookload(mid.hookload);
        let forces = link.load_core(m, core_forces::<LOCKED>(m, mid, core_hookload));
        Self::of_forces::<LOCKED>(m, mid, forces, core_hookload, link, h)
    }

    /// [`FreeMotion::new`] for a lumped string (`N = 1`, [`NO_CHAIN`]): the same values,
    /// without testing the link (all the hookload on the upper body, no force added).
    #[inline]
    pub(super) fn lumped<const LOCKED: bool>(
        m: &StringModel,
        mid: &Midpoint,
        h: f64,
    ) -> Option<FreeMotion<'static>> {
        let forces = core_forces::<LOCKED>(m, mid, mid.hookload);
        FreeMotion::of_forces::<LOCKED>(m, mid, forces, mid.hookload, &NO_CHAIN, h)
    }

    /// The free velocity `v + h M^-1 Q` of the smooth forces, with what it was formed from.
    /// Always `Some` but with `LOCKED` (the locked step's premise: `M^-1` diagonal, `c'`
    /// and `Q_c` `+0.0`), where it is `None` for a non-finite `h Q`.
    ///
    /// Locked, `x = h Q` has `x_c = (+0.0) h = +0.0`, and nalgebra's product sums the
    /// columns' terms in order: `(M^-1 x)_k = (m_k0 x_0 + m_k1 x_1) + m_k2 x_2` with every
    /// off-diagonal `m` a zero. For finite `x_0, x_1` those terms are zeros, which leave a
    /// nonzero diagonal term `m_kk x_k` exactly as it is: so where both are nonzero (their
    /// product finite and nonzero proves it, and that both `x` are finite, `m_kk` being
    /// finite and nonzero) `v_k + m_kk x_k` is the product's component, bit for bit, and
    /// `c'`'s is `+0.0 + (zeros)`, `+0.0`. Where a diagonal term is zero (its sign then
    /// depends on the others) the full product is formed; where an `x` is not finite the
    /// zero products are NaNs, which the locked step does not carry: `None`.
    #[inline(always)]
    fn of_forces<const LOCKED: bool>(
        m: &StringModel,
        mid: &Midpoint,
        forces: SmoothForces,
        core_hookload: f64,
        link: &'a Link,
        h: f64,
    ) -> Option<Self> {
        let x = forces.generalized * h;
        let v_free = if LOCKED {
            let inv = &m.mass_inv;
            let (axial, angular) = (inv[(0, 0)] * x[0], inv[(1, 1)] * x[1]);
            let both = axial * angular;
            // Finite and nonzero: `x - x` is `+0.0` for a finite `x`, NaN for an infinite
            // or NaN one (cheaper here than `is_finite`'s mask and bound).
            if both - both == 0.0 && both != 0.0 {
                Vector3::new(mid.v[0] + axial, mid.v[1] + angular, 0.0)
            } else if x[0].is_finite() && x[1].is_finite() {
                let full = mid.v + m.mass_inv * x;
                Vector3::new(full[0], full[1], 0.0)
            } else {
                return None;
            }
        } else {
            mid.v + m.mass_inv * x
        };
        Some(FreeMotion {
            forces,
            v_free,
            core_hookload,
            link,
        })
    }
}

/// The core's smooth forces at the midpoint with `core_hookload` on its upper body.
#[inline(always)]
fn core_forces<const LOCKED: bool>(
    m: &StringModel,
    mid: &Midpoint,
    core_hookload: f64,
) -> SmoothForces {
    m.smooth_forces_of::<LOCKED>(
        &mid.z_mid,
        &mid.v,
        mid.phi_td_mid,
        core_hookload,
        mid.law.wob_cutting,
    )
}
