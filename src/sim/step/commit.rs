//! Phase 4 of the step: the end of the step (`z' = z_M + h/2 v'`), each force's work in the
//! energy ledger, the step's record for the measures and the outputs, all checked finite
//! before anything is kept; then the commit, where the blade's sweep cuts the rock.

use super::contact::Solved;
use super::free_motion::FreeMotion;
use super::midpoint::Midpoint;
use crate::energy::EnergyLedger;
use crate::error::Error;
use crate::measures::{Measures, StepRecord};
use crate::model::string::*;
use crate::model::Params;
use crate::outputs::Outputs;
use crate::sim::build::Derived;
use crate::sim::chain::ChainState;
use crate::sim::chain_energy;
use crate::sim::report::{build_outputs, BitReport};
use crate::sim::SimState;
use nalgebra::Vector3;

/// Everything a step changes, computed but not yet kept.
#[derive(Debug, Clone, Copy)]
pub(super) struct StepEnd {
    z_end: Vector3<f64>,
    energy: EnergyLedger,
    running: Measures,
    record: StepRecord,
    outputs: Outputs,
}

impl StepEnd {
    /// The end of a step of length `h` (`chain_next`: the pipe chain's end state, already
    /// stepped); an error if any number came out non-finite.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(super) fn new(
        d: &Derived,
        p: &Params,
        s: &SimState,
        chain_next: &ChainState,
        mid: &Midpoint,
        free: &FreeMotion,
        solved: &Solved,
        h: f64,
    ) -> Result<Self, Error> {
        let m = &d.model;
        let law = &mid.law;
        let (v, v_end, lambda) = (mid.v, solved.v_end, &solved.lambda);
        let body_slope = solved.body_slope();
        let z_end = mid.z_mid + v_end * (0.5 * h);
        let (wearflat, torque) = (lambda[ROW_WEARFLAT], lambda[ROW_BIT_TORQUE]);
        // At the limit: past it at the midpoint, or brought onto it by the body this step.
        let doc_limited = law.doc_limited || (solved.body.is_some() && wearflat > 0.0);

        // Energy: each force's work over the step's displacement dz = h (v + v') / 2.
        let dz = (v + v_end) * (0.5 * h);
        let wob_contact = wearflat / h;
        let tob = torque / h;
        let friction_bound = law.beta * wob_contact;
        let tob_friction = tob.clamp(-friction_bound, friction_bound);
        let tob_cutting = tob - tob_friction;
        let mut e = s.energy;
        e.topdrive += free.forces.pipe_torque * (mid.phi_td_end - s.topdrive_angle);
        e.gravity += m.gravity_work(&dz, free.core_hookload);
        e.damping += m.damping_work(&v, &dz);
        e.cutting += law.wob_cutting * dz[BIT_AXIAL] + tob_cutting * dz[BIT_ANGLE];
        // The contact's generalized force is `wob_contact (-1, S')`; at the limit its torque
        // part `S' wob_contact` is the rock surface's normal reaction, not friction.
        let contact_slide = dz[BIT_AXIAL] - body_slope * dz[BIT_ANGLE];
        e.wearflat += wob_contact * contact_slide + tob_friction * dz[BIT_ANGLE];
        // The stops' and stabilizers' columns are the constant ones (only the wear-flat
        // column turns at the limit); each row's relative displacement `W_i^T dz` only where
        // its impulse acts (the same sums: an idle row adds an exact zero).
        let rel = |i: usize| (0..3).map(|k| m.directions[(k, i)] * dz[k]).sum::<f64>();
        if lambda[ROW_STOP_OPEN] != 0.0 || lambda[ROW_STOP_CLOSED] != 0.0 {
            e.stops -= (lambda[ROW_STOP_OPEN] * rel(ROW_STOP_OPEN)
                + lambda[ROW_STOP_CLOSED] * rel(ROW_STOP_CLOSED))
                / h;
        }
        if d.friction_upper > 0.0 || d.friction_lower > 0.0 {
            e.stabilizers -= (ROW_STAB_UPPER..N_CONTACTS)
                .map(|i| lambda[i] * rel(i))
                .sum::<f64>()
                / h;
        }
        e.stored = m.kinetic_energy(&v_end) + m.elastic_energy(&z_end, mid.phi_td_end);
        let chain = d.chain.as_ref();
        let turn = mid.phi_td_end - s.topdrive_angle;
        chain_energy::account(
            chain,
            &free.link,
            &s.chain,
            chain_next,
            m,
            &mut e,
            turn,
            mid.hookload,
            &z_end,
            mid.phi_td_end,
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
            topdrive_speed: mid.topdrive_speed,
            applied_weight: d.weight - mid.hookload,
            stuck: solved.stuck,
            off_bottom: law.off_bottom,
            doc_limited,
        };
        let mut running = s.running;
        running.add(&record);
        let bit = BitReport {
            depth_of_cut: mid.depth_of_cut,
            wob_cutting: law.wob_cutting,
            wob_contact,
            tob,
            tob_cutting,
            tob_friction,
            stuck: solved.stuck,
            off_bottom: law.off_bottom,
            doc_limited,
        };
        // In a vertical well the stabilizers carry nothing: no divisions for them.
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
        let omega_end = s.topdrive_speed.at(mid.t + h);
        let outputs = build_outputs(
            m,
            p,
            (chain, chain_next),
            &z_end,
            &v_end,
            (mid.phi_td_end, omega_end),
            mid.hookload,
            &bit,
            &mid.rock,
            stabilizers,
            &running,
            &e,
        );
        // Nothing is committed unless every output is finite: a failing step loses nothing.
        if !outputs.is_finite() || !record.is_finite() {
            return Err(Error::NonFinite {
                time: mid.t,
                what: "state or output of a step (overflowed)",
            });
        }
        Ok(StepEnd {
            z_end,
            energy: e,
            running,
            record,
            outputs,
        })
    }

    /// Keeps the step: the blade's sweep cuts the rock, and the state moves to the end (the
    /// pipe chain's end state swapped in from `chain_next`).
    #[inline]
    pub(super) fn commit(
        self,
        s: &mut SimState,
        chain_next: &mut ChainState,
        mid: &Midpoint,
        solved: &Solved,
        h: f64,
    ) {
        let (z, z_end) = (mid.z, self.z_end);
        s.surface.sweep(
            z[BIT_ANGLE],
            z[BIT_AXIAL],
            z_end[BIT_ANGLE],
            z_end[BIT_AXIAL],
        );
        s.energy = self.energy;
        s.running = self.running;
        if let Some(w) = &mut s.window {
            w.add(mid.t_mid, &self.record, mid.rock.layer, mid.rock.period);
        }
        s.outputs = self.outputs;
        s.time = mid.t + h;
        s.position = z_end.into();
        s.velocity = solved.v_end.into();
        s.topdrive_angle = mid.phi_td_end;
        s.impulses = solved.lambda;
        s.last_step = h;
        std::mem::swap(&mut s.chain, chain_next);
    }
}
