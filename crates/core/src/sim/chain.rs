//! The distributed pipe's part of the time step (`docs/model.md` 12): its state, its
//! stationary start, its explicit Stormer-Verlet update inside the Moreau-Jean step, its
//! pull on the upper collars and the pipe outputs (its energy is in `chain_energy`, which reads this file).
//!
//! The chain's forces are smooth, so the Moreau-Jean step treats them as it treats every
//! smooth force: positions to the midpoint, forces at `(z_mid, v)`, velocities
//! `v' = v + h m^-1 F`, positions to the end; that is Stormer-Verlet. The chain meets the
//! core (collars, regulator, bit) only through its last elements' force and torque on the
//! collars at the midpoint, a smooth generalized force: no chain coordinate enters the
//! set-valued rows, so `W`, `G` and the prox solve are the lumped model's.
//!
//! Axial coordinates are displacements from the unstretched chain in the frame of the
//! collars' coordinate `U_b + c` (so `U = U_b + c - s_max` up to its constant): element
//! `i` (1..N) joins node `i - 1` to node `i`, node `N` being the collars, and carries the
//! tension `N E A / L (x_i - x_{i-1})`. Element `i` carries the torque
//! `N C_p (theta_{i-1} - theta_i)` down the pipe, node 0 being the top drive.
//!
//! For `string.elements = 1` there is no chain: every function here returns the lumped
//! model's values computed by the lumped model's expressions (bit-identical runs).

use super::chain_implicit::Factors;
pub use super::chain_wall::WallForces;
use super::chain_wall::{wall_friction, wall_torques};
use crate::model::coordinates::Coords;
use crate::model::pipe::{ChainModel, PipeScheme};
use crate::model::stationary::Stationary;
use crate::model::string::{
    BodyVelocities, SmoothForces, StringModel, BIT_ANGLE, BIT_AXIAL, CONTRACTION,
};
use crate::model::Params;
use crate::outputs::PipeOutputs;
use serde::{Deserialize, Serialize};

/// The chain's changing state (empty for `N = 1`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ChainState {
    /// Axial displacements of the nodes `0..N-1` (top first), m, downward.
    pub axial_position: Vec<f64>,
    /// Their axial velocities, m/s.
    pub axial_velocity: Vec<f64>,
    /// Angles of the nodes `1..N-1`, rad.
    pub angle: Vec<f64>,
    /// Their angular velocities, rad/s.
    pub angular_velocity: Vec<f64>,
    /// The wall's friction over the last step (zero without a wall).
    #[serde(default)]
    pub wall: WallForces,
}

impl ChainState {
    /// Heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        std::mem::size_of::<f64>()
            * (self.axial_position.capacity()
                + self.axial_velocity.capacity()
                + self.angle.capacity()
                + self.angular_velocity.capacity())
    }

    /// True when the lengths fit a chain of `elements` (0 for the lumped model).
    pub fn fits(&self, elements: usize) -> bool {
        let (axial, torsional) = if elements >= 2 {
            (elements, elements - 1)
        } else {
            (0, 0)
        };
        self.axial_position.len() == axial
            && self.axial_velocity.len() == axial
            && self.angle.len() == torsional
            && self.angular_velocity.len() == torsional
    }
}

/// The chain and the lumped model it refines (whose weights and dampers the stationary
/// state uses).
#[derive(Debug, Clone)]
pub(crate) struct Chain {
    pub model: ChainModel,
    pub lumped: StringModel,
    /// How its springs and dampers are stepped (`solver.pipe_scheme`).
    pub scheme: PipeScheme,
}

impl Chain {
    /// The chain of `params` with the core model it hangs on, or `None` for `N = 1`.
    /// Refuses a `solver.step` beyond the explicit chain's stability limit.
    pub fn new(params: &Params) -> Result<Option<(Chain, StringModel)>, crate::error::Error> {
        let Some(model) = ChainModel::new(params)? else {
            return Ok(None);
        };
        let scheme = model.scheme(params)?;
        let core = model.core_model(params)?;
        let mut lumped = StringModel::new(params)?;
        if let Some((upper, lower)) = model.along_hole_weights() {
            // The stationary state's weights are the chain's, each body's along the hole.
            (lumped.weight_upper, lumped.weight_lower) = (upper, lower);
        }
        Ok(Some((
            Chain {
                model,
                lumped,
                scheme,
            },
            core,
        )))
    }
}

/// Refuses a chain state whose lengths do not fit the chain of `params` (a saved state of
/// another `string.elements`, or crafted): the step indexes the arrays by `N`.
pub(crate) fn check_fits(
    chain: Option<&Chain>,
    params: &Params,
    state: &ChainState,
) -> Result<(), crate::error::Error> {
    let elements = chain.map_or(0, |c| c.model.elements);
    if state.fits(elements) {
        return Ok(());
    }
    Err(crate::error::Error::InvalidParameter {
        name: "string.elements".into(),
        value: params.string.elements as f64,
        reason: format!(
            "does not match the saved pipe chain of {} axial and {} torsional nodes",
            state.axial_position.len(),
            state.angle.len()
        ),
    })
}

/// What the chain does to the core over one step, from the midpoint.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Link {
    active: bool,
    /// Tension in the last element (pulls the collars up), N.
    tension_bottom: f64,
    /// Torque of the last element on the collars, N m.
    torque_bottom: f64,
    /// Torque of the first element on the top drive, N m.
    pub(super) torque_top: f64,
}

/// The link of a lumped string (`N = 1`): no chain, nothing on the collars. A static, so
/// the step's free motion refers to it without forming one.
pub(crate) static NO_CHAIN: Link = Link {
    active: false,
    tension_bottom: 0.0,
    torque_bottom: 0.0,
    torque_top: 0.0,
};

impl Link {
    /// The link of a pipe chain: its last element's tension and torque on the collars
    /// and its first element's torque on the top drive.
    #[inline]
    pub(super) fn chained(tension_bottom: f64, torque_bottom: f64, torque_top: f64) -> Self {
        Link {
            active: true,
            tension_bottom,
            torque_bottom,
            torque_top,
        }
    }

    /// The hookload the core's own upper body carries: all of it for `N = 1`, none when
    /// the chain's top node carries it.
    #[inline]
    pub fn core_hookload(&self, hookload: f64) -> f64 {
        if self.active {
            0.0
        } else {
            hookload
        }
    }

    /// The torque of the last element on the collars, N m.
    #[inline]
    pub(crate) fn torque_bottom(&self) -> f64 {
        self.torque_bottom
    }

    /// Adds the last element's pull and torque on the collars to the core's smooth
    /// generalized force (`dU = dU_b + dc`, `dPhi_a = dPhi_b + kappa dc`).
    #[inline]
    pub fn load_core(&self, m: &StringModel, mut f: SmoothForces) -> SmoothForces {
        if self.active {
            let g = &mut f.generalized;
            g[BIT_AXIAL] -= self.tension_bottom;
            g[BIT_ANGLE] += self.torque_bottom;
            if !m.locked {
                g[CONTRACTION] += -self.tension_bottom + m.kappa * self.torque_bottom;
            }
        }
        f
    }
}

#[inline]
pub(super) fn collar_axial(z: &Coords) -> f64 {
    z[BIT_AXIAL] + z[CONTRACTION]
}

/// The chain's whole step of length `h` into `next` (`now` untouched), explicit (the
/// implicit scheme is `chain_implicit`'s): positions to the midpoint, forces there with the collars at `z_mid` and the top drive at `phi_td_mid`,
/// velocities, positions to the end. Returns the midpoint forces on the collars. Always
/// inlined into the step (its one caller).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn step(
    chain: Option<&Chain>,
    factors: &mut Factors,
    now: &ChainState,
    next: &mut ChainState,
    m: &StringModel,
    h: f64,
    z_mid: &Coords,
    phi_td_mid: f64,
    hookload: f64,
) -> Link {
    let Some(chain) = chain else {
        return Link::default();
    };
    let c = &chain.model;
    let n = c.elements;
    if !next.fits(n) {
        // Only the first step after a construction or restore: then the lengths stay.
        next.clone_from(now);
    }
    if chain.scheme == PipeScheme::Implicit {
        return super::chain_implicit::step(
            chain, factors, now, next, m, h, z_mid, phi_td_mid, hookload,
        );
    }
    let half = 0.5 * h;
    // Axial: node j between element j (above, tension `above`) and element j + 1.
    let k = c.axial_stiffness;
    let x = &now.axial_position;
    let v = &now.axial_velocity;
    // One node's update, from the position of the node (or collars) below at the midpoint:
    // the running `above` (tension of the element above) and `x_mid` carry down the chain.
    // The loops zip slices of equal length, so no index is checked per node (bounds
    // checks were a quarter of the chain's instructions); the last node, whose neighbour
    // below is the collars, is peeled off. The arithmetic is the indexed loop's, in its
    // order: the same bits. (Reciprocal masses in place of the divisions were measured:
    // 4 % of a 200-element run, not worth the round-off change.)
    let mut above = hookload;
    let mut x_mid = x[0] + half * v[0];
    let mut axial = |x_below: f64, vj: f64, weight: f64, damping: f64, mass: f64| {
        let below = k * (x_below - x_mid);
        let force = weight - damping * vj + below - above;
        let v_end = vj + h * force / mass;
        let x_end = x_mid + half * v_end;
        above = below;
        x_mid = x_below;
        (v_end, x_end)
    };
    let last = n - 1;
    let params = c.node_weight[..last]
        .iter()
        .zip(&c.node_axial_damping[..last])
        .zip(&c.node_mass[..last]);
    let below = x[1..].iter().zip(&v[1..]);
    let out = next.axial_velocity[..last]
        .iter_mut()
        .zip(&mut next.axial_position[..last]);
    for (((&vj, (&xb, &vb)), ((&weight, &damping), &mass)), (v_out, x_out)) in
        v[..last].iter().zip(below).zip(params).zip(out)
    {
        (*v_out, *x_out) = axial(xb + half * vb, vj, weight, damping, mass);
    }
    (next.axial_velocity[last], next.axial_position[last]) = axial(
        collar_axial(z_mid),
        v[last],
        c.node_weight[last],
        c.node_axial_damping[last],
        c.node_mass[last],
    );
    let tension_bottom = above;
    // Torsion: node j (1..N-1) between element j (torque `above`) and element j + 1.
    let kt = c.torsional_stiffness;
    let th = &now.angle;
    let w = &now.angular_velocity;
    let mut th_mid = th[0] + half * w[0];
    let torque_top = kt * (phi_td_mid - th_mid);
    let mut above = torque_top;
    let mut torsion = |th_below: f64, wj: f64, damping: f64, inertia: f64| {
        let below = kt * (th_mid - th_below);
        let torque = above - below - damping * wj;
        let w_end = wj + h * torque / inertia;
        let th_end = th_mid + half * w_end;
        above = below;
        th_mid = th_below;
        (w_end, th_end)
    };
    let last = n - 2;
    let params = c.node_torsional_damping[..last]
        .iter()
        .zip(&c.node_inertia[..last]);
    let below = th[1..].iter().zip(&w[1..]);
    let out = next.angular_velocity[..last]
        .iter_mut()
        .zip(&mut next.angle[..last]);
    for (((&wj, (&tb, &wb)), (&damping, &inertia)), (w_out, th_out)) in
        w[..last].iter().zip(below).zip(params).zip(out)
    {
        (*w_out, *th_out) = torsion(tb + half * wb, wj, damping, inertia);
    }
    (next.angular_velocity[last], next.angle[last]) = torsion(
        m.upper_angle(z_mid),
        w[last],
        c.node_torsional_damping[last],
        c.node_inertia[last],
    );
    if let Some(wall) = &c.wall {
        next.wall = wall_friction(c, wall, now, next, collar_axial(z_mid), h);
    }
    Link::chained(tension_bottom, above, torque_top)
}

/// The stationary chain for the lumped stationary state `st` (`docs/model.md` 6): rigid
/// motion at `(V, Omega)` with each element's static stretch and twist, the loads summed
/// from the bottom (weights less damping at `V`; damping at `Omega`), so that its forces
/// balance exactly. Returns the state and the top-drive angle (`lumped_angle` for `N = 1`).
pub(crate) fn stationary(
    chain: Option<&Chain>,
    m: &StringModel,
    st: &Stationary,
    z: &Coords,
    hookload: f64,
    lumped_angle: f64,
) -> (ChainState, f64) {
    let Some(chain) = chain else {
        return (ChainState::default(), lumped_angle);
    };
    let c = &chain.model;
    let n = c.elements;
    let (speed_v, speed_w) = (st.rop, st.speed);
    let mut s = ChainState {
        axial_position: vec![0.0; n],
        axial_velocity: vec![speed_v; n],
        angle: vec![0.0; n - 1],
        angular_velocity: vec![speed_w; n - 1],
        wall: WallForces::default(),
    };
    let load = |j: usize| c.node_weight[j] - c.node_axial_damping[j] * speed_v;
    // Tension in the last element: the hookload less every node's load above the collars.
    let mut tension = hookload - (0..n).map(load).sum::<f64>();
    let mut x_below = collar_axial(z);
    for j in (0..n).rev() {
        let x = x_below - tension / c.axial_stiffness;
        s.axial_position[j] = x;
        tension += load(j);
        x_below = x;
    }
    // Torque in the last element: the lumped pipe torque less the nodes' damping (the
    // lumped `D_ta` is the nodes' and the collars'). Above, each node adds its damping and
    // the wall's kinetic friction at the static tensions (its share of the slip's rotation;
    // the ROP's axial share is left out, so that the collars keep the lumped state's
    // tension).
    let damping = |j: usize| c.node_torsional_damping[j] * speed_w;
    let (friction, wall) = wall_torques(c, &s.axial_position, collar_axial(z), speed_v, speed_w);
    s.wall = wall;
    let drag = |j: usize| damping(j) + friction[j];
    let mut torque = st.pipe_torque - (0..n - 1).map(damping).sum::<f64>();
    let mut th_below = m.upper_angle(z);
    for j in (0..n - 1).rev() {
        let th = th_below + torque / c.torsional_stiffness;
        s.angle[j] = th;
        torque += drag(j);
        th_below = th;
    }
    let topdrive_angle = th_below + torque / c.torsional_stiffness;
    (s, topdrive_angle)
}

/// The surface torque and the pipe outputs at the end of a step (`N = 1`: the lumped
/// pipe spring, the top drive and the upper body). In line, the chain's own way out of
/// line: a lumped string's outputs are a few products, less than the call and the pipe
/// outputs handed back through memory (formed once per communication step).
#[allow(clippy::too_many_arguments)]
#[inline]
pub(crate) fn outputs(
    chain: Option<&Chain>,
    s: &ChainState,
    m: &StringModel,
    p: &Params,
    z: &Coords,
    v: &Coords,
    phi_td: f64,
    topdrive_speed: f64,
    hookload: f64,
) -> (f64, PipeOutputs) {
    let body = m.body_velocities(v);
    let twist = phi_td - m.upper_angle(z);
    let Some(chain) = chain else {
        let out = PipeOutputs {
            tension: hookload,
            twist,
            speed_top: topdrive_speed,
            speed_middle: 0.5 * (topdrive_speed + body.upper_angular),
            speed_bottom: body.upper_angular,
            velocity_top: body.upper_axial,
            velocity_middle: body.upper_axial,
            velocity_bottom: body.upper_axial,
            ..PipeOutputs::default()
        };
        return (p.string.c_p * twist, out);
    };
    chained_outputs(chain, s, body, twist, phi_td, topdrive_speed)
}

/// [`outputs`] of a pipe chain (`N >= 2`): the top element's spring, the nodes at the
/// ends and at mid-length.
#[inline(never)]
fn chained_outputs(
    chain: &Chain,
    s: &ChainState,
    body: BodyVelocities,
    twist: f64,
    phi_td: f64,
    topdrive_speed: f64,
) -> (f64, PipeOutputs) {
    let c = &chain.model;
    let n = c.elements;
    // Node i (0..=N) at depth i L / N along the pipe; interpolate at mid-length.
    let angular = |i: usize| match i {
        0 => topdrive_speed,
        i if i == n => body.upper_angular,
        i => s.angular_velocity[i - 1],
    };
    let axial = |i: usize| {
        if i == n {
            body.upper_axial
        } else {
            s.axial_velocity[i]
        }
    };
    let middle = |f: &dyn Fn(usize) -> f64| {
        if n % 2 == 0 {
            f(n / 2)
        } else {
            0.5 * (f(n / 2) + f(n / 2 + 1))
        }
    };
    let out = PipeOutputs {
        tension: c.axial_stiffness * (s.axial_position[1] - s.axial_position[0]),
        twist,
        speed_top: topdrive_speed,
        speed_middle: middle(&angular),
        speed_bottom: body.upper_angular,
        velocity_top: s.axial_velocity[0],
        velocity_middle: middle(&axial),
        velocity_bottom: body.upper_axial,
        wall_torque: s.wall.torque,
        wall_drag: s.wall.drag,
        wall_normal_force: s.wall.normal,
        stuck_nodes: s.wall.stuck,
    };
    (c.torsional_stiffness * (phi_td - s.angle[0]), out)
}
