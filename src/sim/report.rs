//! The one place that turns a simulation's state into its [`Outputs`]: after the stationary
//! start and after every step.

use super::chain::{self, Chain, ChainState};
use crate::energy::EnergyLedger;
use crate::measures::Measures;
use crate::model::formation::RockUnderBit;
use crate::model::string::{StringModel, BIT_ANGLE, BIT_AXIAL, CONTRACTION};
use crate::model::Params;
use crate::outputs::Outputs;
use nalgebra::Vector3;

/// The bit's forces and flags over a step (or in the stationary state).
#[derive(Debug, Clone, Copy)]
pub(super) struct BitReport {
    /// Depth of cut per blade, m.
    pub(super) depth_of_cut: f64,
    /// Axial cutting force `W_c`, N.
    pub(super) wob_cutting: f64,
    /// Wear-flat (or bit-body) contact force `W_f`, N.
    pub(super) wob_contact: f64,
    /// Torque on bit `T`, N m.
    pub(super) tob: f64,
    /// Its cutting part `T_c`, N m.
    pub(super) tob_cutting: f64,
    /// Its friction part `T_f`, N m.
    pub(super) tob_friction: f64,
    /// Torsionally stuck.
    pub(super) stuck: bool,
    /// Above the rock.
    pub(super) off_bottom: bool,
    /// At the depth-of-cut limit.
    pub(super) doc_limited: bool,
}

/// The outputs at position `z`, velocity `v`, the pipe chain's state (if any), the top
/// drive's angle and speed `(phi_td, omega_td)` and the hookload, with the bit's
/// forces `bit`, the rock `rock` under it, the stabilizers' friction forces (upper axial,
/// upper tangential, lower axial, lower tangential, N) and the running measures and energy.
#[allow(clippy::too_many_arguments)]
#[inline]
pub(super) fn build_outputs(
    model: &StringModel,
    params: &Params,
    (chain, chain_state): (Option<&Chain>, &ChainState),
    z: &Vector3<f64>,
    v: &Vector3<f64>,
    (phi_td, omega_td): (f64, f64),
    hookload: f64,
    bit: &BitReport,
    rock: &RockUnderBit,
    stabilizers: [f64; 4],
    running: &Measures,
    energy: &EnergyLedger,
) -> Outputs {
    let (surface_torque, pipe) = chain::outputs(
        chain,
        chain_state,
        model,
        params,
        z,
        v,
        phi_td,
        omega_td,
        hookload,
    );
    Outputs {
        bit_depth: z[BIT_AXIAL],
        bit_rop: v[BIT_AXIAL],
        bit_speed: v[BIT_ANGLE],
        wob: bit.wob_cutting + bit.wob_contact,
        wob_cutting: bit.wob_cutting,
        wob_contact: bit.wob_contact,
        tob: bit.tob,
        tob_cutting: bit.tob_cutting,
        tob_friction: bit.tob_friction,
        depth_of_cut: bit.depth_of_cut,
        stuck: bit.stuck,
        off_bottom: bit.off_bottom,
        doc_limited: bit.doc_limited,
        surface_torque,
        contraction: z[CONTRACTION],
        layer: rock.layer,
        boundary_radius: rock.boundary_radius,
        stabilizer_upper_axial: stabilizers[0],
        stabilizer_upper_tangential: stabilizers[1],
        stabilizer_lower_axial: stabilizers[2],
        stabilizer_lower_tangential: stabilizers[3],
        avg_rop: running.avg_rop(),
        avg_efficiency: running.efficiency(),
        avg_mse: running.mse(params.bit.radius).unwrap_or(0.0),
        energy_input: energy.input(),
        energy_dissipated: energy.dissipated(),
        energy_stored: energy.stored,
        pipe,
    }
}
