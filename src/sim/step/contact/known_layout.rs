//! The contact phase on the layout nearly every step has (`contact`): below the
//! depth-of-cut limit and without stabilizer friction, the bit's two rows and at most one
//! regulator stop are live and `G` is the model's. The direct solve's first guess on those
//! rows, without forming the row sets, and the end velocity from the live rows' impulses
//! alone: the same floating-point operations, in the same order, as the general path on
//! the row sets (`contact::solve_general`), which runs wherever this declines.

use super::*;
use crate::solver::Placed;

/// Rows 0-1 of the direct solve's known layout: the wear flat, the bit torque coupled on
/// it, and the regulator stop that is live (if one is).
const BIT_ROWS: [usize; 2] = [ROW_WEARFLAT, ROW_BIT_TORQUE];

/// The rows the first guess solved on: the bit's two, and the live regulator stop (if
/// one is). Every other row's impulse is `+0.0`.
#[derive(Debug, Clone, Copy)]
pub(super) struct LiveRows {
    /// The live stop's row (`ROW_STOP_OPEN` or `ROW_STOP_CLOSED`), if one is.
    pub(super) stop: Option<usize>,
    /// Where the guess placed the bit's two rows.
    pub(super) placed: Placed,
}

/// `(W^T v)_i`, as `directions.transpose() * v` forms it (the same sum in the same order).
/// `LOCKED` (the locked step: `W`'s contraction row `+0.0`, `v`'s contraction `+0.0`):
/// the last term is `(+0.0) (+0.0) = +0.0`, added as the literal.
#[inline(always)]
fn row_rate<const LOCKED: bool>(directions: &ContactDirections, i: usize, v: &Vector3<f64>) -> f64 {
    let contraction = if LOCKED {
        0.0
    } else {
        directions[(2, i)] * v[2]
    };
    directions[(0, i)] * v[0] + directions[(1, i)] * v[1] + contraction
}

/// The end-of-last-step relative velocity of row `i` (an exact zero where it stuck): the
/// direct solve's first guess of its side. Where `W`'s column is a signed unit vector
/// ([`crate::sim::unit_rows::UnitRows`], checked at build time) it is that one component
/// of `v`, signed, else the product `(W^T v)_i`. The guess only compares a rate with zero
/// (`< 0`, `> 0`), and the two are equal in value: `v` is finite (the state is: every
/// kept step's end velocity passed the commit's probe, the stationary start and a
/// deserialized state are checked), so the product's other terms `+0 * v_k` are zeros,
/// which leave `-1 * v_U = -v_U` as it is, or turn a zero into a zero of another sign,
/// which neither comparison sees.
#[inline(always)]
pub(super) fn previous_rate(d: &Derived, i: usize, mid: &Midpoint) -> f64 {
    let (unit, v) = (d.unit_rows, &mid.v);
    match i {
        ROW_WEARFLAT if unit.bit => -v[BIT_AXIAL],
        ROW_BIT_TORQUE if unit.bit => -v[BIT_ANGLE],
        ROW_STOP_OPEN if unit.stops => v[CONTRACTION],
        ROW_STOP_CLOSED if unit.stops => -v[CONTRACTION],
        _ => row_rate::<false>(&d.model.directions, i, v),
    }
}

/// No live stop, as [`first_guess_on`]'s `STOP`.
const NO_STOP: usize = usize::MAX;

/// The regulator stop that is live at the midpoint (`Some(None)` for none), or `None`
/// where both are (a stroke of zero): then the known layout does not apply. None is live
/// in the locked step (`LOCKED`) or a locked model.
#[inline(always)]
fn live_stop<const LOCKED: bool>(d: &Derived, p: &Params, mid: &Midpoint) -> Option<Option<usize>> {
    if LOCKED || d.model.locked {
        return Some(None);
    }
    let c = mid.z_mid[CONTRACTION];
    match (c <= 0.0, c >= p.regulator.stroke) {
        (true, true) => None,
        (true, false) => Some(Some(ROW_STOP_OPEN)),
        (false, true) => Some(Some(ROW_STOP_CLOSED)),
        (false, false) => Some(None),
    }
}

/// The direct solve's first guess on the known layout into `lambda` (the same impulses,
/// bit for bit, as `solve_direct` on `row_sets`), and the rows it solved on. `None`
/// (lambda untouched) where both stops are live or the guess fails: then the general
/// solve decides. For a step below the limit without stabilizer friction (`LOCKED` as
/// `contact::solve`: no stop is live).
#[inline(always)]
pub(super) fn first_guess<const LOCKED: bool>(
    d: &Derived,
    p: &Params,
    mid: &Midpoint,
    v_free: &Vector3<f64>,
    h: f64,
    lambda: &mut [f64; N_CONTACTS],
) -> Option<LiveRows> {
    match live_stop::<LOCKED>(d, p, mid)? {
        None => first_guess_on::<LOCKED, NO_STOP>(d, p, mid, v_free, h, lambda),
        Some(ROW_STOP_OPEN) => {
            first_guess_on::<LOCKED, ROW_STOP_OPEN>(d, p, mid, v_free, h, lambda)
        }
        Some(_) => first_guess_on::<LOCKED, ROW_STOP_CLOSED>(d, p, mid, v_free, h, lambda),
    }
}

/// [`first_guess`] with the live stop `STOP` (`NO_STOP`: none) known at compile time:
/// its row's index into `W`, `G`, `lambda` and (in [`end_rate`]) `M^-1 W` a constant.
#[inline(always)]
fn first_guess_on<const LOCKED: bool, const STOP: usize>(
    d: &Derived,
    p: &Params,
    mid: &Midpoint,
    v_free: &Vector3<f64>,
    h: f64,
    lambda: &mut [f64; N_CONTACTS],
) -> Option<LiveRows> {
    let m = &d.model;
    let law = &mid.law;
    let (lo, hi) = (
        [0.0; 2],
        [h * law.wob_contact_bound, h * law.tob_cutting_bound],
    );
    // Arrays written out, not `array::map` (which did not inline: a call per array).
    let b = |i| row_rate::<LOCKED>(&m.directions, i, v_free);
    let rate = |i| previous_rate(d, i, mid);
    let [wf, bt] = BIT_ROWS;
    let tol = p.solver.tolerance;
    let (stop, placed) = if STOP == NO_STOP {
        let placed = Layout::new(&d.solver, BIT_ROWS, lo, hi, law.beta, [b(wf), b(bt)])
            .solve_first_guess_placing(lambda, tol, &[rate(wf), rate(bt)]);
        (None, placed)
    } else {
        let rows = [wf, bt, STOP];
        let (lo, hi) = ([0.0; 3], [hi[0], hi[1], f64::INFINITY]);
        let placed = Layout::new(&d.solver, rows, lo, hi, law.beta, [b(wf), b(bt), b(STOP)])
            .solve_first_guess_placing(lambda, tol, &[rate(wf), rate(bt), rate(STOP)]);
        (Some(STOP), placed)
    };
    placed.map(|placed| LiveRows { stop, placed })
}

/// [`first_guess`], true if it held.
#[cfg(test)]
pub(super) fn solve_first_guess(
    d: &Derived,
    p: &Params,
    mid: &Midpoint,
    v_free: &Vector3<f64>,
    h: f64,
    lambda: &mut [f64; N_CONTACTS],
) -> bool {
    first_guess::<false>(d, p, mid, v_free, h, lambda).is_some()
}

/// Component `k` of `v_free + mass_inv_w * lambda` where only the rows `live` carry
/// impulse (every other row `+0.0`, as the first guess leaves them): the same value, bit
/// for bit, from the live rows' products alone. The full product adds the other rows'
/// `column * 0` terms (zeros: the columns are finite), which leave a nonzero partial sum
/// exactly as it is and a zero one a zero; so where the live rows' sum is not zero it is
/// the full one, and where it is zero (its sign may differ) the full sum is a zero too:
/// `+0.0` where `plus_zero` says so (some other row's term is `+0.0`), else the full sum
/// decides.
#[inline(always)]
fn end_rate(
    v_free: &Vector3<f64>,
    mass_inv_w: &SMatrix<f64, 3, N_CONTACTS>,
    lambda: &[f64; N_CONTACTS],
    live: LiveRows,
    plus_zero: &[bool; 3],
    k: usize,
) -> f64 {
    // nalgebra's order: the first column's term, then each next one added to it.
    let mut sum = mass_inv_w[(k, ROW_WEARFLAT)] * lambda[ROW_WEARFLAT];
    sum += mass_inv_w[(k, ROW_BIT_TORQUE)] * lambda[ROW_BIT_TORQUE];
    if let Some(stop) = live.stop {
        sum += mass_inv_w[(k, stop)] * lambda[stop];
    }
    if sum != 0.0 {
        return v_free[k] + sum;
    }
    if plus_zero[k] {
        return v_free[k] + 0.0;
    }
    let mut sum = mass_inv_w[(k, 0)] * lambda[0];
    for (j, l) in lambda.iter().enumerate().skip(1) {
        sum += mass_inv_w[(k, j)] * l;
    }
    v_free[k] + sum
}

/// `v_free + mass_inv_w * lambda`, bit for bit, where only the rows `live` carry impulse
/// ([`end_rate`] of each component; `plus_zero` as
/// [`crate::sim::unit_rows::UnitRows::plus_zero_change`] says of `mass_inv_w`).
#[inline(always)]
pub(super) fn end_velocity(
    v_free: &Vector3<f64>,
    mass_inv_w: &SMatrix<f64, 3, N_CONTACTS>,
    lambda: &[f64; N_CONTACTS],
    live: LiveRows,
    plus_zero: &[bool; 3],
) -> Vector3<f64> {
    Vector3::new(
        end_rate(v_free, mass_inv_w, lambda, live, plus_zero, 0),
        end_rate(v_free, mass_inv_w, lambda, live, plus_zero, 1),
        end_rate(v_free, mass_inv_w, lambda, live, plus_zero, 2),
    )
}

/// The general path's first attempt (`solve_general`) where the bit body cannot touch
/// (`far`), without stabilizer friction, and the first guess holds: the same `Solved`,
/// bit for bit, unless the solved motion would carry the next midpoint past the limit
/// (the caller checks, and the general path's next attempt takes over). `None` where the
/// guess fails. A component of the end velocity a sticking row holds at zero is not
/// formed.
///
/// `LOCKED` (the locked step, `contact::solve`): no stop is live, and the contraction's
/// row of `M^-1 W` is zero, so its end rate is `v_free_c + (zeros) = +0.0` wherever the
/// bit's two impulses are finite, and is `+0.0` as the literal. Where one is not, the
/// step fails in both instances, on the end positions of the bit's coordinates: its
/// row of `M^-1 W` is `(-m_UU, +-0.0)` on the bit's rows, which carries a non-finite
/// impulse (times `+-0.0` a NaN) into `U_b'` unless the wear flat is held; a held row's
/// impulse is strictly inside an interval, so finite, and then a non-finite torque
/// impulse is not (not stuck), and `Phi_b'` carries it through `-m_PhiPhi`.
#[inline(always)]
pub(super) fn solve<const LOCKED: bool>(
    d: &Derived,
    p: &Params,
    mid: &Midpoint,
    v_free: &Vector3<f64>,
    h: f64,
) -> Option<Solved> {
    match live_stop::<LOCKED>(d, p, mid)? {
        None => solve_on::<LOCKED, NO_STOP>(d, p, mid, v_free, h),
        Some(ROW_STOP_OPEN) => solve_on::<LOCKED, ROW_STOP_OPEN>(d, p, mid, v_free, h),
        Some(_) => solve_on::<LOCKED, ROW_STOP_CLOSED>(d, p, mid, v_free, h),
    }
}

/// [`solve`] with the live stop `STOP` known at compile time ([`first_guess_on`]).
#[inline(always)]
fn solve_on<const LOCKED: bool, const STOP: usize>(
    d: &Derived,
    p: &Params,
    mid: &Midpoint,
    v_free: &Vector3<f64>,
    h: f64,
) -> Option<Solved> {
    let mut lambda = [0.0; N_CONTACTS];
    let live = first_guess_on::<LOCKED, STOP>(d, p, mid, v_free, h, &mut lambda)?;
    let law = &mid.law;
    let held = match live.placed {
        // The bit's rows on their upper bounds, as `first_guess` forms them: the wear
        // flat's impulse is `h wob_contact_bound` itself and the torque's
        // `h tob_cutting_bound + beta Lambda_f`, `held_rows`' own upper bounds (the same
        // products and sum), so neither is strictly below it (finite: the guess checked);
        // only the live stop (every other row `+0.0`) may carry impulse.
        Placed::UpperBounds => HeldRows {
            stuck: false,
            gap_held: false,
            on_stop: live.stop.is_some_and(|stop| lambda[stop] > 0.0),
        },
        Placed::Other => held_rows(law, None, &lambda, h),
    };
    let plus_zero = &d.unit_rows.plus_zero_change;
    let rate = |k| end_rate(v_free, &d.mass_inv_w, &lambda, live, plus_zero, k);
    let v_end = Vector3::new(
        if held.gap_held { 0.0 } else { rate(BIT_AXIAL) },
        if held.stuck { 0.0 } else { rate(BIT_ANGLE) },
        if LOCKED || held.on_stop {
            0.0
        } else {
            rate(CONTRACTION)
        },
    );
    Some(Solved {
        body: None,
        stuck: held.stuck,
        lambda,
        report: SolveReport {
            sweeps: 0,
            converged: true,
        },
        v_end,
    })
}
