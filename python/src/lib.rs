//! `drillsim._native`: the Python extension module. Thin wrappers over [`bridge`] that
//! run the library's work on a thread of its own while the interpreter's thread waits
//! without the GIL, looking for signals every 50 ms (Ctrl-C then stops the run and raises
//! `KeyboardInterrupt`), and that turn the library's typed errors into `ValueError`s
//! carrying the same message (which names the field) and any internal failure (a panic)
//! into `drillsim.InternalError`, a `RuntimeError`: never pyo3's `PanicException`, which
//! `except Exception` does not catch.

mod bridge;

use drillsim::interrupt::Stop;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::sync::mpsc;
use std::time::Duration;

pyo3::create_exception!(
    _native,
    InternalError,
    PyRuntimeError,
    "An internal failure of drillsim (a bug: please report it with the call that caused it)."
);

fn value_error(e: drillsim::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// How often the waiting thread looks for signals.
const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// Runs `work` on a thread of its own with a [`Stop`] it polls; the calling thread waits
/// without the GIL and, every [`SIGNAL_POLL`], runs the interpreter's signal handlers:
/// when one raises (Ctrl-C: `KeyboardInterrupt`), the work is asked to stop, awaited (it
/// polls every few milliseconds) and the handler's exception is raised. A panic of the
/// work is caught on its thread and raised as [`InternalError`].
fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&Stop) -> Result<T, drillsim::Error> + Send,
) -> PyResult<T> {
    let stop = Stop::new();
    std::thread::scope(|scope| {
        let (done, mut waiting) = mpsc::channel();
        let stop = &stop;
        scope.spawn(move || {
            let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(stop)));
            let _ = done.send(result);
        });
        loop {
            let (back, got) = py.detach(move || {
                let got = waiting.recv_timeout(SIGNAL_POLL);
                (waiting, got)
            });
            waiting = back;
            match got {
                Ok(Ok(result)) => return result.map_err(value_error),
                Ok(Err(panic)) => return Err(internal(panic)),
                Err(mpsc::RecvTimeoutError::Disconnected) => {
                    return Err(InternalError::new_err("the worker thread ended without a result"))
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    if let Err(signal) = py.check_signals() {
                        stop.request();
                        // The scope joins the worker, which stops at its next poll.
                        return Err(signal);
                    }
                }
            }
        }
    })
}

/// [`InternalError`] for a caught panic, with its message.
fn internal(panic: Box<dyn std::any::Any + Send>) -> PyErr {
    let text = drillsim::error::panic_text(panic.as_ref());
    InternalError::new_err(format!("internal error in drillsim: {text}"))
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

/// The text of a scenario file: a regular file of at most 16 MiB.
#[pyfunction]
fn read_scenario(path: &str) -> PyResult<String> {
    bridge::read_scenario(path).map_err(value_error)
}

/// The SI unit of every summary measure (`1`: dimensionless), from the measures' table.
#[pyfunction]
fn summary_units() -> Vec<(&'static str, &'static str)> {
    drillsim::measures::MEASURES
        .iter()
        .map(|m| (m.name, m.unit))
        .collect()
}

/// The parameters a scenario document's `bha` section derives: `{"parameters": {...}}`.
#[pyfunction]
fn bha(scenario_json: &str) -> PyResult<String> {
    bridge::bha(scenario_json).map_err(value_error)
}

/// Runs a scenario document (JSON text). Returns `(columns, values, summary_json,
/// profiles)`: `values` is the time series as little-endian f64 bytes, row-major (`None`
/// when `series` is false), `summary_json` the command line's summary document,
/// `profiles` the pipe's profiles as little-endian f64 bytes, rows of
/// [`profile_columns`].
#[pyfunction]
#[pyo3(signature = (scenario_json, series=true, allow_large=false))]
fn simulate<'py>(
    py: Python<'py>,
    scenario_json: &str,
    series: bool,
    allow_large: bool,
) -> PyResult<(Vec<String>, Option<Bound<'py, PyBytes>>, String, Bound<'py, PyBytes>)> {
    let (s, summary, profiles) = interruptible(py, |stop| {
        bridge::simulate(scenario_json, series, allow_large, stop)
    })?;
    let le = |v: &[f64]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
    let profiles = PyBytes::new(py, &le(&profiles));
    Ok(match s {
        Some(s) => (s.columns, Some(PyBytes::new(py, &le(&s.values))), summary, profiles),
        None => (Vec::new(), None, summary, profiles),
    })
}

/// The columns of a pipe profile with their SI units (`docs/model.md` 17).
#[pyfunction]
fn profile_columns() -> Vec<(&'static str, &'static str)> {
    drillsim::sim::PROFILE_COLUMNS.to_vec()
}

/// The regime map (`drillsim map`) of a scenario document: `(map.csv's text, units)`.
#[pyfunction]
#[pyo3(signature = (scenario_json, loads, wob, speeds, models, settle=None, linear=true, out=None, allow_large=false))]
#[allow(clippy::too_many_arguments)]
fn regime_map(
    py: Python<'_>,
    scenario_json: &str,
    loads: Vec<f64>,
    wob: bool,
    speeds: Vec<f64>,
    models: Vec<String>,
    settle: Option<(f64, f64, f64)>,
    linear: bool,
    out: Option<String>,
    allow_large: bool,
) -> PyResult<(String, String)> {
    interruptible(py, |stop| {
        bridge::regime_map(scenario_json, loads, wob, speeds, models, settle, linear, out, allow_large, stop)
    })
}

/// The linear stability map of BM and DR over hookloads (N) x speeds (rad/s) for a
/// scenario document: `(csv_text, units_json)`, the command line's `stability.csv`.
#[pyfunction]
#[pyo3(signature = (scenario_json, hookloads, speeds, intervals=24, allow_large=false))]
fn stability(
    py: Python<'_>,
    scenario_json: &str,
    hookloads: Vec<f64>,
    speeds: Vec<f64>,
    intervals: usize,
    allow_large: bool,
) -> PyResult<(String, String)> {
    interruptible(py, |stop| {
        bridge::stability(scenario_json, hookloads, speeds, intervals, allow_large, stop)
    })
}

/// The sweep grid of `--vary` specs over a base scenario: one JSON point per run.
#[pyfunction]
#[pyo3(signature = (base_json, specs, allow_large=false))]
fn sweep_points(
    py: Python<'_>,
    base_json: &str,
    specs: Vec<String>,
    allow_large: bool,
) -> PyResult<Vec<String>> {
    interruptible(py, |_| bridge::sweep_points(base_json, &specs, allow_large))
}

/// The whole sweep on all cores (unless `serial`), as the command line's CSV text.
#[pyfunction]
#[pyo3(signature = (base_json, specs, serial=false, allow_large=false))]
fn sweep_csv(
    py: Python<'_>,
    base_json: &str,
    specs: Vec<String>,
    serial: bool,
    allow_large: bool,
) -> PyResult<String> {
    interruptible(py, |stop| {
        bridge::sweep_csv(base_json, &specs, serial, allow_large, stop)
    })
}

/// One point of a sweep, as the command line's CSV text (header and row).
#[pyfunction]
#[pyo3(signature = (base_json, point_json, allow_large=false))]
fn sweep_case_csv(
    py: Python<'_>,
    base_json: &str,
    point_json: &str,
    allow_large: bool,
) -> PyResult<String> {
    interruptible(py, |stop| {
        bridge::sweep_case_csv(base_json, point_json, allow_large, stop)
    })
}

/// Raises [`InternalError`] from a panic inside the library, as any internal failure
/// would: for the tests of that path (no input of the other functions is known to reach
/// one).
#[pyfunction]
fn _panic_for_tests(py: Python<'_>) -> PyResult<()> {
    interruptible(py, |_| -> Result<(), drillsim::Error> {
        panic!("a deliberate panic")
    })
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(variables, m)?)?;
    m.add_function(wrap_pyfunction!(read_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(bha, m)?)?;
    m.add_function(wrap_pyfunction!(summary_units, m)?)?;
    m.add_function(wrap_pyfunction!(profile_columns, m)?)?;
    m.add_function(wrap_pyfunction!(regime_map, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_points, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_csv, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_case_csv, m)?)?;
    m.add_function(wrap_pyfunction!(stability, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_for_tests, m)?)?;
    m.add("InternalError", m.py().get_type::<InternalError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
