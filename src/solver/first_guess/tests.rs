//! Tests of the first guess (`first_guess`): bit for bit the general direct solve it
//! stands for, on random problems in its layout.

use super::*;
use nalgebra::SMatrix;

/// A deterministic pseudo-random stream in [0, 1).
struct Stream(u64);
impl Stream {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The shortcut against the general direct solve it stands for, on random problems in
/// its layout (rows anywhere among eight, bounds that coincide, unbounded stops, all
/// three previous rates' signs): wherever it holds, the same impulses bit for bit; and
/// it holds on most of them.
#[test]
fn the_first_guess_is_the_enumerated_solve_bit_for_bit() {
    let mut rnd = Stream(11);
    let (mut held, mut total) = (0, 0);
    for case in 0..20_000 {
        let a = SMatrix::<f64, 8, 8>::from_fn(|_, _| rnd.next() - 0.5);
        let g = a * a.transpose() + SMatrix::<f64, 8, 8>::identity() * (0.05 + rnd.next());
        let solver = ProxSolver::new(g);
        let b = [0; 8].map(|_| 4.0 * (rnd.next() - 0.5));
        let rows = match case % 4 {
            0 => vec![0, 1],
            1 => vec![0, 1, 2],
            2 => vec![0, 1, 3],
            _ => vec![2, 5, 7],
        };
        let mut sets = [RowSet::Inactive; 8];
        sets[rows[0]] = RowSet::Interval {
            lo: 0.0,
            hi: if case % 9 == 0 { 0.0 } else { 2.0 * rnd.next() },
        };
        sets[rows[1]] = RowSet::Coupled {
            normal: rows[0],
            beta: 0.5 * rnd.next(),
            lo_offset: 0.0,
            hi_offset: if case % 5 == 0 { 0.0 } else { rnd.next() },
        };
        if let Some(&row) = rows.get(2) {
            sets[row] = RowSet::Interval {
                lo: 0.0,
                hi: if case % 3 == 0 {
                    rnd.next()
                } else {
                    f64::INFINITY
                },
            };
        }
        let mut rates = [0; 8].map(|_| match (rnd.next() * 3.0) as u32 {
            0 => -1.0,
            1 => 0.0,
            _ => 1.0,
        });
        let tol = 1e-13f64.max(POLISH_TOLERANCE);
        if case % 2 == 0 {
            // As a step's rates mostly are: pointing to the side each row ends on.
            let mut x = [0.0; 8];
            if solver
                .solve_enumerated(&b, &sets, &mut x, tol, &rates)
                .is_some()
            {
                for &r in &rows {
                    let (lo, hi) = sets[r].bounds(&x).unwrap();
                    rates[r] = if x[r] == hi {
                        -1.0
                    } else if x[r] == lo {
                        1.0
                    } else {
                        0.0
                    };
                }
            }
        }
        let mut enumerated = [f64::NAN; 8];
        let general = solver.solve_enumerated(&b, &sets, &mut enumerated, tol, &rates);
        let mut shortcut = [f64::NAN; 8];
        total += 1;
        if solver.solve_first_guess(&b, &sets, &mut shortcut, tol, &rates) {
            held += 1;
            assert!(general.is_some(), "case {case}");
            assert_eq!(
                shortcut.map(f64::to_bits),
                enumerated.map(f64::to_bits),
                "case {case}: {shortcut:?} vs {enumerated:?}"
            );
            // And through the public entry, from the caller's own live rows.
            let k = rows.len();
            let (lo, hi): (Vec<f64>, Vec<f64>) = rows
                .iter()
                .map(|&r| match sets[r] {
                    RowSet::Interval { lo, hi } => (lo, hi),
                    RowSet::Coupled {
                        lo_offset,
                        hi_offset,
                        ..
                    } => (lo_offset, hi_offset),
                    _ => unreachable!(),
                })
                .unzip();
            let RowSet::Coupled { beta, .. } = sets[rows[1]] else {
                unreachable!()
            };
            let mut direct = [f64::NAN; 8];
            let holds = if k == 2 {
                let rows = [rows[0], rows[1]];
                Layout::new(
                    &solver,
                    rows,
                    [lo[0], lo[1]],
                    [hi[0], hi[1]],
                    beta,
                    rows.map(|r| b[r]),
                )
                .solve_first_guess(&mut direct, 1e-13, &rows.map(|r| rates[r]))
            } else {
                let rows = [rows[0], rows[1], rows[2]];
                Layout::new(
                    &solver,
                    rows,
                    [lo[0], lo[1], lo[2]],
                    [hi[0], hi[1], hi[2]],
                    beta,
                    rows.map(|r| b[r]),
                )
                .solve_first_guess(&mut direct, 1e-13, &rows.map(|r| rates[r]))
            };
            assert!(holds, "case {case}");
            assert_eq!(direct.map(f64::to_bits), enumerated.map(f64::to_bits));
        } else {
            assert!(
                shortcut.iter().all(|x| x.is_nan()),
                "case {case}: lambda touched"
            );
        }
    }
    // Half the rates point to the solution's sides, the rest are random.
    eprintln!("first guess held on {held} of {total}");
    assert!(held > total * 4 / 10, "{held} of {total}");
}
