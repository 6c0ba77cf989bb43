//! Stick and lift-off come out of the set-valued laws exactly: a stuck bit's speed is
//! exactly zero over finite intervals with the torque strictly inside its bound, and a
//! bit moving up carries exactly zero wear-flat force.

mod common;
use common::*;
use drillsim::{InputSignal, Simulation};

#[test]
fn at_low_speed_the_bit_sticks_with_exactly_zero_speed_and_torque_inside_its_bound() {
    // BM at the defaults: the stationary state at 80 rpm, then the top drive slows to 40 rpm.
    let p = params(false);
    let (n, a, eps) = (p.bit.blades as f64, p.bit.radius, p.rock.epsilon);
    let beta = 0.5 * p.rock.mu * p.bit.xi * a;
    let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(80.0)), (2.0, rpm(40.0))]);
    let mut sim = Simulation::new(p.clone(), InputSignal::constant(420e3), speed).unwrap();
    let mut stuck_steps = 0usize;
    let mut longest = 0usize;
    let mut run = 0usize;
    let mut inside_margin = f64::INFINITY;
    let mut prev_angle = sim.state().position[1];
    for _ in 0..400_000 {
        sim.step().unwrap();
        let o = *sim.outputs();
        let angle = sim.state().position[1];
        if o.stuck {
            assert_eq!(o.bit_speed, 0.0, "stuck but turning at t = {}", sim.time());
            if run > 0 {
                assert_eq!(angle, prev_angle, "a stuck bit's angle must not creep");
            }
            let lo = -beta * o.wob_contact;
            let hi = 0.5 * n * a * a * eps * o.depth_of_cut.max(0.0) + beta * o.wob_contact;
            assert!(
                o.tob > lo && o.tob < hi,
                "torque {} outside ({lo}, {hi})",
                o.tob
            );
            inside_margin = inside_margin.min((o.tob - lo).min(hi - o.tob) / (hi - lo));
            stuck_steps += 1;
            run += 1;
            longest = longest.max(run);
        } else {
            run = 0;
            assert!(o.bit_speed != 0.0 || sim.state().velocity[1] == 0.0);
        }
        prev_angle = angle;
    }
    // Finite intervals: at 1e-4 s a step, the longest stick lasts at least 0.1 s.
    assert!(longest >= 1000, "longest stick {longest} steps");
    assert!(stuck_steps > 10_000, "{stuck_steps} stuck steps");
    assert!(inside_margin > 0.0);
}

#[test]
fn while_the_bit_moves_up_the_wearflat_force_is_exactly_zero() {
    for regulator in [false, true] {
        let mut p = params(regulator);
        p.string.d_a = 1e5;
        let mut sim = constant(p, 420e3, rpm(80.0));
        let (mut up, mut lifted) = (0usize, 0usize);
        for _ in 0..300_000 {
            sim.step().unwrap();
            let o = *sim.outputs();
            // At the depth-of-cut limit the bit body rides up a rising rock surface: a
            // contact force while moving up is then the body's, not the wear flat's.
            if o.bit_rop < 0.0 && !o.doc_limited {
                up += 1;
                assert_eq!(
                    o.wob_contact,
                    0.0,
                    "moving up with W_f = {} at t = {}",
                    o.wob_contact,
                    sim.time()
                );
                assert_eq!(o.tob_friction, 0.0);
            }
            if o.off_bottom {
                lifted += 1;
                assert_eq!(o.wob, 0.0, "off bottom with WOB {}", o.wob);
                assert_eq!(o.tob, 0.0);
                assert!(o.depth_of_cut < 0.0);
            }
        }
        assert!(
            up > 1000 && lifted > 1000,
            "DR={regulator}: {up} steps up, {lifted} off bottom"
        );
    }
}
