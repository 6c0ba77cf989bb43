//! Criterion benchmark of a rig cycle (issue 11): every 1 ms a rig controller sets the two
//! inputs (hookload, top-drive speed), takes one communication step of 1 ms and reads ten
//! outputs. The cycle's cost beyond its internal steps is the interface's overhead; the
//! goal is at most 5 %. Three runs over the same stretch of the DR's limit cycle (the
//! default scenario from 30 s on, same inputs, so the same trajectory):
//!
//! - `bare steps`: the internal steps alone, `Simulation::step` on a copy of the slave's
//!   simulation (one per cycle at the default `solver.step` of 1e-3 s);
//! - `slave`: the version-neutral co-simulation slave (`Slave::set`, `do_step`, `get`);
//! - `fmi2`: the exported C functions (`fmi2SetReal`, `fmi2DoStep`, `fmi2GetReal`), with
//!   their argument checks, state-machine guard and panic barrier.
//!
//! Each at the default step and at 1e-4 s (ten internal steps per cycle). The overhead is
//! `(cycle - bare) / bare` of the medians; docs/performance.md reports it. The clock is the
//! CPU time of the benchmark's thread (`cpu_time::ThreadTime`, as the work-precision study
//! uses): on the shared machine, time spent waiting for a core is not counted.
//!
//! With `DRILLSIM_RIG_COST=<run>,<step>,<cycles>` in the environment (`run` one of `bare`,
//! `slave`, `fmi2`), the binary runs no benchmark: it takes `cycles` cycles of that run
//! once, from [`START`], inside [`measured_cycles`], for callgrind to count
//! (`scripts/measure-cost.sh` collects only inside that function and splits off the
//! internal steps, `Simulation::general_step` and `locked_step`).

use cpu_time::ThreadTime as Instant;
use criterion::{black_box, criterion_group, Criterion};
use drillsim::cosim::Slave;
use drillsim::fmi::types::*;
use drillsim::fmi::*;
use drillsim::variables::{DEFAULT_HOOKLOAD, DEFAULT_TOPDRIVE_SPEED};
use drillsim::Simulation;
use std::ffi::CString;
use std::time::Duration;

/// The rig's cycle, s.
const CYCLE: f64 = 1e-3;
/// Where the measured stretch starts, s: inside the DR's limit cycle.
const START: f64 = 30.0;
/// The inputs the rig sets (value references 0 and 1).
const INPUTS: [u32; 2] = [0, 1];
/// The outputs the rig reads: depth, ROP, bit speed, WOB and its cutting and contact
/// parts, TOB, depth of cut, surface torque, regulator contraction.
const OUTPUTS: [u32; 10] = [200, 201, 202, 203, 204, 205, 206, 209, 212, 213];

/// A slave at [`START`] with internal step `step`.
fn slave(step: f64) -> Slave {
    let mut s = Slave::new();
    s.set::<f64>(&[132], |_| step).unwrap();
    s.enter_initialization().unwrap();
    s.exit_initialization().unwrap();
    let mut t = 0.0;
    while t < START - 0.5 * CYCLE {
        t = s.do_step(t, CYCLE).unwrap().time;
    }
    s
}

/// One rig cycle on the slave from time `t`; the time reached.
fn slave_cycle(s: &mut Slave, t: f64, out: &mut [f64; 10]) -> f64 {
    let inputs = [DEFAULT_HOOKLOAD, DEFAULT_TOPDRIVE_SPEED];
    s.set::<f64>(&INPUTS, |i| inputs[i]).unwrap();
    let t = s.do_step(t, CYCLE).unwrap().time;
    s.get::<f64>(&OUTPUTS, |i, x| out[i] = x).unwrap();
    t
}

/// An FMI 2.0 instance at [`START`] with internal step `step`, its FMU state there and its
/// time (the sum of the steps, as the importer keeps it).
fn fmi2_instance(step: f64) -> (fmi2Component, fmi2FMUstate, f64) {
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = CString::new(xml::guid()).unwrap();
    let name = c"rig";
    // SAFETY: valid strings, callbacks and buffers of the stated lengths.
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            fmi2False,
            fmi2False,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetReal(c, [132].as_ptr(), 1, [step].as_ptr()), fmi2OK);
        assert_eq!(
            fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let mut t = 0.0;
        while t < START - 0.5 * CYCLE {
            assert_eq!(fmi2DoStep(c, t, CYCLE, fmi2True), fmi2OK);
            t += CYCLE;
        }
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), fmi2OK);
        (c, state, t)
    }
}

/// One rig cycle through the C functions from time `t`; the time reached.
///
/// # Safety
/// `c` is a live instance in step mode.
unsafe fn fmi2_cycle(c: fmi2Component, t: f64, out: &mut [f64; 10]) -> f64 {
    let inputs = [DEFAULT_HOOKLOAD, DEFAULT_TOPDRIVE_SPEED];
    let ok = fmi2SetReal(c, INPUTS.as_ptr(), 2, inputs.as_ptr()) == fmi2OK
        && fmi2DoStep(c, t, CYCLE, fmi2True) == fmi2OK
        && fmi2GetReal(c, OUTPUTS.as_ptr(), 10, out.as_mut_ptr()) == fmi2OK;
    assert!(ok, "a rig cycle failed at t = {t} s");
    t + CYCLE
}

fn rig_cycle(c: &mut Criterion) {
    let mut g = c.benchmark_group("rig cycle 1 ms");
    g.measurement_time(Duration::from_secs(6));
    for step in [1e-3, 1e-4] {
        let start = slave(step);
        let sim: Simulation = start.simulation().unwrap().clone();
        let per_cycle = (CYCLE / step).round() as usize;
        // The three runs follow the same trajectory: checked once, outside the timing.
        {
            let (mut s, mut bare) = (start.clone(), sim.clone());
            let mut out = [0.0; 10];
            let mut t = start.time();
            for _ in 0..2000 {
                t = slave_cycle(&mut s, t, &mut out);
                for _ in 0..per_cycle {
                    bare.step().unwrap();
                }
            }
            let (a, b) = (s.simulation().unwrap().outputs(), bare.outputs());
            assert!(
                (a.bit_speed - b.bit_speed).abs() <= 1e-9 * b.bit_speed.abs().max(1.0),
                "the slave and the bare steps part: {} against {}",
                a.bit_speed,
                b.bit_speed
            );
        }
        // Each sample starts over at START; `iters` cycles (or their internal steps) timed.
        g.bench_function(format!("bare steps, step {step:e} s"), |b| {
            b.iter_custom(|iters| {
                let mut s = sim.clone();
                let clock = Instant::now();
                // The internal steps of `iters` cycles, the outputs formed once a cycle as
                // the slave forms them.
                let mut t = s.time();
                for _ in 0..iters {
                    t += CYCLE;
                    s.advance_to(t).unwrap();
                }
                black_box(s.outputs().bit_rop);
                clock.elapsed()
            })
        });
        g.bench_function(format!("slave, step {step:e} s"), |b| {
            b.iter_custom(|iters| {
                let mut s = start.clone();
                let mut out = [0.0; 10];
                let mut t = s.time();
                let clock = Instant::now();
                for _ in 0..iters {
                    t = slave_cycle(&mut s, t, &mut out);
                }
                black_box(out);
                clock.elapsed()
            })
        });
        let (c, state, t_start) = fmi2_instance(step);
        g.bench_function(format!("fmi2, step {step:e} s"), |b| {
            b.iter_custom(|iters| {
                let mut out = [0.0; 10];
                let mut t = t_start;
                // SAFETY: `c` is live and in step mode; `state` is its own FMU state.
                unsafe {
                    assert_eq!(fmi2SetFMUstate(c, state), fmi2OK);
                    let clock = Instant::now();
                    for _ in 0..iters {
                        t = fmi2_cycle(c, t, &mut out);
                    }
                    black_box(out);
                    clock.elapsed()
                }
            })
        });
        // SAFETY: the instance and its state are not used after this.
        unsafe {
            let mut state = state;
            fmi2FreeFMUstate(c, &mut state);
            fmi2FreeInstance(c);
        }
    }
    g.finish();
}

/// One of the three runs, at [`START`].
enum Rig {
    /// The internal steps alone.
    Bare(Simulation),
    /// Through the slave.
    Slave(Slave),
    /// Through the exported C functions.
    Fmi2(fmi2Component),
}

/// `cycles` cycles of `rig` from time `t`; the time
/// reached. What callgrind counts: the setup before it is not.
#[inline(never)]
fn measured_cycles(rig: &mut Rig, cycles: usize, mut t: f64) -> f64 {
    let mut out = [0.0; 10];
    for _ in 0..cycles {
        t = match rig {
            // The same internal steps as the slave's, the outputs formed once at the end.
            Rig::Bare(sim) => {
                sim.advance_to(t + CYCLE).unwrap();
                t + CYCLE
            }
            Rig::Slave(s) => slave_cycle(s, t, &mut out),
            // SAFETY: the instance is live and in step mode.
            Rig::Fmi2(c) => unsafe { fmi2_cycle(*c, t, &mut out) },
        };
    }
    black_box(out);
    t
}

/// The cost run of `DRILLSIM_RIG_COST` (see the header).
fn cost_run(spec: &str) {
    let parts: Vec<&str> = spec.split(',').map(str::trim).collect();
    let [run, step, cycles] = parts[..] else {
        panic!("DRILLSIM_RIG_COST={spec}: expected <bare|slave|fmi2>,<step>,<cycles>");
    };
    let step: f64 = step.parse().expect("DRILLSIM_RIG_COST: the step, s");
    let cycles: usize = cycles.parse().expect("DRILLSIM_RIG_COST: the cycle count");
    let (mut rig, t) = match run {
        "bare" | "slave" => {
            let s = slave(step);
            let t = s.time();
            if run == "bare" {
                (Rig::Bare(s.simulation().unwrap().clone()), t)
            } else {
                (Rig::Slave(s), t)
            }
        }
        "fmi2" => {
            let (c, _state, t) = fmi2_instance(step);
            (Rig::Fmi2(c), t)
        }
        other => panic!("DRILLSIM_RIG_COST: unknown run `{other}` (bare, slave or fmi2)"),
    };
    let end = measured_cycles(&mut rig, cycles, t);
    println!("{run}: {cycles} cycles of 1 ms from {t} s to {end} s, step {step:e} s");
}

criterion_group!(benches, rig_cycle);

fn main() {
    if let Ok(spec) = std::env::var("DRILLSIM_RIG_COST") {
        cost_run(&spec);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
