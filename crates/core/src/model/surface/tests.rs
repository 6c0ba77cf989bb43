//! The surface's own tests: exact helices, the floor's bound, and the fast sweep and reach
//! checked bit for bit against the plain per-node reference.

use super::*;
const SECTOR: f64 = std::f64::consts::FRAC_PI_2;

#[test]
fn a_stationary_helix_reads_its_depth_of_cut_exactly_anywhere() {
    for phi in [0.0, 0.3, 1.234_567, 7.0, -2.5] {
        let s = Surface::stationary(1000, SECTOR, phi, 0.7, 2e-3);
        assert!((0.7 - s.rock_ahead(phi) - 2e-3).abs() < 1e-15, "at {phi}");
    }
}

#[test]
fn sweeping_a_linear_motion_keeps_the_helix_exact() {
    // Blade and depth linear in time: d stays V * sector / Omega at every read.
    let (omega, v) = (8.0, 0.01);
    let d = v * SECTOR / omega;
    let mut s = Surface::stationary(777, SECTOR, 0.0, 0.0, d);
    let h = 1.3e-4;
    for k in 0..20_000 {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        s.sweep(omega * t0, v * t0, omega * t1, v * t1);
        let tm = t1 + 0.5 * h;
        let got = v * tm - s.rock_ahead(omega * tm);
        assert!(
            (got - d).abs() < 1e-12 * d.max(1.0),
            "step {k}: {got} vs {d}"
        );
    }
}

#[test]
fn the_slope_ahead_is_the_derivative_of_the_rock_ahead() {
    let mut s = Surface::stationary(512, SECTOR, 0.3, 0.0, 2e-3);
    // A stationary helix deepens ahead at d per sector.
    assert!((s.slope_ahead(0.3) - 2e-3 / SECTOR).abs() < 1e-12);
    // An irregular cut, then central differences inside one cell.
    s.sweep(0.3, 0.0, 1.1, 4e-3);
    s.sweep(1.1, 4e-3, 2.0, -1e-3);
    for phi in [2.05, 2.6, 3.3] {
        let cell = SECTOR / 512.0;
        let x = (phi / cell).floor() * cell + 0.5 * cell;
        let e = 1e-3 * cell;
        let fd = (s.rock_ahead(x + e) - s.rock_ahead(x - e)) / (2.0 * e);
        assert!(
            (s.slope_ahead(x) - fd).abs() < 1e-9 * fd.abs().max(1.0),
            "{phi}"
        );
    }
}

#[test]
fn backward_rotation_and_lift_off_cut_nothing() {
    let mut s = Surface::stationary(64, SECTOR, 0.0, 0.0, 1e-3);
    let before = s.clone();
    s.sweep(0.5, 0.0, 0.1, 0.0); // backward
    assert_eq!(s, before);
    s.sweep(0.0, -0.01, 0.5, -0.01); // forward, but above the rock
    assert_eq!(s.depth, before.depth);
}

/// The least depth held, `front_uncut` included (what [`Surface::floor`] must bound).
fn least(s: &Surface) -> f64 {
    s.depth.iter().fold(s.front_uncut, |m, &x| m.min(x))
}

#[test]
fn the_floor_bounds_every_depth_and_follows_the_rock_down() {
    // Forward and backward, cutting and lifting, on a deterministic pseudo-random walk.
    let mut s = Surface::stationary(97, SECTOR, 0.0, 0.0, 1e-3);
    assert_eq!(s.floor(), least(&s));
    let (mut phi, mut u, mut seed) = (0.0f64, 0.0f64, 12345u64);
    let mut random = || uniform(&mut seed);
    for _ in 0..20_000 {
        let (phi1, u1) = (phi + 0.02 * (random() - 0.2), u + 2e-4 * (random() - 0.3));
        s.sweep(phi, u, phi1, u1);
        (phi, u) = (phi1, u1);
        assert!(s.floor() <= least(&s), "{} > {}", s.floor(), least(&s));
    }
    // The walk drilled down tens of millimetres; the floor came along, within a few
    // passes' depth of the least rock.
    assert!(u > 0.5 && s.floor() > least(&s) - 0.05, "{u} {}", s.floor());
}

#[test]
fn the_floor_stays_a_bound_when_a_step_turns_more_than_a_sector() {
    // A long step at a high speed can turn the blade past a whole sector: such sweeps
    // among ordinary ones, cutting deeper and shallower at random, forward and back.
    let mut s = Surface::stationary(97, SECTOR, 0.0, 0.0, 1e-3);
    let (mut phi, mut u, mut seed) = (0.0f64, 0.0f64, 987654321u64);
    let mut random = || uniform(&mut seed);
    let mut long_sweeps = 0;
    for _ in 0..20_000 {
        let turn = if random() < 0.1 {
            long_sweeps += 1;
            SECTOR * (1.0 + 2.0 * random())
        } else {
            SECTOR * (0.3 * random() - 0.05)
        };
        let (phi1, u1) = (phi + turn, u + 3e-3 * (random() - 0.4));
        s.sweep(phi, u, phi1, u1);
        (phi, u) = (phi1, u1);
        assert!(s.floor() <= least(&s), "{} > {}", s.floor(), least(&s));
    }
    // It still follows the rock down.
    assert!(
        long_sweeps > 1000 && s.floor() > least(&s) - 0.05,
        "{}",
        s.floor()
    );
}

#[test]
fn on_a_helix_the_floor_stays_within_one_pass_of_the_rock_ahead() {
    // Each pass's bound is the least depth it left: the rock ahead of the blade is one pass
    // old, so between two pass ends the rock read ahead sinks at most one pass's cut `d`
    // (and a cell's share of it, the pass ending on a node) below the floor; a bound from
    // the depths before the cuts lags a second pass, 1-2 d.
    let (omega, v, cells) = (8.0, 0.01, 777);
    let d = v * SECTOR / omega;
    let mut s = Surface::stationary(cells, SECTOR, 0.0, 0.0, d);
    let h = 1.3e-4;
    let mut widest: f64 = 0.0;
    for k in 0..20_000 {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        s.sweep(omega * t0, v * t0, omega * t1, v * t1);
        let tm = t1 + 0.5 * h;
        let gap = s.rock_ahead(omega * tm) - s.floor();
        let one_pass = d * (1.0 + 2.0 / cells as f64);
        assert!(gap >= 0.0 && gap <= one_pass, "step {k}: {gap} vs {d}");
        widest = widest.max(gap);
    }
    // And the bound is that close, not closer: it follows the rock pass by pass.
    assert!(widest > 0.9 * d, "{widest} vs {d}");
}

#[test]
fn a_restored_surface_has_no_floor_until_refreshed() {
    let s = Surface::stationary(64, SECTOR, 0.3, 0.1, 1e-3);
    let json = serde_json::to_string(&s).unwrap();
    let mut back: Surface = serde_json::from_str(&json).unwrap();
    assert_eq!(back, s);
    assert_eq!(back.floor(), f64::NEG_INFINITY);
    back.refresh_floor();
    assert_eq!(back.floor(), least(&s));
}

#[test]
fn the_node_mask_is_the_euclidean_remainder() {
    for cells in [16usize, 17, 4096, 4097] {
        let s = Surface::stationary(cells, SECTOR, 0.0, 0.0, 0.0);
        for m in [-1_000_003i64, -4097, -4096, -1, 0, 1, 4095, 4096, 9_999_999] {
            assert_eq!(s.node(m), m.rem_euclid(cells as i64) as usize);
        }
    }
    for x in [-2.5, -2.0, -0.0, 0.0, 0.3, 7.0, 1e15 + 0.5, -1e15 - 0.5] {
        assert_eq!(floor_index(x), x.floor() as i64, "{x}");
    }
}

#[test]
fn a_blade_turning_many_sectors_in_one_sweep_leaves_its_last_pass() {
    let mut s = Surface::stationary(16, SECTOR, 0.0, 0.0, 0.0);
    s.sweep(0.0, 0.0, 10.0 * SECTOR, 1.0);
    // Every node was last crossed during the final sector: depths above 0.9.
    assert!(
        s.depth.iter().all(|&x| x > 0.9 && x <= 1.0),
        "{:?}",
        s.depth
    );
}

/// A deterministic pseudo-random number in `[0, 1)`.
fn uniform(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

/// The first field (a node, or the bookkeeping) whose bits differ between two surfaces.
fn first_difference(a: &Surface, b: &Surface) -> Option<String> {
    let node = (0..a.depth.len()).find(|&j| a.depth[j].to_bits() != b.depth[j].to_bits());
    if let Some(j) = node {
        return Some(format!("node {j}: {:e} vs {:e}", a.depth[j], b.depth[j]));
    }
    let fields = [
        ("front_node", a.front_node as u64, b.front_node as u64),
        (
            "front_uncut",
            a.front_uncut.to_bits(),
            b.front_uncut.to_bits(),
        ),
        ("pass_end", a.pass_end as u64, b.pass_end as u64),
    ];
    if let Some((name, x, y)) = fields.into_iter().find(|(_, x, y)| x != y) {
        return Some(format!("{name}: {x:#x} vs {y:#x}"));
    }
    // The floor and the pass's least by value: of a `+0`/`-0` tie `f64::min` may return
    // either (LLVM's `minnum`), in the reference too, and they only enter comparisons.
    let values = [
        ("floor", a.floor, b.floor),
        ("pass_least", a.pass_least, b.pass_least),
    ];
    let (name, x, y) = values.into_iter().find(|(_, x, y)| x != y)?;
    Some(format!("{name}: {x:e} vs {y:e}"))
}

/// The fast sweep and reach against the per-node reference on random motions: forward and
/// backward, cutting and lifting, steps of a fraction of a cell to several sectors, at
/// node counts with and without a mask, from a restored surface and with exact `+0`/`-0`
/// depths to tie. Every node, `front_uncut`, the floor, every reach answer and the rock and
/// its slope read ahead: same bits.
#[test]
fn the_sweep_and_the_reach_equal_the_per_node_reference_bit_for_bit() {
    let mut seed = 2026u64;
    let (mut negative_floor, mut positive_floor, mut reaches) = (0, 0, 0);
    for (cells, blades) in [(4096, 4), (16, 1), (17, 3), (97, 5), (777, 4), (1024, 6)] {
        let sector = 2.0 * std::f64::consts::PI / blades as f64;
        let cell = sector / cells as f64;
        for run in 0..6 {
            let phi_start = (uniform(&mut seed) - 0.5) * 200.0;
            // Half the runs start below zero: the floor stays negative a while (the in-order least).
            let ties = run % 3 == 1;
            let u_start = if ties {
                -0.05
            } else if run % 2 == 0 {
                -2.0
            } else {
                0.0
            };
            let mut fast = Surface::stationary(cells, sector, phi_start, u_start, 1e-3);
            if ties {
                // Rock at or below zero, a third of it exact zeros of either sign, and a blade
                // wandering above it: the least is a zero, and which one the order decides.
                for node in fast.depth.iter_mut() {
                    let r = uniform(&mut seed);
                    *node = match (r * 6.0) as u32 {
                        0 => 0.0,
                        1 => -0.0,
                        _ => 1e-3 * r,
                    };
                }
                fast.front_uncut = -0.0;
                fast.refresh_floor();
            }
            if run % 3 == 2 {
                // Restored: no floor and no pass begun.
                fast = serde_json::from_str(&serde_json::to_string(&fast).unwrap()).unwrap();
            }
            let mut slow = fast.clone();
            let (mut phi, mut u) = (phi_start, u_start);
            for step in 0..3000 {
                let span = match step % 7 {
                    0 => 0.3 * cell,
                    1 => 3.0 * cell,
                    2 => 40.0 * cell,
                    3 => 0.9 * sector,
                    4 => 2.5 * sector,
                    _ => 10.0 * cell,
                };
                let phi1 = phi + span * (uniform(&mut seed) - 0.15);
                let bias = if ties { 0.5 } else { 0.25 };
                let u1 = u + 2e-4 * (uniform(&mut seed) - bias) * (span / cell).clamp(1.0, 50.0);
                if fast.floor > 0.0 {
                    positive_floor += 1;
                } else {
                    negative_floor += 1;
                }
                fast.sweep(phi, u, phi1, u1);
                reference::sweep(&mut slow, phi, u, phi1, u1);
                if let Some(difference) = first_difference(&fast, &slow) {
                    panic!("{cells} cells, run {run}, step {step}: {difference}");
                }
                (phi, u) = (phi1, u1);
                if step % 97 == 0 {
                    // Now and then the next sweep starts elsewhere (a restored state, say).
                    phi += cell * (uniform(&mut seed) - 0.5);
                }
                let least = fast.depth.iter().fold(fast.front_uncut, |m, &x| m.min(x));
                assert!(
                    fast.floor <= least,
                    "floor {} above the least depth {least}",
                    fast.floor
                );
                if step % 10 == 0 {
                    let at = phi + (uniform(&mut seed) - 0.7) * 30.0 * cell;
                    let travel = (span * uniform(&mut seed)).min(40.0 * cell) + cell / 512.0;
                    let ramp = [0.01, 0.05, 0.2][step % 3];
                    let a = fast.body_reach(at, travel, ramp);
                    let (slope, rise) = reference::body_reach(&slow, at, travel, ramp);
                    let level = reference::body_rock(&slow, at, ramp);
                    let near = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-12 * scale;
                    // A secant over the shortest offset in the reach carries the depths'
                    // round-off over that offset.
                    let first = ((at / cell).floor() + 1.0) * cell - at;
                    let shortest = first.min(travel).max(1e-300);
                    // (and the offsets' round-off, from the angle's magnitude, times the ramp)
                    let depth = 1.0 + level.abs() + ramp * at.abs();
                    assert!(
                        near(a.level, level, depth)
                            && near(a.rise, rise, depth)
                            && (a.slope - slope).abs() <= 16.0 * depth * f64::EPSILON / shortest
                            && a.slope >= -ramp - 16.0 * depth * f64::EPSILON / shortest,
                        "{cells} cells, run {run}, step {step}: reach {travel} at {at}: \
                         {a:?} vs {level} {slope} {rise}"
                    );
                    reaches += 1;
                }
                let at = phi + (uniform(&mut seed) - 0.5) * 4.0 * cell;
                assert_eq!(
                    fast.rock_ahead(at).to_bits(),
                    reference::rock_ahead(&slow, at).to_bits()
                );
                assert_eq!(
                    fast.slope_ahead(at).to_bits(),
                    reference::slope_ahead(&slow, at).to_bits()
                );
            }
        }
    }
    // Rock below and above zero, and many reaches.
    assert!(
        negative_floor > 10_000 && positive_floor > 10_000,
        "{negative_floor} {positive_floor}"
    );
    assert!(reaches > 5_000, "{reaches}");
}
