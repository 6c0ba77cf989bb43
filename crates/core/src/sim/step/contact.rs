//! Phase 3 of the step: all set-valued impulses together on velocity level (`docs/model.md`
//! 7): the rows' sets (the bit's in `sim/bit_rows.rs`, the regulator's stops, the
//! stabilizers' discs), the warm start, the solve (direct where it applies, else the prox
//! solve), and the exact touches of a solved step (held rows, a bit at rest). At the
//! depth-of-cut limit the contact row becomes the bit body's unilateral contact with its
//! turned column (`sim/body_contact.rs`), re-solved at most a few times until its reach
//! covers the solved travel.

use super::free_motion::FreeMotion;
use super::midpoint::Midpoint;
use crate::model::coordinates::{dot, Coords};
use crate::model::string::*;
use crate::model::Params;
use crate::sim::bit_rows::{bit_row_sets, split_at_rest, Held};
use crate::sim::body_contact::{body_contact, BodyContact};
use crate::sim::body_contact::{BODY_CONTACT_ATTEMPTS, BODY_CONTACT_SLACK};
use crate::sim::build::Derived;
use crate::sim::rows::RowGeometry;
use crate::sim::SimState;
use crate::solver::{RowSet, SolveReport};
use nalgebra::SMatrix;
use std::borrow::Cow;

/// The solved impulses of one step and the velocity they give.
#[derive(Debug, Clone, Copy)]
pub(super) struct Solved {
    /// The bit body's contact at the depth-of-cut limit, if it acted.
    pub(super) body: Option<BodyContact>,
    /// The bit is torsionally stuck (its angle held by the solve).
    pub(super) stuck: bool,
    /// Impulses, N s (the cutting row's, N m s).
    pub(super) lambda: [f64; N_CONTACTS],
    /// The solver's report.
    pub(super) report: SolveReport,
    /// Velocity at the end of the step.
    pub(super) v_end: Coords,
}

impl Solved {
    /// Slope `S'` of the body contact's row (0 without it), m/rad.
    #[inline]
    pub(super) fn body_slope(&self) -> f64 {
        self.body.map_or(0.0, |b| b.slope)
    }
}

/// The admissible sets of every row for a step of length `h` (with the bit body's contact
/// at the limit if `body`).
fn row_sets(d: &Derived, p: &Params, mid: &Midpoint, body: bool, h: f64) -> [RowSet; N_CONTACTS] {
    let mut sets = [RowSet::Inactive; N_CONTACTS];
    bit_row_sets(&mid.law, body, h, &mut sets);
    if !d.model.locked {
        let c = mid.z_mid[CONTRACTION];
        let unilateral = RowSet::Interval {
            lo: 0.0,
            hi: f64::INFINITY,
        };
        if c <= 0.0 {
            sets[ROW_STOP_OPEN] = unilateral;
        }
        if c >= p.regulator.stroke {
            sets[ROW_STOP_CLOSED] = unilateral;
        }
    }
    for (row, bound) in [
        (ROW_STAB_UPPER, d.friction_upper),
        (ROW_STAB_LOWER, d.friction_lower),
    ] {
        if bound > 0.0 {
            sets[row] = RowSet::Disc { radius: h * bound };
            sets[row + 1] = RowSet::DiscSecond;
        }
    }
    sets
}

/// The last step's impulses scaled to a step of length `h`: the solver's warm start.
fn warm_start(s: &SimState, h: f64) -> [f64; N_CONTACTS] {
    let mut lambda = s.impulses;
    if s.last_step > 0.0 && s.last_step != h {
        // After a tiny (e.g. subnormal) step the scale overflows: start cold instead.
        let scale = h / s.last_step;
        if scale.is_finite() && scale <= 1e12 {
            lambda.iter_mut().for_each(|l| *l *= scale);
        } else {
            lambda = [0.0; N_CONTACTS];
        }
    }
    lambda
}

/// The rows' geometry for the rock under the bit: the model's, with the cutting row's
/// column turned to this rock's cutting direction where that is not the one it was built for
/// (layered rock).
fn geometry<'a>(d: &'a Derived, mid: &Midpoint) -> Cow<'a, RowGeometry> {
    let ratio = mid.law.cut_ratio;
    if ratio == d.cut_ratio || mid.law.tob_cutting_bound == 0.0 {
        return Cow::Borrowed(&d.rows);
    }
    let mut g = d.rows.clone();
    g.set_column(&d.model, ROW_CUT, cut_column(ratio));
    Cow::Owned(g)
}

/// The cutting row's column for the cutting direction `ratio` (`W_c / T_c`).
pub(in crate::sim) fn cut_column(ratio: f64) -> Coords {
    let mut c = Coords::zeros();
    c[BIT_AXIAL] = -ratio;
    c[BIT_ANGLE] = -1.0;
    c
}

/// The velocity the free motion reaches with the bit drilling on its bounds (cutting, the
/// flats' contact and their friction): the predicted motion that decides whether the body
/// may touch.
fn predicted_velocity(g: &RowGeometry, mid: &Midpoint, v_free: &Coords, h: f64) -> Coords {
    let law = &mid.law;
    let mut lambda = [0.0; N_CONTACTS];
    if !law.off_bottom {
        lambda[ROW_CUT] = h * law.tob_cutting_bound;
        lambda[ROW_CONTACT] = h * law.wob_contact_bound;
        lambda[ROW_FRICTION] = law.beta * lambda[ROW_CONTACT];
    }
    v_free + g.mass_inv_w * SMatrix::<f64, N_CONTACTS, 1>::from(lambda)
}

/// Whether the solved velocity `v_end` would carry the next midpoint's body depth past the
/// limit (the floor bounds the rock's rise first; only past that the envelope is read).
fn past_limit(
    d: &Derived,
    p: &Params,
    s: &SimState,
    mid: &Midpoint,
    v_end: &Coords,
    h: f64,
) -> bool {
    let allowed = p.bit.doc_limit * (1.0 + BODY_CONTACT_SLACK);
    let next = mid.z_mid[BIT_AXIAL] + h * v_end[BIT_AXIAL];
    next - s.surface.floor() > allowed
        && next
            - s.surface
                .body_rock(mid.z_mid[BIT_ANGLE] + h * v_end[BIT_ANGLE], d.body_ramp)
            > allowed
}

/// Solves the step's impulses.
pub(super) fn solve(
    d: &Derived,
    p: &Params,
    s: &SimState,
    mid: &Midpoint,
    free: &FreeMotion,
    h: f64,
) -> Solved {
    let m = &d.model;
    let v_free = free.v_free;
    let rock_geometry = geometry(d, mid);
    let v_pred = predicted_velocity(&rock_geometry, mid, &v_free, h);
    // The body cannot touch where even the surface's floor (the least depth it holds) is
    // beyond the limit's reach with the predicted motion.
    let far = mid.z_mid[BIT_AXIAL] - s.surface.floor() + h * v_pred[BIT_AXIAL] < p.bit.doc_limit;
    let mut reach = h * v_pred[BIT_ANGLE];
    let mut forced = false;
    let direct = d.direct_solve && d.friction_upper == 0.0 && d.friction_lower == 0.0;
    let mut attempts = 0;
    loop {
        let body = if far && !forced {
            None
        } else {
            body_contact(
                &s.surface,
                p.bit.doc_limit,
                d.body_ramp,
                mid.z_mid[BIT_AXIAL],
                mid.z_mid[BIT_ANGLE],
                v_pred[BIT_AXIAL],
                reach,
                h,
                forced,
            )
        };
        let geometry = match body {
            Some(b) => {
                let mut g = rock_geometry.clone().into_owned();
                let mut column = Coords::zeros();
                (column[BIT_AXIAL], column[BIT_ANGLE]) = (-1.0, b.slope);
                g.set_column(m, ROW_CONTACT, column);
                Cow::Owned(g)
            }
            None => Cow::Borrowed(rock_geometry.as_ref()),
        };
        let sets = row_sets(d, p, mid, body.is_some(), h);
        let mut b = geometry.rates(&v_free);
        let closing = body.map_or(0.0, |b| b.closing_rate);
        b[ROW_CONTACT] += closing;
        let mut lambda = warm_start(s, h);
        let solver = &geometry.solver;
        let tolerance = p.solver.tolerance;
        let max_sweeps = p.solver.max_iterations as u32;
        let mut report = direct
            .then(|| {
                solver.solve_direct(&b, &sets, &mut lambda, tolerance, &geometry.rates(&mid.v))
            })
            .flatten()
            .unwrap_or_else(|| solver.solve(&b, &sets, &mut lambda, tolerance, max_sweeps));
        if !report.converged {
            // A warm start can sit in a corner Gauss-Seidel crawls out of (measured: a bit
            // coming to rest at 45 degrees, its stabilizers just off their rims, 200 sweeps
            // unconverged where a cold start needs 16); once more from rest.
            let mut cold = [0.0; N_CONTACTS];
            let again = solver.solve(&b, &sets, &mut cold, tolerance, max_sweeps);
            if again.converged {
                lambda = cold;
            }
            report = SolveReport {
                sweeps: report.sweeps + again.sweeps,
                converged: again.converged,
            };
        }
        let mut v_end = v_free + geometry.mass_inv_w * SMatrix::<f64, N_CONTACTS, 1>::from(lambda);
        // Held rows hold their relative velocity at exactly zero (the law's equality
        // branch); only a converged solve has identified them.
        let slope = body.map_or(0.0, |b| b.slope);
        let mut stuck = false;
        if report.converged {
            let rest = solver.rest_test(&lambda, tolerance);
            let at_rest = |row: usize| {
                let rate = dot(&geometry.w.column(row), &v_end);
                rest(
                    row,
                    if row == ROW_CONTACT {
                        rate + closing
                    } else {
                        rate
                    },
                )
            };
            stuck = Held::of(&sets, &lambda, at_rest).hold(&mut v_end, &mid.law, slope, closing);
            if lambda[ROW_STOP_OPEN] > 0.0 || lambda[ROW_STOP_CLOSED] > 0.0 {
                v_end[CONTRACTION] = 0.0;
            }
            if v_end[BIT_AXIAL] == 0.0 && v_end[BIT_ANGLE] == 0.0 {
                split_at_rest(&sets, &mut lambda, &mid.law, slope);
            }
        }
        attempts += 1;
        if attempts < BODY_CONTACT_ATTEMPTS && past_limit(d, p, s, mid, &v_end, h) {
            forced = true;
            reach = reach.max(h * v_end[BIT_ANGLE]);
            continue;
        }
        return Solved {
            body,
            stuck,
            lambda,
            report,
            v_end,
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::step::free_motion::FreeMotion;
    use crate::sim::step::midpoint::Midpoint;
    use crate::sim::Simulation;
    use crate::InputSignal;

    /// A bit at rest with its friction at the static bound has solutions with the friction
    /// inside its bound (held) and on it (turning at a round-off's speed), and which one a
    /// solve lands on depends on where it starts. Whether the bit is stuck must not: here
    /// every step of 10 s of the BM's stick-slip at 45 degrees (paper 001's Fig. 9 at
    /// 370 kN, the case where two solver paths first parted) is solved from its warm start,
    /// from rest, and from the warm start shifted along the bit rows' null vector: where
    /// they find the same motion, they must agree on the stuck flag. (The impulses need
    /// not: with the bit at rest, its rows and the stabilizers on the same body are
    /// statically indeterminate, `docs/model.md` 16.) Without the reading of a row at rest
    /// on its bound as held, 368 solves parted (the bit at 1e-15 rad/s); without the retry
    /// from rest of an unconverged solve, 32 (the warm start capped at 200 sweeps).
    #[test]
    fn whether_the_bit_is_stuck_does_not_depend_on_the_solvers_start() {
        let mut p = crate::model::Params::default();
        p.regulator.enabled = false;
        p.well.inclination = 45f64.to_radians();
        let hookload = InputSignal::constant(370e3);
        let speed = InputSignal::constant(80.0 * std::f64::consts::PI / 30.0);
        let h = p.solver.step;
        let mut sim = Simulation::new(p, hookload, speed).unwrap();
        sim.advance_to(45.0).unwrap();
        let (mut stuck_steps, mut distinct, mut parted) = (0, 0, Vec::new());
        let steps = (10.0 / h) as usize;
        for _ in 0..steps {
            let (d, p) = (&sim.derived, &sim.params);
            let mut hints = sim.input_hints;
            let mid = Midpoint::with_hints(d, &sim.state, &mut hints, h);
            let free = FreeMotion::lumped(&d.model, &mid, h);
            let warm = solve(d, p, &sim.state, &mid, &free, h);
            let ratio = mid.law.cut_ratio;
            let mut starts = [sim.state.clone(), sim.state.clone()];
            starts[0].impulses = [0.0; N_CONTACTS];
            let shift = 0.25 * starts[1].impulses[ROW_CUT];
            starts[1].impulses[ROW_CUT] -= shift;
            starts[1].impulses[ROW_CONTACT] += ratio * shift;
            starts[1].impulses[ROW_FRICTION] += shift;
            stuck_steps += usize::from(warm.stuck);
            for start in &starts {
                let other = solve(d, p, start, &mid, &free, h);
                let moved = (other.v_end - warm.v_end).amax();
                if moved > 1e-9 {
                    // Another solution: at the threshold of slip a stuck bit and one just
                    // slipping can both satisfy every law exactly.
                    distinct += 1;
                } else if other.stuck != warm.stuck {
                    parted.push((sim.time(), warm.report, other.report, warm.v_end));
                }
            }
            sim.step_by(h).unwrap();
        }
        assert!(
            stuck_steps > 1000,
            "the run sticks: {stuck_steps} stuck steps"
        );
        assert!(
            distinct * 1000 < steps,
            "{distinct} distinct solutions in {steps} steps"
        );
        assert!(
            parted.is_empty(),
            "{} solves of the same motion parted on the stuck flag; the first: {:?}",
            parted.len(),
            parted.first()
        );
    }
}
