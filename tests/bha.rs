//! The string from its dimensions (`docs/model.md` 9, the scenario's `bha`): the defaults
//! follow from their own pipe and collars, field units equal their SI twin, a field-unit
//! BHA matches the oilfield hand calculation, and a derived parameter is never set twice.

mod common;
use common::rel;
use drillsim::scenario::Scenario;
use serde_json::json;

/// The defaults' pipe and collars (`docs/model.md` 9) as a `bha`.
fn default_bha() -> serde_json::Value {
    json!({
        "pipe": {"od": "5 in", "id": "108.6 mm", "length": 1500, "mass_factor": 1.1},
        "collars_above": [{"od": "6.75 in", "id": "2.8125 in", "length": 120}],
        "collars_below": [{"od": "6.75 in", "id": "2.8125 in", "length": 30}],
        "bit": {"diameter": "8.75 in", "blades": 4}
    })
}

/// The question of issue 27: a 12.25 in bit, 9,843 ft of 5 in 21.9 lbm/ft pipe, 8 in collars.
fn field_bha() -> serde_json::Value {
    json!({
        "pipe": {"od": "5 in", "id": "4.276 in", "length": "9843 ft", "weight": "21.9 lbm/ft"},
        "collars_above": [{"od": "8 in", "id": "2.8125 in", "length": "400 ft"},
                          {"od": "6.5 in", "id": "2.8125 in", "length": "60 ft"}],
        "collars_below": [{"od": "8 in", "id": "2.8125 in", "length": "90 ft"}],
        "bit": {"diameter": "12.25 in", "blades": 5},
        "mud_density": "10 ppg",
        "stabilizer_diameter": "12.125 in"
    })
}

fn scenario(doc: serde_json::Value) -> Result<Scenario, String> {
    Scenario::parse(&doc.to_string()).map_err(|e| e.to_string())
}

fn with_bha(bha: serde_json::Value) -> Scenario {
    scenario(json!({ "bha": bha })).unwrap()
}

#[test]
fn the_defaults_follow_from_their_pipe_and_collars() {
    let d = drillsim::Params::default();
    let p = with_bha(default_bha()).params;
    for (name, got, want, tol) in [
        ("M_a", p.string.m_a, d.string.m_a, 1e-3),
        ("I_a", p.string.i_a, d.string.i_a, 1e-3),
        ("C_p", p.string.c_p, d.string.c_p, 1e-3),
        ("M_b", p.string.m_b, d.string.m_b, 1e-3),
        // The defaults' 19.4 is rounded from 19.375.
        ("I_b", p.string.i_b, d.string.i_b, 1.5e-3),
        ("D_a", p.string.d_a, d.string.d_a, 1e-3),
        ("D_ta", p.string.d_ta, d.string.d_ta, 1e-3),
        ("D_tb", p.string.d_tb, d.string.d_tb, 1.5e-3),
        ("bit.radius", p.bit.radius, d.bit.radius, 1e-3),
        (
            "stabilizer_radius",
            p.well.stabilizer_radius,
            d.well.stabilizer_radius,
            1e-3,
        ),
    ] {
        assert!(rel(got, want) < tol, "{name}: {got} vs the default {want}");
    }
    assert_eq!(p.pipe, d.pipe, "the pipe's geometry is the default's");
}

#[test]
fn a_field_unit_bha_equals_its_si_twin() {
    let field = with_bha(field_bha());
    // The same string in SI: lengths are exact decimals of the inch and foot; the weight
    // (lbm/ft) and the mud (ppg) are quotients, written here to 17 digits.
    let si = with_bha(json!({
        "pipe": {"od": 0.127, "id": 0.1086104, "length": 3000.1464, "weight": 32.59079036417323},
        "collars_above": [{"od": 0.2032, "id": 0.0714375, "length": 121.92},
                          {"od": 0.1651, "id": 0.0714375, "length": 18.288}],
        "collars_below": [{"od": 0.2032, "id": 0.0714375, "length": 27.432}],
        "bit": {"diameter": 0.31115, "blades": 5},
        "mud_density": 1198.2642731689664,
        "stabilizer_diameter": 0.307975
    }));
    assert_eq!(field.bha.len(), si.bha.len());
    for ((name, a), (_, b)) in field.bha.iter().zip(&si.bha) {
        assert_eq!(a.to_bits(), b.to_bits(), "{name}: field {a} vs SI {b}");
    }
    assert_eq!(field.params, si.params);
}

#[test]
fn the_field_bha_matches_the_oilfield_hand_calculation() {
    let s = with_bha(field_bha());
    let p = &s.params;
    const LBM: f64 = 0.45359237;
    // Collar weight per foot, 2.67 (OD^2 - ID^2) lbm/ft with the diameters in inches (the
    // rule of thumb for 490 lbm/ft3 steel, 7,849 kg/m3).
    let collar = |od: f64, id: f64| 2.67 * (od * od - id * id);
    let below = collar(8.0, 2.8125) * 90.0 * LBM;
    assert!(
        rel(p.string.m_b, below) < 2e-3,
        "M_b {} vs {below}",
        p.string.m_b
    );
    let above = (21.9 * 9843.0 + collar(8.0, 2.8125) * 400.0 + collar(6.5, 2.8125) * 60.0) * LBM;
    assert!(
        rel(p.string.m_a, above) < 2e-3,
        "M_a {} vs {above}",
        p.string.m_a
    );
    // Buoyed weight with the buoyancy factor 1 - mud / 65.5 ppg (steel), in lbf.
    let buoyed = (1.0 - 10.0 / 65.5) * (above + below) * 9.81;
    assert!(
        rel(s.string_weight(), buoyed) < 2e-3,
        "W_s {} vs {buoyed}",
        s.string_weight()
    );
    // C_p = G J / L: 11.5e6 psi, J = pi/32 (5^4 - 4.276^4) in^4 over 9,843 ft, in lbf ft/rad.
    let j = std::f64::consts::PI / 32.0 * (5f64.powi(4) - 4.276f64.powi(4));
    let c_p_lbf_ft = 11.5e6 * j / (9843.0 * 12.0) / 12.0;
    let c_p = c_p_lbf_ft * 4.4482216152605 * 0.3048;
    assert!(
        rel(p.string.c_p, c_p) < 2e-3,
        "C_p {} vs {c_p}",
        p.string.c_p
    );
    assert_eq!(p.bit.blades, 5);
    assert_eq!(p.bit.radius, 0.155575);
}

#[test]
fn any_number_of_elements_describes_the_same_string() {
    // Lumped and distributed strings from one BHA have the same stationary state and the
    // same rigid-body totals; neither warns that a parameter has no effect.
    let mut lumped = with_bha(field_bha());
    lumped.set("wob", &json!(150e3)).unwrap();
    // The BM: the default tool's 150 kN preload would leave its stop at this weight.
    lumped.set("regulator.enabled", &json!(false)).unwrap();
    lumped.duration = 1.0;
    let mut chain = lumped.clone();
    chain.params.string.elements = 20;
    chain.validate().unwrap();
    let a = drillsim::driver::run_with(&lumped, |_, _| Ok(())).unwrap();
    let b = drillsim::driver::run_with(&chain, |_, _| Ok(())).unwrap();
    assert!(a.warnings.is_empty(), "{:?}", a.warnings);
    assert!(b.warnings.is_empty(), "{:?}", b.warnings);
    assert!(rel(a.summary.avg_rop, b.summary.avg_rop) < 1e-6);
    // The driller's weight W_0 less the axial damper's drag at the drilling speed.
    let wob = 150e3 - lumped.params.string.d_a * a.summary.avg_rop;
    assert!(
        rel(a.summary.mean_wob, wob) < 1e-9,
        "{} vs {wob}",
        a.summary.mean_wob
    );
    let m = drillsim::model::pipe::PipeProperties::new(&chain.params).mass;
    assert!(m < chain.params.string.m_a, "the pipe fits in M_a");
}

#[test]
fn a_derived_parameter_is_never_given_twice() {
    let e = scenario(json!({"bha": default_bha(), "parameters": {"string.M_a": 7e4}})).unwrap_err();
    assert!(
        e.contains("parameters.string.M_a") && e.contains("bha"),
        "{e}"
    );
    let e =
        scenario(json!({"parameters": {"pipe.length": 900}, "bha": default_bha()})).unwrap_err();
    assert!(e.contains("parameters.pipe.length"), "{e}");
    // The dampers are the defaults' rates, a starting point: a given one stands.
    let s = scenario(json!({"bha": field_bha(), "parameters": {"string.D_a": 5e5}})).unwrap();
    assert_eq!(s.params.string.d_a, 5e5);
    assert!(s.bha.contains(&("string.D_a", 5e5)));
    // After parsing too (`--set`, sweeps).
    let mut s = with_bha(field_bha());
    let e = s.set("string.C_p", &json!(500)).unwrap_err().to_string();
    assert!(e.contains("string.C_p") && e.contains("bha"), "{e}");
    s.set("string.D_ta", &json!(80)).unwrap();
    s.set("string.elements", &json!(10)).unwrap();
}

#[test]
fn bad_dimensions_name_their_field() {
    let cases = [
        (json!({"pipe": 1}), "bha.pipe"),
        (
            json!({"pipe": {"od": "5 inch", "id": 0.1, "length": 1}}),
            "bha.pipe.od",
        ),
        (
            json!({"pipe": {"od": "5 in", "id": "5 in", "length": 1}}),
            "bha.pipe.id",
        ),
        (
            json!({"pipe": {"od": "5 in", "id": "4 in", "length": "-3 ft"}}),
            "bha.pipe.length",
        ),
        (
            json!({"pipe": {"od": "5 in", "id": "4 in", "length": 1, "weight": "1 lbm/ft"}}),
            "bha.pipe.weight",
        ),
        (
            json!({"pipe": {"od": "5 in", "id": "4 in", "length": 1, "weight": "20 lbm/ft", "mass_factor": 1.1}}),
            "bha.pipe.weight",
        ),
        (json!({"collars_below": []}), "bha.collars_below"),
        (
            json!({"collars_above": [{"od": 0.2, "id": 0.07}]}),
            "bha.collars_above[0].length",
        ),
        (
            json!({"bit": {"diameter": "12.25 in", "blades": 2.5}}),
            "bha.bit.blades",
        ),
        (json!({"bit": {"diameter": "12.25 in"}}), "bha.bit.blades"),
        (json!({"mud_density": "10 lbm/gal"}), "bha.mud_density"),
        (
            json!({"stabilizer_diameter": "13 in"}),
            "bha.stabilizer_diameter",
        ),
        (
            json!({"steel": {"shear_modulus": "79.3 ksi"}}),
            "bha.steel.shear_modulus",
        ),
        (json!({"collar": []}), "bha.collar"),
    ];
    for (change, field) in cases {
        let mut bha = field_bha();
        for (k, v) in change.as_object().unwrap() {
            bha[k] = v.clone();
        }
        let e = scenario(json!({ "bha": bha })).unwrap_err();
        assert!(e.contains(field), "{change}: expected `{field}` in: {e}");
    }
    let e = scenario(json!({"bha": {"pipe": field_bha()["pipe"]}})).unwrap_err();
    assert!(
        e.contains("bha.collars_above") && e.contains("required"),
        "{e}"
    );
}

#[test]
fn impossible_or_implausible_strings_are_refused_by_their_field() {
    let cases = [
        (
            json!({"bit": {"diameter": "2 in", "blades": 5}}),
            "bha.bit.diameter",
        ),
        (
            json!({"stabilizer_diameter": "1 in"}),
            "bha.stabilizer_diameter",
        ),
        (
            json!({"stabilizer_diameter": "13 in"}),
            "bha.stabilizer_diameter",
        ),
        (
            json!({"pipe": {"od": "5 in", "id": "4 in", "length": "1e9 ft"}}),
            "bha.pipe.length",
        ),
        (
            json!({"pipe": {"od": "5 in", "id": "4 in", "length": 1e-300}}),
            "bha.pipe.length",
        ),
        (
            json!({"pipe": {"od": "5 in", "id": "4 in", "length": 1000, "weight": "1e300 kg/m"}}),
            "bha.pipe.weight",
        ),
        (
            json!({"collars_below": [{"od": "8 in", "id": "2 in", "length": 10, "mass_factor": 1e300}]}),
            "bha.collars_below[0].mass_factor",
        ),
        (json!({"mud_density": "100 ppg"}), "bha.mud_density"),
        (
            json!({"steel": {"youngs_modulus": "1 Pa"}}),
            "bha.steel.youngs_modulus",
        ),
    ];
    for (change, field) in cases {
        let mut bha = field_bha();
        for (k, v) in change.as_object().unwrap() {
            bha[k] = v.clone();
        }
        let e = scenario(json!({ "bha": bha })).unwrap_err();
        assert!(e.contains(field), "{change}: expected `{field}` in: {e}");
    }
}
