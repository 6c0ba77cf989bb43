//! Building a simulation: the constants derived once from the parameters (mass matrix,
//! directions, the Delassus matrix and its solver), the stationary start of `docs/model.md` 6,
//! and the rebuild from a saved state.

use super::chain::{self, Chain};
use super::chain_energy;
use super::report::{build_outputs, BitReport, Flags};
use super::{SimState, Simulation, SolverStats};
use crate::energy::EnergyLedger;
use crate::error::Error;
use crate::inputs::InputSignal;
use crate::measures::Measures;
use crate::model::bit_rock::{BitFactors, RockLaw};
use crate::model::coordinates::Coords;
use crate::model::formation::{Formation, RockUnderBit};
use crate::model::stationary::stationary;
use crate::model::string::*;
use crate::model::surface::Surface;
use crate::model::topdrive::{DriveState, TopDrive};
use crate::model::well::stabilizer_friction_bounds;
use crate::model::Params;
use crate::outputs::EventLog;
use crate::sim::bit_rows::BitForces;
use crate::sim::rows::RowGeometry;

/// Constants derived from the parameters once.
#[derive(Debug, Clone)]
pub(super) struct Derived {
    /// The model the step integrates: the lumped one for `string.elements = 1`, else the
    /// core (collars, regulator, bit) the pipe chain hangs on.
    pub(super) model: StringModel,
    /// The pipe chain (`string.elements >= 2`).
    pub(super) chain: Option<Chain>,
    pub(super) formation: Formation,
    /// The bit's factors of the bit-rock laws.
    pub(super) bit: BitFactors,
    /// In homogeneous rock, the rock under the bit and the laws' coefficients there,
    /// formed once (the same values the step's lookup and [`RockLaw::new`] give).
    pub(super) homogeneous: Option<(RockUnderBit, RockLaw)>,
    /// The rows' geometry, the cutting row's column for `cut_ratio`.
    pub(super) rows: RowGeometry,
    /// The cutting direction `W_c / T_c` the rows were built for (the homogeneous rock's,
    /// or the rock above a formation's top), 1/m.
    pub(super) cut_ratio: f64,
    /// Slope of the bit body's leading ramp, m/rad.
    pub(super) body_ramp: f64,
    /// The most torque the bit's laws can resist at rest, N m: full cutting at the limit
    /// in the hardest rock, and friction and the body's ramp on the whole string's weight.
    /// A stuck bit under a larger pipe torque is jammed.
    pub(super) jam_torque: f64,
    /// Bound of the upper stabilizer's friction force, N (0 in a vertical well).
    pub(super) friction_upper: f64,
    /// Bound of the lower stabilizer's friction force, N.
    pub(super) friction_lower: f64,
    /// Buoyed weight of the whole string `W_a + W_b`, N.
    pub(super) weight: f64,
    /// Whether the step may solve small contact problems directly (else always by the
    /// prox solve; see [`Simulation::set_direct_solve`]).
    pub(super) direct_solve: bool,
    /// With wear (`bit.wear_coefficient > 0`), `2 k_w / (n a)`, 1/N: the growth of `l^2`
    /// per joule of friction work on the flats in rock of abrasiveness 1.
    pub(super) wear_rate: Option<f64>,
    /// A top drive with inertia (`topdrive.mode` controller or torque); `None` for the
    /// ideal speed source.
    pub(super) drive: Option<TopDrive>,
}

pub(super) fn check_signal(name: &str, s: &InputSignal) -> Result<(), Error> {
    if s.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidInput {
            name: name.to_string(),
            value: f64::NAN,
            reason: "must be finite".to_string(),
        })
    }
}

impl Derived {
    fn new(params: &Params) -> Result<Self, Error> {
        params.validate()?;
        let (chain, mut model) = match Chain::new(params)? {
            Some((chain, core)) => (Some(chain), core),
            None => (None, StringModel::new(params)?),
        };
        let formation = Formation::from_params(params)?;
        let bit = BitFactors::new(&params.bit);
        let homogeneous = match &formation {
            Formation::Homogeneous(_) => {
                let rock = formation.under_bit(0.0);
                Some((rock, RockLaw::new(&bit, &rock)))
            }
            Formation::Layered(_) => None,
        };
        let cut_ratio = RockLaw::new(&bit, &formation.under_bit(0.0))
            .bounded(1.0)
            .cut_ratio;
        model.set_cut_ratio(cut_ratio);
        let rows = RowGeometry::new(&model);
        let (friction_upper, friction_lower) = stabilizer_friction_bounds(params);
        // The whole string's weight (the chain's core holds only the collars' share).
        let lumped = chain.as_ref().map_or(&model, |c| &c.lumped);
        let weight = lumped.weight_upper + lumped.weight_lower;
        let jam_torque = jam_torque(params, &formation, weight);
        let drive = TopDrive::new(params)?;
        Ok(Derived {
            model,
            chain,
            formation,
            bit,
            homogeneous,
            rows,
            cut_ratio,
            body_ramp: params.bit.body_ramp,
            jam_torque,
            friction_upper,
            friction_lower,
            weight,
            direct_solve: true,
            wear_rate: (params.bit.wear_coefficient > 0.0).then(|| {
                2.0 * params.bit.wear_coefficient / (params.bit.blades as f64 * params.bit.radius)
            }),
            drive,
        })
    }

    /// The bit's laws for wear flats of length `l` (the parameters' `bit.wearflat` at the
    /// start; a worn bit's after that).
    pub(super) fn set_wearflat(&mut self, params: &Params, l: f64) {
        self.bit = BitFactors::with_wearflat(&params.bit, l);
        if let Some((rock, law)) = &mut self.homogeneous {
            *law = RockLaw::new(&self.bit, rock);
        }
    }

    /// The lumped model: the stepped one for `N = 1`, the one the chain refines otherwise.
    pub(super) fn lumped(&self) -> &StringModel {
        self.chain.as_ref().map_or(&self.model, |c| &c.lumped)
    }
}

impl Simulation {
    /// A simulation at `t = 0` in the stationary state of the initial inputs.
    pub fn new(
        params: Params,
        hookload: InputSignal,
        topdrive_speed: InputSignal,
    ) -> Result<Self, Error> {
        check_signal("hookload", &hookload)?;
        check_signal("topdrive.speed", &topdrive_speed)?;
        let derived = Derived::new(&params)?;
        let h0 = hookload.at(0.0);
        let omega0 = topdrive_speed.at(0.0);
        let rock = derived.formation.under_bit(0.0);
        let st = stationary(&params, derived.lumped(), &rock, h0, omega0);
        let finite = [
            st.rop,
            st.speed,
            st.depth_of_cut,
            st.wob(),
            st.tob(),
            st.pipe_torque,
            st.contraction,
        ];
        if !finite.iter().all(|x| x.is_finite()) {
            return Err(Error::NonFinite {
                time: 0.0,
                what: "stationary initial state (parameters or inputs too extreme)",
            });
        }
        let m = &derived.model;
        let (mut position, mut velocity) = (Coords::zeros(), Coords::zeros());
        position[CONTRACTION] = st.contraction;
        (velocity[BIT_AXIAL], velocity[BIT_ANGLE]) = (st.rop, st.speed);
        let topdrive_angle = m.upper_angle(&position) + st.pipe_torque / params.string.c_p;
        let chain = derived.chain.as_ref();
        let (chain_state, topdrive_angle) =
            chain::stationary(chain, m, &st, &position, h0, topdrive_angle);
        let sector = 2.0 * std::f64::consts::PI / params.bit.blades as f64;
        let surface = Surface::stationary(
            params.solver.surface_cells as usize,
            sector,
            0.0,
            0.0,
            st.depth_of_cut,
        );
        // The pipe's torque on the top drive is the stationary pipe torque, lumped or
        // chained (the chain's nodes turn rigidly: no damping between them).
        let drive = match &derived.drive {
            Some(drive) => drive.start(omega0, st.pipe_torque)?,
            None => DriveState::default(),
        };
        let mut stored = m.kinetic_energy(&velocity) + m.elastic_energy(&position, topdrive_angle);
        if let Some(c) = chain {
            stored +=
                chain_energy::stored_energy(&c.model, &chain_state, m, &position, topdrive_angle);
        }
        if let Some(d) = &derived.drive {
            stored += d.kinetic_energy(drive.speed);
        }
        let h = params.solver.step;
        let mut impulses = [0.0; N_CONTACTS];
        impulses[ROW_CUT] = st.tob_cutting * h;
        impulses[ROW_CONTACT] = (st.wob_contact + st.wob_body) * h;
        impulses[ROW_FRICTION] = st.tob_friction * h
            + if st.doc_limited() {
                (st.tob_body + st.rock_slope * (st.wob_contact + st.wob_body)) * h
            } else {
                0.0
            };
        let energy = EnergyLedger {
            stored_initial: stored,
            stored,
            ..Default::default()
        };
        let running = Measures::default();
        let bit = BitReport {
            depth_of_cut: st.depth_of_cut,
            forces: BitForces {
                wob_cutting: st.wob_cutting,
                bearing: 0.0,
                wob_contact: st.wob_contact,
                wob_body: st.wob_body,
                tob_cutting: st.tob_cutting,
                tob_friction: st.tob_friction,
                tob_body: st.tob_body,
            },
            stuck: false,
            off_bottom: false,
            doc_limited: st.depth_of_cut >= params.bit.doc_limit,
            wearflat: params.bit.wearflat,
        };
        let stabilizers = [
            st.stabilizer_upper.0,
            st.stabilizer_upper.1,
            st.stabilizer_lower.0,
            st.stabilizer_lower.1,
        ];
        let outputs = build_outputs(
            m,
            &params,
            (chain, &chain_state),
            &position,
            &velocity,
            (topdrive_angle, omega0),
            derived.drive.map(|_| drive.torque),
            h0,
            &bit,
            (rock.layer, rock.boundary_radius),
            stabilizers,
            &running,
            &energy,
        );
        let state = SimState {
            time: 0.0,
            clock_origin: 0.0,
            clock_steps: 0,
            position: position.into(),
            velocity: velocity.into(),
            topdrive_angle,
            surface,
            impulses,
            last_step: params.solver.step,
            hookload,
            topdrive_speed,
            topdrive_torque: InputSignal::constant(0.0),
            drive,
            energy,
            running,
            window: None,
            outputs,
            chain: chain_state,
            wearflat: params.bit.wearflat,
        };
        let sim = Simulation::assemble(params, derived, state);
        if !sim.state.is_finite() {
            return Err(Error::NonFinite {
                time: 0.0,
                what: "initial state or outputs (parameters or inputs too extreme)",
            });
        }
        Ok(sim)
    }

    /// Rebuilds a simulation from parameters and a saved state (FMU state, deserialization).
    /// A state with a non-finite number, or a time so large that a step no longer
    /// advances it, is refused.
    pub fn from_parts(params: Params, mut state: SimState) -> Result<Self, Error> {
        let derived = Derived::new(&params)?;
        check_state(&params, &derived, &state)?;
        // The surface's depth bound is not saved; without it every step takes the exact
        // test of the body contact.
        state.surface.refresh_floor();
        let mut derived = derived;
        if derived.wear_rate.is_some() {
            derived.set_wearflat(&params, state.wearflat);
        }
        Ok(Simulation::assemble(params, derived, state))
    }

    /// A simulation at `state`: the scratch and the bookkeeping derived from it (the next
    /// chain's buffer and the implicit chain's elimination, the event flags, the input tables' hints), no events or solver
    /// statistics yet. One place for both constructors.
    fn assemble(params: Params, derived: Derived, state: SimState) -> Simulation {
        let chain_factors =
            super::chain_implicit::Factors::new(derived.chain.as_ref(), params.solver.step);
        Simulation {
            params,
            derived,
            chain_next: state.chain.clone(),
            chain_factors,
            report: None,
            flags: Flags::of_outputs(&state.outputs),
            input_hints: super::input_hints(&state),
            state,
            events: EventLog::default(),
            stats: SolverStats::default(),
        }
    }
}

/// The most torque the bit's laws can resist at rest ([`Derived::jam_torque`]): full
/// cutting at the depth-of-cut limit, and friction plus the body's ramp on the whole
/// string's buoyed weight `weight`, in the hardest rock the bit may meet, N m.
fn jam_torque(params: &Params, formation: &Formation, weight: f64) -> f64 {
    let bit = &params.bit;
    let (n, a) = (bit.blades as f64, bit.radius);
    let above = crate::model::formation::Rock {
        epsilon: params.rock.epsilon,
        sigma: params.rock.sigma,
        mu: params.rock.mu,
        abrasiveness: params.rock.abrasiveness,
    };
    let rocks = formation.rocks(&above);
    let epsilon = rocks.iter().fold(0.0f64, |m, r| m.max(r.epsilon));
    let mu = rocks.iter().fold(0.0f64, |m, r| m.max(r.mu));
    let cutting = 0.5 * n * a * a * epsilon * bit.doc_limit;
    let beta = 0.5 * a * bit.xi * mu;
    cutting + (beta + bit.body_ramp) * weight.max(0.0)
}

/// Whether `state` can run under `params` (and their `derived` part): every number finite
/// (a measure window may stay open, its end `+inf`), a time that a step still advances,
/// the surface's cells and the pipe chain's nodes as the parameters say. For a state that
/// comes from outside (a deserialized FMU state, [`Simulation::set_state`]).
pub(super) fn check_state(
    params: &Params,
    derived: &Derived,
    state: &SimState,
) -> Result<(), Error> {
    if !state.is_finite() {
        return Err(Error::NonFinite {
            time: state.time,
            what: "number in the saved state",
        });
    }
    if state.time < 0.0 || state.time + params.solver.step == state.time {
        return Err(Error::InvalidInput {
            name: "state time".into(),
            value: state.time,
            reason: "must be non-negative and small enough for solver.step to advance it".into(),
        });
    }
    if state.surface.cells() != params.solver.surface_cells as usize {
        return Err(Error::InvalidParameter {
            name: "solver.surface_cells".into(),
            value: params.solver.surface_cells as f64,
            reason: format!(
                "does not match the saved surface of {} cells",
                state.surface.cells()
            ),
        });
    }
    if state.wearflat < 0.0
        || (derived.wear_rate.is_none() && state.wearflat != params.bit.wearflat)
    {
        return Err(Error::InvalidParameter {
            name: "bit.wearflat".into(),
            value: params.bit.wearflat,
            reason: format!(
                "does not match the saved wear-flat length {} m (without wear it stays bit.wearflat)",
                crate::numbers::G(state.wearflat)
            ),
        });
    }
    super::chain::check_fits(derived.chain.as_ref(), params, &state.chain)
}
