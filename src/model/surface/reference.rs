//! The surface's plain per-node algorithms, as they were before the sweep and the reach
//! were rewritten over contiguous slices (test only): `rock_ahead` and `slope_ahead` with
//! two independent node indices, one `rock_ahead` per node the reach reads, one node index
//! and all the pass bookkeeping per node cut. The tests run them beside the fast ones on
//! random motions and require the same bits.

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

/// The least secant slope and largest rise over `0 < x <= travel` ahead of `phi`.
pub(super) fn reach_ahead(s: &Surface, phi: f64, travel: f64) -> (f64, f64) {
    let start = rock_ahead(s, phi);
    let end = phi + travel;
    let change = rock_ahead(s, end) - start;
    let (mut least, mut rise) = (change / travel, -change);
    let first = floor_index(phi / s.cell) + 1;
    let last = floor_index(end / s.cell).min(first + s.depth.len() as i64);
    for m in first..=last {
        let x = m as f64 * s.cell - phi;
        if x > 0.0 && x <= travel {
            let change = rock_ahead(s, m as f64 * s.cell) - start;
            least = least.min(change / x);
            rise = rise.max(-change);
        }
    }
    (least, rise)
}

/// Moves the blade from `(phi0, u0)` to `(phi1, u1)`, cutting node by node.
pub(super) fn sweep(s: &mut Surface, phi0: f64, u0: f64, phi1: f64, u1: f64) {
    if phi1 <= phi0 {
        return;
    }
    let first = floor_index(phi0 / s.cell) + 1;
    let last = floor_index(phi1 / s.cell);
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
