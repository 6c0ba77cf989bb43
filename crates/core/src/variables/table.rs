//! The rows of the variable table: every FMI variable declared once, with its value
//! reference, access, start value, range, unit, display unit and description. Value
//! references are stable: append, never renumber.
//!
//! The defaults are those of the model's reference parameter set (the papers' section on
//! the benchmark and regulator parameters); the ranges are the physical ones that
//! `Params::validate` enforces.

use super::units::RPM;
use super::*;

#[allow(clippy::too_many_arguments)]
pub(super) const fn param(
    name: &'static str,
    vr: u32,
    access: Access,
    start: Start,
    range: Range,
    unit: &'static str,
    display_unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        access,
        variability: Variability::Fixed,
        start,
        range,
        enumeration: None,
        unit,
        display_unit,
        description,
        feedthrough: None,
    }
}

pub(super) const fn enumeration(
    name: &'static str,
    vr: u32,
    access: Access,
    start: i32,
    type_name: &'static str,
    items: &'static [EnumItem],
    description: &'static str,
) -> Variable {
    Variable {
        enumeration: Some((type_name, items)),
        ..param(
            name,
            vr,
            access,
            Start::Int(start),
            Range::ANY,
            "",
            "",
            description,
        )
    }
}

#[allow(clippy::too_many_arguments)]
pub(super) const fn input(
    name: &'static str,
    vr: u32,
    id: InputId,
    start: f64,
    range: Range,
    unit: &'static str,
    display_unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        variability: Variability::Continuous,
        ..param(
            name,
            vr,
            Access::Input(id, start),
            Start::Real(start),
            range,
            unit,
            display_unit,
            description,
        )
    }
}

pub(super) const fn output(
    name: &'static str,
    vr: u32,
    access: Access,
    unit: &'static str,
    display_unit: &'static str,
    description: &'static str,
) -> Variable {
    let variability = match access {
        Access::RealOut(..) => Variability::Continuous,
        _ => Variability::Discrete,
    };
    Variable {
        variability,
        ..param(
            name,
            vr,
            access,
            Start::None,
            Range::ANY,
            unit,
            display_unit,
            description,
        )
    }
}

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

/// Nominal top-drive speed, 80 rpm in rad/s.
pub const DEFAULT_TOPDRIVE_SPEED: f64 = 80.0 / RPM;
/// Nominal hookload, N.
pub const DEFAULT_HOOKLOAD: f64 = 420e3;

/// Items of the `topdrive.mode` enumeration.
pub static TOPDRIVE_MODES: &[EnumItem] = &[
    EnumItem {
        name: "speed",
        value: 0,
        description: "An ideal source of topdrive.speed, whatever torque it takes",
    },
    EnumItem {
        name: "controller",
        value: 1,
        description:
            "A motor of topdrive.inertia under the built-in PI speed controller on topdrive.speed",
    },
    EnumItem {
        name: "torque",
        value: 2,
        description: "A motor of topdrive.inertia driven by the input topdrive.torque",
    },
];

/// Items of the `solver.pipe_scheme` enumeration.
pub static PIPE_SCHEMES: &[EnumItem] = &[
    EnumItem {
        name: "auto",
        value: 0,
        description: "Explicit while solver.step is inside the explicit chain's stability limit, implicit beyond it",
    },
    EnumItem {
        name: "explicit",
        value: 1,
        description: "Stormer-Verlet: the springs at the midpoint, a step limit that falls as 1 / string.elements",
    },
    EnumItem {
        name: "implicit",
        value: 2,
        description: "The trapezoidal rule on the springs and dampers, one tridiagonal solve per step, any solver.step (not with friction along well.survey)",
    },
];

/// Items of the `topdrive.tuning` enumeration.
pub static TOPDRIVE_TUNINGS: &[EnumItem] = &[
    EnumItem {
        name: "manual",
        value: 0,
        description: "The gains topdrive.kp and topdrive.ki as given",
    },
    EnumItem {
        name: "soft",
        value: 1,
        description: "Impedance-matched: kp the pipe's torsional impedance, ki cancelling the inertia at the string's torsional frequency",
    },
];

/// Items of the `bit.profile` enumeration.
pub static BIT_PROFILES: &[EnumItem] = &[
    EnumItem {
        name: "flat",
        value: 0,
        description: "Flat bit face",
    },
    EnumItem {
        name: "cone",
        value: 1,
        description: "Conical bit face of height bit.height",
    },
    EnumItem {
        name: "parabola",
        value: 2,
        description: "Parabolic bit face of height bit.height",
    },
    EnumItem {
        name: "table",
        value: 3,
        description: "The tabulated profile bit.profile_table",
    },
];

const POS: Range = Range::above(0.0);
const NONNEG: Range = Range::at_least(0.0);
const ANY: Range = Range::ANY;
const STEP_RANGE: Range = Range::between(1e-9, 0.01).because(
    "the bit-rock law needs the step well below the blade-passing time; below 1e-9 s, t + step rounds to t",
);

const ELEMENTS_RANGE: Range = Range::between(1.0, crate::model::pipe::MAX_ELEMENTS as f64).because(
    "1.5 m elements at the default length are shorter than a 9 m pipe joint, where a lumped element stops describing uniform pipe",
);

use Start::{Bool as B, Int as I, Real as R, Text as S};

/// The table.
#[rustfmt::skip]
pub static VARIABLES: &[Variable] = &[
    // Inputs.
    input("hookload", 0, InputId::Hookload, DEFAULT_HOOKLOAD, Range::between(0.0, 1e8), "N", "kN", "Hook load H_0"),
    input("topdrive.speed", 1, InputId::TopdriveSpeed, DEFAULT_TOPDRIVE_SPEED, Range::between(-100.0, 100.0), "rad/s", "rpm", "Top-drive angular velocity Omega_0 (topdrive.mode = controller: the set point)"),
    input("topdrive.torque", 2, InputId::TopdriveTorque, 0.0, Range::between(-1e7, 1e7), "N.m", "kN.m", "Motor torque of the top drive, used when topdrive.mode = torque (limited to topdrive.torque_max)"),
    // Parameters.
    param("regulator.enabled", 100, Access::BoolParam(|p| p.regulator.enabled, |p, x| p.regulator.enabled = x), B(true), ANY, "", "", "true: downhole-regulator (DR) model; false: benchmark model (BM), regulator locked"),
    param("string.M_a", 101, real!(string.m_a), R(62_090.0), POS, "kg", "", "Mass above the regulator"),
    param("string.M_b", 102, real!(string.m_b), R(4_497.0), POS, "kg", "", "Mass below the regulator"),
    param("string.I_a", 103, real!(string.i_a), R(124.2), POS, "kg.m2", "", "Inertia above the regulator"),
    param("string.I_b", 104, real!(string.i_b), R(19.4), POS, "kg.m2", "", "Inertia below the regulator"),
    param("string.C_p", 105, real!(string.c_p), R(628.3), Range::at_least(1e-6).because("a pipe this soft is no drill pipe; far below it the initial state leaves the floating range"), "N.m/rad", "", "Pipe torsional stiffness"),
    param("string.D_a", 106, real!(string.d_a), R(1.2e6), NONNEG, "N.s/m", "", "Axial damping"),
    param("string.D_ta", 107, real!(string.d_ta), R(50.0), NONNEG, "N.m.s/rad", "", "Torsional damping above the regulator"),
    param("string.D_tb", 108, real!(string.d_tb), R(10.0), NONNEG, "N.m.s/rad", "", "Torsional damping below the regulator"),
    param("mud.density", 109, real!(mud_density), R(1200.0), NONNEG, "kg/m3", "", "Drilling mud density (below string.steel_density)"),
    param("string.steel_density", 110, real!(string.steel_density), R(7850.0), POS, "kg/m3", "", "Steel density"),
    param("regulator.lead", 111, real!(regulator.lead), R(1.0), Range::at_least(1e-6).because("a lead far below a micron per turn makes the mass matrix singular in floating point"), "m", "", "Helical spline lead h_b (per turn)"),
    param("regulator.K", 112, real!(regulator.k), R(1.0e6), NONNEG, "N/m", "", "Regulator spring stiffness K_b"),
    param("regulator.F_pre", 113, real!(regulator.f_pre), R(150e3), NONNEG, "N", "kN", "Regulator spring preload"),
    param("regulator.D", 114, real!(regulator.d), R(5e4), NONNEG, "N.s/m", "", "Regulator damper D_b"),
    param("regulator.stroke", 115, real!(regulator.stroke), R(0.15), POS, "m", "mm", "Regulator stroke c_max"),
    param("bit.radius", 116, real!(bit.radius), R(0.1111), POS, "m", "mm", "Bit radius a"),
    param("bit.blades", 117, int!(bit.blades), I(4), Range::at_least(1.0), "", "", "Number of blades n"),
    param("bit.zeta", 118, real!(bit.zeta), R(0.7), POS, "", "", "Inclination of the cutting force zeta"),
    param("bit.xi", 119, real!(bit.xi), R(1.0), POS, "", "", "Orientation of the wear-flat contact force xi"),
    param("bit.wearflat", 120, real!(bit.wearflat), R(0.6e-3), NONNEG, "m", "mm", "Wear-flat length l"),
    param("bit.height", 121, real!(bit.height), R(0.222), POS, "m", "mm", "Bit profile height b"),
    enumeration("bit.profile", 122, int!(bit.profile), 1, "BitProfile", BIT_PROFILES, "Bit profile: 0 flat, 1 cone, 2 parabola, 3 table (bit.profile_table)"),
    param("rock.epsilon", 123, real!(rock.epsilon), R(150e6), POS, "Pa", "MPa", "Intrinsic specific energy of homogeneous rock"),
    param("rock.sigma", 124, real!(rock.sigma), R(150e6), NONNEG, "Pa", "MPa", "Wear-flat contact pressure of homogeneous rock"),
    param("rock.mu", 125, real!(rock.mu), R(0.75), NONNEG, "", "", "Wear-flat friction coefficient of homogeneous rock"),
    param("formation", 126, Access::StringParam(|p| p.formation.as_str(), |p, x| p.formation = x), S(""), ANY, "", "", "Layered formation as JSON (empty: homogeneous rock.*)"),
    param("well.inclination", 127, real!(well.inclination), R(0.0), Range::between(0.0, std::f64::consts::FRAC_PI_2), "rad", "deg", "Well inclination Theta"),
    param("well.delta", 128, real!(well.delta), R(0.5), Range::between(0.0, 1.0), "", "", "Share Delta of the normal force on the upper stabilizer"),
    param("well.mu_w", 129, real!(well.mu_w), R(0.25), NONNEG, "", "", "Stabilizer-wall friction coefficient"),
    param("well.stabilizer_radius", 130, real!(well.stabilizer_radius), R(0.108), POS, "m", "mm", "Stabilizer radius r_s"),
    param("well.M_ds", 131, real!(well.m_ds), R(20_000.0), NONNEG, "kg", "", "Mass of the inclined string section"),
    param("solver.step", 132, real!(solver.step), R(2e-4), STEP_RANGE, "s", "", "Internal time step (the default holds the bit-bounce averages within 1 % of converged ones, docs/performance.md)"),
    param("solver.surface_cells", 133, int!(solver.surface_cells), I(4096), Range::between(16.0, (1 << 20) as f64), "", "", "Cells of the bottom-hole surface on one blade sector"),
    param("solver.tolerance", 134, real!(solver.tolerance), R(1e-13), POS, "", "", "Relative tolerance of the prox Gauss-Seidel iteration"),
    param("solver.max_iterations", 135, int!(solver.max_iterations), I(200), Range::at_least(1.0), "", "", "Cap on Gauss-Seidel sweeps per step"),
    param("bit.profile_table", 136, Access::StringParam(|p| p.bit.profile_table.as_str(), |p, x| p.bit.profile_table = x), S(""), ANY, "", "", "Bit profile as JSON [[rho, f], ...] from [0, 0] to [1, 1], used when bit.profile = 3"),
    param("bit.doc_limit", 137, real!(bit.doc_limit), R(5e-3), POS, "m", "mm", "Depth-of-cut limit d_max per blade (cutter exposure; the bit body carries the rest)"),
    param("string.elements", 138, int!(string.elements), I(1), ELEMENTS_RANGE, "", "", "Elements N of the distributed drill pipe (1: lumped model, the pipe a spring string.C_p)"),
    param("pipe.length", 139, real!(pipe.length), R(1500.0), POS, "m", "", "Drill pipe length L (above the upper collars)"),
    param("pipe.outer_diameter", 140, real!(pipe.outer_diameter), R(0.127), POS, "m", "mm", "Drill pipe outer diameter"),
    param("pipe.inner_diameter", 141, real!(pipe.inner_diameter), R(0.1086), POS, "m", "mm", "Drill pipe inner diameter (below pipe.outer_diameter)"),
    param("pipe.mass_factor", 142, real!(pipe.mass_factor), R(1.1), Range::at_least(1.0), "", "", "Pipe mass over the body's rho A L (tool joints; mass only)"),
    param("pipe.youngs_modulus", 143, real!(pipe.youngs_modulus), R(207e9), POS, "Pa", "MPa", "Young's modulus E of the pipe"),
    param("bit.body_ramp", 144, real!(bit.body_ramp), R(0.05), POS, "m/rad", "", "Slope of the bit body's leading ramp, m of rise per rad of blade travel: the steepest rock the body climbs as it turns (a steeper ledge is met on the ramp); bounds the body's torque to (ramp + beta) times its force"),
    param("bit.wear_coefficient", 145, real!(bit.wear_coefficient), R(0.0), NONNEG, "m3/J", "", "Wear coefficient k_w: the wear flats grow as d(l^2) = 2 k_w A dE_f / (n a) with the friction work dE_f on them (0: bit.wearflat stays)"),
    param("rock.abrasiveness", 146, real!(rock.abrasiveness), R(1.0), NONNEG, "", "", "Abrasiveness A of homogeneous rock to the wear flats (wear per unit friction work over the reference rock's)"),
    enumeration("topdrive.mode", 147, int!(topdrive.mode), 0, "TopdriveMode", TOPDRIVE_MODES, "Top drive: 0 speed (ideal source), 1 controller (PI on topdrive.speed), 2 torque (input topdrive.torque)"),
    param("topdrive.inertia", 148, real!(topdrive.inertia), R(1000.0), POS, "kg.m2", "", "Inertia of the top drive's motor and gearbox on the main shaft (modes controller and torque)"),
    param("topdrive.kp", 149, real!(topdrive.kp), R(1e4), NONNEG, "N.m.s/rad", "", "Proportional gain of the top drive's speed controller (tuning manual)"),
    param("topdrive.ki", 150, real!(topdrive.ki), R(2e4), NONNEG, "N.m/rad", "", "Integral gain of the top drive's speed controller (tuning manual)"),
    param("topdrive.torque_max", 151, real!(topdrive.torque_max), R(50e3), POS, "N.m", "kN.m", "Torque limit of the top drive's motor (modes controller and torque)"),
    enumeration("topdrive.tuning", 152, int!(topdrive.tuning), 0, "TopdriveTuning", TOPDRIVE_TUNINGS, "Speed controller gains: 0 manual (topdrive.kp, topdrive.ki), 1 soft (impedance-matched to the pipe)"),
    param("well.survey", 153, Access::StringParam(|p| p.well.survey.as_str(), |p, x| p.well.survey = x), S(""), ANY, "", "", "Well trajectory as JSON [[md, inclination, azimuth], ...] in m, rad, rad, joined by minimum curvature (empty: the single well.inclination); friction along the pipe needs string.elements >= 2"),
    param("well.mu_static", 154, real!(well.mu_static), R(0.3), NONNEG, "", "", "Pipe-wall friction coefficient while a pipe node sticks (with well.survey)"),
    param("well.mu_kinetic", 155, real!(well.mu_kinetic), R(0.25), NONNEG, "", "", "Pipe-wall friction coefficient while a pipe node slides, at most well.mu_static (with well.survey)"),
    param("well.bha_length", 156, real!(well.bha_length), R(150.0), NONNEG, "m", "", "Length of the assembly below the pipe (collars, regulator, bit): the bit lies at pipe.length + well.bha_length along well.survey"),
    enumeration("solver.pipe_scheme", 157, int!(solver.pipe_scheme), 0, "PipeScheme", PIPE_SCHEMES, "Pipe chain's stepping: 0 auto (explicit inside its step limit, else implicit), 1 explicit (Stormer-Verlet), 2 implicit (trapezoidal, any step; no friction along well.survey)"),
    // Outputs.
    output("bit.depth", 200, Access::RealOut(|o| o.bit_depth), "m", "", "Bit axial position U_b"),
    output("bit.rop", 201, Access::RealOut(|o| o.bit_rop), "m/s", "m/h", "Bit axial velocity (rate of penetration)"),
    output("bit.speed", 202, Access::RealOut(|o| o.bit_speed), "rad/s", "rpm", "Bit angular velocity"),
    output("bit.wob", 203, Access::RealOut(|o| o.wob), "N", "kN", "Weight on bit W = W_c + W_f + W_body"),
    output("bit.wob_cutting", 204, Access::RealOut(|o| o.wob_cutting), "N", "kN", "The cutters' axial force W_c (cutting, and their bearing on the rock while they do not cut)"),
    output("bit.wob_contact", 205, Access::RealOut(|o| o.wob_contact), "N", "kN", "Wear-flat contact force W_f"),
    output("bit.tob", 206, Access::RealOut(|o| o.tob), "N.m", "kN.m", "Torque on bit T = T_c + T_f + T_body"),
    output("bit.tob_cutting", 207, Access::RealOut(|o| o.tob_cutting), "N.m", "kN.m", "Cutting torque T_c"),
    output("bit.tob_friction", 208, Access::RealOut(|o| o.tob_friction), "N.m", "kN.m", "Wear-flat friction torque T_f"),
    output("bit.depth_of_cut", 209, Access::RealOut(|o| o.depth_of_cut), "m", "mm", "Depth of cut per blade d"),
    output("bit.stuck", 210, Access::BoolOut(|o| o.stuck), "", "", "Bit torsionally stuck"),
    output("bit.off_bottom", 211, Access::BoolOut(|o| o.off_bottom), "", "", "Bit off bottom (no contact)"),
    output("surface.torque", 212, Access::RealOut(|o| o.surface_torque), "N.m", "kN.m", "Pipe torque at the top drive"),
    output("regulator.contraction", 213, Access::RealOut(|o| o.contraction), "m", "mm", "Regulator contraction c"),
    output("formation.layer", 214, Access::IntOut(|o| o.layer), "", "", "Index of the layer at the bit tip (-1 above the formation's top)"),
    output("avg.rop", 215, Access::RealOut(|o| o.avg_rop), "m/s", "m/h", "Average ROP since initialization"),
    output("avg.efficiency", 216, Access::RealOut(|o| o.avg_efficiency), "", "", "Drilling efficiency since initialization"),
    output("avg.mse", 217, Access::RealOut(|o| o.avg_mse), "Pa", "MPa", "Mechanical specific energy since initialization"),
    output("energy.input", 218, Access::RealOut(|o| o.energy_input), "J", "MJ", "Work of the top drive and of gravity less hookload"),
    output("energy.dissipated", 219, Access::RealOut(|o| o.energy_dissipated), "J", "MJ", "Energy dissipated"),
    output("energy.stored", 220, Access::RealOut(|o| o.energy_stored), "J", "MJ", "Kinetic and elastic energy"),
    output("formation.boundary_radius", 221, Access::RealOut(|o| o.boundary_radius), "", "", "Radius (over the bit radius) inside which the blade is in the tip's layer"),
    output("stabilizer.upper_axial", 222, Access::RealOut(|o| o.stabilizer_upper_axial), "N", "kN", "Axial friction force on the upper stabilizer"),
    output("stabilizer.upper_tangential", 223, Access::RealOut(|o| o.stabilizer_upper_tangential), "N", "kN", "Tangential friction force on the upper stabilizer"),
    output("stabilizer.lower_axial", 224, Access::RealOut(|o| o.stabilizer_lower_axial), "N", "kN", "Axial friction force on the lower stabilizer"),
    output("stabilizer.lower_tangential", 225, Access::RealOut(|o| o.stabilizer_lower_tangential), "N", "kN", "Tangential friction force on the lower stabilizer"),
    output("bit.doc_limited", 226, Access::BoolOut(|o| o.doc_limited), "", "", "Depth of cut at the limit bit.doc_limit (the bit body rides on the rock)"),
    output("surface.tension", 227, Access::RealOut(|o| o.pipe.tension), "N", "kN", "Axial force in the top pipe element, below the top node that carries the hookload: the hookload less that node's weight, damping and inertia load (N = 1: the hookload)").fed_by(InputId::Hookload, |f| f.tension),
    output("pipe.twist", 228, Access::RealOut(|o| o.pipe.twist), "rad", "deg", "Twist of the pipe Phi_td - Phi_a (top drive over the upper collars)"),
    output("pipe.speed_top", 229, Access::RealOut(|o| o.pipe.speed_top), "rad/s", "rpm", "Angular velocity at the top of the pipe (the top drive)").fed_by(InputId::TopdriveSpeed, |f| f.speed_top),
    output("pipe.speed_middle", 230, Access::RealOut(|o| o.pipe.speed_middle), "rad/s", "rpm", "Angular velocity at mid-length of the pipe (N = 1: mean of top and bottom)").fed_by(InputId::TopdriveSpeed, |f| f.speed_middle),
    output("pipe.speed_bottom", 231, Access::RealOut(|o| o.pipe.speed_bottom), "rad/s", "rpm", "Angular velocity at the bottom of the pipe (the upper collars, Phi_a')"),
    output("pipe.velocity_top", 232, Access::RealOut(|o| o.pipe.velocity_top), "m/s", "", "Axial velocity at the top of the pipe (N = 1: the upper body's U')"),
    output("pipe.velocity_middle", 233, Access::RealOut(|o| o.pipe.velocity_middle), "m/s", "", "Axial velocity at mid-length of the pipe (N = 1: U')"),
    output("pipe.velocity_bottom", 234, Access::RealOut(|o| o.pipe.velocity_bottom), "m/s", "", "Axial velocity at the bottom of the pipe (the upper collars, U')"),
    output("bit.wob_body", 235, Access::RealOut(|o| o.wob_body), "N", "kN", "Contact force of the bit body at the depth-of-cut limit W_body"),
    output("bit.tob_body", 236, Access::RealOut(|o| o.tob_body), "N.m", "kN.m", "Torque of the bit body T_body: its friction and its contact force's torque on the rock's slope"),
    output("bit.wearflat_current", 237, Access::RealOut(|o| o.wearflat), "m", "mm", "Wear-flat length l now (bit.wearflat grown by wear, bit.wear_coefficient)"),
    output("topdrive.motor_torque", 238, Access::RealOut(|o| o.motor_torque), "N.m", "kN.m", "Torque of the top drive's motor over the last step (at the start the pipe's stationary torque; mode speed: the torque the ideal source takes, surface.torque)"),
    output("pipe.wall_torque", 239, Access::RealOut(|o| o.pipe.wall_torque), "N.m", "kN.m", "Friction torque of the wall on the pipe over the last step, summed over the nodes (against the rotation; 0 without well.survey)"),
    output("pipe.wall_drag", 240, Access::RealOut(|o| o.pipe.wall_drag), "N", "kN", "Axial friction force of the wall on the pipe over the last step, summed over the nodes (positive up, against a downward motion)"),
    output("pipe.wall_normal_force", 241, Access::RealOut(|o| o.pipe.wall_normal_force), "N", "kN", "Normal force of the wall on the pipe over the last step, summed over the nodes (soft-string, at the dynamic tension)"),
    output("pipe.stuck_nodes", 242, Access::IntOut(|o| o.pipe.stuck_nodes), "", "", "Pipe nodes that stick to the wall at the end of the last step (of string.elements - 1)"),
];
