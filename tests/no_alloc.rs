//! The internal step allocates nothing (issue 7): a counting global allocator (this test
//! binary only) wraps the system allocator and counts allocations made by the measuring
//! thread while a flag is on (`DRILLSIM_ALLOC_TRACE=1` prints where each one is made), around a thousand steps of BM and DR, a layered deviated
//! case, `Simulation::advance_to` over several communication intervals, and `fmi2DoStep`.

mod common;
mod fmi_driver;
use common::*;
use drillsim::{InputSignal, Simulation};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    /// Whether this thread counts, and its count (per thread: tests run in parallel).
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

fn note() {
    if COUNTING.with(|c| c.get()) {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        // With DRILLSIM_ALLOC_TRACE set, print where (counting off while printing).
        COUNTING.with(|c| c.set(false));
        if std::env::var_os("DRILLSIM_ALLOC_TRACE").is_some() {
            eprintln!(
                "allocation at:\n{}",
                std::backtrace::Backtrace::force_capture()
            );
        }
        COUNTING.with(|c| c.set(true));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        System.alloc(layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        System.alloc_zeroed(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        System.realloc(ptr, layout, new_size)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations (alloc, alloc_zeroed, realloc) made by `f` on this thread.
fn allocations(f: impl FnOnce()) -> u64 {
    let before = ALLOCATIONS.with(|n| n.get());
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.with(|n| n.get()) - before
}

#[test]
fn the_counter_sees_an_allocation() {
    // The measurement itself can fail: a Vec counts.
    assert!(allocations(|| drop(std::hint::black_box(vec![1u8; 10]))) >= 1);
}

fn steps(mut sim: Simulation, what: &str) {
    sim.advance_to(0.5).unwrap(); // off the initial state
    let n = allocations(|| {
        for _ in 0..1000 {
            sim.step().unwrap();
        }
    });
    assert_eq!(n, 0, "{what}: {n} allocations in 1000 steps");
}

fn stick_slip(regulator: bool) -> Simulation {
    Simulation::new(
        params(regulator),
        InputSignal::constant(420e3),
        InputSignal::Table(vec![(0.0, rpm(80.0)), (0.2, rpm(50.0))]),
    )
    .unwrap()
}

#[test]
fn a_thousand_bm_steps_allocate_nothing() {
    steps(stick_slip(false), "BM");
}

#[test]
fn a_thousand_dr_steps_allocate_nothing() {
    steps(stick_slip(true), "DR");
}

#[test]
fn a_thousand_steps_of_a_distributed_string_allocate_nothing() {
    let mut p = params(true);
    p.string.elements = 50;
    let sim = Simulation::new(
        p,
        InputSignal::constant(420e3),
        InputSignal::Table(vec![(0.0, rpm(80.0)), (0.2, rpm(50.0))]),
    )
    .unwrap();
    steps(sim, "DR, 50 pipe elements");
}

fn layered_deviated() -> Simulation {
    let mut p = params(true);
    p.well.inclination = 0.6;
    p.bit.profile = 2;
    // Thin layers: the bit (0.222 m high) spans several at once.
    p.formation = r#"{"top": -0.05, "repeat": true, "layers": [
        {"thickness": 0.04, "epsilon": 150e6, "sigma": 150e6, "mu": 0.75},
        {"thickness": 0.03, "epsilon": 200e6, "sigma": 200e6, "mu": 1.0}]}"#
        .into();
    Simulation::new(
        p,
        InputSignal::constant(400e3),
        InputSignal::constant(rpm(60.0)),
    )
    .unwrap()
}

#[test]
fn a_thousand_steps_of_a_layered_deviated_case_allocate_nothing() {
    steps(layered_deviated(), "layered, deviated");
}

#[test]
fn advance_to_over_several_communication_intervals_allocates_nothing() {
    for (what, mut sim) in [
        ("BM", stick_slip(false)),
        ("layered deviated", layered_deviated()),
    ] {
        sim.advance_to(0.5).unwrap();
        let n = allocations(|| {
            for k in 1..=20 {
                // Intervals that are not multiples of the step: the last step shortened.
                sim.advance_to(0.5 + k as f64 * 0.0123).unwrap();
            }
        });
        assert_eq!(n, 0, "{what}: {n} allocations in 20 advance_to calls");
        // Every internal step of the 0.746 s was taken (and counted), whatever the step.
        let steps = (0.5 + 20.0 * 0.0123) / sim.params().solver.step;
        assert!(sim.solver_stats().steps as f64 >= steps.floor());
    }
}

#[test]
fn fmi2_do_step_without_a_logger_allocates_nothing() {
    use drillsim::fmi::types::*;
    use drillsim::fmi::*;
    unsafe {
        let c = fmi_driver::instantiate(c"a", None);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), fmi2OK);
        let vr = [200u32, 201, 202, 203];
        let mut out = [0.0; 4];
        let n = allocations(|| {
            for k in 1..=10 {
                assert_eq!(fmi2DoStep(c, k as f64 * 0.01, 0.01, fmi2True), fmi2OK);
                assert_eq!(fmi2GetReal(c, vr.as_ptr(), 4, out.as_mut_ptr()), fmi2OK);
            }
        });
        fmi2FreeInstance(c);
        assert_eq!(n, 0, "{n} allocations in 10 fmi2DoStep + fmi2GetReal");
    }
}
