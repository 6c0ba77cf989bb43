//! The one place that turns a simulation's state into its [`Outputs`]: after the stationary
//! start, and when a step or an advance ends (not after every internal step: a step keeps
//! only its [`StepReport`], the few numbers the outputs need beyond the state).

use super::chain::{self, Chain, ChainState};
use super::Simulation;
use crate::energy::EnergyLedger;
use crate::error::Error;
use crate::measures::Measures;
use crate::model::coordinates::Coords;
use crate::model::string::*;
use crate::model::Params;
use crate::outputs::Outputs;
use crate::sim::bit_rows::BitForces;

/// The bit's forces and flags over a step (or in the stationary state).
#[derive(Debug, Clone, Copy)]
pub(super) struct BitReport {
    /// Depth of cut per blade, m.
    pub(super) depth_of_cut: f64,
    /// The forces.
    pub(super) forces: BitForces,
    /// Torsionally stuck.
    pub(super) stuck: bool,
    /// Above the rock.
    pub(super) off_bottom: bool,
    /// At the depth-of-cut limit.
    pub(super) doc_limited: bool,
    /// The wear flats' length now, m.
    pub(super) wearflat: f64,
}

/// What the last step leaves for its outputs beyond the state and its [`Flags`]: the few
/// numbers the kept state cannot give back.
#[derive(Debug, Clone, Copy)]
pub(super) struct StepReport {
    /// Depth of cut per blade at the step's midpoint, m.
    pub(super) depth_of_cut: f64,
    /// The bit's forces over the step.
    pub(super) bit: BitForces,
    /// Radius (over `a`) inside which the blade is in the tip's layer, at the midpoint.
    pub(super) boundary_radius: f64,
    /// Hookload at the step's midpoint, N.
    pub(super) hookload: f64,
    /// The step's end `t + h`, s, where the top-drive speed output is read (before an
    /// advance snaps the time onto its target).
    pub(super) t_end: f64,
}

/// The flags the events compare from one step to the next.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Flags {
    /// Torsionally stuck.
    pub(super) stuck: bool,
    /// Above the rock.
    pub(super) off_bottom: bool,
    /// At the depth-of-cut limit.
    pub(super) doc_limited: bool,
    /// Layer index at the bit tip.
    pub(super) layer: i32,
}

impl Flags {
    /// The flags of a set of outputs (the stationary start's, a restored state's).
    pub(super) fn of_outputs(o: &Outputs) -> Self {
        Flags {
            stuck: o.stuck,
            off_bottom: o.off_bottom,
            doc_limited: o.doc_limited,
            layer: o.layer,
        }
    }
}

impl Simulation {
    /// Brings the state's outputs and stored energy up to the last step, if one was taken
    /// since they were formed (its report is then pending): the same formulas on the same
    /// numbers as if they had been formed in the step. An error,
    /// and the outputs left as they were, if an output comes out non-finite (an overflow
    /// of a finite state, e.g. a division by a tiny drilled depth).
    pub(super) fn refresh_outputs(&mut self) -> Result<(), Error> {
        let Simulation {
            derived: d,
            params: p,
            state: s,
            report,
            flags,
            ..
        } = self;
        // Read in place and dropped at the end: a copy of the report costs more than
        // the few fields read.
        let Some(r) = report.as_ref() else {
            return Ok(());
        };
        if let Some(w) = &mut s.window {
            w.settle(&s.running);
        }
        let m = &d.model;
        let chain = d.chain.as_ref();
        let z = Coords::from(s.position);
        let v = Coords::from(s.velocity);
        let phi_td = s.topdrive_angle;
        let stored = stored_energy(d, s);
        let energy = crate::energy::EnergyLedger { stored, ..s.energy };
        // In a vertical well the stabilizers carry nothing: no divisions for them.
        let (lambda, h) = (&s.impulses, s.last_step);
        let stabilizers = if d.friction_upper > 0.0 || d.friction_lower > 0.0 {
            [
                lambda[ROW_STAB_UPPER] / h,
                lambda[ROW_STAB_UPPER + 1] / h,
                lambda[ROW_STAB_LOWER] / h,
                lambda[ROW_STAB_LOWER + 1] / h,
            ]
        } else {
            [0.0; 4]
        };
        let bit = BitReport {
            depth_of_cut: r.depth_of_cut,
            forces: r.bit,
            stuck: flags.stuck,
            off_bottom: flags.off_bottom,
            doc_limited: flags.doc_limited,
            wearflat: s.wearflat,
        };
        let (omega_td, motor_torque) = match d.drive {
            Some(_) => (s.drive.speed, Some(s.drive.torque)),
            None => (s.topdrive_speed.at(r.t_end), None),
        };
        let outputs = build_outputs(
            m,
            p,
            (chain, &s.chain),
            &z,
            &v,
            (phi_td, omega_td),
            motor_torque,
            r.hookload,
            &bit,
            (flags.layer, r.boundary_radius),
            stabilizers,
            &s.running,
            &energy,
        );
        *report = None;
        if !outputs.is_finite() {
            return Err(Error::NonFinite {
                time: s.time,
                what: "output after a step (overflowed)",
            });
        }
        // Only the stored energy is new in the ledger.
        s.energy.stored = stored;
        s.outputs = outputs;
        Ok(())
    }
}

/// The energy stored in state `s`: kinetic and elastic, of the lumped bodies, of the
/// pipe chain's nodes (when there is a chain) and of a top drive with inertia.
#[inline]
fn stored_energy(d: &super::build::Derived, s: &super::SimState) -> f64 {
    let (m, chain) = (&d.model, d.chain.as_ref());
    let z = Coords::from(s.position);
    let v = Coords::from(s.velocity);
    let phi_td = s.topdrive_angle;
    let mut stored = m.kinetic_energy(&v) + m.elastic_energy(&z, phi_td);
    if let Some(c) = chain {
        stored += super::chain_energy::stored_energy(&c.model, &s.chain, m, &z, phi_td);
    }
    if let Some(drive) = &d.drive {
        stored += drive.kinetic_energy(s.drive.speed);
    }
    stored
}

impl Simulation {
    /// Checks the saved outputs against the state they were formed from (a restored FMU
    /// state, whose outputs an importer reads at once): every output the state's own
    /// numbers determine is formed again, by the formulas of a step, and must be the same
    /// bits, and so must the stored energy. (The bit's forces, the depth of cut and the
    /// flags come from the step's solve and are taken as saved; so is the hookload the
    /// last step saw, the lumped pipe's tension.) The error names the first output that
    /// differs.
    pub(crate) fn check_outputs_of_state(&self) -> Result<(), String> {
        let (d, p, s) = (&self.derived, &self.params, &self.state);
        let saved = &s.outputs;
        let m = &d.model;
        let chain = d.chain.as_ref();
        let z = Coords::from(s.position);
        let v = Coords::from(s.velocity);
        let phi_td = s.topdrive_angle;
        let stored = stored_energy(d, s);
        if stored.to_bits() != s.energy.stored.to_bits() {
            return Err(format!(
                "the stored energy {} J is not that of the positions and velocities, {} J",
                crate::numbers::G(s.energy.stored),
                crate::numbers::G(stored)
            ));
        }
        let bit = BitReport {
            depth_of_cut: saved.depth_of_cut,
            forces: BitForces {
                wob_cutting: saved.wob_cutting,
                bearing: 0.0,
                wob_contact: saved.wob_contact,
                wob_body: saved.wob_body,
                tob_cutting: saved.tob_cutting,
                tob_friction: saved.tob_friction,
                tob_body: saved.tob_body,
            },
            stuck: saved.stuck,
            off_bottom: saved.off_bottom,
            doc_limited: saved.doc_limited,
            wearflat: s.wearflat,
        };
        let stabilizers = [
            saved.stabilizer_upper_axial,
            saved.stabilizer_upper_tangential,
            saved.stabilizer_lower_axial,
            saved.stabilizer_lower_tangential,
        ];
        let formed = build_outputs(
            m,
            p,
            (chain, &s.chain),
            &z,
            &v,
            (phi_td, self.topdrive_speed_now()),
            d.drive.map(|_| s.drive.torque),
            saved.pipe.tension,
            &bit,
            (saved.layer, saved.boundary_radius),
            stabilizers,
            &s.running,
            &s.energy,
        );
        for var in crate::variables::outputs() {
            let (a, b) = (
                crate::variables::output_value(var, saved),
                crate::variables::output_value(var, &formed),
            );
            if a.to_bits() != b.to_bits() {
                return Err(format!(
                    "output `{}` = {} is not that of the state, {}",
                    var.name,
                    crate::numbers::G(a),
                    crate::numbers::G(b)
                ));
            }
        }
        Ok(())
    }
}

/// The outputs at position `z`, velocity `v`, the pipe chain's state (if any), the top
/// drive's angle and speed `(phi_td, omega_td)` and the hookload, with the bit's
/// forces `bit`, the layer at the tip and its boundary radius, the stabilizers' friction forces (upper axial,
/// upper tangential, lower axial, lower tangential, N) and the running measures and energy.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn build_outputs(
    model: &StringModel,
    params: &Params,
    (chain, chain_state): (Option<&Chain>, &ChainState),
    z: &Coords,
    v: &Coords,
    (phi_td, omega_td): (f64, f64),
    motor_torque: Option<f64>,
    hookload: f64,
    bit: &BitReport,
    (layer, boundary_radius): (i32, f64),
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
        wob: bit.forces.wob(),
        wob_cutting: bit.forces.wob_cutting,
        wob_contact: bit.forces.wob_contact,
        wob_body: bit.forces.wob_body,
        tob: bit.forces.tob(),
        tob_cutting: bit.forces.tob_cutting,
        tob_friction: bit.forces.tob_friction,
        tob_body: bit.forces.tob_body,
        wearflat: bit.wearflat,
        depth_of_cut: bit.depth_of_cut,
        stuck: bit.stuck,
        off_bottom: bit.off_bottom,
        doc_limited: bit.doc_limited,
        surface_torque,
        motor_torque: motor_torque.unwrap_or(surface_torque),
        contraction: z[CONTRACTION],
        layer,
        boundary_radius,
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
