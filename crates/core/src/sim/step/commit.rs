//! Phase 4 of the step: the end of the step (`z' = z_M + h/2 v'`), each force's work in the
//! energy ledger (the negative parts of the rock's forces' work kept apart: zero for passive
//! laws), the step's record for the measures and its report for the outputs, all
//! checked finite before anything is kept; then the commit, and last the blade's sweep that
//! cuts the rock. The outputs themselves (and the stored energy, a function of the end state)
//! are formed from the kept state only when a step or an advance ends (`sim/report.rs`).

use super::contact::Solved;
use super::free_motion::FreeMotion;
use super::midpoint::Midpoint;
use crate::error::Error;
use crate::measures::StepRecord;
use crate::model::coordinates::Coords;
use crate::model::string::*;
use crate::model::topdrive::{DriveState, MAX_TOPDRIVE_SPEED};
use crate::outputs::all_finite_in;
use crate::sim::bit_rows::{cutting_work, BitForces};
use crate::sim::build::Derived;
use crate::sim::chain::ChainState;
use crate::sim::chain_energy;
use crate::sim::report::{Flags, StepReport};
use crate::sim::SimState;

/// Ends a step of length `h` (`chain_next`: the pipe chain's end state, already stepped;
/// `was_limited`: the last step was at the depth-of-cut limit): forms everything the step
/// changes, checks it finite, and only then keeps it (the state moves to the end, the
/// chain's end state is swapped in); returns the step's report for the outputs and its
/// flags for the events. On an error nothing is kept. The rock is cut after it
/// ([`cut_rock`]).
#[allow(clippy::too_many_arguments)]
pub(super) fn end_step(
    d: &Derived,
    s: &mut SimState,
    chain_next: &mut ChainState,
    mid: &Midpoint,
    free: &FreeMotion,
    solved: &Solved,
    drive: Option<(DriveState, f64)>,
    was_limited: bool,
    h: f64,
) -> Result<(StepReport, Flags), Error> {
    let m = &d.model;
    let law = &mid.law;
    let (v, v_end, lambda) = (mid.v, solved.v_end, &solved.lambda);
    let body_slope = solved.body_slope();
    let z_end = mid.z_mid + v_end * (0.5 * h);
    let bit = BitForces::of(
        lambda,
        law,
        solved.body.map(|b| b.slope),
        v_end[BIT_AXIAL],
        h,
    );
    // At the limit: past it at the midpoint, or brought onto it by the body this step.
    let doc_limited = law.doc_limited || bit.wob_body > 0.0;

    // Energy: each force's work over the step's displacement dz = h (v + v') / 2.
    let dz = (v + v_end) * (0.5 * h);
    let mut e = s.energy;
    e.topdrive += free.forces.pipe_torque * (mid.phi_td_end - s.topdrive_angle);
    // A motor with inertia: its work is the pipe's (booked here and with the chain) and
    // its kinetic energy's change, `(T_m - T_pipe) dPhi_td` exactly (the midpoint step).
    if let Some((next, load)) = &drive {
        e.topdrive += (next.torque - load) * (mid.phi_td_end - s.topdrive_angle);
    }
    e.gravity += m.gravity_work(&dz, free.core_hookload);
    e.damping += m.damping_work(&free.forces.damping, &dz);
    // The bit's rows, each the dissipation of its own force: cutting along its direction,
    // the contact along its (possibly turned) column, friction on the angle. The contact's
    // first share is the cutters' bearing, booked with the cutting.
    let cutting = cutting_work(lambda, law, &dz, h);
    let contact = lambda[ROW_CONTACT] / h * (dz[BIT_AXIAL] - body_slope * dz[BIT_ANGLE]);
    let friction = lambda[ROW_FRICTION] / h * dz[BIT_ANGLE];
    let bearing_share = if lambda[ROW_CONTACT] > 0.0 {
        bit.bearing * h / lambda[ROW_CONTACT]
    } else {
        0.0
    };
    let bearing = contact * bearing_share.clamp(0.0, 1.0);
    e.cutting += cutting + bearing;
    e.wearflat += contact - bearing + friction;
    e.cutting_returned += (-(cutting + bearing)).max(0.0);
    e.contact_returned += (-(contact - bearing)).max(0.0) + (-friction).max(0.0);
    // The stops' and stabilizers' columns are the constant ones; each row's relative
    // displacement `W_i^T dz` only where its impulse acts.
    let rel = |i: usize| {
        (0..COORDINATES)
            .map(|k| m.directions[(k, i)] * dz[k])
            .sum::<f64>()
    };
    if lambda[ROW_STOP_OPEN] != 0.0 || lambda[ROW_STOP_CLOSED] != 0.0 {
        e.stops -= (lambda[ROW_STOP_OPEN] * rel(ROW_STOP_OPEN)
            + lambda[ROW_STOP_CLOSED] * rel(ROW_STOP_CLOSED))
            / h;
    }
    if d.friction_upper > 0.0 || d.friction_lower > 0.0 {
        e.stabilizers -= (ROW_STAB_UPPER..ROW_STAB_LOWER + 2)
            .map(|i| lambda[i] * rel(i))
            .sum::<f64>()
            / h;
    }
    // `e.stored` (a function of the end state, not an integral) is formed with the
    // outputs; the chain's share of the ledger's integrals is added here.
    let chain = d.chain.as_ref();
    let has_chain = chain.is_some();
    if has_chain {
        let turn = mid.phi_td_end - s.topdrive_angle;
        chain_energy::account_work(
            chain,
            free.link,
            &s.chain,
            chain_next,
            &mut e,
            turn,
            mid.hookload,
        );
    }

    // The torque the pipe turns the collars with: what a jammed bit winds up.
    let pipe_torque = if has_chain {
        free.link.torque_bottom()
    } else {
        free.forces.pipe_torque
    };
    let record = StepRecord {
        dt: h,
        drilled: dz[BIT_AXIAL],
        wob_cutting: bit.wob_cutting,
        wob_contact: bit.wob_contact + bit.wob_body,
        tob_cutting: bit.tob_cutting,
        tob_friction: bit.tob_not_cutting(),
        bit_work: cutting + contact + friction,
        bit_speed: v_end[BIT_ANGLE],
        // The top drive's speed over the step: the input's, or a motor's own mean.
        topdrive_speed: match &drive {
            Some((next, _)) => 0.5 * (s.drive.speed + next.speed),
            None => mid.topdrive_speed,
        },
        applied_weight: d.weight - mid.hookload,
        stuck: solved.stuck,
        off_bottom: law.off_bottom && bit.wob() == 0.0,
        doc_limited,
        landing: doc_limited && !was_limited,
        body_impulse: bit.wob_body * h,
        jammed: solved.stuck && pipe_torque > d.jam_torque,
    };
    let mut running = s.running;
    running.add(&record);
    let report = StepReport {
        depth_of_cut: mid.depth_of_cut,
        bit,
        boundary_radius: mid.rock.boundary_radius,
        hookload: mid.hookload,
        t_end: mid.t + h,
    };
    let flags = Flags {
        stuck: solved.stuck,
        off_bottom: record.off_bottom,
        doc_limited,
        layer: mid.rock.layer,
    };
    // Nothing is kept unless the step's state, the ledger's and the measures' integrals
    // and the report are finite: the end positions cover the end velocities (and through
    // them every impulse), the ledger and the measures cover the bit's forces.
    let kept = [
        e.topdrive,
        e.gravity,
        e.damping,
        e.cutting,
        e.wearflat,
        e.stops,
        e.stabilizers,
        mid.depth_of_cut,
        mid.rock.boundary_radius,
        bit.wob(),
        bit.tob(),
    ];
    let sums = running.sums();
    let drive_finite = drive.is_none_or(|(n, _)| all_finite_in(&[n.speed, n.integral, n.torque]));
    // A motor driven past any drilling speed (more torque than the string takes, in
    // `torque` mode) is refused with the input that drove it.
    if let Some((next, _)) = &drive {
        if next.speed.abs() > MAX_TOPDRIVE_SPEED {
            return Err(Error::InvalidInput {
                name: "topdrive.torque".into(),
                value: next.torque,
                reason: format!(
                    "drives the top drive past {} rad/s at t = {} s: more torque than the \
                     string takes",
                    MAX_TOPDRIVE_SPEED,
                    crate::numbers::G(mid.t)
                ),
            });
        }
    }
    let finite = all_finite_in(&kept)
        && all_finite_in(z_end.as_slice())
        && all_finite_in(&sums)
        && drive_finite;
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
    s.position = z_end.into();
    s.velocity = v_end.into();
    s.topdrive_angle = mid.phi_td_end;
    if let Some((next, _)) = drive {
        s.drive = next;
    }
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
pub(super) fn cut_rock(s: &mut SimState, z: &Coords) {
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
