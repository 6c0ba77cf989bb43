//! The pipe chain's implicit step (`solver.pipe_scheme` implicit, `docs/model.md` 12): the
//! trapezoidal rule on the chain's springs and dampers, so that no step length makes it
//! unstable, at the cost of one tridiagonal solve per chain and step, linear in `N`.
//!
//! With `x_M = x + h/2 v` the midpoint positions of the explicit step and `D = v' - v` the
//! velocity change, the springs act at the mean position `x_bar = (x + x')/2 = x_M + h/4 D`
//! and the dampers at the mean velocity `v_bar = v + D/2`. The node equations
//! `m D = h (w - d v_bar + T_below(x_bar) - T_above(x_bar))` are then
//!
//! ```text
//! (m + h/2 d + h^2/4 k n_j) D_j - h^2/4 k (D_{j-1} + D_{j+1}) = h F_j(x_M, v)
//! ```
//!
//! with `n_j` the springs on node `j` and `F_j(x_M, v)` the explicit step's force: a
//! symmetric, strictly diagonally dominant tridiagonal system (Thomas' algorithm is
//! stable without pivoting). The ends are held where the explicit step holds them: the
//! top drive's angle and the collars at the midpoint, so the chain meets the core as
//! before, through its last element's force at `x_bar`. For the chain alone the rule is
//! exact in energy: the springs' work is the change of their energy and the dampers'
//! `d v_bar^2 h` (`chain_energy`).

use super::chain::{collar_axial, Chain, ChainState, Link};
use crate::model::coordinates::Coords;
use crate::model::pipe::{ChainModel, PipeScheme};
use crate::model::string::StringModel;

/// The tridiagonal systems' elimination for one step length, formed when the step length
/// changes (a simulation's own step, or a step shortened to meet an off-grid time): per node
/// the back substitution's factor `e_j = c / p_j` and the reciprocal pivot `1 / p_j`, with
/// `c = h^2/4 k` and `p_j = diag_j - c e_{j-1}`. Its vectors keep their length: forming it
/// again allocates nothing.
#[derive(Debug, Clone, Default)]
pub(crate) struct Factors {
    /// The step length they are for, s (NaN: none yet).
    step: f64,
    axial: Elimination,
    torsion: Elimination,
}

#[derive(Debug, Clone, Default)]
struct Elimination {
    coupling: f64,
    factor: Vec<f64>,
    inverse_pivot: Vec<f64>,
}

impl Elimination {
    /// The elimination of the chain with node masses `mass`, dampers `damping`, `springs`
    /// springs on each node (`springs(j)`) of stiffness `k`, at step `h`.
    fn form(
        &mut self,
        mass: &[f64],
        damping: &[f64],
        springs: impl Fn(usize) -> f64,
        k: f64,
        h: f64,
    ) {
        let coupling = 0.25 * h * h * k;
        self.coupling = coupling;
        self.factor.resize(mass.len(), 0.0);
        self.inverse_pivot.resize(mass.len(), 0.0);
        let mut e = 0.0;
        for (j, (&m, &d)) in mass.iter().zip(damping).enumerate() {
            let pivot = m + 0.5 * h * d + coupling * springs(j) - coupling * e;
            let inverse = 1.0 / pivot;
            e = coupling * inverse;
            self.factor[j] = e;
            self.inverse_pivot[j] = inverse;
        }
    }
}

impl Factors {
    /// The factors of `chain` at its `solver.step` (empty for an explicit or no chain).
    pub(crate) fn new(chain: Option<&Chain>, step: f64) -> Self {
        let mut f = Factors {
            step: f64::NAN,
            ..Factors::default()
        };
        if let Some(chain) = chain.filter(|c| c.scheme == PipeScheme::Implicit) {
            f.form(&chain.model, step);
        }
        f
    }

    /// Forms the factors for step length `h`: axially node 0 has one spring (the hookload
    /// above it), every other node two; in torsion every node has two.
    fn form(&mut self, c: &ChainModel, h: f64) {
        let one_at_top = |j: usize| if j == 0 { 1.0 } else { 2.0 };
        let k = c.axial_stiffness;
        self.axial
            .form(&c.node_mass, &c.node_axial_damping, one_at_top, k, h);
        let kt = c.torsional_stiffness;
        self.torsion
            .form(&c.node_inertia, &c.node_torsional_damping, |_| 2.0, kt, h);
        self.step = h;
    }
}

/// Back substitution from the last node up, `D_j = d_j + e_j D_{j+1}` (the eliminated right
/// sides `d` in `velocity`), then each node's end velocity `v + D` and position
/// `x_M + h/2 v'` in place. Returns the velocity changes of the first and the last node.
#[inline(always)]
fn substitute(
    factor: &[f64],
    velocity: &mut [f64],
    position: &mut [f64],
    x: &[f64],
    v: &[f64],
    half: f64,
) -> (f64, f64) {
    let last = v.len() - 1;
    let end = |change: f64, j_out: (&mut f64, &mut f64), xj: f64, vj: f64| {
        let v_end = vj + change;
        *j_out.0 = v_end;
        *j_out.1 = xj + half * vj + half * v_end;
    };
    let last_change = velocity[last];
    end(
        last_change,
        (&mut velocity[last], &mut position[last]),
        x[last],
        v[last],
    );
    let mut change = last_change;
    let out = velocity[..last].iter_mut().zip(position[..last].iter_mut());
    for (((&e, (v_out, x_out)), &xj), &vj) in factor.iter().zip(out).zip(x).zip(v).rev() {
        change = *v_out + e * change;
        end(change, (v_out, x_out), xj, vj);
    }
    (change, last_change)
}

/// The chain's whole step of length `h` into `next` by the trapezoidal rule, the ends held
/// at the collars' `z_mid` and the top drive's `phi_td_mid`; returns the last elements'
/// forces on the collars and the first's on the top drive, at the mean positions.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
pub(super) fn step(
    chain: &Chain,
    factors: &mut Factors,
    now: &ChainState,
    next: &mut ChainState,
    m: &StringModel,
    h: f64,
    z_mid: &Coords,
    phi_td_mid: f64,
    hookload: f64,
) -> Link {
    let c = &chain.model;
    if factors.step != h {
        factors.form(c, h);
    }
    let n = c.elements;
    let half = 0.5 * h;
    let quarter = 0.25 * h;

    // Axial: nodes 0..N-1, the top one under the hookload, the last spring to the collars.
    // Forward: each node's explicit force `F_j(x_M, v)` and its eliminated right side.
    let k = c.axial_stiffness;
    let (x, v) = (&now.axial_position, &now.axial_velocity);
    let f = &factors.axial;
    let collar = collar_axial(z_mid);
    let mut above = hookload;
    let mut x_mid = x[0] + half * v[0];
    let mut eliminated = 0.0;
    // `d_j = (h F_j + c d_{j-1}) / p_j`, as `h F_j / p_j + e_j d_{j-1}`: one product and
    // one sum on the chain of dependent nodes.
    let mut node = |x_below: f64, vj: f64, weight: f64, damping: f64, (e, inverse): (f64, f64)| {
        let below = k * (x_below - x_mid);
        let force = weight - damping * vj + below - above;
        eliminated = h * force * inverse + e * eliminated;
        above = below;
        x_mid = x_below;
        eliminated
    };
    let last = n - 1;
    let params = c.node_weight[..last]
        .iter()
        .zip(&c.node_axial_damping[..last])
        .zip(f.factor[..last].iter().zip(&f.inverse_pivot[..last]));
    let below = x[1..].iter().zip(&v[1..]);
    for (((&vj, (&xb, &vb)), ((&weight, &damping), (&e, &inverse))), out) in v[..last]
        .iter()
        .zip(below)
        .zip(params)
        .zip(&mut next.axial_velocity[..last])
    {
        *out = node(xb + half * vb, vj, weight, damping, (e, inverse));
    }
    next.axial_velocity[last] = node(
        collar,
        v[last],
        c.node_weight[last],
        c.node_axial_damping[last],
        (f.factor[last], f.inverse_pivot[last]),
    );
    let (_, last_change) = substitute(
        &f.factor,
        &mut next.axial_velocity,
        &mut next.axial_position,
        x,
        v,
        half,
    );
    let tension_bottom = k * (collar - (x[last] + half * v[last] + quarter * last_change));

    // Torsion: nodes 1..N-1 (slots 0..N-2) between the top drive and the collars.
    let kt = c.torsional_stiffness;
    let (th, w) = (&now.angle, &now.angular_velocity);
    let f = &factors.torsion;
    let collar_angle = m.upper_angle(z_mid);
    let th_first = th[0] + half * w[0];
    let mut above = kt * (phi_td_mid - th_first);
    let mut th_mid = th_first;
    let mut eliminated = 0.0;
    let mut node = |th_below: f64, wj: f64, damping: f64, (e, inverse): (f64, f64)| {
        let below = kt * (th_mid - th_below);
        let torque = above - below - damping * wj;
        eliminated = h * torque * inverse + e * eliminated;
        above = below;
        th_mid = th_below;
        eliminated
    };
    let last = n - 2;
    let params = c.node_torsional_damping[..last]
        .iter()
        .zip(f.factor[..last].iter().zip(&f.inverse_pivot[..last]));
    let below = th[1..].iter().zip(&w[1..]);
    for (((&wj, (&tb, &wb)), (&damping, (&e, &inverse))), out) in w[..last]
        .iter()
        .zip(below)
        .zip(params)
        .zip(&mut next.angular_velocity[..last])
    {
        *out = node(tb + half * wb, wj, damping, (e, inverse));
    }
    next.angular_velocity[last] = node(
        collar_angle,
        w[last],
        c.node_torsional_damping[last],
        (f.factor[last], f.inverse_pivot[last]),
    );
    let (first_change, last_change) = substitute(
        &f.factor,
        &mut next.angular_velocity,
        &mut next.angle,
        th,
        w,
        half,
    );
    let torque_top = kt * (phi_td_mid - (th_first + quarter * first_change));
    let torque_bottom = kt * (th[last] + half * w[last] + quarter * last_change - collar_angle);
    Link::chained(tension_bottom, torque_bottom, torque_top)
}
