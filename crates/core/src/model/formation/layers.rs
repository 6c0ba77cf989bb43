//! The layer stack: horizontal layers below a top depth, optionally repeated, and the
//! lookup of the layers under a bit. Depths are measured down from the initial bit tip;
//! above `top` the homogeneous rock applies (layer index -1); without `repeat` the last
//! layer extends downward.
//!
//! The lookup is called once per time step, almost always for a bit in the layer of the
//! step before. A hint (the last layer found) makes that case O(1): it is checked with
//! exactly the comparisons the binary search would make, so hinted and unhinted lookups
//! give the same bits (tested against [`Layered::under_bit_uncached`]); and while the whole
//! bit lies in one layer the sums are that layer's without the walk over spans.

use super::super::profile::Profile;
use super::super::rock::{LayerSpan, LayerSum, Rock, RockUnderBit};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Fewest-thickness guard: at most this many layers under the bit at once.
pub(super) const MAX_LAYERS_UNDER_BIT: f64 = 10_000.0;

/// The index of the layer the last lookup found. Only a hint, never a result: a wrong one
/// costs a binary search, so it is not simulation state (not saved, not compared), and a
/// relaxed atomic lets a formation be shared between threads.
#[derive(Debug, Default)]
struct LayerHint(AtomicUsize);

impl Clone for LayerHint {
    fn clone(&self) -> Self {
        LayerHint(AtomicUsize::new(self.0.load(Ordering::Relaxed)))
    }
}

impl PartialEq for LayerHint {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// Horizontal layers below a top depth.
#[derive(Debug, Clone, PartialEq)]
pub struct Layered {
    top: f64,
    repeat: bool,
    layers: Vec<(f64, Rock)>,
    /// Depth of each layer's top below `top`, and the period at the end.
    offsets: Vec<f64>,
    /// The period, `offsets`' last entry (kept apart: the lookup reads it three times).
    period: f64,
    above: Rock,
    profile: Profile,
    height: f64,
    hint: LayerHint,
}

impl Layered {
    /// Layers `(thickness, rock)` from `top` down (m below the initial bit tip), repeated
    /// if `repeat`, under the homogeneous rock `above`, for a bit of `profile` and height
    /// `height` (m). The thicknesses are positive (checked by the parser).
    pub(super) fn new(
        top: f64,
        repeat: bool,
        layers: Vec<(f64, Rock)>,
        above: Rock,
        profile: Profile,
        height: f64,
    ) -> Self {
        let mut offsets = Vec::with_capacity(layers.len() + 1);
        let mut depth = 0.0;
        offsets.push(0.0);
        for (t, _) in &layers {
            depth += t;
            offsets.push(depth);
        }
        Layered {
            top,
            repeat,
            layers,
            offsets,
            period: depth,
            above,
            profile,
            height,
            hint: LayerHint::default(),
        }
    }

    /// Number of layers in the sequence.
    pub fn len(&self) -> usize {
        self.layers.len()
    }

    /// Always false: a formation has at least one layer.
    pub fn is_empty(&self) -> bool {
        self.layers.is_empty()
    }

    /// The layers' rocks, in order.
    pub fn rocks(&self) -> impl Iterator<Item = &Rock> {
        self.layers.iter().map(|(_, r)| r)
    }

    /// Whether the layer sequence repeats.
    pub fn repeats(&self) -> bool {
        self.repeat
    }

    /// Segment `(top, bottom)` of layer `k` in repetition `p`.
    fn segment(&self, p: i64, k: usize) -> (f64, f64) {
        let base = self.top + p as f64 * self.period;
        let bottom = if k + 1 < self.layers.len() {
            base + self.offsets[k + 1]
        } else if self.repeat {
            // The very expression of the next repetition's top, so that the two meet exactly.
            self.top + (p + 1) as f64 * self.period
        } else {
            f64::INFINITY
        };
        (base + self.offsets[k], bottom)
    }

    /// `(p, k)` of the layer containing depth `x` (below `top`), and the depth `r` within
    /// the repetition that decides `k`.
    #[inline]
    fn repetition(&self, x: f64) -> (i64, f64) {
        let y = x - self.top;
        if self.repeat {
            let p = (y / self.period).floor();
            (p as i64, y - p * self.period)
        } else {
            (0, y)
        }
    }

    /// The layer of depth `r` within a repetition, by binary search.
    fn search(&self, r: f64) -> usize {
        self.offsets[1..]
            .partition_point(|&o| o <= r)
            .min(self.layers.len() - 1)
    }

    /// [`Layered::search`] from the hint: `k` is the search's answer exactly when
    /// `offsets[k] <= r` (or `k = 0`) and `r < offsets[k + 1]` (or `k` is the last layer),
    /// the offsets being non-decreasing.
    #[inline]
    fn search_hinted(&self, r: f64) -> usize {
        let n = self.layers.len();
        let k = self.hint.0.load(Ordering::Relaxed);
        if k < n && (k == 0 || self.offsets[k] <= r) && (k + 1 == n || r < self.offsets[k + 1]) {
            return k;
        }
        let k = self.search(r);
        self.hint.0.store(k, Ordering::Relaxed);
        k
    }

    /// Visits the layers under a bit with its tip at `tip`, from the shallowest (outer
    /// blade) to the one at the tip, with the radii each owns; returns the tip's repetition.
    pub(super) fn for_each_span(
        &self,
        tip: f64,
        hinted: bool,
        mut visit: impl FnMut(LayerSpan),
    ) -> i64 {
        let b = self.height;
        let shallowest = tip - b;
        let g = |depth: f64| self.profile.radius_below((tip - depth) / b);
        // Above the formation.
        if shallowest < self.top {
            let lo = g(self.top);
            visit(LayerSpan {
                layer: -1,
                rock: self.above,
                rho: (lo, 1.0),
            });
            if tip < self.top {
                return -1;
            }
        }
        let (mut p, r) = self.repetition(shallowest.max(self.top));
        let mut k = if hinted {
            self.search_hinted(r)
        } else {
            self.search(r)
        };
        // At most MAX_LAYERS_UNDER_BIT layers fit under the bit (validated thicknesses);
        // the cap only bites where depths have lost their precision (a tip or top so far
        // out that a layer is below one ulp), and then the current layer counts as the tip's.
        let mut budget = MAX_LAYERS_UNDER_BIT as usize + 2 * self.layers.len() + 2;
        let mut hi = g(self.segment(p, k).0);
        loop {
            let bottom = self.segment(p, k).1;
            let lo = g(bottom);
            budget -= 1;
            let at_tip = bottom > tip || budget == 0;
            if hi > lo || at_tip {
                visit(LayerSpan {
                    layer: k as i32,
                    rock: self.layers[k].1,
                    rho: (lo, hi),
                });
            }
            if at_tip {
                return p;
            }
            k += 1;
            if k == self.layers.len() {
                k = 0;
                p += 1;
            }
            // The next segment's top is this one's bottom, the very same number (its
            // `base + offsets[k]` in the same repetition; across repetitions the next
            // base plus `offsets[0] = 0`, a positive base being unchanged by `+ 0`), so
            // its radius is the one just found.
            hi = lo;
        }
    }

    /// The boundary through which a tip at depth `tip` entered its layer: the layer's top
    /// if it moved `down`, its bottom if it moved up (the formation's top for a tip that
    /// left it upward); `None` where there is none (into the last layer from below without
    /// `repeat`, into the rock above the top from above).
    pub fn entered_through(&self, tip: f64, down: bool) -> Option<f64> {
        if !tip.is_finite() {
            return None;
        }
        if tip < self.top {
            return (!down).then_some(self.top);
        }
        let (p, r) = self.repetition(tip);
        let (top, bottom) = self.segment(p, self.search(r));
        if down {
            Some(top)
        } else {
            bottom.is_finite().then_some(bottom)
        }
    }

    /// The rock under the bit with its tip at `tip`, from the hint.
    #[inline]
    pub fn under_bit(&self, tip: f64) -> RockUnderBit {
        self.whole_bit_in_one_layer(tip)
            .unwrap_or_else(|| self.sum_spans(tip, true))
    }

    /// [`Layered::under_bit`] without the hint and without the one-layer shortcut: the
    /// general sum over spans with a binary search, the reference the hinted lookup is
    /// tested against.
    pub fn under_bit_uncached(&self, tip: f64) -> RockUnderBit {
        self.sum_spans(tip, false)
    }

    fn sum_spans(&self, tip: f64, hinted: bool) -> RockUnderBit {
        let mut sum = LayerSum::new();
        let period = self.for_each_span(tip, hinted, |span| sum.add(span));
        sum.finish(period)
    }

    /// The common case, in O(1): the bit (from `tip - height` to `tip`) lies in one layer.
    /// Then [`Layered::for_each_span`] visits that one layer with the radii `(0, 1)` (its
    /// profile arguments below 0 and from 1 on, tested here with the same expressions),
    /// and the sum is that single span's. `None` for every other case, NaN included.
    #[inline]
    fn whole_bit_in_one_layer(&self, tip: f64) -> Option<RockUnderBit> {
        let b = self.height;
        let shallowest = tip - b;
        // Written so that NaN fails each test.
        let in_formation = shallowest >= self.top;
        if !in_formation {
            return None;
        }
        let (p, r) = self.repetition(shallowest);
        let k = self.search_hinted(r);
        let (top, bottom) = self.segment(p, k);
        let whole = bottom > tip && (tip - bottom) / b < 0.0 && (tip - top) / b >= 1.0;
        if !whole {
            return None;
        }
        let mut sum = LayerSum::new();
        sum.add(LayerSpan {
            layer: k as i32,
            rock: self.layers[k].1,
            rho: (0.0, 1.0),
        });
        Some(sum.finish(p))
    }
}
