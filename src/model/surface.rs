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
        for m in first..=last {
            let x = m as f64 * self.cell - phi;
            if x > 0.0 && x <= travel {
                let change = self.rock_ahead(m as f64 * self.cell) - start;
                least = least.min(change / x);
                rise = rise.max(-change);
            }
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
        let first = first.max(last - self.depth.len() as i64 + 1);
        let slope = (u1 - u0) / (phi1 - phi0);
        for m in first..=last {
            let u = u0 + (m as f64 * self.cell - phi0) * slope;
            let j = self.node(m);
            let before = self.depth[j];
            if m == last {
                self.front_node = m;
                self.front_uncut = before;
            }
            if u > before {
                self.depth[j] = u;
            }
            // The depth before the cut is the lesser (and may become `front_uncut`). Once
            // a pass has visited every node, its least depth bounds them all.
            self.pass_least = self.pass_least.min(before);
            if m >= self.pass_end {
                self.floor = self.floor.max(self.pass_least);
                self.pass_least = f64::INFINITY;
                self.pass_end = m + self.depth.len() as i64;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    const SECTOR: f64 = std::f64::consts::FRAC_PI_2;

    #[test]
    fn a_stationary_helix_reads_its_depth_of_cut_exactly_anywhere() {
        for phi in [0.0, 0.3, 1.234_567, 7.0, -2.5] {
            let s = Surface::stationary(1000, SECTOR, phi, 0.7, 2e-3);
            assert!((0.7 - s.rock_ahead(phi) - 2e-3).abs() < 1e-15, "at {phi}");
        }
    }

    #[test]
    fn sweeping_a_linear_motion_keeps_the_helix_exact() {
        // Blade and depth linear in time: d stays V * sector / Omega at every read.
        let (omega, v) = (8.0, 0.01);
        let d = v * SECTOR / omega;
        let mut s = Surface::stationary(777, SECTOR, 0.0, 0.0, d);
        let h = 1.3e-4;
        for k in 0..20_000 {
            let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
            s.sweep(omega * t0, v * t0, omega * t1, v * t1);
            let tm = t1 + 0.5 * h;
            let got = v * tm - s.rock_ahead(omega * tm);
            assert!(
                (got - d).abs() < 1e-12 * d.max(1.0),
                "step {k}: {got} vs {d}"
            );
        }
    }

    #[test]
    fn the_slope_ahead_is_the_derivative_of_the_rock_ahead() {
        let mut s = Surface::stationary(512, SECTOR, 0.3, 0.0, 2e-3);
        // A stationary helix deepens ahead at d per sector.
        assert!((s.slope_ahead(0.3) - 2e-3 / SECTOR).abs() < 1e-12);
        // An irregular cut, then central differences inside one cell.
        s.sweep(0.3, 0.0, 1.1, 4e-3);
        s.sweep(1.1, 4e-3, 2.0, -1e-3);
        for phi in [2.05, 2.6, 3.3] {
            let cell = SECTOR / 512.0;
            let x = (phi / cell).floor() * cell + 0.5 * cell;
            let e = 1e-3 * cell;
            let fd = (s.rock_ahead(x + e) - s.rock_ahead(x - e)) / (2.0 * e);
            assert!(
                (s.slope_ahead(x) - fd).abs() < 1e-9 * fd.abs().max(1.0),
                "{phi}"
            );
        }
    }

    #[test]
    fn backward_rotation_and_lift_off_cut_nothing() {
        let mut s = Surface::stationary(64, SECTOR, 0.0, 0.0, 1e-3);
        let before = s.clone();
        s.sweep(0.5, 0.0, 0.1, 0.0); // backward
        assert_eq!(s, before);
        s.sweep(0.0, -0.01, 0.5, -0.01); // forward, but above the rock
        assert_eq!(s.depth, before.depth);
    }

    /// The least depth held, `front_uncut` included (what [`Surface::floor`] must bound).
    fn least(s: &Surface) -> f64 {
        s.depth.iter().fold(s.front_uncut, |m, &x| m.min(x))
    }

    #[test]
    fn the_floor_bounds_every_depth_and_follows_the_rock_down() {
        // Forward and backward, cutting and lifting, on a deterministic pseudo-random walk.
        let mut s = Surface::stationary(97, SECTOR, 0.0, 0.0, 1e-3);
        assert_eq!(s.floor(), least(&s));
        let (mut phi, mut u, mut seed) = (0.0f64, 0.0f64, 12345u64);
        let mut random = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..20_000 {
            let (phi1, u1) = (phi + 0.02 * (random() - 0.2), u + 2e-4 * (random() - 0.3));
            s.sweep(phi, u, phi1, u1);
            (phi, u) = (phi1, u1);
            assert!(s.floor() <= least(&s), "{} > {}", s.floor(), least(&s));
        }
        // The walk drilled down tens of millimetres; the floor came along, within a few
        // passes' depth of the least rock.
        assert!(u > 0.5 && s.floor() > least(&s) - 0.05, "{u} {}", s.floor());
    }

    #[test]
    fn a_restored_surface_has_no_floor_until_refreshed() {
        let s = Surface::stationary(64, SECTOR, 0.3, 0.1, 1e-3);
        let json = serde_json::to_string(&s).unwrap();
        let mut back: Surface = serde_json::from_str(&json).unwrap();
        assert_eq!(back, s);
        assert_eq!(back.floor(), f64::NEG_INFINITY);
        back.refresh_floor();
        assert_eq!(back.floor(), least(&s));
    }

    #[test]
    fn the_node_mask_is_the_euclidean_remainder() {
        for cells in [16usize, 17, 4096, 4097] {
            let s = Surface::stationary(cells, SECTOR, 0.0, 0.0, 0.0);
            for m in [-1_000_003i64, -4097, -4096, -1, 0, 1, 4095, 4096, 9_999_999] {
                assert_eq!(s.node(m), m.rem_euclid(cells as i64) as usize);
            }
        }
        for x in [-2.5, -2.0, -0.0, 0.0, 0.3, 7.0, 1e15 + 0.5, -1e15 - 0.5] {
            assert_eq!(floor_index(x), x.floor() as i64, "{x}");
        }
    }

    #[test]
    fn a_blade_turning_many_sectors_in_one_sweep_leaves_its_last_pass() {
        let mut s = Surface::stationary(16, SECTOR, 0.0, 0.0, 0.0);
        s.sweep(0.0, 0.0, 10.0 * SECTOR, 1.0);
        // Every node was last crossed during the final sector: depths above 0.9.
        assert!(
            s.depth.iter().all(|&x| x > 0.9 && x <= 1.0),
            "{:?}",
            s.depth
        );
    }
}
