//! The surface's plain per-node algorithms (test only): `rock_ahead` and `slope_ahead` with
//! two independent node indices, the body's envelope as a plain minimum over the nodes
//! ahead, one node index and all the pass bookkeeping per node cut. The tests run them
//! beside the fast ones on random motions (the same bits for the rock and the sweep; the
//! envelope, folded backward in the fast one, to round-off).

use super::{floor_index, Surface};

/// Depth of the uncut rock just ahead of a blade at absolute angle `phi`, m.
pub(super) fn rock_ahead(s: &Surface, phi: f64) -> f64 {
    let x = phi / s.cell;
    let m = floor_index(x);
    let frac = x - m as f64;
    let left = if m == s.front_node {
        s.front_uncut
    } else {
        s.depth[s.node(m)]
    };
    let right = s.depth[s.node(m + 1)];
    left + frac * (right - left)
}

/// Slope of the uncut rock just ahead of a blade at absolute angle `phi`, m/rad.
pub(super) fn slope_ahead(s: &Surface, phi: f64) -> f64 {
    let m = floor_index(phi / s.cell);
    let left = if m == s.front_node {
        s.front_uncut
    } else {
        s.depth[s.node(m)]
    };
    (s.depth[s.node(m + 1)] - left) / s.cell
}

/// The uncut rock at absolute node `m` (the front node's value before its cut).
fn uncut_at_node(s: &Surface, m: i64) -> f64 {
    if m == s.front_node {
        s.front_uncut
    } else {
        s.depth[s.node(m)]
    }
}

/// The least of `S(psi + x) + ramp x` over the nodes of the sector ahead of `psi`
/// (`x > 0`), from `here` = `S(psi)`.
fn least_ahead(s: &Surface, psi: f64, here: f64, ramp: f64) -> f64 {
    let mut best = here;
    let first = floor_index(psi / s.cell) + 1;
    for m in first..first + s.depth.len() as i64 {
        let x = m as f64 * s.cell - psi;
        if x > 0.0 {
            best = best.min(uncut_at_node(s, m) + ramp * x);
        }
    }
    best
}

/// The body's envelope `E(psi) = min over x >= 0 of S(psi + x) + ramp x`, by the plain
/// minimum over the point itself and every node of the sector ahead.
pub(super) fn body_rock(s: &Surface, psi: f64, ramp: f64) -> f64 {
    least_ahead(s, psi, rock_ahead(s, psi), ramp)
}

/// The least secant slope and the largest rise of the envelope over `0 < x <= travel`
/// ahead of `psi`, from the envelope at every node of the reach (read at the node) and its
/// end.
pub(super) fn body_reach(s: &Surface, psi: f64, travel: f64, ramp: f64) -> (f64, f64) {
    let start = body_rock(s, psi, ramp);
    let end = psi + travel;
    let change = body_rock(s, end, ramp) - start;
    let (mut least, mut rise) = (change / travel, -change);
    let first = floor_index(psi / s.cell) + 1;
    let last = floor_index(end / s.cell).min(first + s.depth.len() as i64);
    for m in first..=last {
        let at = m as f64 * s.cell;
        let x = at - psi;
        if x > 0.0 && x <= travel {
            let change = least_ahead(s, at, uncut_at_node(s, m), ramp) - start;
            if x >= s.cell / 1024.0 {
                least = least.min(change / x);
            }
            rise = rise.max(-change);
        }
    }
    (least, rise)
}

/// Moves the blade from `(phi0, u0)` to `(phi1, u1)`, cutting node by node.
pub(super) fn sweep(s: &mut Surface, phi0: f64, u0: f64, phi1: f64, u1: f64) {
    // A sweep that does not start where the last one ended begins a new pass.
    if phi0 != s.swept_to.0 {
        s.pass_end = i64::MIN;
    }
    if phi1 <= phi0 {
        s.swept_to = (phi1, floor_index(phi1 / s.cell));
        return;
    }
    let first = floor_index(phi0 / s.cell) + 1;
    let last = floor_index(phi1 / s.cell);
    s.swept_to = (phi1, last);
    if last < first {
        return;
    }
    let whole_sector = last - s.depth.len() as i64 + 1;
    let slope = (u1 - u0) / (phi1 - phi0);
    // The front's depth before its cut (no node is cut twice in a sweep).
    let front_before = s.depth[s.node(last)];
    if first < whole_sector {
        // More than one sector: each node cut once by its last pass, then the pass ends
        // at the front, the least of all the nodes left (and the front's depth before its
        // cut) the floor.
        let mut least = f64::INFINITY;
        for m in whole_sector..=last {
            let u = u0 + (m as f64 * s.cell - phi0) * slope;
            let j = s.node(m);
            if u > s.depth[j] {
                s.depth[j] = u;
            }
            least = least.min(s.depth[j]);
        }
        s.front_node = last;
        s.front_uncut = front_before;
        s.floor = s.floor.max(least.min(front_before));
        s.pass_least = f64::INFINITY;
        s.pass_end = last + s.depth.len() as i64;
        return;
    }
    if s.pass_end == i64::MIN {
        // No pass begun: this sweep begins one, which a whole sector on completes.
        s.pass_end = first + s.depth.len() as i64;
        s.pass_least = f64::INFINITY;
    }
    for m in first..=last {
        let u = u0 + (m as f64 * s.cell - phi0) * slope;
        let j = s.node(m);
        let before = s.depth[j];
        if m == last {
            s.front_node = m;
            s.front_uncut = before;
        }
        if u > before {
            s.depth[j] = u;
        }
        s.pass_least = s.pass_least.min(s.depth[j]);
        if m >= s.pass_end {
            s.floor = s.floor.max(s.pass_least.min(front_before));
            s.pass_least = f64::INFINITY;
            s.pass_end = m + s.depth.len() as i64;
        }
    }
}
