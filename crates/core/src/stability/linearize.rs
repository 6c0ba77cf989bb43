//! The linearization of the lumped BM and DR about the stationary drilling state
//! (`docs/model.md` 13), in the coordinates of [`crate::model::string`]: `x = [U_b, Phi_b, c]`
//! perturbed (DR off its stops), or `x = [U_b, Phi_b]` (BM, or a DR whose tool sits on a
//! stop).
//!
//! About the state `U_b' = V, Phi_b' = Omega_0` in full contact (`W_f = Wbar_f`,
//! `T_f = beta Wbar_f`, both constant), only the cutting forces vary: `W_c = n a zeta
//! epsilon d` and `T_c = 1/2 n a^2 epsilon d` with the state-dependent regenerative delay
//! linearized to one constant delay `t_n = 2 pi / (n Omega_0)`:
//! `delta d = dU_b(t) - dU_b(t - t_n) - (V / Omega_0) (dPhi_b(t) - dPhi_b(t - t_n))`.
//! The pipe spring, the regulator spring and every damper are linear already.
//!
//! The regulator: when the stationary contraction lies strictly between its stops, the
//! spring and damper act and the system has three coordinates. When it sits on a stop
//! (the spring force below the preload, or the stroke used up) the stop's reaction is
//! positive, a small perturbation does not lift the tool off it, and the DR linearizes
//! exactly like the BM: one body of mass `M_a + M_b` and inertia `I_a + I_b`.
//!
//! An inclined well adds the stabilizers' Coulomb friction. While the bit turns, each
//! stabilizer slips at `s_0 = (V, r_s Omega_0)` and its friction `-F s / |s|` has a
//! constant magnitude: its perturbation is `-(F / |s_0|) (I - s^ s^T) delta s`, a damper
//! acting only across the slip direction (mostly on the axial motion, since
//! `V << r_s Omega_0`). That is the exact linearization of the disc law about steady
//! slip, and it is included.
//!
//! A layered formation is linearized in the rock under the bit at the start depth, as if
//! that rock went on forever.
//!
//! The distributed pipe (`string.elements` `N >= 2`, `docs/model.md` 12) appends its nodes'
//! coordinates: the axial displacements of nodes `0..N-1`, then the angles of nodes
//! `1..N-1`, with the chain's own masses, springs and dampers (`ChainModel`, the same the
//! step uses); the upper body keeps the collars' mass and inertia, and the top drive,
//! speed-controlled, holds its end of the first torsional element still.

use super::system::{Body, LinearSystem, Motion};
use crate::error::Error;
use crate::model::bit_rock::bit_rock_law;
use crate::model::pipe::ChainModel;
use crate::model::stationary::{stationary, Stationary};
use crate::model::well::stabilizer_friction_bounds;
use crate::model::{Formation, Params, StringModel};
use nalgebra::{DMatrix, DVector, Vector3};

/// Which mechanical system the stationary state linearizes to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Configuration {
    /// The benchmark model (no regulator): two coordinates.
    Benchmark,
    /// The DR with its tool between the stops: spring and damper act, three coordinates.
    RegulatorFree,
    /// The DR with its tool on the open stop (`c = 0`): locked, linearized as the BM.
    RegulatorOnOpenStop,
    /// The DR with its tool on the closed stop (`c = c_max`): locked, as the BM.
    RegulatorOnClosedStop,
}

impl Configuration {
    /// A short name for tables: "BM", "DR free", "DR on open stop", "DR on closed stop".
    pub fn label(&self) -> &'static str {
        match self {
            Configuration::Benchmark => "BM",
            Configuration::RegulatorFree => "DR free",
            Configuration::RegulatorOnOpenStop => "DR on open stop",
            Configuration::RegulatorOnClosedStop => "DR on closed stop",
        }
    }
}

/// The linear system about one stationary state, with that state.
#[derive(Debug, Clone)]
pub struct Linearization {
    /// The delay system.
    pub system: LinearSystem,
    /// Which configuration it is.
    pub configuration: Configuration,
    /// At the depth-of-cut limit: the bit's axial motion is held to its rotation by the
    /// body's contact, and the system is reduced by that constraint (no delay is left).
    pub doc_limited: bool,
    /// The stationary state it linearizes about.
    pub stationary: Stationary,
}

/// Linearizes the model of `params` (BM or DR by `regulator.enabled`) about its stationary
/// state for hookload `hookload` (N) and top-drive speed `speed` (rad/s). `Ok(None)` when
/// that state does not drill (`V = 0`: the bit rests on the rock or the string does not
/// turn). At the depth-of-cut limit the system is reduced by the body's contact
/// ([`reduce_at_the_limit`]).
pub fn linearize(
    params: &Params,
    hookload: f64,
    speed: f64,
) -> Result<Option<Linearization>, Error> {
    params.validate()?;
    if params.topdrive.mode != 0 {
        return Err(crate::model::params::invalid(
            "topdrive.mode",
            params.topdrive.mode as f64,
            "the linearization holds the top drive's speed: only mode 0 (speed) is linearized",
        ));
    }
    if crate::model::well::deviated_survey(params) {
        return Err(Error::Scenario {
            field: "well.survey".into(),
            message: "the linearization does not take a survey yet: its weights along the \
                      hole and the wall's friction along the pipe are the time step's only \
                      (docs/model.md 17); use well.inclination for section 4's well"
                .into(),
        });
    }
    let model = StringModel::new(params)?;
    let rock = Formation::from_params(params)?.under_bit(0.0);
    let st = stationary(params, &model, &rock, hookload, speed);
    if !(st.rop > 0.0 && speed > 0.0) {
        return Ok(None);
    }
    let doc_limited = st.doc_limited();
    let configuration = if model.locked {
        Configuration::Benchmark
    } else if st.contraction <= 0.0 {
        Configuration::RegulatorOnOpenStop
    } else if st.contraction >= params.regulator.stroke {
        Configuration::RegulatorOnClosedStop
    } else {
        Configuration::RegulatorFree
    };
    let free = configuration == Configuration::RegulatorFree;
    let core = if free { 3 } else { 2 };
    let chain = ChainModel::new(params)?;
    let (axial_nodes, torsional_nodes) = chain
        .as_ref()
        .map_or((0, 0), |c| (c.elements, c.elements - 1));
    let m = core + axial_nodes + torsional_nodes;
    let s = &params.string;
    let k = model.kappa;
    // Body coordinates as maps of [U_b, Phi_b, c] (U = U_b + c + const, Phi_a = Phi_b + k c),
    // cut to the first `core` coordinates when the tool is locked, the chain's after them.
    let map = |v: [f64; 3]| {
        DVector::from_iterator(
            m,
            v.into_iter()
                .take(core)
                .chain(std::iter::repeat(0.0))
                .take(m),
        )
    };
    let (upper_mass, upper_inertia, upper_damping, upper_torsional_damping) = match &chain {
        Some(c) => (
            c.collar_mass,
            c.collar_inertia,
            c.collar_axial_damping,
            c.collar_torsional_damping,
        ),
        None => (s.m_a, s.i_a, s.d_a, s.d_ta),
    };
    let upper_axial = map([1.0, 0.0, 1.0]);
    let bit_axial = map([1.0, 0.0, 0.0]);
    let upper_angle = map([0.0, 1.0, k]);
    let bit_angle = map([0.0, 1.0, 0.0]);
    let contraction = map([0.0, 0.0, 1.0]);
    let mut bodies = vec![
        Body {
            name: "upper body, axial",
            motion: Motion::Axial,
            inertia: upper_mass,
            map: upper_axial.clone(),
        },
        Body {
            name: "bit body, axial",
            motion: Motion::Axial,
            inertia: s.m_b,
            map: bit_axial.clone(),
        },
        Body {
            name: "upper body, torsion",
            motion: Motion::Torsional,
            inertia: upper_inertia,
            map: upper_angle.clone(),
        },
        Body {
            name: "bit body, torsion",
            motion: Motion::Torsional,
            inertia: s.i_b,
            map: bit_angle.clone(),
        },
    ];
    let outer = |a: &DVector<f64>, c: f64| a * a.transpose() * c;
    let mut stiffness = DMatrix::zeros(m, m);
    let mut damping = outer(&upper_axial, upper_damping)
        + outer(&upper_angle, upper_torsional_damping)
        + outer(&bit_angle, s.d_tb);
    let mut motions = [Motion::Axial, Motion::Torsional, Motion::Axial][..core].to_vec();
    let mut coordinates = ["U_b", "Phi_b", "c"][..core].to_vec();
    match &chain {
        None => stiffness += outer(&upper_angle, s.c_p),
        Some(c) => {
            let unit = |i: usize| DVector::from_fn(m, |j, _| if j == i { 1.0 } else { 0.0 });
            let axial = |j: usize| unit(core + j);
            let angle = |j: usize| unit(core + axial_nodes + j - 1);
            for j in 0..axial_nodes {
                bodies.push(Body {
                    name: "pipe node, axial",
                    motion: Motion::Axial,
                    inertia: c.node_mass[j],
                    map: axial(j),
                });
                damping += outer(&axial(j), c.node_axial_damping[j]);
                let below = if j + 1 < axial_nodes {
                    axial(j + 1)
                } else {
                    upper_axial.clone()
                };
                stiffness += outer(&(below - axial(j)), c.axial_stiffness);
            }
            // The first torsional element ends at the top drive, held by its speed control.
            stiffness += outer(&angle(1), c.torsional_stiffness);
            for j in 1..=torsional_nodes {
                bodies.push(Body {
                    name: "pipe node, torsion",
                    motion: Motion::Torsional,
                    inertia: c.node_inertia[j - 1],
                    map: angle(j),
                });
                damping += outer(&angle(j), c.node_torsional_damping[j - 1]);
                let below = if j < torsional_nodes {
                    angle(j + 1)
                } else {
                    upper_angle.clone()
                };
                stiffness += outer(&(angle(j) - below), c.torsional_stiffness);
            }
            motions.extend(std::iter::repeat_n(Motion::Axial, axial_nodes));
            motions.extend(std::iter::repeat_n(Motion::Torsional, torsional_nodes));
            coordinates.extend(std::iter::repeat_n("x_pipe", axial_nodes));
            coordinates.extend(std::iter::repeat_n("theta_pipe", torsional_nodes));
        }
    }
    let mut mass = DMatrix::zeros(m, m);
    for b in &bodies {
        mass += outer(&b.map, b.inertia);
    }
    if free {
        stiffness += outer(&contraction, params.regulator.k);
        damping += outer(&contraction, params.regulator.d);
    }
    // Stabilizers slipping at (V, r_s Omega): a damper across the slip direction.
    let (f_upper, f_lower) = stabilizer_friction_bounds(params);
    let r_s = params.well.stabilizer_radius;
    let slip = Vector3::new(st.rop, r_s * speed, 0.0);
    let speed_of_slip = slip.norm();
    for (bound, axial, angle) in [
        (f_upper, &upper_axial, &upper_angle),
        (f_lower, &bit_axial, &bit_angle),
    ] {
        if bound > 0.0 && speed_of_slip > 0.0 {
            let (sa, st_) = (slip[0] / speed_of_slip, slip[1] / speed_of_slip);
            // J = [axial; r_s angle], P = I - s^ s^T in slip coordinates.
            let j = DMatrix::from_rows(&[axial.transpose(), angle.transpose() * r_s]);
            let p = nalgebra::Matrix2::new(1.0 - sa * sa, -sa * st_, -sa * st_, 1.0 - st_ * st_);
            let p = DMatrix::from_iterator(2, 2, p.iter().copied());
            damping += j.transpose() * p * j * (bound / speed_of_slip);
        }
    }
    let unit = bit_rock_law(&params.bit, &rock, 1.0);
    let cut_force = &bit_axial * unit.wob_cutting + &bit_angle * unit.tob_cutting_bound;
    let cut_gauge = &bit_axial - &bit_angle * (st.rop / speed);
    let delay = 2.0 * std::f64::consts::PI / (params.bit.blades as f64 * speed);
    let mut system = LinearSystem {
        coordinates,
        motions,
        mass,
        damping,
        stiffness,
        cut_force,
        cut_gauge,
        delay,
        bodies,
    };
    if doc_limited {
        system = reduce_at_the_limit(&system, st.rock_slope, unit.beta);
    }
    Ok(Some(Linearization {
        system,
        configuration,
        doc_limited,
        stationary: st,
    }))
}

/// The system at the depth-of-cut limit (`docs/model.md` 13): the cutting is saturated (no
/// perturbation of it), and the body's contact holds the depth of cut at `d_max`:
/// `delta U_b(t) - delta U_b(t - t_n) = S' (delta Phi_b(t) - delta Phi_b(t - t_n))`, `S' =
/// V / Omega_0` the helix's slope. Its modes are the neutral ones of a reshaped surface
/// (`exp(-lambda t_n) = 1`, on the imaginary axis) and those with `delta U_b = S' delta
/// Phi_b`: the bit follows the helix, the body's force `delta lambda` a reaction. That force
/// acts as `g delta lambda`, `g = (-1, S' - beta)` on `(U_b, Phi_b)`: its normal and its
/// friction `beta`, which a faster bit sheds (the axial damper and inertia unload the body as
/// the helix lifts it): velocity weakening. The reduced system `L^T M T q'' + L^T C T q' + L^T
/// K T q = 0` takes `x = T q` (`U_b = S' Phi_b`) and the equations `L^T` that do not see the
/// reaction (`L^T g = 0`); no delay is left. `x`'s first two coordinates are `U_b, Phi_b`.
pub fn reduce_at_the_limit(system: &LinearSystem, slope: f64, beta: f64) -> LinearSystem {
    let m = system.dof();
    // Columns of T and L: Phi_b's carries U_b along (slope resp. slope - beta), the rest are
    // the other coordinates' unit vectors.
    let basis = |carry: f64| {
        DMatrix::from_fn(m, m - 1, |i, j| match (i, j) {
            (0, 0) => carry,
            (i, j) if i == j + 1 => 1.0,
            _ => 0.0,
        })
    };
    let (t, l) = (basis(slope), basis(slope - beta));
    let reduce = |a: &DMatrix<f64>| l.transpose() * a * &t;
    let n = m - 1;
    LinearSystem {
        coordinates: system.coordinates[1..].to_vec(),
        motions: system.motions[1..].to_vec(),
        mass: reduce(&system.mass),
        damping: reduce(&system.damping),
        stiffness: reduce(&system.stiffness),
        cut_force: DVector::zeros(n),
        cut_gauge: DVector::zeros(n),
        delay: system.delay,
        bodies: system
            .bodies
            .iter()
            .map(|b| Body {
                map: t.transpose() * &b.map,
                ..b.clone()
            })
            .collect(),
    }
}
