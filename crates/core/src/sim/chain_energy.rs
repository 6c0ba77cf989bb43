//! The distributed pipe's energy (`docs/model.md` 12 and 7): its stored energy and its
//! share of a step's energy ledger, so that the balance closes with the chain as without.

use super::chain::{collar_axial, Chain, ChainState, Link};
use crate::energy::EnergyLedger;
use crate::model::coordinates::Coords;
use crate::model::pipe::{ChainModel, PipeScheme};
use crate::model::string::StringModel;

/// Kinetic energy of the chain's nodes and elastic energy of its elements (the first to
/// the top drive, the last to the collars at `z`), J.
pub(crate) fn stored_energy(
    c: &ChainModel,
    s: &ChainState,
    m: &StringModel,
    z: &Coords,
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
    let gravity = -hookload * (next.axial_position[0] - now.axial_position[0]);
    // The dampers act at the step's first velocity (explicit) or its mean (implicit); the
    // scheme is chosen once, outside the loops.
    let (gravity, damping) = if chain.scheme == PipeScheme::Implicit {
        nodes_work::<true>(c, now, next, gravity)
    } else {
        nodes_work::<false>(c, now, next, gravity)
    };
    e.gravity += gravity;
    e.damping += damping;
    e.wall += next.wall.dissipated;
    e.wall_returned += next.wall.returned;
}

/// The weights' and the dampers' work on the nodes over a step, `gravity` starting from the
/// hookload's: the dampers at the step's mean velocity when `MEAN` (implicit), else at its
/// first. The sums run in two partial sums, odd and even nodes, added at the end:
/// independent sums the compiler packs into one instruction, where one running sum is a
/// chain of dependent additions (a round-off change in the ledger alone, of its last bits).
#[inline(always)]
fn nodes_work<const MEAN: bool>(
    c: &ChainModel,
    now: &ChainState,
    next: &ChainState,
    gravity: f64,
) -> (f64, f64) {
    let damped = |now: f64, next: f64| if MEAN { 0.5 * (now + next) } else { now };
    let n = c.elements;
    let mut g = [0.0; 2];
    let mut d = [0.0; 2];
    let axial = |g: &mut f64, d: &mut f64, x0: f64, x1: f64, v0: f64, v1: f64, w: f64, k: f64| {
        let dx = x1 - x0;
        *g += w * dx;
        *d += k * damped(v0, v1) * dx;
    };
    let nodes = pairs(&now.axial_position, n)
        .zip(pairs(&next.axial_position, n))
        .zip(pairs(&now.axial_velocity, n).zip(pairs(&next.axial_velocity, n)))
        .zip(pairs(&c.node_weight, n).zip(pairs(&c.node_axial_damping, n)));
    for (((x0, x1), (v0, v1)), (w, k)) in nodes {
        for l in 0..2 {
            axial(&mut g[l], &mut d[l], x0[l], x1[l], v0[l], v1[l], w[l], k[l]);
        }
    }
    if n % 2 == 1 {
        let j = n - 1;
        let (x0, x1) = (now.axial_position[j], next.axial_position[j]);
        let (v0, v1) = (now.axial_velocity[j], next.axial_velocity[j]);
        axial(
            &mut g[0],
            &mut d[0],
            x0,
            x1,
            v0,
            v1,
            c.node_weight[j],
            c.node_axial_damping[j],
        );
    }
    let torsion = |d: &mut f64, th0: f64, th1: f64, w0: f64, w1: f64, k: f64| {
        *d += k * damped(w0, w1) * (th1 - th0);
    };
    let m = n - 1;
    let nodes = pairs(&now.angle, m)
        .zip(pairs(&next.angle, m))
        .zip(pairs(&now.angular_velocity, m).zip(pairs(&next.angular_velocity, m)))
        .zip(pairs(&c.node_torsional_damping, m));
    for (((th0, th1), (w0, w1)), k) in nodes {
        for l in 0..2 {
            torsion(&mut d[l], th0[l], th1[l], w0[l], w1[l], k[l]);
        }
    }
    if m % 2 == 1 {
        let j = m - 1;
        let (th0, th1) = (now.angle[j], next.angle[j]);
        let (w0, w1) = (now.angular_velocity[j], next.angular_velocity[j]);
        torsion(&mut d[0], th0, th1, w0, w1, c.node_torsional_damping[j]);
    }
    (gravity + (g[0] + g[1]), d[0] + d[1])
}

/// The first `n` values of `s` in pairs.
#[inline(always)]
fn pairs(s: &[f64], n: usize) -> std::slice::ChunksExact<'_, f64> {
    s[..n].chunks_exact(2)
}
