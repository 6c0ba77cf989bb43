//! The bit-rock law is passive and bounded (`docs/model.md` 3 and 11): the cutters never
//! return energy, the depth of cut never passes its limit, a bit never jams against its own
//! cut face, and the stationary state at the limit is the one the simulation holds.

mod common;
use common::*;
use drillsim::{InputSignal, Params, Simulation};

/// A run's extremes and ledger: the largest depth of cut seen at a step, the energy the
/// cutters and the contact gave back, the balance.
struct Checked {
    max_depth_of_cut: f64,
    cutting_returned: f64,
    contact_returned: f64,
    balance: f64,
    mse: f64,
    jammed: f64,
    stick: f64,
    off_bottom: f64,
    max_pipe_torque: f64,
    input: f64,
}

fn run_checked(p: Params, hookload: f64, speed_rpm: f64, seconds: f64) -> Checked {
    let mut sim = constant(p, hookload, rpm(speed_rpm));
    let mut max_d = f64::NEG_INFINITY;
    let mut max_torque: f64 = 0.0;
    while sim.time() < seconds {
        sim.step().unwrap();
        let o = sim.outputs();
        max_d = max_d.max(o.depth_of_cut);
        max_torque = max_torque.max(o.surface_torque.abs());
    }
    let e = sim.energy();
    let s = sim.running_summary();
    Checked {
        max_depth_of_cut: max_d,
        cutting_returned: e.cutting_returned,
        contact_returned: e.contact_returned,
        balance: e.residual() / e.input(),
        mse: s.mse.unwrap_or(0.0),
        jammed: s.jammed_fraction,
        stick: s.stick_fraction,
        off_bottom: s.off_bottom_fraction,
        max_pipe_torque: max_torque,
        input: e.input(),
    }
}

/// The benchmark with a tenth of the axial damping, 420 kN, 80 rpm: the earlier law jammed
/// it against its cut face (stuck 75 % of the time, the pipe wound up by 48 MJ). Now it
/// bounces, never jams, never cuts past the limit, and the rock gives back nothing.
#[test]
fn the_case_that_jammed_drills_without_jamming() {
    let mut p = params(false);
    p.string.d_a = 1e5;
    let d_max = p.bit.doc_limit;
    let epsilon = p.rock.epsilon;
    let c = run_checked(p, 420e3, 80.0, 60.0);
    eprintln!(
        "max d {:.6e}, returned {:.2e} / {:.2e} J, balance {:.1e}, MSE {:.1} MPa, stick {:.4}, off {:.3}, torque {:.1} kN m",
        c.max_depth_of_cut, c.cutting_returned, c.contact_returned, c.balance, c.mse * 1e-6,
        c.stick, c.off_bottom, c.max_pipe_torque * 1e-3
    );
    assert_eq!(c.jammed, 0.0);
    assert!(c.stick < 0.05, "stick fraction {}", c.stick);
    assert!(
        c.max_pipe_torque < 40e3,
        "the pipe winds up: {} N m",
        c.max_pipe_torque
    );
    assert!(c.max_depth_of_cut <= d_max + 1e-6);
    assert!(c.cutting_returned < 1e-6, "{} J", c.cutting_returned);
    assert!(c.balance.abs() < 1e-6);
    assert!(c.mse >= epsilon);
}

/// Over every DR point of the default regime map (9 hookloads from 340 to 460 kN x 9 speeds
/// from 40 to 200 rpm, 30 s each), its bounce points among them: the cutters return nothing
/// (round-off), the contact only the midpoint scheme's touch-downs (O(h): below 1e-4 of the
/// input), the depth of cut stays within 1e-6 m of its limit, the MSE is at least the rock's
/// intrinsic specific energy, and the energy balance closes to 1e-6 of the input.
#[test]
fn in_bounce_the_rock_returns_no_energy_and_the_limit_holds() {
    let mut cases = Vec::new();
    for k in 0..9 {
        for j in 0..9 {
            cases.push((340e3 + 15e3 * k as f64, 40.0 + 20.0 * j as f64));
        }
    }
    let mut bounced = 0;
    for (hookload, speed) in cases {
        let p = params(true);
        let (d_max, epsilon) = (p.bit.doc_limit, p.rock.epsilon);
        let c = run_checked(p, hookload, speed, 30.0);
        eprintln!(
            "{:.0} kN {speed} rpm: off {:.3}, max d {:.6e}, returned {:.2e} / {:.2e} J, balance {:.1e}, MSE {:.1} MPa",
            hookload * 1e-3, c.off_bottom, c.max_depth_of_cut, c.cutting_returned,
            c.contact_returned, c.balance, c.mse * 1e-6
        );
        bounced += (c.off_bottom > 0.01) as u32;
        assert!(c.cutting_returned < 1e-6, "{} J", c.cutting_returned);
        assert!(
            c.contact_returned < 1e-4 * c.input,
            "{} J",
            c.contact_returned
        );
        assert!(c.max_depth_of_cut <= d_max + 1e-6, "{}", c.max_depth_of_cut);
        assert!(c.mse >= epsilon, "{}", c.mse);
        assert!(c.balance.abs() < 1e-6, "{}", c.balance);
        assert_eq!(c.jammed, 0.0);
    }
    // The committed map (docs/maps/regimes-defaults) has the DR bounce at 46 of its 81 points.
    assert!(bounced >= 30, "the cases bounce: {bounced} of 81");
}

/// A stuck bit at the limit whose blade has turned back off its cut face by a round-off:
/// the face's uncut top lies a round-off ahead. The top drive then winds the pipe up: the bit
/// breaks free once the pipe's torque passes the bit's bounded resistance at rest (full
/// cutting, friction on the flats and the body, the body's ramp on its force), far below
/// the torque a jam reaches (100-300 kN m with the earlier law).
#[test]
fn a_bit_backed_off_its_face_breaks_free_at_its_bounded_resistance() {
    let p = params(false);
    // Drilling at the limit (200 kN), then stopped dead on its cut face, the blade turned
    // back by a round-off, the pipe untwisted; the top drive starts again at 2 rad/s after
    // 0.5 s: the pipe winds up by 1.3 kN m per second.
    let hookload = 200e3;
    let speed = InputSignal::Table(vec![(0.0, 0.0), (0.5, 0.0), (0.6, 2.0)]);
    let mut sim = Simulation::new(
        p.clone(),
        InputSignal::constant(hookload),
        InputSignal::constant(rpm(80.0)),
    )
    .unwrap();
    let st = sim.stationary_now();
    assert!(st.doc_limited(), "drilling at the limit");
    sim.set_topdrive_speed(speed).unwrap();
    let mut state = sim.state().clone();
    state.velocity = [0.0, 0.0, 0.0];
    state.position[1] -= 1e-12;
    state.topdrive_angle = state.position[1];
    sim.set_state(&state).unwrap();
    let (n, a) = (p.bit.blades as f64, p.bit.radius);
    let cutting = 0.5 * n * a * a * p.rock.epsilon * p.bit.doc_limit;
    let beta = 0.5 * a * p.bit.xi * p.rock.mu;
    let weight = sim.model().weight_upper + sim.model().weight_lower - hookload;
    // Broken free: the bit has turned a tenth of a radian past where it stood.
    let start = sim.state().position[1];
    let mut first_slip = None;
    let mut broke_at = None;
    while sim.time() < 60.0 {
        sim.step().unwrap();
        let o = *sim.outputs();
        assert!(o.depth_of_cut <= p.bit.doc_limit + 1e-6);
        if !o.stuck && o.bit_speed > 0.0 && first_slip.is_none() && sim.time() > 0.6 {
            first_slip = Some(o.surface_torque);
        }
        if sim.state().position[1] > start + 0.1 {
            broke_at = Some((sim.time(), o.surface_torque));
            break;
        }
    }
    let (t, torque) = broke_at.expect("the bit breaks free");
    let slip = first_slip.expect("it slips first");
    // The most the laws resist at rest: all cutting, friction and the ramp on the weight.
    let bound = cutting + (beta + p.bit.body_ramp) * weight;
    eprintln!(
        "first slip at {slip:.1} N m, broke free by {t:.3} s at {torque:.1} N m (bound {bound:.1})"
    );
    assert!(torque <= bound, "{torque} > {bound}");
    // Backed off its face the cutters see no rock: the first slip only closes the round-off
    // gap, against the friction of the flats and the body on the weight (less the helix's
    // help), and then the cutters bite and hold the bit until the torque also covers them.
    assert!(slip <= beta * weight * (1.0 + 1e-6), "{slip}");
    assert!(torque > slip, "{torque} vs {slip}");
}

/// The stationary state at the limit (docs/model.md 6) is the simulation's start, with the
/// depth of cut on the limit exactly, and a stable case (`string.D_ta = 350`) holds it.
#[test]
fn the_stationary_state_at_the_limit_is_held() {
    for hookload in [100e3, 150e3, 200e3] {
        let mut p = params(false);
        p.string.d_ta = 350.0;
        let d_max = p.bit.doc_limit;
        let n = p.bit.blades as f64;
        let speed = rpm(80.0);
        let mut sim = constant(p, hookload, speed);
        let st = sim.stationary_now();
        assert!(st.doc_limited());
        assert_eq!(sim.outputs().depth_of_cut, d_max);
        let v = n * speed * d_max / (2.0 * std::f64::consts::PI);
        assert!(rel(st.rop, v) < 1e-15, "{} vs {v}", st.rop);
        assert!(st.wob_body > 0.0);
        // Whole steps (a communication point off the step's grid would end on a shortened
        // step of a round-off's length, whose outputs are that step's).
        let steps = (10.0 / sim.params().solver.step).round() as usize;
        for _ in 0..steps {
            sim.step().unwrap();
        }
        let o = sim.outputs();
        assert!(
            (o.depth_of_cut - d_max).abs() <= 1e-12,
            "{} kN: d = {}",
            hookload * 1e-3,
            o.depth_of_cut
        );
        assert!(rel(o.bit_rop, v) < 1e-9, "{} vs {v}", o.bit_rop);
        assert!(
            rel(o.wob_body, st.wob_body) < 1e-6,
            "{} vs {}",
            o.wob_body,
            st.wob_body
        );
    }
}
