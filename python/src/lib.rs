//! `drillsim._native`: the Python extension module. Thin wrappers over [`bridge`] that
//! release the GIL while the simulation runs and turn the library's typed errors into
//! `ValueError`s carrying the same message (which names the field).

mod bridge;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyBytes;

fn value_error(e: drillsim::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

type VariableRow = (
    &'static str,
    &'static str,
    &'static str,
    &'static str,
    &'static str,
    f64,
    &'static str,
);

/// The variable table: a list of `(name, causality, type, unit, display unit, display
/// factor, description)`, with `display = factor * SI value`.
#[pyfunction]
fn variables() -> Vec<VariableRow> {
    bridge::variable_table()
        .into_iter()
        .map(|v| {
            let (display, factor) = v.display;
            (
                v.name,
                v.causality,
                v.var_type,
                v.unit,
                display,
                factor,
                v.description,
            )
        })
        .collect()
}

/// Runs a scenario document (JSON text). Returns `(columns, values, summary_json)`:
/// `values` is the time series as little-endian f64 bytes, row-major (`None` when
/// `series` is false), `summary_json` the command line's summary document.
#[pyfunction]
#[pyo3(signature = (scenario_json, series=true))]
fn simulate<'py>(
    py: Python<'py>,
    scenario_json: &str,
    series: bool,
) -> PyResult<(Vec<String>, Option<Bound<'py, PyBytes>>, String)> {
    let (s, summary) = py
        .detach(|| bridge::simulate(scenario_json, series))
        .map_err(value_error)?;
    Ok(match s {
        Some(s) => {
            let bytes: Vec<u8> = s.values.iter().flat_map(|x| x.to_le_bytes()).collect();
            (s.columns, Some(PyBytes::new(py, &bytes)), summary)
        }
        None => (Vec::new(), None, summary),
    })
}

/// The linear stability map of BM and DR over hookloads (N) x speeds (rad/s) for a
/// scenario document: `(csv_text, units_json)`, the command line's `stability.csv`.
#[pyfunction]
#[pyo3(signature = (scenario_json, hookloads, speeds, intervals=24))]
fn stability(
    py: Python<'_>,
    scenario_json: &str,
    hookloads: Vec<f64>,
    speeds: Vec<f64>,
    intervals: usize,
) -> PyResult<(String, String)> {
    py.detach(|| bridge::stability(scenario_json, hookloads, speeds, intervals))
        .map_err(value_error)
}

/// The sweep grid of `--vary` specs over a base scenario: one JSON point per run.
#[pyfunction]
fn sweep_points(py: Python<'_>, base_json: &str, specs: Vec<String>) -> PyResult<Vec<String>> {
    py.detach(|| bridge::sweep_points(base_json, &specs))
        .map_err(value_error)
}

/// The whole sweep on all cores (unless `serial`), as the command line's CSV text.
#[pyfunction]
#[pyo3(signature = (base_json, specs, serial=false))]
fn sweep_csv(
    py: Python<'_>,
    base_json: &str,
    specs: Vec<String>,
    serial: bool,
) -> PyResult<String> {
    py.detach(|| bridge::sweep_csv(base_json, &specs, serial))
        .map_err(value_error)
}

/// One point of a sweep, as the command line's CSV text (header and row).
#[pyfunction]
fn sweep_case_csv(py: Python<'_>, base_json: &str, point_json: &str) -> PyResult<String> {
    py.detach(|| bridge::sweep_case_csv(base_json, point_json))
        .map_err(value_error)
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(variables, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_points, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_csv, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_case_csv, m)?)?;
    m.add_function(wrap_pyfunction!(stability, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
