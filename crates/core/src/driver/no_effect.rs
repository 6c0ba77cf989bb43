//! Parameters a scenario sets that have no effect in its configuration: never silently
//! ignored, each is named in the run's warnings (with what does take effect instead).
//! A parameter counts as set when it differs from its default (the variable table's).

use crate::model::Params;
use crate::scenario::Scenario;
use crate::variables::{Access, Variable, VARIABLES};

/// Whether parameter `v` has different values in `a` and `b`.
fn differs(v: &Variable, a: &Params, b: &Params) -> bool {
    match v.access {
        Access::RealParam(get, _) => get(a).to_bits() != get(b).to_bits(),
        Access::IntParam(get, _) => get(a) != get(b),
        Access::BoolParam(get, _) => get(a) != get(b),
        Access::StringParam(get, _) => get(a) != get(b),
        _ => false,
    }
}

/// A rule: the parameters it covers (by name prefix or full name), when they have no
/// effect, and why.
struct Rule {
    names: &'static [&'static str],
    idle: fn(&Params) -> bool,
    why: &'static str,
}

const RULES: &[Rule] = &[
    Rule {
        names: &["pipe."],
        // The soft top-drive tuning reads the pipe's impedance even at N = 1, and a survey
        // the pipe's length (where the bit lies).
        idle: |p| {
            p.string.elements == 1
                && !(p.topdrive.mode != 0 && p.topdrive.tuning == 1)
                && !crate::model::well::has_survey(p)
        },
        why: "the lumped string (string.elements = 1) takes string.C_p, string.M_a and string.I_a, not the pipe's geometry",
    },
    Rule {
        names: &["regulator.lead", "regulator.K", "regulator.F_pre", "regulator.D", "regulator.stroke"],
        idle: |p| !p.regulator.enabled,
        why: "the regulator is locked (regulator.enabled = false: the BM)",
    },
    Rule {
        names: &["topdrive.inertia", "topdrive.kp", "topdrive.ki", "topdrive.torque_max", "topdrive.tuning"],
        idle: |p| p.topdrive.mode == 0,
        why: "the top drive is the ideal speed source (topdrive.mode = speed)",
    },
    Rule {
        names: &["topdrive.kp", "topdrive.ki"],
        idle: |p| p.topdrive.mode == 2 || (p.topdrive.mode == 1 && p.topdrive.tuning == 1),
        why: "the motor's gains come from the soft tuning, or the motor takes the input topdrive.torque",
    },
    Rule {
        names: &["well.delta", "well.mu_w", "well.stabilizer_radius", "well.M_ds"],
        idle: |p| crate::model::well::bit_inclination(p) == 0.0,
        why: "the well is vertical at the bit (well.inclination = 0, or well.survey's there): the stabilizers carry no normal force",
    },
    Rule {
        names: &["well.mu_static", "well.mu_kinetic", "well.bha_length"],
        idle: |p| !crate::model::well::has_survey(p),
        why: "there is no well.survey: the pipe hangs in a vertical hole",
    },
    Rule {
        names: &["well.mu_static", "well.mu_kinetic"],
        idle: |p| p.string.elements == 1,
        why: "the lumped string (string.elements = 1) has no pipe nodes to rub on the wall: friction along the pipe needs string.elements >= 2",
    },
    Rule {
        names: &["rock.abrasiveness"],
        idle: |p| p.bit.wear_coefficient == 0.0,
        why: "the flats do not wear (bit.wear_coefficient = 0)",
    },
    Rule {
        names: &["bit.profile_table"],
        idle: |p| p.bit.profile != 3,
        why: "bit.profile is not 3 (table)",
    },
];

/// A warning per parameter that `scenario` sets without effect, and for a motor torque
/// input outside `torque` mode.
pub fn warnings(scenario: &Scenario) -> Vec<String> {
    let (p, defaults) = (&scenario.params, Params::default());
    let mut out = Vec::new();
    // What a bha derives describes the string consistently at every N: not an idle choice.
    let derived = |v: &Variable| scenario.bha.iter().any(|(n, _)| *n == v.name);
    for v in VARIABLES
        .iter()
        .filter(|v| differs(v, p, &defaults) && !derived(v))
    {
        let idle = RULES.iter().find(|r| {
            (r.idle)(p)
                && r.names.iter().any(|n| {
                    if n.ends_with('.') {
                        v.name.starts_with(n)
                    } else {
                        v.name == *n
                    }
                })
        });
        if let Some(r) = idle {
            out.push(format!("{} is set but has no effect: {}", v.name, r.why));
        }
    }
    if p.string.elements == 1 && crate::model::well::has_survey(p) {
        out.push(
            "well.survey sets only the bit's inclination at string.elements = 1: the lumped \
             pipe has no nodes to rub on the wall (friction along the pipe needs \
             string.elements >= 2)"
                .to_string(),
        );
    }
    if p.topdrive.mode != 2 && scenario.topdrive_torque != crate::InputSignal::constant(0.0) {
        out.push(
            "the input topdrive.torque is set but has no effect: topdrive.mode is not torque"
                .to_string(),
        );
    }
    out
}
