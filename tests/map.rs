//! `drillsim map` on a string of the user's own (the 12.25 in BHA of `tests/bha.rs`):
//! each regime where a hand check puts it, the flagged points flagged, and the figures
//! readable (display units on the axes, the legend clear of the data).

use drillsim::scenario::Scenario;
use drillsim_cli::study::map::{run_map, settle_for, Load, Map, Model, Request};
use drillsim_cli::study::regimes::{classify, Regime};
use serde_json::json;

const RPM: f64 = std::f64::consts::PI / 30.0;

fn base() -> Scenario {
    Scenario::parse(
        &json!({"bha": {
            "pipe": {"od": "5 in", "id": "4.276 in", "length": "9843 ft", "weight": "21.9 lbm/ft"},
            "collars_above": [{"od": "8 in", "id": "2.8125 in", "length": "400 ft"}],
            "collars_below": [{"od": "8 in", "id": "2.8125 in", "length": "90 ft"}],
            "bit": {"diameter": "12.25 in", "blades": 5},
            "mud_density": "10 ppg"}})
        .to_string(),
    )
    .unwrap()
}

fn regime(map: &Map, m: usize, i: usize, j: usize) -> Regime {
    classify(&map.at(m, i, j).run.as_ref().expect("the run").summary)
}

#[test]
fn each_regime_falls_where_the_hand_checks_put_it() {
    let base = base();
    let weights = vec![50e3, 110e3, 250e3];
    let speeds: Vec<f64> = [60.0, 120.0, 180.0].iter().map(|r| r * RPM).collect();
    let req = Request {
        load: Load::Wob(weights.clone()),
        speeds: speeds.clone(),
        models: vec![Model::Bm, Model::Dr],
        settle: settle_for(&base),
        linear: true,
    };
    let map = run_map(&base, &req, false, &drillsim::interrupt::NEVER).unwrap();
    let preload = base.params.regulator.f_pre;
    for i in 0..weights.len() {
        for j in 0..speeds.len() {
            let (bm, dr) = (map.at(0, i, j), map.at(1, i, j));
            let at = format!("{:.0} kN, {:.0} rpm", weights[i] * 1e-3, speeds[j] / RPM);
            // Below the flats' contact force n a l sigma (70 kN) the bit does not cut:
            // it rests, turning, and the linear analysis has no drilling state to take.
            let p = &base.params;
            let threshold = f64::from(p.bit.blades) * p.bit.radius * p.bit.wearflat * p.rock.sigma;
            if weights[i] < threshold {
                assert!(
                    bm.linear.as_ref().unwrap().stable().is_none(),
                    "not drilling at {at}"
                );
                for m in 0..2 {
                    assert_eq!(regime(&map, m, i, j), Regime::Steady, "at rest at {at}");
                    let s = &map.at(m, i, j).run.as_ref().unwrap().summary;
                    assert!(s.avg_rop.abs() < 1e-9, "no ROP at {at}: {}", s.avg_rop);
                }
                continue;
            }
            // The linear analysis (an eigen-solver of its own, no time step): a BM started
            // near a stable stationary state stays there; near an unstable one it leaves.
            let stable = bm.linear.as_ref().unwrap().stable().unwrap();
            let r = regime(&map, 0, i, j);
            assert_eq!(
                stable,
                r == Regime::Steady,
                "BM at {at}: linear stable {stable}, simulated {r:?}"
            );
            // Below the tool's preload the spring holds it on its stop: a steady DR is the
            // BM, to round-off.
            if stable && weights[i] < preload {
                let (a, b) = (
                    &bm.run.as_ref().unwrap().summary,
                    &dr.run.as_ref().unwrap().summary,
                );
                assert!(
                    (a.avg_rop / b.avg_rop - 1.0).abs() < 1e-9,
                    "DR = BM at {at}"
                );
            }
            // Above it the tool leaves its stop, and at the default damper the bit rings
            // against the rock and bounces (docs/model.md 9).
            if weights[i] > 1.5 * preload {
                assert_eq!(regime(&map, 1, i, j), Regime::BitBounce, "DR at {at}");
            }
        }
    }
    // Stick-slip in the BM: the heaviest weight at the lowest speed.
    assert_eq!(regime(&map, 0, 2, 0), Regime::StickSlip);
    // The DR/BM ratios of the table are those of the two runs.
    let rows = drillsim_cli::study::map::rows(&map);
    let col = |name: &str| {
        drillsim_cli::study::map::COLUMNS
            .iter()
            .position(|c| c.0 == name)
            .unwrap()
    };
    let row = &rows[2 * speeds.len()]; // BM, 250 kN, 60 rpm
    let ratio: f64 = row[col("rop_ratio")].parse().unwrap();
    let want = map.at(1, 2, 0).run.as_ref().unwrap().summary.avg_rop
        / map.at(0, 2, 0).run.as_ref().unwrap().summary.avg_rop;
    assert_eq!(ratio, want);
}

#[test]
fn off_bottom_and_unsettled_points_are_flagged() {
    let base = base();
    let ws = base.string_weight();
    // A hookload above the string's weight lifts the bit; a stick-slip point averaged over
    // less than its 5.6 s cycle cannot settle.
    let req = Request {
        load: Load::Hookload(vec![ws - 250e3, ws + 50e3]),
        speeds: vec![60.0 * RPM],
        models: vec![Model::Bm],
        settle: (40.0, 2.0, 4.0),
        linear: false,
    };
    let map = run_map(&base, &req, false, &drillsim::interrupt::NEVER).unwrap();
    let rows = drillsim_cli::study::map::rows(&map);
    let col = |name: &str| {
        drillsim_cli::study::map::COLUMNS
            .iter()
            .position(|c| c.0 == name)
            .unwrap()
    };
    let (stick, lifted) = (&rows[0], &rows[1]);
    assert_eq!(lifted[col("regime")], "off bottom");
    assert!(
        lifted[col("warnings")].contains("off bottom"),
        "{:?}",
        lifted[col("warnings")]
    );
    assert_eq!(
        stick[col("settled")],
        "false",
        "{:?}",
        stick[col("warnings")]
    );
    assert!(
        stick[col("warnings")].contains("not settled"),
        "{:?}",
        stick[col("warnings")]
    );
}

#[test]
fn the_command_writes_readable_figures() {
    let dir = std::env::temp_dir().join(format!("drillsim-map-{}", std::process::id()));
    let path = dir.join("bha.json");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        &path,
        json!({"bha": {
            "pipe": {"od": "5 in", "id": "4.276 in", "length": "9843 ft", "weight": "21.9 lbm/ft"},
            "collars_above": [{"od": "8 in", "id": "2.8125 in", "length": "400 ft"}],
            "collars_below": [{"od": "8 in", "id": "2.8125 in", "length": "90 ft"}],
            "bit": {"diameter": "12.25 in", "blades": 5}}})
        .to_string(),
    )
    .unwrap();
    let out = dir.join("map");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_drillsim"))
        .args([
            "map",
            "--scenario",
            path.to_str().unwrap(),
            "--wob",
            "10:40:2 klbf",
        ])
        .args([
            "--rpm",
            "80:160:2",
            "--settle",
            "2:2:4",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let csv = std::fs::read_to_string(out.join("map.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 2 * 2);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("## BM")
            && report.contains("## DR")
            && report.contains("DR/BM average ROP")
    );
    for stem in [
        "regime_bm",
        "regime_dr",
        "linear_bm",
        "ratio_rop",
        "ratio_mse",
    ] {
        let svg = std::fs::read_to_string(out.join(format!("{stem}.svg"))).unwrap();
        assert!(
            svg.contains("weight on bit W_0 (kN)") && svg.contains("top-drive speed (rpm)"),
            "{stem}"
        );
        // The legend lies below the axis' own label, outside the plotting area.
        let y_of = |text: &str| -> f64 {
            // plotters writes `<text x=".." y=".." ...>\ncontent\n</text>`.
            let at = svg
                .find(&format!(">\n{text}\n<"))
                .unwrap_or_else(|| panic!("{stem}: no `{text}`"));
            let tag = &svg[svg[..at].rfind("<text").unwrap()..at];
            let y = tag.split("y=\"").nth(1).unwrap().split('"').next().unwrap();
            y.parse().unwrap()
        };
        let axis = y_of("weight on bit W_0 (kN)");
        let legend = y_of(if stem == "ratio_rop" || stem == "ratio_mse" {
            "linear stability boundary (DR)"
        } else {
            "linear stability boundary"
        });
        assert!(
            legend > axis,
            "{stem}: legend at y {legend}, the axis label at {axis}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_jammed_point_is_classified_and_flagged() {
    // The passive bit does not jam (docs/model.md 3), so a jammed window is made up: a
    // settled point's measures with the jammed fraction of a defect.
    let base = base();
    let req = Request {
        load: Load::Wob(vec![110e3]),
        speeds: vec![120.0 * RPM],
        models: vec![Model::Bm],
        settle: (2.0, 2.0, 4.0),
        linear: false,
    };
    let mut map = run_map(&base, &req, false, &drillsim::interrupt::NEVER).unwrap();
    let settled = map.points[0].run.as_mut().unwrap();
    assert!(settled.warnings.is_empty(), "{:?}", settled.warnings);
    settled.summary.jammed_fraction = 0.02;
    let stats = drillsim::sim::SolverStats {
        steps: 1,
        sweeps: 1,
        capped: 0,
    };
    settled.warnings = drillsim::driver::trust::warnings(&settled.summary, None, stats);
    let rows = drillsim_cli::study::map::rows(&map);
    let col = |name: &str| {
        drillsim_cli::study::map::COLUMNS
            .iter()
            .position(|c| c.0 == name)
            .unwrap()
    };
    assert_eq!(rows[0][col("regime")], "jammed");
    assert!(
        rows[0][col("warnings")].contains("jammed 2.0 %"),
        "{}",
        rows[0][col("warnings")]
    );
    let dir = std::env::temp_dir().join(format!("drillsim-jammed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let figures = drillsim_cli::study::map::figures::draw(&map, &dir).unwrap();
    let report = drillsim_cli::study::map::figures::report(&map, &base, &figures);
    assert!(
        report.contains("- jammed: 1 of 1 points") && report.contains("Flagged (1)"),
        "{report}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn whole_cycle_windows_carry_no_partial_cycle() {
    // The defaults' BM stick-slip at 80 rpm is periodic (3.04 s): over a 20 s window of
    // whole cycles its average ROP is the long run's; over 20 s of time it is off by up
    // to a partial cycle's share.
    use drillsim_cli::study::settle::{settle, settle_whole_cycles};
    // Started as the map starts a point: its stationary state, the top drive 1 % fast.
    let case = drillsim_cli::study::regimes::Case {
        regulator: false,
        hookload: 420e3,
        speed: 80.0 * RPM,
        start: drillsim_cli::study::regimes::Start::Stationary,
        settings: Vec::new(),
    };
    let sc = case.scenario(&Scenario::default()).unwrap();
    let period = 2.0 * std::f64::consts::PI * (sc.params.string.i_a / sc.params.string.c_p).sqrt();
    let long = settle_whole_cycles(&sc, 80.0, 160.0, 160.0, period)
        .unwrap()
        .summary
        .avg_rop;
    let mut worst = (0.0f64, 0.0f64);
    for k in 0..6 {
        let transient = 80.0 + 0.5 * k as f64;
        let cycles = settle_whole_cycles(&sc, transient, 10.0, 10.0, period).unwrap();
        let time = settle(&sc, transient, 10.0, 10.0, f64::INFINITY).unwrap();
        worst.0 = worst.0.max((cycles.summary.avg_rop / long - 1.0).abs());
        worst.1 = worst.1.max((time.summary.avg_rop / long - 1.0).abs());
    }
    eprintln!(
        "worst ROP error over 20 s: whole cycles {:.2e}, time {:.2e}",
        worst.0, worst.1
    );
    // A window's ends fall within the 10 ms stick resolution of a stick.
    assert!(worst.0 < 1e-3 && worst.1 > 10.0 * worst.0, "{worst:?}");
}

#[test]
fn bad_grids_are_refused_naming_the_flag() {
    for (args, expect) in [
        (vec!["--wob", "-5:10:2"], "--wob -5:10:2"),
        (vec!["--wob", "10:20:2 kips"], "kips"),
        (vec!["--wob", "1e4:2e4:2", "--models", "bm,bm"], "--models"),
        (
            vec!["--wob", "1e4:2e4:2", "--rpm", "0:80:2"],
            "--rpm 0:80:2",
        ),
        (
            vec!["--wob", "1e4:2e4:2", "--settle", "1:5:2"],
            "--settle 1:5:2",
        ),
        (vec!["--wob", "1e4:2e7:2"], "buoyed weight"),
        (vec!["--rpm", "40:80:2"], "--wob"),
        (
            vec!["--wob", "1e4:2e4:2", "--set", "string.C_p=-1"],
            "string.C_p",
        ),
    ] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_drillsim"))
            .arg("map")
            .args(&args)
            .args(["--out", "/nonexistent/never-written"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(expect),
            "{args:?}: expected `{expect}` in {err}"
        );
    }
}

#[test]
fn every_map_takes_the_same_grid_syntax() {
    // `drillsim stability` reads `--wob` with a unit and `--rpm` as `drillsim map` does:
    // the same axes as the grid in N, bit for bit.
    let dir = std::env::temp_dir().join(format!("drillsim-grid-{}", std::process::id()));
    let klbf = 4448.2216152605;
    let in_n = format!("{}:{}:2", 20.0 * klbf, 40.0 * klbf);
    let mut tables = Vec::new();
    for (k, wob) in ["20:40:2 klbf", in_n.as_str()].iter().enumerate() {
        let out = dir.join(k.to_string());
        let r = std::process::Command::new(env!("CARGO_BIN_EXE_drillsim"))
            .args(["stability", "--wob", wob, "--rpm", "80:120:2", "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        tables.push(std::fs::read_to_string(out.join("stability.csv")).unwrap());
    }
    assert_eq!(tables[0], tables[1]);
    assert_eq!(tables[0].lines().count(), 1 + 2 * 2 * 2);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_wait_for_a_stick_ends_when_its_limit_falls_between_steps() {
    // A pendulum period whose multiples land a few ulps past a step (I_a = 123.884...):
    // the wait for a stick once spun forever on the step the time cannot pass.
    use drillsim_cli::study::settle::settle_whole_cycles;
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut sc = Scenario::default();
        sc.params.regulator.enabled = false;
        sc.params.string.i_a = 123.88414548459976;
        sc.params.string.d_ta = 350.0;
        let period =
            2.0 * std::f64::consts::PI * (sc.params.string.i_a / sc.params.string.c_p).sqrt();
        let _ = tx.send(settle_whole_cycles(&sc, 2.0, 2.0, 4.0, period).map(|s| s.window));
    });
    let window = rx
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("settles in time");
    assert!(window.unwrap() >= 4.0);
}

#[test]
fn the_helpers_bad_inputs_are_refused_by_name() {
    let base = base();
    let ws = base.string_weight();
    let request = |load: Load, rpm: Vec<f64>, settle: (f64, f64, f64)| Request {
        load,
        speeds: rpm.iter().map(|r| r * RPM).collect(),
        models: vec![Model::Bm],
        settle,
        linear: false,
    };
    let allow = drillsim::limits::Allow::cli(false);
    for (req, field) in [
        (
            request(Load::Hookload(vec![-1e9, 1e9]), vec![60.0], (2.0, 2.0, 4.0)),
            "hookload",
        ),
        (
            request(Load::Wob(vec![1e5]), vec![1e300], (2.0, 2.0, 4.0)),
            "rpm",
        ),
        (
            request(Load::Wob(vec![1e5]), vec![60.0], (1e-300, 1e-300, 1e-300)),
            "settle",
        ),
        (
            request(Load::Wob(vec![1e5]), vec![60.0], (f64::INFINITY, 2.0, 4.0)),
            "settle",
        ),
    ] {
        let e = req.check(&base, allow).unwrap_err().to_string();
        assert!(e.contains(field), "{field}: {e}");
    }
    // A hookload above the string's weight is a point off bottom, not an error.
    request(Load::Hookload(vec![ws + 1e4]), vec![60.0], (2.0, 2.0, 4.0))
        .check(&base, allow)
        .unwrap();
}
