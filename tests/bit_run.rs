//! Bit runs (`docs/model.md` 14): a scenario's stopping rules end a run, and a run of more
//! than ten simulated hours keeps its memory flat and its energy balance closed.

use drillsim::driver::{run_with, StoppedBy};
use drillsim::scenario::Scenario;

/// Resident set size of this process, bytes (`/proc/self/statm`, second field, in pages).
fn rss_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4096
}

#[test]
fn a_ten_hour_bit_run_keeps_memory_flat_and_the_energy_balance_closed() {
    // The BM at 120 rpm and 420 kN (W_0 about 133 kN), the wear of a field bit (the flats
    // from 0.6 to 1.8 mm in about 10.6 h), at a 1 ms step: 3.8e7 steps, ~30 s in release.
    let sc = Scenario::parse(
        r#"{"duration": 40000, "output_interval": 10,
            "parameters": {"regulator.enabled": false, "bit.wear_coefficient": 4e-16,
                           "solver.step": 1e-3},
            "inputs": {"hookload": 420e3, "topdrive.speed": 12.566},
            "stop": {"wearflat": 1.8e-3}}"#,
    )
    .unwrap();
    sc.validate().unwrap();
    let mut rss_at_hour = 0;
    let mut depth = Vec::new();
    let report = run_with(&sc, |t, sim| {
        if t == 3600.0 {
            rss_at_hour = rss_bytes();
        }
        depth.push((t, sim.outputs().bit_depth));
        Ok(())
    })
    .unwrap();
    let growth = rss_bytes() as i64 - rss_at_hour as i64;
    let b = report.bit_run.unwrap();
    assert_eq!(b.stopped_by, StoppedBy::Wearflat);
    assert!(
        b.time > 36_000.0,
        "a run of at least ten hours: {} s",
        b.time
    );
    // The rule is checked at output points: past the length by one interval's wear at most
    // (3.2e-8 m/s here).
    assert!(b.wearflat_final >= 1.8e-3 && b.wearflat_final < 1.8e-3 + 10.0 * 3.5e-8);
    // Memory: nothing grows with simulated time but what the callback keeps (the depth
    // list, 16 bytes a row, about 60 kB).
    let kept = (depth.capacity() * 16) as i64;
    assert!(
        growth < kept + (1 << 20),
        "RSS grew by {growth} bytes after the first hour"
    );
    // The ledger over the whole run.
    let e = report.energy;
    assert!(
        e.residual().abs() < 1e-9 * e.input().abs(),
        "residual {} of {}",
        e.residual(),
        e.input()
    );
    // The report: footage is the depth drilled, the ROP its rate, and wear slows drilling.
    let (t0, d0) = depth[0];
    let &(t1, d1) = depth.last().unwrap();
    assert_eq!(b.footage, d1 - d0);
    assert_eq!(b.time, t1 - t0);
    let rate = |a: usize, b: usize| (depth[b].1 - depth[a].1) / (depth[b].0 - depth[a].0);
    let n = depth.len();
    assert!(
        rate(0, 360) > 1.5 * rate(n - 361, n - 1),
        "the first hour drills faster than the last"
    );
}

fn run(doc: &str) -> drillsim::driver::BitRun {
    let sc = Scenario::parse(doc).unwrap();
    sc.validate().unwrap();
    run_with(&sc, |_, _| Ok(())).unwrap().bit_run.unwrap()
}

#[test]
fn the_rop_floor_and_the_footage_rules_end_their_runs() {
    // BM at 120 rpm, W_0 about 133 kN: the flats take the whole weight at l = W_0 / (sigma n
    // a) = 2.0 mm, where the ROP reaches zero; they grow at k_w beta sigma Omega = 7.9e-6 m/s,
    // so from 0.6 mm that is 177 s. A floor of 5 m/h is met before.
    let base = r#""parameters": {"regulator.enabled": false, "bit.wear_coefficient": 1e-13},
                 "inputs": {"hookload": 420e3, "topdrive.speed": 12.566}"#;
    let floor = run(&format!(
        r#"{{"duration": 400, "output_interval": 0.5, {base},
             "stop": {{"rop_floor": 1.3889e-3, "rop_window": 5}}}}"#
    ));
    assert_eq!(floor.stopped_by, StoppedBy::RopFloor);
    assert!(
        floor.time > 100.0 && floor.time < 177.0,
        "stopped at {} s",
        floor.time
    );
    let drilled = run(&format!(
        r#"{{"duration": 400, "output_interval": 0.5, {base}, "stop": {{"drilled": 0.5}}}}"#
    ));
    assert_eq!(drilled.stopped_by, StoppedBy::Drilled);
    // Within one output interval of ROP (at most 40 m/h) past the footage.
    assert!(drilled.footage >= 0.5 && drilled.footage < 0.5 + 0.5 * 40.0 / 3600.0);
    // With no rule met the duration ends the run, and says so.
    let capped = run(&format!(
        r#"{{"duration": 10, "output_interval": 0.5, {base}, "stop": {{"drilled": 50}}}}"#
    ));
    assert_eq!(capped.stopped_by, StoppedBy::Duration);
    assert_eq!(capped.time, 10.0);
}
