//! The distributed pipe in the time step (`docs/model.md` 12): the step's free vibration
//! has the chain's natural frequencies, a torque wave reaches the collars after `L / c_t`,
//! the stationary chain stays stationary, and the energy balance closes as in section 7.

mod common;
use common::vibration::{free_string, modal_periods};
use common::*;
use drillsim::{InputSignal, Params, Simulation};

#[test]
fn the_step_vibrates_at_the_chains_first_torsional_and_axial_frequencies() {
    // A short turn of the top drive, then it holds still (clamped): free torsion. The
    // lifted bit is a step load at the tip: free axial vibration about a rigid rise.
    let ((period_t, f_t), (period_a, f_a)) = modal_periods(50, 1e-3, 1, 2e-3);
    println!(
        "torsional period {period_t:.5} s (chain {f_t:.5}), axial {period_a:.5} s (chain {f_a:.5})"
    );
    assert!(rel(period_t, f_t) < 1e-3, "torsional {period_t} vs {f_t}");
    assert!(rel(period_a, f_a) < 1e-3, "axial {period_a} vs {f_a}");
}

/// Time from a top-drive speed step to the collars' first motion (speed above a 1e-3 share
/// of the step), s.
fn arrival(n: i32) -> (f64, f64) {
    let start = 0.1;
    let jump = InputSignal::Table(vec![(0.0, 0.0), (start, 0.0), (start + 1e-4, 1.0)]);
    let (mut sim, chain) = free_string(n, jump, 1e-3, 1);
    let mut p = sim.params().clone();
    p.solver.step = 1e-4;
    let state = sim.state().clone();
    sim = Simulation::from_parts(p, state).unwrap();
    let mut t = start;
    loop {
        t += 1e-4;
        sim.advance_to(t).unwrap();
        if sim.outputs().pipe.speed_bottom > 1e-3 {
            break;
        }
        assert!(t < 2.0, "no wave arrived");
    }
    let transit = chain.pipe.length / chain.pipe.torsional_wave_speed();
    (t - start, transit)
}

#[test]
fn a_torque_step_at_the_top_drive_reaches_the_collars_after_the_wave_transit_time() {
    // The lumped chain is dispersive: a precursor runs ahead of the front, spread over a
    // few element transit times (a width growing slower than N), so the first motion
    // converges to L / c_t as the elements shrink.
    let mut last_gap = f64::INFINITY;
    for n in [25, 50, 100, 200] {
        let (t, transit) = arrival(n);
        let element = transit / n as f64;
        let gap = (t - transit).abs();
        println!(
            "N = {n}: first motion after {t:.4} s, L / c_t = {transit:.4} s ({:+.2} element transits)",
            (t - transit) / element
        );
        assert!(
            gap < 5.0 * element,
            "arrival {t} s vs L / c_t = {transit} s at N = {n}"
        );
        assert!(
            gap < 0.6 * last_gap,
            "the gap must shrink with N: {gap} after {last_gap}"
        );
        last_gap = gap;
    }
    assert!(
        last_gap < 0.03 * arrival(200).1,
        "within 3 % of L / c_t at N = 200"
    );
}

#[test]
fn the_stationary_chain_stays_stationary() {
    for regulator in [false, true] {
        let mut p = params(regulator);
        p.string.elements = 40;
        let lumped = constant(params(regulator), 420e3, rpm(80.0));
        let mut sim = constant(p, 420e3, rpm(80.0));
        let st = sim.stationary_now();
        // At t = 0 the chain changes nothing at the bit and the top drive feels the
        // lumped pipe torque.
        let (o, ol) = (*sim.outputs(), *lumped.outputs());
        assert_eq!(
            (o.bit_rop, o.bit_speed, o.wob, o.tob),
            (ol.bit_rop, ol.bit_speed, ol.wob, ol.tob)
        );
        assert!(rel(o.surface_torque, st.pipe_torque) < 1e-12);
        sim.advance_to(1.0).unwrap();
        let s = sim.state();
        for &v in &s.chain.axial_velocity {
            assert!(
                rel(v, st.rop) < 1e-9,
                "axial node velocity {v} vs {}",
                st.rop
            );
        }
        for &w in &s.chain.angular_velocity {
            assert!(
                rel(w, st.speed) < 1e-9,
                "angular node velocity {w} vs {}",
                st.speed
            );
        }
        let o = sim.outputs();
        assert!(rel(o.bit_rop, st.rop) < 1e-9 && rel(o.bit_speed, st.speed) < 1e-9);
        assert!(
            rel(o.surface_torque, st.pipe_torque) < 1e-9,
            "{}",
            o.surface_torque
        );
        assert!(rel(o.contraction.max(1e-300), st.contraction.max(1e-300)) < 1e-6);
    }
}

fn check_balance(mut sim: Simulation, seconds: f64) -> drillsim::energy::EnergyLedger {
    let worst = worst_residual(&mut sim, seconds);
    println!("worst energy residual {worst:.2e} of the input");
    assert!(
        worst < 1e-6,
        "energy residual reached {worst:e} of the input"
    );
    *sim.energy()
}

#[test]
fn the_energy_balance_closes_with_the_chain_through_stick_slip_and_bounce() {
    let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(80.0)), (2.0, rpm(50.0))]);
    // An odd and an even chain: the ledger sums its nodes in pairs, with an odd one last.
    for (regulator, elements) in [(false, 21), (true, 20)] {
        let mut p = params(regulator);
        p.string.elements = elements;
        let sim = Simulation::new(p, InputSignal::constant(420e3), speed.clone()).unwrap();
        let mut run = sim.clone();
        let e = check_balance(sim, 30.0);
        run.advance_to(30.0).unwrap();
        assert!(
            run.running_summary().stick_fraction > 0.05,
            "the run must stick"
        );
        assert!(e.damping > 0.0 && e.cutting > 0.0 && e.topdrive > 0.0);
    }
    let mut p = params(true);
    p.string.elements = 20;
    p.string.d_a = 1e5;
    let sim = constant(p, 420e3, rpm(80.0));
    let mut run = sim.clone();
    check_balance(sim, 20.0);
    run.advance_to(20.0).unwrap();
    assert!(
        run.running_summary().off_bottom_fraction > 0.0,
        "the bit must bounce"
    );
}

#[test]
fn a_saved_state_of_another_chain_is_refused() {
    let mut p: Params = params(true);
    p.string.elements = 10;
    let mut sim = constant(p.clone(), 420e3, rpm(80.0));
    sim.advance_to(0.1).unwrap();
    let state = sim.state().clone();
    // The same chain restores and continues bit for bit.
    let mut copy = Simulation::from_parts(p.clone(), state.clone()).unwrap();
    sim.advance_to(0.2).unwrap();
    copy.advance_to(0.2).unwrap();
    assert_eq!(sim.state(), copy.state());
    for n in [1, 9, 11] {
        let mut other = p.clone();
        other.string.elements = n;
        let err = Simulation::from_parts(other, state.clone())
            .unwrap_err()
            .to_string();
        assert!(err.contains("string.elements"), "{err}");
    }
    // A crafted chain whose arrays disagree in length is refused too.
    let mut crafted = state.clone();
    crafted.chain.angular_velocity.pop();
    let err = Simulation::from_parts(p.clone(), crafted)
        .unwrap_err()
        .to_string();
    assert!(err.contains("string.elements"), "{err}");
    let mut crafted = state.clone();
    crafted.chain.axial_position.push(0.0);
    assert!(Simulation::from_parts(p.clone(), crafted.clone()).is_err());
    // Restoring into a running simulation refuses it too, and keeps the state it had.
    let before = sim.state().clone();
    let err = sim.set_state(&crafted).unwrap_err().to_string();
    assert!(err.contains("string.elements"), "{err}");
    assert_eq!(sim.state(), &before);
    let mut lumped = constant(params(true), 420e3, rpm(80.0));
    assert!(lumped.set_state(&state).is_err());
    sim.set_state(&state).unwrap();
    sim.advance_to(0.2).unwrap();
    assert_eq!(sim.state(), copy.state());
}
