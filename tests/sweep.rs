//! The sweep machinery: grid expansion, parallel runs equal to serial runs, and the CSV.

use drillsim::scenario::Scenario;
use drillsim::{Error, InputSignal};
use drillsim_cli::study::sweep::{expand, run, write_csv, Vary, COLUMNS};
use serde_json::json;

#[test]
fn a_range_includes_both_ends_and_a_list_keeps_its_types() {
    let v = Vary::parse("hookload=370e3:440e3:8").unwrap();
    assert_eq!(v.name, "hookload");
    let x: Vec<f64> = v.values.iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(x.len(), 8);
    assert_eq!((x[0], x[7]), (370e3, 440e3));
    assert!((x[1] - 380e3).abs() < 1e-9);
    let b = Vary::parse("regulator.enabled=false,true").unwrap();
    assert_eq!(b.values, vec![json!(false), json!(true)]);
    for bad in [
        "hookload",
        "weight=1,2",
        "hookload=1:2",
        "hookload=1:2:1",
        "hookload=1:2:x",
        "hookload=a,b",
    ] {
        assert!(
            matches!(Vary::parse(bad), Err(Error::Scenario { .. })),
            "{bad} must be rejected"
        );
    }
}

#[test]
fn the_grid_is_every_combination_with_the_last_name_fastest() {
    let base = Scenario::default();
    let varies = [
        Vary::parse("hookload=400e3:420e3:3").unwrap(),
        Vary::parse("regulator.enabled=false,true").unwrap(),
        Vary::parse("bit.blades=3,5").unwrap(),
    ];
    let cases = expand(&base, &varies).unwrap();
    assert_eq!(cases.len(), 12);
    for (i, c) in cases.iter().enumerate() {
        let (h, r, n) = (i / 4, (i / 2) % 2, i % 2);
        assert_eq!(
            c.scenario.hookload,
            InputSignal::constant(400e3 + 10e3 * h as f64)
        );
        assert_eq!(c.scenario.params.regulator.enabled, r == 1);
        assert_eq!(c.scenario.params.bit.blades, [3, 5][n]);
        let mut expected = base.params.clone();
        expected.regulator.enabled = r == 1;
        expected.bit.blades = [3, 5][n];
        assert_eq!(c.scenario.params, expected, "nothing else changes");
    }
    // A value out of range fails the expansion, naming the parameter.
    let bad = expand(&base, &[Vary::parse("string.M_a=-1,1").unwrap()]);
    assert!(matches!(bad, Err(Error::Scenario { field, .. }) if field == "parameters.string.M_a"));
}

#[test]
fn parallel_runs_equal_serial_runs_and_the_csv_holds_them() {
    let base = Scenario {
        duration: 3.0,
        output_interval: 0.5,
        ..Scenario::default()
    };
    let varies = [
        Vary::parse("hookload=390e3:440e3:4").unwrap(),
        Vary::parse("regulator.enabled=false,true").unwrap(),
    ];
    let cases = expand(&base, &varies).unwrap();
    let parallel = run(&cases, false);
    let serial = run(&cases, true);
    for (p, s) in parallel.iter().zip(&serial) {
        let (p, s) = (p.as_ref().unwrap(), s.as_ref().unwrap());
        assert_eq!(p.summary, s.summary);
        assert_eq!(p.energy, s.energy);
    }
    // Heavier hookload, less weight on bit: slower, in every model.
    let rop = |i: usize| parallel[i].as_ref().unwrap().summary.avg_rop;
    assert!(rop(0) > rop(6) && rop(1) > rop(7));
    let mut bytes = Vec::new();
    write_csv(&mut bytes, &cases, &parallel).unwrap();
    let text = String::from_utf8(bytes).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1 + cases.len());
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(&header[..2], &["hookload", "regulator.enabled"]);
    assert_eq!(&header[2..], COLUMNS);
    for (line, r) in lines[1..].iter().zip(&parallel) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), header.len());
        let s = &r.as_ref().unwrap().summary;
        assert_eq!(
            cells[2].parse::<f64>().unwrap(),
            s.avg_rop,
            "values round-trip exactly"
        );
        assert_eq!(cells[3].parse::<f64>().unwrap(), s.efficiency);
        assert_eq!(*cells.last().unwrap(), "", "no error");
    }
}
