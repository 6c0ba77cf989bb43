//! The body row's slope (docs/model.md 11): the secant of the envelope over the blade's
//! travel from this midpoint to the next, `tau = h w'`, which only the step's solution
//! gives. The oracle solves for the consistent travel, `tau = h w'(s(tau))`: by fixed-point
//! iteration and, where that oscillates (a rough rock at a landing), by bisection. `s(tau)`
//! does not increase with `tau` and `w'` does not decrease with `s`, so
//! `h w'(s(tau)) - tau` has one root.

use super::law::Law;
use super::solve::{self, Mode, Rows, Solution};
use super::surface::Surface;

/// The solution, and whether its slope is that of its own travel.
pub fn solve(
    surface: &Surface,
    law: &Law,
    rows: &mut Rows,
    psim: f64,
    w_start: f64,
    warm: Option<Mode>,
) -> (Solution, bool) {
    let h = law.step;
    let ramp = law.ramp;
    let solve_at = |rows: &mut Rows, tau: f64| {
        rows.s = surface.body_slope(psim, tau, ramp);
        solved(rows, warm)
    };
    let consistent = |rows: &Rows, s: &Solution| {
        let s1 = surface.body_slope(psim, h * s.w, ramp);
        // Settled when the slopes' difference moves the predicted gap by at most 1e-14 m
        // (a secant over a tiny travel is only that exact), or the body stays clear.
        ((s1 - rows.s) * h * s.w).abs() <= 1e-14
            || (s1 - rows.s).abs() <= 1e-9 * (rows.s.abs() + ramp)
            || (s.nb == 0.0 && rows.gq - s.u + s1 * s.w >= 0.0)
    };
    // Far from the limit no slope (at least -r forward) makes the body row active: the
    // rows only slow the bit's descent, and the friction speeds its turning by at most
    // beta Wbar_f / b.
    let reach = rows.vu.max(0.0) + ramp * (rows.vw.abs() + law.beta * (rows.wc + rows.wf) / rows.b);
    if rows.gq > 2.0 * reach {
        rows.s = -ramp;
        let s = solved(rows, warm);
        if s.w >= 0.0 {
            return (s, true);
        }
    }
    let mut tau = h * w_start;
    let mut last = None;
    for _ in 0..6 {
        let s = solve_at(rows, tau);
        if consistent(rows, &s) {
            return (s, true);
        }
        tau = h * s.w;
        last = Some(s);
    }
    let top = solve_at(rows, 0.0);
    let (mut lo, mut hi) = (0.0, h * top.w);
    if hi <= 0.0 {
        return (last.unwrap(), false); // backward: the fixed point's last word
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if h * solve_at(rows, mid).w > mid {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let s = solve_at(rows, hi);
    let settled = consistent(rows, &s) || (h * s.w - hi).abs() <= 1e-12 * hi;
    (s, settled)
}

fn solved(rows: &Rows, warm: Option<Mode>) -> Solution {
    solve::solve(rows, warm).unwrap_or_else(|| panic!("no solution of {rows:?}"))
}
