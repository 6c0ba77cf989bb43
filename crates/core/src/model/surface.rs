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
//! sector raises it to the least depth the pass left (after its cuts: the rock ahead of the
//! blade is one pass old, not two, so the bound sits about one pass's cut closer to the rock
//! the bit reads). The time step uses it to prove in a few operations that the bit cannot
//! reach the depth-of-cut limit in a step.
//!
//! The blade's cut is in `surface/sweep.rs`, the rock as the bit body meets it (through its
//! leading ramp) in `surface/body.rs`; both work over contiguous runs of nodes, and test-only per-node
//! references (`surface/reference.rs`) check them bit for bit.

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
    /// The least depth the blade's current pass has left (after its cuts), m.
    #[serde(skip, default = "unknown_floor")]
    pass_least: f64,
    /// Absolute node whose visit completes the current pass (`i64::MIN`: none begun).
    #[serde(skip, default = "no_pass")]
    pass_end: i64,
    /// The angle the last sweep ended at, rad, and `floor_index` of it in cells (NaN: none):
    /// the next sweep starts there. A memo of a function of the angle alone, so right
    /// whatever state is restored around it.
    #[serde(skip, default = "no_sweep")]
    swept_to: (f64, i64),
}

fn unknown_floor() -> f64 {
    f64::NEG_INFINITY
}

fn no_pass() -> i64 {
    i64::MIN
}

fn no_sweep() -> (f64, i64) {
    (f64::NAN, 0)
}

/// Equal rock: the derived lower bound, the pass bookkeeping and the last sweep's end do
/// not count.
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
            swept_to: no_sweep(),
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
        // (`n & (n - 1) == 0`, not `is_power_of_two`: that is a popcount, without the
        // instruction on the portable x86-64 target. No test of `n == 0`: an empty array
        // (never built, refused on restore) has no node either way, and its lookup panics
        // in the caller's indexing as `rem_euclid(0)` would.)
        if n & n.wrapping_sub(1) == 0 {
            // Two's complement: the low bits are the Euclidean remainder, negatives included.
            (absolute as usize) & (n - 1)
        } else {
            absolute.rem_euclid(n as i64) as usize
        }
    }

    /// Depth of the uncut rock just ahead of a blade at absolute angle `phi`, m. Always
    /// inlined: the step's two instances (`sim/step/mod.rs`) call it at several places.
    #[inline(always)]
    pub fn rock_ahead(&self, phi: f64) -> f64 {
        let x = phi / self.cell;
        let m = floor_index(x);
        let frac = x - m as f64;
        let (at_node, right) = self.cell_ends(m);
        let left = if m == self.front_node {
            self.front_uncut
        } else {
            at_node
        };
        left + frac * (right - left)
    }

    /// The depths at the nodes of absolute indices `absolute` and `absolute + 1`: the two
    /// from the array's tail at the first (a length test, no wrap test) but at its end.
    /// (The tail, not `get(node..node + 2)`: that range also tests `node + 2` for overflow.)
    #[inline]
    fn cell_ends(&self, absolute: i64) -> (f64, f64) {
        let node = self.node(absolute);
        match &self.depth[node..] {
            [here, next, ..] => (*here, *next),
            _ => (self.depth[node], self.depth[0]),
        }
    }

    /// Slope `dS/dpsi` of the uncut rock just ahead of a blade at absolute angle `phi`, m/rad:
    /// the derivative of [`Surface::rock_ahead`] in the cell the blade is in. The exact rate
    /// of the depth of cut is `d' = U_b' - slope Phi_b'`.
    #[inline]
    pub fn slope_ahead(&self, phi: f64) -> f64 {
        let m = floor_index(phi / self.cell);
        let (at_node, right) = self.cell_ends(m);
        let left = if m == self.front_node {
            self.front_uncut
        } else {
            at_node
        };
        (right - left) / self.cell
    }
}

mod body;
mod sweep;

pub use body::BodyReach;

#[cfg(test)]
mod reference;
#[cfg(test)]
mod tests;
