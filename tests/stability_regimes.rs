//! The regime classifier and the regime maps against `docs/model.md` 9's statements about the
//! defaults, and the maps' files.

mod common;

use common::rpm;
use drillsim::scenario::Scenario;
use drillsim_cli::study::regimes::{classify, Case, Regime, Start};

fn regime(d_ta: f64, regulator: bool, speed_rpm: f64, start: Start) -> Regime {
    regime_at(d_ta, regulator, 420e3, speed_rpm, start)
}

fn regime_at(d_ta: f64, regulator: bool, hookload: f64, speed_rpm: f64, start: Start) -> Regime {
    let mut base = Scenario::default();
    base.params.string.d_ta = d_ta;
    let c = Case {
        regulator,
        hookload,
        speed: rpm(speed_rpm),
        start,
        settings: Vec::new(),
    };
    let sc = c.scenario(&base).unwrap();
    let s = drillsim_cli::study::settle::settle(&sc, 20.0, 40.0, 80.0, f64::INFINITY).unwrap();
    println!("D_ta {d_ta} {} {speed_rpm} rpm {start:?}: {:?} stick {:.3} off {:.3} severity {:.3} ROP {:.1} m/h",
        if regulator { "DR" } else { "BM" }, classify(&s.summary), s.summary.stick_fraction,
        s.summary.off_bottom_fraction, s.summary.severity, s.summary.avg_rop * 3600.0);
    classify(&s.summary)
}

/// `docs/model.md` 9: the BM at 60-80 rpm sticks and slips without bit bounce; with
/// `D_ta = 350` it rides an axial limit cycle below 113 rpm without stick or lift-off,
/// and is steady above.
#[test]
fn the_classifier_reproduces_the_default_regimes() {
    assert_eq!(
        regime(50.0, false, 70.0, Start::Stationary),
        Regime::StickSlip
    );
    assert_eq!(
        regime(350.0, false, 80.0, Start::Stationary),
        Regime::Oscillating
    );
    assert_eq!(
        regime(350.0, false, 150.0, Start::Stationary),
        Regime::Steady
    );
}

/// `docs/model.md` 9: near the torsional boundary a limit cycle coexists with a linearly
/// stable state. At 460 kN and 160 rpm the BM's stationary state is linearly stable and a
/// 1 % disturbance dies out, but a start from rest ends on a limit cycle.
#[test]
fn a_limit_cycle_coexists_with_a_linearly_stable_state() {
    use drillsim::stability::{map::analyse, Discretization};
    let p = common::params(false);
    let linear = analyse(&p, 460e3, rpm(160.0), Discretization::default()).unwrap();
    assert_eq!(linear.stable(), Some(true), "{linear:?}");
    assert_eq!(
        regime_at(50.0, false, 460e3, 160.0, Start::Stationary),
        Regime::Steady
    );
    assert_ne!(
        regime_at(50.0, false, 460e3, 160.0, Start::FromRest),
        Regime::Steady
    );
}
