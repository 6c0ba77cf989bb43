//! The units the variables use, with their SI base-unit exponents and display units
//! (`UnitDefinitions` of both model descriptions).

/// A unit: name, SI base-unit exponents `(kg, m, s, rad)` and display units `(name, factor)`
/// with `display = factor * value`.
pub struct Unit {
    /// Name used in `unit=` attributes.
    pub name: &'static str,
    /// Exponents of kg, m, s and rad.
    pub base: [i32; 4],
    /// Display units.
    pub display: &'static [(&'static str, f64)],
}

pub(crate) const RPM: f64 = 60.0 / (2.0 * std::f64::consts::PI);
pub(crate) const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Every unit the variables use.
pub static UNITS: &[Unit] = &[
    Unit {
        name: "m/rad",
        base: [0, 1, 0, -1],
        display: &[],
    },
    Unit {
        name: "N",
        base: [1, 1, -2, 0],
        display: &[("kN", 1e-3)],
    },
    Unit {
        name: "N.m",
        base: [1, 2, -2, 0],
        display: &[("kN.m", 1e-3)],
    },
    Unit {
        name: "m",
        base: [0, 1, 0, 0],
        display: &[("mm", 1e3)],
    },
    Unit {
        name: "m/s",
        base: [0, 1, -1, 0],
        display: &[("m/h", 3600.0)],
    },
    Unit {
        name: "rad/s",
        base: [0, 0, -1, 1],
        display: &[("rpm", RPM)],
    },
    Unit {
        name: "rad",
        base: [0, 0, 0, 1],
        display: &[("deg", DEG)],
    },
    Unit {
        name: "kg",
        base: [1, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "kg.m2",
        base: [1, 2, 0, 0],
        display: &[],
    },
    Unit {
        name: "N.m/rad",
        base: [1, 2, -2, -1],
        display: &[],
    },
    Unit {
        name: "N.s/m",
        base: [1, 0, -1, 0],
        display: &[],
    },
    Unit {
        name: "N.m.s/rad",
        base: [1, 2, -1, -1],
        display: &[],
    },
    Unit {
        name: "kg/m3",
        base: [1, -3, 0, 0],
        display: &[],
    },
    Unit {
        name: "N/m",
        base: [1, 0, -2, 0],
        display: &[],
    },
    Unit {
        name: "Pa",
        base: [1, -1, -2, 0],
        display: &[("MPa", 1e-6)],
    },
    Unit {
        name: "m3/J",
        base: [-1, 1, 2, 0],
        display: &[],
    },
    Unit {
        name: "J",
        base: [1, 2, -2, 0],
        display: &[("MJ", 1e-6)],
    },
    Unit {
        name: "s",
        base: [0, 0, 1, 0],
        display: &[],
    },
];

#[cfg(test)]
mod tests {
    use super::UNITS;

    /// Every unit a variable uses is defined (importers refuse an undefined one: fmpy's
    /// check of the model description).
    #[test]
    fn every_unit_a_variable_uses_is_defined() {
        for v in super::super::VARIABLES {
            if !v.unit.is_empty() {
                assert!(
                    UNITS.iter().any(|u| u.name == v.unit),
                    "{}: unit {} is not defined",
                    v.name,
                    v.unit
                );
            }
        }
    }
}
