//! The oracle's solve of one step's set-valued rows on the benchmark model's two velocities
//! `(u, w) = (U_b', Phi_b')` at the step's end (docs/model.md 2, 3, 7, 11), by enumerating
//! their active sets exactly: no iteration, no tolerance but the sign checks'.
//!
//! Forces (unknowns `x = [lc, n, nb, tf]`), acting on `(U_b, Phi_b)`:
//! - cutting `lc` in `[0, tc]` along `-(k, 1)`, full while `gamma = w + k u > 0`, none while
//!   `gamma < 0`;
//! - contact `n` in `[0, wc + wf - k lc]` along `(-1, 0)`, full while `u > 0`, none while
//!   `u < 0`;
//! - the body `nb >= 0` along `(-1, s)`, complementary to the gap rate
//!   `q = gap / h - u + s w >= 0`;
//! - friction `tf` in `[-beta L, beta L]` along `(0, -1)`, `L = max(0, n + k lc - wc) + nb`,
//!   at the bound of `w`'s sign.
//!
//! With `a = m / h`, `b = I / h`: `u = vu - (k lc + n + nb) / a`, `w = vw - (lc - s nb + tf) / b`.
//! At rest (`u = w = 0`) the rows are indeterminate; the spec's split is taken: the body
//! carries only what the cutters and flats cannot, and the cutting is loaded least.

#[derive(Clone, Copy, Debug)]
pub struct Rows {
    pub a: f64,
    pub b: f64,
    /// The free velocities `v + h M^-1 f`.
    pub vu: f64,
    pub vw: f64,
    /// `W_c / Tbar_c`.
    pub k: f64,
    /// The cutting bound `Tbar_c`, the cutters' axial force `W_c`, the flats' `Wbar_f`.
    pub tc: f64,
    pub wc: f64,
    pub wf: f64,
    pub beta: f64,
    /// The body row's slope `E'` and the midpoint gap over the step, `g / h`.
    pub s: f64,
    pub gq: f64,
    /// The contact row's torque per unit force: 0 as the spec's section 6 has it; `s` for
    /// the variant that turns the whole contact row along the rock's normal at the limit.
    pub sc: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Lo,
    Hi,
    Free,
}

/// One active set: each row at its lower bound, its upper bound, or free (its velocity
/// zero); the body on or off; for a free contact row, whether the flats carry load.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mode {
    cut: Side,
    con: Side,
    body: bool,
    fri: Side,
    loaded: bool,
}

#[derive(Clone, Copy, Debug)]
pub struct Solution {
    pub u: f64,
    pub w: f64,
    pub lc: f64,
    pub n: f64,
    pub nb: f64,
    pub tf: f64,
    /// `None` at rest.
    pub mode: Option<Mode>,
}

impl Rows {
    fn cu(&self) -> [f64; 4] {
        [-self.k / self.a, -1.0 / self.a, -1.0 / self.a, 0.0]
    }
    fn cw(&self) -> [f64; 4] {
        [
            -1.0 / self.b,
            self.sc / self.b,
            self.s / self.b,
            -1.0 / self.b,
        ]
    }
    fn u(&self, x: &[f64; 4]) -> f64 {
        self.vu - (self.k * x[0] + x[1] + x[2]) / self.a
    }
    fn w(&self, x: &[f64; 4]) -> f64 {
        self.vw - (x[0] - self.sc * x[1] - self.s * x[2] + x[3]) / self.b
    }
    fn tol_u(&self) -> f64 {
        1e-10 * (self.vu.abs() + 0.1 * self.vw.abs() + 1e-9)
    }
    fn tol_w(&self) -> f64 {
        10.0 * self.tol_u()
    }
    fn tol_f(&self) -> f64 {
        1e-10
            * ((self.a * self.vu).abs()
                + 10.0 * (self.b * self.vw).abs()
                + self.wc
                + self.wf
                + 10.0 * self.tc
                + 1.0)
    }
}

/// The step's solution: rest if the rows can hold the bit, else the last active set if it
/// still holds, else the first that does.
pub fn solve(r: &Rows, warm: Option<Mode>) -> Option<Solution> {
    if let Some(s) = rest(r) {
        return Some(s);
    }
    if let Some(m) = warm {
        if let Some(s) = try_mode(r, m) {
            return Some(s);
        }
    }
    modes().find_map(|m| try_mode(r, m))
}

/// Every solution (for checking that the step's solution is unique).
pub fn all_solutions(r: &Rows) -> Vec<Solution> {
    rest(r)
        .into_iter()
        .chain(modes().filter_map(|m| try_mode(r, m)))
        .collect()
}

/// The bit at rest, with the spec's split, if the rows can hold it.
fn rest(r: &Rows) -> Option<Solution> {
    if r.gq < 0.0 {
        return None; // the gap must open: the body pushes the bit up
    }
    let (axial, torque) = (r.a * r.vu, r.b * r.vw);
    let beyond = axial - r.wc - r.wf;
    let nb = if beyond > 0.0 {
        if r.gq > 0.0 {
            return None; // the cutters and flats cannot hold it, and the body is clear
        }
        beyond
    } else {
        0.0
    };
    let load = (axial - nb - r.wc).max(0.0) + nb;
    let lc =
        ((torque + r.s * nb + r.sc * (axial - nb) - r.beta * load) / (1.0 + r.sc * r.k)).max(0.0);
    let n = axial - r.k * lc - nb;
    let tf = torque - lc + r.s * nb + r.sc * n;
    if lc > r.tc || n < 0.0 || tf < -r.beta * load {
        return None;
    }
    Some(Solution {
        u: 0.0,
        w: 0.0,
        lc,
        n,
        nb,
        tf,
        mode: None,
    })
}

/// The active sets that leave the bit moving (at most one of cutting, contact and friction
/// free: two free would hold both velocities, which is rest).
fn modes() -> impl Iterator<Item = Mode> {
    use Side::*;
    const SIDES: [Side; 3] = [Hi, Lo, Free];
    SIDES.into_iter().flat_map(|con| {
        SIDES.into_iter().flat_map(move |cut| {
            SIDES.into_iter().flat_map(move |fri| {
                [false, true].into_iter().flat_map(move |body| {
                    let free = [cut, con, fri].iter().filter(|&&s| s == Free).count();
                    let loaded: &'static [bool] = match con {
                        Hi => &[true],
                        Lo => &[false],
                        Free if fri == Free => &[true],
                        Free => &[true, false],
                    };
                    loaded
                        .iter()
                        .filter(move |_| free <= 1)
                        .map(move |&loaded| Mode {
                            cut,
                            con,
                            body,
                            fri,
                            loaded,
                        })
                })
            })
        })
    })
}

fn add(a: [f64; 4], b: [f64; 4], f: f64) -> [f64; 4] {
    [
        a[0] + f * b[0],
        a[1] + f * b[1],
        a[2] + f * b[2],
        a[3] + f * b[3],
    ]
}

/// The mode's four equations solved and every law checked; `None` if it does not hold.
fn try_mode(r: &Rows, m: Mode) -> Option<Solution> {
    use Side::*;
    let (cu, cw) = (r.cu(), r.cw());
    let row = |c: [f64; 4], rhs: f64| [c[0], c[1], c[2], c[3], rhs];
    let sys = [
        match m.cut {
            Lo => row([1.0, 0.0, 0.0, 0.0], 0.0),
            Hi => row([1.0, 0.0, 0.0, 0.0], r.tc),
            Free => row(add(cw, cu, r.k), -(r.vw + r.k * r.vu)),
        },
        match m.con {
            Lo => row([0.0, 1.0, 0.0, 0.0], 0.0),
            Hi => row([r.k, 1.0, 0.0, 0.0], r.wc + r.wf),
            Free => row(cu, -r.vu),
        },
        if m.body {
            // q = gq - u + s w = 0
            row(
                add(cw.map(|c| c * r.s), cu, -1.0),
                -(r.gq - r.vu + r.s * r.vw),
            )
        } else {
            row([0.0, 0.0, 1.0, 0.0], 0.0)
        },
        match m.fri {
            Free => row(cw, -r.vw),
            side => {
                let sign = if side == Hi { -1.0 } else { 1.0 };
                let b = sign * r.beta;
                if m.loaded {
                    row([b * r.k, b, b, 1.0], b * r.wc)
                } else {
                    row([0.0, 0.0, b, 1.0], 0.0)
                }
            }
        },
    ];
    let x = solve4(sys)?;
    let (tu, tw, tf) = (r.tol_u(), r.tol_w(), r.tol_f());
    let mut u = r.u(&x);
    let mut w = r.w(&x);
    let gamma = w + r.k * u;
    let q = r.gq - u + r.s * w;
    let ok_side = |side: Side, vel: f64, tol: f64, value: f64, hi: f64| match side {
        Lo => vel <= tol,
        Hi => vel >= -tol,
        Free => value >= -tf && value <= hi + tf,
    };
    let flats = x[1] + r.k * x[0] - r.wc;
    let load = flats.max(0.0) + x[2];
    let holds = ok_side(m.cut, gamma, tw, x[0], r.tc)
        && ok_side(m.con, u, tu, x[1], r.wc + r.wf - r.k * x[0])
        && if m.body {
            x[2] >= -tf
        } else {
            q >= -(tu + tw * r.s.abs() + 1e-12 * r.gq.abs())
        }
        && match m.fri {
            Lo => w <= tw,
            Hi => w >= -tw,
            Free => x[3].abs() <= r.beta * load + tf,
        }
        && (m.con != Free || m.fri == Free || (flats >= -tf) == m.loaded || flats.abs() <= tf);
    if !holds {
        return None;
    }
    // The free rows' velocities are zero by their equations: make them exactly so.
    if m.con == Free {
        u = 0.0;
    }
    if m.fri == Free {
        w = 0.0;
    }
    Some(Solution {
        u,
        w,
        lc: x[0],
        n: x[1],
        nb: x[2],
        tf: x[3],
        mode: Some(m),
    })
}

/// Gaussian elimination with partial pivoting on equilibrated rows; `None` if singular.
fn solve4(mut m: [[f64; 5]; 4]) -> Option<[f64; 4]> {
    for r in m.iter_mut() {
        let scale = r[..4].iter().fold(0.0f64, |s, c| s.max(c.abs()));
        if scale == 0.0 {
            return None;
        }
        r.iter_mut().for_each(|c| *c /= scale);
    }
    for col in 0..4 {
        let p = (col..4).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[p][col].abs() < 1e-12 {
            return None;
        }
        m.swap(col, p);
        for i in col + 1..4 {
            let f = m[i][col] / m[col][col];
            let pivot_row = m[col];
            for (x, p) in m[i][col..5].iter_mut().zip(&pivot_row[col..5]) {
                *x -= f * p;
            }
        }
    }
    let mut x = [0.0; 4];
    for i in (0..4).rev() {
        let s: f64 = (i + 1..4).map(|j| m[i][j] * x[j]).sum();
        x[i] = (m[i][4] - s) / m[i][i];
    }
    Some(x)
}
