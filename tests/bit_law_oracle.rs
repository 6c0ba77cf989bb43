//! The product against an independent oracle of the benchmark model (`tests/oracle`), written
//! from docs/model.md alone (sections 1-3, 6, 7, 9, 11): its own exact surface, envelope and
//! active-set solve, no code shared. They agree on
//! 1. the stationary state (section 6), at and below the depth-of-cut limit, to 1e-12;
//! 2. bit bounce (`string.D_a = 1e5`, 420 kN, 80 rpm, chaotic) in statistics over 10 s
//!    windows, within four standard errors of their difference, at 1e-3 s and 1e-4 s; and each
//!    keeps the depth of cut at the limit, the cutting power non-negative, the MSE above
//!    `epsilon` and its energy balance;
//! 3. the stick-slip cycle (defaults, 420 kN, 80 rpm) in its period and whole-cycle averages.
//!
//! The windows of bounce are independent at 10 s: the standard error of a run's mean is the
//! same from 10 s to 200 s batches (2000 s at 1e-3 s), so four standard errors of the
//! difference bound what chaos alone allows.

mod oracle;

use drillsim::{InputSignal, Params, Simulation};
use oracle::{measures::Window, Oracle};
use std::f64::consts::PI;

const RPM: f64 = PI / 30.0;

fn bm() -> Params {
    let mut p = Params::default();
    p.regulator.enabled = false;
    p
}

fn product(p: &Params, hookload: f64, rpm: f64) -> Simulation {
    Simulation::new(
        p.clone(),
        InputSignal::constant(hookload),
        InputSignal::constant(rpm * RPM),
    )
    .expect("valid parameters")
}

/// `|a - b| <= tol max(|a|, |b|, floor)`.
fn close(a: f64, b: f64, tol: f64, floor: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(floor)
}

#[test]
fn stationary_state_matches_the_product() {
    let p = bm();
    // 248.2 kN is just below the limit's onset (about 248.1 kN), 540 kN above the flats'
    // threshold (no cutting).
    for (h0, rpm) in [
        (420e3, 80.0),
        (440e3, 60.0),
        (380e3, 120.0),
        (248.2e3, 80.0),
        (248e3, 80.0),
        (200e3, 80.0),
        (100e3, 120.0),
        (540e3, 80.0),
    ] {
        let o = Oracle::new(&p, vec![(0.0, h0)], rpm * RPM);
        let sim = product(&p, h0, rpm);
        let out = sim.outputs();
        let f = o.forces;
        let pairs = [
            ("rop", o.vu, out.bit_rop, 1e-9),
            ("depth_of_cut", f.depth_of_cut, out.depth_of_cut, 1e-9),
            ("wob_cutting", f.wob_cutting, out.wob_cutting, 1.0),
            ("wob_contact", f.wob_contact, out.wob_contact, 1.0),
            ("wob_body", f.wob_body, out.wob_body, 1.0),
            ("tob_cutting", f.tob_cutting, out.tob_cutting, 1.0),
            ("tob_friction", f.tob_friction, out.tob_friction, 1.0),
            ("tob_body", f.tob_body, out.tob_body, 1.0),
            (
                "surface_torque",
                o.law.c_p * o.stationary.twist,
                out.surface_torque,
                1.0,
            ),
        ];
        for (name, a, b, floor) in pairs {
            assert!(
                close(a, b, 1e-12, floor),
                "{name} at {h0} N, {rpm} rpm: oracle {a}, product {b}"
            );
        }
        let limited = f.depth_of_cut == p.bit.doc_limit;
        assert_eq!(limited, h0 < 248.1e3, "the limit's onset at {h0} N");
        assert_eq!(out.doc_limited, limited);
    }
}

#[test]
fn the_oracle_holds_its_stationary_states() {
    // Its own check: started on section 6's state it stays there (the torsional mode damped
    // as the spec's stationary tests have it), to 1e-10; at the limit, where the body's gap
    // is held at round-off, to 1e-8.
    let mut p = bm();
    p.string.d_ta = 350.0;
    for (h0, tol) in [
        (420e3, 1e-10),
        (300e3, 1e-10),
        (248e3, 1e-8),
        (200e3, 1e-8),
        (100e3, 1e-8),
    ] {
        for h in [1e-3, 1e-4] {
            p.solver.step = h;
            let mut o = Oracle::new(&p, vec![(0.0, h0)], 80.0 * RPM);
            let st = o.stationary;
            let mut worst: f64 = 0.0;
            while o.t < 2.0 {
                o.step();
                worst = worst
                    .max((o.vu - st.rop).abs() / st.rop)
                    .max((o.vw - 80.0 * RPM).abs() / (80.0 * RPM))
                    .max((o.forces.tob_body - st.forces.tob_body).abs() / 1e4)
                    .max((o.forces.wob_body - st.forces.wob_body).abs() / 1e5);
            }
            assert!(worst <= tol, "{h0} N at {h} s: off by {worst:e}");
        }
    }
}

/// One implementation's bit-bounce run: statistics per window and its whole-run checks.
struct Bounce {
    windows: Vec<[f64; 5]>,
    max_doc: f64,
    cutting_returned: f64,
    cutting: f64,
    residual: f64,
    input: f64,
}

const STATS: [&str; 5] = ["rop m/h", "efficiency", "MSE MPa", "stick", "off-bottom"];
const WINDOW: f64 = 10.0;
const SETTLE: f64 = 20.0;

fn bounce_params(h: f64) -> Params {
    let mut p = bm();
    p.string.d_a = 1e5;
    p.solver.step = h;
    p
}

fn oracle_bounce(h: f64, count: usize) -> Bounce {
    let p = bounce_params(h);
    let mut o = Oracle::new(&p, vec![(0.0, 420e3)], 80.0 * RPM);
    for i in 0..count {
        let from = SETTLE + i as f64 * WINDOW;
        o.windows.push(Window::new(from, from + WINDOW));
    }
    let mut max_doc = f64::NEG_INFINITY;
    while o.t < SETTLE + count as f64 * WINDOW - 0.5 * h {
        max_doc = max_doc.max(o.step().depth_of_cut);
    }
    let windows = o
        .windows
        .iter()
        .map(|w| {
            let s = w.summary(o.law.radius);
            [
                s.avg_rop * 3600.0,
                s.efficiency_all,
                s.mse / 1e6,
                s.stick_fraction,
                s.off_bottom_fraction,
            ]
        })
        .collect();
    Bounce {
        windows,
        max_doc,
        cutting_returned: -o.ledger.cutting_returned,
        cutting: o.ledger.cutting,
        residual: o.ledger.residual(),
        input: o.ledger.input(),
    }
}

fn product_bounce(h: f64, count: usize) -> Bounce {
    let p = bounce_params(h);
    let mut sim = product(&p, 420e3, 80.0);
    let mut max_doc = f64::NEG_INFINITY;
    let mut step_to = |sim: &mut Simulation, t: f64| {
        while sim.time() < t - 0.5 * h {
            sim.step().unwrap();
            max_doc = max_doc.max(sim.outputs().depth_of_cut);
        }
    };
    step_to(&mut sim, SETTLE);
    let mut windows = Vec::new();
    for i in 0..count {
        let end = SETTLE + (i + 1) as f64 * WINDOW;
        sim.set_window(sim.time(), end);
        step_to(&mut sim, end);
        let s = sim.summary();
        windows.push([
            s.avg_rop * 3600.0,
            s.efficiency,
            s.mse.expect("drilled") / 1e6,
            s.stick_fraction,
            s.off_bottom_fraction,
        ]);
    }
    let e = sim.energy();
    Bounce {
        windows,
        max_doc,
        cutting_returned: e.cutting_returned,
        cutting: e.cutting,
        residual: e.residual(),
        input: e.input(),
    }
}

fn mean_and_error(windows: &[[f64; 5]], k: usize) -> (f64, f64) {
    let n = windows.len() as f64;
    let mean = windows.iter().map(|w| w[k]).sum::<f64>() / n;
    let var = windows.iter().map(|w| (w[k] - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

fn bounce_agrees(h: f64, count: usize) {
    let d_max = bm().bit.doc_limit;
    let runs = [
        ("oracle", oracle_bounce(h, count)),
        ("product", product_bounce(h, count)),
    ];
    for (name, r) in &runs {
        assert!(
            r.max_doc <= d_max + 1e-6,
            "{name}: depth of cut {}",
            r.max_doc
        );
        assert!(
            r.cutting_returned <= 1e-8 * r.cutting,
            "{name}: the cutters returned {} J of {} J",
            r.cutting_returned,
            r.cutting
        );
        assert!(
            r.residual.abs() <= 1e-8 * r.input,
            "{name}: energy residual {} J of {} J",
            r.residual,
            r.input
        );
        for w in &r.windows {
            assert!(w[2] >= 150.0, "{name}: MSE {} MPa below epsilon", w[2]);
        }
        println!(
            "h {h:e} {name}: max d - d_max {:.1e} m, cutting returned {:.1e} J of {:.3e}, energy residual {:.1e} of {:.3e} J",
            r.max_doc - d_max,
            r.cutting_returned,
            r.cutting,
            r.residual,
            r.input
        );
    }
    for (k, stat) in STATS.iter().enumerate() {
        let (mo, eo) = mean_and_error(&runs[0].1.windows, k);
        let (mp, ep) = mean_and_error(&runs[1].1.windows, k);
        let bound = 4.0 * (eo * eo + ep * ep).sqrt();
        println!("h {h:e} {stat:11}: oracle {mo:.4} ± {eo:.4}, product {mp:.4} ± {ep:.4}");
        assert!(
            (mo - mp).abs() <= bound,
            "{stat} at {h} s: oracle {mo} ± {eo}, product {mp} ± {ep}"
        );
    }
}

#[test]
fn bit_bounce_statistics_agree_at_the_default_step() {
    bounce_agrees(1e-3, 150);
}

#[test]
fn bit_bounce_statistics_agree_at_a_tenth_of_it() {
    bounce_agrees(1e-4, 30);
}

#[test]
fn the_oracles_step_is_unique_in_bounce_but_at_the_limit() {
    // Every step of a minute of bounce has one solution of its rows (but for rest's force
    // split, which the spec fixes), except where the bit nearly rests at the depth-of-cut
    // limit on the body's ramp: there the law admits both rest (the body carries the
    // weight, the cutters idle) and a slow creep (the cutters cut at the limit and lift the
    // bit up the ramp). The spec does not choose; the oracle keeps the last step's.
    let p = bounce_params(1e-3);
    let mut o = Oracle::new(&p, vec![(0.0, 420e3)], 80.0 * RPM);
    o.check_unique = true;
    o.run_to(60.0);
    let c = o.counters;
    println!("{c:?}");
    assert!(c.body_steps > 100, "{c:?}");
    assert_eq!(c.ambiguous_off_limit, 0, "{c:?}");
    assert!(c.ambiguous <= c.steps / 100, "{c:?}");
    assert!(c.secant_unsettled <= c.steps / 10_000, "{c:?}");
}

/// The times at which the bit sticks (its speed becomes zero), up to `t_end`.
fn stick_onsets(mut step: impl FnMut() -> (f64, bool), t_end: f64) -> Vec<f64> {
    let (mut onsets, mut was) = (Vec::new(), false);
    loop {
        let (t, stuck) = step();
        if stuck && !was {
            onsets.push(t);
        }
        was = stuck;
        if t >= t_end {
            return onsets;
        }
    }
}

#[test]
fn stick_slip_cycle_agrees() {
    let p = bm();
    let (settle, t_end) = (60.0, 200.0);
    let mut o = Oracle::new(&p, vec![(0.0, 420e3)], 80.0 * RPM);
    let oracle_onsets = stick_onsets(
        || {
            let r = o.step();
            (o.t, r.stuck)
        },
        t_end,
    );
    let mut sim = product(&p, 420e3, 80.0);
    let product_onsets = stick_onsets(
        || {
            sim.step().unwrap();
            (sim.time(), sim.outputs().stuck)
        },
        t_end,
    );
    // Whole cycles from the first stick after the settling time to the last.
    let cycles = |onsets: &[f64]| {
        let from = onsets.iter().position(|&t| t >= settle).unwrap();
        let (a, b) = (onsets[from], *onsets.last().unwrap());
        (a, b, (b - a) / (onsets.len() - 1 - from) as f64)
    };
    let (oa, ob, o_period) = cycles(&oracle_onsets);
    let (pa, pb, p_period) = cycles(&product_onsets);
    let mut o = Oracle::new(&p, vec![(0.0, 420e3)], 80.0 * RPM);
    o.windows.push(Window::new(oa, ob));
    o.run_to(ob + 1.0);
    let os = o.windows[0].summary(o.law.radius);
    let mut sim = product(&p, 420e3, 80.0);
    sim.set_window(pa, pb);
    sim.advance_to(pb + 1.0).unwrap();
    let ps = sim.summary();
    println!(
        "period {o_period:.6} s / {p_period:.6} s, rop {:.7} / {:.7} m/h, efficiency {:.7} / {:.7}, stick {:.6} / {:.6}",
        os.avg_rop * 3600.0,
        ps.avg_rop * 3600.0,
        os.efficiency_all,
        ps.efficiency,
        os.stick_fraction,
        ps.stick_fraction
    );
    assert!(close(o_period, p_period, 1e-4, 0.0), "period");
    assert!(close(os.avg_rop, ps.avg_rop, 1e-5, 0.0), "rop");
    assert!(
        close(os.efficiency_all, ps.efficiency, 1e-4, 0.0),
        "efficiency"
    );
    assert!(
        (os.stick_fraction - ps.stick_fraction).abs() <= 1e-3,
        "stick"
    );
}

#[test]
fn product_holds_its_stationary_state_at_the_limit() {
    // docs/model.md 6: at the limit the whole contact rides on the helix's normal. The
    // oracle holds that state (the test above); so must the product, and follow the oracle
    // to round-off there.
    let mut p = bm();
    p.string.d_ta = 350.0;
    let mut sim = product(&p, 200e3, 80.0);
    let mut variant = Oracle::new(&p, vec![(0.0, 200e3)], 80.0 * RPM);
    variant.turn_flats_at_limit = true;
    let v = variant.stationary.rop;
    let (mut drift, mut from_variant): (f64, f64) = (0.0, 0.0);
    while sim.time() < 2.0 {
        sim.step().unwrap();
        variant.step();
        drift = drift.max((sim.outputs().bit_rop - v).abs() / v);
        from_variant = from_variant.max((sim.outputs().bit_rop - variant.vu).abs() / v);
    }
    assert!(
        drift <= 1e-7,
        "the product drifts by {drift:.2e} of its stationary ROP; it follows the whole-row variant to {from_variant:.1e}"
    );
}
