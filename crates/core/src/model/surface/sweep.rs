//! [`Surface::sweep`]: the blade's cut over the nodes it crosses in a step, as contiguous
//! slices of the node array (split at its end), and the floor's pass bookkeeping once a sweep.

use super::{floor_index, lesser, Surface};

impl Surface {
    /// Moves the blade from `(phi0, u0)` to `(phi1, u1)`, both linear in between, cutting
    /// the rock it sweeps forward below. Backward motion cuts nothing. Inlined into the
    /// step: a call there costs more than the sweep's own setup (the caller's live
    /// floating-point values saved around it), its rare paths stay out of line. Always
    /// inlined: the step's two instances (`sim/step/mod.rs`) both call it, and the inliner
    /// then left it a call.
    #[inline(always)]
    pub fn sweep(&mut self, phi0: f64, u0: f64, phi1: f64, u1: f64) {
        if phi1 <= phi0 {
            // Backward: nothing cut, but the next sweep starts here.
            if phi0 != self.swept_to.0 {
                self.pass_end = i64::MIN;
            }
            self.swept_to = (phi1, floor_index(phi1 / self.cell));
            return;
        }
        // A step's sweep starts where the last one ended: its cell is known. One that starts
        // elsewhere (a state set from outside) skipped the nodes between: the current pass
        // would miss them, so a new one begins.
        let (swept_to, swept_index) = self.swept_to;
        let start_index = if phi0 == swept_to {
            swept_index
        } else {
            self.pass_end = i64::MIN;
            floor_index(phi0 / self.cell)
        };
        let first = start_index + 1;
        let last = floor_index(phi1 / self.cell);
        self.swept_to = (phi1, last);
        if last < first {
            return;
        }
        let blade = Blade {
            cell: self.cell,
            phi0,
            u0,
            slope: (u1 - u0) / (phi1 - phi0),
        };
        // More than one sector in one step (a long step at a high speed): only the last
        // pass over each node counts.
        let whole_sector = last - self.depth.len() as i64 + 1;
        if first < whole_sector {
            self.sweep_past_a_sector(whole_sector, last, blade);
            return;
        }
        // Each node is crossed once: the last one's depth before the cut is the current one.
        // Once a pass has visited every node, the least depth it left bounds them all (rock
        // is only removed); the visit that completes it comes at most once here.
        self.front_node = last;
        if self.pass_end == i64::MIN {
            // No pass begun (a fresh or restored surface): this sweep begins one, which the
            // visit a whole sector on completes. (Taking `first` itself for that visit made
            // the floor one node's depth, above the others'.)
            self.pass_end = first + self.depth.len() as i64;
            self.pass_least = f64::INFINITY;
        }
        let start = self.node(first);
        let count = (last - first + 1) as usize;
        // (`first <= last`: the visit completing the pass, `first.max(pass_end)`, is past
        // `last` exactly when `pass_end` is.)
        if self.pass_end > last {
            // (From the tail at `start < n`: `get_mut(start..start + count)` also tests the
            // sum for overflow.)
            if let Some(nodes) = self.depth[start..].get_mut(..count) {
                // The common sweep: inside the current pass and short of the array's end.
                self.front_uncut = nodes[count - 1];
                self.pass_least = cut_nodes(nodes, first as f64, &blade, self.pass_least);
                return;
            }
        }
        self.front_uncut = self.depth[self.node(last)];
        self.sweep_across(first, last, first.max(self.pass_end), blade);
    }

    /// A sweep over more than one sector: `first..=last` is every node of the array once,
    /// cut by its last pass. The pass bookkeeping cannot go on across it (the nodes the
    /// step passed twice were not visited in the current pass's order, so the pass's least
    /// would miss some), so the pass ends here: every node was just cut, and the least depth
    /// they were left at, with the front's depth before its cut (which the rock ahead
    /// reads), bounds every depth; the next pass starts after `last`.
    #[cold]
    #[inline(never)]
    fn sweep_past_a_sector(&mut self, first: i64, last: i64, blade: Blade) {
        self.front_node = last;
        self.front_uncut = self.depth[self.node(last)];
        let least = self.cut(first, last, &blade, f64::INFINITY);
        self.floor = self.floor.max(lesser(self.front_uncut, least));
        self.pass_end = last + self.depth.len() as i64;
        self.pass_least = f64::INFINITY;
    }

    /// The rest of [`Surface::sweep`]: nodes `first..=last` across the array's end or the
    /// visit `completing` the current pass (a few sweeps a pass).
    #[inline(never)]
    fn sweep_across(&mut self, first: i64, last: i64, completing: i64, blade: Blade) {
        if completing <= last {
            let least = self.cut(first, completing, &blade, self.pass_least);
            // The pass's least bounds every depth it left, and each later depth before a
            // cut; the front's depth before this sweep's cut (`front_uncut`) is of neither.
            self.floor = self.floor.max(lesser(self.front_uncut, least));
            self.pass_end = completing + self.depth.len() as i64;
            self.pass_least = f64::INFINITY;
            if completing < last {
                self.pass_least = self.cut(completing + 1, last, &blade, f64::INFINITY);
            }
        } else {
            self.pass_least = self.cut(first, last, &blade, self.pass_least);
        }
    }

    /// Cuts the nodes of absolute indices `first..=last` (at most one full sector) and
    /// returns `least` lowered to the least depth they hold after the cut.
    #[inline]
    fn cut(&mut self, first: i64, last: i64, blade: &Blade, least: f64) -> f64 {
        let start = self.node(first);
        let count = (last - first + 1) as usize;
        let (wrapped, ahead) = self.depth.split_at_mut(start);
        let in_ahead = count.min(ahead.len());
        let index = first as f64;
        let (ahead, wrapped) = (&mut ahead[..in_ahead], &mut wrapped[..count - in_ahead]);
        let least = cut_nodes(ahead, index, blade, least);
        if wrapped.is_empty() {
            return least;
        }
        cut_nodes(wrapped, index + in_ahead as f64, blade, least)
    }
}

/// The blade's depth along one sweep, linear in its angle.
#[derive(Clone, Copy)]
struct Blade {
    /// Angular width of one cell, rad.
    cell: f64,
    /// Angle at the start of the sweep, rad.
    phi0: f64,
    /// Depth at the start of the sweep, m.
    u0: f64,
    /// Depth per angle, m/rad.
    slope: f64,
}

impl Blade {
    /// The blade's depth at node `index` (an integer), m: `u0 + (m cell - phi0) slope`, the
    /// per-node reference's arithmetic.
    #[inline(always)]
    fn depth_at(&self, index: f64) -> f64 {
        self.u0 + (index * self.cell - self.phi0) * self.slope
    }
}

/// Cuts consecutive `nodes` (the first of absolute index `index`) and lowers `least` to
/// the least depth they hold after the cut. The index counts up in `f64`, equal to each
/// node's `m as f64` (integers below 2^53, as `floor_index` assumes), in four lanes of
/// their own over long runs. The least is taken in four interleaved lanes there, which
/// vectorizes; it is the same value in any order (NaN is skipped either way; of a `+0`/`-0`
/// tie either may come out, as of `f64::min` itself, and the floor it makes only enters
/// comparisons). Runs of fewer than two chunks go node by node: the lanes' setup and fold
/// cost more than they save there (a step at 1e-4 s crosses a few nodes).
#[inline(always)]
fn cut_nodes(nodes: &mut [f64], mut index: f64, blade: &Blade, least: f64) -> f64 {
    const LANES: usize = 4;
    let mut least = least;
    let mut rest = nodes;
    if rest.len() >= 2 * LANES {
        let mut chunks = rest.chunks_exact_mut(LANES);
        let mut lanes = [f64::INFINITY; LANES];
        let mut indices = [index, index + 1.0, index + 2.0, index + 3.0];
        for chunk in &mut chunks {
            for k in 0..LANES {
                let before = chunk[k];
                let u = blade.depth_at(indices[k]);
                let after = if u > before { u } else { before };
                chunk[k] = after;
                lanes[k] = lesser(after, lanes[k]);
                indices[k] += LANES as f64;
            }
        }
        least = lanes.iter().fold(least, |least, &lane| lesser(lane, least));
        index = indices[0];
        rest = chunks.into_remainder();
    }
    for node in rest {
        let before = *node;
        let u = blade.depth_at(index);
        let after = if u > before { u } else { before };
        *node = after;
        least = lesser(after, least);
        index += 1.0;
    }
    least
}
