//! Random call sequences on the FMI C API (issue 7): a fixed seed, a few thousand calls
//! per seed over a few dozen instances; never a crash, a hang or undefined behaviour, and
//! every error is an orderly one (see `fmi_driver` for the checks after each call).

mod fmi_driver;
use fmi_driver::{Driver, Rng, SplitMix};

fn run(seed: u64, calls: usize, max_instances: usize) -> Driver {
    let mut src = SplitMix(seed);
    let mut r = Rng(&mut src);
    let mut d = Driver::new(max_instances);
    for _ in 0..calls {
        d.step(&mut r);
    }
    d.finish();
    d
}

#[test]
fn random_call_sequences_never_crash_and_every_error_is_orderly() {
    let started = std::time::Instant::now();
    let mut total = fmi_driver::Stats::default();
    let mut panics = Vec::new();
    for seed in 1..=8u64 {
        let d = run(0x5EED_0000 + seed, 3000, 4);
        let s = &d.stats;
        total.calls += s.calls;
        total.ok += s.ok;
        total.errors += s.errors;
        total.instances += s.instances;
        total.steps += s.steps;
        total.output_reads += s.output_reads;
        total.error_states += s.error_states;
        total.deserialized += s.deserialized;
        total.accepted_mutations += s.accepted_mutations;
        panics.extend(d.panics);
    }
    eprintln!(
        "fmi fuzz: {total:?} in {:.2} s",
        started.elapsed().as_secs_f64()
    );
    // The run must have exercised what it claims to.
    assert!(total.calls > 10_000);
    assert!(total.instances >= 24, "{} instances", total.instances);
    assert!(total.steps > 200, "{} successful steps", total.steps);
    assert!(total.output_reads > 200);
    assert!(total.errors > 1000 && total.ok > 1000);
    assert!(total.deserialized > 10);
    // A panic caught by the library's catch_unwind is no crash, but it is a bug.
    assert!(
        panics.is_empty(),
        "panics caught by the library: {panics:#?}"
    );
}
