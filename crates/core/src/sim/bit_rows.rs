//! The bit's three set-valued rows for one step (`docs/model.md` 3 and 11), what their
//! impulses mean as forces, and the two exact touches a solved step gets: the held rows'
//! velocities set to exact zeros, and the one split of a bit at rest.
//!
//! - **Cutting** (`ROW_CUT`, torque units): Detournay's force `(W_c, T_c)` acts along its own
//!   direction `(W_c / T_c, 1)` on `(U_b, Phi_b)`, on the interval `[0, h Tbar_c]` against the
//!   cutters' advance into their face `gamma = Phi_b' + (W_c / T_c) U_b'`: all of it while
//!   `gamma > 0`, none while the cutters leave the face (`gamma < 0`), anything between at
//!   `gamma = 0`. Its power `T_c gamma` is never negative.
//! - **Contact** (`ROW_CONTACT`, on `-U_b'`): what the bit bears on the rock axially beyond
//!   the cutting force: first the cutters' own bearing, up to the axial capacity the cutting
//!   leaves (`W_c - (W_c / T_c) Lambda_cut`, so a bit at rest under its weight stays at rest
//!   on its cutters), then the wear flats up to `Wbar_f`; at the depth-of-cut limit the bit
//!   body takes any rest (`[0, +inf)`, its column turned to the rock's normal).
//! - **Friction** (`ROW_FRICTION`, on `-Phi_b'`): Coulomb friction `|T_f| <= beta N` on the
//!   load `N` the flats and the body carry: the contact beyond the cutters' full axial share,
//!   `N = max(0, Lambda_contact + (W_c / T_c) Lambda_cut - h W_c)`.
//!
//! While the bit cuts forward (`U_b' >= 0`, `gamma > 0`) this is the earlier law exactly
//! (`W = W_c + W_f`, `T = T_c + beta W_f`); it differs where the cutters leave the rock.

use crate::model::bit_rock::BitRockLaw;
use crate::model::coordinates::Coords;
use crate::model::string::*;
use crate::solver::{Load, RowSet};

/// The bit's rows' sets for a step of length `h` with the law `law`, at the depth-of-cut
/// limit (`body`: the contact unbounded above) or not.
pub(super) fn bit_row_sets(law: &BitRockLaw, body: bool, h: f64, sets: &mut [RowSet; N_CONTACTS]) {
    let cut = h * law.tob_cutting_bound;
    let ratio = law.cut_ratio;
    let share = cutters_share(law, h);
    let flats = h * law.wob_contact_bound;
    sets[ROW_CUT] = if cut > 0.0 {
        RowSet::Interval { lo: 0.0, hi: cut }
    } else {
        RowSet::Inactive
    };
    let on_rock = body || !law.off_bottom;
    sets[ROW_CONTACT] = match (on_rock, body) {
        (false, _) => RowSet::Inactive,
        (true, true) => RowSet::Interval {
            lo: 0.0,
            hi: f64::INFINITY,
        },
        (true, false) if cut > 0.0 => RowSet::Coupled {
            load: Load::of(ROW_CUT),
            lo: 0.0,
            lo_slope: 0.0,
            hi: flats + share,
            hi_slope: -ratio,
        },
        (true, false) => RowSet::Interval { lo: 0.0, hi: flats },
    };
    sets[ROW_FRICTION] = if on_rock && law.beta > 0.0 {
        RowSet::Coupled {
            load: friction_load(law, h),
            lo: 0.0,
            lo_slope: -law.beta,
            hi: 0.0,
            hi_slope: law.beta,
        }
    } else {
        RowSet::Inactive
    };
}

/// The cutters' full axial share over a step, `h W_c`, formed as the cutting row's axial
/// part at its bound (`ratio h Tbar_c`): where the cutting row is on its bound, the loads
/// below then cancel it exactly, not to a round-off.
fn cutters_share(law: &BitRockLaw, h: f64) -> f64 {
    law.cut_ratio * (h * law.tob_cutting_bound)
}

/// The friction's normal load: the contact beyond the cutters' full axial share.
fn friction_load(law: &BitRockLaw, h: f64) -> Load {
    Load {
        rows: [ROW_CONTACT, ROW_CUT],
        weights: [1.0, law.cut_ratio],
        offset: -cutters_share(law, h),
    }
}

/// The bit's forces over a step, from its rows' impulses: what the outputs, the measures and
/// the ledger report. Axial forces push the bit up, torques resist forward turning.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct BitForces {
    /// The cutters' axial force (cutting, and their bearing while they do not cut), N.
    pub(crate) wob_cutting: f64,
    /// Of it, the cutters' bearing (the contact row's first share), N.
    pub(crate) bearing: f64,
    /// The wear flats' contact force, N.
    pub(crate) wob_contact: f64,
    /// The bit body's contact force at the depth-of-cut limit, N.
    pub(crate) wob_body: f64,
    /// The cutting torque, N m.
    pub(crate) tob_cutting: f64,
    /// The wear flats' friction torque, N m.
    pub(crate) tob_friction: f64,
    /// The body's torque: its friction and its normal force's torque on the rock's slope, N m.
    pub(crate) tob_body: f64,
}

impl BitForces {
    /// Weight on bit, N.
    pub(crate) fn wob(&self) -> f64 {
        self.wob_cutting + self.wob_contact + self.wob_body
    }
    /// Torque on bit, N m.
    pub(crate) fn tob(&self) -> f64 {
        self.tob_cutting + self.tob_friction + self.tob_body
    }
    /// The torque that does not cut (friction of the flats and the body's torque), N m.
    pub(crate) fn tob_not_cutting(&self) -> f64 {
        self.tob_friction + self.tob_body
    }

    /// The forces of the impulses `lambda` of a step of length `h` with the law `law`, with
    /// the bit body's contact at the limit (`body`: the slope of its column) or without it,
    /// the bit's axial velocity at the step's end `rop`.
    pub(crate) fn of(
        lambda: &[f64; N_CONTACTS],
        law: &BitRockLaw,
        body: Option<f64>,
        rop: f64,
        h: f64,
    ) -> Self {
        let (cut, contact, friction) = (lambda[ROW_CUT], lambda[ROW_CONTACT], lambda[ROW_FRICTION]);
        let cut_axial = law.cut_ratio * cut;
        // The contact's shares, in order: the cutters' bearing, the flats, the body. Only
        // the body's contact takes more than the flats' bound (below the limit any excess
        // is the round-off of the bound's sum, and stays with the flats); a bit that rises
        // lifts its flats off the rock it cut, and the body alone rides on the rock ahead.
        let bearing = contact.min((cutters_share(law, h) - cut_axial).max(0.0));
        let load = contact - bearing;
        let (flats, on_body, slope) = match body {
            Some(slope) => {
                let flats = if rop < 0.0 {
                    0.0
                } else {
                    load.min(h * law.wob_contact_bound)
                };
                (flats, load - flats, slope)
            }
            None => (load, 0.0, 0.0),
        };
        let body_friction = if load > 0.0 {
            friction * (on_body / load)
        } else {
            0.0
        };
        BitForces {
            wob_cutting: (cut_axial + bearing) / h,
            bearing: bearing / h,
            wob_contact: flats / h,
            wob_body: on_body / h,
            tob_cutting: cut / h,
            tob_friction: (friction - body_friction) / h,
            tob_body: (body_friction - slope * contact) / h,
        }
    }
}

/// The cutting row's work over the displacement `dz` (its force times `dz`, J): what the
/// cutting dissipates, `>= 0` for a passive law.
pub(crate) fn cutting_work(
    lambda: &[f64; N_CONTACTS],
    law: &BitRockLaw,
    dz: &Coords,
    h: f64,
) -> f64 {
    lambda[ROW_CUT] / h * (law.cut_ratio * dz[BIT_AXIAL] + dz[BIT_ANGLE])
}

/// Which of the bit's rows a converged solve holds: strictly inside their sets, or on a bound
/// but at rest to the solve's tolerance (`at_rest(row)`, from the row's relative velocity
/// at the solution, [`crate::solver::ProxSolver::rest_test`]). The second reading matters
/// where the bit is at rest with its friction at the static bound: solutions with the
/// friction inside (the bit held, exactly still) and on the bound (turning at 1e-15 rad/s)
/// then both meet the tolerance, and which one the solve lands on must not decide whether
/// the bit is stuck (`docs/model.md` 7).
#[derive(Debug, Clone, Copy)]
pub(super) struct Held {
    pub(super) cut: bool,
    pub(super) contact: bool,
    pub(super) friction: bool,
}

impl Held {
    pub(super) fn of(
        sets: &[RowSet; N_CONTACTS],
        lambda: &[f64; N_CONTACTS],
        at_rest: impl Fn(usize) -> bool,
    ) -> Held {
        let held = |row: usize| {
            sets[row].bounds(lambda).is_some_and(|(lo, hi)| {
                let l = lambda[row];
                (l > lo && l < hi) || (l >= lo && l <= hi && at_rest(row))
            })
        };
        Held {
            cut: held(ROW_CUT),
            contact: held(ROW_CONTACT),
            friction: held(ROW_FRICTION),
        }
    }

    /// Sets the bit's velocities in `v` that held rows fix to their exact values (the solve
    /// leaves round-off there, which would turn a stuck bit's angle): friction held, the bit
    /// does not turn; contact held, it follows the rock (`U_b' = S' Phi_b' + closing`); cutting
    /// held with neither, it moves along its cutting face (`gamma = 0`). Returns whether the
    /// bit is torsionally stuck (`Phi_b'` held at zero).
    pub(super) fn hold(&self, v: &mut Coords, law: &BitRockLaw, slope: f64, closing: f64) -> bool {
        if self.friction {
            v[BIT_ANGLE] = 0.0;
        }
        if self.contact {
            if self.cut && !self.friction {
                // Both: U' = S' Phi' + c and ratio U' + Phi' = 0.
                let phi = -law.cut_ratio * closing / (1.0 + law.cut_ratio * slope);
                v[BIT_ANGLE] = phi;
            }
            v[BIT_AXIAL] = slope * v[BIT_ANGLE] + closing;
        } else if self.cut && !self.friction {
            v[BIT_ANGLE] = -law.cut_ratio * v[BIT_AXIAL];
        }
        self.friction || (self.cut && self.contact && v[BIT_ANGLE] == 0.0)
    }
}

/// The split of a bit at rest (`U_b' = Phi_b' = 0` exactly, the three rows live): the
/// statics are then indeterminate (three rows on two velocities), and any impulses that
/// keep the bit's generalized force and satisfy the sets are a solution. The step takes the
/// one that loads the cutting row least: the flats' friction first, as the earlier law
/// reported a stuck torque. The shift is along the null vector of the three columns
/// `(1, -ratio, -(1 + slope ratio))` on (cut, contact, friction), which leaves the friction's
/// load and the contact's bound unchanged.
pub(super) fn split_at_rest(
    sets: &[RowSet; N_CONTACTS],
    lambda: &mut [f64; N_CONTACTS],
    law: &BitRockLaw,
    slope: f64,
) {
    let live = |r: usize| !matches!(sets[r], RowSet::Inactive);
    if !(live(ROW_CUT) && live(ROW_CONTACT) && live(ROW_FRICTION)) {
        return;
    }
    let ratio = law.cut_ratio;
    let n = [1.0, -ratio, -(1.0 + slope * ratio)];
    let rows = [ROW_CUT, ROW_CONTACT, ROW_FRICTION];
    // The feasible shifts t: every row within its bounds at lambda + t n (the bounds move
    // with the cutting row's impulse only for the contact row, whose sum with the cutting's
    // axial part the shift keeps: its upper bound holds for every t).
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for (&r, &nr) in rows.iter().zip(&n) {
        let (b_lo, b_hi) = match (r, sets[r].bounds(lambda)) {
            (ROW_CONTACT, Some((b_lo, _))) => (b_lo, f64::INFINITY),
            (_, Some(b)) => b,
            _ => return,
        };
        if nr > 0.0 {
            lo = lo.max((b_lo - lambda[r]) / nr);
            hi = hi.min((b_hi - lambda[r]) / nr);
        } else if nr < 0.0 {
            lo = lo.max((b_hi - lambda[r]) / nr);
            hi = hi.min((b_lo - lambda[r]) / nr);
        }
    }
    if !(lo < 0.0 && lo <= hi) {
        return;
    }
    for (&r, &nr) in rows.iter().zip(&n) {
        lambda[r] += lo * nr;
    }
    // Where the shift ended on a bound, on it exactly (round-off aside).
    lambda[ROW_CUT] = lambda[ROW_CUT].max(0.0);
    if let Some((b_lo, b_hi)) = sets[ROW_FRICTION].bounds(lambda) {
        lambda[ROW_FRICTION] = lambda[ROW_FRICTION].clamp(b_lo, b_hi);
    }
}
