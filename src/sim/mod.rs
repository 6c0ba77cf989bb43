//! The simulation: state, the Moreau-Jean midpoint time step (`docs/model.md` 7), stepping to a
//! time with the last step shortened, energy bookkeeping and the performance measures.
//!
//! One step of length `h` from `(z, v)`:
//! 1. positions to the midpoint, `z_M = z + h/2 v`; the rock surface gives the depth of cut;
//! 2. smooth forces at `(t_M, z_M, v)`, free velocity `v_free = v + h M^-1 Q`;
//! 3. all set-valued impulses together by projected Gauss-Seidel on velocity level; at the
//!    depth-of-cut limit the wear-flat row is the bit body's unilateral contact (exact gap
//!    rate, `body_contact`), re-solved at most a few times until its reach covers the
//!    solved travel;
//! 4. `v' = v_free + M^-1 W Lambda`, positions to the end `z' = z_M + h/2 v'`;
//! 5. the blade's sweep from the old to the new position cuts the rock surface.
//!
//! `M`, `W` and `G = W^T M^-1 W` are constant and factored once; only a step at the
//! depth-of-cut limit turns the wear-flat column and forms its own `G` (on the stack). A
//! step allocates nothing.

use crate::energy::EnergyLedger;
use crate::error::Error;
use crate::inputs::InputSignal;
use crate::measures::{Measures, StepRecord, Summary, WindowMeasures};
use crate::model::bit_rock::bounded_bit_rock_law;
use crate::model::formation::Formation;
use crate::model::stationary::{stationary, Stationary};
use crate::model::string::*;
use crate::model::surface::Surface;
use crate::model::well::stabilizer_friction_bounds;
use crate::model::Params;
use crate::outputs::{Event, EventKind, EventLog, Outputs};
use crate::solver::{ProxSolver, RowSet};
use nalgebra::{SMatrix, Vector3};

mod body_contact;
mod chain;
mod chain_energy;
mod state;

pub use crate::outputs::PipeOutputs;
use body_contact::{body_contact, BODY_CONTACT_ATTEMPTS, BODY_CONTACT_SLACK};
use chain::Chain;
pub use chain::ChainState;
pub use state::SimState;

/// Constants derived from the parameters once.
#[derive(Debug, Clone)]
struct Derived {
    model: StringModel,
    chain: Option<Chain>,
    formation: Formation,
    solver: ProxSolver<N_CONTACTS>,
    mass_inv_w: SMatrix<f64, 3, N_CONTACTS>,
    friction_upper: f64,
    friction_lower: f64,
    weight: f64,
}

/// Counters of the prox solver's work, for diagnostics and benchmarks.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SolverStats {
    /// Steps taken.
    pub steps: u64,
    /// Gauss-Seidel sweeps over all steps.
    pub sweeps: u64,
    /// Steps whose solve stopped at the sweep cap.
    pub capped: u64,
}

/// A running drill-string simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Params,
    derived: Derived,
    state: SimState,
    events: EventLog,
    stats: SolverStats,
    chain_next: ChainState,
}

fn check_signal(name: &str, s: &InputSignal) -> Result<(), Error> {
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
        let (chain, model) = match Chain::new(params)? {
            Some((chain, core)) => (Some(chain), core),
            None => (None, StringModel::new(params)?),
        };
        let formation = Formation::from_params(params)?;
        let w = model.directions;
        let mass_inv_w = model.mass_inv * w;
        let solver = ProxSolver::new(w.transpose() * mass_inv_w);
        let (friction_upper, friction_lower) = stabilizer_friction_bounds(params);
        // The whole string's weight (the chain's core holds only the collars' share).
        let lumped = chain.as_ref().map_or(&model, |c| &c.lumped);
        let weight = lumped.weight_upper + lumped.weight_lower;
        Ok(Derived {
            model,
            chain,
            formation,
            solver,
            mass_inv_w,
            friction_upper,
            friction_lower,
            weight,
        })
    }

    /// The lumped model: the stepped one for `N = 1`, the one the chain refines otherwise.
    fn lumped(&self) -> &StringModel {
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
        let position = Vector3::new(0.0, 0.0, st.contraction);
        let velocity = Vector3::new(st.rop, st.speed, 0.0);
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
        let mut stored = m.kinetic_energy(&velocity) + m.elastic_energy(&position, topdrive_angle);
        if let Some(c) = chain {
            stored += chain::stored_energy(&c.model, &chain_state, m, &position, topdrive_angle);
        }
        let mut impulses = [0.0; N_CONTACTS];
        impulses[ROW_WEARFLAT] = st.wob_contact * params.solver.step;
        impulses[ROW_BIT_TORQUE] = st.tob() * params.solver.step;
        let state = SimState {
            time: 0.0,
            position: position.into(),
            velocity: velocity.into(),
            topdrive_angle,
            surface,
            impulses,
            last_step: params.solver.step,
            hookload,
            topdrive_speed,
            energy: EnergyLedger {
                stored_initial: stored,
                stored,
                ..Default::default()
            },
            running: Measures::default(),
            window: None,
            outputs: Outputs::default(),
            chain: chain_state,
        };
        let mut sim = Simulation {
            params,
            derived,
            chain_next: state.chain.clone(),
            state,
            events: EventLog::default(),
            stats: SolverStats::default(),
        };
        sim.state.outputs = sim.stationary_outputs(&st);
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
    pub fn from_parts(params: Params, state: SimState) -> Result<Self, Error> {
        let derived = Derived::new(&params)?;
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
                reason: "must be non-negative and small enough for solver.step to advance it"
                    .into(),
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
        chain::check_fits(derived.chain.as_ref(), &params, &state.chain)?;
        Ok(Simulation {
            params,
            derived,
            chain_next: state.chain.clone(),
            state,
            events: EventLog::default(),
            stats: SolverStats::default(),
        })
    }

    fn stationary_outputs(&self, st: &Stationary) -> Outputs {
        let m = &self.derived.model;
        let z = Vector3::from(self.state.position);
        let (surface_torque, pipe) = chain::outputs(
            self.derived.chain.as_ref(),
            &self.state.chain,
            m,
            &self.params,
            &z,
            &Vector3::from(self.state.velocity),
            self.state.topdrive_angle,
            self.state.topdrive_speed.at(0.0),
            self.state.hookload.at(0.0),
        );
        Outputs {
            bit_depth: z[BIT_AXIAL],
            bit_rop: st.rop,
            bit_speed: st.speed,
            wob: st.wob(),
            wob_cutting: st.wob_cutting,
            wob_contact: st.wob_contact,
            tob: st.tob(),
            tob_cutting: st.tob_cutting,
            tob_friction: st.tob_friction,
            depth_of_cut: st.depth_of_cut,
            stuck: false,
            off_bottom: false,
            doc_limited: st.depth_of_cut >= self.params.bit.doc_limit,
            surface_torque,
            contraction: z[CONTRACTION],
            layer: self.derived.formation.under_bit(0.0).layer,
            boundary_radius: self.derived.formation.under_bit(0.0).boundary_radius,
            stabilizer_upper_axial: st.stabilizer_upper.0,
            stabilizer_upper_tangential: st.stabilizer_upper.1,
            stabilizer_lower_axial: st.stabilizer_lower.0,
            stabilizer_lower_tangential: st.stabilizer_lower.1,
            avg_rop: 0.0,
            avg_efficiency: 0.0,
            avg_mse: 0.0,
            energy_input: 0.0,
            energy_dissipated: 0.0,
            energy_stored: self.state.energy.stored,
            pipe,
        }
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// The changing state.
    pub fn state(&self) -> &SimState {
        &self.state
    }
    /// Replaces the changing state (an FMU state restore); the parameters stay. Refuses a
    /// state whose pipe chain does not fit `string.elements`.
    pub fn set_state(&mut self, state: &SimState) -> Result<(), Error> {
        chain::check_fits(self.derived.chain.as_ref(), &self.params, &state.chain)?;
        self.state.clone_from(state);
        Ok(())
    }
    /// The lumped mechanical model (`string.elements = 1`; for more elements the lumped
    /// model the chain refines: its weights are the whole string's).
    pub fn model(&self) -> &StringModel {
        self.derived.lumped()
    }
    /// The formation (for locating layer entries inside a step).
    pub fn formation(&self) -> &Formation {
        &self.derived.formation
    }
    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.state.time
    }
    /// The outputs after the last step.
    pub fn outputs(&self) -> &Outputs {
        &self.state.outputs
    }
    /// The energy ledger.
    pub fn energy(&self) -> &EnergyLedger {
        &self.state.energy
    }
    /// Events since the last [`Simulation::clear_events`].
    pub fn events(&self) -> &EventLog {
        &self.events
    }
    /// The prox solver's counters since construction.
    pub fn solver_stats(&self) -> SolverStats {
        self.stats
    }
    /// Forgets the recorded events.
    pub fn clear_events(&mut self) {
        self.events.clear();
    }
    /// The stationary state for the current inputs at the current time (homogeneous rock
    /// under the bit now).
    pub fn stationary_now(&self) -> Stationary {
        let t = self.state.time;
        let rock = self
            .derived
            .formation
            .under_bit(self.state.position[BIT_AXIAL]);
        stationary(
            &self.params,
            self.derived.lumped(),
            &rock,
            self.state.hookload.at(t),
            self.state.topdrive_speed.at(t),
        )
    }

    /// Replaces the hookload signal.
    pub fn set_hookload(&mut self, s: InputSignal) -> Result<(), Error> {
        check_signal("hookload", &s)?;
        self.state.hookload = s;
        Ok(())
    }
    /// Replaces the top-drive speed signal.
    pub fn set_topdrive_speed(&mut self, s: InputSignal) -> Result<(), Error> {
        check_signal("topdrive.speed", &s)?;
        self.state.topdrive_speed = s;
        Ok(())
    }
    /// The current hookload signal.
    pub fn hookload(&self) -> &InputSignal {
        &self.state.hookload
    }
    /// The current top-drive speed signal.
    pub fn topdrive_speed(&self) -> &InputSignal {
        &self.state.topdrive_speed
    }

    /// Averages the measures over `[start, end]` from now on (steps whose midpoint lies in it).
    pub fn set_window(&mut self, start: f64, end: f64) {
        self.state.window = Some(WindowMeasures::new(
            start,
            end,
            self.derived.formation.layer_count(),
        ));
    }
    /// The window's measures, per layer and over whole repetitions included.
    pub fn window(&self) -> Option<&WindowMeasures> {
        self.state.window.as_ref()
    }
    /// Measures over the window, or since initialization if none was set.
    pub fn summary(&self) -> Summary {
        let a = self.params.bit.radius;
        match &self.state.window {
            Some(w) => w.total.summary(a),
            None => self.state.running.summary(a),
        }
    }
    /// Measures since initialization.
    pub fn running_summary(&self) -> Summary {
        self.state.running.summary(self.params.bit.radius)
    }

    /// Bytes held by the state, heap included, for checking that memory does not grow
    /// with simulated time.
    pub fn state_bytes(&self) -> usize {
        let table = |s: &InputSignal| match s {
            InputSignal::Table(points) => points.capacity() * std::mem::size_of::<(f64, f64)>(),
            InputSignal::Linear { .. } => 0,
        };
        std::mem::size_of::<SimState>()
            + self.state.surface.heap_bytes()
            + self.state.chain.heap_bytes()
            + table(&self.state.hookload)
            + table(&self.state.topdrive_speed)
    }

    /// Advances to time `target` with the internal step, the last one shortened (or
    /// stretched by at most a part in 1e9) to land exactly on `target`.
    pub fn advance_to(&mut self, target: f64) -> Result<(), Error> {
        if !target.is_finite() || target < self.state.time {
            return Err(Error::BackwardTime {
                now: self.state.time,
                target,
            });
        }
        let h = self.params.solver.step;
        while self.state.time < target {
            // Checked on every step: the time's resolution coarsens as it grows (2^40 s).
            if self.state.time + h == self.state.time {
                return Err(Error::InvalidInput {
                    name: "time".into(),
                    value: self.state.time,
                    reason: "too large for solver.step to advance it".into(),
                });
            }
            let remaining = target - self.state.time;
            if remaining <= h * (1.0 + 1e-9) {
                self.step_by(remaining)?;
                self.state.time = target;
            } else {
                self.step_by(h)?;
            }
        }
        Ok(())
    }

    /// One internal step of the nominal length.
    pub fn step(&mut self) -> Result<(), Error> {
        self.step_by(self.params.solver.step)
    }

    /// One Moreau-Jean midpoint step of length `h`. On a non-finite result the state is
    /// left as it was before the step.
    pub fn step_by(&mut self, h: f64) -> Result<(), Error> {
        let d = &self.derived;
        let m = &d.model;
        let p = &self.params;
        let s = &mut self.state;
        let t = s.time;
        let t_mid = t + 0.5 * h;
        let hookload = s.hookload.at(t_mid);
        let omega_mid = s.topdrive_speed.at(t_mid);
        let z = Vector3::from(s.position);
        let v = Vector3::from(s.velocity);
        let z_mid = z + v * (0.5 * h);
        // Exact for inputs linear over the step: the midpoint rule on each half.
        let phi_td_mid = s.topdrive_angle + 0.5 * h * s.topdrive_speed.at(t + 0.25 * h);
        let phi_td_end = s.topdrive_angle + h * omega_mid;
        let chain = d.chain.as_ref();
        let next = &mut self.chain_next;
        let link = chain::step(chain, &s.chain, next, m, h, &z_mid, phi_td_mid, hookload);
        let core_hookload = link.core_hookload(hookload);

        let rock = d.formation.under_bit(z_mid[BIT_AXIAL]);
        let rock_ahead = s.surface.rock_ahead(z_mid[BIT_ANGLE]);
        let depth_of_cut = z_mid[BIT_AXIAL] - rock_ahead;
        let law = bounded_bit_rock_law(&p.bit, &rock, depth_of_cut);
        let forces = m.smooth_forces(&z_mid, &v, phi_td_mid, core_hookload, law.wob_cutting);
        let forces = link.load_core(m, forces);
        let v_free = v + m.mass_inv * (forces.generalized * h);

        // The blade's travel over the step sets the secant slope of the body contact: first
        // the free motion's, then (where the solved motion would still carry the next
        // midpoint past the limit) the solved motion's, a few times at most.
        // Predicted motion: free, with the wear-flat force at its bound.
        let v_pred = v_free + d.mass_inv_w.column(ROW_WEARFLAT) * (h * law.wob_contact_bound);
        let mut reach = h * v_pred[BIT_ANGLE];
        let mut forced = false;
        let mut attempts = 0;
        let (body, stuck, lambda, report, directions, v_end) = loop {
            let body = body_contact(
                &s.surface,
                p.bit.doc_limit,
                depth_of_cut,
                z_mid[BIT_ANGLE],
                v_pred[BIT_AXIAL],
                reach,
                h,
                forced,
            );
            let body_slope = body.map_or(0.0, |b| b.slope);
            let mut sets = [RowSet::Inactive; N_CONTACTS];
            // At the depth-of-cut limit the bit body rides on the rock: a unilateral contact
            // `[0, +inf)` on the same row, so the friction bound below is beta times the whole
            // contact force.
            sets[ROW_WEARFLAT] = RowSet::Interval {
                lo: 0.0,
                hi: if body.is_some() {
                    f64::INFINITY
                } else {
                    h * law.wob_contact_bound
                },
            };
            sets[ROW_BIT_TORQUE] = RowSet::Coupled {
                normal: ROW_WEARFLAT,
                beta: law.beta,
                lo_offset: 0.0,
                hi_offset: h * law.tob_cutting_bound,
            };
            if !m.locked {
                let c = z_mid[CONTRACTION];
                if c <= 0.0 {
                    sets[ROW_STOP_OPEN] = RowSet::Interval {
                        lo: 0.0,
                        hi: f64::INFINITY,
                    };
                }
                if c >= p.regulator.stroke {
                    sets[ROW_STOP_CLOSED] = RowSet::Interval {
                        lo: 0.0,
                        hi: f64::INFINITY,
                    };
                }
            }
            if d.friction_upper > 0.0 {
                sets[ROW_STAB_UPPER] = RowSet::Disc {
                    radius: h * d.friction_upper,
                };
                sets[ROW_STAB_UPPER + 1] = RowSet::DiscSecond;
            }
            if d.friction_lower > 0.0 {
                sets[ROW_STAB_LOWER] = RowSet::Disc {
                    radius: h * d.friction_lower,
                };
                sets[ROW_STAB_LOWER + 1] = RowSet::DiscSecond;
            }
            let limited_solver;
            let (directions, mass_inv_w, solver) = if body.is_some() {
                let mut w = m.directions;
                w[(BIT_ANGLE, ROW_WEARFLAT)] = body_slope;
                let mass_inv_w = m.mass_inv * w;
                limited_solver = ProxSolver::new(w.transpose() * mass_inv_w);
                (w, mass_inv_w, &limited_solver)
            } else {
                (m.directions, d.mass_inv_w, &d.solver)
            };
            let b_vec = directions.transpose() * v_free;
            let mut b: [f64; N_CONTACTS] = b_vec.into();
            if let Some(body) = body {
                b[ROW_WEARFLAT] += body.closing_rate;
            }
            let mut lambda = s.impulses;
            if s.last_step > 0.0 && s.last_step != h {
                // After a tiny (e.g. subnormal) step the scale overflows: start cold instead.
                let scale = h / s.last_step;
                if scale.is_finite() && scale <= 1e12 {
                    lambda.iter_mut().for_each(|l| *l *= scale);
                } else {
                    lambda = [0.0; N_CONTACTS];
                }
            }
            let report = solver.solve(
                &b,
                &sets,
                &mut lambda,
                p.solver.tolerance,
                p.solver.max_iterations as u32,
            );
            let lambda_vec = SMatrix::<f64, N_CONTACTS, 1>::from(lambda);
            let mut v_end = v_free + mass_inv_w * lambda_vec;

            // Sticking rows hold their relative velocity at exactly zero (the law's equality
            // branch); the solve leaves round-off there, which would turn a stuck bit's angle.
            // Only a converged solve has identified the sticking rows.
            let inside = |row: usize| {
                let (lo, hi) = sets[row].bounds(&lambda).expect("a scalar row");
                lambda[row] > lo && lambda[row] < hi
            };
            let stuck = inside(ROW_BIT_TORQUE);
            if report.converged {
                if stuck {
                    v_end[BIT_ANGLE] = 0.0;
                }
                if inside(ROW_WEARFLAT) {
                    // Gap rate zero: `U_b' = S' Phi_b'` (just `U_b' = 0` below the limit).
                    v_end[BIT_AXIAL] = match body {
                        Some(body) => body.slope * v_end[BIT_ANGLE] + body.closing_rate,
                        None => 0.0,
                    };
                }
                if lambda[ROW_STOP_OPEN] > 0.0 || lambda[ROW_STOP_CLOSED] > 0.0 {
                    v_end[CONTRACTION] = 0.0;
                }
            }
            attempts += 1;
            let travel = h * v_end[BIT_ANGLE];
            let next_depth = depth_of_cut + h * v_end[BIT_AXIAL]
                - (s.surface.rock_ahead(z_mid[BIT_ANGLE] + travel) - rock_ahead);
            if attempts < BODY_CONTACT_ATTEMPTS
                && next_depth > p.bit.doc_limit * (1.0 + BODY_CONTACT_SLACK)
            {
                forced = true;
                reach = reach.max(travel);
                continue;
            }
            break (body, stuck, lambda, report, directions, v_end);
        };
        let body_slope = body.map_or(0.0, |b| b.slope);
        let z_end = z_mid + v_end * (0.5 * h);
        let (wearflat, torque) = (lambda[ROW_WEARFLAT], lambda[ROW_BIT_TORQUE]);
        // At the limit: past it at the midpoint, or brought onto it by the body this step.
        let doc_limited = law.doc_limited || (body.is_some() && wearflat > 0.0);

        // Energy: each force's work over the step's displacement dz = h (v + v') / 2.
        let dz = (v + v_end) * (0.5 * h);
        let wob_contact = wearflat / h;
        let tob = torque / h;
        let friction_bound = law.beta * wob_contact;
        let tob_friction = tob.clamp(-friction_bound, friction_bound);
        let tob_cutting = tob - tob_friction;
        let mut e = s.energy;
        e.topdrive += forces.pipe_torque * (phi_td_end - s.topdrive_angle);
        e.gravity += m.gravity_work(&dz, core_hookload);
        e.damping += m.damping_work(&v, &dz);
        e.cutting += law.wob_cutting * dz[BIT_AXIAL] + tob_cutting * dz[BIT_ANGLE];
        // The contact's generalized force is `wob_contact (-1, S')`; at the limit its torque
        // part `S' wob_contact` is the rock surface's normal reaction, not friction.
        let contact_slide = dz[BIT_AXIAL] - body_slope * dz[BIT_ANGLE];
        e.wearflat += wob_contact * contact_slide + tob_friction * dz[BIT_ANGLE];
        let rel = directions.transpose() * dz;
        e.stops -= (lambda[ROW_STOP_OPEN] * rel[ROW_STOP_OPEN]
            + lambda[ROW_STOP_CLOSED] * rel[ROW_STOP_CLOSED])
            / h;
        e.stabilizers -= (ROW_STAB_UPPER..N_CONTACTS)
            .map(|i| lambda[i] * rel[i])
            .sum::<f64>()
            / h;
        e.stored = m.kinetic_energy(&v_end) + m.elastic_energy(&z_end, phi_td_end);
        let turn = phi_td_end - s.topdrive_angle;
        chain::account(
            chain, &link, &s.chain, next, m, &mut e, turn, hookload, &z_end, phi_td_end,
        );

        let record = StepRecord {
            dt: h,
            drilled: dz[BIT_AXIAL],
            wob_cutting: law.wob_cutting,
            wob_contact,
            tob_cutting,
            tob_friction,
            bit_work: (law.wob_cutting + wob_contact) * dz[BIT_AXIAL]
                - wob_contact * body_slope * dz[BIT_ANGLE]
                + tob * dz[BIT_ANGLE],
            bit_speed: v_end[BIT_ANGLE],
            topdrive_speed: omega_mid,
            applied_weight: d.weight - hookload,
            stuck,
            off_bottom: law.off_bottom,
            doc_limited,
        };
        let mut running = s.running;
        running.add(&record);
        let omega_end = s.topdrive_speed.at(t + h);
        let (surface_torque, pipe) = chain::outputs(
            chain, next, m, p, &z_end, &v_end, phi_td_end, omega_end, hookload,
        );
        let outputs = Outputs {
            bit_depth: z_end[BIT_AXIAL],
            bit_rop: v_end[BIT_AXIAL],
            bit_speed: v_end[BIT_ANGLE],
            wob: law.wob_cutting + wob_contact,
            wob_cutting: law.wob_cutting,
            wob_contact,
            tob,
            tob_cutting,
            tob_friction,
            depth_of_cut,
            stuck,
            off_bottom: law.off_bottom,
            doc_limited,
            surface_torque,
            contraction: z_end[CONTRACTION],
            layer: rock.layer,
            boundary_radius: rock.boundary_radius,
            stabilizer_upper_axial: lambda[ROW_STAB_UPPER] / h,
            stabilizer_upper_tangential: lambda[ROW_STAB_UPPER + 1] / h,
            stabilizer_lower_axial: lambda[ROW_STAB_LOWER] / h,
            stabilizer_lower_tangential: lambda[ROW_STAB_LOWER + 1] / h,
            avg_rop: running.avg_rop(),
            avg_efficiency: running.efficiency(),
            avg_mse: running.mse(p.bit.radius).unwrap_or(0.0),
            energy_input: e.input(),
            energy_dissipated: e.dissipated(),
            energy_stored: e.stored,
            pipe,
        };
        // Nothing is committed unless every output is finite: a failing step loses nothing.
        if !outputs.is_finite() || !record.is_finite() {
            return Err(Error::NonFinite {
                time: t,
                what: "state or output of a step (overflowed)",
            });
        }

        // Commit. The blade's sweep cuts the rock.
        s.surface.sweep(
            z[BIT_ANGLE],
            z[BIT_AXIAL],
            z_end[BIT_ANGLE],
            z_end[BIT_AXIAL],
        );
        s.energy = e;
        s.running = running;
        if let Some(w) = &mut s.window {
            w.add(t_mid, &record, rock.layer, rock.period);
        }

        let t_end = t + h;
        let prev = s.outputs;
        if stuck != prev.stuck {
            let kind = if stuck {
                EventKind::Stick
            } else {
                EventKind::Slip
            };
            self.events.push(Event {
                kind,
                time: t_end,
                layer: rock.layer,
            });
        }
        if law.off_bottom != prev.off_bottom {
            let kind = if law.off_bottom {
                EventKind::LiftOff
            } else {
                EventKind::TouchDown
            };
            self.events.push(Event {
                kind,
                time: t_end,
                layer: rock.layer,
            });
        }
        let limit_events = (EventKind::DocLimitReached, EventKind::DocLimitLeft);
        let limited = (prev.doc_limited, doc_limited);
        self.events
            .push_change(limited, limit_events, t_end, rock.layer);
        if rock.layer != prev.layer {
            self.events.push(Event {
                kind: EventKind::LayerEntry,
                time: t_end,
                layer: rock.layer,
            });
        }
        self.stats.steps += 1;
        self.stats.sweeps += report.sweeps as u64;
        if !report.converged {
            self.stats.capped += 1;
            self.events.push(Event {
                kind: EventKind::SolverCap,
                time: t_end,
                layer: rock.layer,
            });
        }

        s.outputs = outputs;
        s.time = t_end;
        s.position = z_end.into();
        s.velocity = v_end.into();
        s.topdrive_angle = phi_td_end;
        s.impulses = lambda;
        s.last_step = h;
        std::mem::swap(&mut s.chain, next);
        Ok(())
    }
}
