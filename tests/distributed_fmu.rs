//! FMU states hold the distributed pipe (`docs/model.md` 12): a state of a 20-element
//! string saved, serialized and restored into a fresh instance continues bit for bit, and a
//! crafted state whose chain does not fit its `string.elements` (sealed with a valid
//! checksum) is refused with a message, not a crash.

mod fmi_driver;
use ciborium::Value;
use drillsim::fmi::types::*;
use drillsim::fmi::*;
use fmi_driver::{instantiate, seal, Env};

const VR_ELEMENTS: fmi2ValueReference = 138;
/// surface.torque, surface.tension, pipe.speed_middle, pipe.velocity_top, bit.speed.
const VR_OUT: [fmi2ValueReference; 5] = [212, 227, 230, 232, 202];
/// hookload (input), bit.rop.
const VR_HOOKLOAD: fmi2ValueReference = 0;
const VR_ROP: fmi2ValueReference = 201;

/// An instance of a 20-element string past initialization.
unsafe fn running(env: Option<&Env>) -> fmi2Component {
    let c = instantiate(c"chain", env);
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2SetInteger(c, &VR_ELEMENTS, 1, &20), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    c
}

unsafe fn outputs(c: fmi2Component) -> [f64; 5] {
    let mut out = [0.0; 5];
    assert_eq!(fmi2GetReal(c, VR_OUT.as_ptr(), 5, out.as_mut_ptr()), fmi2OK);
    out
}

unsafe fn serialized(c: fmi2Component) -> Vec<u8> {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2OK);
    let mut n = 0;
    assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut n), fmi2OK);
    let mut bytes = vec![0u8; n];
    assert_eq!(
        fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr() as *mut fmi2Byte, n),
        fmi2OK
    );
    assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2OK);
    bytes
}

/// A fresh instance restored to `bytes`, or the status and message of the refusal.
unsafe fn restored(bytes: &[u8], env: &Env) -> Result<fmi2Component, (fmi2Status, String)> {
    let c = instantiate(c"restored", Some(env));
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let st = fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s);
    if st != fmi2OK {
        fmi2FreeInstance(c);
        return Err((st, env.last_error.borrow().clone()));
    }
    assert_eq!(fmi2SetFMUstate(c, s), fmi2OK);
    assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2OK);
    Ok(c)
}

#[test]
fn a_serialized_chain_continues_bit_for_bit() {
    unsafe {
        let c = running(None);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, fmi2True), fmi2OK);
        let bytes = serialized(c);
        assert_eq!(fmi2DoStep(c, 0.5, 0.5, fmi2True), fmi2OK);
        let expected = outputs(c);
        fmi2FreeInstance(c);
        let env = Box::<Env>::default();
        let r = restored(&bytes, &env).expect("the state loads");
        assert_eq!(fmi2DoStep(r, 0.5, 0.5, fmi2True), fmi2OK);
        let got = outputs(r);
        fmi2FreeInstance(r);
        assert_eq!(got.map(f64::to_bits), expected.map(f64::to_bits));
        assert!(got[2] != 0.0, "{got:?}");
    }
}

#[test]
fn surface_tension_is_the_top_elements_in_the_stationary_state() {
    // Constant inputs from the stationary start: the top node moves at the rate of
    // penetration V, so the top element carries the hookload less the top node's buoyed
    // weight and damping, `H_0 - (W_a - D_a V) m_0 / M_a` with `m_0 = m_p / 2N` of the
    // pipe's mass from its geometry (docs/model.md 12).
    let p = drillsim::Params::default();
    let n = 20.0;
    let od = p.pipe.outer_diameter;
    let id = p.pipe.inner_diameter;
    let area = std::f64::consts::FRAC_PI_4 * (od * od - id * id);
    let pipe_mass = p.pipe.mass_factor * p.string.steel_density * area * p.pipe.length;
    let share = pipe_mass / (2.0 * n) / p.string.m_a;
    let w_a = p.buoyancy() * drillsim::model::params::GRAVITY * p.string.m_a;
    unsafe {
        let c = running(None);
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, fmi2True), fmi2OK);
        let (mut hookload, mut rop) = (0.0, 0.0);
        assert_eq!(fmi2GetReal(c, &VR_HOOKLOAD, 1, &mut hookload), fmi2OK);
        assert_eq!(fmi2GetReal(c, &VR_ROP, 1, &mut rop), fmi2OK);
        let tension = outputs(c)[1];
        fmi2FreeInstance(c);
        let expected = hookload - (w_a - p.string.d_a * rop) * share;
        assert!(rop > 0.0);
        assert!(
            ((tension - expected) / (hookload - expected)).abs() < 1e-6,
            "surface.tension {tension} vs {expected} (hookload {hookload})"
        );
    }
}

/// An edit of a decoded state record.
type Edit = fn(&mut Value);

fn field<'a>(v: &'a mut Value, key: &str) -> &'a mut Value {
    let m = v.as_map_mut().expect("a map");
    &mut m
        .iter_mut()
        .find(|(k, _)| k.as_text() == Some(key))
        .expect(key)
        .1
}

#[test]
fn a_state_whose_chain_does_not_fit_is_refused() {
    let bytes = unsafe {
        let c = running(None);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
        let b = serialized(c);
        fmi2FreeInstance(c);
        b
    };
    let edits: [(&str, Edit); 3] = [
        ("another element count", |v| {
            *field(field(field(v, "params"), "string"), "elements") = Value::Integer(21.into())
        }),
        ("the lumped model", |v| {
            *field(field(field(v, "params"), "string"), "elements") = Value::Integer(1.into())
        }),
        ("a short velocity array", |v| {
            let a = field(field(field(v, "sim"), "chain"), "axial_velocity");
            a.as_array_mut().unwrap().pop();
        }),
    ];
    for (what, edit) in edits {
        let mut v: Value = ciborium::from_reader(&bytes[state::TAG.len()..]).unwrap();
        edit(&mut v);
        let mut out = state::TAG.to_vec();
        ciborium::into_writer(&v, &mut out).unwrap();
        let env = Box::<Env>::default();
        match unsafe { restored(&seal(out), &env) } {
            Err((st, msg)) => {
                assert_eq!(st, fmi2Error, "{what}");
                assert!(msg.contains("string.elements"), "{what}: {msg}");
            }
            Ok(c) => {
                unsafe { fmi2FreeInstance(c) };
                panic!("{what}: accepted");
            }
        }
        assert_eq!(env.panics.get(), 0, "{what}: a panic");
    }
}
