//! The drill string as a mechanical system: generalized coordinates, the constant mass
//! matrix, the smooth generalized forces and the constant directions of the set-valued
//! forces (`docs/model.md` 1-2).
//!
//! Coordinates are `z = [U_b, Phi_b, c]` (`model/coordinates.rs`): the bit's axial position
//! and angle and the regulator contraction. They span the same configuration space as paper
//! 001's `q = [U, U_b, Phi_b]` through the constant map `U = U_b + c - s_max`; we use them
//! because the benchmark model is then literally the DR model with its last coordinate
//! locked (`c == 0`), one code path for both. Locking replaces the `c` row and column of
//! the mass matrix by the identity and zeroes every force on `c`, so `c' == 0` exactly.

pub use super::coordinates::{CoordMatrix, Coords, BIT_ANGLE, BIT_AXIAL, CONTRACTION, COORDINATES};
use super::params::Params;
use nalgebra::SMatrix;

/// Number of set-valued force components (rows of `W^T`).
pub const N_CONTACTS: usize = 9;
/// The bit's contact with the rock, acting on `-dU_b` (`docs/model.md` 3): the wear flats
/// (`W_f <= Wbar_f`), the cutters' bearing while they do not cut, and at the depth-of-cut
/// limit the bit body (its column then turns to the rock's normal, `docs/model.md` 11).
pub const ROW_CONTACT: usize = 0;
/// The friction torque of the wear flats and the body, acting on `-dPhi_b`.
pub const ROW_FRICTION: usize = 1;
/// Regulator stop at `c = 0`, pushing `c` up.
pub const ROW_STOP_OPEN: usize = 2;
/// Regulator stop at `c = c_max`, pushing `c` down.
pub const ROW_STOP_CLOSED: usize = 3;
/// Upper stabilizer friction, axial then tangential component.
pub const ROW_STAB_UPPER: usize = 4;
/// Lower stabilizer friction, axial then tangential component.
pub const ROW_STAB_LOWER: usize = 6;
/// The cutting force, in torque units: `Lambda (W_c / T_c, 1)` on `(-dU_b, -dPhi_b)`
/// (`docs/model.md` 3); its column depends on the rock ([`StringModel::set_cut_ratio`]).
pub const ROW_CUT: usize = 8;

/// The generalized directions of all set-valued forces, one column each.
pub type ContactDirections = SMatrix<f64, COORDINATES, N_CONTACTS>;

/// The smooth generalized forces at one instant, with the parts the energy ledger needs.
#[derive(Debug, Clone, Copy)]
pub struct SmoothForces {
    /// Generalized force on `z`.
    pub generalized: Coords,
    /// Pipe torque `C_p (Phi_td - Phi_a)`, N m.
    pub pipe_torque: f64,
    /// The dampers' forces at the step's velocity, for [`StringModel::damping_work`].
    pub damping: DampingForces,
}

/// The dampers' forces (each a damping coefficient times its body's velocity), formed
/// once for the smooth forces and read again for the work they dissipate.
#[derive(Debug, Clone, Copy)]
pub struct DampingForces {
    /// `D_a U'`, N.
    pub upper_axial: f64,
    /// `D_ta Phi_a'`, N m.
    pub upper_angular: f64,
    /// `D_tb Phi_b'`, N m.
    pub bit_angular: f64,
    /// `D c'`, N (0 with the regulator locked).
    pub contraction: f64,
}

/// Velocities of the physical bodies from the generalized velocities.
#[derive(Debug, Clone, Copy)]
pub struct BodyVelocities {
    /// Upper body axial velocity `U'`, m/s.
    pub upper_axial: f64,
    /// Upper body angular velocity `Phi_a'`, rad/s.
    pub upper_angular: f64,
    /// Bit axial velocity `U_b'`, m/s.
    pub bit_axial: f64,
    /// Bit angular velocity `Phi_b'`, rad/s.
    pub bit_angular: f64,
    /// Contraction rate `c'`, m/s.
    pub contraction_rate: f64,
}

/// The mechanical model built once from the parameters.
#[derive(Debug, Clone)]
pub struct StringModel {
    /// True for the benchmark model: the regulator is locked at `c = 0`.
    pub locked: bool,
    /// Spline coupling `kappa`, rad/m.
    pub kappa: f64,
    /// Mass matrix in `z` (with the lock applied).
    pub mass: CoordMatrix,
    /// Its inverse.
    pub mass_inv: CoordMatrix,
    /// Directions of the set-valued forces.
    pub directions: ContactDirections,
    /// Buoyed weight acting on the upper body `W_a`, N.
    pub weight_upper: f64,
    /// Buoyed weight acting on the bit body `W_b`, N.
    pub weight_lower: f64,
    c_p: f64,
    d_a: f64,
    d_ta: f64,
    d_tb: f64,
    spring_k: f64,
    spring_preload: f64,
    damper: f64,
}

impl StringModel {
    /// Builds the model; `params` must be validated. Fails only where validated but
    /// extreme parameters (a lead of 1e-300 m, say) leave the mass matrix numerically
    /// indefinite.
    pub fn new(params: &Params) -> Result<Self, crate::error::Error> {
        let s = &params.string;
        let reg = &params.regulator;
        let locked = !reg.enabled;
        let k = params.kappa();
        // T = 1/2 M_a U'^2 + 1/2 M_b U_b'^2 + 1/2 I_a Phi_a'^2 + 1/2 I_b Phi_b'^2 with
        // U' = U_b' + c' and Phi_a' = Phi_b' + k c'.
        let mut mass = CoordMatrix::zeros();
        mass[(BIT_AXIAL, BIT_AXIAL)] = s.m_a + s.m_b;
        mass[(BIT_ANGLE, BIT_ANGLE)] = s.i_a + s.i_b;
        mass[(CONTRACTION, CONTRACTION)] = s.m_a + s.i_a * k * k;
        for (i, j, coupling) in [
            (BIT_AXIAL, CONTRACTION, s.m_a),
            (BIT_ANGLE, CONTRACTION, s.i_a * k),
        ] {
            mass[(i, j)] = coupling;
            mass[(j, i)] = coupling;
        }
        #[cfg(feature = "stand-in-coordinate")]
        {
            mass[(super::coordinates::STAND_IN, super::coordinates::STAND_IN)] = 1.0;
        }
        let r_s = params.well.stabilizer_radius;
        let mut directions = ContactDirections::zeros();
        directions[(BIT_AXIAL, ROW_CONTACT)] = -1.0;
        directions[(BIT_ANGLE, ROW_FRICTION)] = -1.0;
        directions[(BIT_ANGLE, ROW_CUT)] = -1.0;
        directions[(CONTRACTION, ROW_STOP_OPEN)] = 1.0;
        directions[(CONTRACTION, ROW_STOP_CLOSED)] = -1.0;
        // Upper stabilizer slips with (U', r_s Phi_a').
        directions[(BIT_AXIAL, ROW_STAB_UPPER)] = 1.0;
        directions[(CONTRACTION, ROW_STAB_UPPER)] = 1.0;
        directions[(BIT_ANGLE, ROW_STAB_UPPER + 1)] = r_s;
        directions[(CONTRACTION, ROW_STAB_UPPER + 1)] = r_s * k;
        // Lower stabilizer slips with (U_b', r_s Phi_b').
        directions[(BIT_AXIAL, ROW_STAB_LOWER)] = 1.0;
        directions[(BIT_ANGLE, ROW_STAB_LOWER + 1)] = r_s;
        if locked {
            for j in 0..COORDINATES {
                mass[(CONTRACTION, j)] = 0.0;
                mass[(j, CONTRACTION)] = 0.0;
            }
            mass[(CONTRACTION, CONTRACTION)] = 1.0;
            directions.row_mut(CONTRACTION).fill(0.0);
        }
        let mass_inv = mass
            .cholesky()
            .filter(|_| mass.iter().all(|x| x.is_finite()))
            .ok_or_else(|| crate::error::Error::InvalidParameter {
                name: "regulator.lead".into(),
                value: reg.lead,
                reason: "with these masses and inertias the mass matrix is not numerically positive definite \
                         (check regulator.lead, string.M_a, string.I_a: their products must stay within floating range)"
                    .into(),
            })?
            .inverse();
        let (weight_upper, weight_lower) = super::well::axial_weights(params);
        Ok(StringModel {
            locked,
            kappa: k,
            mass,
            mass_inv,
            directions,
            weight_upper,
            weight_lower,
            c_p: s.c_p,
            d_a: s.d_a,
            d_ta: s.d_ta,
            d_tb: s.d_tb,
            spring_k: reg.k,
            spring_preload: reg.f_pre,
            damper: reg.d,
        })
    }

    /// The cutting row's column for the rock whose cutting force has the direction
    /// `(W_c / T_c, 1)` = `(ratio, 1)` on `(U_b, Phi_b)` ([`BitRockLaw::cut_ratio`]).
    ///
    /// [`BitRockLaw::cut_ratio`]: super::bit_rock::BitRockLaw::cut_ratio
    pub fn set_cut_ratio(&mut self, ratio: f64) {
        self.directions[(BIT_AXIAL, ROW_CUT)] = -ratio;
    }

    /// Upper-body angle `Phi_a = Phi_b + kappa c`.
    #[inline]
    pub fn upper_angle(&self, z: &Coords) -> f64 {
        z[BIT_ANGLE] + self.kappa * z[CONTRACTION]
    }

    /// Body velocities from generalized velocities.
    #[inline]
    pub fn body_velocities(&self, v: &Coords) -> BodyVelocities {
        BodyVelocities {
            upper_axial: v[BIT_AXIAL] + v[CONTRACTION],
            upper_angular: self.upper_angle(v),
            bit_axial: v[BIT_AXIAL],
            bit_angular: v[BIT_ANGLE],
            contraction_rate: v[CONTRACTION],
        }
    }

    /// Smooth generalized forces at position `z`, velocity `v`, top-drive angle `phi_td`
    /// and hookload `hookload` (`docs/model.md` 2's table; the bit-rock forces are all
    /// set-valued rows, none of them here).
    #[inline]
    pub fn smooth_forces(
        &self,
        z: &Coords,
        v: &Coords,
        phi_td: f64,
        hookload: f64,
    ) -> SmoothForces {
        let b = self.body_velocities(v);
        let upper_axial_load = self.weight_upper - hookload;
        let pipe_torque = self.c_p * (phi_td - self.upper_angle(z));
        let mut damping = DampingForces {
            upper_axial: self.d_a * b.upper_axial,
            upper_angular: self.d_ta * b.upper_angular,
            bit_angular: self.d_tb * b.bit_angular,
            contraction: 0.0,
        };
        // Forces on U and on Phi_a, mapped with dU = dU_b + dc, dPhi_a = dPhi_b + k dc.
        let on_upper = upper_axial_load - damping.upper_axial;
        let on_upper_angle = pipe_torque - damping.upper_angular;
        let on_bit = self.weight_lower;
        let on_bit_angle = -damping.bit_angular;
        // The locked regulator's coordinate has no force at all.
        let on_c = if self.locked {
            0.0
        } else {
            damping.contraction = self.damper * b.contraction_rate;
            let on_contraction =
                -(self.spring_preload + self.spring_k * z[CONTRACTION]) - damping.contraction;
            on_upper + self.kappa * on_upper_angle + on_contraction
        };
        let mut generalized = Coords::zeros();
        generalized[BIT_AXIAL] = on_upper + on_bit;
        generalized[BIT_ANGLE] = on_upper_angle + on_bit_angle;
        generalized[CONTRACTION] = on_c;
        SmoothForces {
            generalized,
            pipe_torque,
            damping,
        }
    }

    /// Work dissipated by all dampers with forces `f` (of [`StringModel::smooth_forces`])
    /// over the displacement `dz`: `F . dz` in the bodies' coordinates, J.
    #[inline]
    pub fn damping_work(&self, f: &DampingForces, dz: &Coords) -> f64 {
        let d = self.body_velocities(dz);
        f.upper_axial * d.upper_axial
            + f.upper_angular * d.upper_angular
            + f.bit_angular * d.bit_angular
            + f.contraction * d.contraction_rate
    }

    /// Kinetic energy `1/2 v^T M v`, J.
    #[inline]
    pub fn kinetic_energy(&self, v: &Coords) -> f64 {
        0.5 * super::coordinates::dot(v, &(self.mass * v))
    }

    /// Elastic energy of the pipe and the preloaded regulator spring, J.
    #[inline]
    pub fn elastic_energy(&self, z: &Coords, phi_td: f64) -> f64 {
        let twist = phi_td - self.upper_angle(z);
        let c = z[CONTRACTION];
        0.5 * self.c_p * twist * twist + self.spring_preload * c + 0.5 * self.spring_k * c * c
    }

    /// Gravity-less-hookload work for a displacement `dz` under hookload `hookload`, J.
    #[inline]
    pub fn gravity_work(&self, dz: &Coords, hookload: f64) -> f64 {
        let d = self.body_velocities(dz);
        (self.weight_upper - hookload) * d.upper_axial + self.weight_lower * d.bit_axial
    }
}
