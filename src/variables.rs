//! The one table of FMI variables (`INTERFACE.md`). Each variable is declared once here:
//! its name, value reference, causality, unit, description and how to read and write it.
//! The FMU's get/set by value reference, the generated `modelDescription.xml`, the
//! scenario files' parameter names and the CSV columns all come from this table.

use crate::model::Params;
use crate::outputs::Outputs;

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization, fixed afterwards.
    Parameter,
    /// Set by the importer at any communication point.
    Input,
    /// Computed by the model.
    Output,
}

/// The two inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputId {
    /// `hookload`, N.
    Hookload,
    /// `topdrive.speed`, rad/s.
    TopdriveSpeed,
}

/// How a variable is read and written, which also fixes its FMI type.
#[derive(Clone, Copy)]
pub enum Access {
    /// A Real parameter field.
    RealParam(fn(&Params) -> f64, fn(&mut Params, f64)),
    /// An Integer parameter field.
    IntParam(fn(&Params) -> i32, fn(&mut Params, i32)),
    /// A Boolean parameter field.
    BoolParam(fn(&Params) -> bool, fn(&mut Params, bool)),
    /// A String parameter field.
    StringParam(fn(&Params) -> &str, fn(&mut Params, String)),
    /// A Real input with its start value.
    Input(InputId, f64),
    /// A Real output.
    RealOut(fn(&Outputs) -> f64),
    /// An Integer output.
    IntOut(fn(&Outputs) -> i32),
    /// A Boolean output.
    BoolOut(fn(&Outputs) -> bool),
}

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// fmi2Real.
    Real,
    /// fmi2Integer.
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
}

/// One FMI variable.
#[derive(Clone, Copy)]
pub struct Variable {
    /// Dotted name, e.g. `string.M_a`.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// How to read and write it.
    pub access: Access,
    /// SI unit name from [`UNITS`] (empty for none).
    pub unit: &'static str,
    /// Display unit (empty for the SI unit itself).
    pub display_unit: &'static str,
    /// One line for importers' variable browsers.
    pub description: &'static str,
}

impl Variable {
    /// FMI causality.
    pub fn causality(&self) -> Causality {
        match self.access {
            Access::RealParam(..)
            | Access::IntParam(..)
            | Access::BoolParam(..)
            | Access::StringParam(..) => Causality::Parameter,
            Access::Input(..) => Causality::Input,
            _ => Causality::Output,
        }
    }

    /// FMI type.
    pub fn var_type(&self) -> VarType {
        match self.access {
            Access::RealParam(..) | Access::Input(..) | Access::RealOut(..) => VarType::Real,
            Access::IntParam(..) | Access::IntOut(..) => VarType::Integer,
            Access::BoolParam(..) | Access::BoolOut(..) => VarType::Boolean,
            Access::StringParam(..) => VarType::String,
        }
    }
}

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

const RPM: f64 = 60.0 / (2.0 * std::f64::consts::PI);
const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Every unit the variables use.
pub static UNITS: &[Unit] = &[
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

macro_rules! real {
    ($($f:ident).+) => {
        Access::RealParam(|p: &Params| p.$($f).+, |p: &mut Params, x: f64| p.$($f).+ = x)
    };
}
macro_rules! int {
    ($($f:ident).+) => {
        Access::IntParam(|p: &Params| p.$($f).+, |p: &mut Params, x: i32| p.$($f).+ = x)
    };
}

const fn var(
    name: &'static str,
    vr: u32,
    access: Access,
    unit: &'static str,
    display_unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        access,
        unit,
        display_unit,
        description,
    }
}

/// Nominal top-drive speed, 80 rpm in rad/s.
pub const DEFAULT_TOPDRIVE_SPEED: f64 = 80.0 / RPM;
/// Nominal hookload, N.
pub const DEFAULT_HOOKLOAD: f64 = 420e3;

/// The table. Value references are stable: append, never renumber.
#[rustfmt::skip]
pub static VARIABLES: &[Variable] = &[
    // Inputs.
    var("hookload", 0, Access::Input(InputId::Hookload, DEFAULT_HOOKLOAD), "N", "kN", "Hook load H_0"),
    var("topdrive.speed", 1, Access::Input(InputId::TopdriveSpeed, DEFAULT_TOPDRIVE_SPEED), "rad/s", "rpm", "Top-drive angular velocity Omega_0"),
    // Parameters.
    var("regulator.enabled", 100, Access::BoolParam(|p| p.regulator.enabled, |p, x| p.regulator.enabled = x), "", "", "true: downhole-regulator (DR) model; false: benchmark model (BM), regulator locked"),
    var("string.M_a", 101, real!(string.m_a), "kg", "", "Mass above the regulator"),
    var("string.M_b", 102, real!(string.m_b), "kg", "", "Mass below the regulator"),
    var("string.I_a", 103, real!(string.i_a), "kg.m2", "", "Inertia above the regulator"),
    var("string.I_b", 104, real!(string.i_b), "kg.m2", "", "Inertia below the regulator"),
    var("string.C_p", 105, real!(string.c_p), "N.m/rad", "", "Pipe torsional stiffness"),
    var("string.D_a", 106, real!(string.d_a), "N.s/m", "", "Axial damping"),
    var("string.D_ta", 107, real!(string.d_ta), "N.m.s/rad", "", "Torsional damping above the regulator"),
    var("string.D_tb", 108, real!(string.d_tb), "N.m.s/rad", "", "Torsional damping below the regulator"),
    var("mud.density", 109, real!(mud_density), "kg/m3", "", "Drilling mud density"),
    var("string.steel_density", 110, real!(string.steel_density), "kg/m3", "", "Steel density"),
    var("regulator.lead", 111, real!(regulator.lead), "m", "", "Helical spline lead h_b (per turn)"),
    var("regulator.K", 112, real!(regulator.k), "N/m", "", "Regulator spring stiffness K_b"),
    var("regulator.F_pre", 113, real!(regulator.f_pre), "N", "kN", "Regulator spring preload"),
    var("regulator.D", 114, real!(regulator.d), "N.s/m", "", "Regulator damper D_b"),
    var("regulator.stroke", 115, real!(regulator.stroke), "m", "mm", "Regulator stroke c_max"),
    var("bit.radius", 116, real!(bit.radius), "m", "mm", "Bit radius a"),
    var("bit.blades", 117, int!(bit.blades), "", "", "Number of blades n"),
    var("bit.zeta", 118, real!(bit.zeta), "", "", "Inclination of the cutting force zeta"),
    var("bit.xi", 119, real!(bit.xi), "", "", "Orientation of the wear-flat contact force xi"),
    var("bit.wearflat", 120, real!(bit.wearflat), "m", "mm", "Wear-flat length l"),
    var("bit.height", 121, real!(bit.height), "m", "mm", "Bit profile height b"),
    var("bit.profile", 122, int!(bit.profile), "", "", "Bit profile: 0 flat, 1 cone, 2 parabola, 3 table (bit.profile_table)"),
    var("rock.epsilon", 123, real!(rock.epsilon), "Pa", "MPa", "Intrinsic specific energy of homogeneous rock"),
    var("rock.sigma", 124, real!(rock.sigma), "Pa", "MPa", "Wear-flat contact pressure of homogeneous rock"),
    var("rock.mu", 125, real!(rock.mu), "", "", "Wear-flat friction coefficient of homogeneous rock"),
    var("formation", 126, Access::StringParam(|p| p.formation.as_str(), |p, x| p.formation = x), "", "", "Layered formation as JSON (empty: homogeneous rock.*)"),
    var("well.inclination", 127, real!(well.inclination), "rad", "deg", "Well inclination Theta"),
    var("well.delta", 128, real!(well.delta), "", "", "Share Delta of the normal force on the upper stabilizer"),
    var("well.mu_w", 129, real!(well.mu_w), "", "", "Stabilizer-wall friction coefficient"),
    var("well.stabilizer_radius", 130, real!(well.stabilizer_radius), "m", "mm", "Stabilizer radius r_s"),
    var("well.M_ds", 131, real!(well.m_ds), "kg", "", "Mass of the inclined string section"),
    var("solver.step", 132, real!(solver.step), "s", "", "Internal time step"),
    var("solver.surface_cells", 133, int!(solver.surface_cells), "", "", "Cells of the bottom-hole surface on one blade sector"),
    var("solver.tolerance", 134, real!(solver.tolerance), "", "", "Relative tolerance of the prox Gauss-Seidel iteration"),
    var("solver.max_iterations", 135, int!(solver.max_iterations), "", "", "Cap on Gauss-Seidel sweeps per step"),
    var("bit.profile_table", 136, Access::StringParam(|p| p.bit.profile_table.as_str(), |p, x| p.bit.profile_table = x), "", "", "Bit profile as JSON [[rho, f], ...] from [0, 0] to [1, 1], used when bit.profile = 3"),
    var("bit.doc_limit", 137, real!(bit.doc_limit), "m", "mm", "Depth-of-cut limit d_max per blade (cutter exposure; the bit body carries the rest)"),
    // Outputs.
    var("bit.depth", 200, Access::RealOut(|o| o.bit_depth), "m", "", "Bit axial position U_b"),
    var("bit.rop", 201, Access::RealOut(|o| o.bit_rop), "m/s", "m/h", "Bit axial velocity (rate of penetration)"),
    var("bit.speed", 202, Access::RealOut(|o| o.bit_speed), "rad/s", "rpm", "Bit angular velocity"),
    var("bit.wob", 203, Access::RealOut(|o| o.wob), "N", "kN", "Weight on bit W"),
    var("bit.wob_cutting", 204, Access::RealOut(|o| o.wob_cutting), "N", "kN", "Cutting weight on bit W_c"),
    var("bit.wob_contact", 205, Access::RealOut(|o| o.wob_contact), "N", "kN", "Wear-flat contact force W_f"),
    var("bit.tob", 206, Access::RealOut(|o| o.tob), "N.m", "kN.m", "Torque on bit T"),
    var("bit.tob_cutting", 207, Access::RealOut(|o| o.tob_cutting), "N.m", "kN.m", "Cutting torque T_c"),
    var("bit.tob_friction", 208, Access::RealOut(|o| o.tob_friction), "N.m", "kN.m", "Wear-flat friction torque T_f"),
    var("bit.depth_of_cut", 209, Access::RealOut(|o| o.depth_of_cut), "m", "mm", "Depth of cut per blade d"),
    var("bit.stuck", 210, Access::BoolOut(|o| o.stuck), "", "", "Bit torsionally stuck"),
    var("bit.off_bottom", 211, Access::BoolOut(|o| o.off_bottom), "", "", "Bit off bottom (no contact)"),
    var("surface.torque", 212, Access::RealOut(|o| o.surface_torque), "N.m", "kN.m", "Pipe torque at the top drive"),
    var("regulator.contraction", 213, Access::RealOut(|o| o.contraction), "m", "mm", "Regulator contraction c"),
    var("formation.layer", 214, Access::IntOut(|o| o.layer), "", "", "Index of the layer at the bit tip (-1 above the formation's top)"),
    var("avg.rop", 215, Access::RealOut(|o| o.avg_rop), "m/s", "m/h", "Average ROP since initialization"),
    var("avg.efficiency", 216, Access::RealOut(|o| o.avg_efficiency), "", "", "Drilling efficiency since initialization"),
    var("avg.mse", 217, Access::RealOut(|o| o.avg_mse), "Pa", "MPa", "Mechanical specific energy since initialization"),
    var("energy.input", 218, Access::RealOut(|o| o.energy_input), "J", "MJ", "Work of the top drive and of gravity less hookload"),
    var("energy.dissipated", 219, Access::RealOut(|o| o.energy_dissipated), "J", "MJ", "Energy dissipated"),
    var("energy.stored", 220, Access::RealOut(|o| o.energy_stored), "J", "MJ", "Kinetic and elastic energy"),
    var("formation.boundary_radius", 221, Access::RealOut(|o| o.boundary_radius), "", "", "Radius (over the bit radius) inside which the blade is in the tip's layer"),
    var("stabilizer.upper_axial", 222, Access::RealOut(|o| o.stabilizer_upper_axial), "N", "kN", "Axial friction force on the upper stabilizer"),
    var("stabilizer.upper_tangential", 223, Access::RealOut(|o| o.stabilizer_upper_tangential), "N", "kN", "Tangential friction force on the upper stabilizer"),
    var("stabilizer.lower_axial", 224, Access::RealOut(|o| o.stabilizer_lower_axial), "N", "kN", "Axial friction force on the lower stabilizer"),
    var("stabilizer.lower_tangential", 225, Access::RealOut(|o| o.stabilizer_lower_tangential), "N", "kN", "Tangential friction force on the lower stabilizer"),
    var("bit.doc_limited", 226, Access::BoolOut(|o| o.doc_limited), "", "", "Depth of cut at the limit bit.doc_limit (the bit body rides on the rock)"),
];

/// The variable with this name.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.name == name)
}

/// The variable with this value reference.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.vr == vr)
}

/// The outputs, in table order (the CSV columns).
pub fn outputs() -> impl Iterator<Item = &'static Variable> {
    VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Output)
}

/// An output's value as a number (Booleans as 0/1).
pub fn output_value(v: &Variable, o: &Outputs) -> f64 {
    match v.access {
        Access::RealOut(f) => f(o),
        Access::IntOut(f) => f(o) as f64,
        Access::BoolOut(f) => f(o) as i32 as f64,
        _ => f64::NAN,
    }
}
