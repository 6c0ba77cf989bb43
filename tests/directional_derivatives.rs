//! Directional derivatives through the C ABI of both FMUs (`docs/cosimulation.md`,
//! "Directional derivatives"). The standards define them for Co-Simulation as the partial
//! derivatives of the outputs with respect to the inputs at the current communication
//! point (FMI 2.0 2.1.9, FMI 3.0 2.2.11): the FMU forms the outputs that depend directly
//! on an input again when it is set, so the check is the FMU's own outputs, read without
//! stepping with the input at `v - dv` and `v + dv`, as central differences: every Real
//! output, both inputs, after 2 s of steady drilling, for the lumped pipe, a pipe chain
//! and a stuck bit (where the bit's forces are the last step's, set-valued law and all,
//! and do not move with an input set after it). The declared `dependencies` must hold
//! every pair with a nonzero difference. Bad arguments and states are refused with a
//! message naming the problem, nothing written.

mod fmi_driver;
use drillsim::fmi::fmi3::types::*;
use drillsim::fmi::fmi3::*;
use drillsim::fmi::types::*;
use drillsim::fmi::*;
use drillsim::variables::{self, outputs, Access, VarType};
use fmi_driver::three::{expect_error, instantiate3, serialize3, Log3};
use fmi_driver::{instantiate, serialized, Env};

const INPUTS: [u32; 2] = [0, 1];
const H: f64 = 0.01;

/// The Real outputs' value references.
fn real_outputs() -> Vec<u32> {
    outputs()
        .filter(|v| v.var_type() == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// One of the cases: parameters to set (Real and Integer), the inputs, and what the
/// Jacobian's nonzero entries are.
struct Case {
    name: &'static str,
    reals: &'static [(u32, f64)],
    ints: &'static [(u32, i32)],
    inputs: [f64; 2],
    lumped: bool,
    /// Check with the bit stuck (step on until it is).
    stuck: bool,
}

const CASES: &[Case] = &[
    Case {
        name: "DR, lumped pipe",
        reals: &[],
        ints: &[],
        inputs: [420e3, 80.0 * std::f64::consts::PI / 30.0],
        lumped: true,
        stuck: false,
    },
    Case {
        name: "BM, pipe chain of 4",
        reals: &[(132, 1e-4)],
        ints: &[(138, 4)],
        inputs: [420e3, 80.0 * std::f64::consts::PI / 30.0],
        lumped: false,
        stuck: false,
    },
    // The benchmark at 20 rpm and a low hookload: stick-slip, the bit stuck at times.
    Case {
        name: "BM, stick-slip",
        reals: &[],
        ints: &[],
        inputs: [300e3, 20.0 * std::f64::consts::PI / 30.0],
        lumped: true,
        stuck: true,
    },
];

/// The partial derivatives the FMU must return, from the outputs' formulas
/// (`chain::outputs`): written from the equations, not from the code's table.
fn expected(name: &str, input: u32, lumped: bool) -> f64 {
    match (name, input) {
        ("pipe.speed_top", 1) => 1.0,
        ("pipe.speed_middle", 1) if lumped => 0.5,
        ("surface.tension", 0) if lumped => 1.0,
        _ => 0.0,
    }
}

fn name_of(vr: u32) -> &'static str {
    variables::by_vr(vr).map_or("?", |v| v.name)
}

/// The two faces of the FMUs the checks use: set an input, read Real outputs, take the
/// directional derivative; each returns the status as an `i32` (fmi2Status and
/// fmi3Status are both C ints, OK = 0).
trait Face {
    fn set(&self, vr: u32, x: f64) -> i32;
    fn get(&self, vrs: &[u32], out: &mut [f64]) -> i32;
    fn derivative(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> i32;
    fn step(&self, t: f64) -> i32;
    fn stuck(&self) -> bool;
    fn bits_after_round_trip(&self, vrs: &[u32]) -> Vec<u64>;
}

/// The bits of Real outputs `vrs`.
fn read_bits(face: &dyn Face, vrs: &[u32]) -> Vec<u64> {
    let mut y = vec![f64::NAN; vrs.len()];
    assert_eq!(face.get(vrs, &mut y), 0);
    y.iter().map(|x| x.to_bits()).collect()
}

struct Two(fmi2Component);
struct Three(fmi3Instance);

impl Face for Two {
    fn set(&self, vr: u32, x: f64) -> i32 {
        unsafe { fmi2SetReal(self.0, &vr, 1, &x) }
    }
    fn get(&self, vrs: &[u32], out: &mut [f64]) -> i32 {
        unsafe { fmi2GetReal(self.0, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    fn derivative(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> i32 {
        unsafe {
            fmi2GetDirectionalDerivative(
                self.0,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        }
    }
    fn step(&self, t: f64) -> i32 {
        unsafe { fmi2DoStep(self.0, t, H, fmi2True) }
    }
    fn stuck(&self) -> bool {
        let mut b = 0;
        assert_eq!(unsafe { fmi2GetBoolean(self.0, &210, 1, &mut b) }, fmi2OK);
        b != fmi2False
    }
    /// The outputs after serializing the FMU state and deserializing it into the
    /// instance (the deserialization forms the outputs of the state again and compares).
    fn bits_after_round_trip(&self, vrs: &[u32]) -> Vec<u64> {
        let bytes = serialized(self.0);
        unsafe {
            let c = self.0;
            let mut back: fmi2FMUstate = std::ptr::null_mut();
            let st = fmi2DeSerializeFMUstate(
                c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut back,
            );
            assert_eq!(st, fmi2OK);
            assert_eq!(fmi2SetFMUstate(c, back), fmi2OK);
            assert_eq!(fmi2FreeFMUstate(c, &mut back), fmi2OK);
        }
        read_bits(self, vrs)
    }
}

impl Face for Three {
    fn set(&self, vr: u32, x: f64) -> i32 {
        unsafe { fmi3SetFloat64(self.0, &vr, 1, &x, 1) }
    }
    fn get(&self, vrs: &[u32], out: &mut [f64]) -> i32 {
        let n = vrs.len();
        unsafe { fmi3GetFloat64(self.0, vrs.as_ptr(), n, out.as_mut_ptr(), n) }
    }
    fn derivative(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> i32 {
        unsafe {
            fmi3GetDirectionalDerivative(
                self.0,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        }
    }
    fn step(&self, t: f64) -> i32 {
        let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
        unsafe { fmi3DoStep(self.0, t, H, 1, &mut e, &mut term, &mut early, &mut last) }
    }
    fn stuck(&self) -> bool {
        let mut b = 0;
        assert_eq!(
            unsafe { fmi3GetBoolean(self.0, &210, 1, &mut b, 1) },
            fmi3OK
        );
        b != 0
    }
    fn bits_after_round_trip(&self, vrs: &[u32]) -> Vec<u64> {
        unsafe {
            let c = self.0;
            let mut s: fmi3FMUState = std::ptr::null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut s), fmi3OK);
            let bytes = serialize3(c, s);
            let mut back: fmi3FMUState = std::ptr::null_mut();
            let st = fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut back);
            assert_eq!(st, fmi3OK);
            assert_eq!(fmi3SetFMUState(c, back), fmi3OK);
            assert_eq!(fmi3FreeFMUState(c, &mut s), fmi3OK);
            assert_eq!(fmi3FreeFMUState(c, &mut back), fmi3OK);
        }
        read_bits(self, vrs)
    }
}

/// Central differences of every Real output in each input against the directional
/// derivatives with unit seeds, and a mixed seed against the columns' combination.
/// Returns the largest difference between derivative and central difference.
fn check_against_differences(face: &dyn Face, case: &Case) -> f64 {
    let vrs = real_outputs();
    let n = vrs.len();
    for (vr, x) in INPUTS.iter().zip(case.inputs) {
        assert_eq!(face.set(*vr, x), 0);
    }
    // 2 s of drilling: the transient of the start is over, the state steady (or in
    // its stick-slip cycle).
    let mut k = 0;
    while k < 200 || (case.stuck && !face.stuck()) {
        assert_eq!(face.step(k as f64 * H), 0, "{}: step {k}", case.name);
        k += 1;
        assert!(k < 3000, "{}: the bit never sticks in 30 s", case.name);
    }
    assert_eq!(face.stuck(), case.stuck, "{}: bit.stuck", case.name);
    let mut y0 = vec![f64::NAN; n];
    assert_eq!(face.get(&vrs, &mut y0), 0);
    let mut worst: f64 = 0.0;
    let mut columns = Vec::new();
    for (j, &input) in INPUTS.iter().enumerate() {
        let v = case.inputs[j];
        let dv = 1e-3 * v.abs().max(1.0);
        let (mut up, mut down) = (vec![f64::NAN; n], vec![f64::NAN; n]);
        assert_eq!(face.set(input, v + dv), 0);
        assert_eq!(face.get(&vrs, &mut up), 0);
        // An FMU state taken with the input moved holds outputs of that state.
        let round = face.bits_after_round_trip(&vrs);
        let up_bits: Vec<u64> = up.iter().map(|x| x.to_bits()).collect();
        assert_eq!(
            round, up_bits,
            "{}: outputs after a state round trip",
            case.name
        );
        assert_eq!(face.set(input, v - dv), 0);
        assert_eq!(face.get(&vrs, &mut down), 0);
        assert_eq!(face.set(input, v), 0);
        let mut back = vec![f64::NAN; n];
        assert_eq!(face.get(&vrs, &mut back), 0);
        for (i, (a, b)) in back.iter().zip(&y0).enumerate() {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "{}: {} back",
                case.name,
                name_of(vrs[i])
            );
        }
        let mut seed = [0.0; 2];
        seed[j] = 1.0;
        let mut column = vec![f64::NAN; n];
        assert_eq!(face.derivative(&vrs, &INPUTS, &seed, &mut column), 0);
        for i in 0..n {
            let name = name_of(vrs[i]);
            let difference = (up[i] - down[i]) / (2.0 * dv);
            let err = (column[i] - difference).abs();
            worst = worst.max(err);
            assert!(
                err <= 1e-9,
                "{}: d {name} / d {}: derivative {} vs central difference {difference}",
                case.name,
                name_of(input),
                column[i]
            );
            assert_eq!(
                column[i],
                expected(name, input, case.lumped),
                "{}: d {name} / d {}",
                case.name,
                name_of(input)
            );
            // The declared dependencies hold every pair that moves.
            if difference != 0.0 {
                let v = variables::by_vr(vrs[i]).unwrap();
                let declared = variables::direct_input(v).map(|u| u.vr);
                assert_eq!(declared, Some(input), "{}: {name} not declared", case.name);
            }
        }
        columns.push(column);
    }
    // A seed mixing both inputs: the columns' combination.
    let seed = [0.25, -3.0];
    let mut mixed = vec![f64::NAN; n];
    assert_eq!(face.derivative(&vrs, &INPUTS, &seed, &mut mixed), 0);
    for i in 0..n {
        let want = seed[0] * columns[0][i] + seed[1] * columns[1][i];
        assert_eq!(
            mixed[i],
            want,
            "{}: mixed seed, {}",
            case.name,
            name_of(vrs[i])
        );
    }
    // The bit is still as it was: the sets moved no state.
    assert_eq!(
        face.stuck(),
        case.stuck,
        "{}: bit.stuck after the sets",
        case.name
    );
    worst
}

unsafe fn fmi2_instance(env: &Env, case: &Case) -> fmi2Component {
    let c = instantiate(c"derivatives", Some(env));
    let cats = [c"logStatusError".as_ptr()];
    assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, cats.as_ptr()), fmi2OK);
    for &(vr, x) in case.reals {
        assert_eq!(fmi2SetReal(c, &vr, 1, &x), fmi2OK);
    }
    for &(vr, x) in case.ints {
        assert_eq!(fmi2SetInteger(c, &vr, 1, &x), fmi2OK);
    }
    let bm = [100u32];
    let enabled = case.name.starts_with("DR") as fmi2Boolean;
    assert_eq!(fmi2SetBoolean(c, bm.as_ptr(), 1, &enabled), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    c
}

unsafe fn fmi3_instance(log: &Log3, case: &Case) -> fmi3Instance {
    let c = instantiate3(log, false, false);
    for &(vr, x) in case.reals {
        assert_eq!(fmi3SetFloat64(c, &vr, 1, &x, 1), fmi3OK);
    }
    for &(vr, x) in case.ints {
        assert_eq!(fmi3SetInt32(c, &vr, 1, &x, 1), fmi3OK);
    }
    let enabled = case.name.starts_with("DR") as fmi3Boolean;
    assert_eq!(fmi3SetBoolean(c, &100, 1, &enabled, 1), fmi3OK);
    assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
    assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
    c
}

#[test]
fn fmi2_derivatives_equal_central_differences_of_the_outputs() {
    for case in CASES {
        let env = Box::<Env>::default();
        unsafe {
            let c = fmi2_instance(&env, case);
            let worst = check_against_differences(&Two(c), case);
            println!(
                "FMI 2.0, {}: largest |derivative - central difference| {worst:e}",
                case.name
            );
            // After termination the outputs stay, and so do their derivatives.
            assert_eq!(fmi2Terminate(c), fmi2OK);
            let (u, k) = ([229u32], [1u32]);
            let mut d = f64::NAN;
            let st = fmi2GetDirectionalDerivative(c, u.as_ptr(), 1, k.as_ptr(), 1, &2.0, &mut d);
            assert_eq!((st, d), (fmi2OK, 2.0));
            fmi2FreeInstance(c);
        }
    }
}

#[test]
fn fmi3_derivatives_equal_central_differences_of_the_outputs() {
    for case in CASES {
        let log = Log3::default();
        unsafe {
            let c = fmi3_instance(&log, case);
            let worst = check_against_differences(&Three(c), case);
            println!(
                "FMI 3.0, {}: largest |derivative - central difference| {worst:e}",
                case.name
            );
            assert_eq!(fmi3Terminate(c), fmi3OK);
            let mut d = f64::NAN;
            let st = fmi3GetDirectionalDerivative(c, &229, 1, &1, 1, &2.0, 1, &mut d, 1);
            assert_eq!((st, d), (fmi3OK, 2.0));
            fmi3FreeInstance(c);
        }
    }
}

/// The model descriptions declare, for each output, the inputs of its feedthrough and
/// nothing else (FMI 2.0 by index, FMI 3.0 by value reference).
#[test]
fn the_declared_dependencies_are_the_feedthrough() {
    let md2 = drillsim::fmi::xml::model_description();
    let md3 = drillsim::fmi::fmi3::xml::model_description();
    assert!(md2.contains("providesDirectionalDerivative=\"true\""));
    assert!(md3.contains("providesDirectionalDerivatives=\"true\""));
    let index = |vr: u32| {
        variables::VARIABLES
            .iter()
            .position(|v| v.vr == vr)
            .unwrap()
            + 1
    };
    for v in outputs() {
        let input = expected_dependency(v.name);
        let deps2 = input.map_or(String::new(), |u| index(u).to_string());
        let line2 = format!(
            "<Unknown index=\"{}\" dependencies=\"{deps2}\"/>",
            index(v.vr)
        );
        assert!(md2.contains(&line2), "FMI 2.0: {line2}");
        let deps3 = input.map_or(String::new(), |u| u.to_string());
        let line3 = format!(
            "<Output valueReference=\"{}\" dependencies=\"{deps3}\"/>",
            v.vr
        );
        assert!(md3.contains(&line3), "FMI 3.0: {line3}");
    }
}

/// Which input an output may depend on directly, from the formulas: the top drive's
/// speed for the pipe's top and middle speeds, the hookload for the tension.
fn expected_dependency(name: &str) -> Option<u32> {
    match name {
        "pipe.speed_top" | "pipe.speed_middle" => Some(1),
        "surface.tension" => Some(0),
        _ => None,
    }
}

#[test]
fn fmi2_bad_arguments_and_states_are_refused_with_messages() {
    let env = Box::<Env>::default();
    let last = || env.last_error.borrow().clone();
    unsafe {
        let c = instantiate(c"bad", Some(&env));
        let cats = [c"logStatusError".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, cats.as_ptr()), fmi2OK);
        let (u, k) = ([229u32], [1u32]);
        let mut d = f64::NAN;
        let call = |u: &[u32], k: &[u32], seed: &[f64], d: &mut f64| {
            fmi2GetDirectionalDerivative(
                c,
                u.as_ptr(),
                u.len(),
                k.as_ptr(),
                k.len(),
                seed.as_ptr(),
                d,
            )
        };
        let refused = |st: fmi2Status, words: &[&str], d: f64| {
            assert_eq!(st, fmi2Error);
            let m = last();
            assert!(m.starts_with("fmi2GetDirectionalDerivative: "), "{m}");
            for w in words {
                assert!(m.contains(w), "{w:?} not in {m:?}");
            }
            assert!(d.is_nan(), "nothing written");
        };
        refused(
            call(&u, &k, &[1.0], &mut d),
            &["not allowed in state instantiated"],
            d,
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        // In initialization: of the stationary start (d pipe.speed_top / d topdrive.speed
        // is 1 there too, by central differences).
        assert_eq!(call(&u, &k, &[1.0], &mut d), fmi2OK);
        assert!((d - 1.0).abs() < 1e-6, "{d}");
        d = f64::NAN;
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        refused(
            call(&[9999], &k, &[1.0], &mut d),
            &["unknown value reference 9999"],
            d,
        );
        refused(
            call(&u, &[9999], &[1.0], &mut d),
            &["unknown value reference 9999"],
            d,
        );
        refused(
            call(&[0], &k, &[1.0], &mut d),
            &["`hookload`", "not an output"],
            d,
        );
        refused(
            call(&[101], &k, &[1.0], &mut d),
            &["`string.M_a`", "parameter"],
            d,
        );
        refused(
            call(&u, &[201], &[1.0], &mut d),
            &["`bit.rop`", "not an input"],
            d,
        );
        refused(
            call(&u, &[101], &[1.0], &mut d),
            &["`string.M_a`", "not an input"],
            d,
        );
        refused(
            call(&[210], &k, &[1.0], &mut d),
            &["`bit.stuck`", "Boolean"],
            d,
        );
        refused(call(&u, &k, &[f64::NAN], &mut d), &["seed[0]", "finite"], d);
        let st = fmi2GetDirectionalDerivative(c, std::ptr::null(), 1, k.as_ptr(), 1, &1.0, &mut d);
        refused(st, &["vUnknown_ref is NULL"], d);
        let st = fmi2GetDirectionalDerivative(c, u.as_ptr(), 1, std::ptr::null(), 1, &1.0, &mut d);
        refused(st, &["vKnown_ref is NULL"], d);
        let st =
            fmi2GetDirectionalDerivative(c, u.as_ptr(), 1, k.as_ptr(), 1, std::ptr::null(), &mut d);
        refused(st, &["dvKnown is NULL"], d);
        let st = fmi2GetDirectionalDerivative(
            c,
            u.as_ptr(),
            1,
            k.as_ptr(),
            1,
            &1.0,
            std::ptr::null_mut(),
        );
        refused(st, &["dvUnknown is NULL"], d);
        // No unknowns, no knowns: nothing to do, NULL or not.
        let st = fmi2GetDirectionalDerivative(
            c,
            std::ptr::null(),
            0,
            std::ptr::null(),
            0,
            std::ptr::null(),
            std::ptr::null_mut(),
        );
        assert_eq!(st, fmi2OK);
        // No knowns: the derivative of every unknown is 0.
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c,
                u.as_ptr(),
                1,
                std::ptr::null(),
                0,
                std::ptr::null(),
                &mut d
            ),
            fmi2OK
        );
        assert_eq!(d, 0.0);
        assert_eq!(env.panics.get(), 0);
        fmi2FreeInstance(c);
    }
}

#[test]
fn fmi3_bad_arguments_and_states_are_refused_with_messages() {
    let log = Log3::default();
    unsafe {
        let c = instantiate3(&log, false, false);
        let (u, k) = (229u32, 1u32);
        let mut d = f64::NAN;
        expect_error(
            &log,
            fmi3GetDirectionalDerivative(c, &u, 1, &k, 1, &1.0, 1, &mut d, 1),
            &["not allowed in state Instantiated"],
        );
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        assert_eq!(
            fmi3GetDirectionalDerivative(c, &u, 1, &k, 1, &1.0, 1, &mut d, 1),
            fmi3OK
        );
        assert!((d - 1.0).abs() < 1e-6, "{d}");
        d = f64::NAN;
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        for (unknown, known, words) in [
            (9999, k, &["unknown value reference 9999"][..]),
            (u, 9999, &["unknown value reference 9999"]),
            (0, k, &["`hookload`", "not an output"]),
            (u, 201, &["`bit.rop`", "not an input"]),
            (210, k, &["`bit.stuck`", "Boolean"]),
        ] {
            let st = fmi3GetDirectionalDerivative(c, &unknown, 1, &known, 1, &1.0, 1, &mut d, 1);
            expect_error(&log, st, words);
        }
        let st = fmi3GetDirectionalDerivative(c, &u, 1, &k, 1, &f64::INFINITY, 1, &mut d, 1);
        expect_error(&log, st, &["seed[0]", "finite"]);
        let st = fmi3GetDirectionalDerivative(c, &u, 1, &k, 1, &1.0, 2, &mut d, 1);
        expect_error(&log, st, &["nSeed = 2"]);
        let st = fmi3GetDirectionalDerivative(c, &u, 1, &k, 1, &1.0, 1, &mut d, 0);
        expect_error(&log, st, &["nSensitivity = 0"]);
        let st = fmi3GetDirectionalDerivative(c, std::ptr::null(), 1, &k, 1, &1.0, 1, &mut d, 1);
        expect_error(&log, st, &["unknowns is NULL"]);
        let st = fmi3GetDirectionalDerivative(c, &u, 1, std::ptr::null(), 1, &1.0, 1, &mut d, 1);
        expect_error(&log, st, &["knowns is NULL"]);
        let st = fmi3GetDirectionalDerivative(c, &u, 1, &k, 1, std::ptr::null(), 1, &mut d, 1);
        expect_error(&log, st, &["seed is NULL"]);
        let st = fmi3GetDirectionalDerivative(c, &u, 1, &k, 1, &1.0, 1, std::ptr::null_mut(), 1);
        expect_error(&log, st, &["sensitivity is NULL"]);
        assert!(d.is_nan(), "nothing written");
        for e in log.errors() {
            assert!(e.starts_with("fmi3GetDirectionalDerivative: "), "{e}");
            assert!(!e.contains("internal error"), "{e}");
        }
        // In Event Mode the outputs are those of Step Mode, and so are their derivatives.
        fmi3FreeInstance(c);
        let log = Log3::default();
        let c = instantiate3(&log, true, false);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        let st = fmi3GetDirectionalDerivative(c, &u, 1, &k, 1, &3.0, 1, &mut d, 1);
        assert_eq!((st, d), (fmi3OK, 3.0), "{:?}", log.errors());
        fmi3FreeInstance(c);
    }
}

/// The variable table and the model agree on which inputs there are: the two the cases
/// vary, and the motor torque (`topdrive.torque`, 2), which no output follows directly
/// (it moves the top drive's speed through its inertia).
#[test]
fn the_knowns_are_the_inputs() {
    let inputs: Vec<u32> = variables::VARIABLES
        .iter()
        .filter(|v| matches!(v.access, Access::Input(..)))
        .map(|v| v.vr)
        .collect();
    assert_eq!(inputs, [INPUTS[0], INPUTS[1], 2]);
}

/// In initialization the derivatives are those of the stationary start: against the
/// stationary ROP of `docs/model.md` 6 in full contact, `V = (W_0 - n a sigma l) /
/// (2 pi a zeta eps / Omega + D_a)` with `W_0 = W_s - H`, differentiated by hand with
/// respect to the hookload, the top-drive speed and the parameter `string.D_a`.
#[test]
fn in_initialization_the_derivatives_are_the_stationary_states() {
    use drillsim::cosim::Slave;
    let vr = |name: &str| variables::by_name(name).expect(name).vr;
    let mut slave = Slave::new();
    slave
        .set::<bool>(&[vr("regulator.enabled")], |_| false)
        .unwrap();
    let (hookload, omega) = (420e3, 80.0 * std::f64::consts::PI / 30.0);
    slave
        .set::<f64>(&[vr("hookload"), vr("topdrive.speed")], |i| {
            [hookload, omega][i]
        })
        .unwrap();
    slave.enter_initialization().unwrap();
    let p = slave.params().clone();
    let (a, zeta, eps) = (p.bit.radius, p.bit.zeta, p.rock.epsilon);
    let bound = p.bit.blades as f64 * a * p.rock.sigma * p.bit.wearflat;
    let k = 2.0 * std::f64::consts::PI * a * zeta * eps;
    let rop = slave.outputs().unwrap().bit_rop;
    // W_0 from the stationary ROP itself (the string's weight is the model's).
    let w0 = rop * (k / omega + p.string.d_a) + bound;
    let denominator = k / omega + p.string.d_a;
    let expected = [
        -1.0 / denominator,
        (w0 - bound) * k / (omega * omega) / (denominator * denominator),
        -rop / denominator,
    ];
    let knowns = [vr("hookload"), vr("topdrive.speed"), vr("string.D_a")];
    for (j, want) in expected.into_iter().enumerate() {
        let mut seed = [0.0; 3];
        seed[j] = 1.0;
        let mut d = [f64::NAN];
        slave
            .directional_derivative(&[vr("bit.rop")], &knowns, &seed, &mut d)
            .unwrap();
        assert!(
            (d[0] - want).abs() <= 1e-6 * want.abs(),
            "d bit.rop / d {}: {} against {want}",
            variables::by_vr(knowns[j]).unwrap().name,
            d[0]
        );
    }
    // A known that is neither an input nor a Real parameter is refused, nothing written.
    let mut d = [f64::NAN];
    let e = slave
        .directional_derivative(&[vr("bit.rop")], &[vr("bit.wob")], &[1.0], &mut d)
        .unwrap_err();
    assert!(format!("{e}").contains("bit.wob"), "{e}");
    assert!(d[0].is_nan());
}
