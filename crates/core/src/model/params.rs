//! Every physical and numerical parameter of the model, with its unit and default
//! (`docs/model.md` section 9), and the checks that reject values outside the physical range.
//!
//! Field names follow the FMI variable names of `docs/variables.md` (`string.M_a` is
//! `params.string.m_a`); the one table in [`crate::variables`] maps each name to its field.

use crate::error::Error;
use serde::{Deserialize, Serialize};

/// Standard gravity used for all weights, m/s2. `docs/model.md` 9 quotes `W_s = 553.4 kN`,
/// which is `B_f (M_a + M_b) g` with this value.
pub const GRAVITY: f64 = 9.81;

/// The drill string as two lumped bodies, above and below the regulator.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct StringParams {
    /// `string.M_a`: mass above the regulator (pipe and upper collars), kg. Default 62 090.
    pub m_a: f64,
    /// `string.M_b`: mass below the regulator (lower collars and bit), kg. Default 4 497.
    pub m_b: f64,
    /// `string.I_a`: inertia above the regulator, kg m2. Default 124.2.
    pub i_a: f64,
    /// `string.I_b`: inertia below the regulator, kg m2. Default 19.4.
    pub i_b: f64,
    /// `string.C_p`: torsional stiffness of the drill pipe, N m/rad. Default 628.3.
    pub c_p: f64,
    /// `string.D_a`: lumped axial damping on the upper body, N s/m. Default 1.2e6.
    pub d_a: f64,
    /// `string.D_ta`: torsional damping above the regulator, N m s/rad. Default 50.
    pub d_ta: f64,
    /// `string.D_tb`: torsional damping below the regulator, N m s/rad. Default 10.
    pub d_tb: f64,
    /// `string.steel_density`: steel density for buoyancy (and the pipe's mass), kg/m3.
    /// Default 7850.
    pub steel_density: f64,
    /// `string.elements`: elements `N` of the distributed drill pipe (`docs/model.md` 12).
    /// 1 is the lumped model (the pipe a spring `C_p` and a share of `M_a`, `I_a`). Default 1.
    pub elements: i32,
}

/// The drill pipe's geometry and material, from which the distributed string (`N >= 2`)
/// takes its masses and stiffnesses (`docs/model.md` 12). The lumped `string.M_a`,
/// `string.I_a` and `string.C_p` follow from the same geometry at the defaults.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PipeParams {
    /// `pipe.length`: length `L` of the drill pipe above the upper collars, m. Default 1500.
    pub length: f64,
    /// `pipe.outer_diameter`: pipe body outer diameter, m. Default 0.127 (5 in).
    pub outer_diameter: f64,
    /// `pipe.inner_diameter`: pipe body inner diameter, m. Default 0.1086.
    pub inner_diameter: f64,
    /// `pipe.mass_factor`: mass per length over the body's `rho A` (the tool joints), -.
    /// Applies to the mass only: the lumped `string.I_a` default was derived so (the joints'
    /// polar inertia neglected). Default 1.1.
    pub mass_factor: f64,
    /// `pipe.youngs_modulus`: Young's modulus `E` of the pipe steel, Pa. Default 207e9.
    pub youngs_modulus: f64,
}

/// The downhole regulator (anti-stall tool): preloaded spring, damper, helical spline, stops.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct RegulatorParams {
    /// `regulator.enabled`: true for the DR model, false for the benchmark model (tool locked).
    pub enabled: bool,
    /// `regulator.lead`: helical spline lead `h_b`, m per turn. Default 1.0.
    pub lead: f64,
    /// `regulator.K`: spring stiffness `K_b`, N/m. Default 1.0e6.
    pub k: f64,
    /// `regulator.F_pre`: spring preload, N. Default 150e3.
    pub f_pre: f64,
    /// `regulator.D`: damper `D_b`, N s/m. Default 5e4.
    pub d: f64,
    /// `regulator.stroke`: maximum contraction `c_max`, m. Default 0.15.
    pub stroke: f64,
}

/// The PDC bit (Detournay's parameters).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct BitParams {
    /// `bit.radius`: bit radius `a`, m. Default 0.1111 (8.75 in).
    pub radius: f64,
    /// `bit.blades`: number of identical, evenly spaced blades `n`. Default 4.
    pub blades: i32,
    /// `bit.zeta`: inclination of the cutting force `zeta`, -. Default 0.7.
    pub zeta: f64,
    /// `bit.xi`: orientation of the contact force `xi`, -. Default 1.0.
    pub xi: f64,
    /// `bit.wearflat`: wear-flat length `l` (summed over a blade), m. Default 0.6e-3.
    pub wearflat: f64,
    /// `bit.height`: bit profile height `b`, m. Default 0.222.
    pub height: f64,
    /// `bit.profile`: 0 flat, 1 cone, 2 parabola, 3 the table `profile_table`. Default 1 (cone).
    pub profile: i32,
    /// `bit.profile_table`: JSON `[[rho, f], ...]` from `[0, 0]` to `[1, 1]`, monotone; used
    /// when `profile` is 3. Default empty.
    pub profile_table: String,
    /// `bit.doc_limit`: depth-of-cut limit `d_max` per blade, m (`docs/model.md` 11): the cutters'
    /// exposure, past which the bit body rides on the rock. Default 5e-3 (2.5 times the
    /// largest stationary depth of cut of the defaults); a value out of reach (1 m) switches it
    /// off.
    pub doc_limit: f64,
    /// `bit.body_ramp`: slope of the bit body's leading ramp, m per rad of blade travel
    /// (`docs/model.md` 11): the steepest rise of the rock the body climbs as it turns; a
    /// steeper ledge is met on the ramp. Default 0.05.
    pub body_ramp: f64,
    /// `bit.wear_coefficient`: the wear flats' growth per unit friction work on them,
    /// `d(l^2) = 2 k_w A dE_f / (n a)`, m^3/J (`docs/model.md` 12). Default 0: the flats
    /// keep `wearflat`.
    #[serde(default)]
    pub wear_coefficient: f64,
}

/// Homogeneous rock (used when no `formation` is given).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct RockParams {
    /// `rock.epsilon`: intrinsic specific energy, Pa. Default 150e6 (soft rock).
    pub epsilon: f64,
    /// `rock.sigma`: wear-flat contact pressure, Pa. Default 150e6.
    pub sigma: f64,
    /// `rock.mu`: wear-flat friction coefficient, -. Default 0.75.
    pub mu: f64,
    /// `rock.abrasiveness`: the rock's abrasiveness to the wear flats, - (`docs/model.md`
    /// 12). Default 1 (the reference rock).
    #[serde(default = "super::rock::reference_abrasiveness")]
    pub abrasiveness: f64,
}

/// The well trajectory and the stabilizers (`docs/model.md` 4).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct WellParams {
    /// `well.inclination`: inclination `Theta`, rad. Default 0 (vertical).
    pub inclination: f64,
    /// `well.delta`: share `Delta` of the normal force on the upper stabilizer, -. Default 0.5.
    pub delta: f64,
    /// `well.mu_w`: stabilizer-wall friction coefficient, -. Default 0.25.
    pub mu_w: f64,
    /// `well.stabilizer_radius`: stabilizer radius `r_s`, m. Default 0.108.
    pub stabilizer_radius: f64,
    /// `well.M_ds`: mass of the inclined string section, kg. Default 20 000.
    pub m_ds: f64,
    /// `well.survey`: the trajectory as JSON `[[md, inclination, azimuth], ...]` (m, rad,
    /// rad; `docs/model.md` 17); empty for section 4's single inclination. Default empty.
    #[serde(default)]
    pub survey: String,
    /// `well.mu_static`: pipe-wall friction coefficient while a node sticks. Default 0.3.
    #[serde(default)]
    pub mu_static: f64,
    /// `well.mu_kinetic`: pipe-wall friction coefficient while a node slides (at most
    /// `mu_static`). Default 0.25.
    #[serde(default)]
    pub mu_kinetic: f64,
    /// `well.bha_length`: length of the assembly below the pipe (collars, regulator, bit),
    /// m: where the bit lies along a survey. Default 150.
    #[serde(default)]
    pub bha_length: f64,
}

/// The time stepping (`docs/model.md` 7).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SolverParams {
    /// `solver.step`: fixed internal time step, s. Default 2e-4.
    pub step: f64,
    /// `solver.surface_cells`: cells of the bottom-hole surface on one blade sector. Default 4096.
    pub surface_cells: i32,
    /// `solver.tolerance`: relative tolerance of the Gauss-Seidel prox iteration. Default 1e-13.
    pub tolerance: f64,
    /// `solver.max_iterations`: cap on Gauss-Seidel sweeps per step. Default 200.
    pub max_iterations: i32,
    /// `solver.pipe_scheme`: how the pipe chain's springs and dampers are stepped
    /// (`docs/model.md` 12): 0 auto (explicit within its stability limit, implicit
    /// beyond it), 1 explicit, 2 implicit. Default 0.
    #[serde(default)]
    pub pipe_scheme: i32,
}

/// The top drive: an ideal speed source, or a motor with its inertia under a PI speed
/// controller or an outside torque (`docs/model.md` 15).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TopdriveParams {
    /// `topdrive.mode`: 0 speed (an ideal source of `topdrive.speed`), 1 controller (the
    /// built-in PI on it), 2 torque (the input `topdrive.torque`). Default 0.
    pub mode: i32,
    /// `topdrive.inertia`: the motor's and gearbox's inertia on the main shaft, kg m2.
    /// Default 1000.
    pub inertia: f64,
    /// `topdrive.kp`: proportional gain of the speed controller, N m s/rad. Default 1e4.
    pub kp: f64,
    /// `topdrive.ki`: integral gain of the speed controller, N m/rad. Default 2e4.
    pub ki: f64,
    /// `topdrive.torque_max`: the motor's torque limit, N m. Default 50e3.
    pub torque_max: f64,
    /// `topdrive.tuning`: 0 manual (`kp`, `ki` as given), 1 soft (impedance-matched to
    /// the pipe). Default 0.
    pub tuning: i32,
}

/// All parameters of one simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// The drill string.
    pub string: StringParams,
    /// The drill pipe's geometry (used by the distributed string, `string.elements >= 2`).
    pub pipe: PipeParams,
    /// `mud.density`: drilling-mud density for buoyancy, kg/m3. Default 1200.
    pub mud_density: f64,
    /// The downhole regulator.
    pub regulator: RegulatorParams,
    /// The bit.
    pub bit: BitParams,
    /// Homogeneous rock.
    pub rock: RockParams,
    /// `formation`: layered formation as JSON (`docs/variables.md`); empty for homogeneous rock.
    pub formation: String,
    /// The well.
    pub well: WellParams,
    /// The numerics.
    pub solver: SolverParams,
    /// The top drive.
    #[serde(default)]
    pub topdrive: TopdriveParams,
}

impl Params {
    /// Buoyancy factor `B_f = 1 - rho_mud / rho_steel`.
    pub fn buoyancy(&self) -> f64 {
        1.0 - self.mud_density / self.string.steel_density
    }

    /// Spline coupling `kappa = 2 pi / h_b`, rad/m.
    pub fn kappa(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.regulator.lead
    }

    /// Every field zero or empty: the blank that `Params::default` fills from the
    /// variable table (`crate::variables`), where each parameter's default and range live.
    pub fn unset() -> Self {
        Params {
            string: StringParams::default(),
            pipe: PipeParams::default(),
            mud_density: 0.0,
            regulator: RegulatorParams::default(),
            bit: BitParams::default(),
            rock: RockParams::default(),
            formation: String::new(),
            well: WellParams::default(),
            solver: SolverParams::default(),
            topdrive: TopdriveParams::default(),
        }
    }
}

pub(crate) fn invalid(name: &str, value: f64, reason: &str) -> Error {
    Error::InvalidParameter {
        name: name.to_string(),
        value,
        reason: reason.to_string(),
    }
}
