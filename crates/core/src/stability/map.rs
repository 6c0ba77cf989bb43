//! The linear verdict at a point of a grid of hookload x top-drive speed (the grid's
//! [`MapSpec`]; the command line's `stability_maps` runs the grid on all cores): the
//! spectral abscissa (the rightmost root's real part), the frequency of the rightmost
//! pair, stable or not, and the mode that decides it.

use super::linearize::{linearize, Configuration};
use super::mode::Mode;
use super::spectrum::{rightmost_roots, Discretization, Root, SpectrumError, MAX_INTERVALS};
use crate::error::Error;
use crate::model::Params;
use crate::numbers::G;

/// The grid of a map.
#[derive(Debug, Clone)]
pub struct MapSpec {
    /// Hookloads `H_0`, N.
    pub hookloads: Vec<f64>,
    /// Top-drive speeds `Omega_0`, rad/s.
    pub speeds: Vec<f64>,
    /// The generator's discretization.
    pub discretization: Discretization,
}

/// The verdict at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapPoint {
    /// Hookload `H_0`, N.
    pub hookload: f64,
    /// Top-drive speed `Omega_0`, rad/s.
    pub speed: f64,
    /// Applied weight `W_0 = W_s - H_0`, N.
    pub applied_weight: f64,
    /// Stationary rate of penetration, m/s (0: not drilling, no verdict).
    pub rop: f64,
    /// Stationary regulator contraction, m.
    pub contraction: f64,
    /// The linearized configuration (`None` when not drilling).
    pub configuration: Option<Configuration>,
    /// The rightmost root (`None` when not drilling).
    pub rightmost: Option<Root>,
    /// The rightmost torsional root (the stick-slip mode), if among the roots computed.
    pub torsional: Option<Root>,
    /// The rightmost axial root (the regenerative bit-bounce family), likewise.
    pub axial: Option<Root>,
}

impl MapPoint {
    /// Spectral abscissa, 1/s (NaN when not drilling).
    pub fn abscissa(&self) -> f64 {
        self.rightmost.map_or(f64::NAN, |r| r.growth_rate())
    }
    /// Frequency of the rightmost root, Hz (0 for a real root; NaN when not drilling).
    pub fn frequency(&self) -> f64 {
        self.rightmost.map_or(f64::NAN, |r| r.frequency())
    }
    /// True when every root lies in the open left half-plane.
    pub fn stable(&self) -> Option<bool> {
        self.rightmost.map(|r| r.growth_rate() < 0.0)
    }
    /// The rightmost root's mode.
    pub fn mode(&self) -> Option<Mode> {
        self.rightmost.map(|r| r.mode)
    }
    /// "stable", "unstable" or "not drilling".
    pub fn verdict(&self) -> &'static str {
        match self.stable() {
            Some(true) => "stable",
            Some(false) => "unstable",
            None => "not drilling",
        }
    }
}

/// Roots computed per point: enough that the torsional pendulum's root is among them
/// even where several axial roots lie to its right (low speeds).
pub const ROOTS: usize = 12;

/// The verdict for `params` at hookload `hookload` (N) and speed `speed` (rad/s).
pub fn analyse(
    params: &Params,
    hookload: f64,
    speed: f64,
    discretization: Discretization,
) -> Result<MapPoint, Error> {
    let lin = linearize(params, hookload, speed)?;
    let model = crate::model::StringModel::new(params)?;
    let applied_weight = model.weight_upper + model.weight_lower - hookload;
    let (rop, contraction, configuration, roots) = match lin {
        None => (0.0, 0.0, None, Vec::new()),
        Some(l) => (
            l.stationary.rop,
            l.stationary.contraction,
            Some(l.configuration),
            rightmost_roots(&l.system, discretization, ROOTS)
                .map_err(|e| too_slow(params, speed, discretization, e))?,
        ),
    };
    let first = |m: Mode| roots.iter().find(|r| r.mode == m).copied();
    Ok(MapPoint {
        hookload,
        speed,
        applied_weight,
        rop,
        contraction,
        configuration,
        rightmost: roots.first().copied(),
        torsional: first(Mode::Torsional),
        axial: first(Mode::Axial),
    })
}

/// The slowest top-drive speed (rad/s) at which `discretization` resolves the roots of a
/// system whose highest natural frequency is `omega` (rad/s), for a bit of `blades`
/// blades: where `per_radian omega tau + 8` reaches [`MAX_INTERVALS`] (a part in 1e3 above
/// it, for the rounding up of the count).
pub fn slowest_resolved_speed(discretization: Discretization, omega: f64, blades: i32) -> f64 {
    let delay_times_speed = 2.0 * std::f64::consts::PI / blades as f64;
    1.001 * discretization.per_radian * omega * delay_times_speed / (MAX_INTERVALS - 8) as f64
}

/// A spectrum error at speed `speed` (rad/s), worded for the map: an unresolved
/// discretization is a speed too slow for it, with the slowest one it resolves.
pub fn too_slow(
    params: &Params,
    speed: f64,
    discretization: Discretization,
    e: SpectrumError,
) -> Error {
    match e {
        SpectrumError::Unresolved { omega, .. } => {
            let slowest = slowest_resolved_speed(discretization, omega, params.bit.blades);
            Error::InvalidInput {
                name: "topdrive.speed".into(),
                value: speed,
                reason: format!(
                    "too slow for the linear stability map ({e}); the slowest speed it resolves here is {} rad/s ({} rpm)",
                    G(slowest),
                    G(slowest * 30.0 / std::f64::consts::PI)
                ),
            }
        }
        other => other.into(),
    }
}

/// The speed (rad/s) in `[lo, hi]` where the spectral abscissa crosses zero, by bisection
/// on the verdict; `None` when both ends have the same verdict.
pub fn crossing_speed(
    params: &Params,
    hookload: f64,
    lo: f64,
    hi: f64,
    discretization: Discretization,
) -> Result<Option<f64>, Error> {
    let abscissa = |w: f64| analyse(params, hookload, w, discretization).map(|p| p.abscissa());
    let (mut a, mut b) = (lo, hi);
    let (fa, fb) = (abscissa(a)?, abscissa(b)?);
    if fa.is_nan() || fb.is_nan() || fa * fb >= 0.0 {
        return Ok(None);
    }
    let sign_a = fa > 0.0;
    for _ in 0..50 {
        let m = 0.5 * (a + b);
        if (abscissa(m)? > 0.0) == sign_a {
            a = m;
        } else {
            b = m;
        }
        if b - a < 1e-6 * hi {
            break;
        }
    }
    Ok(Some(0.5 * (a + b)))
}
