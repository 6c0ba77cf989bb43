//! A measure window that opens mid-run (`crates/core/src/measures/window.rs`): its integrals come from
//! the running measures' difference, its times from its own steps, so a fraction of a
//! window in which the bit is stuck (or off bottom) at every step is exactly 1, and the
//! window's length is the sum of its steps, not a difference of two long sums.

mod cli_support;
use cli_support::summary_of as summary;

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
