//! [`Surface::rise_bound`]: an upper bound of the rock's largest rise over a blade's reach in
//! a step ([`Surface::reach_ahead`]'s second answer) from the least depth of the few nodes
//! around the stretch, without its secants: where the floor's bound is too loose, the time
//! step's proof that the bit body cannot touch.

use super::{floor_index, greater, lesser, Surface};

/// Node indices below which the node reads of [`Surface::reach_ahead`] stay in the cells
/// next to the node (as there).
const EXACT_NODE_READ: u64 = 1 << 50;

impl Surface {
    /// An upper bound of `reach_ahead(phi, travel).1`, the largest rise `max (S(phi) -
    /// S(phi + x))` over `0 < x <= travel`, m, where that is not NaN; `+inf` where `travel`
    /// is not positive and finite, the stretch is nearly the whole sector or the angles are
    /// beyond exact node reads.
    ///
    /// Every value `reach_ahead` reads there (the start, the end, each node) interpolates
    /// `l + t (r - l)`, `t` in `[0, 1]`, between two depths of the cells the stretch
    /// touches (`front_uncut` for the front node's left end). Rounded, such a read lies no
    /// further below the lesser of `l` and `r` than `4.1 u (|l| + |r|)` (`u = 2^-53`:
    /// `r - l`, the product and the sum each rounded once), so the rise is at most
    /// `S(phi) - least + 8.2 u M` (`M` the largest magnitude) before its own rounding; the
    /// slack `1e-14 (M + |S(phi)|)` covers that and the rounding of this bound. NaN depths
    /// are skipped, as `reach_ahead`'s maximum skips the reads they make.
    pub fn rise_bound(&self, phi: f64, travel: f64) -> f64 {
        if !(travel > 0.0 && travel < f64::INFINITY) {
            return f64::INFINITY;
        }
        let first = floor_index(phi / self.cell);
        let last = floor_index((phi + travel) / self.cell);
        let nodes = self.depth.len() as i64;
        if first.unsigned_abs().max(last.unsigned_abs()) >= EXACT_NODE_READ
            || last < first
            || last - first + 2 >= nodes
        {
            return f64::INFINITY;
        }
        let start = self.rock_ahead(phi);
        // The cells `first..=last`: their left ends and the node after each, in one slice
        // or two (over the array's end). `lesser`/`greater` skip NaN depths.
        let (mut least, mut most) = if (first..=last).contains(&self.front_node) {
            (self.front_uncut, self.front_uncut)
        } else {
            (f64::INFINITY, f64::NEG_INFINITY)
        };
        let from = self.node(first);
        let count = (last - first + 2) as usize;
        let (head, tail) = if from + count <= self.depth.len() {
            (&self.depth[from..from + count], &self.depth[..0])
        } else {
            (
                &self.depth[from..],
                &self.depth[..from + count - self.depth.len()],
            )
        };
        for &depth in head.iter().chain(tail) {
            least = lesser(depth, least);
            most = greater(depth, most);
        }
        if !least.is_finite() || !most.is_finite() {
            return f64::INFINITY;
        }
        // Every depth read lies in `[least, most]`: `M` is the larger magnitude of the two.
        let largest = least.abs().max(most.abs());
        (start - least) + 1e-14 * (largest + start.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic pseudo-random number in `[0, 1)`.
    fn uniform(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    /// The bound against the rise `reach_ahead` finds, on rock cut by random motions
    /// (forward and backward, ledges left where the blade rose), at stretches of a
    /// fraction of a cell to most of the sector, over the array's end and the front, at
    /// node counts with and without a mask and depths far from zero: never below it.
    #[test]
    fn the_rise_bound_is_never_below_the_rise() {
        let mut seed = 77u64;
        let (mut checked, mut bounded, mut tight) = (0, 0, 0);
        for (cells, blades, depth) in [(4096, 4, 0.0), (97, 3, 1e3), (16, 1, -5.0)] {
            let sector = 2.0 * std::f64::consts::PI / blades as f64;
            let cell = sector / cells as f64;
            let mut s = Surface::stationary(cells, sector, 1.0, depth, 1e-3);
            let (mut phi, mut u) = (1.0f64, depth);
            for step in 0..4000 {
                let span = [0.3, 2.0, 9.0, 0.4 * cells as f64][step % 4] * cell;
                let phi1 = phi + span * (uniform(&mut seed) - 0.2);
                let u1 = u + 3e-4 * (uniform(&mut seed) - 0.3);
                s.sweep(phi, u, phi1, u1);
                (phi, u) = (phi1, u1);
                for _ in 0..4 {
                    let at = phi + (uniform(&mut seed) - 0.5) * 6.0 * cell;
                    let travel = span * uniform(&mut seed) * 1.5 + f64::MIN_POSITIVE;
                    let (_, rise) = s.reach_ahead(at, travel);
                    let bound = s.rise_bound(at, travel);
                    assert!(
                        rise.is_nan() || rise <= bound,
                        "{cells} cells, step {step}: rise {rise:e} above {bound:e}"
                    );
                    checked += 1;
                    bounded += bound.is_finite() as u32;
                    // Where the stretch's least is a node it reads, the bound is tight.
                    tight += (bound - rise <= 1e-12 * (1.0 + depth.abs())) as u32;
                }
            }
        }
        eprintln!("{checked} checked, {bounded} bounded, {tight} tight");
        assert!(
            bounded > checked / 2 && tight > checked / 20,
            "{bounded} {tight} of {checked}"
        );
    }

    /// On a stationary helix the rock deepens ahead of the blade: the only rise within a
    /// cell is back to the uncut left end of the blade's cell, so the bound is within a
    /// cell's share of the depth of cut.
    #[test]
    fn on_a_helix_the_bound_is_a_cells_share_of_the_depth_of_cut() {
        let (cells, sector, doc) = (4096, std::f64::consts::FRAC_PI_2, 2e-3);
        let cell = sector / cells as f64;
        for phi in [0.3, 1.0 + 0.5 * cell, 7.77] {
            let s = Surface::stationary(cells, sector, phi, 0.7, doc);
            for travel in [0.2 * cell, 3.0 * cell, 40.0 * cell] {
                let bound = s.rise_bound(phi, travel);
                assert!(bound <= doc / cells as f64 * 1.001 + 1e-13, "{bound:e}");
            }
        }
    }

    #[test]
    fn no_bound_without_a_finite_forward_stretch() {
        let s = Surface::stationary(64, 1.0, 0.0, 0.0, 1e-3);
        for travel in [0.0, -1.0, f64::NAN, f64::INFINITY, 0.99] {
            assert_eq!(s.rise_bound(0.2, travel), f64::INFINITY, "{travel}");
        }
    }
}
