//! The limits of a linear stability map (`drillsim stability`, `drillsim.stability`),
//! checked before any point is computed: its grid (as a sweep's), its axes (hookloads and
//! speeds in the inputs' ranges), its discretization (2 to [`MAX_INTERVALS`] Chebyshev
//! intervals), the speeds the discretization resolves, and its work, estimated from the
//! sizes of the dense solves.
//!
//! A top-drive speed near zero makes the regenerative delay `2 pi / (n Omega)` long
//! beyond what any discretization of [`MAX_INTERVALS`] intervals resolves (1e-20 rpm: a
//! delay of 1e21 s); such a map is refused with the slowest speed it resolves, computed at
//! every hookload of the grid at its slowest speed. Zero and negative speeds do not drill:
//! the map reports them "not drilling", as before.

use super::run::check_grid;
use super::Allow;
use crate::error::Error;
use crate::model::Params;
use crate::numbers::G;
use crate::stability::linearize;
use crate::stability::map::{too_slow, MapSpec};
use crate::stability::spectrum::{SpectrumError, MAX_INTERVALS};
use crate::variables::InputId;

/// Estimated CPU time of a map, s, past which it is refused unless the limits are lifted.
pub const MAX_MAP_SECONDS: f64 = 600.0;
/// Estimated CPU time of a map, s, past which it is refused even then (a core-day).
pub const HARD_MAX_MAP_SECONDS: f64 = 86_400.0;
/// Analyses the command line adds to a map's points: the bisection for the speed where
/// the verdict changes, for each model (two ends and at most 50 halvings).
pub const CROSSING_ANALYSES: f64 = 2.0 * 52.0;

/// The estimated CPU time of one point, s, on one core of the machine the constants were
/// measured on (docs/hardening.md): the eigenvalue solve of the generator of order
/// `order`, the root polishing and mode naming (Newton's method on the characteristic
/// matrix of `dof` coordinates in its band form, 12 roots x 32 continuation steps, `m^2`
/// for its dense products) and the dense decompositions of `m x m` matrices, with a few
/// milliseconds for the rest. An estimate within a factor of about 2 (measured at 20, 30,
/// 50 and 100 pipe elements: 15, 32, 100 and 700 ms against 16, 35, 150 and 1070).
pub fn point_seconds(dof: usize, order: usize) -> f64 {
    let (m, o) = (dof as f64, order as f64);
    3e-3 + 3.6e-9 * o.powi(3) + 3e-6 * m * m + 2e-8 * m.powi(3)
}

/// Generalized coordinates of the linearization of `params`: the bit and the upper body
/// (with the regulator's contraction, when enabled), and the distributed pipe's nodes.
fn dof(params: &Params) -> usize {
    let core = if params.regulator.enabled { 3 } else { 2 };
    let n = params.string.elements.max(1) as usize;
    core + if n >= 2 { 2 * n - 1 } else { 0 }
}

/// Checks the map of `spec` for the BM and the DR of `base` (the base with the regulator
/// locked, then unlocked), before any point is computed; see the module doc.
pub fn check_map(base: &Params, spec: &MapSpec, allow: Allow) -> Result<(), Error> {
    let (nh, nw) = (spec.hookloads.len(), spec.speeds.len());
    if nh == 0 || nw == 0 {
        return Err(Error::InvalidInput {
            name: if nh == 0 {
                "hookload"
            } else {
                "topdrive.speed"
            }
            .into(),
            value: 0.0,
            reason: "a map needs at least one hookload and one speed".into(),
        });
    }
    let points = check_grid(&[nh as u64, nw as u64], allow, "map points")?;
    for (id, axis) in [
        (InputId::Hookload, &spec.hookloads),
        (InputId::TopdriveSpeed, &spec.speeds),
    ] {
        for &x in axis.iter() {
            if let Some(why) = crate::bounds::inputs::out_of_range(id, x) {
                let name = crate::bounds::inputs::variable(id).name;
                return Err(Error::InvalidInput {
                    name: name.into(),
                    value: x,
                    reason: format!(
                        "a map's {name} {}",
                        why.split_once(": ").map_or(why.as_str(), |w| w.1)
                    ),
                });
            }
        }
    }
    let d = spec.discretization;
    if !(2..=MAX_INTERVALS).contains(&d.intervals) {
        return Err(SpectrumError::Intervals(d.intervals).into());
    }
    let models = [false, true].map(|enabled| {
        let mut p = base.clone();
        p.regulator.enabled = enabled;
        p
    });
    // A lower bound first (the least intervals), before any linearization: a string of
    // many elements is refused without the cost of linearizing it.
    let work = |order_of: &dyn Fn(usize) -> usize| -> f64 {
        let per_map: f64 = models
            .iter()
            .map(|p| point_seconds(dof(p), order_of(dof(p))))
            .sum();
        per_map * (points as f64 + CROSSING_ANALYSES / 2.0)
    };
    check_work(work(&|m| 2 * m + d.intervals), allow)?;
    // The slowest positive speed decides the intervals (they grow as 1 / speed).
    let Some(slowest) = spec
        .speeds
        .iter()
        .copied()
        .filter(|&w| w > 0.0)
        .reduce(f64::min)
    else {
        return Ok(()); // nothing drills: every point is "not drilling"
    };
    let mut intervals = d.intervals;
    for p in &models {
        for &h in &spec.hookloads {
            let Some(lin) = linearize(p, h, slowest)? else {
                continue;
            };
            if !lin.system.is_finite() {
                return Err(too_slow(p, slowest, d, SpectrumError::Degenerate));
            }
            let needed = d
                .intervals_for(&lin.system)
                .map_err(|e| too_slow(p, slowest, d, e))?;
            intervals = intervals.max(needed);
        }
    }
    check_work(work(&|m| 2 * m + intervals), allow)
}

fn check_work(seconds: f64, allow: Allow) -> Result<(), Error> {
    let what = "the map's estimated CPU time (s, from the sizes of its dense solves)";
    if seconds > HARD_MAX_MAP_SECONDS {
        return Err(allow.refused(
            what,
            G(seconds.round()),
            G(HARD_MAX_MAP_SECONDS),
            "more than a core-day: use fewer string.elements or points",
        ));
    }
    if seconds > MAX_MAP_SECONDS && !allow.large {
        return Err(allow.too_large(what, G(seconds.round()), G(MAX_MAP_SECONDS)));
    }
    Ok(())
}
