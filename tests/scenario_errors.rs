//! Bad scenario files: each kind of mistake is rejected with an error naming the field;
//! good ones set exactly what they name.

use drillsim::scenario::Scenario;
use drillsim::{Error, InputSignal};

fn field_of(text: &str) -> String {
    match Scenario::parse(text) {
        Err(Error::Scenario { field, message }) => {
            assert!(!message.is_empty());
            field
        }
        other => panic!("expected a scenario error for {text}, got {other:?}"),
    }
}

#[test]
fn each_mistake_names_its_field() {
    let cases = [
        (r#"{"duration": 60,"#, "(document)"),
        (r#"[1, 2]"#, "(document)"),
        (r#"{"durations": 60}"#, "durations"),
        (r#"{"duration": "60"}"#, "duration"),
        (r#"{"duration": -1}"#, "duration"),
        (r#"{"output_interval": 0}"#, "output_interval"),
        (
            r#"{"duration": 1, "output_interval": 2}"#,
            "output_interval",
        ),
        (r#"{"window": [5]}"#, "window"),
        (r#"{"window": [5, 2]}"#, "window"),
        // Issue 12, item 15: a window past the end averaged nothing and reported zeros.
        (r#"{"window": [10, 100]}"#, "window"),
        (r#"{"duration": 5, "window": [6, 7]}"#, "window"),
        (r#"{"parameters": []}"#, "parameters"),
        (
            r#"{"parameters": {"string.M_x": 1}}"#,
            "parameters.string.M_x",
        ),
        (
            r#"{"parameters": {"string.M_a": "heavy"}}"#,
            "parameters.string.M_a",
        ),
        (
            r#"{"parameters": {"string.M_a": -5}}"#,
            "parameters.string.M_a",
        ),
        (
            r#"{"parameters": {"bit.blades": 0}}"#,
            "parameters.bit.blades",
        ),
        (
            r#"{"parameters": {"bit.blades": 2.5}}"#,
            "parameters.bit.blades",
        ),
        (
            r#"{"parameters": {"regulator.enabled": 1}}"#,
            "parameters.regulator.enabled",
        ),
        (
            r#"{"parameters": {"regulator.lead": 0}}"#,
            "parameters.regulator.lead",
        ),
        (
            r#"{"parameters": {"well.delta": 1.5}}"#,
            "parameters.well.delta",
        ),
        (
            r#"{"parameters": {"hookload": 4e5}}"#,
            "parameters.hookload",
        ),
        (r#"{"parameters": {"bit.wob": 1}}"#, "parameters.bit.wob"),
        (r#"{"inputs": {"hookload": "heavy"}}"#, "inputs.hookload"),
        (r#"{"inputs": {"weight": 1}}"#, "inputs.weight"),
        (r#"{"inputs": {"hookload": []}}"#, "inputs.hookload"),
        (
            r#"{"inputs": {"hookload": [[0, 1], [1]]}}"#,
            "inputs.hookload[1]",
        ),
        (
            r#"{"inputs": {"topdrive.speed": [[0, 8], [2, 6], [1, 7]]}}"#,
            "inputs.topdrive.speed[2]",
        ),
        (
            r#"{"inputs": {"topdrive.speed": [[0, 8], [1, "fast"]]}}"#,
            "inputs.topdrive.speed[1][1]",
        ),
    ];
    for (text, field) in cases {
        assert_eq!(field_of(text), field, "for {text}");
    }
}

#[test]
fn a_good_scenario_sets_what_it_names_and_nothing_else() {
    let sc = Scenario::parse(
        r#"{"duration": 12, "output_interval": 0.5, "window": [2, 12],
            "parameters": {"regulator.enabled": false, "bit.blades": 5, "string.D_a": 1e6},
            "inputs": {"hookload": 430e3, "topdrive.speed": [[0, 8.3776], [30, 6.0]]}}"#,
    )
    .unwrap();
    let mut expected = drillsim::Params::default();
    expected.regulator.enabled = false;
    expected.bit.blades = 5;
    expected.string.d_a = 1e6;
    assert_eq!(sc.params, expected);
    assert_eq!(
        (sc.duration, sc.output_interval, sc.window),
        (12.0, 0.5, Some((2.0, 12.0)))
    );
    assert_eq!(sc.hookload, InputSignal::constant(430e3));
    assert_eq!(
        sc.topdrive_speed,
        InputSignal::Table(vec![(0.0, 8.3776), (30.0, 6.0)])
    );
    assert_eq!(sc.topdrive_speed.at(15.0), 0.5 * (8.3776 + 6.0));
    assert_eq!(Scenario::parse("{}").unwrap(), Scenario::default());
}

/// Issue 12, item 15: an unknown name gets the closest known one.
#[test]
fn an_unknown_name_gets_the_closest_known_one() {
    for (text, hint) in [
        (r#"{"duraton": 5}"#, "did you mean `duration`?"),
        (
            r#"{"parameters": {"string.M_x": 1}}"#,
            "did you mean `string.M_a`?",
        ),
        (
            r#"{"inputs": {"hookloads": 1}}"#,
            "did you mean `hookload`?",
        ),
    ] {
        match Scenario::parse(text) {
            Err(Error::Scenario { message, .. }) => {
                assert!(message.contains(hint), "{text}: {message}")
            }
            other => panic!("{text}: {other:?}"),
        }
    }
    // Far from every name: no guess.
    match Scenario::parse(r#"{"parameters": {"velocity": 1}}"#) {
        Err(Error::Scenario { message, .. }) => {
            assert!(!message.contains("did you mean"), "{message}")
        }
        other => panic!("{other:?}"),
    }
}
