//! Phase 3 of the step: all set-valued impulses together on velocity level (`docs/model.md`
//! 7): the row sets of the laws, the warm start, the solve, and the exact zeros of sticking
//! rows. At the depth-of-cut limit the wear-flat row becomes the bit body's unilateral
//! contact with its turned column (`body_contact`), re-solved at most a few times until its
//! reach covers the solved travel.

use super::free_motion::FreeMotion;
use super::midpoint::Midpoint;
use crate::model::string::*;
use crate::model::Params;
use crate::sim::body_contact::{body_contact, BodyContact};
use crate::sim::body_contact::{BODY_CONTACT_ATTEMPTS, BODY_CONTACT_SLACK};
use crate::sim::build::Derived;
use crate::sim::SimState;
use crate::solver::{Layout, ProxSolver, RowSet, SolveReport};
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
/// at the limit if `body`).
#[inline]
fn row_sets(d: &Derived, p: &Params, mid: &Midpoint, body: bool, h: f64) -> [RowSet; N_CONTACTS] {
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
    if !d.model.locked {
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

/// Rows 0-1 of the direct solve's known layout: the wear flat, the bit torque coupled on
/// it, and the regulator stop that is live (if one is).
const BIT_ROWS: [usize; 2] = [ROW_WEARFLAT, ROW_BIT_TORQUE];

/// `(W^T v)_i`, as `directions.transpose() * v` forms it (the same sum in the same order).
#[inline(always)]
fn row_rate(directions: &ContactDirections, i: usize, v: &Vector3<f64>) -> f64 {
    directions[(0, i)] * v[0] + directions[(1, i)] * v[1] + directions[(2, i)] * v[2]
}

/// The end-of-last-step relative velocity of row `i` (an exact zero where it stuck): the
/// direct solve's first guess of its side. The iterator sum this replaced started from
/// `-0.0`, the exact identity of `+`: the same value, bit for bit, written out (the
/// iterator's `map` did not inline).
#[inline(always)]
fn previous_rate(directions: &ContactDirections, i: usize, mid: &Midpoint) -> f64 {
    row_rate(directions, i, &mid.v)
}

/// Below the depth-of-cut limit without stabilizer friction, the bit's two rows and at
/// most one regulator stop are live and `G` is the model's: the direct solve's first guess
/// on that known layout, without forming the row sets (the same impulses, bit for bit,
/// as `solve_direct` on `row_sets`). False (lambda untouched) where both stops are live or
/// the guess fails: then the general solve decides.
#[inline]
fn solve_first_guess(
    d: &Derived,
    p: &Params,
    mid: &Midpoint,
    v_free: &Vector3<f64>,
    h: f64,
    lambda: &mut [f64; N_CONTACTS],
) -> bool {
    let m = &d.model;
    let law = &mid.law;
    let stop = if m.locked {
        None
    } else {
        let c = mid.z_mid[CONTRACTION];
        match (c <= 0.0, c >= p.regulator.stroke) {
            (true, true) => return false,
            (true, false) => Some(ROW_STOP_OPEN),
            (false, true) => Some(ROW_STOP_CLOSED),
            (false, false) => None,
        }
    };
    let (lo, hi) = (
        [0.0; 2],
        [h * law.wob_contact_bound, h * law.tob_cutting_bound],
    );
    // Arrays written out, not `array::map` (which did not inline: a call per array).
    let b = |i| row_rate(&m.directions, i, v_free);
    let rate = |i| previous_rate(&m.directions, i, mid);
    let [wf, bt] = BIT_ROWS;
    let tol = p.solver.tolerance;
    match stop {
        None => Layout::new(&d.solver, BIT_ROWS, lo, hi, law.beta, [b(wf), b(bt)])
            .solve_first_guess(lambda, tol, &[rate(wf), rate(bt)]),
        Some(stop) => {
            let rows = [wf, bt, stop];
            let (lo, hi) = ([0.0; 3], [hi[0], hi[1], f64::INFINITY]);
            Layout::new(&d.solver, rows, lo, hi, law.beta, [b(wf), b(bt), b(stop)])
                .solve_first_guess(lambda, tol, &[rate(wf), rate(bt), rate(stop)])
        }
    }
}

/// `v_free + mass_inv_w * lambda` where only the rows before the stabilizers' carry
/// impulse (the first guess's): the same value, bit for bit, from half the products. The
/// full product adds the other rows' `0 * column` terms, which leave a nonzero partial
/// sum exactly as it is; only a sum that is zero may take another sign from them, so
/// there the full product decides.
#[inline]
fn end_velocity(
    v_free: &Vector3<f64>,
    mass_inv_w: &SMatrix<f64, 3, N_CONTACTS>,
    lambda: &[f64; N_CONTACTS],
) -> Vector3<f64> {
    let mut v = *v_free;
    for k in 0..3 {
        // nalgebra's order: the first column's term, then each next one added to it.
        let mut sum = mass_inv_w[(k, 0)] * lambda[0];
        for (j, l) in lambda.iter().enumerate().take(ROW_STAB_UPPER).skip(1) {
            sum += mass_inv_w[(k, j)] * l;
        }
        v[k] = if sum != 0.0 {
            v_free[k] + sum
        } else {
            (v_free + mass_inv_w * SMatrix::<f64, N_CONTACTS, 1>::from(*lambda))[k]
        };
    }
    v
}

/// Solves the step's impulses. Inlined into the step: `Solved` is then built in place,
/// not copied out.
#[inline(always)]
pub(super) fn solve(
    d: &Derived,
    p: &Params,
    s: &SimState,
    mid: &Midpoint,
    free: &FreeMotion,
    h: f64,
) -> Solved {
    let m = &d.model;
    let law = &mid.law;
    let v_free = free.v_free;
    let phi_mid = mid.z_mid[BIT_ANGLE];
    // Far from the limit, a cheap bound proves that the bit body cannot touch this step:
    // the rock ahead rises at most to the surface's floor, so the predicted depth of cut
    // of `body_contact` stays short of `d_max` (the same test, with the rise bounded; its
    // answer is the same, none).
    let rise_bound = mid.rock_ahead - s.surface.floor();
    let predicted_axial =
        v_free[BIT_AXIAL] + d.mass_inv_w[(BIT_AXIAL, ROW_WEARFLAT)] * (h * law.wob_contact_bound);
    let far = mid.depth_of_cut < p.bit.doc_limit
        && mid.depth_of_cut + h * predicted_axial + rise_bound < p.bit.doc_limit;
    // The blade's travel over the step sets the secant slope of the body contact: first
    // the free motion's, then (where the solved motion would still carry the next
    // midpoint past the limit) the solved motion's, a few times at most.
    // Predicted motion: free, with the wear-flat force at its bound.
    let v_pred = v_free + d.mass_inv_w.column(ROW_WEARFLAT) * (h * law.wob_contact_bound);
    let mut reach = h * v_pred[BIT_ANGLE];
    let mut forced = false;
    let mut attempts = 0;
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
        let direct_shortcut = body.is_none()
            && direct_applies
            && solve_first_guess(d, p, mid, &v_free, h, &mut lambda);
        let (mass_inv_w, report) = if direct_shortcut {
            let report = SolveReport {
                sweeps: 0,
                converged: true,
            };
            (&d.mass_inv_w, report)
        } else {
            let sets = row_sets(d, p, mid, body.is_some(), h);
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
                    *rate = previous_rate(&m.directions, i, mid);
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
        let mut v_end = if direct_shortcut {
            end_velocity(&v_free, mass_inv_w, &lambda)
        } else {
            v_free + mass_inv_w * SMatrix::<f64, N_CONTACTS, 1>::from(lambda)
        };

        // Sticking rows hold their relative velocity at exactly zero (the law's equality
        // branch); the solve leaves round-off there, which would turn a stuck bit's angle.
        // Only a converged solve has identified the sticking rows. The bounds are
        // `row_sets`' (the torque's `RowSet::bounds`, the same operations).
        let wearflat_hi = if body.is_some() {
            f64::INFINITY
        } else {
            h * law.wob_contact_bound
        };
        let torque_bound = law.beta * lambda[ROW_WEARFLAT];
        let torque = lambda[ROW_BIT_TORQUE];
        let stuck =
            torque > 0.0 - torque_bound && torque < h * law.tob_cutting_bound + torque_bound;
        if report.converged {
            if stuck {
                v_end[BIT_ANGLE] = 0.0;
            }
            if lambda[ROW_WEARFLAT] > 0.0 && lambda[ROW_WEARFLAT] < wearflat_hi {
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
        let allowed = p.bit.doc_limit * (1.0 + BODY_CONTACT_SLACK);
        let advance = mid.depth_of_cut + h * v_end[BIT_AXIAL];
        // The next midpoint's depth of cut, unless bounded below the limit by the floor.
        let past_limit = || {
            advance + rise_bound > allowed
                && advance - (s.surface.rock_ahead(phi_mid + travel) - mid.rock_ahead) > allowed
        };
        if attempts < BODY_CONTACT_ATTEMPTS && past_limit() {
            forced = true;
            reach = reach.max(travel);
            continue;
        }
        return Solved {
            body,
            stuck,
            lambda,
            report,
            v_end,
        };
    }
}

#[cfg(test)]
mod tests;
