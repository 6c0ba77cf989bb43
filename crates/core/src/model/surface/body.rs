//! The rock as the bit body meets it (`docs/model.md` 11): the uncut surface seen through the
//! body's leading ramp. The body sits `d_max` above the cutters' tips and rises ahead of the
//! blade at `ramp` m per rad of blade travel, so a step in the rock ahead is met on the ramp
//! and climbed at the ramp's slope, never struck as a wall. Its envelope of the rock is
//!
//! ```text
//! E(psi) = min over x >= 0 of  S(psi + x) + ramp x
//! ```
//!
//! (`S` the depth of the uncut rock ahead of a blade, as [`Surface::rock_ahead`] reads it:
//! depths grow downward, so the least value is the highest rock). `E <= S`, and `E` rises
//! ahead at most at the ramp's slope: `E(psi + x) >= E(psi) - ramp x`. A blade that has
//! backed off its cut face by round-off stands in its own groove, but the face's uncut top
//! lies a round-off ahead: `E` there is the uncut rock's depth, not the groove's, so the body
//! neither sees a vertical face nor loses the rock it rides on.
//!
//! `S` is linear between nodes, so `S(psi + x) + ramp x` is too, and its least value over a
//! stretch lies at a node or an end: the envelope is a fold over the nodes ahead (read by
//! index, the front node's uncut value included), which stops where even the surface's
//! floor plus the ramp's rise cannot undercut it.

use super::{floor_index, Surface};

/// The body's envelope over a blade's reach in a step: [`Surface::body_reach`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyReach {
    /// `E(psi)` at the blade, m: the depth of the rock the body rides on.
    pub level: f64,
    /// The least secant slope of `E` over the reach, m/rad (`>= -ramp`): the body's
    /// contact normal is `(-1, slope)` on `(U_b, Phi_b)`.
    pub slope: f64,
    /// The largest rise `E(psi) - E(psi + x)` over the reach, m (`>= 0`).
    pub rise: f64,
}

impl Surface {
    /// The uncut rock at absolute node `m`, as [`Surface::rock_ahead`] reads it there (the
    /// value before the cut at the front node), read by index: `rock_ahead(m cell)` may land
    /// in the cell before, whose right end is the node's cut depth.
    #[inline]
    pub(super) fn uncut_at_node(&self, m: i64) -> f64 {
        if m == self.front_node {
            self.front_uncut
        } else {
            self.depth[self.node(m)]
        }
    }

    /// The body's envelope `E(psi)` for a ramp of slope `ramp` (m/rad, positive; infinite
    /// for a body without a ramp, which meets the rock as the blade does: `E = S`).
    pub fn body_rock(&self, psi: f64, ramp: f64) -> f64 {
        let here = self.rock_ahead(psi);
        if ramp == f64::INFINITY {
            return here;
        }
        let mut best = here;
        let cells = self.depth.len() as i64;
        let first = floor_index(psi / self.cell) + 1;
        // Over one sector at most: beyond it lies the next blade's fresh groove, deeper.
        for m in first..first + cells {
            let x = m as f64 * self.cell - psi;
            if self.floor + ramp * x >= best {
                break;
            }
            let candidate = self.uncut_at_node(m) + ramp * x;
            if candidate < best {
                best = candidate;
            }
        }
        best
    }

    /// The envelope at a blade at `psi` and over its forward `travel` in a step (`>= 0`):
    /// the level there, the least secant slope and the largest rise. Over no travel, the
    /// slope is the envelope's right derivative (a secant over a 1/1024 of a cell).
    pub fn body_reach(&self, psi: f64, travel: f64, ramp: f64) -> BodyReach {
        let level = self.body_rock(psi, ramp);
        let tiny = self.cell / 1024.0;
        if travel.is_nan() || travel <= tiny {
            let slope = (self.body_rock(psi + tiny, ramp) - level) / tiny;
            return BodyReach {
                level,
                slope,
                rise: 0.0,
            };
        }
        // Backward over the nodes in (psi, psi + travel]: E(node) = min(S(node), E(next) +
        // ramp (next - node)), from E at the reach's end.
        let end = psi + travel;
        let mut next_at = end;
        let mut next = self.body_rock(end, ramp);
        let change = next - level;
        let (mut slope, mut rise) = (change / travel, -change);
        let first = floor_index(psi / self.cell) + 1;
        let last = floor_index(end / self.cell);
        // A reach of more than a sector (a free spin) is read at its nodes' first sector.
        let last = last.min(first + self.depth.len() as i64);
        let mut m = last;
        while m >= first {
            let at = m as f64 * self.cell;
            let x = at - psi;
            if x > 0.0 && at < next_at {
                let here = self.uncut_at_node(m).min(next + ramp * (next_at - at));
                let change = here - level;
                // A node a round-off ahead of the blade (the blade on it, read from the
                // cell before) gives a secant of round-off over round-off: the slope is read
                // only over offsets of a 1/1024 of a cell or more, over which the rock's
                // round-off is negligible, and the ramp bounds what a shorter one could add.
                if x >= tiny {
                    slope = slope.min(change / x);
                }
                rise = rise.max(-change);
                (next, next_at) = (here, at);
            }
            m -= 1;
        }
        BodyReach { level, slope, rise }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The envelope by brute force: the least of `S(psi + x) + ramp x` over a fine grid of
    /// `x` over a whole sector, and at every node of it.
    fn envelope_brute(s: &Surface, psi: f64, ramp: f64) -> f64 {
        let mut best = s.rock_ahead(psi);
        let sector = s.cell * s.cells() as f64;
        let steps = 40 * s.cells();
        for k in 1..=steps {
            let x = sector * k as f64 / steps as f64;
            best = best.min(s.rock_ahead(psi + x) + ramp * x);
        }
        let first = (psi / s.cell).floor() as i64 + 1;
        for m in first..first + s.cells() as i64 {
            let x = m as f64 * s.cell - psi;
            best = best.min(s.rock_ahead(m as f64 * s.cell) + ramp * x);
        }
        best
    }

    /// A stationary helix with a vertical ledge cut into it: the rock ahead of the blade
    /// rises by 3 mm over one cell at a quarter sector ahead.
    fn surface_with_ledge() -> (Surface, f64) {
        let sector = std::f64::consts::FRAC_PI_2;
        let mut s = Surface::stationary(256, sector, 0.1, 1.0, 2e-3);
        let ledge = s.front_node as usize + 64;
        for k in ledge..ledge + 100 {
            let node = k % 256;
            s.depth[node] -= 3e-3;
        }
        s.refresh_floor();
        (s, sector)
    }

    #[test]
    fn the_envelope_is_the_least_ramped_rock_ahead() {
        let (s, sector) = surface_with_ledge();
        for ramp in [0.01, 0.05, 0.3] {
            for k in 0..50 {
                let psi = 0.1 + sector * k as f64 / 50.0;
                let e = s.body_rock(psi, ramp);
                let brute = envelope_brute(&s, psi, ramp);
                assert!(
                    (e - brute).abs() < 1e-12,
                    "psi {psi} ramp {ramp}: {e} vs {brute}"
                );
                assert!(e <= s.rock_ahead(psi));
            }
        }
        // No ramp (an infinite one): the blade's own rock.
        assert_eq!(s.body_rock(0.3, f64::INFINITY), s.rock_ahead(0.3));
    }

    #[test]
    fn a_ledge_is_climbed_at_the_ramps_slope_and_a_reach_sees_it() {
        let (s, _) = surface_with_ledge();
        let ramp = 0.05;
        // Just before the ledge, over a reach across it: the secant is bounded by the ramp
        // (the rock itself rises 3 mm over one cell, a slope of -0.5 m/rad).
        let ledge_at = (s.front_node + 64) as f64 * s.cell;
        let psi = ledge_at - 0.5 * s.cell;
        let reach = s.body_reach(psi, 2.0 * s.cell, ramp);
        assert!(reach.slope >= -ramp - 1e-12, "{reach:?}");
        assert!(reach.slope < -0.9 * ramp, "the ramp binds: {reach:?}");
        // Against the brute-force envelope at the reach's points.
        for k in 1..=20 {
            let x = 2.0 * s.cell * k as f64 / 20.0;
            let e = envelope_brute(&s, psi + x, ramp);
            assert!(e - reach.level >= reach.slope * x - 1e-12);
            assert!(reach.level - e <= reach.rise + 1e-12);
        }
    }

    #[test]
    fn a_blade_backed_off_its_face_rides_on_the_uncut_rock() {
        // The blade cut forward to the middle of a cell at the stationary depth, then turned
        // back by a round-off: the rock just ahead is its groove, the face's top is the
        // uncut rock a round-off ahead.
        let sector = std::f64::consts::FRAC_PI_2;
        let cells = 4096;
        let mut s = Surface::stationary(cells, sector, 0.0, 1.0, 2e-3);
        let cell = s.cell;
        s.sweep(0.0, 1.0, 10.5 * cell, 1.0);
        let front = 10.5 * cell;
        let uncut = s.rock_ahead(front);
        // The helix ahead: the rock 10.5 cells ahead of the start was cut a sector earlier.
        let want = 1.0 - 2e-3 * (1.0 - 10.5 / cells as f64);
        assert!(
            (uncut - want).abs() < 1e-12,
            "the blade cuts the helix: {uncut} vs {want}"
        );
        let backed = front - 1e-3 * cell - cell;
        assert!(s.rock_ahead(backed) > uncut + 1e-3, "the groove is deeper");
        let e = s.body_rock(backed, 0.05);
        assert!(
            (e - uncut).abs() < 0.05 * 1.01 * cell + 1e-12,
            "{e} vs {uncut}"
        );
        let reach = s.body_reach(backed, 1e-9, 0.05);
        assert!(reach.slope.abs() < 1.0, "no vertical face: {reach:?}");
    }
}
