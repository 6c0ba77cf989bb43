//! The linear stability analysis (`docs/model.md` 13) against what can fail: exact roots of
//! an uncoupled case, `docs/model.md` 9's statements, the simulation's own growth rates and
//! frequencies, and the discretization's convergence.

mod common;

use common::{constant, rpm};
use drillsim::stability::map::{analyse, crossing_speed};
use drillsim::stability::spectrum::generator;
use drillsim::stability::*;
use drillsim::Params;
use nalgebra::{Complex, DMatrix};

fn with(d_ta: f64, regulator: bool) -> Params {
    let mut p = Params::default();
    p.string.d_ta = d_ta;
    p.regulator.enabled = regulator;
    p
}

fn system(p: &Params, hookload: f64, speed_rpm: f64) -> Linearization {
    linearize(p, hookload, rpm(speed_rpm))
        .expect("valid")
        .expect("drilling")
}

/// Without cutting (no delay coupling) the BM is a torsional pendulum and a damped axial
/// mass: `I l^2 + (D_ta + D_tb) l + C_p = 0` and `M l^2 + D_a l = 0`.
#[test]
fn uncoupled_benchmark_roots_are_the_pendulum_and_the_damped_mass() {
    let p = with(50.0, false);
    let mut lin = system(&p, 420e3, 80.0);
    lin.system.cut_force.fill(0.0);
    let s = &p.string;
    let (i, d) = (s.i_a + s.i_b, s.d_ta + s.d_tb);
    let torsional = Complex::new(-d / (2.0 * i), (s.c_p / i - (d / (2.0 * i)).powi(2)).sqrt());
    let axial = Complex::new(-s.d_a / (s.m_a + s.m_b), 0.0);
    let roots = rightmost_roots(&lin.system, Discretization::default(), 6).unwrap();
    let find = |target: Complex<f64>| {
        roots
            .iter()
            .map(|r| (r.value - target).norm() / target.norm())
            .fold(f64::INFINITY, f64::min)
    };
    assert!(find(torsional) < 1e-12, "torsional {torsional}: {roots:?}");
    assert!(find(axial) < 1e-12, "axial {axial}: {roots:?}");
    let t = roots
        .iter()
        .find(|r| (r.value - torsional).norm() < 1e-6)
        .unwrap();
    let a = roots
        .iter()
        .find(|r| (r.value - axial).norm() < 1e-6)
        .unwrap();
    assert_eq!(t.mode, Mode::Torsional);
    assert_eq!(a.mode, Mode::Axial);
    // The damped frequency, 0.33 Hz with the defaults.
    assert!((t.frequency() - torsional.im / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
}

/// The DR off its stops without cutting: three coordinates coupled through the spline,
/// no delay. Its roots are the eigenvalues of the companion matrix of the quadratic
/// pencil, solved here independently of the generator.
#[test]
fn uncoupled_regulator_roots_match_the_quadratic_pencil() {
    let p = with(50.0, true);
    let mut lin = system(&p, 360e3, 80.0);
    assert_eq!(lin.configuration, Configuration::RegulatorFree);
    lin.system.cut_force.fill(0.0);
    let sys = &lin.system;
    let inv = sys.mass.clone().try_inverse().unwrap();
    let mut companion = DMatrix::zeros(6, 6);
    companion.view_mut((0, 3), (3, 3)).fill_with_identity();
    companion
        .view_mut((3, 0), (3, 3))
        .copy_from(&(-(&inv * &sys.stiffness)));
    companion
        .view_mut((3, 3), (3, 3))
        .copy_from(&(-(&inv * &sys.damping)));
    let exact: Vec<Complex<f64>> = companion
        .complex_eigenvalues()
        .iter()
        .copied()
        .filter(|l| l.im >= 0.0 && l.norm() > 1e-9)
        .collect();
    let roots = rightmost_roots(sys, Discretization::default(), 8).unwrap();
    for e in &exact {
        let err = roots
            .iter()
            .map(|r| (r.value - e).norm() / e.norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            err < 1e-10,
            "pencil root {e} missing (closest error {err:.1e}): {roots:?}"
        );
    }
}

/// `docs/model.md` 9: with the defaults the BM's torsional mode is unstable at 20-200 rpm.
#[test]
fn default_benchmark_torsional_mode_is_unstable_from_20_to_200_rpm() {
    let p = with(50.0, false);
    for w in (20..=200).step_by(20) {
        let pt = analyse(&p, 420e3, rpm(w as f64), Discretization::default()).unwrap();
        let t = pt.torsional.expect("torsional root found");
        assert!(t.growth_rate() > 0.0, "{w} rpm: {t:?}");
        // The pendulum's 0.33 Hz, barely moved by the cutting.
        assert!((t.frequency() - 0.336).abs() < 0.01, "{w} rpm: {t:?}");
        assert_eq!(pt.stable(), Some(false));
    }
}

/// `docs/model.md` 9: with `D_ta = 350` the torsional mode is stable at every speed, and an
/// axial regenerative mode (4-5 Hz) is unstable below about 113 rpm.
#[test]
fn heavy_torsional_damping_leaves_an_axial_mode_unstable_below_113_rpm() {
    let p = with(350.0, false);
    for w in (20..=200).step_by(20) {
        let pt = analyse(&p, 420e3, rpm(w as f64), Discretization::default()).unwrap();
        let t = pt.torsional.expect("torsional root found");
        assert!(t.growth_rate() < 0.0, "{w} rpm: torsional {t:?}");
        let right = pt.rightmost.unwrap();
        if w < 110 {
            assert_eq!(right.mode, Mode::Axial, "{w} rpm: {right:?}");
            assert!(right.growth_rate() > 0.0, "{w} rpm: {right:?}");
        } else if w > 116 {
            assert_eq!(pt.stable(), Some(true), "{w} rpm: {right:?}");
        }
    }
    let d = Discretization::default();
    let crossing = crossing_speed(&p, 420e3, rpm(60.0), rpm(160.0), d)
        .unwrap()
        .expect("one crossing")
        * 30.0
        / std::f64::consts::PI;
    println!("axial crossing at {crossing:.2} rpm");
    assert!((crossing - 113.0).abs() < 2.0, "crossing at {crossing} rpm");
    let at = analyse(&p, 420e3, rpm(crossing), d).unwrap();
    let r = at.rightmost.unwrap();
    println!("at the crossing: {r:?}, {:.3} Hz", r.frequency());
    assert_eq!(r.mode, Mode::Axial);
    assert!(r.growth_rate().abs() < 1e-3);
    assert!((4.0..=5.5).contains(&r.frequency()), "{} Hz", r.frequency());
}

/// A tool on its open stop with a positive reaction is locked: the DR linearizes exactly
/// as the BM (combined masses).
#[test]
fn regulator_on_its_stop_linearizes_as_the_benchmark() {
    let dr = system(&with(50.0, true), 420e3, 80.0);
    let bm = system(&with(50.0, false), 420e3, 80.0);
    assert_eq!(dr.configuration, Configuration::RegulatorOnOpenStop);
    let d = Discretization::default();
    let a = rightmost_roots(&dr.system, d, 4).unwrap();
    let b = rightmost_roots(&bm.system, d, 4).unwrap();
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.value, y.value);
    }
}

/// Growth rate (1/s) and frequency (Hz) of `signal` from its extrema: a least-squares line
/// through `ln |extremum|` against time, and the mean spacing of the extrema.
fn envelope(t: &[f64], y: &[f64]) -> (f64, f64) {
    let dt = t[1] - t[0];
    let (mut pt, mut pa) = (Vec::new(), Vec::new());
    for i in 1..y.len() - 1 {
        let (a, b, c) = (y[i - 1], y[i], y[i + 1]);
        if (b > a && b >= c && b > 0.0) || (b < a && b <= c && b < 0.0) {
            // Parabola through the three samples: the extremum between them.
            let den = a - 2.0 * b + c;
            let off = if den != 0.0 { 0.5 * (a - c) / den } else { 0.0 };
            pt.push(t[i] + off * dt);
            pa.push((b - 0.25 * (a - c) * off).abs().ln());
        }
    }
    let n = pt.len() as f64;
    assert!(n >= 6.0, "too few extrema: {n}");
    let (mt, ma) = (pt.iter().sum::<f64>() / n, pa.iter().sum::<f64>() / n);
    let num: f64 = pt.iter().zip(&pa).map(|(t, a)| (t - mt) * (a - ma)).sum();
    let den: f64 = pt.iter().map(|t| (t - mt).powi(2)).sum();
    (num / den, (n - 1.0) / 2.0 / (pt[n as usize - 1] - pt[0]))
}

struct Case {
    d_ta: f64,
    regulator: bool,
    hookload: f64,
    speed_rpm: f64,
    /// Initial kick of `(U_b', Phi_b')`, m/s and rad/s.
    kick: (f64, f64),
    /// Measure on the bit's angular velocity (else its axial one).
    angular: bool,
    window: (f64, f64),
    /// Average the signal over each blade pass: at the depth-of-cut limit a disturbance
    /// leaves a ripple in the rock, which the bit then follows pass after pass (the neutral
    /// modes of docs/model.md 13, periodic in the pass): the average removes them and keeps
    /// the slow mode (scaled by a constant, its rate unchanged).
    pass_average: bool,
}

/// A small kick off the stationary state, simulated: its growth rate and frequency while
/// small, against the rightmost root of the mode its signal follows (axial: the bit's
/// axial velocity; torsional: its angular velocity), and the stable/unstable verdict.
#[test]
fn small_disturbances_grow_or_decay_at_the_predicted_rate_and_frequency() {
    let cases = [
        // BM, defaults, 80 rpm: the axial regenerative mode leads (4.1 Hz).
        Case {
            d_ta: 50.0,
            regulator: false,
            hookload: 420e3,
            speed_rpm: 80.0,
            kick: (1e-5, 0.0),
            angular: false,
            window: (1.0, 5.0),
            pass_average: false,
        },
        // BM, defaults, 150 rpm: the torsional mode alone is unstable, slowly.
        Case {
            d_ta: 50.0,
            regulator: false,
            hookload: 420e3,
            speed_rpm: 150.0,
            kick: (0.0, 0.02),
            angular: true,
            window: (10.0, 50.0),
            pass_average: false,
        },
        // BM, D_ta 350, 150 rpm: stable, the torsional mode decays slowest.
        Case {
            d_ta: 350.0,
            regulator: false,
            hookload: 420e3,
            speed_rpm: 150.0,
            kick: (0.0, 0.5),
            angular: true,
            window: (2.0, 14.0),
            pass_average: false,
        },
        // BM, D_ta 350, 120 rpm: stable, just above the axial crossing.
        Case {
            d_ta: 350.0,
            regulator: false,
            hookload: 420e3,
            speed_rpm: 120.0,
            kick: (1e-4, 0.0),
            angular: false,
            window: (2.0, 10.0),
            pass_average: false,
        },
        // BM, D_ta 350, either side of the axial crossing (400 kN: the crossing moves with the load).
        Case {
            d_ta: 350.0,
            regulator: false,
            hookload: 420e3,
            speed_rpm: 100.0,
            kick: (1e-5, 0.0),
            angular: false,
            window: (1.0, 6.0),
            pass_average: false,
        },
        Case {
            d_ta: 350.0,
            regulator: false,
            hookload: 400e3,
            speed_rpm: 125.0,
            kick: (1e-4, 0.0),
            angular: false,
            window: (1.0, 8.0),
            pass_average: false,
        },
        // BM at the depth-of-cut limit, 200 kN (docs/model.md 13): the bit held to the helix
        // by its body, whose friction weakens with the speed, is unstable with the default
        // torsional damping. (Stable with 350 N m s: tests/bit_law.rs keeps that run on the
        // stationary state, exactly.)
        Case {
            d_ta: 50.0,
            regulator: false,
            hookload: 200e3,
            speed_rpm: 80.0,
            kick: (0.0, 0.01),
            angular: true,
            window: (2.0, 14.0),
            pass_average: true,
        },
        // DR off its stops, 360 kN, 80 rpm: the bit body's axial mode on the spring (20 Hz).
        Case {
            d_ta: 50.0,
            regulator: true,
            hookload: 360e3,
            speed_rpm: 80.0,
            kick: (1e-7, 0.0),
            angular: false,
            window: (0.3, 1.2),
            pass_average: false,
        },
    ];
    for c in cases {
        let mut p = with(c.d_ta, c.regulator);
        // The simulation checks the analysis, so it runs at a step fine enough to be
        // converged for these rates: 1e-4 s. At the 1e-3 s default the rates differ from
        // the predicted ones by up to 3.8 % (the 5.2 Hz axial mode at 120 rpm: -0.4183
        // against -0.4347 1/s), the frequencies by up to 0.2 %.
        p.solver.step = 1e-4;
        let pt = analyse(&p, c.hookload, rpm(c.speed_rpm), Discretization::default()).unwrap();
        // The axial signal follows the rightmost axial root, the angular one the torsional.
        let root = if c.angular { pt.torsional } else { pt.axial }.unwrap();
        let mut sim = constant(p.clone(), c.hookload, rpm(c.speed_rpm));
        let st = sim.stationary_now();
        let mut state = sim.state().clone();
        state.velocity[0] += c.kick.0;
        state.velocity[1] += c.kick.1;
        sim.set_state(&state).unwrap();
        let (mut t, mut y) = (Vec::new(), Vec::new());
        let mut steps = 0usize;
        while sim.time() < c.window.1 {
            sim.step().unwrap();
            let o = sim.outputs();
            // Still the linear regime: full contact, turning, no stick.
            assert!(
                !o.stuck && !o.off_bottom && o.bit_rop > 0.0,
                "left the linear regime at {} s",
                sim.time()
            );
            // Every fifth step: the extrema of a slow mode span thousands of steps, where a
            // sample per step would let round-off make false ones.
            steps += 1;
            if sim.time() >= c.window.0 && steps % 5 == 0 {
                t.push(sim.time());
                y.push(if c.angular {
                    o.bit_speed - st.speed
                } else {
                    o.bit_rop - st.rop
                });
            }
        }
        if c.pass_average {
            // The pass, a whole number of samples (every fifth step of 1e-4 s: 375 at 80 rpm).
            let pass = 2.0 * std::f64::consts::PI / (p.bit.blades as f64 * rpm(c.speed_rpm));
            let width = (pass / (t[1] - t[0])).round() as usize;
            assert!((width as f64 * (t[1] - t[0]) - pass).abs() < 1e-6 * pass);
            let sums: Vec<f64> = y
                .windows(width)
                .map(|w| w.iter().sum::<f64>() / width as f64)
                .collect();
            t = t[width - 1..].to_vec();
            y = sums;
        }
        let (rate, freq) = envelope(&t, &y);
        println!(
            "{} D_ta {} {:.0} kN {} rpm: predicted {:.4} 1/s {:.4} Hz ({}), simulated {rate:.4} 1/s {freq:.4} Hz",
            pt.configuration.unwrap().label(), c.d_ta, c.hookload * 1e-3, c.speed_rpm,
            root.growth_rate(), root.frequency(), root.mode.label()
        );
        assert_eq!(rate > 0.0, root.growth_rate() > 0.0, "growth or decay");
        if root == pt.rightmost.unwrap() {
            assert_eq!(rate < 0.0, pt.stable().unwrap(), "verdict");
        }
        assert!(
            (rate - root.growth_rate()).abs() < 0.03 * root.growth_rate().abs(),
            "rate {rate} vs {root:?}"
        );
        assert!(
            (freq - root.frequency()).abs() < 0.01 * root.frequency(),
            "frequency {freq} vs {root:?}"
        );
    }
}

/// The discretized roots converge spectrally to the polished ones: the error falls by at
/// least a decade per two added Chebyshev intervals until round-off.
#[test]
fn roots_converge_spectrally_as_the_discretization_is_refined() {
    for (d_ta, reg, h, w) in [
        (50.0, false, 420e3, 20.0),
        (50.0, false, 420e3, 80.0),
        (50.0, true, 360e3, 80.0),
    ] {
        let lin = system(&with(d_ta, reg), h, w);
        let exact = rightmost_roots(&lin.system, Discretization::default(), 1).unwrap()[0].value;
        let error = |n: usize| {
            rightmost_roots(&lin.system, Discretization::fixed(n), 8)
                .unwrap()
                .iter()
                .map(|r| (r.value - exact).norm() / exact.norm())
                .fold(f64::INFINITY, f64::min)
        };
        let ns = [8, 12, 16, 20, 24, 32];
        let errors: Vec<f64> = ns.iter().map(|&n| error(n)).collect();
        println!(
            "{} {w} rpm, |lambda| tau = {:.1}: {:?}",
            if reg { "DR" } else { "BM" },
            exact.norm() * lin.system.delay,
            ns.iter()
                .zip(&errors)
                .map(|(n, e)| format!("N={n}: {e:.1e}"))
                .collect::<Vec<_>>()
        );
        assert!(errors[5] < 1e-9, "not converged: {errors:?}");
        // Where not yet at round-off, every step of 4 intervals gains at least 2 decades.
        for k in 0..ns.len() - 1 {
            if errors[k + 1] > 1e-10 && errors[k] < 1e-2 {
                assert!(
                    errors[k + 1] < 1e-2 * errors[k],
                    "slow at N={}: {errors:?}",
                    ns[k + 1]
                );
            }
        }
    }
    // The reduced generator has order 2m + N.
    let lin = system(&with(50.0, false), 420e3, 80.0);
    assert_eq!(generator(&lin.system, 20).unwrap().nrows(), 4 + 20);
}
