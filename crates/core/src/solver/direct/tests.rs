use super::*;
use crate::solver::sets::Load;
use nalgebra::SMatrix;

/// The law checked on its own terms, from the sets' bounds at `x`: `gamma = b + G x`; a
/// row strictly inside does not move, a row on its lower bound does not approach, on its
/// upper bound does not separate; and every impulse lies within its bounds.
fn complementarity_error<const N: usize>(
    g: &SMatrix<f64, N, N>,
    b: &[f64; N],
    sets: &[RowSet; N],
    x: &[f64; N],
) -> f64 {
    let scale = x.iter().chain(b).fold(1e-300f64, |m, v| m.max(v.abs()));
    let mut worst: f64 = 0.0;
    for i in 0..N {
        let gamma = b[i] + (0..N).map(|j| g[(i, j)] * x[j]).sum::<f64>();
        let Some((lo, hi)) = sets[i].bounds(x) else {
            worst = worst.max(x[i].abs());
            continue;
        };
        worst = worst.max((lo - x[i]).max(x[i] - hi).max(0.0));
        let near = 1e-9 * scale;
        if x[i] > lo + near && x[i] < hi - near {
            worst = worst.max(gamma.abs());
        } else if (x[i] - lo).abs() <= near && lo != hi {
            worst = worst.max(-gamma);
        } else if lo != hi {
            worst = worst.max(gamma);
        }
    }
    worst / scale
}

/// A deterministic pseudo-random stream in [0, 1).
fn stream(seed: u64) -> impl FnMut() -> f64 {
    let mut rng = fastrand::Rng::with_seed(seed);
    move || rng.f64()
}

#[test]
fn agrees_with_the_prox_solve_and_satisfies_the_laws_on_random_problems() {
    let mut rnd = stream(7);
    let (mut solved, mut stuck_rows, mut compared, mut floored) = (0, 0, 0, 0);
    for case in 0..4000 {
        // A symmetric positive definite G with strong coupling, as the DR's mass matrix gives.
        let a = SMatrix::<f64, 5, 5>::from_fn(|_, _| rnd() - 0.5);
        let g = a * a.transpose() + SMatrix::<f64, 5, 5>::identity() * (0.05 + rnd());
        let b = [0; 5].map(|_| 4.0 * (rnd() - 0.5));
        // The bit's rows: cutting [0, T], contact with the cutters' remaining share
        // [0, F + W - w T_cut], friction on what the contact carries beyond the cutters'
        // share; a stop, and a fifth row live or not.
        let (t, w) = (if case % 9 == 0 { 0.0 } else { rnd() }, 0.5 + rnd());
        let flats = if case % 7 == 0 { 0.0 } else { 2.0 * rnd() };
        let beta = 0.5 * rnd();
        let sets = [
            RowSet::Interval { lo: 0.0, hi: t },
            RowSet::Coupled {
                load: Load::of(0),
                lo: 0.0,
                lo_slope: 0.0,
                hi: flats + w * t,
                hi_slope: -w,
            },
            RowSet::Coupled {
                load: Load {
                    rows: [1, 0],
                    weights: [1.0, w],
                    offset: -w * t,
                },
                lo: 0.0,
                lo_slope: -beta,
                hi: 0.0,
                hi_slope: beta,
            },
            RowSet::Interval {
                lo: 0.0,
                hi: f64::INFINITY,
            },
            if case % 2 == 0 {
                RowSet::Inactive
            } else {
                RowSet::Interval {
                    lo: -rnd(),
                    hi: rnd(),
                }
            },
        ];
        let rates = [0; 5].map(|_| match (rnd() * 3.0) as u32 {
            0 => -1.0,
            1 => 0.0,
            _ => 1.0,
        });
        let solver = ProxSolver::new(g);
        let mut direct = [0.0; 5];
        let Some(report) = solver.solve_direct(&b, &sets, &mut direct, 1e-13, &rates) else {
            continue;
        };
        assert!(report.converged);
        solved += 1;
        let err = complementarity_error(&g, &b, &sets, &direct);
        assert!(
            err < 1e-10,
            "case {case}: {direct:?} violates the law by {err:e}"
        );
        let mut prox = [0.0; 5];
        let rep = solver.solve(&b, &sets, &mut prox, 1e-15, 100_000);
        if rep.converged && complementarity_error(&g, &b, &sets, &prox) < 1e-10 {
            compared += 1;
            // G is positive definite: the velocities, hence the impulses, are unique.
            let size = direct.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for i in 0..5 {
                assert!(
                    (direct[i] - prox[i]).abs() < 1e-8 * size,
                    "case {case}: direct {direct:?} vs prox {prox:?}"
                );
            }
        }
        let (lo, hi) = sets[2].bounds(&direct).unwrap();
        stuck_rows += (direct[2] > lo && direct[2] < hi) as u32;
        floored += (lo == 0.0 && hi == 0.0) as u32;
    }
    // Nearly every problem has an active set that verifies, sticking and floored ones
    // included. The prox solve, converged to its own tight tolerance, is the independent
    // check.
    eprintln!(
        "{solved} solved directly, {compared} compared, {stuck_rows} sticking, {floored} floored"
    );
    assert!(
        solved > 3900 && compared > 3000 && stuck_rows > 50 && floored > 300,
        "{solved} {compared} {stuck_rows} {floored}"
    );
}

#[test]
fn a_dependent_stuck_set_is_skipped_for_a_determinate_one() {
    // Three rows on two velocities: G = W^T W has rank 2. The all-free set is singular;
    // the solve still finds a set that satisfies every law.
    let w = SMatrix::<f64, 2, 3>::new(2.0, 1.0, 0.0, 1.0, 0.0, 1.0);
    let g = w.transpose() * w;
    let solver = ProxSolver::new(g);
    let sets = [
        RowSet::Interval { lo: 0.0, hi: 1.0 },
        RowSet::Interval { lo: 0.0, hi: 2.0 },
        RowSet::Interval { lo: -0.5, hi: 0.5 },
    ];
    // A small push held by all three rows.
    let v_free = nalgebra::Vector2::new(-0.3, -0.2);
    let b: [f64; 3] = (w.transpose() * v_free).into();
    let mut x = [0.0; 3];
    let report = solver
        .solve_direct(&b, &sets, &mut x, 1e-13, &[0.0; 3])
        .unwrap();
    assert!(report.converged);
    let v = v_free + w * nalgebra::Vector3::from(x);
    assert!(v.norm() < 1e-14, "held: {v}");
    assert!(complementarity_error(&g, &b, &sets, &x) < 1e-12);
}

#[test]
fn declines_discs_and_too_many_rows() {
    let solver = ProxSolver::new(SMatrix::<f64, 7, 7>::identity());
    let interval = RowSet::Interval { lo: 0.0, hi: 1.0 };
    let mut x = [0.0; 7];
    let mut disc = [RowSet::Inactive; 7];
    disc[0] = interval;
    disc[1] = RowSet::Disc { radius: 1.0 };
    disc[2] = RowSet::DiscSecond;
    assert!(solver
        .solve_direct(&[-1.0; 7], &disc, &mut x, 1e-13, &[0.0; 7])
        .is_none());
    assert!(solver
        .solve_direct(&[-1.0; 7], &[interval; 7], &mut x, 1e-13, &[0.0; 7])
        .is_none());
    assert_eq!(x, [0.0; 7]);
}
