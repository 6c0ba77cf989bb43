//! A measure window that opens mid-run (`src/measures/window.rs`): its integrals come from
//! the running measures' difference, its times from its own steps, so a fraction of a
//! window in which the bit is stuck (or off bottom) at every step is exactly 1, and the
//! window's length is the sum of its steps, not a difference of two long sums.

fn summary(dir: &str, scenario: &str) -> serde_json::Value {
    let dir = std::env::temp_dir().join(format!("drillsim-window-{dir}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("s.json");
    std::fs::write(&file, scenario).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_drillsim"))
        .args(["simulate", "--scenario"])
        .arg(&file)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    s
}

#[test]
fn a_window_wholly_stuck_or_off_bottom_has_a_fraction_of_exactly_one() {
    // The top drive stops at 3 s: the bit sticks for good. The window [6.37, 17.77] s opens
    // mid-run, 57,000 steps of 2e-4 s.
    let stuck = summary(
        "stuck",
        r#"{"duration": 20, "output_interval": 0.5, "window": [6.37, 17.77],
            "inputs": {"topdrive.speed": [[0, 8.3776], [2, 8.3776], [3, 0]]}}"#,
    );
    assert_eq!(stuck["stick_fraction"], 1.0);
    let length = stuck["duration"].as_f64().unwrap();
    assert!((length - 11.4).abs() < 1e-12, "window length {length}");
    // The hookload lifts the bit off the rock for good.
    let lifted = summary(
        "lifted",
        r#"{"duration": 20, "output_interval": 0.5, "window": [6.37, 17.77],
            "inputs": {"hookload": [[0, 420e3], [2, 420e3], [3, 650e3]]}}"#,
    );
    assert_eq!(lifted["off_bottom_fraction"], 1.0);
    for s in [&stuck, &lifted] {
        for key in [
            "stick_fraction",
            "off_bottom_fraction",
            "doc_limited_fraction",
            "jammed_fraction",
        ] {
            let x = s[key].as_f64().unwrap();
            assert!((0.0..=1.0).contains(&x), "{key} = {x}");
        }
    }
}
