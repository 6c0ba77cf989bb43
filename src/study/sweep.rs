//! `drillsim sweep`: one base scenario and one or more varied names (any parameter or
//! constant input of the FMI variable list), e.g. `--vary hookload=370e3:440e3:8
//! --vary regulator.enabled=false,true`: the grid of all combinations, one summary row
//! per run in a CSV.

use crate::driver::RunReport;
use crate::error::Error;
use crate::scenario::Scenario;
use crate::tables::quoted;
use serde_json::Value;
use std::io::Write;

/// One varied name and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// FMI name.
    pub name: String,
    /// Values as JSON scalars.
    pub values: Vec<Value>,
}

fn err(spec: &str, message: impl Into<String>) -> Error {
    Error::Scenario {
        field: format!("--vary {spec}"),
        message: message.into(),
    }
}

impl Vary {
    /// Parses `name=start:stop:count` (evenly spaced, both ends included) or
    /// `name=v1,v2,...` (numbers, true/false).
    pub fn parse(spec: &str) -> Result<Vary, Error> {
        let (name, rest) = spec
            .split_once('=')
            .ok_or_else(|| err(spec, "must be name=start:stop:count or name=v1,v2,..."))?;
        let name = name.trim();
        if !crate::scenario::is_settable(name) {
            return Err(err(spec, format!("unknown name `{name}`")));
        }
        let scalar = |s: &str| -> Result<Value, Error> {
            serde_json::from_str::<Value>(s.trim())
                .ok()
                .filter(|v| v.is_number() || v.is_boolean())
                .ok_or_else(|| err(spec, format!("`{s}` is not a number or true/false")))
        };
        let parts: Vec<&str> = rest.split(':').collect();
        let values = if parts.len() == 3 {
            let (a, b) = (scalar(parts[0])?, scalar(parts[1])?);
            let n: usize = parts[2]
                .trim()
                .parse()
                .map_err(|_| err(spec, "the count must be a whole number"))?;
            let (a, b) = (
                a.as_f64()
                    .ok_or_else(|| err(spec, "a range needs numbers"))?,
                b.as_f64()
                    .ok_or_else(|| err(spec, "a range needs numbers"))?,
            );
            if n < 2 {
                return Err(err(spec, "a range needs a count of at least 2"));
            }
            (0..n)
                .map(|k| Value::from(a + (b - a) * k as f64 / (n - 1) as f64))
                .collect()
        } else if parts.len() == 1 {
            rest.split(',').map(scalar).collect::<Result<Vec<_>, _>>()?
        } else {
            return Err(err(spec, "must be name=start:stop:count or name=v1,v2,..."));
        };
        Ok(Vary {
            name: name.to_string(),
            values,
        })
    }
}

/// One point of the grid: the varied values and the scenario they make.
#[derive(Debug, Clone)]
pub struct Case {
    /// `(name, value)` of every varied name.
    pub point: Vec<(String, Value)>,
    /// The base scenario with those values set.
    pub scenario: Scenario,
}

/// All combinations of the varied values (the last name varies fastest), each validated.
pub fn expand(base: &Scenario, varies: &[Vary]) -> Result<Vec<Case>, Error> {
    let mut cases = vec![Case {
        point: Vec::new(),
        scenario: base.clone(),
    }];
    for vary in varies {
        let mut next = Vec::with_capacity(cases.len() * vary.values.len());
        for case in &cases {
            for value in &vary.values {
                let mut c = case.clone();
                c.scenario.set(&vary.name, value)?;
                c.point.push((vary.name.clone(), value.clone()));
                next.push(c);
            }
        }
        cases = next;
    }
    for c in &cases {
        c.scenario.validate()?;
        // Each case is a simulation: the chain's scheme and step limit too.
        crate::model::pipe::check_chain_step(&c.scenario.params)?;
    }
    Ok(cases)
}

/// Runs every case (no time series kept).
pub fn run(cases: &[Case], serial: bool) -> Vec<Result<RunReport, Error>> {
    run_until(cases, serial, &crate::interrupt::NEVER)
}

/// [`run`] that stops soon after `stop` is requested: the runs under way end, the rest do
/// not start, each with [`Error::Interrupted`].
pub fn run_until(
    cases: &[Case],
    serial: bool,
    stop: &crate::interrupt::Stop,
) -> Vec<Result<RunReport, Error>> {
    super::run_cases(cases, serial, "sweep", |c| {
        crate::driver::run_until(&c.scenario, stop, |_, _| Ok(()))
    })
}

/// The summary columns of the CSV, after the varied names.
pub const COLUMNS: &[&str] = &[
    "avg_rop",
    "efficiency",
    "cutting_force_ratio",
    "contact_force_ratio",
    "mse",
    "stick_fraction",
    "off_bottom_fraction",
    "doc_limited_fraction",
    "impact_rate",
    "mean_impact_impulse",
    "jammed_fraction",
    "severity",
    "applied_weight",
    "mean_wob",
    "mean_tob",
    "energy_input",
    "energy_residual",
    "regime",
    "warnings",
    "error",
];

/// Writes one row per case.
pub fn write_csv(
    out: &mut impl Write,
    cases: &[Case],
    results: &[Result<RunReport, Error>],
) -> std::io::Result<()> {
    let names: Vec<&str> = cases.first().map_or(Vec::new(), |c| {
        c.point.iter().map(|(n, _)| n.as_str()).collect()
    });
    writeln!(
        out,
        "{}",
        names
            .iter()
            .chain(COLUMNS)
            .copied()
            .collect::<Vec<_>>()
            .join(",")
    )?;
    for (case, result) in cases.iter().zip(results) {
        let mut row: Vec<String> = case.point.iter().map(|(_, v)| v.to_string()).collect();
        match result {
            Ok(r) => {
                let s = &r.summary;
                let mse = s.mse.map_or(String::new(), |m| m.to_string());
                row.extend([
                    s.avg_rop.to_string(),
                    s.efficiency.to_string(),
                    s.cutting_force_ratio.to_string(),
                    s.contact_force_ratio.to_string(),
                    mse,
                    s.stick_fraction.to_string(),
                    s.off_bottom_fraction.to_string(),
                    s.doc_limited_fraction.to_string(),
                    s.impact_rate.to_string(),
                    s.mean_impact_impulse.to_string(),
                    s.jammed_fraction.to_string(),
                    s.severity.to_string(),
                    s.applied_weight.to_string(),
                    s.mean_wob.to_string(),
                    s.mean_tob.to_string(),
                    r.energy.input().to_string(),
                    r.energy.residual().to_string(),
                    super::regimes::classify::classify(s).label().to_string(),
                    quoted(&r.warnings.join("; ")),
                    String::new(),
                ]);
            }
            Err(e) => {
                row.extend(std::iter::repeat_n(String::new(), COLUMNS.len() - 1));
                row.push(quoted(&e.to_string()));
            }
        }
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}
