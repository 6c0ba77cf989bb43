//! A stability map's points in parallel: [`analyse`] at every point of a [`MapSpec`]'s grid
//! on all cores, with a progress bar (the runner of `crate::parallel`; the analysis itself
//! is the core's `stability`).

use crate::error::Error;
use crate::model::Params;
use crate::stability::map::analyse;
use crate::stability::{MapPoint, MapSpec};

/// The map over `spec`'s grid (speed varies fastest), in parallel unless `serial`, with a
/// progress bar labelled `label`.
pub fn stability_map(
    params: &Params,
    spec: &MapSpec,
    serial: bool,
    label: &str,
) -> Result<Vec<MapPoint>, Error> {
    stability_map_until(params, spec, serial, label, &crate::interrupt::NEVER)
}

/// [`stability_map`] that stops with [`Error::Interrupted`] soon after `stop` is
/// requested (it is polled before each point).
pub fn stability_map_until(
    params: &Params,
    spec: &MapSpec,
    serial: bool,
    label: &str,
    stop: &crate::interrupt::Stop,
) -> Result<Vec<MapPoint>, Error> {
    let cases: Vec<(f64, f64)> = spec
        .hookloads
        .iter()
        .flat_map(|&h| spec.speeds.iter().map(move |&w| (h, w)))
        .collect();
    crate::parallel::run_cases(&cases, serial, label, |&(h, w)| {
        stop.check()?;
        analyse(params, h, w, spec.discretization)
    })
    .into_iter()
    .collect()
}
