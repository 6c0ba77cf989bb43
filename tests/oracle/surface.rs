//! The oracle's bottom-hole surface (docs/model.md 3), kept exactly: a piecewise-linear
//! depth `S(psi)` on one blade sector `[0, P]`, with jumps. Every forward sweep of the blade
//! is a straight segment in `(psi, U_b)` and the surface becomes `max(S, segment)` under it,
//! so a helical surface, a cut face and a lift-off ledge are all exact: no grid, no cell.
//!
//! Nodes are `(psi, depth)` sorted by `psi`; two nodes at the same `psi` are a jump, the
//! left limit first. There is exactly one node at `0` (the right limit `S(0+)`) and one at
//! `P` (the left limit `S(P-)`); the two may differ (a jump across the sector's seam).

/// Nodes nearer than this (rad) to the body's point give no secant of their own: the
/// depths' round-off over so short a distance would swamp it, and the gap they could hide
/// is at most `(s + r) NEAR`, a few nanometres.
const NEAR: f64 = 1e-7;

pub struct Surface {
    period: f64,
    nodes: Vec<(f64, f64)>,
    /// A lower bound on the shallowest depth (the least node value): the surface only
    /// deepens, so a stale value is still a bound, refreshed now and then.
    floor: f64,
    sweeps: u32,
}

impl Surface {
    /// The stationary helix with the blade at `psi = 0` and depth `u`, cutting `d`: the
    /// rock just ahead at `u - d`, descending to `u` just behind (one sector later).
    pub fn helix(period: f64, u: f64, d: f64) -> Self {
        Surface {
            period,
            nodes: vec![(0.0, u - d), (period, u)],
            floor: u - d,
            sweeps: 0,
        }
    }

    pub fn period(&self) -> f64 {
        self.period
    }

    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// `S(y+)`, the rock just ahead of `y` in `[0, P)`.
    pub fn ahead(&self, y: f64) -> f64 {
        let i = self.nodes.partition_point(|n| n.0 <= y) - 1;
        lerp(self.nodes[i], self.nodes[i + 1], y)
    }

    /// `S(y-)`, the rock just behind `y` in `(0, P]`.
    fn behind(&self, y: f64) -> f64 {
        let i = self.nodes.partition_point(|n| n.0 < y);
        lerp(self.nodes[i - 1], self.nodes[i], y)
    }

    /// The nodes ahead of `y` as `(distance ahead > 0, depth)`, in order, round the sector
    /// as often as asked for.
    fn nodes_ahead(&self, y: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
        let start = self.nodes.partition_point(|n| n.0 <= y);
        let len = self.nodes.len();
        (0..).flat_map(move |lap: usize| {
            let from = if lap == 0 { start } else { 0 };
            let offset = lap as f64 * self.period - y;
            self.nodes[from..len]
                .iter()
                .map(move |&(p, s)| (p + offset, s))
        })
    }

    /// The nodes behind `y` as `(distance behind > 0, depth)`, nearest first.
    fn nodes_behind(&self, y: f64) -> impl Iterator<Item = (f64, f64)> + '_ {
        let end = self.nodes.partition_point(|n| n.0 < y);
        (0..).flat_map(move |lap: usize| {
            let to = if lap == 0 { end } else { self.nodes.len() };
            let offset = y + lap as f64 * self.period;
            self.nodes[..to]
                .iter()
                .rev()
                .map(move |&(p, s)| (offset - p, s))
        })
    }

    /// The body's envelope `E(y) = min over x >= 0 of S(y + x) + r x` (docs/model.md 11),
    /// and whether the rock just ahead (`x = 0+`) attains it. Over a piecewise-linear `S`
    /// the minimum is at `x = 0+` or at a node; past `(S(y+) - floor) / r` none can win.
    pub fn envelope(&self, y: f64, ramp: f64) -> (f64, bool) {
        let here = self.ahead(y);
        let mut best = here;
        for (x, s) in self.nodes_ahead(y) {
            if ramp * x >= best - self.floor {
                break;
            }
            best = best.min(s + ramp * x);
        }
        (best, best == here)
    }

    /// The slope of the body's rate row over a blade travel `tau` from `y` (docs/model.md
    /// 11): the secant `s` with `E(y + x) >= E(y) + s x` all along the travel, so the gap the
    /// row predicts is a lower bound of the true one. Forward that is the least secant,
    /// backward the greatest; without travel, the right derivative of `E`.
    pub fn body_slope(&self, y: f64, tau: f64, ramp: f64) -> f64 {
        let (e0, ahead_attains) = self.envelope(y, ramp);
        if tau > 0.0 {
            let end = (y + tau) % self.period;
            let mut s = (self.envelope(end, ramp).0 - e0) / tau;
            for (x, depth) in self.nodes_ahead(y) {
                if x >= tau {
                    break;
                }
                if x >= NEAR {
                    s = s.min((depth - e0) / x);
                }
            }
            s.max(-ramp)
        } else if tau < 0.0 {
            let mut s = -ramp;
            let reach = -tau;
            let mut candidates = |x: f64, depth: f64| {
                // A point behind that is shallower than the ramp's line from E(y) is met
                // before the ramp: its secant, else the ramp's.
                if depth - e0 - ramp * x < 0.0 {
                    s = s.max((e0 - depth) / x);
                }
            };
            for (x, depth) in self.nodes_behind(y) {
                if x > reach {
                    break;
                }
                if x >= NEAR {
                    candidates(x, depth);
                }
            }
            let end = (y + tau).rem_euclid(self.period);
            if reach >= NEAR {
                candidates(reach, self.ahead(end));
            }
            s
        } else {
            // The right derivative: the ramp's from a node ahead that attains E(y), else the
            // rock's own slope just ahead (at least -r there, or a node ahead would win).
            if !ahead_attains {
                return -ramp;
            }
            let i = self.nodes.partition_point(|n| n.0 <= y) - 1;
            let (a, b) = (self.nodes[i], self.nodes[i + 1]);
            ((b.1 - a.1) / (b.0 - a.0)).max(-ramp)
        }
    }

    /// The blade's forward sweep from `(p0, u0)` over `dp > 0` of sector angle to depth
    /// `u1`: the rock below the segment is removed. `p0 + dp` may pass the seam `P`.
    pub fn sweep(&mut self, p0: f64, u0: f64, dp: f64, u1: f64) {
        assert!(
            dp > 0.0 && dp < self.period,
            "one sweep per step, under a sector"
        );
        let p1 = p0 + dp;
        if p1 == p0 {
            return; // a travel below the angle's resolution sweeps nothing
        }
        if p1 <= self.period {
            self.cut(p0, u0, p1, u1);
        } else {
            let u_seam = u0 + (u1 - u0) * (self.period - p0) / dp;
            self.cut(p0, u0, self.period, u_seam);
            if p1 - self.period > 0.0 {
                self.cut(0.0, u_seam, p1 - self.period, u1);
            }
        }
        self.sweeps += 1;
        if self.sweeps % 64 == 0 {
            self.floor = self.nodes.iter().map(|n| n.1).fold(f64::INFINITY, f64::min);
        }
    }

    /// `S := max(S, segment)` on `[p0, p1]`, `0 <= p0 < p1 <= P`.
    fn cut(&mut self, p0: f64, u0: f64, p1: f64, u1: f64) {
        let seg = |p: f64| {
            if p == p0 {
                u0
            } else if p == p1 {
                u1
            } else {
                u0 + (u1 - u0) * (p - p0) / (p1 - p0)
            }
        };
        // Nodes strictly inside, and the old rock's limits at the ends.
        let i0 = self.nodes.partition_point(|n| n.0 <= p0);
        let i1 = self.nodes.partition_point(|n| n.0 < p1);
        let mut old = Vec::with_capacity(i1 - i0 + 2);
        old.push((p0, self.ahead(p0)));
        old.extend_from_slice(&self.nodes[i0..i1]);
        old.push((p1, self.behind(p1)));
        if old.iter().all(|&(p, s)| seg(p) <= s) {
            return; // the blade passes on or above the rock: nothing removed
        }
        // The new nodes replace every node on [p0, p1]; the old limits outside the cut
        // (left of p0, right of p1) are kept as nodes, unless at the seam. Each point is
        // marked when it lies on the segment: those between two others on it are dropped.
        let mut pts: Vec<(f64, f64, bool)> = Vec::with_capacity(old.len() + 6);
        if p0 > 0.0 {
            pts.push((p0, self.behind(p0), false));
        }
        pts.push((p0, old[0].1.max(u0), u0 >= old[0].1));
        for w in old.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (da, db) = (seg(a.0) - a.1, seg(b.0) - b.1);
            if a.0 < b.0 && ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
                let pc = (a.0 + (b.0 - a.0) * da / (da - db)).clamp(a.0, b.0);
                pts.push((pc, seg(pc), true));
            }
            pts.push((b.0, b.1.max(seg(b.0)), db >= 0.0));
        }
        if p1 < self.period {
            pts.push((p1, self.ahead(p1), false));
        }
        let last = pts.len() - 1;
        let mut new: Vec<(f64, f64)> = Vec::with_capacity(pts.len());
        for i in 0..pts.len() {
            let inner_on_segment = i > 0
                && i < last
                && pts[i].2
                && pts[i - 1].2
                && pts[i + 1].2
                && pts[i - 1].0 < pts[i].0
                && pts[i].0 < pts[i + 1].0;
            let node = (pts[i].0, pts[i].1);
            if inner_on_segment || new.last() == Some(&node) {
                continue;
            }
            // Of three or more nodes at one place only the outer two (the limits) count.
            let k = new.len();
            if k >= 2 && new[k - 1].0 == node.0 && new[k - 2].0 == node.0 {
                new.pop();
            }
            new.push(node);
        }
        let from = self.nodes.partition_point(|n| n.0 < p0);
        let to = self.nodes.partition_point(|n| n.0 <= p1);
        self.nodes.splice(from..to, new);
        debug_assert!(self.nodes.windows(2).all(|w| w[0].0 <= w[1].0));
    }
}

/// The line through `a` and `b` at `y` (`a.0 <= y <= b.0`, `a.0 < b.0`).
fn lerp(a: (f64, f64), b: (f64, f64), y: f64) -> f64 {
    if y == a.0 {
        a.1
    } else if y == b.0 {
        b.1
    } else {
        a.1 + (b.1 - a.1) * (y - a.0) / (b.0 - a.0)
    }
}
