//! Scenario files: a run's duration, output interval, averaging window, parameters and
//! inputs, named with the FMI variable names of [`crate::variables`]. Every field is
//! optional; an unknown name or a bad value is an error that names the field's JSON path.
//!
//! ```json
//! {"duration": 60, "output_interval": 0.01, "window": [10, 60],
//!  "parameters": {"regulator.enabled": false},
//!  "inputs": {"hookload": 420e3, "topdrive.speed": [[0, 8.3776], [30, 6.0]]}}
//! ```

use crate::error::Error;
use crate::inputs::InputSignal;
use crate::model::Params;
use crate::numbers::G;
use crate::sim::Simulation;
use crate::variables::{
    self, Access, Causality, InputId, DEFAULT_HOOKLOAD, DEFAULT_TOPDRIVE_SPEED,
};
use serde_json::{Map, Value};

pub mod bha;
pub mod quantity;
pub mod stop;
pub use stop::StopRules;

/// The top-level fields of a scenario document.
const FIELDS: [&str; 8] = [
    "bha",
    "duration",
    "output_interval",
    "window",
    "parameters",
    "inputs",
    "stop",
    "profiles",
];

/// The most profiles a run records (each is `string.elements + 1` rows).
pub const MAX_PROFILES: usize = 10_000;
/// The scenario's name for the applied weight `W_0` (what the driller reads as WOB), in
/// place of the hookload: an input of scenarios, `--set`, sweeps and Python, not of the
/// FMUs (a co-simulation drives the hookload).
pub const WOB: &str = "wob";

/// Whether `name` is one [`Scenario::set`] takes: a variable, or [`WOB`].
pub fn is_settable(name: &str) -> bool {
    name == WOB || variables::by_name(name).is_some()
}

/// A parsed scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Simulated duration, s. Default 60.
    pub duration: f64,
    /// Interval between output rows, s. Default 0.01.
    pub output_interval: f64,
    /// Averaging window `(start, end)`, s. Default: the whole run.
    pub window: Option<(f64, f64)>,
    /// Parameters (validated).
    pub params: Params,
    /// Hookload signal. Default 420 kN.
    pub hookload: InputSignal,
    /// Top-drive speed signal. Default 80 rpm.
    pub topdrive_speed: InputSignal,
    /// The top drive's motor torque signal (`topdrive.mode = torque`). Default 0.
    pub topdrive_torque: InputSignal,
    /// The applied weight `W_0` (`wob`), N, when given instead of the hookload: the
    /// hookload is then the string's buoyed weight less it ([`Scenario::hookload_signal`]).
    pub applied_weight: Option<InputSignal>,
    /// When a bit run ends before `duration` (none by default).
    pub stop: StopRules,
    /// The parameters a `bha` section derived, by FMI name (empty without one): they
    /// follow from the dimensions, so setting one of them is refused (the dampers excepted).
    pub bha: Vec<crate::model::bha::Derived>,
    /// Times at which the run records the pipe's profile along the hole, s, ascending
    /// (`docs/model.md` 17; each at the first output row at or after it). Default none.
    pub profiles: Vec<f64>,
}

impl Default for Scenario {
    /// The built-in default scenario: DR, `docs/model.md` 9's defaults, 60 s.
    fn default() -> Self {
        Scenario {
            duration: 60.0,
            output_interval: 0.01,
            window: None,
            params: Params::default(),
            hookload: InputSignal::constant(DEFAULT_HOOKLOAD),
            topdrive_speed: InputSignal::constant(DEFAULT_TOPDRIVE_SPEED),
            topdrive_torque: InputSignal::constant(0.0),
            applied_weight: None,
            stop: StopRules::default(),
            bha: Vec::new(),
            profiles: Vec::new(),
        }
    }
}

fn err(field: impl Into<String>, message: impl Into<String>) -> Error {
    Error::Scenario {
        field: field.into(),
        message: message.into(),
    }
}

fn number(field: &str, v: &Value) -> Result<f64, Error> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        Some(_) => Err(err(field, "must be a finite number")),
        None => Err(err(field, format!("must be a number, not {}", kind(v)))),
    }
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a Boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

fn object<'a>(field: &str, v: &'a Value) -> Result<&'a Map<String, Value>, Error> {
    v.as_object()
        .ok_or_else(|| err(field, format!("must be an object, not {}", kind(v))))
}

/// Sets one parameter by its FMI name from a JSON value; `field` is the path for errors.
pub fn set_parameter(
    params: &mut Params,
    name: &str,
    value: &Value,
    field: &str,
) -> Result<(), Error> {
    let var = variables::by_name(name).ok_or_else(|| {
        let hint = crate::suggest::did_you_mean(name, variables::VARIABLES.iter().map(|v| v.name));
        err(field, format!("unknown parameter `{name}`{hint}"))
    })?;
    match var.access {
        Access::RealParam(_, set) => set(params, number(field, value)?),
        Access::IntParam(_, set) if var.enumeration.is_some() && value.is_string() => {
            // An Enumeration by its item's name (`"controller"`), as the model
            // descriptions name them.
            let given = value.as_str().expect("a string");
            let items = var.items();
            let item = items.iter().find(|i| i.name == given).ok_or_else(|| {
                let names: Vec<String> = items
                    .iter()
                    .map(|i| format!("{} ({})", i.value, i.name))
                    .collect();
                err(
                    field,
                    format!("`{given}` is not one of its items: {}", names.join(", ")),
                )
            })?;
            set(params, item.value)
        }
        Access::IntParam(_, set) => {
            let x = number(field, value)?;
            if x.fract() != 0.0 || x.abs() > i32::MAX as f64 {
                return Err(err(field, "must be an integer"));
            }
            set(params, x as i32)
        }
        Access::BoolParam(_, set) => set(
            params,
            value
                .as_bool()
                .ok_or_else(|| err(field, format!("must be true or false, not {}", kind(value))))?,
        ),
        Access::StringParam(_, set) => match value {
            Value::String(s) => set(params, s.clone()),
            // A formation, a survey or a table may be written inline as JSON.
            Value::Object(_) | Value::Array(_) => set(params, value.to_string()),
            _ => return Err(err(field, format!("must be a string, not {}", kind(value)))),
        },
        _ => {
            let what = if var.causality() == Causality::Input {
                "an input: give it under `inputs`"
            } else {
                "an output"
            };
            return Err(err(field, format!("`{name}` is {what}, not a parameter")));
        }
    }
    Ok(())
}

/// An input signal from a number (constant) or a table `[[t, value], ...]`.
pub fn parse_signal(field: &str, v: &Value) -> Result<InputSignal, Error> {
    match v {
        Value::Array(rows) => {
            if rows.is_empty() {
                return Err(err(field, "a table needs at least one [time, value] row"));
            }
            let mut points = Vec::with_capacity(rows.len());
            for (i, row) in rows.iter().enumerate() {
                let f = format!("{field}[{i}]");
                let pair = row
                    .as_array()
                    .filter(|r| r.len() == 2)
                    .ok_or_else(|| err(&f, "must be a [time, value] pair"))?;
                let t = number(&format!("{f}[0]"), &pair[0])?;
                let x = number(&format!("{f}[1]"), &pair[1])?;
                if let Some(&(t_prev, _)) = points.last() {
                    if t < t_prev {
                        return Err(err(&f, format!("time {} comes before the previous row's {}: times must not decrease", G(t), G(t_prev))));
                    }
                }
                points.push((t, x));
            }
            Ok(InputSignal::Table(points))
        }
        _ => Ok(InputSignal::constant(number(field, v)?)),
    }
}

impl Scenario {
    /// Parses a scenario document.
    pub fn parse(text: &str) -> Result<Scenario, Error> {
        // A document of any face is capped at what a scenario file may hold.
        crate::bounds::check_document("(document)", text)?;
        let doc: Value = crate::json::parse(text).map_err(|e| {
            err(
                "(document)",
                format!(
                    "not valid JSON at line {} column {}: {e}",
                    e.line(),
                    e.column()
                ),
            )
        })?;
        let top = object("(document)", &doc)?;
        let mut sc = Scenario::default();
        for (key, value) in top {
            match key.as_str() {
                // Applied after the parameters, whatever the order of the keys.
                "bha" => {}
                "duration" => sc.duration = number("duration", value)?,
                "output_interval" => sc.output_interval = number("output_interval", value)?,
                "stop" => sc.stop = StopRules::parse(value)?,
                "profiles" => {
                    let times = value.as_array().ok_or_else(|| {
                        err("profiles", "must be an array of times [t, ...] in seconds")
                    })?;
                    sc.profiles = times
                        .iter()
                        .enumerate()
                        .map(|(i, t)| number(&format!("profiles[{i}]"), t))
                        .collect::<Result<_, _>>()?;
                }
                "window" => {
                    let pair = value
                        .as_array()
                        .filter(|a| a.len() == 2)
                        .ok_or_else(|| err("window", "must be [start, end] in seconds"))?;
                    sc.window = Some((
                        number("window[0]", &pair[0])?,
                        number("window[1]", &pair[1])?,
                    ));
                }
                "parameters" => {
                    for (name, v) in object("parameters", value)? {
                        set_parameter(&mut sc.params, name, v, &format!("parameters.{name}"))?;
                    }
                }
                "inputs" => {
                    let inputs = object("inputs", value)?;
                    if inputs.contains_key(WOB) && inputs.contains_key("hookload") {
                        return Err(err(
                            "inputs.wob",
                            "give the hookload or the weight on bit, not both (the one follows from the other and the string's weight)",
                        ));
                    }
                    for (name, v) in inputs {
                        let field = format!("inputs.{name}");
                        let signal = parse_signal(&field, v)?;
                        if name == WOB {
                            sc.applied_weight = Some(signal);
                            continue;
                        }
                        match variables::by_name(name).map(|v| v.access) {
                            Some(Access::Input(InputId::Hookload, _)) => sc.hookload = signal,
                            Some(Access::Input(InputId::TopdriveSpeed, _)) => {
                                sc.topdrive_speed = signal
                            }
                            Some(Access::Input(InputId::TopdriveTorque, _)) => {
                                sc.topdrive_torque = signal
                            }
                            _ => {
                                let hint =
                                    crate::suggest::did_you_mean(name, variables::input_names());
                                return Err(err(
                                    field,
                                    format!(
                                        "unknown input `{name}`{hint} (the inputs are {})",
                                        variables::input_list()
                                    ),
                                ));
                            }
                        }
                    }
                }
                other => {
                    let field = if other.is_empty() {
                        "\"\" (an empty key)"
                    } else {
                        other
                    };
                    let hint = crate::suggest::did_you_mean(other, FIELDS);
                    return Err(err(field, format!("unknown field{hint} (expected bha, duration, output_interval, window, parameters, inputs, stop or profiles)")));
                }
            }
        }
        if let Some(b) = top.get("bha") {
            let given = top.get("parameters").and_then(Value::as_object);
            sc.apply_bha(b, |name| given.is_some_and(|g| g.contains_key(name)))?;
        }
        sc.validate()?;
        Ok(sc)
    }

    /// Reads and parses a scenario file: a regular file of at most
    /// [`crate::bounds::MAX_SCENARIO_BYTES`] (so that `/dev/zero`, a FIFO or a mistaken
    /// multi-gigabyte file is refused, not read until memory runs out or waited on).
    pub fn from_file(path: &std::path::Path) -> Result<Scenario, Error> {
        let text = crate::bounds::read_text(path, crate::bounds::MAX_SCENARIO_BYTES)?;
        Scenario::parse(&text)
    }

    /// Sets one parameter, or one input to a constant, by its FMI name (or the applied
    /// weight by [`WOB`]); `value` is JSON (`false`, `420e3`, ...). Call
    /// [`Scenario::validate`] after the last change.
    pub fn set(&mut self, name: &str, value: &Value) -> Result<(), Error> {
        if name == WOB {
            self.applied_weight = Some(InputSignal::constant(number(name, value)?));
            return Ok(());
        }
        match variables::by_name(name).map(|v| v.access) {
            Some(Access::Input(id, _)) => {
                let signal = InputSignal::constant(number(name, value)?);
                match id {
                    InputId::Hookload => self.set_hookload(signal),
                    InputId::TopdriveSpeed => self.topdrive_speed = signal,
                    InputId::TopdriveTorque => self.topdrive_torque = signal,
                }
                Ok(())
            }
            _ => {
                let derived = self.bha.iter().any(|(n, _)| *n == name);
                if derived && !crate::model::bha::Bha::is_damper(name) {
                    return Err(err(
                        name,
                        "follows from the scenario's bha section: change the dimensions there",
                    ));
                }
                set_parameter(&mut self.params, name, value, name)
            }
        }
    }

    /// Derives the parameters of the `bha` section `v` into the scenario. A derived
    /// parameter the scenario's `parameters` also give (`given`) is refused, naming both,
    /// unless it is a damper (the given one stands) or has the derived value.
    fn apply_bha(&mut self, v: &Value, given: impl Fn(&str) -> bool) -> Result<(), Error> {
        let numeric = |p: &Params, name: &str| match variables::by_name(name).map(|v| v.access) {
            Some(Access::RealParam(get, _)) => Some(get(p)),
            Some(Access::IntParam(get, _)) => Some(get(p) as f64),
            _ => None,
        };
        let mut applied = Vec::new();
        for (name, value) in bha::parse(v, &self.params)?.parameters() {
            let current = numeric(&self.params, name);
            if given(name) && crate::model::bha::Bha::is_damper(name) {
                applied.push((name, current.expect("a damper is a number")));
                continue;
            }
            if given(name) && current != Some(value) {
                return Err(err(
                    format!("parameters.{name}"),
                    "follows from the bha section: give the dimensions there, or drop the bha",
                ));
            }
            set_parameter(
                &mut self.params,
                name,
                &Value::from(value),
                &format!("bha ({name})"),
            )?;
            applied.push((name, value));
        }
        self.bha = applied;
        Ok(())
    }

    /// The profile times: within the run, ascending, not too many, and a pipe to profile.
    fn check_profiles(&self) -> Result<(), Error> {
        if self.profiles.is_empty() {
            return Ok(());
        }
        if self.params.string.elements < 2 {
            return Err(err(
                "profiles",
                "need string.elements >= 2: the lumped pipe has no nodes along the hole",
            ));
        }
        if self.profiles.len() > MAX_PROFILES {
            return Err(err(
                "profiles",
                format!("{} times, more than {MAX_PROFILES}", self.profiles.len()),
            ));
        }
        for (i, &t) in self.profiles.iter().enumerate() {
            let field = format!("profiles[{i}]");
            if !(0.0..=self.duration).contains(&t) {
                return Err(err(
                    field,
                    format!("{} s is outside the run [0, {}] s", G(t), G(self.duration)),
                ));
            }
            if i > 0 && t <= self.profiles[i - 1] {
                return Err(err(field, "the times must increase"));
            }
            // Each is taken at the first output row at or after it (the driver's rows).
            let row = |t: f64| (t / self.output_interval - 1e-9).ceil();
            if i > 0 && row(t) == row(self.profiles[i - 1]) {
                return Err(err(
                    field,
                    format!(
                        "{} s falls on the same output row as {} s before it (output_interval {} s): \
                         a profile is taken at the first row at or after its time",
                        G(t),
                        G(self.profiles[i - 1]),
                        G(self.output_interval)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Checks the run settings and every parameter; errors name the field.
    pub fn validate(&self) -> Result<(), Error> {
        // Written so that NaN fails too (a flag can carry one; a file cannot).
        if !(self.duration > 0.0 && self.duration.is_finite()) {
            return Err(err(
                "duration",
                "must be a positive finite number of seconds",
            ));
        }
        if !(self.output_interval > 0.0 && self.output_interval.is_finite()) {
            return Err(err(
                "output_interval",
                "must be a positive finite number of seconds",
            ));
        }
        if self.output_interval > self.duration {
            return Err(err("output_interval", "must not exceed duration"));
        }
        if let Some((a, b)) = self.window {
            if a < 0.0 || b <= a {
                return Err(err("window", "must satisfy 0 <= start < end"));
            }
            // A window past the end would average nothing and report zeros.
            if b > self.duration {
                return Err(err(
                    "window",
                    format!(
                        "[{}, {}] ends after the duration {} s: it must lie within [0, duration]",
                        G(a),
                        G(b),
                        G(self.duration)
                    ),
                ));
            }
        }
        self.check_profiles()?;
        // Every value an input takes lies in its range (a table's rows bound it).
        crate::bounds::inputs::check_signal(InputId::Hookload, &self.hookload, "inputs.hookload")?;
        if let Some(w) = &self.applied_weight {
            self.check_applied_weight(w)?;
        }
        crate::bounds::inputs::check_signal(
            InputId::TopdriveSpeed,
            &self.topdrive_speed,
            "inputs.topdrive.speed",
        )?;
        crate::bounds::inputs::check_signal(
            InputId::TopdriveTorque,
            &self.topdrive_torque,
            "inputs.topdrive.torque",
        )?;
        self.params.validate().map_err(|e| match e {
            Error::InvalidParameter {
                name,
                value,
                reason,
            } => err(
                format!("parameters.{name}"),
                format!("{}: {reason}", G(value)),
            ),
            // Formation and profile documents name their own inner field.
            Error::Scenario { field, message } => err(format!("parameters.{field}"), message),
            other => other,
        })?;
        // After the parameters: a rule's reach depends on them.
        self.stop.validate(self)
    }

    /// Sets the hookload signal, in place of an applied weight if one was given.
    pub fn set_hookload(&mut self, signal: InputSignal) {
        self.hookload = signal;
        self.applied_weight = None;
    }

    /// The string's buoyed weight `W_s`, N: what the hookload and the applied weight add up
    /// to at rest (in an inclined well, its axial components, section 4 of docs/model.md;
    /// along a survey's hole, each body's, section 17).
    pub fn string_weight(&self) -> f64 {
        if let Ok(Some(c)) = crate::model::pipe::ChainModel::new(&self.params) {
            if let Some((upper, lower)) = c.along_hole_weights() {
                return upper + lower;
            }
        }
        let (upper, lower) = crate::model::well::axial_weights(&self.params);
        upper + lower
    }

    /// The hookload the run takes: the hookload signal, or `W_s - W_0` of the applied
    /// weight, row by row.
    pub fn hookload_signal(&self) -> InputSignal {
        let Some(w) = &self.applied_weight else {
            return self.hookload.clone();
        };
        let ws = self.string_weight();
        match w {
            InputSignal::Linear { value, slope, from } => InputSignal::Linear {
                value: ws - value,
                slope: -slope,
                from: *from,
            },
            InputSignal::Table(points) => {
                InputSignal::Table(points.iter().map(|&(t, x)| (t, ws - x)).collect())
            }
        }
    }

    /// Refuses an applied weight that is negative (the bit would hang off bottom) or
    /// exceeds the string's weight (the hookload would be negative), naming `inputs.wob`.
    fn check_applied_weight(&self, w: &InputSignal) -> Result<(), Error> {
        let ws = self.string_weight();
        let values: Vec<f64> = match w {
            InputSignal::Linear { value, .. } => vec![*value],
            InputSignal::Table(points) => points.iter().map(|p| p.1).collect(),
        };
        for x in values {
            if !(x >= 0.0) {
                return Err(err(
                    "inputs.wob",
                    format!("{} N: the weight on bit must not be negative (a hookload above the string's weight lifts the bit off bottom; give the hookload for that)", G(x)),
                ));
            }
            if !(x <= ws) {
                return Err(err(
                    "inputs.wob",
                    format!(
                        "{} N exceeds the string's buoyed weight, {} N: no hookload gives it",
                        G(x),
                        G(ws)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// A simulation at the scenario's initial state, with its averaging window set.
    pub fn build(&self) -> Result<Simulation, Error> {
        let mut sim = Simulation::new(
            self.params.clone(),
            self.hookload_signal(),
            self.topdrive_speed.clone(),
        )?;
        sim.set_topdrive_torque(self.topdrive_torque.clone())?;
        let (a, b) = self.window.unwrap_or((0.0, self.duration));
        sim.set_window(a, b);
        Ok(sim)
    }
}
