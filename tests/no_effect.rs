//! A parameter set without effect in the chosen configuration is named in the run's
//! warnings, never silently ignored (`driver::no_effect`); the same parameter where it
//! acts is not.

use drillsim::driver::no_effect::warnings;
use drillsim::scenario::Scenario;

fn warned(parameters: &str) -> Vec<String> {
    let sc = Scenario::parse(&format!(r#"{{"parameters": {parameters}}}"#)).unwrap();
    sc.validate().unwrap();
    warnings(&sc)
}

fn names(w: &[String]) -> Vec<&str> {
    w.iter().map(|w| w.split(' ').next().unwrap()).collect()
}

#[test]
fn each_idle_parameter_is_named_and_the_same_one_acting_is_not() {
    let cases: [(&str, &str, &str); 7] = [
        // (idle, acting, name)
        (
            r#"{"pipe.length": 1400}"#,
            r#"{"pipe.length": 1400, "string.elements": 20}"#,
            "pipe.length",
        ),
        (
            r#"{"regulator.enabled": false, "regulator.K": 2e6}"#,
            r#"{"regulator.K": 2e6}"#,
            "regulator.K",
        ),
        (
            r#"{"well.mu_w": 0.3}"#,
            r#"{"well.mu_w": 0.3, "well.inclination": 0.5}"#,
            "well.mu_w",
        ),
        (
            r#"{"topdrive.inertia": 500}"#,
            r#"{"topdrive.inertia": 500, "topdrive.mode": 1}"#,
            "topdrive.inertia",
        ),
        (
            r#"{"topdrive.mode": 1, "topdrive.tuning": 1, "topdrive.kp": 500}"#,
            r#"{"topdrive.mode": 1, "topdrive.kp": 500}"#,
            "topdrive.kp",
        ),
        (
            r#"{"rock.abrasiveness": 2}"#,
            r#"{"rock.abrasiveness": 2, "bit.wear_coefficient": 1e-14}"#,
            "rock.abrasiveness",
        ),
        (
            r#"{"bit.profile_table": "[[0, 0], [1, 1]]"}"#,
            r#"{"bit.profile_table": "[[0, 0], [1, 1]]", "bit.profile": 3}"#,
            "bit.profile_table",
        ),
    ];
    for (idle, acting, name) in cases {
        assert_eq!(names(&warned(idle)), [name], "{idle}");
        assert!(warned(acting).is_empty(), "{acting}: {:?}", warned(acting));
    }
    // The soft tuning reads the pipe's impedance even at N = 1.
    assert!(
        warned(r#"{"pipe.length": 1400, "topdrive.mode": 1, "topdrive.tuning": 1}"#).is_empty()
    );
    // The defaults set nothing.
    assert!(warned("{}").is_empty());
}

#[test]
fn a_motor_torque_outside_torque_mode_is_named_and_reaches_the_summary() {
    let sc = Scenario::parse(r#"{"duration": 1, "inputs": {"topdrive.torque": 5000}}"#).unwrap();
    assert!(warnings(&sc)[0].contains("topdrive.torque"));
    let r = drillsim::driver::run_with(&sc, |_, _| Ok(())).unwrap();
    assert!(
        r.warnings.iter().any(|w| w.contains("topdrive.torque")),
        "{:?}",
        r.warnings
    );
    let sc = Scenario::parse(r#"{"duration": 1, "inputs": {"topdrive.torque": 8700}, "parameters": {"topdrive.mode": 2}}"#).unwrap();
    assert!(warnings(&sc).is_empty());
}
