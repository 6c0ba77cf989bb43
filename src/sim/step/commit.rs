//! Phase 4 of the step: the end of the step (`z' = z_M + h/2 v'`), each force's work in the
//! energy ledger, the step's record for the measures and its report for the outputs, all
//! checked finite before anything is kept; then the commit, and last the blade's sweep that
//! cuts the rock. The outputs themselves (and the stored energy, a function of the end state)
//! are formed from the kept state only when a step or an advance ends (`sim/report.rs`).

use super::contact::Solved;
use super::free_motion::FreeMotion;
use super::midpoint::Midpoint;
use crate::error::Error;
use crate::measures::StepRecord;
use crate::model::string::*;
use crate::outputs::{all_finite_in, exactly_finite, FiniteProbe};
use crate::sim::build::Derived;
use crate::sim::chain::ChainState;
use crate::sim::chain_energy;
use crate::sim::report::{friction_torque, Flags, StepReport};
use crate::sim::SimState;
use nalgebra::Vector3;

/// Ends a step of length `h` (`chain_next`: the pipe chain's end state, already stepped):
/// forms everything the step changes, checks it finite, and only then keeps it (the
/// state moves to the end, the chain's end state is swapped in); returns the step's
/// report for the outputs and its flags for the events. On an error nothing is kept. The rock is cut after it
/// ([`cut_rock`]).
///
/// `LOCKED` (the locked step, `step/mod.rs`): the contraction's end rate is `+0.0` or not
/// finite (`contact`), so its end position `c_M + h/2 c' = +0.0 + h/2 c'` and its
/// displacement `h/2 (c + c')` are `+0.0` wherever the step is kept, and are written so;
/// the probe takes `c'` for `c`'s end position (finite exactly when it is), and the state
/// keeps its `+0.0` contraction and rate (not stored again).
#[allow(clippy::too_many_arguments)]
#[inline]
pub(super) fn end_step<const LOCKED: bool>(
    d: &Derived,
    s: &mut SimState,
    chain_next: &mut ChainState,
    mid: &Midpoint,
    free: &FreeMotion,
    solved: &Solved,
    h: f64,
) -> Result<(StepReport, Flags), Error> {
    let m = &d.model;
    let law = &mid.law;
    let (v, v_end, lambda) = (mid.v, solved.v_end, &solved.lambda);
    let body_slope = solved.body_slope();
    let mut z_end = mid.z_mid + v_end * (0.5 * h);
    let (wearflat, torque) = (lambda[ROW_WEARFLAT], lambda[ROW_BIT_TORQUE]);
    // At the limit: past it at the midpoint, or brought onto it by the body this step.
    let doc_limited = law.doc_limited || (solved.body.is_some() && wearflat > 0.0);

    // Energy: each force's work over the step's displacement dz = h (v + v') / 2.
    let mut dz = (v + v_end) * (0.5 * h);
    if LOCKED {
        (z_end[CONTRACTION], dz[CONTRACTION]) = (0.0, 0.0);
    }
    let wob_contact = wearflat / h;
    let tob = torque / h;
    let friction_bound = law.beta * wob_contact;
    let tob_friction = friction_torque(tob, friction_bound);
    let tob_cutting = tob - tob_friction;
    // The ledger's and the measures' new integrals are formed in locals and kept only
    // once the step is finite: an error has nothing to restore.
    let mut e = s.energy;
    e.topdrive += free.forces.pipe_torque * (mid.phi_td_end - s.topdrive_angle);
    e.gravity += m.gravity_work(&dz, free.core_hookload);
    e.damping += m.damping_work_of::<LOCKED>(&free.forces.damping, &dz);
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
    // `e.stored` (a function of the end state, not an integral) is formed with the
    // outputs; the chain's share of the ledger's integrals is added here.
    // The locked step is for a lumped string (`step/mod.rs`).
    let chain = if LOCKED { None } else { d.chain.as_ref() };
    let has_chain = chain.is_some();
    if has_chain {
        let turn = mid.phi_td_end - s.topdrive_angle;
        // On a copy: the ledger's local is then never borrowed, and stays in registers.
        let mut with_chain = e;
        chain_energy::account_work(
            chain,
            free.link,
            &s.chain,
            chain_next,
            &mut with_chain,
            turn,
            mid.hookload,
        );
        e = with_chain;
    }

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
    let report = StepReport {
        depth_of_cut: mid.depth_of_cut,
        wob_cutting: law.wob_cutting,
        friction_bound,
        boundary_radius: mid.rock.boundary_radius,
        hookload: mid.hookload,
        t_end: mid.t + h,
    };
    let flags = Flags {
        stuck: solved.stuck,
        off_bottom: law.off_bottom,
        doc_limited,
        layer: mid.rock.layer,
    };
    // Nothing is kept unless the step's state, the ledger's and the measures' integrals
    // and the report are finite. One probe over the few numbers that cover all of them:
    // an integral `I + x dt` (or `I + a + b`) is finite only if each term is, a finite
    // product only if both factors are, and `a - b` with a finite `b` only if `a` is
    // (`x` infinite gives an infinity, or a NaN for a zero factor; a NaN stays NaN). So
    // the end positions `z' = z_M + h/2 v'` cover the end velocities; the top drive's
    // work, its end angle; the measures' integrals, the bit's forces (the torque through
    // `T_c = T - T_f`, `T_f` finite; a NaN `T` gives a NaN `T_f`) and the hookload
    // (through the applied weight); the end velocity, the bit speed's extremes (the kept
    // ones are finite, as the whole state is). The end velocity stands for the impulses
    // (`v' = v_free + M^-1 W Lambda` mixes every impulse into every velocity), the
    // chain's nodes for the chain.
    // (In an order that pairs them as the registers hold them: fewer shuffles.)
    let kept = [
        e.topdrive,
        e.gravity,
        e.damping,
        e.cutting,
        e.stops,
        e.stabilizers,
        z_end[0],
        z_end[1],
        e.wearflat,
        if LOCKED { v_end[2] } else { z_end[2] },
        mid.depth_of_cut,
        mid.rock.boundary_radius,
    ];
    // The quick sum proves them finite on every ordinary step; only a step it does not
    // prove finite pays for the exact test (the same answer as the exact test alone).
    let sums = running.sums();
    let finite = FiniteProbe::default()
        .plus(&kept)
        .plus(&sums)
        .proves_finite()
        || (exactly_finite(&kept) && exactly_finite(&sums));
    if !finite || (has_chain && !chain_finite(chain_next)) {
        return Err(Error::NonFinite {
            time: mid.t,
            what: "state or output of a step (overflowed)",
        });
    }
    // The window follows the running measures as they were before this step.
    if let Some(w) = &mut s.window {
        let (layer, period) = (mid.rock.layer, mid.rock.period);
        w.add_beside(mid.t_mid, &record, layer, period, &s.running);
    }
    s.energy = e;
    s.running = running;
    s.time = mid.t + h;
    if LOCKED {
        let (z, v) = (&mut s.position, &mut s.velocity);
        (z[BIT_AXIAL], z[BIT_ANGLE]) = (z_end[BIT_AXIAL], z_end[BIT_ANGLE]);
        (v[BIT_AXIAL], v[BIT_ANGLE]) = (v_end[BIT_AXIAL], v_end[BIT_ANGLE]);
    } else {
        s.position = z_end.into();
        s.velocity = v_end.into();
    }
    s.topdrive_angle = mid.phi_td_end;
    s.impulses = solved.lambda;
    s.last_step = h;
    // A lumped string's chain states are both empty: nothing to swap.
    if has_chain {
        std::mem::swap(&mut s.chain, chain_next);
    }
    Ok((report, flags))
}

/// The commit's last part, once everything else of the step is kept: the blade's sweep from
/// the step's start `z` to the kept end position cuts the rock surface. Last, because it is
/// an out-of-line call: nothing of the step is then live across it. Itself always inlined
/// (as `WindowMeasures::add_beside`).
#[inline(always)]
pub(super) fn cut_rock(s: &mut SimState, z: &Vector3<f64>) {
    let z_end = s.position;
    s.surface.sweep(
        z[BIT_ANGLE],
        z[BIT_AXIAL],
        z_end[BIT_ANGLE],
        z_end[BIT_AXIAL],
    );
}

/// True when every node of the chain is finite.
#[inline]
fn chain_finite(c: &ChainState) -> bool {
    all_finite_in(&c.axial_position)
        && all_finite_in(&c.axial_velocity)
        && all_finite_in(&c.angle)
        && all_finite_in(&c.angular_velocity)
}
