//! An independent reference implementation ("oracle") of DrillSim's benchmark model (BM:
//! the regulator locked, a vertical well, homogeneous rock) with its bit-rock law, written
//! from docs/model.md 1, 2, 3, 6, 7, 9 and 11 alone, to check the product against.
//!
//! Its own choices where the text leaves room: the regenerative surface is kept exactly
//! (piecewise linear, every sweep a segment: `surface`), the envelope and its secant are
//! computed exactly over it, the step's set-valued rows are solved by enumerating their
//! active sets (`solve`), and the body row's secant is iterated to the travel it implies.
#![allow(dead_code)]

pub mod law;
pub mod measures;
pub mod solve;
pub mod stationary;
pub mod surface;
mod travel;

use law::Law;
use measures::{StepRecord, Window};
use solve::{Mode, Rows};
use stationary::{stationary, Stationary};
use surface::Surface;

/// The energy ledger of docs/model.md 7: every mechanism's work as force times the step's
/// displacement `h (v + v') / 2`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Ledger {
    pub topdrive: f64,
    pub gravity: f64,
    pub damping: f64,
    pub cutting: f64,
    pub contact: f64,
    pub cutting_returned: f64,
    pub contact_returned: f64,
    pub stored_initial: f64,
    pub stored: f64,
}

impl Ledger {
    pub fn input(&self) -> f64 {
        self.topdrive + self.gravity
    }
    pub fn residual(&self) -> f64 {
        self.input()
            - self.damping
            - self.cutting
            - self.contact
            - (self.stored - self.stored_initial)
    }
}

/// The bit's forces of the last step (or of the stationary state): the cutters' axial force
/// (cutting and bearing), the flats' contact, the body's; the cutting torque, the flats'
/// friction torque, the body's torque (its friction less its normal's); the depth of cut.
#[derive(Clone, Copy, Debug, Default)]
pub struct BitForces {
    pub wob_cutting: f64,
    pub wob_contact: f64,
    pub wob_body: f64,
    pub tob_cutting: f64,
    pub tob_friction: f64,
    pub tob_body: f64,
    pub depth_of_cut: f64,
}

/// Counters of the solve, for the report.
#[derive(Clone, Copy, Debug, Default)]
pub struct Counters {
    pub steps: u64,
    pub rest_steps: u64,
    pub body_steps: u64,
    /// Steps whose body secant had not settled after the iterations.
    pub secant_unsettled: u64,
    /// Steps checked for uniqueness, and those with more than one distinct solution.
    pub checked: u64,
    pub ambiguous: u64,
    /// Ambiguous steps other than a bit at the limit that may rest on its body or creep.
    pub ambiguous_off_limit: u64,
}

pub struct Oracle {
    pub law: Law,
    /// The hookload as a piecewise-linear table, held outside; the top-drive speed constant.
    hookload: Vec<(f64, f64)>,
    omega: f64,
    phi_td0: f64,
    pub t: f64,
    pub ub: f64,
    pub phi: f64,
    /// The blade's angle in its sector, advanced by the sweeps' own increments.
    psi: f64,
    pub vu: f64,
    pub vw: f64,
    pub surface: Surface,
    warm: Option<Mode>,
    pub forces: BitForces,
    pub ledger: Ledger,
    pub windows: Vec<Window>,
    pub counters: Counters,
    /// Check every step's solution for uniqueness (slow).
    pub check_unique: bool,
    /// The law of docs/model.md 2 and 6: the whole contact row along the rock's normal at
    /// the limit (the default); false for the variant where only the body's share turns.
    pub turn_flats_at_limit: bool,
    pub stationary: Stationary,
}

impl Oracle {
    /// On the stationary state of the initial inputs, with its helical surface.
    pub fn new(p: &drillsim::Params, hookload: Vec<(f64, f64)>, omega: f64) -> Self {
        let law = Law::new(p);
        let st = stationary(&law, at(&hookload, 0.0), omega, false);
        let mut o = Oracle {
            law,
            hookload,
            omega,
            phi_td0: st.twist,
            t: 0.0,
            ub: 0.0,
            phi: 0.0,
            psi: 0.0,
            vu: st.rop,
            vw: omega,
            surface: Surface::helix(law.period, 0.0, st.forces.depth_of_cut),
            warm: None,
            forces: st.forces,
            ledger: Ledger::default(),
            windows: Vec::new(),
            counters: Counters::default(),
            check_unique: false,
            turn_flats_at_limit: true,
            stationary: st,
        };
        o.ledger.stored_initial = o.stored();
        o.ledger.stored = o.ledger.stored_initial;
        o
    }

    fn phi_td(&self, t: f64) -> f64 {
        self.phi_td0 + self.omega * t
    }

    fn stored(&self) -> f64 {
        let twist = self.phi_td(self.t) - self.phi;
        0.5 * self.law.mass * self.vu * self.vu
            + 0.5 * self.law.inertia * self.vw * self.vw
            + 0.5 * self.law.c_p * twist * twist
    }

    pub fn run_to(&mut self, t_end: f64) {
        while self.t < t_end - 0.5 * self.law.step {
            self.step();
        }
    }

    /// One Moreau-Jean midpoint step (docs/model.md 7).
    pub fn step(&mut self) -> StepRecord {
        let law = self.law;
        let h = law.step;
        let period = law.period;
        // 1. To the midpoint; the rock there.
        let tm = self.t + 0.5 * h;
        let ubm = self.ub + 0.5 * h * self.vu;
        let phim = self.phi + 0.5 * h * self.vw;
        let psim = wrap(self.psi + 0.5 * h * self.vw, period);
        let d = ubm - self.surface.ahead(psim);
        let (e0, _) = self.surface.envelope(psim, law.ramp);
        let gap = law.d_max - (ubm - e0);
        let on = d >= 0.0;
        let dc = if on { d.min(law.d_max) } else { 0.0 };
        // 2. The smooth forces at the midpoint, the free velocity.
        let hook = at(&self.hookload, tm);
        let twist_m = self.phi_td(tm) - phim;
        let fu = law.weight - hook - law.d_a * self.vu;
        let fw = law.c_p * twist_m - law.d_t * self.vw;
        let mut rows = Rows {
            a: law.mass / h,
            b: law.inertia / h,
            vu: self.vu + h * fu / law.mass,
            vw: self.vw + h * fw / law.inertia,
            k: law.k,
            tc: law.tc_per_d * dc,
            wc: law.wc_per_d * dc,
            wf: if on { law.wf_bar } else { 0.0 },
            beta: law.beta,
            s: -law.ramp,
            gq: gap / h,
            sc: 0.0,
        };
        // 3. The rows, with the body's secant over the travel the solution implies.
        let mut sol = self.solve_rows(&mut rows, psim);
        if self.turn_flats_at_limit && sol.nb > 0.0 {
            // The variant: at the limit the flats' and cutters' bearing also act along the
            // rock's normal (the whole contact row turned).
            rows.sc = rows.s;
            sol = self.solve_rows(&mut rows, psim);
            rows.sc = rows.s;
        }
        // 4. To the end.
        let (u1, w1) = (sol.u, sol.w);
        assert!(
            [u1, w1, sol.lc, sol.n, sol.nb, sol.tf, rows.s]
                .iter()
                .all(|x| x.is_finite()),
            "a step that is not finite at t = {}: {rows:?} {sol:?}",
            self.t
        );
        let ub1 = ubm + 0.5 * h * u1;
        let phi1 = phim + 0.5 * h * w1;
        let dpsi = 0.5 * h * self.vw + 0.5 * h * w1;
        // 5. The sweep cuts the rock.
        if dpsi > 0.0 {
            self.surface.sweep(self.psi, self.ub, dpsi, ub1);
        }
        let mut psi1 = self.psi + dpsi;
        if psi1 >= period {
            psi1 -= period;
        } else if psi1 < 0.0 {
            psi1 += period;
        }
        // The ledger and the forces.
        let du = 0.5 * h * (self.vu + u1);
        let dw = 0.5 * h * (self.vw + w1);
        let (cutting, contact) = self.book(&rows, &sol, d, (du, dw), hook, twist_m);
        let record = StepRecord {
            mid_time: tm,
            dt: h,
            drilled: ub1 - self.ub,
            tc: sol.lc,
            tf: self.forces.tob_friction,
            tbody: self.forces.tob_body,
            bit_work: cutting + contact,
            cutting_work: cutting,
            stuck: w1 == 0.0,
            off_bottom: !on,
            depth_of_cut: d,
        };
        self.t += h;
        self.ub = ub1;
        self.phi = phi1;
        self.psi = psi1;
        self.vu = u1;
        self.vw = w1;
        self.ledger.stored = self.stored();
        for w in &mut self.windows {
            w.add(&record);
        }
        self.counters.steps += 1;
        record
    }

    /// Books the step's work (force times its displacement `(du, dw)`) and forms the bit's
    /// forces; returns the cutters' and the other bit forces' work.
    fn book(
        &mut self,
        rows: &Rows,
        sol: &solve::Solution,
        d: f64,
        (du, dw): (f64, f64),
        hook: f64,
        twist_m: f64,
    ) -> (f64, f64) {
        let law = self.law;
        // The friction on the flats' and the body's loads, in proportion (split only at rest).
        let flats = (sol.n + law.k * sol.lc - rows.wc).max(0.0);
        let load = flats + sol.nb;
        let (tf_flats, tf_body) = if load > 0.0 {
            (sol.tf * flats / load, sol.tf * sol.nb / load)
        } else {
            (0.0, 0.0)
        };
        let cutting = sol.lc * (law.k * du + dw);
        let contact = sol.n * (du - rows.sc * dw)
            + tf_flats * dw
            + sol.nb * (du - rows.s * dw)
            + tf_body * dw;
        let ledger = &mut self.ledger;
        ledger.topdrive += law.c_p * twist_m * self.omega * law.step;
        ledger.gravity += (law.weight - hook) * du;
        ledger.damping += law.d_a * self.vu * du + law.d_t * self.vw * dw;
        ledger.cutting += cutting;
        ledger.contact += contact;
        ledger.cutting_returned += cutting.min(0.0);
        ledger.contact_returned += contact.min(0.0);
        // The cutters bear what their cutting leaves of W_c; the flats carry the rest.
        let bearing = sol.n.min((rows.wc - law.k * sol.lc).max(0.0));
        self.forces = BitForces {
            wob_cutting: law.k * sol.lc + bearing,
            wob_contact: sol.n - bearing,
            wob_body: sol.nb,
            tob_cutting: sol.lc,
            tob_friction: tf_flats,
            tob_body: tf_body - rows.s * sol.nb - rows.sc * sol.n,
            depth_of_cut: d,
        };
        (cutting, contact)
    }

    /// Solves the rows with the body's slope over the travel they imply (`travel`).
    fn solve_rows(&mut self, rows: &mut Rows, psim: f64) -> solve::Solution {
        let (sol, settled) =
            travel::solve(&self.surface, &self.law, rows, psim, self.vw, self.warm);
        self.counters.secant_unsettled += !settled as u64;
        if self.check_unique {
            self.check_uniqueness(rows, &sol);
        }
        self.warm = sol.mode.or(self.warm);
        self.counters.rest_steps += sol.mode.is_none() as u64;
        self.counters.body_steps += (sol.nb > 0.0) as u64;
        sol
    }

    /// Counts the steps whose rows have a second solution with other velocities, and those
    /// of them that are not at the depth-of-cut limit.
    fn check_uniqueness(&mut self, rows: &Rows, sol: &solve::Solution) {
        self.counters.checked += 1;
        let all = solve::all_solutions(rows);
        let other = |o: &&solve::Solution| {
            (o.u - sol.u).abs() > 1e-9 * (1e-3 + sol.u.abs())
                || (o.w - sol.w).abs() > 1e-9 * (1e-2 + sol.w.abs())
        };
        if all.iter().any(|o| other(&o)) {
            self.counters.ambiguous += 1;
            let at_limit = (rows.gq * self.law.step).abs() <= 1e-12
                && all.iter().any(|o| o.nb > 0.0)
                && all.iter().any(|o| o.w == 0.0);
            if !at_limit {
                self.counters.ambiguous_off_limit += 1;
            }
        }
    }
}

/// A piecewise-linear table at `t`, held outside.
pub fn at(table: &[(f64, f64)], t: f64) -> f64 {
    let i = table.partition_point(|p| p.0 <= t);
    if i == 0 {
        table[0].1
    } else if i == table.len() {
        table[i - 1].1
    } else {
        let (a, b) = (table[i - 1], table[i]);
        a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)
    }
}

fn wrap(x: f64, period: f64) -> f64 {
    if x >= period {
        x - period
    } else if x < 0.0 {
        x + period
    } else {
        x
    }
}
