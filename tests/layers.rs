//! Layered formations (`docs/model.md` 5): the layer-transition laws as sums over the radial
//! intervals each layer owns under the bit, their limits, their continuity, and the
//! per-layer and whole-repetition measures.

mod common;
use common::*;
use drillsim::model::{Formation, Params, Rock, RockUnderBit};
use drillsim::scenario::Scenario;
use drillsim::{Error, Simulation};

const SOFT: Rock = Rock {
    epsilon: 150e6,
    sigma: 150e6,
    mu: 0.75,
    abrasiveness: 1.0,
};
const HARD: Rock = Rock {
    epsilon: 200e6,
    sigma: 200e6,
    mu: 1.0,
    abrasiveness: 1.0,
};

fn layer_json(thickness: f64, r: Rock) -> String {
    format!(
        r#"{{"thickness": {thickness}, "epsilon": {}, "sigma": {}, "mu": {}}}"#,
        r.epsilon, r.sigma, r.mu
    )
}

fn formation(params: &mut Params, top: f64, repeat: bool, layers: &[(f64, Rock)]) -> Formation {
    let list: Vec<String> = layers.iter().map(|&(t, r)| layer_json(t, r)).collect();
    params.formation = format!(
        r#"{{"top": {top}, "repeat": {repeat}, "layers": [{}]}}"#,
        list.join(",")
    );
    Formation::from_params(params).unwrap()
}

/// All physical outputs of `seconds` of simulation, every 10 ms.
fn trace(params: Params, seconds: f64) -> Vec<[f64; 12]> {
    let mut sim = Simulation::new(
        params,
        drillsim::InputSignal::constant(420e3),
        drillsim::InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(50.0))]),
    )
    .unwrap();
    (1..=(seconds * 100.0) as usize)
        .map(|k| {
            sim.advance_to(k as f64 * 0.01).unwrap();
            let o = sim.outputs();
            [
                o.bit_depth,
                o.bit_rop,
                o.bit_speed,
                o.wob,
                o.wob_cutting,
                o.wob_contact,
                o.tob,
                o.tob_cutting,
                o.tob_friction,
                o.depth_of_cut,
                o.surface_torque,
                o.energy_dissipated,
            ]
        })
        .collect()
}

#[test]
fn one_layer_or_two_identical_layers_are_bit_identical_to_homogeneous_rock() {
    let reference = trace(params(true), 20.0);
    let mut one = params(true);
    formation(&mut one, 0.0, false, &[(0.5, SOFT)]);
    assert_eq!(trace(one, 20.0), reference);
    let mut two = params(true);
    formation(&mut two, -0.3, true, &[(0.1, SOFT), (0.07, SOFT)]);
    assert_eq!(trace(two, 20.0), reference);
}

fn two_layers(profile: i32) -> (Formation, f64) {
    let mut p = params(true);
    p.rock = drillsim::model::params::RockParams {
        epsilon: SOFT.epsilon,
        sigma: SOFT.sigma,
        mu: SOFT.mu,
        abrasiveness: 1.0,
    };
    p.bit.profile = profile;
    let f = formation(&mut p, 0.3, false, &[(0.3, SOFT), (1.0, HARD)]);
    (f, p.bit.height)
}

fn same_laws(a: &RockUnderBit, b: &RockUnderBit) -> bool {
    (
        a.epsilon_axial,
        a.epsilon_torque,
        a.sigma_axial,
        a.mu_sigma_torque,
    ) == (
        b.epsilon_axial,
        b.epsilon_torque,
        b.sigma_axial,
        b.mu_sigma_torque,
    )
}

#[test]
fn boundary_radius_zero_and_one_give_each_layers_own_laws_exactly() {
    // (A flat bit has no boundary radius in between: it changes layer at once, below.)
    for profile in [1, 2] {
        let (f, b) = two_layers(profile);
        let entering = f.under_bit(0.6);
        assert_eq!(entering.layer, 1);
        assert_eq!(entering.boundary_radius, 0.0);
        assert!(
            same_laws(&entering, &RockUnderBit::homogeneous(SOFT, 0)),
            "profile {profile}: {entering:?}"
        );
        let through = f.under_bit(0.6 + b * (1.0 + 1e-12));
        assert_eq!(through.boundary_radius, 1.0);
        assert!(
            same_laws(&through, &RockUnderBit::homogeneous(HARD, 1)),
            "profile {profile}: {through:?}"
        );
    }
    // Paper 001 eqs. 15-18 with theta_zeta = r_b, theta_xi = r_b^2 in between (cone).
    let (f, b) = two_layers(1);
    let r_b: f64 = 0.37;
    let mid = f.under_bit(0.6 + r_b * b);
    assert!((mid.boundary_radius - r_b).abs() < 1e-15);
    let expect = SOFT.epsilon * (1.0 - r_b) + HARD.epsilon * r_b;
    assert!(rel(mid.epsilon_axial, expect) < 1e-15);
    let expect = SOFT.epsilon * (1.0 - r_b * r_b) + HARD.epsilon * r_b * r_b;
    assert!(rel(mid.epsilon_torque, expect) < 1e-15);
}

#[test]
fn a_cone_changes_the_laws_continuously_and_a_flat_bit_at_once() {
    let step = 1e-5;
    for (profile, continuous) in [(1, true), (2, true), (0, false)] {
        let (f, b) = two_layers(profile);
        let mut prev = f.under_bit(0.59).epsilon_axial;
        let mut largest: f64 = 0.0;
        let mut tip = 0.59;
        while tip < 0.61 + b {
            tip += step;
            let now = f.under_bit(tip).epsilon_axial;
            largest = largest.max((now - prev).abs());
            prev = now;
        }
        let jump = HARD.epsilon - SOFT.epsilon;
        if continuous {
            // Lipschitz: d(eps_axial)/d(tip) = jump * d(rho)/d(tip), at most jump / b for a
            // cone; for a parabola rho = sqrt(z / b) is steep at the tip, but still no jump.
            assert!(
                largest < 0.05 * jump,
                "profile {profile}: step change {largest:e}"
            );
        } else {
            assert_eq!(largest, jump, "flat: the whole bit changes layer at once");
        }
    }
}

#[test]
fn layers_thinner_than_the_bit_weigh_one_in_total() {
    let mut p = params(true);
    let layers: Vec<(f64, Rock)> = (0..7)
        .map(|k| {
            (
                p.bit.height / (9.0 + k as f64),
                if k % 2 == 0 { SOFT } else { HARD },
            )
        })
        .collect();
    for profile in [0, 1, 2] {
        p.bit.profile = profile;
        let f = formation(&mut p, 0.05, true, &layers);
        let mut most = 0;
        for k in 0..2000 {
            let tip = -0.1 + k as f64 * 7.3e-4;
            let (mut w1, mut w2, mut spans) = (0.0, 0.0, 0);
            f.for_each_span(tip, |s| {
                w1 += s.rho.1 - s.rho.0;
                w2 += s.rho.1 * s.rho.1 - s.rho.0 * s.rho.0;
                assert!(s.rho.0 <= s.rho.1);
                spans += 1;
            });
            assert!(
                (w1 - 1.0f64).abs() < 1e-14 && (w2 - 1.0f64).abs() < 1e-14,
                "tip {tip}: {w1} {w2}"
            );
            most = most.max(spans);
        }
        if profile != 0 {
            assert!(
                most >= 9,
                "profile {profile}: at most {most} layers under the bit"
            );
        }
    }
}

#[test]
fn a_bad_formation_names_the_layer_and_the_field() {
    let cases = [
        (
            r#"{"layers": [{"thickness": 0.2, "epsilon": 1e8, "sigma": 1e8, "mu": 0.5}, {"thickness": -0.2, "epsilon": 1e8, "sigma": 1e8, "mu": 0.5}]}"#,
            "parameters.formation.layers[1].thickness",
        ),
        (
            r#"{"layers": [{"thickness": 0.2, "sigma": 1e8, "mu": 0.5}]}"#,
            "parameters.formation.layers[0].epsilon",
        ),
        (
            r#"{"layers": [{"thickness": 0.2, "epsilon": 1e8, "sigma": 1e8, "mu": "rough"}]}"#,
            "parameters.formation.layers[0].mu",
        ),
        (
            r#"{"layers": [{"thickness": 0.2, "epsilon": 1e8, "sigma": 1e8, "mu": 0.5, "colour": 1}]}"#,
            "parameters.formation.layers[0].colour",
        ),
        (r#"{"layers": []}"#, "parameters.formation.layers"),
        (
            r#"{"top": "deep", "layers": [{"thickness": 0.2, "epsilon": 1e8, "sigma": 1e8, "mu": 0.5}]}"#,
            "parameters.formation.top",
        ),
        (
            r#"{"repeat": 1, "layers": [{"thickness": 0.2, "epsilon": 1e8, "sigma": 1e8, "mu": 0.5}]}"#,
            "parameters.formation.repeat",
        ),
        (
            r#"{"layers": [{"thickness": 0.2, "epsilon": 0, "sigma": 1e8, "mu": 0.5}]}"#,
            "parameters.formation.layers[0].epsilon",
        ),
    ];
    for (f, field) in cases {
        let text = format!(r#"{{"parameters": {{"formation": {f}}}}}"#);
        match Scenario::parse(&text) {
            Err(Error::Scenario { field: got, .. }) => assert_eq!(got, field, "for {f}"),
            other => panic!("{f}: {other:?}"),
        }
    }
    // Non-finite values cannot be written in JSON; a string that is not JSON is named too.
    let mut p = params(true);
    p.formation = "{not json".into();
    assert!(
        matches!(Formation::from_params(&p), Err(Error::Scenario { field, .. }) if field == "formation")
    );
}

#[test]
fn whole_repetitions_cover_whole_layer_pairs() {
    let mut p = params(true);
    let b = p.bit.height;
    formation(&mut p, 0.05, true, &[(b, SOFT), (b, HARD)]);
    let mut sim = constant(p, 440e3, rpm(80.0));
    sim.set_window(0.0, 200.0);
    sim.advance_to(200.0).unwrap();
    let w = sim.window().unwrap();
    assert!(w.periods >= 2, "{} repetitions", w.periods);
    // The drilled depth of the whole repetitions is a whole number of layer pairs, to the
    // advance of one step at each end.
    let one_step = 0.05 * sim.params().solver.step;
    let drilled = w.whole_periods.summary(0.1).drilled_depth;
    assert!(
        (drilled - w.periods as f64 * 2.0 * b).abs() < 2.0 * one_step,
        "{drilled} for {} pairs",
        w.periods
    );
    // Per-layer times add up to the window.
    let layer_time: f64 = w.per_layer.iter().map(|m| m.duration()).sum();
    assert!(rel(layer_time, w.total.duration()) < 1e-9);
    // Soft rock drills faster than hard rock.
    let a = sim.params().bit.radius;
    assert!(w.per_layer[1].summary(a).avg_rop > w.per_layer[2].summary(a).avg_rop);
}

/// Every field of the laws, as bits (so that 0.0 and -0.0 differ).
fn law_bits(r: &RockUnderBit) -> [u64; 7] {
    [
        r.epsilon_axial.to_bits(),
        r.epsilon_torque.to_bits(),
        r.sigma_axial.to_bits(),
        r.mu_sigma_torque.to_bits(),
        r.layer as u64,
        r.boundary_radius.to_bits(),
        r.period as u64,
    ]
}

/// The hinted lookup (`under_bit`, O(1) while the tip stays in its layer) gives the same
/// bits as the general sum with a binary search (`under_bit_uncached`) at random depths:
/// walks of drilling-sized steps, back-and-forth jumps that leave the hint stale, and
/// jumps anywhere; for thick and thin layers, repeated or not, every profile.
#[test]
fn the_hinted_layer_lookup_equals_the_uncached_one_bit_for_bit() {
    let mut rng = fastrand::Rng::with_seed(0x9E37_79B9_7F4A_7C15);
    let mut unit = move || rng.f64();
    let mut p = params(true);
    let b = p.bit.height;
    let thick = vec![(0.4, SOFT), (0.25, HARD), (1.3, SOFT), (0.6, HARD)];
    let thin: Vec<(f64, Rock)> = (0..5)
        .map(|k| (b / (3.0 + k as f64), if k % 2 == 0 { SOFT } else { HARD }))
        .collect();
    let mut checked = 0;
    for (profile, table) in [(0, ""), (1, ""), (2, ""), (3, "[[0,0],[0.3,0.6],[1,1]]")] {
        p.bit.profile = profile;
        p.bit.profile_table = table.into();
        for layers in [&thick, &thin] {
            for repeat in [false, true] {
                let f = formation(&mut p, 0.3, repeat, layers);
                let mut tip = -0.5;
                for _ in 0..20_000 {
                    let u = unit();
                    tip = if u < 0.9 {
                        tip + 2e-4 * unit()
                    } else if u < 0.97 {
                        tip - 0.5 * unit()
                    } else {
                        -1.0 + 12.0 * unit()
                    };
                    let (hinted, reference) = (f.under_bit(tip), f.under_bit_uncached(tip));
                    assert_eq!(
                        law_bits(&hinted),
                        law_bits(&reference),
                        "profile {profile}, repeat {repeat}, tip {tip}: {hinted:?} vs {reference:?}"
                    );
                    checked += 1;
                }
            }
        }
    }
    assert_eq!(checked, 4 * 2 * 2 * 20_000);
}
