//! Every parameter out of its physical range is rejected at initialization with a message
//! naming it (issue 7): for each parameter of the VARIABLES table, clearly invalid values
//! (negative, zero where positive is required, outside an interval, NaN, infinities) set
//! through the FMI API (`fmi2Set*` then `fmi2ExitInitializationMode`: fmi2Error and a log
//! message with the parameter's name) and through a scenario file (`Scenario::parse`: an
//! error whose field is `parameters.<name>`).

mod fmi_driver;
use drillsim::fmi::types::*;
use drillsim::fmi::*;
use drillsim::scenario::Scenario;
use drillsim::variables::{Access, Causality, VARIABLES};
use drillsim::Error;
use fmi_driver::{instantiate, Env};
use std::ffi::CString;

/// A clearly invalid value of one parameter, and the settings it needs (e.g. a profile
/// table only counts with `bit.profile` = 3).
#[derive(Clone, Copy)]
enum Bad {
    Real(f64),
    Int(i32),
    Text(&'static str),
}

/// Invalid finite values of each parameter (NaN and the infinities are added for every
/// Real one). A parameter missing here fails the test: add its range.
fn invalid_values(name: &str) -> Option<Vec<Bad>> {
    use Bad::*;
    let r = |v: &[f64]| Some(v.iter().map(|&x| Real(x)).collect());
    let i = |v: &[i32]| Some(v.iter().map(|&x| Int(x)).collect());
    match name {
        // Positive.
        "string.M_a"
        | "string.M_b"
        | "string.I_a"
        | "string.I_b"
        | "string.C_p"
        | "string.steel_density"
        | "regulator.lead"
        | "bit.radius"
        | "bit.zeta"
        | "bit.xi"
        | "bit.height"
        | "bit.doc_limit"
        | "bit.body_ramp"
        | "rock.epsilon"
        | "well.stabilizer_radius"
        | "solver.tolerance"
        | "pipe.length"
        | "pipe.outer_diameter"
        | "pipe.inner_diameter"
        | "pipe.youngs_modulus"
        | "topdrive.inertia"
        | "topdrive.torque_max" => r(&[0.0, -0.0, -1.0, -1e300]),
        // Tool joints only add mass.
        "pipe.mass_factor" => r(&[0.99, 0.0, -1.0]),
        "regulator.stroke" => r(&[0.0, -0.1]),
        // Not negative.
        "string.D_a"
        | "string.D_ta"
        | "string.D_tb"
        | "regulator.K"
        | "regulator.F_pre"
        | "regulator.D"
        | "bit.wearflat"
        | "rock.sigma"
        | "rock.mu"
        | "well.mu_w"
        | "well.M_ds"
        | "bit.wear_coefficient"
        | "rock.abrasiveness"
        | "topdrive.kp"
        | "topdrive.ki"
        | "well.mu_static"
        | "well.mu_kinetic"
        | "well.bha_length" => r(&[-1.0, -1e-300, -1e300]),
        // Not negative, and below the steel density.
        "mud.density" => r(&[-1.0, 7850.0, 1e5]),
        // Intervals.
        "well.inclination" => r(&[-0.1, 1.6, 7.0]),
        "well.delta" => r(&[-0.01, 1.01, 2.0]),
        "solver.step" => r(&[0.0, -1e-4, 0.02, 1.0, 1e-12, 5e-324]),
        // Integers.
        "bit.blades" => i(&[0, -1, i32::MIN]),
        "bit.profile" => i(&[-1, 4, i32::MAX]),
        "topdrive.mode" => i(&[-1, 3, i32::MAX]),
        "topdrive.tuning" => i(&[-1, 2, i32::MIN]),
        "solver.surface_cells" => i(&[0, 15, -4096, (1 << 20) + 1, i32::MAX]),
        "solver.max_iterations" => i(&[0, -1, i32::MIN]),
        "string.elements" => i(&[0, -1, 1001, i32::MIN, i32::MAX]),
        "solver.pipe_scheme" => i(&[3, -1, i32::MAX]),
        // Documents.
        "formation" => Some(vec![
            Text(r#"{"layers": []}"#),
            Text(r#"{"layers": [{"thickness": -1, "epsilon": 1e8, "sigma": 1e8, "mu": 0.5}]}"#),
            Text(
                r#"{"top": 0, "layers": [{"thickness": 1, "epsilon": 0, "sigma": 1e8, "mu": 0.5}]}"#,
            ),
        ]),
        "well.survey" => Some(vec![
            Text("[[0,0,0]]"),
            Text("[[0,0,0],[0,0.1,0],[3000,0.2,0]]"),
            Text("[[0,0,0],[3000,4,0]]"),
            Text("[[0,0,0],[10,0.1,0]]"),
            Text("[[0,0,0],[3000,0.1]]"),
        ]),
        "bit.profile_table" => Some(vec![
            Text("[[0,0],[0.5]]"),
            Text("[[0,0],[0.6,0.5],[0.4,0.7],[1,1]]"),
            Text("[[0,0],[1,0.5]]"),
        ]),
        // A Boolean has no invalid value.
        "regulator.enabled" => Some(vec![]),
        _ => None,
    }
}

fn with_non_finite(name: &str, mut v: Vec<Bad>) -> Vec<Bad> {
    let real = VARIABLES
        .iter()
        .any(|x| x.name == name && matches!(x.access, Access::RealParam(..)));
    if real {
        v.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY].map(Bad::Real));
    }
    v
}

fn parameters() -> impl Iterator<Item = &'static drillsim::variables::Variable> {
    VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Parameter)
}

#[test]
fn every_parameter_has_invalid_values_to_try() {
    let missing: Vec<_> = parameters()
        .filter(|v| invalid_values(v.name).is_none())
        .map(|v| v.name)
        .collect();
    assert!(
        missing.is_empty(),
        "no invalid values listed for {missing:?}"
    );
}

/// Sets `bad` on a fresh instance in initialization mode (with `bit.profile` = 3 for a
/// profile table) and returns (status of the set, status of the exit, last error message).
fn through_fmi(vr: u32, name: &str, bad: Bad) -> (fmi2Status, fmi2Status, String, u64) {
    let env = Box::<Env>::default();
    unsafe {
        let c = instantiate(c"ranges", Some(&env));
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        if name == "bit.profile_table" {
            let (p, three) = (122u32, 3);
            assert_eq!(fmi2SetInteger(c, &p, 1, &three), fmi2OK);
        }
        // A relation's partner at its own declared min, so that only `name` is tested:
        // the steel heavier than no mud, the pipe wider than the thinnest bore.
        let partner = match name {
            "string.steel_density" => Some(("mud.density", 0.0)),
            "pipe.outer_diameter" => Some(("pipe.inner_diameter", f64::from_bits(1))),
            _ => None,
        };
        if let Some((other, x)) = partner {
            let vr = drillsim::variables::by_name(other).unwrap().vr;
            assert_eq!(fmi2SetReal(c, &vr, 1, &x), fmi2OK);
        }
        let set = match bad {
            Bad::Real(x) => fmi2SetReal(c, &vr, 1, &x),
            Bad::Int(x) => fmi2SetInteger(c, &vr, 1, &x),
            Bad::Text(s) => {
                let s = CString::new(s).unwrap();
                let p = s.as_ptr();
                fmi2SetString(c, &vr, 1, &p)
            }
        };
        let exit = if set == fmi2OK {
            fmi2ExitInitializationMode(c)
        } else {
            fmi2Error
        };
        let msg = env.last_error.borrow().clone();
        let errors = env.errors.get();
        fmi2FreeInstance(c);
        (set, exit, msg, errors)
    }
}

fn show(b: Bad) -> String {
    match b {
        Bad::Real(x) => format!("{x:e}"),
        Bad::Int(x) => x.to_string(),
        Bad::Text(s) => s.to_string(),
    }
}

#[test]
fn invalid_parameters_are_rejected_through_the_fmi_api_with_their_name() {
    let mut tried = 0;
    for v in parameters() {
        for bad in with_non_finite(v.name, invalid_values(v.name).unwrap_or_default()) {
            let (set, exit, msg, errors) = through_fmi(v.vr, v.name, bad);
            tried += 1;
            let what = format!("{} = {}", v.name, show(bad));
            assert!(
                set == fmi2Error || exit == fmi2Error,
                "{what}: accepted (set {set}, exit {exit})"
            );
            if let Bad::Real(x) = bad {
                if !x.is_finite() {
                    assert_eq!(
                        set, fmi2Error,
                        "{what}: a non-finite value is refused when set"
                    );
                }
            }
            assert_eq!(errors, 1, "{what}: one error message ({msg})");
            assert!(
                msg.contains(v.name),
                "{what}: the message does not name it: {msg}"
            );
        }
    }
    assert!(tried > 100, "{tried}");
}

#[test]
fn invalid_parameters_are_rejected_in_a_scenario_file_with_their_field() {
    let mut tried = 0;
    for v in parameters() {
        for bad in invalid_values(v.name).unwrap_or_default() {
            let value = match bad {
                Bad::Real(x) => serde_json::json!(x),
                Bad::Int(x) => serde_json::json!(x),
                Bad::Text(s) => serde_json::json!(s),
            };
            let mut params = serde_json::Map::new();
            if v.name == "bit.profile_table" {
                params.insert("bit.profile".into(), serde_json::json!(3));
            }
            params.insert(v.name.into(), value);
            let doc = serde_json::json!({ "parameters": params }).to_string();
            tried += 1;
            let field = match Scenario::parse(&doc) {
                Err(Error::Scenario { field, message }) => {
                    assert!(!message.is_empty());
                    field
                }
                other => panic!("{doc}: expected a scenario error, got {other:?}"),
            };
            let expected = format!("parameters.{}", v.name);
            assert!(
                field == expected
                    || field.starts_with(&format!("{expected}."))
                    || field.starts_with(&format!("{expected}[")),
                "{doc}: field `{field}`, expected `{expected}`"
            );
        }
    }
    assert!(tried > 80, "{tried}");
}

/// Every declared bound is accepted (issue 26, FMI 2.0 2.2.7, FMI 3.0 2.4.7): each
/// parameter and input set to its model descriptions' `min` and to its `max`, the others at
/// their defaults, passes `fmi2ExitInitializationMode`; where the bound is the table's own,
/// the value just beyond it is refused, so the declared range is exactly the accepted one
/// (an exclusive `> 0` is declared as `min="5e-324"`); `string.elements` declares the
/// most the default `solver.step` allows, and one more is refused.
#[test]
fn every_declared_bound_is_accepted_and_the_next_value_out_is_not() {
    let mut checked = 0;
    for v in VARIABLES {
        if v.causality() == Causality::Output || v.enumeration.is_some() {
            continue;
        }
        let (min, max) = v.declared_bounds();
        let integer = matches!(v.access, Access::IntParam(..));
        let bad = |x: f64| {
            if integer {
                Bad::Int(x as i32)
            } else {
                Bad::Real(x)
            }
        };
        let beyond = |x: f64, up: bool| {
            if integer {
                x + if up { 1.0 } else { -1.0 }
            } else if up {
                f64::from_bits(if x >= 0.0 {
                    x.to_bits() + 1
                } else {
                    x.to_bits() - 1
                })
            } else if x > 0.0 {
                f64::from_bits(x.to_bits() - 1)
            } else if x == 0.0 {
                -f64::from_bits(1)
            } else {
                f64::from_bits(x.to_bits() + 1)
            }
        };
        for (bound, up) in [(min, false), (max, true)] {
            let Some(x) = bound else { continue };
            let (set, exit, msg, _) = through_fmi(v.vr, v.name, bad(x));
            assert!(
                set == fmi2OK && exit == fmi2OK,
                "{} = {}: the declared bound is refused: {msg}",
                v.name,
                show(bad(x))
            );
            let out = beyond(x, up);
            let (set, exit, msg, _) = through_fmi(v.vr, v.name, bad(out));
            assert!(
                set == fmi2Error || exit == fmi2Error,
                "{} = {}: beyond the declared bound and accepted",
                v.name,
                show(bad(out))
            );
            assert!(msg.contains(v.name), "{}: {msg}", v.name);
            checked += 1;
        }
    }
    assert!(checked >= 45, "{checked} bounds");
}
