//! [`Surface::reach_ahead`]: the least secant slope and the largest rise of the rock over
//! the blade's reach in a step, read over the nodes of the stretch in one run.

use super::{floor_index, greater, lesser, Surface};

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
        let run = Run {
            cell: self.cell,
            phi,
            start,
        };
        // The left end of the cell before node `lo`, as `rock_ahead` reads it.
        let mut left_below = if lo - 1 == self.front_node {
            self.front_uncut
        } else {
            self.depth[self.node(lo - 1)]
        };
        let count = (hi - lo) as usize + 1;
        let first = self.node(lo);
        let mut index = lo as f64;
        if !(lo..=hi).contains(&self.front_node) && count < self.depth.len() - first {
            // The common run: the nodes `lo..=hi + 1` in one slice, none of them the front.
            for pair in self.depth[first..=first + count].windows(2) {
                let (here, above) = (pair[0], pair[1]);
                let (secant, change) = run.at(index, left_below, here, here, above);
                least = lesser(secant, least);
                rise = greater(-change, rise);
                left_below = here;
                index += 1.0;
            }
            return (least, rise);
        }
        // Across the array's end or over the front (after backward turning): the depths
        // around node `m` roll along.
        let cells = self.depth.len();
        let mut next_node = self.node(lo + 1);
        let mut here = self.depth[first];
        for m in lo..=hi {
            let above = self.depth[next_node];
            next_node = if next_node + 1 == cells {
                0
            } else {
                next_node + 1
            };
            let left_here = if m == self.front_node {
                self.front_uncut
            } else {
                here
            };
            let (secant, change) = run.at(index, left_below, left_here, here, above);
            least = lesser(secant, least);
            rise = greater(-change, rise);
            (here, left_below) = (above, left_here);
            index += 1.0;
        }
        (least, rise)
    }
}

/// The fixed terms of one [`Surface::reach_ahead`] fold.
struct Run {
    /// Angular width of one cell, rad.
    cell: f64,
    /// The blade's angle, rad.
    phi: f64,
    /// The rock's depth there, `S(phi)`, m.
    start: f64,
}

impl Run {
    /// At node `index` (an integer below [`EXACT_NODE_READ`]): the secant from the blade and
    /// the change `S(index cell) - S(phi)` (m), the rock read exactly as `rock_ahead(index
    /// cell)` reads it, from the depths around the node: `left_below` and `left_here`, the
    /// left ends of the cells before and after it as `rock_ahead` takes them (`front_uncut`
    /// at the front), `here` and `above` the node's and the next one's depths. `(index cell)
    /// / cell` lies in cell `index` or, rounded below `index`, in cell `index - 1`.
    #[inline(always)]
    fn at(&self, index: f64, left_below: f64, left_here: f64, here: f64, above: f64) -> (f64, f64) {
        let at = index * self.cell;
        let x = at / self.cell;
        let (left, right, base) = if x < index {
            (left_below, here, index - 1.0)
        } else {
            (left_here, above, index)
        };
        let change = left + (x - base) * (right - left) - self.start;
        (change / (at - self.phi), change)
    }
}
