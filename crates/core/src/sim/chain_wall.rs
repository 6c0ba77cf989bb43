//! The wall's friction along the pipe chain (`docs/model.md` 17): each node's disc law over
//! a step, after the chain's free update, and the stationary chain's kinetic friction
//! torques.

use super::chain::ChainState;
use crate::model::pipe::{ChainModel, WallModel};
use crate::model::wall::node_friction;
use serde::{Deserialize, Serialize};

/// The wall's friction on the pipe over one step, summed over the nodes
/// (`docs/model.md` 17).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WallForces {
    /// Friction torque, against the rotation, N m.
    pub torque: f64,
    /// Axial friction force, up (against a downward motion), N.
    pub drag: f64,
    /// Normal force, N.
    pub normal: f64,
    /// Nodes stuck at the step's end.
    pub stuck: i32,
    /// Energy the friction dissipated over the step, J.
    pub dissipated: f64,
    /// The negative parts of the nodes' dissipation over the step, J: the midpoint
    /// scheme's reading of a slip that reverses within a step (inside `dissipated`).
    #[serde(default)]
    pub returned: f64,
}

/// The wall's friction on nodes `1..N-1` over the step (`docs/model.md` 17), after the
/// free update: each node's disc law (`model::wall`) on its free velocities, with the bound
/// `mu N h` from its share of its elements' normal forces at the midpoint tensions (the
/// static coefficient while it sticks, the kinetic one while it slides); the end positions
/// follow the end velocities. The nodes decouple: the chain's forces are explicit.
#[inline(never)]
pub(super) fn wall_friction(
    c: &ChainModel,
    wall: &WallModel,
    now: &ChainState,
    next: &mut ChainState,
    collar_mid: f64,
    h: f64,
) -> WallForces {
    let n = c.elements;
    let half = 0.5 * h;
    let k = c.axial_stiffness;
    let x_mid = |j: usize| {
        if j == n {
            collar_mid
        } else {
            now.axial_position[j] + half * now.axial_velocity[j]
        }
    };
    let mut sums = WallForces::default();
    let mut normal_above = wall.element_force(1, k * (x_mid(1) - x_mid(0)));
    for j in 1..n {
        let x = x_mid(j);
        let normal_below = wall.element_force(j + 1, k * (x_mid(j + 1) - x));
        let normal = WallModel::node_share(j, n, normal_above, normal_below);
        normal_above = normal_below;
        let (v0, w0) = (now.axial_velocity[j], now.angular_velocity[j - 1]);
        let mu = if v0 == 0.0 && w0 == 0.0 {
            wall.mu_static
        } else {
            wall.mu_kinetic
        };
        let f = node_friction(
            next.axial_velocity[j],
            next.angular_velocity[j - 1],
            c.node_mass[j],
            c.node_inertia[j - 1],
            wall.radius,
            mu * normal * h,
        );
        let theta_mid = now.angle[j - 1] + half * w0;
        next.axial_velocity[j] = f.axial_velocity;
        next.axial_position[j] = x + half * f.axial_velocity;
        next.angular_velocity[j - 1] = f.angular_velocity;
        next.angle[j - 1] = theta_mid + half * f.angular_velocity;
        sums.torque += f.torque_impulse;
        sums.drag += f.axial_impulse;
        sums.normal += normal;
        sums.stuck += i32::from(f.stuck);
        // The impulse's work over the step's displacement `h (v + v') / 2`.
        let work = 0.5
            * (f.axial_impulse * (v0 + f.axial_velocity)
                + f.torque_impulse * (w0 + f.angular_velocity));
        sums.dissipated += work;
        sums.returned += (-work).max(0.0);
    }
    sums.torque /= h;
    sums.drag /= h;
    sums
}

/// The wall's kinetic friction torque on each node `1..N-1` (index `j - 1`) of a chain
/// moving rigidly at `(speed_v, speed_w)` with the axial positions `x`, and those forces
/// summed (the stationary start's `pipe.wall_*` outputs; nothing without a wall).
pub(super) fn wall_torques(
    c: &ChainModel,
    x: &[f64],
    collar: f64,
    speed_v: f64,
    speed_w: f64,
) -> (Vec<f64>, WallForces) {
    let n = c.elements;
    let mut sums = WallForces::default();
    let Some(wall) = &c.wall else {
        return (vec![0.0; n - 1], sums);
    };
    let r = wall.radius;
    let slip = speed_v.hypot(r * speed_w);
    let position = |j: usize| if j == n { collar } else { x[j] };
    let tension = |i: usize| c.axial_stiffness * (position(i) - position(i - 1));
    let torques = (1..n)
        .map(|j| {
            let normal = wall.node_normal(j, n, tension);
            sums.normal += normal;
            if slip == 0.0 {
                // At rest the friction is any force within its bound: none is needed.
                return 0.0;
            }
            let torque = wall.mu_kinetic * normal * r * (r * speed_w) / slip;
            sums.torque += torque;
            torque
        })
        .collect();
    (torques, sums)
}
