//! The stationary drilling state of the benchmark model (docs/model.md 6), in closed form,
//! including the depth-of-cut limit where the body rides on the helix.

use super::law::Law;
use super::BitForces;

#[derive(Clone, Copy, Debug)]
pub struct Stationary {
    /// Rate of penetration `V`, m/s.
    pub rop: f64,
    /// The bit's forces (the depth of cut per blade among them).
    pub forces: BitForces,
    /// The pipe's twist `Phi_td - Phi_b`, rad.
    pub twist: f64,
}

/// The stationary state at hookload `h0` (N) and top-drive speed `omega` (rad/s). At the
/// limit the whole contact (the flats with the body) rides on the helix's normal
/// (docs/model.md 2 and 6), unless `body_only`: then only the body's share does.
pub fn stationary(law: &Law, h0: f64, omega: f64, body_only: bool) -> Stationary {
    let applied = law.weight - h0;
    let n = law.blades as f64;
    let v_free = (applied - law.wf_bar)
        / (law.wc_per_d * 2.0 * std::f64::consts::PI / (n * omega) + law.d_a);
    let (rop, d, wbody, wflats) = if applied <= law.wf_bar {
        (0.0, 0.0, 0.0, applied.max(0.0))
    } else {
        let d = 2.0 * std::f64::consts::PI * v_free / (n * omega);
        if d <= law.d_max {
            (v_free, d, 0.0, law.wf_bar)
        } else {
            let v = n * omega * law.d_max / (2.0 * std::f64::consts::PI);
            let wbody = applied - law.d_a * v - law.wc_per_d * law.d_max - law.wf_bar;
            (v, law.d_max, wbody, law.wf_bar)
        }
    };
    let slope = n * d / (2.0 * std::f64::consts::PI);
    let tob_cutting = law.tc_per_d * d;
    let tob_friction = law.beta * wflats;
    let on_normal = match (wbody > 0.0, body_only) {
        (false, _) => 0.0,
        (true, true) => wbody,
        (true, false) => wbody + wflats,
    };
    let tob_body = law.beta * wbody - slope * on_normal;
    Stationary {
        rop,
        forces: BitForces {
            wob_cutting: law.wc_per_d * d,
            wob_contact: wflats,
            wob_body: wbody,
            tob_cutting,
            tob_friction,
            tob_body,
            depth_of_cut: d,
        },
        twist: (tob_cutting + tob_friction + tob_body + law.d_t * omega) / law.c_p,
    }
}
