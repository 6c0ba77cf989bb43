//! `drillsim map`: the regime map over weight on bit (or hookload) x top-drive speed for
//! the user's scenario ([`crate::study::map`]). A grid is `start:stop:count`, in SI or with
//! its unit after a space: `--wob "10:50:9 klbf"`, `--wob "50:250:9 kN"`.

use super::stability::{range_in, FORCE, RPM_UNIT};
use crate::error::Error;
use crate::scenario::Scenario;
use crate::study::map::{Load, Model, Request};
use clap::Args;
use std::path::PathBuf;

/// Flags of `drillsim map`.
#[derive(Args, Debug)]
pub struct MapArgs {
    /// Base scenario JSON file (a `bha` for the user's string; default: the built-in
    /// defaults). The map sets the load, the speed and (unless `--models scenario`) the
    /// regulator itself.
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Sets a parameter of the base, `name=value` (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Weights on bit `start:stop:count`: N, or with a unit (N, kN, lbf, klbf, tf).
    #[arg(long, conflicts_with = "hookload", allow_hyphen_values = true)]
    pub wob: Option<String>,
    /// Hookloads `start:stop:count` in place of `--wob`: N, or with a unit.
    #[arg(long, allow_hyphen_values = true)]
    pub hookload: Option<String>,
    /// Top-drive speeds `start:stop:count`, rpm.
    #[arg(long, default_value = "40:200:9", allow_hyphen_values = true)]
    pub rpm: String,
    /// The strings: `bm`, `dr`, both (`bm,dr`, the default), or `scenario` (the base's
    /// own `regulator.enabled`).
    #[arg(long, default_value = "bm,dr", value_delimiter = ',')]
    pub models: Vec<String>,
    /// Settling `transient:window:longest`, s: the transient dropped, then a window
    /// doubling until the averages change by less than 1 %. Default `auto`: 20, 14 and 28
    /// periods of the string's torsional pendulum (56:39:78 at the defaults).
    #[arg(long, default_value = "auto")]
    pub settle: String,
    /// Leave out the linear stability analysis (and its boundary).
    #[arg(long)]
    pub no_linear: bool,
    /// Output folder.
    #[arg(long, default_value = "out/map")]
    pub out: PathBuf,
    /// One run at a time (default: all cores).
    #[arg(long)]
    pub serial: bool,
    /// Lifts the limit on map points (1e4).
    #[arg(long)]
    pub allow_large: bool,
}

fn flag(flag: &str, value: &str, message: impl Into<String>) -> Error {
    Error::Flag {
        flag: format!("--{flag} {value}"),
        message: message.into(),
    }
}

/// The request of the flags, on the base scenario `sc`.
pub fn request(args: &MapArgs, sc: &Scenario) -> Result<Request, Error> {
    let load = match (&args.wob, &args.hookload) {
        (Some(w), _) => Load::Wob(range_in("wob", w, FORCE)?),
        (None, Some(h)) => Load::Hookload(range_in("hookload", h, FORCE)?),
        (None, None) => {
            return Err(Error::Flag {
                flag: "--wob".into(),
                message: "give the grid's weights on bit (--wob start:stop:count, e.g. \"50:250:9 kN\") or hookloads (--hookload)".into(),
            })
        }
    };
    let speeds: Vec<f64> = range_in("rpm", &args.rpm, RPM_UNIT)?
        .into_iter()
        .map(|r| r * std::f64::consts::PI / 30.0)
        .collect();
    let mut models = Vec::new();
    for m in &args.models {
        let model = match m.trim() {
            "bm" | "BM" => Model::Bm,
            "dr" | "DR" => Model::Dr,
            "scenario" => Model::AsGiven,
            other => return Err(flag("models", other, "is not bm, dr or scenario")),
        };
        models.push(model);
    }
    if args.settle == "auto" {
        return Ok(Request {
            load,
            speeds,
            models,
            settle: crate::study::map::settle_for(sc),
            linear: !args.no_linear,
        });
    }
    let parts: Vec<f64> = args
        .settle
        .split(':')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| {
            flag(
                "settle",
                &args.settle,
                "must be transient:window:longest in seconds",
            )
        })?;
    let settle = match parts[..] {
        [t, w, l] => (t, w, l),
        _ => {
            return Err(flag(
                "settle",
                &args.settle,
                "must be transient:window:longest in seconds",
            ))
        }
    };
    Ok(Request {
        load,
        speeds,
        models,
        settle,
        linear: !args.no_linear,
    })
}

/// Runs `drillsim map`.
pub fn run(args: &MapArgs) -> Result<String, Error> {
    let mut sc = match &args.scenario {
        Some(path) => Scenario::from_file(path)?,
        None => Scenario::default(),
    };
    for spec in &args.set {
        let f = format!("--set {spec}");
        let (name, value) = super::simulate::parse_set(spec)?;
        if ["hookload", "wob", "topdrive.speed"].contains(&name) {
            return Err(Error::Flag {
                flag: f,
                message: "the map sets the load and the speed of every point itself (--wob or --hookload, --rpm)".into(),
            });
        }
        sc.set(name, &value)
            .and_then(|()| sc.validate())
            .map_err(|e| match e {
                Error::Scenario { message, field } => Error::Flag {
                    flag: f.clone(),
                    message: format!("`{field}` {message}"),
                },
                other => other,
            })?;
    }
    let req = request(args, &sc)?;
    // The one gate of every face; its errors name the request's field, here its flag.
    req.check(&sc, crate::limits::Allow::cli(args.allow_large))
        .map_err(|e| match e {
            Error::Scenario { field, message } => {
                let value = match field.as_str() {
                    "wob" => args.wob.clone().unwrap_or_default(),
                    "hookload" => args.hookload.clone().unwrap_or_default(),
                    "rpm" => args.rpm.clone(),
                    "models" => args.models.join(","),
                    "settle" => args.settle.clone(),
                    _ => return Error::Scenario { field, message },
                };
                flag(&field, &value, message)
            }
            other => other,
        })?;
    let report = crate::study::map::run(&sc, &req, &args.out, args.serial)?;
    let lines: Vec<&str> = report
        .lines()
        .filter(|l| l.starts_with("- ") || l.starts_with("DR/BM"))
        .collect();
    Ok(format!(
        "map written to {}/report.md\n{}",
        args.out.display(),
        lines.join("\n")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_take_their_unit() {
        assert_eq!(
            range_in("wob", "50:250:3 kN", FORCE).unwrap(),
            vec![50e3, 150e3, 250e3]
        );
        let klbf = range_in("wob", "10:30:3 klbf", FORCE).unwrap();
        assert_eq!(klbf[2], 30.0 * 4448.2216152605);
        let e = range_in("wob", "10:30:3 kips", FORCE)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--wob 10:30:3 kips") && e.contains("klbf"),
            "{e}"
        );
    }

    #[test]
    fn the_default_settling_is_the_documented_one() {
        use clap::Parser;
        #[derive(Parser)]
        struct Cli {
            #[command(flatten)]
            map: MapArgs,
        }
        let args = Cli::parse_from(["map", "--wob", "50e3:150e3:2"]).map;
        let req = request(&args, &Scenario::default()).unwrap();
        let (t, w, l) = req.settle;
        // 20, 14 and 28 periods of 2 pi sqrt(124.2 / 628.3) = 2.7936 s.
        let period = 2.0 * std::f64::consts::PI * (124.2f64 / 628.3).sqrt();
        assert!((period - 2.7936).abs() < 1e-4);
        for (got, periods) in [(t, 20.0), (w, 14.0), (l, 28.0)] {
            assert!(
                (got - periods * period).abs() < 1e-9,
                "{got} vs {periods} periods"
            );
        }
        assert_eq!(req.models, vec![Model::Bm, Model::Dr]);
    }
}
