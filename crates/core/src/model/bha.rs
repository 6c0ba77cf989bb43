//! A bottom-hole assembly in dimensions: the drill pipe, the collar sections above and below
//! the regulator, the bit and the mud, from which the lumped and distributed parameters
//! follow consistently for any `string.elements` (`docs/model.md` 9, "A string from its
//! dimensions"). Everything here is SI; the scenario reads the field units.

use std::f64::consts::PI;

/// A tubular section: a pipe body or a collar, its mass raised by `mass_factor` (tool
/// joints, upsets; 1 for a plain collar).
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// Outer diameter, m.
    pub outer_diameter: f64,
    /// Inner diameter, m (0 for a solid bar).
    pub inner_diameter: f64,
    /// Length, m.
    pub length: f64,
    /// Mass per length over the body's `rho A`, -.
    pub mass_factor: f64,
}

impl Section {
    /// The annulus' area `A`, m2.
    pub fn area(&self) -> f64 {
        PI / 4.0 * (self.outer_diameter.powi(2) - self.inner_diameter.powi(2))
    }

    /// The annulus' polar moment `J`, m4.
    pub fn polar_moment(&self) -> f64 {
        PI / 32.0 * (self.outer_diameter.powi(4) - self.inner_diameter.powi(4))
    }

    /// Mass `mass_factor rho A L`, kg.
    pub fn mass(&self, rho: f64) -> f64 {
        self.mass_factor * rho * self.area() * self.length
    }

    /// Polar inertia `rho J L`, kg m2: the body's only, as `docs/model.md` 12 takes the
    /// pipe's (the joints' inertia neglected).
    pub fn inertia(&self, rho: f64) -> f64 {
        rho * self.polar_moment() * self.length
    }
}

/// The defaults' viscous dampers, `docs/model.md` 9, and the bodies they were set for: a
/// BHA keeps their decay rates `D / M` and `D / I` (mass-proportional damping, as the
/// distributed string spreads them).
const DEFAULT_DAMPING: [(&str, f64, f64); 3] = [
    ("string.D_a", 1.2e6, 62_090.0),
    ("string.D_ta", 50.0, 124.2),
    ("string.D_tb", 10.0, 19.4),
];

/// The steel and the assembly, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Bha {
    /// The drill pipe (from the surface down to the collars).
    pub pipe: Section,
    /// Collar sections between the pipe and the regulator (heavy-weight pipe included).
    pub above: Vec<Section>,
    /// Collar sections between the regulator and the bit.
    pub below: Vec<Section>,
    /// Bit diameter, m.
    pub bit_diameter: f64,
    /// Bit blades.
    pub blades: i32,
    /// Stabilizer diameter, m.
    pub stabilizer_diameter: f64,
    /// Mud density, kg/m3.
    pub mud_density: f64,
    /// Steel density, kg/m3.
    pub steel_density: f64,
    /// Steel shear modulus `G`, Pa.
    pub shear_modulus: f64,
    /// Steel Young's modulus `E`, Pa.
    pub youngs_modulus: f64,
}

/// How far the default stabilizers are under the bit's gauge on the diameter, m (1/4 in:
/// the defaults' 0.108 m radius under a 8.75 in bit, to 0.1 %).
pub const STABILIZER_UNDERGAUGE: f64 = 0.00635;

/// A derived value: its FMI name and value, SI.
pub type Derived = (&'static str, f64);

impl Bha {
    /// The parameters the assembly sets, by FMI name. The dampers are the defaults' decay
    /// rates on the new bodies; `string.elements` is not among them (any `N` describes the
    /// same string: the pipe is both `C_p` and `pipe.*`).
    pub fn parameters(&self) -> Vec<Derived> {
        let rho = self.steel_density;
        let sum = |s: &[Section], f: &dyn Fn(&Section) -> f64| s.iter().map(f).sum::<f64>();
        let m_pipe = self.pipe.mass(rho);
        let i_pipe = self.pipe.inertia(rho);
        let m_a = m_pipe + sum(&self.above, &|s| s.mass(rho));
        let i_a = i_pipe / 3.0 + sum(&self.above, &|s| s.inertia(rho));
        let m_b = sum(&self.below, &|s| s.mass(rho));
        let i_b = sum(&self.below, &|s| s.inertia(rho));
        let c_p = self.shear_modulus * self.pipe.polar_moment() / self.pipe.length;
        let body = [m_a, i_a, i_b];
        let mut out = vec![
            ("string.M_a", m_a),
            ("string.M_b", m_b),
            ("string.I_a", i_a),
            ("string.I_b", i_b),
            ("string.C_p", c_p),
        ];
        for ((name, d, reference), b) in DEFAULT_DAMPING.iter().zip(body) {
            out.push((name, d / reference * b));
        }
        out.extend([
            ("string.steel_density", rho),
            ("pipe.length", self.pipe.length),
            ("pipe.outer_diameter", self.pipe.outer_diameter),
            ("pipe.inner_diameter", self.pipe.inner_diameter),
            ("pipe.mass_factor", self.pipe.mass_factor),
            ("pipe.youngs_modulus", self.youngs_modulus),
            ("mud.density", self.mud_density),
            ("bit.radius", self.bit_diameter / 2.0),
            ("bit.blades", self.blades as f64),
            ("well.stabilizer_radius", self.stabilizer_diameter / 2.0),
            ("well.bha_length", self.length() - self.pipe.length),
        ]);
        out
    }

    /// Whether `name` is one of the dampers, which a scenario may set beside a BHA (the
    /// defaults' rates are a starting point, not a property of the geometry).
    pub fn is_damper(name: &str) -> bool {
        DEFAULT_DAMPING.iter().any(|(n, _, _)| *n == name)
    }

    /// The string's length from the surface to the bit, m.
    pub fn length(&self) -> f64 {
        self.pipe.length
            + self
                .above
                .iter()
                .chain(&self.below)
                .map(|s| s.length)
                .sum::<f64>()
    }
}
