//! Friction along the pipe in a surveyed well (`docs/model.md` 17): the soft-string torque
//! and drag against Johancsik's equations integrated here from the geometry alone, the
//! capstan limit, exact sticking and breakaway, the energy balance, and a vertical survey
//! that changes nothing.

mod common;
use common::*;
use drillsim::model::pipe::PipeProperties;
use drillsim::{InputSignal, Params, Simulation};
use std::f64::consts::{FRAC_PI_2, PI};

/// Gravity as the model takes it.
const G: f64 = 9.81;
/// The build-and-hold well: vertical to the kick-off, a constant build, a tangent.
const KICKOFF: f64 = 500.0;
const BUILD_END: f64 = 1100.0;
const HOLD: f64 = PI / 3.0;

/// The well's inclination at `md` and its rate of change, from the well's description.
fn build_and_hold(md: f64) -> (f64, f64) {
    let rate = HOLD / (BUILD_END - KICKOFF);
    if md < KICKOFF {
        (0.0, 0.0)
    } else if md < BUILD_END {
        (rate * (md - KICKOFF), rate)
    } else {
        (HOLD, 0.0)
    }
}

fn survey_json(stations: &[(f64, f64, f64)]) -> String {
    let rows: Vec<String> = stations
        .iter()
        .map(|(md, inc, azi)| format!("[{md:e}, {inc:e}, {azi:e}]"))
        .collect();
    format!("[{}]", rows.join(", "))
}

/// A BM with a 3,000 m pipe of the default section and `bha` kg of collars and bit below
/// it (a fifth of it under the regulator), in the build-and-hold well at `n` elements. The
/// stabilizers take no friction (`well.mu_w = 0`) and the whole assembly is the inclined
/// section, so its axial weight is `B_f g M cos(Theta_bit)`.
fn deviated(n: i32, bha: f64) -> Params {
    let mut p = params(false);
    p.pipe.length = 3000.0;
    let pipe = PipeProperties::new(&p);
    p.string.m_a = pipe.mass + 0.8 * bha;
    p.string.m_b = 0.2 * bha;
    p.string.i_a = 77.5 + pipe.inertia / 3.0;
    // The pipe's own `G J / L` (the default is the 1,500 m pipe's).
    p.string.c_p = 628.3 * 1500.0 / 3000.0;
    p.string.elements = n;
    p.well.survey = survey_json(&[
        (0.0, 0.0, 0.0),
        (KICKOFF, 0.0, 0.0),
        (BUILD_END, HOLD, 0.0),
        (4000.0, HOLD, 0.0),
    ]);
    p.well.mu_w = 0.0;
    p.well.m_ds = bha;
    p.solver.step = 1e-3;
    p
}

/// Johancsik's soft string, integrated from the bit up in fine steps: the tension at the
/// top and the friction torque of rotation, for buoyed weight `w` per length, the
/// assembly's axial weight `bottom` at the pipe's lower end, friction `mu` at radius `r`,
/// and `mu_axial` of the wall's force acting along the string (against a pull: `mu` when
/// pulled up, `-mu` lowered, the rising share of the slip when rotating). In the plane of a
/// build, the wall's force per length is `|T theta' - w sin(theta)|` (tension pulls a bent
/// string to the inside of the bend, the high side; the weight to the low side).
/// Returns `(top tension, torque, the wall's force summed)`.
fn johancsik(length: f64, w: f64, bottom: f64, mu: f64, r: f64, mu_axial: f64) -> (f64, f64, f64) {
    let (tension, torque, wall, _) = soft_string(length, w, bottom, mu, r, mu_axial, &[]);
    (tension, torque, wall)
}

/// [`johancsik`], also giving the tension and the torque (from the bottom up, the pipe's
/// own share) at each of the measured depths `at`.
fn soft_string(
    length: f64,
    w: f64,
    bottom: f64,
    mu: f64,
    r: f64,
    mu_axial: f64,
    at: &[f64],
) -> (f64, f64, f64, Vec<(f64, f64)>) {
    let steps = 200_000;
    let ds = length / steps as f64;
    let (mut tension, mut torque, mut wall) = (bottom, 0.0, 0.0);
    let mut profile = vec![(f64::NAN, f64::NAN); at.len()];
    let slope = |s: f64, t: f64| {
        let (inc, rate) = build_and_hold(s);
        let normal = (t * rate - w * inc.sin()).abs();
        (w * inc.cos() + mu_axial * normal, normal)
    };
    for i in (0..steps).rev() {
        // The midpoint rule, per step of the string from the bit up.
        let s = (i as f64 + 0.5) * ds;
        for (k, &md) in at.iter().enumerate() {
            if md >= s + 0.5 * ds - 1e-9 && profile[k].0.is_nan() {
                profile[k] = (tension, torque);
            }
        }
        let (dt, _) = slope(s + 0.25 * ds, tension);
        let (dt, normal) = slope(s, tension + 0.5 * ds * dt);
        tension += ds * dt;
        torque += ds * mu * r * normal;
        wall += ds * normal;
    }
    for (k, &md) in at.iter().enumerate() {
        if profile[k].0.is_nan() && md <= 0.0 {
            profile[k] = (tension, torque);
        }
    }
    (tension, torque, wall, profile)
}

/// [`johancsik`] for a string that rotates while it rises under a lift `lift` above its
/// weight: the rise's share of the slip is the one that makes the wall's axial friction
/// carry the lift (found by fixed point).
fn rotating(p: &Params, lift: f64) -> (f64, f64, f64) {
    let (w, r) = (pipe_weight(p), 0.5 * p.pipe.outer_diameter);
    let mu = p.well.mu_kinetic;
    let mut share = 0.0;
    for _ in 0..20 {
        let (_, _, wall) = johancsik(p.pipe.length, w, bha_weight(p), mu, r, share);
        share = lift / wall;
    }
    let (top, torque, _) = johancsik(p.pipe.length, w, bha_weight(p), mu, r, share);
    // The torque's share of the slip: `sqrt(1 - share^2 / mu^2)` of the full friction.
    (top, torque * (1.0 - (share / mu).powi(2)).sqrt(), share)
}

fn pipe_weight(p: &Params) -> f64 {
    p.buoyancy() * G * PipeProperties::new(p).mass / p.pipe.length
}

/// The axial weight of the assembly below the pipe at the bit's inclination.
fn bha_weight(p: &Params) -> f64 {
    let collars = p.string.m_a - PipeProperties::new(p).mass + p.string.m_b;
    p.buoyancy() * G * collars * build_and_hold(p.pipe.length + p.well.bha_length).0.cos()
}

#[test]
fn rotating_off_bottom_the_surface_torque_is_the_soft_strings() {
    let p = deviated(100, 20e3);
    // A lift keeps the bit off the rock: it rises slowly, nearly all of the slip in
    // rotation, and the wall's axial friction carries the lift.
    let lift = 5e3;
    let (hookload, friction, share) = rotating(&p, lift);
    let speed = rpm(60.0);
    let mut sim = constant(p.clone(), hookload, speed);
    let (mut wall, mut surface, mut samples) = (0.0, 0.0, 0.0);
    let mut t = 20.0;
    sim.advance_to(t).unwrap();
    while t < 30.0 {
        t += 0.01;
        sim.advance_to(t).unwrap();
        let o = sim.outputs();
        assert_eq!(o.wob, 0.0, "the bit must stay off the rock");
        wall += o.pipe.wall_torque;
        surface += o.surface_torque;
        samples += 1.0;
    }
    let (wall, surface) = (wall / samples, surface / samples);
    // The viscous dampers at the steady speed: the rest of the surface torque.
    let viscous = (p.string.d_ta + p.string.d_tb) * speed;
    println!(
        "soft string {friction:.1} N m, wall {wall:.1}, surface less dampers {:.1}",
        surface - viscous
    );
    assert!(rel(wall, friction) < 0.01, "{wall} against {friction}");
    assert!(rel(surface - viscous, friction) < 0.01);
    // Along the string: the profile's tension and torque against the soft string's at
    // the same depths (with the dampers' share below each depth).
    let profile = sim.profile().expect("a chain");
    let n = profile.md.len() - 1;
    // The profile's tension and torque are the element's below each node: at its middle.
    let half = 0.5 * p.pipe.length / n as f64;
    let at: Vec<f64> = (0..4).map(|k| profile.md[k * n / 4] + half).collect();
    let (w, r, mu) = (
        pipe_weight(&p),
        0.5 * p.pipe.outer_diameter,
        p.well.mu_kinetic,
    );
    let (_, _, _, oracle) = soft_string(p.pipe.length, w, bha_weight(&p), mu, r, share, &at);
    let chain = drillsim::model::pipe::ChainModel::new(&p).unwrap().unwrap();
    let torque_share = (1.0 - (share / mu).powi(2)).sqrt();
    for (k, &(tension, torque)) in oracle.iter().enumerate() {
        let j = k * n / 4;
        // The dampers below node j at the steady speed: the bit body's, the collars' and
        // the nodes' below it (the model's spread of D_ta, section 12).
        let below: f64 = chain.node_torsional_damping[j.min(n - 1)..].iter().sum();
        let viscous = speed * (p.string.d_tb + chain.collar_torsional_damping + below);
        let torque = torque * torque_share + viscous;
        println!(
            "md {:.0}: tension {:.0} against {tension:.0} N, torque {:.0} against {torque:.0} N m",
            at[k], profile.tension[j], profile.torque[j]
        );
        assert!((profile.tension[j] - tension).abs() < 0.01 * profile.tension[0]);
        assert!((profile.torque[j] - torque).abs() < 0.01 * profile.torque[0]);
    }
}

/// The study's measurement of the pick-up and slack-off loads ([`drillsim_cli::study::well`]).
fn pick_up_and_slack_off(p: &Params, from: f64, rate: f64) -> (f64, Option<f64>) {
    drillsim_cli::study::well::pick_up_and_slack_off(p, from, rate)
        .unwrap()
        .expect("the string never rose")
}

#[test]
fn picked_up_and_slacked_off_the_hookload_is_the_soft_strings() {
    let mut p = deviated(100, 20e3);
    // One coefficient, so that the string's breakaway is the soft string's sliding load.
    p.well.mu_static = p.well.mu_kinetic;
    // No dashpot to the ground: the static loads carry no viscous share (the string
    // creeps while the hookload ramps; at the default D_a that costs 1 % of the slack-off).
    p.string.d_a = 0.0;
    let (w, r, mu) = (
        pipe_weight(&p),
        0.5 * p.pipe.outer_diameter,
        p.well.mu_kinetic,
    );
    let (up, ..) = johancsik(p.pipe.length, w, bha_weight(&p), mu, r, mu);
    let (down, ..) = johancsik(p.pipe.length, w, bha_weight(&p), mu, r, -mu);
    let (weight, ..) = johancsik(p.pipe.length, w, bha_weight(&p), mu, r, 0.0);
    let (pick_up, slack_off) = pick_up_and_slack_off(&p, 0.9 * weight, 2e3);
    let slack_off = slack_off.expect("the string never went down");
    println!(
        "weight {weight:.0} N; pick-up {pick_up:.0} against {up:.0}; slack-off {slack_off:.0} against {down:.0}"
    );
    assert!(rel(pick_up, up) < 0.01);
    assert!(rel(slack_off, down) < 0.01);
}

#[test]
fn a_tensioned_bend_grips_the_string_by_the_capstan_law() {
    // A 90 degree bend in the horizontal plane, nearly weightless pipe (a thin wall: its
    // weight 28 N/m against a tension times curvature above 2 kN/m), pulled out against
    // the assembly's stabilizers, which hold it with `mu_w B_f g M_ds` in the horizontal
    // tangent below. Without rotation and with one coefficient, the pull that moves it is
    // `T_in exp(mu pi / 2)`.
    let mut p = params(false);
    p.pipe.length = 300.0;
    p.pipe.inner_diameter = 0.125;
    let pipe = PipeProperties::new(&p);
    let bha = 100e3;
    p.string.m_a = pipe.mass + 0.8 * bha;
    p.string.m_b = 0.2 * bha;
    p.string.i_a = 77.5 + pipe.inertia / 3.0;
    let polar = PI / 32.0 * (0.127f64.powi(4) - 0.125f64.powi(4));
    p.string.c_p = 79.3e9 * polar / p.pipe.length;
    p.string.d_a = 0.0;
    p.string.elements = 100;
    p.solver.step = 4e-4;
    p.well.survey = survey_json(&[
        (0.0, FRAC_PI_2, 0.0),
        (300.0, FRAC_PI_2, FRAC_PI_2),
        (600.0, FRAC_PI_2, FRAC_PI_2),
    ]);
    p.well.m_ds = bha;
    p.well.mu_w = 0.5;
    p.well.mu_static = 0.3;
    p.well.mu_kinetic = 0.3;
    let held = p.well.mu_w * p.buoyancy() * G * bha;
    let capstan = held * (p.well.mu_static * FRAC_PI_2).exp();
    let (pick_up, _) = pick_up_and_slack_off(&p, 0.9 * held, 8e3);
    println!("held {held:.0} N; pulled free at {pick_up:.0} against the capstan's {capstan:.0}");
    assert!(rel(pick_up, capstan) < 0.005);
}

/// A BM whose 300 m pipe (the default section) lies in a straight horizontal hole with its
/// assembly, the hookload 0 and the stabilizers without friction: the string carries no
/// tension and no weight along itself, so each pipe node presses on the wall with its
/// elements' weight alone, `B_f g m_p / N` (node 1 and node `N - 1` one and a half
/// elements').
fn horizontal(n: i32, mu_static: f64, mu_kinetic: f64) -> Params {
    let mut p = params(false);
    p.pipe.length = 300.0;
    let pipe = PipeProperties::new(&p);
    p.string.m_a = pipe.mass + 16e3;
    p.string.m_b = 4e3;
    p.string.i_a = 77.5 + pipe.inertia / 3.0;
    p.string.c_p = 628.3 * 1500.0 / 300.0;
    p.string.elements = n;
    p.solver.step = 5e-4;
    p.well.survey = survey_json(&[(0.0, FRAC_PI_2, 0.0), (600.0, FRAC_PI_2, 0.0)]);
    p.well.mu_w = 0.0;
    p.well.mu_static = mu_static;
    p.well.mu_kinetic = mu_kinetic;
    p
}

#[test]
fn a_stuck_node_stands_still_until_the_torque_exceeds_its_static_friction() {
    let n = 50;
    let p = horizontal(n, 0.4, 0.3);
    let (h, r) = (p.solver.step, 0.5 * p.pipe.outer_diameter);
    // The top drive starts from rest to turn slowly: the first element winds up against
    // node 1.
    let turning = 1e-4;
    let speed = InputSignal::Table(vec![(0.0, 0.0), (1.0, turning)]);
    let mut sim = Simulation::new(p.clone(), InputSignal::constant(0.0), speed).unwrap();
    let start = sim.state().chain.clone();
    let element_weight = pipe_weight(&p) * p.pipe.length / n as f64;
    let bound = p.well.mu_static * 1.5 * element_weight * r;
    let mut before = 0.0;
    let mut t = 0.0;
    loop {
        t += h;
        sim.advance_to(t).unwrap();
        let s = &sim.state().chain;
        // The first element's torque at the step's midpoint, where the law reads it: half
        // a step of the top drive's turn less than at its end.
        let torque = sim.outputs().surface_torque
            - 0.5 * n as f64 * p.string.c_p * sim.outputs().pipe.speed_top * h;
        if s.angular_velocity[0] != 0.0 {
            assert!(
                t > 1.0,
                "broke away while the top drive was still speeding up"
            );
            // Node 1 slips in the step whose torque first passes its static bound.
            println!("node 1 breaks away at {torque:.6} N m; mu_s N r = {bound:.6}; the step before {before:.6}");
            assert!(before <= bound * (1.0 + 1e-12) && torque > bound * (1.0 - 1e-12));
            // The torque rises by `N C_p turning h` a step: the bound is met to that.
            assert!(torque - bound <= n as f64 * p.string.c_p * turning * h * (1.0 + 1e-6));
            break;
        }
        // Until then every node on the wall (the top node hangs from the hook) stands
        // exactly where it started.
        assert_eq!(s.angle, start.angle, "a stuck node turned at {t} s");
        assert_eq!(
            s.axial_position[1..],
            start.axial_position[1..],
            "a stuck node moved at {t} s"
        );
        let mut velocities = s.angular_velocity.iter().chain(&s.axial_velocity[1..]);
        assert!(velocities.all(|&v| v == 0.0), "a stuck node slips at {t} s");
        assert!(
            t < 60.0,
            "node 1 never broke away (torque {torque} N m, bound {bound})"
        );
        before = torque;
    }
}

#[test]
fn the_string_breaks_free_when_the_torque_exceeds_the_friction_summed_over_its_nodes() {
    // One coefficient: a node that has broken away keeps its grip while it slides, so the
    // bottom turns once the top torque carries every node's `mu N r`, `mu r B_f g m_p`.
    let n = 50;
    let p = horizontal(n, 0.3, 0.3);
    let h = p.solver.step;
    let speed = InputSignal::Table(vec![(0.0, 0.0), (1.0, 0.01)]);
    let mut sim = Simulation::new(p.clone(), InputSignal::constant(0.0), speed).unwrap();
    let total = p.well.mu_static * 0.5 * p.pipe.outer_diameter * pipe_weight(&p) * p.pipe.length;
    let mut t = 0.0;
    let torque = loop {
        t += h;
        sim.advance_to(t).unwrap();
        let o = sim.outputs();
        if o.pipe.speed_bottom > 0.0 {
            break o.surface_torque;
        }
        assert!(t < 200.0, "the bottom never turned");
    };
    println!("the bottom turns at {t:.3} s under {torque:.2} N m; mu r w L = {total:.2} N m");
    assert!(rel(torque, total) < 1e-3);
}

#[test]
fn the_energy_balance_closes_with_the_wall_in_stick_slip() {
    // The build-and-hold well at 20 elements, drilling at 60 rpm under 250 kN: the bit
    // sticks and slips, and pipe nodes stick to the wall and break away.
    let mut p = deviated(20, 20e3);
    p.solver.step = 2e-4;
    let hookload = rotating(&p, 0.0).0 - 250e3;
    let mut sim = constant(p, hookload, rpm(60.0));
    let (mut worst, mut stuck_nodes, mut bit_stuck) = (0.0f64, 0, false);
    let (mut t, mut wall) = (0.0, 0.0);
    while t < 30.0 {
        t += 0.05;
        sim.advance_to(t).unwrap();
        let e = sim.energy();
        // The wall only takes energy: its dissipation never falls.
        assert!(
            e.wall >= wall,
            "the wall gave back {} J by {t} s",
            wall - e.wall
        );
        wall = e.wall;
        worst = worst.max(e.residual().abs() / e.input());
        stuck_nodes = stuck_nodes.max(sim.outputs().pipe.stuck_nodes);
        bit_stuck |= sim.outputs().stuck;
    }
    let e = sim.energy();
    println!(
        "worst residual {worst:.2e} of the input; the wall dissipated {:.3} of {:.3} MJ \
         (gave back {:.2e} of the input); at most {stuck_nodes} nodes stuck",
        e.wall / 1e6,
        e.input() / 1e6,
        e.wall_returned / e.input()
    );
    assert!(e.wall_returned <= 1e-6 * e.input());
    assert!(
        bit_stuck && stuck_nodes > 0,
        "the run must stick, at the bit ({bit_stuck}) and on the wall ({stuck_nodes})"
    );
    assert!(e.wall > 0.0);
    assert!(worst <= 1e-6);
}

/// Every output of `a` and `b` at the same instants, bit for bit.
fn same_run(a: Params, b: Params) {
    let (mut x, mut y) = (constant(a, 400e3, rpm(80.0)), constant(b, 400e3, rpm(80.0)));
    for i in 1..=50 {
        let t = 0.1 * i as f64;
        x.advance_to(t).unwrap();
        y.advance_to(t).unwrap();
        let outputs = drillsim::variables::VARIABLES
            .iter()
            .filter(|v| v.causality() == drillsim::variables::Causality::Output);
        for v in outputs {
            let (u, w) = (
                drillsim::variables::output_value(v, x.outputs()),
                drillsim::variables::output_value(v, y.outputs()),
            );
            assert_eq!(
                u.to_bits(),
                w.to_bits(),
                "{} at {t} s ({} elements)",
                v.name,
                x.params().string.elements
            );
        }
    }
}

#[test]
fn a_vertical_survey_changes_nothing() {
    for (n, regulator) in [(1, true), (50, false), (50, true)] {
        let mut plain = params(regulator);
        plain.string.elements = n;
        plain.solver.step = 1e-3;
        let mut surveyed = plain.clone();
        surveyed.well.survey =
            survey_json(&[(0.0, 0.0, 0.0), (800.0, 0.0, 1.0), (2000.0, 0.0, 0.0)]);
        // `[]` is no survey, as the empty string is.
        let mut empty = plain.clone();
        empty.well.survey = "[]".into();
        same_run(plain.clone(), surveyed);
        same_run(plain, empty);
    }
}

#[test]
fn a_bad_survey_is_refused_by_name() {
    let cases: &[(&str, f64, f64, &str, &str)] = &[
        (
            "[[0, 0, 0]]",
            0.3,
            0.25,
            "well.survey",
            "at least two stations",
        ),
        (
            "[[0, 0, 0], [0, 0.1, 0], [3000, 0.2, 0]]",
            0.3,
            0.25,
            "well.survey[1][0]",
            "strictly increasing",
        ),
        (
            "[[0, 0, 0], [NaN, 0.1, 0]]",
            0.3,
            0.25,
            "well.survey",
            "must be JSON",
        ),
        (
            "[[0, 0, 0], [3000, 4, 0]]",
            0.3,
            0.25,
            "well.survey[1][1]",
            "outside [0, pi]",
        ),
        (
            "[[0, 0, 0], [3000, 0.1]]",
            0.3,
            0.25,
            "well.survey[1]",
            "three finite numbers",
        ),
        (
            "[[0, 0, 0], [1000, 0.5, 0]]",
            0.3,
            0.25,
            "well.survey",
            "above the bit at 1650 m",
        ),
        (
            "[[0, 0, 0], [3000, 0.5, 0]]",
            0.2,
            0.25,
            "well.mu_kinetic",
            "must not exceed well.mu_static",
        ),
        // Opposite tangents (pi - 0.3 typed for the second inclination): no arc's plane.
        (
            "[[0, 0.3, 0.10021000000000001], [1649, 0.3, 0.10021000000000001], \
              [1651, 2.8415926535897933, 3.2418026535897932], \
              [5000, 2.8415926535897933, 3.2418026535897932]]",
            0.3,
            0.25,
            "well.survey[2]",
            "no plane",
        ),
    ];
    for &(survey, mu_static, mu_kinetic, field, words) in cases {
        let mut p = params(false);
        p.string.elements = 10;
        p.well.survey = survey.to_string();
        p.well.mu_static = mu_static;
        p.well.mu_kinetic = mu_kinetic;
        let e = Simulation::new(p, InputSignal::constant(400e3), InputSignal::constant(8.0))
            .err()
            .unwrap_or_else(|| panic!("{survey} was accepted"))
            .to_string();
        assert!(e.contains(field) && e.contains(words), "{survey}: {e}");
    }
    let mut p = params(false);
    p.well.survey = "[[0, 0, 0], [3000, 0.5, 0]]".into();
    p.well.inclination = 0.3;
    let e = p.check_relations().unwrap_err().to_string();
    assert!(e.contains("well.inclination"), "{e}");
}

/// The start-up of a string at rest under a top-drive speed step to 60 rpm: the time its
/// bottom first turns (the collars at 1 % of the speed), the surface torque's peak, and its
/// mean over the last second of 10 s.
fn start_up(p: &Params) -> (f64, f64, f64) {
    let omega = rpm(60.0);
    let speed = InputSignal::Table(vec![(0.0, 0.0), (0.1, omega)]);
    let mut sim = Simulation::new(p.clone(), InputSignal::constant(0.0), speed).unwrap();
    let (mut delay, mut peak, mut steady, mut n) = (f64::NAN, 0.0f64, 0.0, 0.0);
    let mut t = 0.0;
    while t < 10.0 {
        t += 0.005;
        sim.advance_to(t).unwrap();
        let o = sim.outputs();
        peak = peak.max(o.surface_torque);
        if delay.is_nan() && o.pipe.speed_bottom > 0.01 * omega {
            delay = t;
        }
        if t > 9.0 {
            steady += o.surface_torque;
            n += 1.0;
        }
    }
    (delay, peak, steady / n)
}

#[test]
fn a_started_string_turns_at_its_bottom_only_once_its_static_friction_gives() {
    // The horizontal hole, static friction above kinetic: every node sticks at first, and
    // the torque wave must break each free before the next turns.
    let mut results = Vec::new();
    for n in [25, 50, 100] {
        let mut p = horizontal(n, 0.4, 0.3);
        p.solver.step = 2e-4;
        let pipe = PipeProperties::new(&p);
        let (delay, peak, steady) = start_up(&p);
        let transit = pipe.length / pipe.torsional_wave_speed();
        let r = 0.5 * p.pipe.outer_diameter;
        let kinetic = p.well.mu_kinetic * r * pipe_weight(&p) * p.pipe.length;
        let static_ = p.well.mu_static / p.well.mu_kinetic * kinetic;
        println!(
            "{n} elements: bottom turns after {delay:.3} s (wave {transit:.3} s), peak {peak:.0} N m \
             (kinetic {kinetic:.0}, static {static_:.0}), steady {steady:.0}"
        );
        assert!(delay > transit, "the bottom turned before the wave arrived");
        // Sliding, the string carries the kinetic friction and its dampers.
        let viscous = (p.string.d_ta + p.string.d_tb) * rpm(60.0);
        assert!(
            rel(steady, kinetic + viscous) < 0.02,
            "{steady} against {kinetic}"
        );
        assert!(peak > static_);
        results.push((delay, peak));
    }
    // The delay and the peak converge in N.
    let d = |i: usize, k: usize| (results[i].0 - results[k].0).abs();
    assert!(d(1, 2) < d(0, 1) || d(1, 2) < 1e-3, "{results:?}");
}
