//! Tests of the contact phase (`contact`): the direct solve against the prox solve on
//! recorded steps, and the first guess's shortcuts against the general path, bit for bit.

use super::*;
use crate::inputs::InputSignal;
use crate::sim::Simulation;

/// The first guess's end velocity against the full product, bit for bit, where zeros
/// decide signs: exact zeros (of both signs) in the impulses, the columns and the free
/// velocity, a zero row (the BM's locked regulator), cancelling terms.
#[test]
fn the_end_velocity_is_the_full_product_bit_for_bit() {
    let mut seed = 3u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
        // Zeros of both signs, repeated values (cancellations), ordinary values.
        match (u * 8.0) as u32 {
            0 => 0.0,
            1 => -0.0,
            2 => 1.0,
            3 => -1.0,
            _ => 4.0 * u - 2.5,
        }
    };
    for case in 0..200_000 {
        let v_free = Vector3::from_fn(|_, _| next());
        let mut m = SMatrix::<f64, 3, N_CONTACTS>::from_fn(|_, _| next());
        if case % 3 == 0 {
            m.row_mut(CONTRACTION)
                .fill(if case % 2 == 0 { 0.0 } else { -0.0 });
        }
        let mut lambda = [0.0; N_CONTACTS];
        for l in lambda.iter_mut().take(ROW_STAB_UPPER) {
            *l = next();
        }
        let full = v_free + m * SMatrix::<f64, N_CONTACTS, 1>::from(lambda);
        let fast = end_velocity(&v_free, &m, &lambda);
        assert_eq!(
            fast.map(f64::to_bits),
            full.map(f64::to_bits),
            "case {case}: {fast:?} vs {full:?}"
        );
    }
}

/// The contact problems of real steps (stationary drilling, stick-slip, stops, lift-off),
/// recorded as the step forms them, solved by the direct solve and by the prox solve;
/// and the step's shortcut (the first guess on the known layout, no row sets) against
/// the general direct solve on the row sets, bit for bit.
#[test]
fn the_direct_solve_agrees_with_the_prox_solve_on_recorded_steps() {
    let rpm = |x: f64| x * std::f64::consts::PI / 30.0;
    let (mut compared, mut stuck, mut stops, mut shortcuts) = (0, 0, 0, 0);
    for (regulator, hookload, speed) in [
        (false, 420e3, 50.0),
        (true, 420e3, 40.0),
        (true, 380e3, 80.0),
    ] {
        let mut p = Params::default();
        p.regulator.enabled = regulator;
        let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(speed))]);
        let mut sim = Simulation::new(p, InputSignal::constant(hookload), speed).unwrap();
        let h = sim.params.solver.step;
        for _ in 0..60_000 {
            let (d, p, s) = (&sim.derived, &sim.params, &sim.state);
            let mid = Midpoint::new(d, p, s, h);
            let link = crate::sim::chain::Link::default();
            let free = FreeMotion::new(&d.model, &mid, &link, h);
            let sets = row_sets(d, p, &mid, false, h);
            let b: [f64; N_CONTACTS] = (d.model.directions.transpose() * free.v_free).into();
            let mut rates = [0.0; N_CONTACTS];
            for (i, rate) in rates.iter_mut().enumerate().take(ROW_STAB_UPPER) {
                *rate = previous_rate(&d.model.directions, i, &mid);
            }
            let mut shortcut = [f64::NAN; N_CONTACTS];
            if solve_first_guess(d, p, &mid, &free.v_free, h, &mut shortcut) {
                let mut enumerated = [f64::NAN; N_CONTACTS];
                let general = d.solver.solve_enumerated(
                    &b,
                    &sets,
                    &mut enumerated,
                    p.solver.tolerance,
                    &rates,
                );
                assert!(general.is_some(), "t = {}", s.time);
                assert_eq!(
                    shortcut.map(f64::to_bits),
                    enumerated.map(f64::to_bits),
                    "t = {}: {shortcut:?} vs {enumerated:?}",
                    s.time
                );
                shortcuts += 1;
            } else {
                assert!(shortcut.iter().all(|x| x.is_nan()), "t = {}", s.time);
            }
            let mut direct = [0.0; N_CONTACTS];
            if d.solver
                .solve_direct(&b, &sets, &mut direct, p.solver.tolerance, &rates)
                .is_some()
            {
                let mut prox = warm_start(s, h);
                let report = d.solver.solve(&b, &sets, &mut prox, 1e-15, 10_000);
                assert!(report.converged);
                let size = prox.iter().fold(1e-300f64, |m, l| m.max(l.abs()));
                for i in 0..N_CONTACTS {
                    assert!(
                        (direct[i] - prox[i]).abs() <= 1e-9 * size,
                        "t = {}: row {i}: direct {direct:?} vs prox {prox:?}",
                        s.time
                    );
                }
                let inside = |x: &[f64; N_CONTACTS]| {
                    let (lo, hi) = sets[ROW_BIT_TORQUE].bounds(x).unwrap();
                    x[ROW_BIT_TORQUE] > lo && x[ROW_BIT_TORQUE] < hi
                };
                assert_eq!(inside(&direct), inside(&prox), "t = {}", s.time);
                compared += 1;
                stuck += inside(&direct) as u32;
                stops += (direct[ROW_STOP_OPEN] + direct[ROW_STOP_CLOSED] > 0.0) as u32;
            }
            sim.step().unwrap();
        }
    }
    eprintln!(
        "{compared} steps compared, {stuck} stuck, {stops} on a stop, {shortcuts} by the shortcut"
    );
    assert!(compared > 170_000 && stuck > 5_000 && stops > 10_000);
    // The last step's rates point to the right active set nearly always.
    assert!(shortcuts > compared * 98 / 100, "{shortcuts} of {compared}");
}
