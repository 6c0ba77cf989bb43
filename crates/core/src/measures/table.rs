//! The one table of the measures a run reports (`docs/model.md` 8): each key of
//! `summary.json` and of a bit run's `bit_run` with its SI unit, its display unit and what
//! it is. `summary.json`'s `units`, the sweep CSV's sidecar, the studies' tables, Python's
//! units and the measures section of docs/variables.md are read from it, so a measure's
//! name and unit are typed once. A dimensionless measure's unit is `1`.

/// One measure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measure {
    /// Its key in `summary.json` and its column name in tables.
    pub name: &'static str,
    /// SI unit (`1`: dimensionless).
    pub unit: &'static str,
    /// The unit it is shown in (a display unit of `unit` in the variables' unit table; empty:
    /// shown in `unit`).
    pub display_unit: &'static str,
    /// What it is.
    pub description: &'static str,
}

const fn m(
    name: &'static str,
    unit: &'static str,
    display_unit: &'static str,
    description: &'static str,
) -> Measure {
    Measure {
        name,
        unit,
        display_unit,
        description,
    }
}

/// The measures of `summary.json`, in its order (the window's measures, then the energy
/// ledger's totals and the run's own numbers).
pub const MEASURES: &[Measure] = &[
    m("duration", "s", "", "Length of the averaging window"),
    m("drilled_depth", "m", "", "Depth drilled in the window"),
    m(
        "avg_rop",
        "m/s",
        "m/h",
        "Average rate of penetration <U_b'>",
    ),
    m(
        "efficiency",
        "1",
        "",
        "Drilling efficiency <T_c> / (<T_c> + <T_f>)",
    ),
    m(
        "cutting_force_ratio",
        "1",
        "",
        "Cutting force ratio <W_c> / (<W_c> + <W_f>)",
    ),
    m(
        "contact_force_ratio",
        "1",
        "",
        "Contact force ratio <W_f> / (<W_c> + <W_f>)",
    ),
    m(
        "mse",
        "Pa",
        "MPa",
        "Mechanical specific energy (null when nothing was drilled)",
    ),
    m(
        "stick_fraction",
        "1",
        "",
        "Fraction of the time the bit is torsionally stuck",
    ),
    m(
        "off_bottom_fraction",
        "1",
        "",
        "Fraction of the time the bit is off bottom",
    ),
    m(
        "doc_limited_fraction",
        "1",
        "",
        "Fraction of the time the depth of cut is at bit.doc_limit",
    ),
    m(
        "impact_rate",
        "1/s",
        "",
        "Landings of the bit body on the rock at the depth-of-cut limit per second",
    ),
    m(
        "mean_impact_impulse",
        "N.s",
        "",
        "The body's mean contact impulse per landing",
    ),
    m(
        "jammed_fraction",
        "1",
        "",
        "Fraction of the time the bit is stuck under more torque than its laws resist at rest",
    ),
    m(
        "severity",
        "1",
        "",
        "Stick-slip severity (max Phi_b' - min Phi_b') / (2 <Omega_0>)",
    ),
    m(
        "applied_weight",
        "N",
        "kN",
        "Mean applied weight W_0 = W_s - H_0",
    ),
    m(
        "mean_wob",
        "N",
        "kN",
        "Mean weight on bit <W_c + W_f + W_body>",
    ),
    m(
        "mean_tob",
        "N.m",
        "kN.m",
        "Mean torque on bit <T_c + T_f + T_body>",
    ),
    m(
        "mean_topdrive_speed",
        "rad/s",
        "rpm",
        "Mean top-drive speed",
    ),
    m(
        "min_bit_speed",
        "rad/s",
        "rpm",
        "Least bit speed in the window",
    ),
    m(
        "max_bit_speed",
        "rad/s",
        "rpm",
        "Greatest bit speed in the window",
    ),
    m("window", "s", "", "The averaging window [start, end]"),
    m(
        "energy_input",
        "J",
        "MJ",
        "Energy put in since the start (top drive, gravity less hookload)",
    ),
    m(
        "energy_dissipated",
        "J",
        "MJ",
        "Energy dissipated since the start",
    ),
    m(
        "energy_stored_change",
        "J",
        "MJ",
        "Change of the stored energy since the start",
    ),
    m(
        "energy_residual",
        "J",
        "",
        "Input less dissipated less stored change: the balance's error",
    ),
    m("energy", "J", "MJ", "The energy ledger's members"),
    m(
        "string_weight",
        "N",
        "kN",
        "Buoyed weight W_s of a string derived from its dimensions",
    ),
    m("wall_seconds", "s", "", "Wall-clock time of the run"),
];

/// The measures of a bit run (`summary.json`'s `bit_run`).
pub const BIT_RUN_MEASURES: &[Measure] = &[
    m("footage", "m", "", "Length drilled by the bit run"),
    m("time", "s", "", "Time the bit run took"),
    m(
        "wearflat_initial",
        "m",
        "mm",
        "Wear flat at the start of the run",
    ),
    m(
        "wearflat_final",
        "m",
        "mm",
        "Wear flat at the end of the run",
    ),
    m(
        "bit_energy_per_metre",
        "J/m",
        "",
        "Work done at the bit per metre drilled",
    ),
    m(
        "topdrive_energy_per_metre",
        "J/m",
        "",
        "Work done by the top drive per metre drilled",
    ),
];

/// The measure named `name`, if it is one (usable in a constant).
pub const fn measure(name: &str) -> Option<&'static Measure> {
    let mut i = 0;
    while i < MEASURES.len() + BIT_RUN_MEASURES.len() {
        let m = if i < MEASURES.len() {
            &MEASURES[i]
        } else {
            &BIT_RUN_MEASURES[i - MEASURES.len()]
        };
        if same(m.name, name) {
            return Some(m);
        }
        i += 1;
    }
    None
}

/// A table column `(name, unit)` for the measure `name`, usable in a constant (the unit
/// empty if it is none: `tests/measures_table.rs` checks that every study names only
/// measures of the table).
pub const fn column(name: &'static str) -> (&'static str, &'static str) {
    match measure(name) {
        Some(m) => (name, m.unit),
        None => (name, ""),
    }
}

/// `a == b`, in a constant.
const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}
