//! Grid-exact communication times (docs/cosimulation.md 4): importers that form their
//! communication points as `t += h` (the FMU Compliance Checker, ecos), as `k h` with
//! `h = t_{k+1} - t_k` (fmpy, fmusim), as integer nanoseconds (libcosim), with one long
//! step, with a coarser step on the same grid, with a large start time, or through FMI
//! 3.0 with early returns at every event, all drive the same internal steps: the outputs
//! at every shared communication point are equal bit for bit, in a bit-bounce and
//! stick-slip case whose instability amplifies a difference of one unit in the last place
//! to rad/s within seconds (which these schedules gave before the grid: up to 31.9 rad/s
//! of bit speed).

use drillsim::fmi::fmi3::types::*;
use drillsim::fmi::fmi3::*;
use drillsim::fmi::types::*;
use drillsim::fmi::{self, *};
use drillsim::variables::{by_name, outputs, VarType};
use std::ffi::CString;

/// Communication step, s (ten internal steps of the default 1e-3 s).
const H: f64 = 0.01;
/// Communication points compared.
const N: u64 = 1500;

/// The BM at 420 kN with light axial damping: the bit bounces and sticks.
const SETTINGS: [(&str, f64); 1] = [("string.D_a", 1e5)];

/// Every Real output's bits.
type Bits = Vec<u64>;

fn real_outputs() -> Vec<u32> {
    outputs()
        .filter(|v| v.var_type() == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// An FMI 2.0 instance of the case, initialized at `start`.
unsafe fn instance2(start: f64) -> fmi2Component {
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = CString::new(fmi::xml::guid()).unwrap();
    let c = fmi2Instantiate(
        c"grid".as_ptr(),
        fmi2CoSimulation,
        guid.as_ptr(),
        std::ptr::null(),
        &cb,
        fmi2False,
        fmi2False,
    );
    assert!(!c.is_null());
    assert_eq!(
        fmi2SetupExperiment(c, fmi2False, 0.0, start, fmi2False, 0.0),
        fmi2OK
    );
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    let bm = by_name("regulator.enabled").unwrap().vr;
    assert_eq!(fmi2SetBoolean(c, &bm, 1, &fmi2False), fmi2OK);
    for (name, x) in SETTINGS {
        let vr = by_name(name).unwrap().vr;
        assert_eq!(fmi2SetReal(c, &vr, 1, &x), fmi2OK);
    }
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    c
}

unsafe fn bits2(c: fmi2Component) -> Bits {
    let vrs = real_outputs();
    let mut x = vec![0.0; vrs.len()];
    assert_eq!(
        fmi2GetReal(c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()),
        fmi2OK
    );
    x.iter().map(|x| x.to_bits()).collect()
}

/// The outputs after each of `points` (communication point `k` of the grid `k H`, reached
/// from the previous one as `step(k) = (t, h)`), from an FMI 2.0 instance started at
/// `start`.
fn run2(start: f64, points: &[u64], step: impl Fn(u64, u64, f64) -> (f64, f64)) -> Vec<Bits> {
    unsafe {
        let c = instance2(start);
        let mut out = Vec::new();
        let (mut k0, mut t) = (0, start);
        for &k in points {
            let (from, h) = step(k0, k, t);
            assert_eq!(fmi2DoStep(c, from, h, fmi2True), fmi2OK, "step {k0} -> {k}");
            t = from + h;
            k0 = k;
            out.push(bits2(c));
        }
        fmi2FreeInstance(c);
        out
    }
}

/// `t += h`: the importer's running sum.
fn running_sum(k0: u64, k: u64, t: f64) -> (f64, f64) {
    (t, (k - k0) as f64 * H)
}

/// `t_k = start + k h`, stepped by `t_k - t_{k0}`.
fn products(start: f64) -> impl Fn(u64, u64, f64) -> (f64, f64) {
    move |k0, k, _| {
        let (a, b) = (start + k0 as f64 * H, start + k as f64 * H);
        (a, b - a)
    }
}

/// Integer nanoseconds, converted to seconds at each call.
fn nanoseconds(k0: u64, k: u64, _: f64) -> (f64, f64) {
    let ns = 10_000_000u64;
    ((k0 * ns) as f64 / 1e9, ((k - k0) * ns) as f64 / 1e9)
}

#[test]
fn every_importer_schedule_gives_the_same_bits() {
    let all: Vec<u64> = (1..=N).collect();
    let reference = run2(0.0, &all, products(0.0));
    let first = |k: usize| f64::from_bits(reference[k][2]);
    // The case is the unstable one the rule is for: the bit speed varies over the run.
    let speeds: Vec<f64> = (0..N as usize).map(first).collect();
    let (lo, hi) = speeds
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(hi - lo > 5.0, "bit speed between {lo} and {hi} rad/s");

    let same = |name: &str, points: &[u64], got: Vec<Bits>| {
        for (i, (&k, bits)) in points.iter().zip(&got).enumerate() {
            assert!(
                bits == &reference[k as usize - 1],
                "{name}: outputs differ at communication point {k} (row {i}): bit speed {} against {} rad/s",
                f64::from_bits(bits[2]),
                first(k as usize - 1)
            );
        }
    };
    same("t += h", &all, run2(0.0, &all, running_sum));
    same("integer ns", &all, run2(0.0, &all, nanoseconds));
    let even: Vec<u64> = (2..=N).step_by(2).collect();
    same("2 h steps", &even, run2(0.0, &even, products(0.0)));
    same("one long step", &[N], run2(0.0, &[N], products(0.0)));
    // A start time far from 0: the importer's times are rounded at its magnitude.
    same(
        "start 1000.3, k h",
        &all,
        run2(1000.3, &all, products(1000.3)),
    );
    same(
        "start 1000.3, t += h",
        &all,
        run2(1000.3, &all, running_sum),
    );
}

/// FMI 3.0 with early return: the importer resumes from `lastSuccessfulTime` toward the
/// same communication points, and reads the same bits there.
#[test]
fn early_returns_keep_the_grid() {
    let all: Vec<u64> = (1..=N).collect();
    let reference = run2(0.0, &all, products(0.0));
    unsafe {
        let token = CString::new(fmi3::xml::instantiation_token()).unwrap();
        let c = fmi3InstantiateCoSimulation(
            c"grid3".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            fmi3False,
            fmi3False,
            fmi3False,
            fmi3True,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        let bm = by_name("regulator.enabled").unwrap().vr;
        assert_eq!(fmi3SetBoolean(c, &bm, 1, &fmi3False, 1), fmi3OK);
        for (name, x) in SETTINGS {
            let vr = by_name(name).unwrap().vr;
            assert_eq!(fmi3SetFloat64(c, &vr, 1, &x, 1), fmi3OK);
        }
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        let vrs = real_outputs();
        let mut t = 0.0;
        let mut returns = 0;
        for k in 1..=N {
            let next = k as f64 * H;
            loop {
                let (mut event, mut terminate, mut early, mut last) = (0, 0, 0, 0.0);
                let st = fmi3DoStep(
                    c,
                    t,
                    next - t,
                    1,
                    &mut event,
                    &mut terminate,
                    &mut early,
                    &mut last,
                );
                assert_eq!(st, fmi3OK);
                t = last;
                if early == 0 {
                    break;
                }
                returns += 1;
            }
            let mut x = vec![0.0; vrs.len()];
            let st = fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr(), vrs.len());
            assert_eq!(st, fmi3OK);
            let bits: Bits = x.iter().map(|x| x.to_bits()).collect();
            assert!(
                bits == reference[k as usize - 1],
                "outputs differ at communication point {k} after {returns} early returns"
            );
        }
        assert!(returns > 10, "only {returns} early returns");
        fmi3FreeInstance(c);
    }
}
