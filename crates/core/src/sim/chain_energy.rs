//! The distributed pipe's energy (`docs/model.md` 12 and 7): its stored energy and its
//! share of a step's energy ledger, so that the balance closes with the chain as without.

use super::chain::{collar_axial, Chain, ChainState, Link};
use crate::energy::EnergyLedger;
use crate::model::pipe::{ChainModel, PipeScheme};
use crate::model::string::StringModel;
use nalgebra::Vector3;

/// Kinetic energy of the chain's nodes and elastic energy of its elements (the first to
/// the top drive, the last to the collars at `z`), J.
pub(crate) fn stored_energy(
    c: &ChainModel,
    s: &ChainState,
    m: &StringModel,
    z: &Vector3<f64>,
    phi_td: f64,
) -> f64 {
    let n = c.elements;
    let mut kinetic = 0.0;
    for j in 0..n {
        kinetic += c.node_mass[j] * s.axial_velocity[j].powi(2);
    }
    for j in 0..n - 1 {
        kinetic += c.node_inertia[j] * s.angular_velocity[j].powi(2);
    }
    let mut stretch2 = (collar_axial(z) - s.axial_position[n - 1]).powi(2);
    for j in 1..n {
        stretch2 += (s.axial_position[j] - s.axial_position[j - 1]).powi(2);
    }
    let mut twist2 = (phi_td - s.angle[0]).powi(2) + (s.angle[n - 2] - m.upper_angle(z)).powi(2);
    for j in 1..n - 1 {
        twist2 += (s.angle[j - 1] - s.angle[j]).powi(2);
    }
    0.5 * (kinetic + c.axial_stiffness * stretch2 + c.torsional_stiffness * twist2)
}

/// The chain's share of the step's work in the energy ledger: the top drive's work through
/// the first element, the weights' and the hookload's work on the nodes, the nodes'
/// dampers and the wall's friction. Its stored energy ([`stored_energy`]) is a function of the state, added to
/// `e.stored` where the outputs are formed.
pub(crate) fn account_work(
    chain: Option<&Chain>,
    link: &Link,
    now: &ChainState,
    next: &ChainState,
    e: &mut EnergyLedger,
    topdrive_turn: f64,
    hookload: f64,
) {
    let Some(chain) = chain else {
        return;
    };
    let c = &chain.model;
    e.topdrive += link.torque_top * topdrive_turn;
    let mut gravity = -hookload * (next.axial_position[0] - now.axial_position[0]);
    let mut damping = 0.0;
    // The dampers act at the step's first velocity (explicit) or its mean (implicit).
    let mean = chain.scheme == PipeScheme::Implicit;
    let damped = |now: f64, next: f64| if mean { 0.5 * (now + next) } else { now };
    for j in 0..c.elements {
        let dx = next.axial_position[j] - now.axial_position[j];
        gravity += c.node_weight[j] * dx;
        let v = damped(now.axial_velocity[j], next.axial_velocity[j]);
        damping += c.node_axial_damping[j] * v * dx;
    }
    for j in 0..c.elements - 1 {
        let dth = next.angle[j] - now.angle[j];
        let w = damped(now.angular_velocity[j], next.angular_velocity[j]);
        damping += c.node_torsional_damping[j] * w * dth;
    }
    e.gravity += gravity;
    e.damping += damping;
    e.wall += next.wall.dissipated;
    e.wall_returned += next.wall.returned;
}
