//! Phase 2b of the step (`topdrive.mode` controller or torque): the motor's new speed from
//! the pipe's torque on it at the midpoint (`model/topdrive.rs`), and the top drive's angle
//! at the end, `Phi_td' = Phi_td,M + h/2 w'`, as every body of the midpoint step. The
//! motor is smooth and explicit in the pipe's torque, like the chain's nodes: nothing of
//! it enters the contact solve.

use super::free_motion::FreeMotion;
use super::midpoint::Midpoint;
use crate::model::topdrive::{DriveState, TopDrive};
use crate::sim::SimState;

/// The pipe's torque on the top drive at the midpoint, N m: the lumped pipe's spring, or
/// the chain's first element.
#[inline]
pub(super) fn load_torque(free: &FreeMotion, has_chain: bool) -> f64 {
    if has_chain {
        free.link.torque_top
    } else {
        free.forces.pipe_torque
    }
}

/// The motor's state at the end of the step, and the top drive's end angle in `mid`.
#[inline]
pub(super) fn advance(
    drive: &TopDrive,
    s: &SimState,
    mid: &mut Midpoint,
    load: f64,
    h: f64,
) -> DriveState {
    let command = s.topdrive_torque.at(mid.t_mid);
    let next = drive.step(&s.drive, mid.topdrive_speed, command, load, h);
    mid.phi_td_end = mid.phi_td_mid + 0.5 * h * next.speed;
    next
}
