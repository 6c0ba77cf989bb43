//! The library's run driver (`drillsim::driver`), shared by the command line, sweeps and
//! studies: its communication points are fmpy's, its count agrees with what it yields
//! and is refused rather than wrapped when it cannot be represented, and a run through
//! it equals a simulation stepped by hand to the same points, bit for bit.

use drillsim::driver::{communication_point_count, communication_points, run_with};
use drillsim::scenario::Scenario;

#[test]
fn the_points_are_fmpys_and_their_count_is_exact() {
    for (duration, interval) in [(1.0, 0.1), (2.5, 0.01), (0.3, 0.1), (1.0, 0.3), (7.0, 7.0)] {
        let points: Vec<f64> = communication_points(duration, interval).collect();
        assert_eq!(
            points.len() as u64,
            communication_point_count(duration, interval).unwrap()
        );
        assert_eq!(*points.last().unwrap(), duration);
        // fmpy: time = k * output_interval, the last capped at the stop time.
        for (k, t) in points.iter().enumerate() {
            let fmpy = ((k + 1) as f64 * interval).min(duration);
            assert_eq!(*t, fmpy, "{duration} / {interval}, point {k}");
        }
    }
    assert_eq!(
        communication_point_count(1e9, 1e-9),
        Some(1_000_000_000_000_000_000)
    );
    assert_eq!(communication_point_count(1e300, 1e-300), None);
    assert_eq!(communication_point_count(1.0, 0.0), None);
}

#[test]
fn a_run_through_the_driver_equals_the_simulation_stepped_by_hand() {
    let sc = Scenario::parse(r#"{"duration": 0.5, "output_interval": 0.05}"#).unwrap();
    let mut rows = Vec::new();
    let report = run_with(&sc, |t, sim| {
        rows.push((t, sim.outputs().bit_depth));
        Ok(())
    })
    .unwrap();
    let mut sim = sc.build().unwrap();
    let mut by_hand = vec![(0.0, sim.outputs().bit_depth)];
    for k in 1..=10 {
        let t = (k as f64 * 0.05_f64).min(0.5);
        sim.advance_to(t).unwrap();
        by_hand.push((t, sim.outputs().bit_depth));
    }
    assert_eq!(rows, by_hand);
    assert_eq!(report.summary, sim.summary());
    assert_eq!(report.window, (0.0, 0.5));
}
