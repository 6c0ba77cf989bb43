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
    let h = p.solver.step;
    let mut sim = Simulation::new(p.clone(), InputSignal::constant(420e3), speed).unwrap();
    let mut stuck_steps = 0usize;
    let mut longest = 0usize;
    let mut run = 0usize;
    let mut inside_margin = f64::INFINITY;
    let mut prev_angle = sim.state().position[1];
    // 40 s, whatever the step.
    for _ in 0..(40.0 / h).round() as usize {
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
    // Finite intervals: the longest stick lasts at least 0.1 s, all of them over 1 s.
    assert!(
        longest as f64 * h >= 0.1,
        "longest stick {longest} steps of {h} s"
    );
    assert!(
        stuck_steps as f64 * h > 1.0,
        "{stuck_steps} stuck steps of {h} s"
    );
    assert!(inside_margin > 0.0);
}

#[test]
fn while_the_bit_moves_up_the_wearflat_force_is_exactly_zero() {
    for regulator in [false, true] {
        let mut p = params(regulator);
        p.string.d_a = 1e5;
        let h = p.solver.step;
        let mut sim = constant(p, 420e3, rpm(80.0));
        let (mut up, mut lifted, mut caught) = (0usize, 0usize, 0usize);
        // 30 s, whatever the step.
        for _ in 0..(30.0 / h).round() as usize {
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
                assert!(o.depth_of_cut < 0.0);
                assert_eq!(o.wob_cutting, 0.0);
                // Off bottom at the step's midpoint, yet the bit body can stop the bit on
                // that very step when the step would carry the next midpoint past the
                // limit (a coarse step landing from above the rock onto a ledge of the
                // regenerative surface): that force is the body's, flagged at the limit.
                // Measured over these 30 s: never at 1e-4 s; at the 1e-3 s default, 1
                // (BM) and 72 (DR) of the off-bottom steps.
                if o.doc_limited {
                    caught += 1;
                    continue;
                }
                assert_eq!(o.wob, 0.0, "off bottom with WOB {}", o.wob);
                assert_eq!(o.tob, 0.0);
            }
        }
        assert!(
            up as f64 * h > 0.1 && lifted as f64 * h > 0.1,
            "DR={regulator}: {up} steps up, {lifted} off bottom, of {h} s"
        );
        // The body's catches stay rare: under 1 % of the off-bottom steps.
        assert!(
            caught * 100 < lifted,
            "DR={regulator}: {caught} of {lifted} off-bottom steps caught by the body"
        );
    }
}
