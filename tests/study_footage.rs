//! The footage study (`drillsim study footage`, docs/analysis.md): bit runs to a dull wear
//! flat. Two fields, with the wear faster than the study's so that CI stays short:
//! - under the default tool's preload the DR's tool sits shut on its stop, and the DR is
//!   the BM: the same footage and ROP to round-off (the BM is the DR with the regulator
//!   locked), while the tuned tool (a lower preload) drills differently;
//! - where the BM stick-slips, the tuned DR drills faster and further on the same wear:
//!   paper 001's field trend (its Fig. 4: the current tool's fields in the first quadrant).

use drillsim::scenario::Scenario;
use drillsim_cli::study::footage::{run_fields, Field, Rock, Tool, DULL_WEARFLAT};

const FAST_WEAR: f64 = 1e-13;

#[test]
fn under_its_preload_the_dr_is_the_bm_and_the_tuned_dr_gains_where_the_bm_sticks() {
    let base = Scenario::default();
    let fields = [
        // W_0 about 113 kN: below the default preload (150 kN), above the tuned (100 kN).
        Field {
            rock: Rock::Soft,
            hookload: 440e3,
            rpm: 120.0,
        },
        // W_0 about 153 kN at 60 rpm: the BM stick-slips (severity above 1).
        Field {
            rock: Rock::Soft,
            hookload: 400e3,
            rpm: 60.0,
        },
    ];
    let runs = run_fields(&base, &fields, FAST_WEAR, false).unwrap();
    let bit_run = |i: usize| runs[i].1.bit_run.unwrap();
    assert_eq!(runs[1].0.tool, Tool::Dr);
    let (bm, dr, tuned) = (bit_run(0), bit_run(1), bit_run(2));
    // The same run to round-off (the DR's mass matrix is formed in other coordinates).
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    assert!(
        rel(dr.footage, bm.footage) < 1e-12,
        "a locked DR is the BM: {dr:?} {bm:?}"
    );
    assert!(rel(dr.wearflat_final, bm.wearflat_final) < 1e-12);
    assert_eq!(bm.time, dr.time);
    assert!(tuned.footage != bm.footage);
    for b in [bm, dr, tuned] {
        assert!((b.wearflat_final - DULL_WEARFLAT) < 1e-6 && b.wearflat_final >= DULL_WEARFLAT);
    }

    let (bm, tuned) = (bit_run(3), bit_run(5));
    assert!(
        runs[3].1.summary.severity > 1.0,
        "the BM must stick-slip here"
    );
    assert!(runs[5].1.summary.severity < 0.3, "the tuned DR must not");
    assert!(
        tuned.avg_rop > 1.1 * bm.avg_rop,
        "ROP {} against {}",
        tuned.avg_rop,
        bm.avg_rop
    );
    assert!(
        tuned.footage > 1.2 * bm.footage,
        "footage {} against {}",
        tuned.footage,
        bm.footage
    );
    // Less friction work per metre at the bit is where the footage comes from.
    assert!(tuned.bit_energy_per_metre.unwrap() < bm.bit_energy_per_metre.unwrap());
}
