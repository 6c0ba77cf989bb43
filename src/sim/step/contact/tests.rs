//! Tests of the contact phase (`contact`): the direct solve against the prox solve on
//! recorded steps, and the first guess's shortcuts against the general path, bit for bit.

use super::known_layout::{first_guess, solve_first_guess, LiveRows};
use super::*;
use crate::inputs::InputSignal;
use crate::sim::unit_rows::UnitRows;
use crate::sim::Simulation;
use crate::solver::Placed;

/// The first guess's end velocity against the full product, bit for bit, where zeros
/// decide signs: exact zeros (of both signs) in the live rows' impulses, the columns and
/// the free velocity, a zero row (the BM's locked regulator), cancelling terms; the other
/// rows' impulses `+0.0`, as the first guess leaves them, with no stop live, the open or
/// the closed one.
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
    let mut fallbacks = 0;
    for case in 0..300_000 {
        let v_free = Vector3::from_fn(|_, _| next());
        let mut m = SMatrix::<f64, 3, N_CONTACTS>::from_fn(|_, _| next());
        if case % 3 == 0 {
            m.row_mut(CONTRACTION)
                .fill(if case % 2 == 0 { 0.0 } else { -0.0 });
        }
        let live = LiveRows {
            stop: [None, Some(ROW_STOP_OPEN), Some(ROW_STOP_CLOSED)][case % 3],
            placed: crate::solver::Placed::Other,
        };
        let mut lambda = [0.0; N_CONTACTS];
        for row in [ROW_WEARFLAT, ROW_BIT_TORQUE].into_iter().chain(live.stop) {
            lambda[row] = next();
        }
        let full = v_free + m * SMatrix::<f64, N_CONTACTS, 1>::from(lambda);
        let plus_zero = UnitRows::of(&ContactDirections::zeros(), &m).plus_zero_change;
        let fast = end_velocity(&v_free, &m, &lambda, live, &plus_zero);
        assert_eq!(
            fast.map(f64::to_bits),
            full.map(f64::to_bits),
            "case {case}: {fast:?} vs {full:?}"
        );
        fallbacks += (0..3)
            .filter(|&k| {
                let live_sum = m[(k, 0)] * lambda[0]
                    + m[(k, 1)] * lambda[1]
                    + live.stop.map_or(0.0, |r| m[(k, r)] * lambda[r]);
                live_sum == 0.0
            })
            .count();
    }
    // The full sum decided often (zero sums, of either sign).
    assert!(fallbacks > 50_000, "{fallbacks}");
}

/// The contact problems of real steps (stationary drilling, stick-slip, stops, lift-off),
/// recorded as the step forms them, solved by the direct solve and by the prox solve;
/// and the step's shortcut (the first guess on the known layout, no row sets) against
/// the general direct solve on the row sets, bit for bit.
#[test]
fn the_direct_solve_agrees_with_the_prox_solve_on_recorded_steps() {
    let rpm = |x: f64| x * std::f64::consts::PI / 30.0;
    let (mut compared, mut stuck, mut stops, mut shortcuts) = (0, 0, 0, 0);
    let mut upper = 0;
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
            let free = FreeMotion::new::<false>(&d.model, &mid, &link, h).unwrap();
            let sets = row_sets::<false>(d, p, &mid, false, h);
            let b: [f64; N_CONTACTS] = (d.model.directions.transpose() * free.v_free).into();
            let mut rates = [0.0; N_CONTACTS];
            for (i, rate) in rates.iter_mut().enumerate().take(ROW_STAB_UPPER) {
                *rate = previous_rate(d, i, &mid);
                // The guess only compares it with zero: the product's value is enough.
                assert_eq!(*rate, (d.model.directions.transpose() * mid.v)[i]);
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
                // Where the guess put the bit's rows on their upper bounds, the known
                // layout reads neither as held (`known_layout::solve`): so does `held_rows`.
                let mut again = [f64::NAN; N_CONTACTS];
                let live = first_guess::<false>(d, p, &mid, &free.v_free, h, &mut again).unwrap();
                if live.placed == Placed::UpperBounds {
                    let held = held_rows(&mid.law, None, &shortcut, h);
                    assert!(!held.stuck && !held.gap_held, "t = {}", s.time);
                    let on_stop = live.stop.is_some_and(|stop| shortcut[stop] > 0.0);
                    assert_eq!(held.on_stop, on_stop, "t = {}", s.time);
                    upper += 1;
                }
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
    // The bit cutting while it turns: most steps (on a stop or not).
    assert!(
        upper > compared / 2,
        "{upper} of {compared} on the upper bounds"
    );
}

/// The whole contact phase against its general path alone (`solve_general`, the first
/// attempt: the loop as it was before the known layout's path), bit for bit, on the steps
/// of runs that stick, slip, sit on either stop, lift off, bounce and ride the bit body
/// at the depth-of-cut limit (a light hookload, a light preload), at two step sizes.
#[test]
fn the_known_layout_path_is_the_general_path_bit_for_bit() {
    let rpm = |x: f64| x * std::f64::consts::PI / 30.0;
    let (mut compared, mut known, mut re_solved, mut bodies, mut by_reach) = (0, 0, 0, 0, 0);
    for (regulator, hookload, speed, preload, step, steps) in [
        (true, 420e3, 80.0, None, 1e-3, 40_000),
        (false, 420e3, 50.0, None, 1e-3, 20_000),
        (true, 420e3, 40.0, None, 1e-3, 40_000),
        (true, 370e3, 80.0, None, 1e-3, 40_000),
        (true, 420e3, 80.0, Some(100e3), 1e-3, 40_000),
        (true, 380e3, 80.0, None, 1e-4, 100_000),
    ] {
        let mut p = Params::default();
        p.regulator.enabled = regulator;
        p.solver.step = step;
        if let Some(preload) = preload {
            p.regulator.f_pre = preload;
        }
        let speed = InputSignal::Table(vec![(0.0, rpm(80.0)), (1.0, rpm(speed))]);
        let mut sim = Simulation::new(p, InputSignal::constant(hookload), speed).unwrap();
        let h = sim.params.solver.step;
        for _ in 0..steps {
            let (d, p, s) = (&sim.derived, &sim.params, &sim.state);
            let mid = Midpoint::new(d, p, s, h);
            let free =
                FreeMotion::new::<false>(&d.model, &mid, &crate::sim::chain::NO_CHAIN, h).unwrap();
            let (far, rise_bound) = far_from_limit(d, p, s, &mid, &free.v_free, h);
            // `far` proves what `body_contact`'s first attempt answers: none.
            let law = &mid.law;
            let v_pred =
                free.v_free + d.mass_inv_w.column(ROW_WEARFLAT) * (h * law.wob_contact_bound);
            let first = body_contact(
                &s.surface,
                p.bit.doc_limit,
                mid.depth_of_cut,
                mid.z_mid[BIT_ANGLE],
                v_pred[BIT_AXIAL],
                h * v_pred[BIT_ANGLE],
                h,
                false,
            );
            assert!(!far || first.is_none(), "t = {}", s.time);
            let floor_far = mid.depth_of_cut < p.bit.doc_limit
                && mid.depth_of_cut + h * v_pred[BIT_AXIAL] + rise_bound < p.bit.doc_limit;
            by_reach += (far && !floor_far) as u32;
            let solved = solve::<false>(d, p, s, &mid, &free, h);
            let general = solve_general::<false>(d, p, s, &mid, &free, h, far, rise_bound, None);
            let bits = |x: &Solved| {
                let body = x
                    .body
                    .map(|b| (b.slope.to_bits(), b.closing_rate.to_bits()));
                (
                    body,
                    x.stuck,
                    x.lambda.map(f64::to_bits),
                    x.report,
                    x.v_end.map(f64::to_bits),
                )
            };
            assert_eq!(bits(&solved), bits(&general), "t = {}", s.time);
            compared += 1;
            let mut lambda = [0.0; N_CONTACTS];
            if far
                && known_layout::first_guess::<false>(d, p, &mid, &free.v_free, h, &mut lambda)
                    .is_some()
            {
                known += 1;
                re_solved += solved.body.is_some() as u32;
            }
            bodies += solved.body.is_some() as u32;
            sim.step().unwrap();
        }
    }
    eprintln!(
        "{compared} steps, {known} on the known layout ({re_solved} re-solved with the body), \
         {by_reach} far by the reach's bound (not the floor's), {bodies} with the body contact"
    );
    assert!(
        known > compared * 9 / 10 && by_reach > compared / 4 && bodies > 1_000,
        "{known} {by_reach} {bodies}"
    );
}
