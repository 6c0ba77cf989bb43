//! [`Surface::reach_ahead`]: the least secant slope and the largest rise of the rock over
//! the blade's reach in a step, read over the nodes of the stretch in one run.

use super::{floor_index, Surface};

/// Node indices below which `(m cell) / cell` lies within a quarter cell of `m`, whatever
/// the cell: the node reads of [`Surface::reach_ahead`] are exact (2^50, some 4e11 rad at
/// 4096 cells per quarter turn).
const EXACT_NODE_READ: u64 = 1 << 50;

impl Surface {
    /// Over `0 < x <= travel` ahead of a blade at `phi` (`travel > 0`): the least secant
    /// slope `min (S(phi + x) - S(phi)) / x`, m/rad (the rock over that stretch lies nowhere
    /// above the line through `S(phi)` of that slope), and the largest rise
    /// `max (S(phi) - S(phi + x))`, m. The surface is linear between nodes, so the nodes in
    /// the stretch and its end are the only candidates.
    pub fn reach_ahead(&self, phi: f64, travel: f64) -> (f64, f64) {
        let start = self.rock_ahead(phi);
        let end = phi + travel;
        let change = self.rock_ahead(end) - start;
        let (mut least, mut rise) = (change / travel, -change);
        let first = floor_index(phi / self.cell) + 1;
        let last = floor_index(end / self.cell).min(first + self.depth.len() as i64);
        // A node's offset `m cell - phi` never decreases with `m` (rounding is monotone), so
        // the nodes within `0 < x <= travel` are one run; in reach of simulated angles it is
        // `first..=last` less at most one node at either end (checked: else the plain loop).
        let offset = |m: i64| m as f64 * self.cell - phi;
        let lo = if offset(first) > 0.0 {
            first
        } else {
            first + 1
        };
        let hi = if offset(last) <= travel {
            last
        } else {
            last - 1
        };
        if lo > hi {
            return (least, rise);
        }
        let run = offset(lo) > 0.0
            && offset(hi) <= travel
            && lo.unsigned_abs().max(hi.unsigned_abs()) < EXACT_NODE_READ
            && !least.is_nan()
            && !rise.is_nan();
        if run {
            return self.secants_over_run(lo, hi, phi, start, (least, rise));
        }
        for m in first..=last {
            let x = offset(m);
            if x > 0.0 && x <= travel {
                let change = self.rock_ahead(m as f64 * self.cell) - start;
                least = least.min(change / x);
                rise = rise.max(-change);
            }
        }
        (least, rise)
    }

    /// [`Surface::reach_ahead`]'s fold over the nodes `lo..=hi` (all within its stretch, of
    /// indices below [`EXACT_NODE_READ`]), from `start = S(phi)` and the answers so far (not
    /// NaN): the same arithmetic node by node, without a `rock_ahead` call a node.
    #[inline]
    fn secants_over_run(
        &self,
        lo: i64,
        hi: i64,
        phi: f64,
        start: f64,
        (mut least, mut rise): (f64, f64),
    ) -> (f64, f64) {
        // `rock_ahead(m cell)` reads in cell `m` or, where `(m cell) / cell` rounds below `m`,
        // in cell `m - 1` (never further below `EXACT_NODE_READ`); the depths around node `m`
        // roll along, one load a node.
        let cells = self.depth.len();
        let mut next_node = self.node(lo + 1);
        let mut here = self.depth[self.node(lo)];
        // The left end of the cell before node `m`, as `rock_ahead` reads it.
        let mut left_below = if lo - 1 == self.front_node {
            self.front_uncut
        } else {
            self.depth[self.node(lo - 1)]
        };
        let front = self.front_node - lo;
        let mut index = lo as f64;
        for k in 0..=(hi - lo) {
            let above = self.depth[next_node];
            next_node = if next_node + 1 == cells {
                0
            } else {
                next_node + 1
            };
            let left_here = if k == front { self.front_uncut } else { here };
            let at = index * self.cell;
            let x = at / self.cell;
            let (left, right, base) = if x < index {
                (left_below, here, index - 1.0)
            } else {
                (left_here, above, index)
            };
            let change = left + (x - base) * (right - left) - start;
            // `f64::min` and `max` as selects: the same value, neither side being NaN (a NaN
            // secant is skipped by both).
            let secant = change / (at - phi);
            least = if secant < least { secant } else { least };
            rise = if -change > rise { -change } else { rise };
            (here, left_below) = (above, left_here);
            index += 1.0;
        }
        (least, rise)
    }
}
