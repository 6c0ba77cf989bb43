//! The bottom-hole surface on one blade sector (`docs/model.md` 3): the regenerative delay
//! without a stored history. The rock depth `S(psi)` is kept at the nodes of a periodic
//! grid over `psi in [0, 2 pi / n)`; between nodes it is linear, so a helical (stationary)
//! surface is represented exactly.
//!
//! The blade cuts where it sweeps forward below the rock (`S := max(S, U_b)`), and the depth
//! of cut is read from the rock just *ahead* of the blade. The node the blade crossed last
//! has already been overwritten with the fresh cut, so its value before that cut is kept
//! beside it: reading in the cell the blade is in then interpolates the uncut rock exactly.
//! Memory is the node array, whatever the simulated duration.
//!
//! The surface also keeps a lower bound of every depth it holds ([`Surface::floor`]): rock
//! is only ever removed, so a bound stays valid, and each full pass of the blade over the
//! sector raises it to the least depth the pass saw. The time step uses it to prove in a few
//! operations that the bit cannot reach the depth-of-cut limit in a step.

use serde::{Deserialize, Serialize};

/// The rock surface under one blade sector.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Surface {
    /// Angular width of one cell, rad.
    cell: f64,
    /// Rock depth at each node, m (node `j` at `psi = j * cell`).
    depth: Vec<f64>,
    /// Absolute index (`floor(Phi_b / cell)`) of the node the blade overwrote last.
    front_node: i64,
    /// That node's depth before it was overwritten, m.
    front_uncut: f64,
    /// A lower bound of every depth held (nodes and `front_uncut`), m; `-inf` when unknown
    /// (not saved: rebuilt by the blade's next full pass).
    #[serde(skip, default = "unknown_floor")]
    floor: f64,
    /// The least depth seen by the blade's current pass (before or after its cut), m.
    #[serde(skip, default = "unknown_floor")]
    pass_least: f64,
    /// Absolute node whose visit completes the current pass (`i64::MIN`: none begun).
    #[serde(skip, default = "no_pass")]
    pass_end: i64,
}

fn unknown_floor() -> f64 {
    f64::NEG_INFINITY
}

fn no_pass() -> i64 {
    i64::MIN
}

/// Equal rock: the derived lower bound and the pass bookkeeping do not count.
impl PartialEq for Surface {
    fn eq(&self, other: &Self) -> bool {
        self.cell == other.cell
            && self.depth == other.depth
            && self.front_node == other.front_node
            && self.front_uncut == other.front_uncut
    }
}

/// `floor(x)` as an integer, without a libm call (exact for `|x| < 2^53`; NaN gives 0, as
/// `x.floor() as i64` does).
#[inline]
fn floor_index(x: f64) -> i64 {
    let m = x as i64;
    if (m as f64) > x {
        m - 1
    } else {
        m
    }
}

impl Surface {
    /// A surface of `cells` nodes over a sector of `sector` rad, initialised to the
    /// stationary helix of a bit at angle `phi_b` and depth `u_b` that cuts `depth_of_cut`
    /// per blade pass: the node a forward angle `delta` ahead of the blade was cut a sector
    /// turn earlier, at depth `u_b - depth_of_cut * (1 - delta / sector)`.
    pub fn stationary(cells: usize, sector: f64, phi_b: f64, u_b: f64, depth_of_cut: f64) -> Self {
        let cell = sector / cells as f64;
        let front_node = (phi_b / cell).floor() as i64;
        let mut depth = vec![0.0; cells];
        for k in 0..cells as i64 {
            // Node front_node - k lies k cells behind the blade (k = 0: the one just crossed).
            let behind = phi_b - (front_node - k) as f64 * cell;
            let ahead_fraction = 1.0 - behind / sector;
            let node = (front_node - k).rem_euclid(cells as i64) as usize;
            depth[node] = u_b - depth_of_cut * (1.0 - ahead_fraction);
        }
        let behind = phi_b - front_node as f64 * cell;
        let mut surface = Surface {
            cell,
            depth,
            front_node,
            front_uncut: u_b - depth_of_cut - depth_of_cut * behind / sector,
            floor: unknown_floor(),
            pass_least: unknown_floor(),
            pass_end: no_pass(),
        };
        surface.refresh_floor();
        surface
    }

    /// Sets [`Surface::floor`] to the least depth held (after a restore, say).
    pub fn refresh_floor(&mut self) {
        self.floor = self.depth.iter().fold(self.front_uncut, |m, &x| m.min(x));
    }

    /// A lower bound of the rock depth anywhere on the surface, m: no value
    /// [`Surface::rock_ahead`] returns is less.
    #[inline]
    pub fn floor(&self) -> f64 {
        self.floor
    }

    /// Angular width of one cell, rad (checked when a saved state is restored).
    pub fn cell(&self) -> f64 {
        self.cell
    }

    /// Number of nodes.
    pub fn cells(&self) -> usize {
        self.depth.len()
    }

    /// Heap memory held, bytes.
    pub fn heap_bytes(&self) -> usize {
        self.depth.capacity() * std::mem::size_of::<f64>()
    }

    /// The node of absolute index `absolute` (a mask when the count is a power of two).
    #[inline]
    fn node(&self, absolute: i64) -> usize {
        let n = self.depth.len();
        if n.is_power_of_two() {
            // Two's complement: the low bits are the Euclidean remainder, negatives included.
            (absolute as usize) & (n - 1)
        } else {
            absolute.rem_euclid(n as i64) as usize
        }
    }

    /// Depth of the uncut rock just ahead of a blade at absolute angle `phi`, m.
    #[inline]
    pub fn rock_ahead(&self, phi: f64) -> f64 {
        let x = phi / self.cell;
        let m = floor_index(x);
        let frac = x - m as f64;
        let left = if m == self.front_node {
            self.front_uncut
        } else {
            self.depth[self.node(m)]
        };
        let right = self.depth[self.node(m + 1)];
        left + frac * (right - left)
    }

    /// Slope `dS/dpsi` of the uncut rock just ahead of a blade at absolute angle `phi`, m/rad:
    /// the derivative of [`Surface::rock_ahead`] in the cell the blade is in. The exact rate
    /// of the depth of cut is `d' = U_b' - slope Phi_b'`.
    #[inline]
    pub fn slope_ahead(&self, phi: f64) -> f64 {
        let m = floor_index(phi / self.cell);
        let left = if m == self.front_node {
            self.front_uncut
        } else {
            self.depth[self.node(m)]
        };
        (self.depth[self.node(m + 1)] - left) / self.cell
    }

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

    /// Moves the blade from `(phi0, u0)` to `(phi1, u1)`, both linear in between, cutting
    /// the rock it sweeps forward below. Backward motion cuts nothing.
    pub fn sweep(&mut self, phi0: f64, u0: f64, phi1: f64, u1: f64) {
        if phi1 <= phi0 {
            return;
        }
        let first = floor_index(phi0 / self.cell) + 1;
        let last = floor_index(phi1 / self.cell);
        if last < first {
            return;
        }
        // More than one sector in one step: only the last pass over each node counts.
        let cells = self.depth.len() as i64;
        let first = first.max(last - cells + 1);
        let blade = Blade {
            cell: self.cell,
            phi0,
            u0,
            slope: (u1 - u0) / (phi1 - phi0),
        };
        // Each node is crossed once: the last one's depth before the cut is the current one.
        self.front_node = last;
        self.front_uncut = self.depth[self.node(last)];
        // The depth before the cut is the lesser. Once a pass has visited every node, its
        // least depth bounds them all; the visit that completes it comes at most once here.
        let completing = first.max(self.pass_end);
        if completing <= last {
            let least = self.cut(first, completing, &blade, self.pass_least);
            self.floor = self.floor.max(least);
            self.pass_end = completing + cells;
            self.pass_least = f64::INFINITY;
            if completing < last {
                self.pass_least = self.cut(completing + 1, last, &blade, f64::INFINITY);
            }
        } else {
            self.pass_least = self.cut(first, last, &blade, self.pass_least);
        }
    }

    /// Cuts the nodes of absolute indices `first..=last` (at most one full sector) and
    /// returns `least` lowered to the least depth they held before the cut.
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

/// Node indices below which `(m cell) / cell` lies within a quarter cell of `m`, whatever
/// the cell: the node reads of [`Surface::reach_ahead`] are exact (2^50, some 4e11 rad at
/// 4096 cells per quarter turn).
const EXACT_NODE_READ: u64 = 1 << 50;

/// The blade's depth along one sweep, linear in its angle.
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
    /// The blade's depth at node `index` (an integer), m.
    #[inline(always)]
    fn depth_at(&self, index: f64) -> f64 {
        self.u0 + (index * self.cell - self.phi0) * self.slope
    }
}

/// `x.min(least)` for a `least` that is not NaN (one instruction, not `f64::min`'s NaN
/// test): a NaN `x` is skipped, as by `f64::min`.
#[inline(always)]
fn lesser(x: f64, least: f64) -> f64 {
    if x < least {
        x
    } else {
        least
    }
}

/// Cuts consecutive `nodes` (the first of absolute index `index`) and lowers `least` to
/// the least depth they held before the cut. The least is taken in four interleaved lanes,
/// which vectorizes; it is the same value in any order (NaN is skipped either way; of a
/// `+0`/`-0` tie either may come out, as of `f64::min` itself, and the floor it makes only
/// enters comparisons).
#[inline(always)]
fn cut_nodes(nodes: &mut [f64], mut index: f64, blade: &Blade, least: f64) -> f64 {
    const LANES: usize = 4;
    let mut chunks = nodes.chunks_exact_mut(LANES);
    let mut least = least;
    if chunks.len() > 0 {
        let mut lanes = [f64::INFINITY; LANES];
        for chunk in &mut chunks {
            for k in 0..LANES {
                let before = chunk[k];
                let u = blade.depth_at(index + k as f64);
                chunk[k] = if u > before { u } else { before };
                lanes[k] = lesser(before, lanes[k]);
            }
            index += LANES as f64;
        }
        least = lanes.iter().fold(least, |least, &lane| lesser(lane, least));
    }
    for node in chunks.into_remainder() {
        let before = *node;
        let u = blade.depth_at(index);
        *node = if u > before { u } else { before };
        least = lesser(before, least);
        index += 1.0;
    }
    least
}

#[cfg(test)]
mod reference;
#[cfg(test)]
mod tests;
