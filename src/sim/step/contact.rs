//! Phase 3 of the step: all set-valued impulses together on velocity level (`docs/model.md`
//! 7): the row sets of the laws, the warm start, the solve, and the exact zeros of sticking
//! rows. At the depth-of-cut limit the wear-flat row becomes the bit body's unilateral
//! contact with its turned column (`body_contact`), re-solved at most a few times until its
//! reach covers the solved travel. Nearly every step takes the known layout's path
//! (`contact/known_layout.rs`): the general path's first attempt written out for the
//! bit's rows and one stop.

use super::free_motion::FreeMotion;
use super::midpoint::Midpoint;
use crate::model::string::*;
use crate::model::Params;
use crate::sim::body_contact::{body_contact, BodyContact};
use crate::sim::body_contact::{BODY_CONTACT_ATTEMPTS, BODY_CONTACT_SLACK};
use crate::sim::build::Derived;
use crate::sim::SimState;
use crate::solver::{Layout, ProxSolver, RowSet, SolveReport};
use known_layout::{end_velocity, previous_rate};
use nalgebra::{SMatrix, Vector3};

/// The solved impulses of one step and the velocity they give.
#[derive(Debug, Clone, Copy)]
pub(super) struct Solved {
    /// The bit body's contact at the depth-of-cut limit, if it acted.
    pub(super) body: Option<BodyContact>,
    /// The bit torque's row sticks (strictly inside its interval).
    pub(super) stuck: bool,
    /// Impulses, N s.
    pub(super) lambda: [f64; N_CONTACTS],
    /// The solver's report.
    pub(super) report: SolveReport,
    /// Velocity at the end of the step.
    pub(super) v_end: Vector3<f64>,
}

impl Solved {
    /// Slope `S'` of the body contact's row (0 without it), m/rad.
    #[inline]
    pub(super) fn body_slope(&self) -> f64 {
        self.body.map_or(0.0, |b| b.slope)
    }
}

/// The admissible sets of every row for a step of length `h` (with the bit body's contact
/// at the limit if `body`; `LOCKED` as [`solve`]).
#[inline]
fn row_sets<const LOCKED: bool>(
    d: &Derived,
    p: &Params,
    mid: &Midpoint,
    body: bool,
    h: f64,
) -> [RowSet; N_CONTACTS] {
    let law = &mid.law;
    let mut sets = [RowSet::Inactive; N_CONTACTS];
    // At the depth-of-cut limit the bit body rides on the rock: a unilateral contact
    // `[0, +inf)` on the same row, so the friction bound below is beta times the whole
    // contact force.
    sets[ROW_WEARFLAT] = RowSet::Interval {
        lo: 0.0,
        hi: if body {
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
    if !LOCKED && !d.model.locked {
        let c = mid.z_mid[CONTRACTION];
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
    sets
}

/// The last step's impulses scaled to a step of length `h`: the solver's warm start.
#[inline]
fn warm_start(s: &SimState, h: f64) -> [f64; N_CONTACTS] {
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
    lambda
}

/// Which rows a converged solve holds on the law's equality branch, from the impulses
/// and the bounds of `row_sets` (the torque's `RowSet::bounds`, the same operations).
#[derive(Debug, Clone, Copy)]
struct HeldRows {
    /// The bit torque's row sticks (strictly inside its interval).
    stuck: bool,
    /// The wear flat's row is strictly inside its interval: its gap rate is zero.
    gap_held: bool,
    /// A regulator stop carries impulse: the contraction rate is zero.
    on_stop: bool,
}

/// [`HeldRows`] of the impulses `lambda` of a step of length `h` (with the bit body's
/// contact `body` at the limit).
#[inline(always)]
fn held_rows(
    law: &crate::model::bit_rock::BitRockLaw,
    body: Option<BodyContact>,
    lambda: &[f64; N_CONTACTS],
    h: f64,
) -> HeldRows {
    let wearflat_hi = if body.is_some() {
        f64::INFINITY
    } else {
        h * law.wob_contact_bound
    };
    let torque_bound = law.beta * lambda[ROW_WEARFLAT];
    let torque = lambda[ROW_BIT_TORQUE];
    HeldRows {
        stuck: torque > 0.0 - torque_bound && torque < h * law.tob_cutting_bound + torque_bound,
        gap_held: lambda[ROW_WEARFLAT] > 0.0 && lambda[ROW_WEARFLAT] < wearflat_hi,
        on_stop: lambda[ROW_STOP_OPEN] > 0.0 || lambda[ROW_STOP_CLOSED] > 0.0,
    }
}

/// Whether the solved velocity `v_end` would carry the next midpoint's depth of cut past
/// the limit, unless the floor (`rise_bound`, the rock ahead's largest rise) bounds it
/// below: then the body contact is solved for (again).
#[inline(always)]
fn past_limit(
    p: &Params,
    s: &SimState,
    mid: &Midpoint,
    rise_bound: f64,
    v_end: &Vector3<f64>,
    h: f64,
) -> bool {
    let travel = h * v_end[BIT_ANGLE];
    let allowed = p.bit.doc_limit * (1.0 + BODY_CONTACT_SLACK);
    let advance = mid.depth_of_cut + h * v_end[BIT_AXIAL];
    advance + rise_bound > allowed
        && advance - (s.surface.rock_ahead(mid.z_mid[BIT_ANGLE] + travel) - mid.rock_ahead)
            > allowed
}

/// Whether the bit body cannot touch in this step (far from the limit), and the floor's
/// bound of the rock ahead's rise (anywhere ahead). The predicted depth of cut of
/// `body_contact`'s first attempt, its rise bounded, stays short of `d_max`: its answer
/// is the same, none. First the floor's bound (the rock ahead rises at most to the
/// surface's floor), then, where that is too loose, the bound over the predicted reach
/// (`Surface::rise_bound`: the least depth of the few nodes around it).
#[inline(always)]
fn far_from_limit(
    d: &Derived,
    p: &Params,
    s: &SimState,
    mid: &Midpoint,
    v_free: &Vector3<f64>,
    h: f64,
) -> (bool, f64) {
    let law = &mid.law;
    let rise_bound = mid.rock_ahead - s.surface.floor();
    let wearflat_bound = h * law.wob_contact_bound;
    let predicted_axial =
        v_free[BIT_AXIAL] + d.mass_inv_w[(BIT_AXIAL, ROW_WEARFLAT)] * wearflat_bound;
    let short = mid.depth_of_cut < p.bit.doc_limit;
    let far = short && mid.depth_of_cut + h * predicted_axial + rise_bound < p.bit.doc_limit;
    if far || !short {
        return (far, rise_bound);
    }
    // `solve_general`'s reach (`h v_pred`, the predicted motion's blade travel); over no
    // forward travel `body_contact` takes no rise.
    let reach = h * (v_free[BIT_ANGLE] + d.mass_inv_w[(BIT_ANGLE, ROW_WEARFLAT)] * wearflat_bound);
    let reach_rise = if reach > 0.0 {
        s.surface.rise_bound(mid.z_mid[BIT_ANGLE], reach)
    } else {
        0.0
    };
    let far = mid.depth_of_cut + h * predicted_axial + reach_rise < p.bit.doc_limit;
    (far, rise_bound)
}

/// Solves the step's impulses. Inlined into the step: `Solved` is then built in place,
/// not copied out. `LOCKED`: the locked step's instance (`step/mod.rs`; the regulator
/// locked, its rate `+0.0` in `v_free`).
#[inline(always)]
pub(super) fn solve<const LOCKED: bool>(
    d: &Derived,
    p: &Params,
    s: &SimState,
    mid: &Midpoint,
    free: &FreeMotion,
    h: f64,
) -> Solved {
    let v_free = free.v_free;
    let (far, rise_bound) = far_from_limit(d, p, s, mid, &v_free, h);
    // Nearly every step: the general path's first attempt on the known layout, written
    // out (the general path's setup for the body contact not formed).
    if far && d.direct_solve && d.friction_upper == 0.0 && d.friction_lower == 0.0 {
        if let Some(solved) = known_layout::solve::<LOCKED>(d, p, mid, &v_free, h) {
            if !past_limit(p, s, mid, rise_bound, &solved.v_end, h) {
                return solved;
            }
            let travel = h * solved.v_end[BIT_ANGLE];
            return solve_general::<LOCKED>(d, p, s, mid, free, h, far, rise_bound, Some(travel));
        }
    }
    solve_general::<LOCKED>(d, p, s, mid, free, h, far, rise_bound, None)
}

/// The step's impulses by the general path: the body contact where it may act, the row
/// sets, the direct solve (its first guess on the known layout first) and the prox solve
/// where that fails. `far` and `rise_bound` as [`solve`] forms them; `after` the solved
/// travel of a first attempt without the body contact that would carry the next
/// midpoint past the limit (the next attempt then forces the body contact), or `None`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn solve_general<const LOCKED: bool>(
    d: &Derived,
    p: &Params,
    s: &SimState,
    mid: &Midpoint,
    free: &FreeMotion,
    h: f64,
    far: bool,
    rise_bound: f64,
    after: Option<f64>,
) -> Solved {
    let m = &d.model;
    let law = &mid.law;
    let v_free = free.v_free;
    let phi_mid = mid.z_mid[BIT_ANGLE];
    // The blade's travel over the step sets the secant slope of the body contact: first
    // the free motion's, then (where the solved motion would still carry the next
    // midpoint past the limit) the solved motion's, a few times at most.
    // Predicted motion: free, with the wear-flat force at its bound.
    let v_pred = v_free + d.mass_inv_w.column(ROW_WEARFLAT) * (h * law.wob_contact_bound);
    let mut reach = h * v_pred[BIT_ANGLE];
    let mut forced = false;
    let mut attempts = 0;
    if let Some(travel) = after {
        forced = true;
        reach = reach.max(travel);
        attempts = 1;
    }
    let direct_applies = d.direct_solve && d.friction_upper == 0.0 && d.friction_lower == 0.0;
    loop {
        let body = if far && !forced {
            None
        } else {
            body_contact(
                &s.surface,
                p.bit.doc_limit,
                mid.depth_of_cut,
                phi_mid,
                v_pred[BIT_AXIAL],
                reach,
                h,
                forced,
            )
        };
        let limited;
        let mut lambda = [0.0; N_CONTACTS];
        let shortcut = if body.is_none() && direct_applies {
            known_layout::first_guess::<LOCKED>(d, p, mid, &v_free, h, &mut lambda)
        } else {
            None
        };
        let (mass_inv_w, report) = if shortcut.is_some() {
            let report = SolveReport {
                sweeps: 0,
                converged: true,
            };
            (&d.mass_inv_w, report)
        } else {
            let sets = row_sets::<LOCKED>(d, p, mid, body.is_some(), h);
            let (directions, mass_inv_w, solver) = if let Some(body) = body {
                let mut w = m.directions;
                w[(BIT_ANGLE, ROW_WEARFLAT)] = body.slope;
                let mass_inv_w = m.mass_inv * w;
                limited = (w, mass_inv_w, ProxSolver::new(w.transpose() * mass_inv_w));
                (&limited.0, &limited.1, &limited.2)
            } else {
                (&m.directions, &d.mass_inv_w, &d.solver)
            };
            let b_vec = directions.transpose() * v_free;
            let mut b: [f64; N_CONTACTS] = b_vec.into();
            if let Some(body) = body {
                b[ROW_WEARFLAT] += body.closing_rate;
            }
            lambda = warm_start(s, h);
            // Below the limit and without stabilizer friction at most the bit's two rows
            // and a regulator stop are live: solved directly, the prox solve only where
            // that fails.
            let direct = if body.is_none() && direct_applies {
                // The rows' relative velocities at the end of the last step: the direct
                // solve's first guess of the active set.
                let mut previous_rates = [0.0; N_CONTACTS];
                for (i, rate) in previous_rates.iter_mut().enumerate().take(ROW_STAB_UPPER) {
                    *rate = previous_rate(d, i, mid);
                }
                solver.solve_direct(&b, &sets, &mut lambda, p.solver.tolerance, &previous_rates)
            } else {
                None
            };
            let report = direct.unwrap_or_else(|| {
                solver.solve(
                    &b,
                    &sets,
                    &mut lambda,
                    p.solver.tolerance,
                    p.solver.max_iterations as u32,
                )
            });
            (mass_inv_w, report)
        };
        let mut v_end = match shortcut {
            Some(live) => end_velocity(
                &v_free,
                mass_inv_w,
                &lambda,
                live,
                &d.unit_rows.plus_zero_change,
            ),
            None => v_free + mass_inv_w * SMatrix::<f64, N_CONTACTS, 1>::from(lambda),
        };

        // Sticking rows hold their relative velocity at exactly zero (the law's equality
        // branch); the solve leaves round-off there, which would turn a stuck bit's angle.
        // Only a converged solve has identified the sticking rows.
        let held = held_rows(law, body, &lambda, h);
        if report.converged {
            if held.stuck {
                v_end[BIT_ANGLE] = 0.0;
            }
            if held.gap_held {
                // Gap rate zero: `U_b' = S' Phi_b'` (just `U_b' = 0` below the limit).
                v_end[BIT_AXIAL] = match body {
                    Some(body) => body.slope * v_end[BIT_ANGLE] + body.closing_rate,
                    None => 0.0,
                };
            }
            if held.on_stop {
                v_end[CONTRACTION] = 0.0;
            }
        }
        attempts += 1;
        if attempts < BODY_CONTACT_ATTEMPTS && past_limit(p, s, mid, rise_bound, &v_end, h) {
            forced = true;
            reach = reach.max(h * v_end[BIT_ANGLE]);
            continue;
        }
        return Solved {
            body,
            stuck: held.stuck,
            lambda,
            report,
            v_end,
        };
    }
}

mod known_layout;
#[cfg(test)]
mod tests;
