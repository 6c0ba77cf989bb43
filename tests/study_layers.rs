//! The interbedded study's per-layer measures come from the same whole layer pairs as the
//! pair average: paper 001 eq. 21 (the harmonic mean of the layers' ROPs, weighted by the
//! depth drilled in each) then equals drilled depth over time to round-off, each layer's
//! drilled depth is its thickness per pair up to one step's travel, and the layers' time
//! fractions add up to one.

use drillsim::scenario::Scenario;
use drillsim_cli::study::interbedded::{eq21_harmonic, Case};
use drillsim_cli::study::settle::settle;

#[test]
fn the_harmonic_mean_equals_the_pair_average_to_round_off() {
    for regulator in [false, true] {
        let case = Case {
            regulator,
            hookload: 420e3,
            ratio: 1,
        };
        let sc = case.scenario(&Scenario::default());
        let r = settle(&sc, 5.0, 2.0, 2.0, 2_000.0).unwrap();
        assert!(r.by_periods && r.window >= 2.0, "whole pairs: {}", r.window);
        let harmonic = eq21_harmonic(&r.layers);
        let average = r.summary.avg_rop;
        let rel = (harmonic - average).abs() / average;
        eprintln!("DR={regulator}: eq. 21 {harmonic:e} m/s, pair average {average:e} m/s, relative difference {rel:e}");
        // Round-off of the running sums: the layers' and the pairs' integrals add the same
        // ~1e5 step contributions in different groupings (n eps ~ 1e-11).
        assert!(rel < 1e-9, "{rel:e}");
        // Whole pairs: each layer's depth is its thickness per pair, up to the one step
        // that straddles each boundary (bit speed times the step).
        let h = sc.params.bit.height;
        let pairs = r.window;
        let mut time = 0.0;
        for (k, s) in &r.layers {
            assert!(*k == 0 || *k == 1, "layer {k}");
            let slack = 2.0 * pairs * sc.params.solver.step * 0.1;
            assert!(
                (s.drilled_depth - pairs * h).abs() <= slack,
                "layer {k}: {} m over {pairs} pairs of {h} m",
                s.drilled_depth
            );
            time += s.duration;
        }
        assert!((time / r.summary.duration - 1.0).abs() < 1e-9);
    }
}
