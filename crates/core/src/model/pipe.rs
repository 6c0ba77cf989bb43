//! The drill pipe as a chain of `N` lumped elements (`docs/model.md` 12): the pipe's mass,
//! polar inertia and stiffnesses from its geometry, the element properties of the chain
//! and of the upper collars at its lower end, the core model the chain hangs on, and the
//! explicit step's stability limit and the scheme that steps it.
//!
//! `string.C_p` sets the pipe's torsional stiffness at every `N` (an element has `N C_p`);
//! `pipe.*` set its mass, inertia and axial stiffness `E A / L` (an element has
//! `N E A / L`); `string.M_a` and `string.I_a`, the upper assembly's mass and
//! Rayleigh-equivalent inertia, must contain the pipe (checked). `N = 1` and large `N` are
//! the same string when these describe the same pipe (the defaults do). For `N >= 2` the
//! pipe's own mass `m_p` and inertia `I_p` leave the rigid upper body, which keeps the upper
//! collars: `M_a - m_p` and `I_a - I_p / 3`, plus the lower half of the last element. The
//! upper weight and the viscous dampers `D_a`, `D_ta` are spread over the upper assembly in
//! proportion to mass and inertia (not per unit length, which would need the collars'
//! length, unknown to the lumped model), so a rigid motion feels exactly the lumped totals
//! and the damping, mass-proportional, does not couple the undamped modes. The bit body
//! keeps the lumped `W_b`.
//!
//! Topology, torsion: the top-drive angle (prescribed), `N` springs `N C_p` through the
//! pipe nodes `1..N-1` (inertia `I_p / N` each) down to the collars' angle `Phi_a`. Axially:
//! the top node 0 (mass `m_p / 2N`, carrying the hookload), nodes `1..N-1` (`m_p / N`),
//! and `N` springs `N E A / L`, the last one to the collars' axial coordinate.

use super::params::{invalid, Params};
use super::string::StringModel;
use super::survey::{NormalLoad, Survey};
use crate::error::Error;
use nalgebra::{DMatrix, DVector};

/// Largest `string.elements`: 1.5 m elements at the default length, shorter than one
/// 9 m pipe joint, below which a lumped-mass element no longer stands for a length of
/// uniform pipe; the state stays small (4 N numbers), and the explicit limit allows it at
/// 1e-4 s (up to 2.4e-4 s).
pub const MAX_ELEMENTS: i32 = 1000;

/// Share of the explicit step's stability limit a step may use: `h^2 w^2 + 2 h c` must
/// stay below `4 SAFETY^2` (exactly `4` is the Stormer-Verlet limit of a mode of
/// frequency `w` with a velocity damping rate `c`).
pub const STABILITY_SAFETY: f64 = 0.8;

/// How the chain's springs and dampers are stepped (`solver.pipe_scheme`,
/// `docs/model.md` 12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PipeScheme {
    /// Stormer-Verlet: the forces at the midpoint, stable up to [`ChainModel::max_step`].
    Explicit,
    /// The trapezoidal rule on the chain's linear forces: one tridiagonal solve per step,
    /// stable at any step.
    Implicit,
}

/// The scheme the chain of `params` is stepped with (nothing for `string.elements = 1`),
/// refusing a `solver.step` the explicit chain cannot take where it must be explicit: a
/// simulation's check, not a parameter relation (the linearization takes no time steps).
pub fn check_chain_step(params: &Params) -> Result<Option<PipeScheme>, Error> {
    match ChainModel::new(params)? {
        Some(chain) => chain.scheme(params).map(Some),
        None => Ok(None),
    }
}

/// The pipe's totals from its geometry and the string's steel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PipeProperties {
    /// Length `L`, m.
    pub length: f64,
    /// Mass `m_p = mass_factor rho A L`, kg.
    pub mass: f64,
    /// Polar inertia `I_p = rho J L`, kg m2.
    pub inertia: f64,
    /// Axial stiffness of the whole pipe `E A / L`, N/m.
    pub axial_stiffness: f64,
    /// Torsional stiffness of the whole pipe, `string.C_p`, N m/rad.
    pub torsional_stiffness: f64,
}

impl PipeProperties {
    /// The pipe of `params.pipe` in the steel of `string.steel_density`.
    pub fn new(params: &Params) -> Self {
        let g = &params.pipe;
        let rho = params.string.steel_density;
        let (od2, id2) = (g.outer_diameter.powi(2), g.inner_diameter.powi(2));
        let area = std::f64::consts::FRAC_PI_4 * (od2 - id2);
        let polar = std::f64::consts::PI / 32.0 * (od2 * od2 - id2 * id2);
        PipeProperties {
            length: g.length,
            mass: g.mass_factor * rho * area * g.length,
            inertia: rho * polar * g.length,
            axial_stiffness: g.youngs_modulus * area / g.length,
            torsional_stiffness: params.string.c_p,
        }
    }

    /// Torsional wave speed `c_t = L sqrt(C_p / I_p)` (= `sqrt(G / rho)`), m/s.
    pub fn torsional_wave_speed(&self) -> f64 {
        self.length * (self.torsional_stiffness / self.inertia).sqrt()
    }

    /// Axial wave speed `L sqrt((E A / L) / m_p)` (= `sqrt(E / (mass_factor rho))`), m/s.
    pub fn axial_wave_speed(&self) -> f64 {
        self.length * (self.axial_stiffness / self.mass).sqrt()
    }
}

/// The chain's element properties, built once from the parameters (`N >= 2`).
#[derive(Debug, Clone, PartialEq)]
pub struct ChainModel {
    /// Elements `N`.
    pub elements: usize,
    /// The pipe's totals.
    pub pipe: PipeProperties,
    /// Axial stiffness of one element `N E A / L`, N/m.
    pub axial_stiffness: f64,
    /// Torsional stiffness of one element `N C_p`, N m/rad.
    pub torsional_stiffness: f64,
    /// Masses of the axial nodes `0..N-1`, kg (`m_p / 2N` at the top, `m_p / N` below).
    pub node_mass: Vec<f64>,
    /// Buoyed axial weights of the axial nodes, N.
    pub node_weight: Vec<f64>,
    /// Axial damping of the axial nodes, N s/m.
    pub node_axial_damping: Vec<f64>,
    /// Inertias of the torsional nodes `1..N-1` (index 0 is node 1), kg m2.
    pub node_inertia: Vec<f64>,
    /// Torsional damping of the torsional nodes, N m s/rad.
    pub node_torsional_damping: Vec<f64>,
    /// Upper collars' mass `M_a - m_p + m_p / 2N`, kg.
    pub collar_mass: f64,
    /// Upper collars' inertia `I_a - I_p / 3 + I_p / 2N`, kg m2.
    pub collar_inertia: f64,
    /// Upper collars' share of the upper weight, N.
    pub collar_weight: f64,
    /// Upper collars' share of `D_a`, N s/m.
    pub collar_axial_damping: f64,
    /// Upper collars' share of `D_ta`, N m s/rad.
    pub collar_torsional_damping: f64,
    /// The bit body's axial weight, N (section 4's `W_b`).
    pub lower_weight: f64,
    /// The wall along the pipe, when a survey presses it anywhere.
    pub wall: Option<WallModel>,
    /// The weights are each body's along a survey that is not vertical everywhere (else
    /// section 4's, bit for bit).
    pub weights_along_hole: bool,
}

/// The wall's contact along the pipe (`docs/model.md` 17): each element's soft-string
/// normal load, the contact radius and the friction coefficients. Element `i` (1..N, index
/// `i - 1`) gives half its normal force to each of its end nodes among `1..N-1`; the top
/// node's half (it hangs from the hook) goes to node 1 and the collars' half to node
/// `N - 1` (the collars' own contact is the stabilizers').
///
/// An element is cut at the survey's stations into pieces, each pressed on its own: where
/// the curvature jumps (at a station) the string may touch the high side above and the
/// low side below, and a single vector sum over the element would let the two cancel.
#[derive(Debug, Clone, PartialEq)]
pub struct WallModel {
    /// The pieces' normal loads, element by element.
    pub pieces: Vec<NormalLoad>,
    /// Element `i`'s pieces are `pieces[starts[i - 1]..starts[i]]` (`N + 1` entries).
    pub starts: Vec<usize>,
    /// Contact radius, the pipe's outer radius, m.
    pub radius: f64,
    /// Friction coefficient while a node sticks.
    pub mu_static: f64,
    /// Friction coefficient while a node slides.
    pub mu_kinetic: f64,
}

impl WallModel {
    /// Node `j`'s (1..N-1) share of its elements' normal forces `above` (element `j`)
    /// and `below` (element `j + 1`) in a chain of `n` elements, N: half of each, node 1
    /// also the top node's half of element 1, node `N - 1` the collars' half of element `N`.
    #[inline]
    pub fn node_share(j: usize, n: usize, above: f64, below: f64) -> f64 {
        let mut normal = 0.5 * (above + below);
        if j == 1 {
            normal += 0.5 * above;
        }
        if j == n - 1 {
            normal += 0.5 * below;
        }
        normal
    }

    /// Node `j`'s (1..N-1) share of the normal forces of its elements at their tensions
    /// `tension(i)` (element `i`, 1..N), N.
    #[inline]
    pub fn node_normal(&self, j: usize, n: usize, tension: impl Fn(usize) -> f64) -> f64 {
        let above = self.element_force(j, tension(j));
        Self::node_share(j, n, above, self.element_force(j + 1, tension(j + 1)))
    }

    /// The wall's normal force on element `i` (1..N) at effective tension `tension`, N.
    #[inline]
    pub fn element_force(&self, i: usize, tension: f64) -> f64 {
        self.pieces[self.starts[i - 1]..self.starts[i]]
            .iter()
            .map(|piece| piece.force(tension))
            .sum()
    }
}

impl ChainModel {
    /// The chain of `params` (`None` for `string.elements = 1`, the lumped model). Refuses
    /// a pipe heavier than `string.M_a` or stiffer in inertia than `string.I_a` allows.
    /// The scheme and the explicit step's limit are a separate check,
    /// [`ChainModel::scheme`], made where a simulation is built: the linearization takes
    /// no time steps.
    pub fn new(params: &Params) -> Result<Option<Self>, Error> {
        let s = &params.string;
        if s.elements <= 1 {
            return Ok(None);
        }
        let n = s.elements as usize;
        let nf = n as f64;
        let pipe = PipeProperties::new(params);
        let collar_mass_rest = s.m_a - pipe.mass;
        if collar_mass_rest <= 0.0 {
            return Err(invalid(
                "string.M_a",
                s.m_a,
                &format!(
                    "must exceed the pipe's mass {:.1} kg (pipe.*, string.steel_density) when \
                     string.elements >= 2: the rest is the upper collars",
                    pipe.mass
                ),
            ));
        }
        let collar_inertia_rest = s.i_a - pipe.inertia / 3.0;
        if collar_inertia_rest <= 0.0 {
            return Err(invalid(
                "string.I_a",
                s.i_a,
                &format!(
                    "must exceed a third of the pipe's polar inertia, {:.2} kg m2 (pipe.*, \
                     string.steel_density), when string.elements >= 2: the rest is the upper collars",
                    pipe.inertia / 3.0
                ),
            ));
        }
        let element_mass = pipe.mass / nf;
        let element_inertia = pipe.inertia / nf;
        let mut node_mass = vec![element_mass; n];
        node_mass[0] = 0.5 * element_mass;
        let collar_mass = collar_mass_rest + 0.5 * element_mass;
        let node_inertia = vec![element_inertia; n - 1];
        let collar_inertia = collar_inertia_rest + 0.5 * element_inertia;
        // The upper assembly's totals: sum of the node masses and the collars' is M_a.
        let (weight_upper, weight_lower) = super::well::axial_weights(params);
        let per_mass = |total: f64, m: f64| total * (m / s.m_a);
        let survey = Survey::parse(&params.well.survey)?;
        let inertia_total = collar_inertia + node_inertia.iter().sum::<f64>();
        let per_inertia = |total: f64, i: f64| total * (i / inertia_total);
        let (node_weight, collar_weight, lower_weight, wall) = match &survey {
            None => (
                node_mass
                    .iter()
                    .map(|&m| per_mass(weight_upper, m))
                    .collect(),
                per_mass(weight_upper, collar_mass),
                weight_lower,
                None,
            ),
            Some(survey) => along_survey(params, survey, &node_mass, collar_mass, &pipe),
        };
        let weights_along_hole = survey.as_ref().is_some_and(|s| !s.is_vertical());
        let chain = ChainModel {
            elements: n,
            pipe,
            axial_stiffness: nf * pipe.axial_stiffness,
            torsional_stiffness: nf * pipe.torsional_stiffness,
            node_weight,
            node_axial_damping: node_mass.iter().map(|&m| per_mass(s.d_a, m)).collect(),
            node_torsional_damping: node_inertia
                .iter()
                .map(|&i| per_inertia(s.d_ta, i))
                .collect(),
            node_mass,
            node_inertia,
            collar_mass,
            collar_inertia,
            collar_weight,
            collar_axial_damping: per_mass(s.d_a, collar_mass),
            collar_torsional_damping: per_inertia(s.d_ta, collar_inertia),
            lower_weight,
            wall,
            weights_along_hole,
        };
        Ok(Some(chain))
    }

    /// The string's axial weights `(upper assembly, bit body)` along a survey's hole, N:
    /// the nodes' and the collars', the bit body's; `None` when the weights are section
    /// 4's (no survey, or a vertical one).
    pub fn along_hole_weights(&self) -> Option<(f64, f64)> {
        self.weights_along_hole.then(|| {
            let upper = self.node_weight.iter().sum::<f64>() + self.collar_weight;
            (upper, self.lower_weight)
        })
    }

    /// Upper bounds of the chain's highest angular frequencies `(axial, torsional)`, rad/s:
    /// Gershgorin's bound on `M^-1 K`, the largest row sum of `|K|` over its node's mass
    /// (`4 k / m` for a node between two elements, `2 k / m` for an end; the chain's own
    /// rows, the collars' other forces being the lumped model's).
    pub fn frequency_bounds(&self) -> (f64, f64) {
        let k = self.axial_stiffness;
        let mut axial = 2.0 * k / self.node_mass[0];
        for &m in &self.node_mass[1..] {
            axial = axial.max(4.0 * k / m);
        }
        axial = axial.max(2.0 * k / self.collar_mass);
        let kt = self.torsional_stiffness;
        let mut torsional = 2.0 * kt / self.collar_inertia;
        for &i in &self.node_inertia {
            torsional = torsional.max(4.0 * kt / i);
        }
        (axial.sqrt(), torsional.sqrt())
    }

    /// Largest damping rate `D / m` of a node, `(axial, torsional)`, 1/s.
    fn damping_rates(&self) -> (f64, f64) {
        let max_rate = |d: &[f64], m: &[f64], dc: f64, mc: f64| {
            d.iter().zip(m).map(|(d, m)| d / m).fold(dc / mc, f64::max)
        };
        (
            max_rate(
                &self.node_axial_damping,
                &self.node_mass,
                self.collar_axial_damping,
                self.collar_mass,
            ),
            max_rate(
                &self.node_torsional_damping,
                &self.node_inertia,
                self.collar_torsional_damping,
                self.collar_inertia,
            ),
        )
    }

    /// The largest stable step, s: the root of `h^2 w^2 + 2 h c = 4 SAFETY^2` for the
    /// tighter of the axial and torsional chains.
    pub fn max_step(&self) -> f64 {
        let (wa, wt) = self.frequency_bounds();
        let (ca, ct) = self.damping_rates();
        let limit = 4.0 * STABILITY_SAFETY * STABILITY_SAFETY;
        let root = |w: f64, c: f64| (-c + (c * c + limit * w * w).sqrt()) / (w * w);
        root(wa, ca).min(root(wt, ct))
    }

    /// The scheme of `params`' `solver.pipe_scheme` at its `solver.step`: auto is explicit
    /// up to [`ChainModel::max_step`] and implicit beyond it. The implicit chain takes no
    /// friction along a surveyed well (each node's disc law is exact only where the nodes
    /// decouple, in the explicit chain): there a step beyond the limit is refused, naming
    /// `string.elements`, and an implicit scheme, naming `solver.pipe_scheme`.
    pub fn scheme(&self, params: &Params) -> Result<PipeScheme, Error> {
        let step = params.solver.step;
        let mode = params.solver.pipe_scheme;
        let within = step <= self.max_step();
        match mode {
            0 | 1 if within => Ok(PipeScheme::Explicit),
            0 if self.wall.is_none() => Ok(PipeScheme::Implicit),
            0 | 1 => Err(self.beyond_limit(step)),
            2 if self.wall.is_none() => Ok(PipeScheme::Implicit),
            2 => Err(invalid(
                "solver.pipe_scheme",
                2.0,
                "implicit cannot take the wall's friction along well.survey (its node law is \
                 exact only in the explicit chain, whose nodes decouple): use auto or explicit",
            )),
            m => Err(invalid(
                "solver.pipe_scheme",
                m as f64,
                "must be 0 (auto), 1 (explicit) or 2 (implicit)",
            )),
        }
    }

    /// The error of a `step` beyond [`ChainModel::max_step`] for the explicit chain; it
    /// names `string.elements`.
    fn beyond_limit(&self, step: f64) -> Error {
        let max = self.max_step();
        let (wa, wt) = self.frequency_bounds();
        let implicit = if self.wall.is_some() {
            " (the implicit chain, solver.pipe_scheme = implicit, takes no friction along well.survey)"
        } else {
            " (or solver.pipe_scheme = auto or implicit)"
        };
        invalid(
            "string.elements",
            self.elements as f64,
            &format!(
                "{} elements with solver.step = {step:e} s make the explicit chain unstable: \
                 its highest frequencies reach {wa:.0} rad/s (axial) and {wt:.0} rad/s \
                 (torsional), which needs solver.step <= {max:.3e} s, or fewer \
                 string.elements{implicit}",
                self.elements
            ),
        )
    }

    /// The core model (regulator, bit, stabilizers; `docs/model.md` 2) with the upper body
    /// reduced to the upper collars: their mass, inertia and shares of weight and damping,
    /// and no pipe spring (the chain's last elements act on it instead).
    pub fn core_model(&self, params: &Params) -> Result<StringModel, Error> {
        let mut p = params.clone();
        p.string.m_a = self.collar_mass;
        p.string.i_a = self.collar_inertia;
        p.string.d_a = self.collar_axial_damping;
        p.string.d_ta = self.collar_torsional_damping;
        p.string.c_p = 0.0;
        let mut model = StringModel::new(&p)?;
        // Both weights from the whole string: with the collars' mass alone, a steep well's
        // lost weight `B_f g M_ds (1 - cos Theta)` would come off the bit body too early.
        model.weight_upper = self.collar_weight;
        model.weight_lower = self.lower_weight;
        Ok(model)
    }

    /// Stiffness and (diagonal) mass of the undamped torsional chain with the top-drive
    /// end clamped and a rigid tip of inertia `tip` (the collars' `collar_inertia` plus what
    /// moves with them) at the bottom: `N` coordinates, nodes `1..N-1` and the tip.
    pub fn torsional_matrices(&self, tip: f64) -> (DMatrix<f64>, DVector<f64>) {
        let n = self.elements;
        let mut mass = DVector::zeros(n);
        for (j, &i) in self.node_inertia.iter().enumerate() {
            mass[j] = i;
        }
        mass[n - 1] = tip;
        // Spring 1 ties node 1 to the clamped top; spring j + 1 ties node j to node j + 1.
        (chain_stiffness(n, self.torsional_stiffness, true), mass)
    }

    /// Stiffness and mass of the undamped axial chain with the top free (a constant
    /// hookload) and a rigid tip of mass `tip` at the bottom: `N + 1` coordinates, nodes
    /// `0..N-1` and the tip. It has one rigid-body mode at zero frequency.
    pub fn axial_matrices(&self, tip: f64) -> (DMatrix<f64>, DVector<f64>) {
        let n = self.elements;
        let mut mass = DVector::zeros(n + 1);
        for (j, &m) in self.node_mass.iter().enumerate() {
            mass[j] = m;
        }
        mass[n] = tip;
        (chain_stiffness(n + 1, self.axial_stiffness, false), mass)
    }
}

/// The weights along a survey (`docs/model.md` 17): each pipe node's buoyed weight times
/// the cosine of the inclination at its measured depth (node `j` at `j L / N`; the
/// collars' half element at `L`), the collars' and the bit body's as section 4's with the
/// inclination at the bit (the loss `B_f g M_ds (1 - cos Theta)` off the collars first),
/// and the wall's loads, `None` when nothing presses on it (a vertical hole).
fn along_survey(
    params: &Params,
    survey: &Survey,
    node_mass: &[f64],
    collar_mass: f64,
    pipe: &PipeProperties,
) -> (Vec<f64>, f64, f64, Option<WallModel>) {
    let s = &params.string;
    let n = node_mass.len();
    let element = pipe.length / n as f64;
    let bg = params.buoyancy() * super::params::GRAVITY;
    let per_mass = |m: f64| (bg * s.m_a) * (m / s.m_a);
    let node_weight = node_mass
        .iter()
        .enumerate()
        .map(|(j, &m)| per_mass(m) * survey.tangent(j as f64 * element).z)
        .collect();
    let theta = survey.inclination(super::well::bit_md(params));
    let loss = bg * params.well.m_ds * (1.0 - theta.cos());
    // The collars carry the pipe's last half element, which lies along the hole at `L`.
    let half_element = node_mass[n - 1] / 2.0;
    let pipe_end = survey.tangent(pipe.length).z;
    let collars = per_mass(collar_mass) - per_mass(half_element) * (1.0 - pipe_end);
    let (collars, lower) = super::well::take_loss(collars, bg * s.m_b, loss);
    let weight_per_length = bg * pipe.mass / pipe.length;
    let (mut pieces, mut starts) = (Vec::new(), vec![0]);
    for i in 0..n {
        let (top, bottom) = (i as f64 * element, (i + 1) as f64 * element);
        let cuts = survey
            .stations()
            .iter()
            .map(|st| st.md)
            .filter(|&md| md > top && md < bottom);
        let mut from = top;
        for to in cuts.chain(std::iter::once(bottom)) {
            pieces.push(NormalLoad::of_interval(survey, from, to, weight_per_length));
            from = to;
        }
        starts.push(pieces.len());
    }
    let wall = (!pieces.iter().all(NormalLoad::is_zero)).then(|| WallModel {
        pieces,
        starts,
        radius: 0.5 * params.pipe.outer_diameter,
        mu_static: params.well.mu_static,
        mu_kinetic: params.well.mu_kinetic,
    });
    (node_weight, collars, lower, wall)
}

/// The tridiagonal stiffness of `dofs` nodes in a row joined by springs `k`, with one
/// more spring from the first node to a fixed point when `clamped_top`.
fn chain_stiffness(dofs: usize, k: f64, clamped_top: bool) -> DMatrix<f64> {
    let mut stiffness = DMatrix::zeros(dofs, dofs);
    if clamped_top {
        stiffness[(0, 0)] += k;
    }
    for j in 0..dofs - 1 {
        stiffness[(j, j)] += k;
        stiffness[(j + 1, j + 1)] += k;
        stiffness[(j, j + 1)] -= k;
        stiffness[(j + 1, j)] -= k;
    }
    stiffness
}
