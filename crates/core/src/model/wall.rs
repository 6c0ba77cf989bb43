//! The wall's Coulomb friction on one pipe node over one step (`docs/model.md` 17): the
//! stabilizer's disc law of section 4 on the node's slip `s = (v, r w)`, solved in closed
//! form up to one monotone scalar equation. Plain arithmetic, no state.
//!
//! With the free velocities `s_f` (the node's smooth forces applied, no friction) and the
//! node's mobility in slip space `W = diag(1/m, r^2/J)`, the end slip is `s = s_f - W p`
//! for the friction impulse `p` (`|p| <= B`, the bound `mu N h`), and the law is:
//! `s = 0` if the impulse that stops the node, `W^-1 s_f`, lies within the bound (the
//! node sticks: it stands still exactly); else `p = B s / |s|`, so that
//! `s_i = s_f,i sigma / (sigma + B W_i)` with `sigma = |s|` the root of
//! `sum_i (s_f,i / (sigma + B W_i))^2 = 1`: a convex, decreasing function of `sigma`, so
//! Newton's method from a point left of the root climbs to it monotonically.

/// One node's end velocities and the friction's impulses over the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeFriction {
    /// End axial velocity, m/s (exactly 0 when stuck).
    pub axial_velocity: f64,
    /// End angular velocity, rad/s (exactly 0 when stuck).
    pub angular_velocity: f64,
    /// Axial friction impulse on the node, against its axial motion, N s.
    pub axial_impulse: f64,
    /// Torsional friction impulse on the node, against its rotation, N m s.
    pub torque_impulse: f64,
    /// The node sticks at the step's end.
    pub stuck: bool,
}

/// The disc law for a node of mass `mass`, inertia `inertia` and contact radius `radius`
/// with free velocities `(v_free, w_free)` and the impulse bound `bound` (N s).
#[inline]
pub fn node_friction(
    v_free: f64,
    w_free: f64,
    mass: f64,
    inertia: f64,
    radius: f64,
    bound: f64,
) -> NodeFriction {
    let stop_axial = mass * v_free;
    let stop_torque = inertia * w_free;
    let stop_slip = stop_torque / radius;
    // Squares: no root for the test (the impulses are far from overflow).
    if stop_axial * stop_axial + stop_slip * stop_slip <= bound * bound {
        return NodeFriction {
            axial_velocity: 0.0,
            angular_velocity: 0.0,
            axial_impulse: stop_axial,
            torque_impulse: stop_torque,
            stuck: true,
        };
    }
    let (s1, s2) = (v_free, radius * w_free);
    let (b1, b2) = (bound / mass, bound * radius * radius / inertia);
    let sigma = slip_speed(s1, s2, b1, b2);
    let (e1, e2) = (s1 * sigma / (sigma + b1), s2 * sigma / (sigma + b2));
    let (v, w) = (e1, e2 / radius);
    NodeFriction {
        axial_velocity: v,
        angular_velocity: w,
        axial_impulse: mass * (v_free - v),
        torque_impulse: inertia * (w_free - w),
        stuck: false,
    }
}

/// The root `sigma > 0` of `g(sigma) = (s1 / (sigma + b1))^2 + (s2 / (sigma + b2))^2 = 1`,
/// given that `g(0) > 1` (the node slides). `g` is convex and decreasing: a Newton step
/// from either side lands at or left of the root (the tangent lies below `g`), and from
/// the left the steps climb to it monotonically. The first guess is the isotropic root
/// with the mobility averaged over the slip's direction, exact when `b1 = b2` and close
/// for a pipe (`b1 / b2 = J / (m r^2)`, about 0.8): two or three steps to round-off.
fn slip_speed(s1: f64, s2: f64, b1: f64, b2: f64) -> f64 {
    let norm2 = s1 * s1 + s2 * s2;
    let norm = norm2.sqrt();
    if b1 == b2 {
        // An isotropic mobility shortens the slip along itself.
        return norm - b1;
    }
    let newton = |sigma: f64| {
        let (d1, d2) = (1.0 / (sigma + b1), 1.0 / (sigma + b2));
        let (q1, q2) = (s1 * s1 * d1 * d1, s2 * s2 * d2 * d2);
        // `sigma - (g - 1) / g'`, `g' = -2 (q1 d1 + q2 d2)`.
        sigma + (q1 + q2 - 1.0) / (2.0 * (q1 * d1 + q2 * d2))
    };
    // `|s| >= |s_f| - B max W`: the root is not left of it.
    let floor = (norm - b1.max(b2)).max(0.0);
    let guess = norm - (b1 * s1 * s1 + b2 * s2 * s2) / norm2;
    let mut sigma = newton(guess.max(floor)).max(floor);
    for _ in 0..64 {
        let next = newton(sigma);
        // Monotone from the left: a step that does not advance is round-off.
        if !(next > sigma) {
            break;
        }
        sigma = next;
    }
    sigma
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The end slip and the impulse satisfy the law: the impulse at the bound, along the
    /// end slip, and the momentum balance.
    #[test]
    fn sliding_node_meets_the_disc_law() {
        let (m, j, r) = (900.0, 1.7, 0.0635);
        for &(v, w, bound) in &[(0.3, 5.0, 40.0), (-0.01, 8.0, 100.0), (2.0, -0.5, 900.0)] {
            let f = node_friction(v, w, m, j, r, bound);
            assert!(!f.stuck);
            let p = (f.axial_impulse, f.torque_impulse / r);
            let s = (f.axial_velocity, r * f.angular_velocity);
            let (pn, sn) = (p.0.hypot(p.1), s.0.hypot(s.1));
            assert!((pn - bound).abs() <= 1e-12 * bound, "{pn} {bound}");
            let cross = p.0 * s.1 - p.1 * s.0;
            assert!(cross.abs() <= 1e-12 * pn * sn, "impulse not along the slip");
            assert!(p.0 * s.0 + p.1 * s.1 > 0.0, "friction must oppose the slip");
        }
    }

    #[test]
    fn stuck_node_stands_still_exactly() {
        let f = node_friction(0.01, 0.2, 900.0, 1.7, 0.0635, 1e4);
        assert!(f.stuck);
        assert_eq!((f.axial_velocity, f.angular_velocity), (0.0, 0.0));
    }
}
