//! Lookups by value reference, built by the compiler from the table: the row of every
//! value reference ([`by_vr`]), and for the Real get and set that a rig's cycle calls
//! every millisecond, each reference's Real access in one small slot ([`real_slot`]), so
//! that reading or writing a value costs a bounds check, a load and a branch instead of
//! a row lookup and a match on the row's access (and for a Real output its getter
//! alone, [`real_output`]). Two rows with one value reference fail the build.

use super::{Access, InputId, Range, Variable, VARIABLES};
use crate::outputs::Outputs;

/// Marks a value reference that no variable has in [`VR_INDEX`].
const NO_VARIABLE: u16 = u16::MAX;

/// One more than the largest value reference of the table: the length of the indexes.
const VR_SLOTS: usize = {
    let mut max = 0;
    let mut i = 0;
    while i < VARIABLES.len() {
        if VARIABLES[i].vr > max {
            max = VARIABLES[i].vr;
        }
        i += 1;
    }
    max as usize + 1
};

/// Row of [`VARIABLES`] by value reference ([`NO_VARIABLE`] where none).
static VR_INDEX: [u16; VR_SLOTS] = {
    assert!(
        VARIABLES.len() < NO_VARIABLE as usize,
        "too many variables for the index"
    );
    let mut index = [NO_VARIABLE; VR_SLOTS];
    let mut i = 0;
    while i < VARIABLES.len() {
        let vr = VARIABLES[i].vr as usize;
        assert!(
            index[vr] == NO_VARIABLE,
            "two variables share a value reference"
        );
        index[vr] = i as u16;
        i += 1;
    }
    index
};

/// The variable with this value reference.
#[inline]
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    match VR_INDEX.get(vr as usize) {
        Some(&row) if row != NO_VARIABLE => Some(&VARIABLES[row as usize]),
        _ => None,
    }
}

/// How a Real get or set reaches the variable of one value reference: 16 bytes, two
/// registers (the tag with the row, and the output's getter).
#[derive(Clone, Copy)]
pub enum RealSlot {
    /// No Real variable has it: none at all, or one of another type ([`by_vr`] tells
    /// which, for the error).
    NotReal,
    /// A Real parameter: its row of [`VARIABLES`] (its name, range and field).
    Param {
        /// Row in [`VARIABLES`].
        row: u16,
    },
    /// An input: its row of [`VARIABLES`] (for its name and range) and which input.
    Input {
        /// Row in [`VARIABLES`].
        row: u16,
        /// Which input.
        id: InputId,
    },
    /// A Real output: its row of [`VARIABLES`] (for its name) and how it is read.
    Output {
        /// Row in [`VARIABLES`].
        row: u16,
        /// Reads it from the outputs.
        get: fn(&Outputs) -> f64,
    },
}

impl RealSlot {
    /// The table row behind the slot (None for [`RealSlot::NotReal`]).
    pub fn variable(&self) -> Option<&'static Variable> {
        match *self {
            RealSlot::NotReal => None,
            RealSlot::Param { row, .. }
            | RealSlot::Input { row, .. }
            | RealSlot::Output { row, .. } => Some(&VARIABLES[row as usize]),
        }
    }
}

/// [`RealSlot`] by value reference.
static REAL_SLOTS: [RealSlot; VR_SLOTS] = {
    let mut slots = [RealSlot::NotReal; VR_SLOTS];
    let mut i = 0;
    while i < VARIABLES.len() {
        let row = i as u16;
        slots[VARIABLES[i].vr as usize] = match VARIABLES[i].access {
            Access::RealParam(..) => RealSlot::Param { row },
            Access::Input(id, _) => RealSlot::Input { row, id },
            Access::RealOut(get) => RealSlot::Output { row, get },
            _ => RealSlot::NotReal,
        };
        i += 1;
    }
    slots
};

/// How a Real get or set reaches value reference `vr`.
#[inline]
pub fn real_slot(vr: u32) -> RealSlot {
    match REAL_SLOTS.get(vr as usize) {
        Some(slot) => *slot,
        None => RealSlot::NotReal,
    }
}

/// The range of each input, by [`InputId`], read from its row when the crate is built.
const INPUT_RANGES: [Range; super::INPUTS] = {
    let mut ranges = [Range::ANY; super::INPUTS];
    let mut i = 0;
    while i < VARIABLES.len() {
        if let Access::Input(id, _) = VARIABLES[i].access {
            ranges[id as usize] = VARIABLES[i].range;
        }
        i += 1;
    }
    ranges
};

/// Whether `x` lies in input `id`'s range (its row's [`Range::contains`]). A match on the
/// input with a constant range in each arm: a rig's set of an input compares against
/// numbers known when the crate is built, not the row's optional bounds behind the table.
#[inline]
pub fn input_range_contains(id: InputId, x: f64) -> bool {
    const HOOKLOAD: Range = INPUT_RANGES[InputId::Hookload as usize];
    const TOPDRIVE_SPEED: Range = INPUT_RANGES[InputId::TopdriveSpeed as usize];
    const TOPDRIVE_TORQUE: Range = INPUT_RANGES[InputId::TopdriveTorque as usize];
    match id {
        InputId::Hookload => HOOKLOAD.contains(x),
        InputId::TopdriveSpeed => TOPDRIVE_SPEED.contains(x),
        InputId::TopdriveTorque => TOPDRIVE_TORQUE.contains(x),
    }
}

/// How a Real output is read from the outputs.
pub type OutputGetter = fn(&Outputs) -> f64;

/// The getter of every Real output by value reference (None for any other reference):
/// what a rig's get of an output reads, 8 bytes a reference (the function pointer's niche
/// is the None), so the read is a load and a test before the call, without the slot's tag.
static OUTPUT_GETTERS: [Option<OutputGetter>; VR_SLOTS] = {
    let mut getters: [Option<OutputGetter>; VR_SLOTS] = [None; VR_SLOTS];
    let mut i = 0;
    while i < VARIABLES.len() {
        if let Access::RealOut(get) = VARIABLES[i].access {
            getters[VARIABLES[i].vr as usize] = Some(get);
        }
        i += 1;
    }
    getters
};

/// The getter of the Real output with value reference `vr`, if it is one (the same as its
/// [`RealSlot::Output`]'s).
#[inline]
pub fn real_output(vr: u32) -> Option<OutputGetter> {
    match OUTPUT_GETTERS.get(vr as usize) {
        Some(getter) => *getter,
        None => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::VarType;

    /// The index gives back every row of the table by its own value reference, and
    /// nothing for a reference no row has (checked against a search of the table).
    #[test]
    fn value_reference_index_matches_the_table() {
        for v in VARIABLES {
            let found = by_vr(v.vr).expect("every row is indexed");
            assert!(std::ptr::eq(found, v), "{} found as {}", v.name, found.name);
        }
        let beyond = VARIABLES.iter().map(|v| v.vr).max().unwrap() + 1;
        for vr in (0..beyond + 100).chain([u32::MAX - 1, u32::MAX, 999, 1 << 16]) {
            let searched = VARIABLES.iter().find(|v| v.vr == vr);
            match (by_vr(vr), searched) {
                (Some(a), Some(b)) => assert!(std::ptr::eq(a, b), "vr {vr}"),
                (None, None) => {}
                (a, b) => panic!(
                    "vr {vr}: index {:?}, table {:?}",
                    a.map(|v| v.name),
                    b.map(|v| v.name)
                ),
            }
        }
    }

    /// Every Real row's slot leads back to that row with its own kind of access (an
    /// output with the same getter, an input with the same input), every other reference
    /// has none: checked against the table, the outputs read through both on distinct
    /// values.
    #[test]
    fn real_slots_match_the_table() {
        // Distinct values in every Real field of the outputs, so that a wrong getter shows.
        let mut json = serde_json::to_value(Outputs::default()).unwrap();
        fn fill(v: &mut serde_json::Value, next: &mut f64) {
            match v {
                serde_json::Value::Object(m) => m.values_mut().for_each(|x| fill(x, next)),
                serde_json::Value::Number(n) if n.is_f64() => {
                    *next += 1.0;
                    *v = serde_json::json!(*next + 0.5);
                }
                _ => {}
            }
        }
        fill(&mut json, &mut 0.0);
        let outputs: Outputs = serde_json::from_value(json).unwrap();
        let mut seen: Vec<u64> = VARIABLES
            .iter()
            .filter_map(|v| match v.access {
                Access::RealOut(get) => Some(get(&outputs).to_bits()),
                _ => None,
            })
            .collect();
        let count = seen.len();
        seen.sort();
        seen.dedup();
        assert!(count > 20 && seen.len() == count, "distinct outputs");
        for v in VARIABLES {
            let slot = real_slot(v.vr);
            match (v.access, slot) {
                (Access::RealParam(..), RealSlot::Param { .. }) => {}
                (Access::Input(id, _), RealSlot::Input { id: i, .. }) => {
                    assert_eq!(id, i, "{}", v.name)
                }
                (Access::RealOut(get), RealSlot::Output { get: g, .. }) => {
                    assert_eq!(get(&outputs).to_bits(), g(&outputs).to_bits(), "{}", v.name);
                    let fast = real_output(v.vr).expect("an output's getter");
                    assert_eq!(
                        get(&outputs).to_bits(),
                        fast(&outputs).to_bits(),
                        "{}",
                        v.name
                    )
                }
                (_, RealSlot::NotReal) => {
                    assert_ne!(v.var_type(), VarType::Real, "{}", v.name);
                    continue;
                }
                _ => panic!("{}: the slot has another access", v.name),
            }
            let back = slot.variable().expect("a Real row");
            assert!(std::ptr::eq(back, v), "{} leads to {}", v.name, back.name);
        }
        let beyond = VARIABLES.iter().map(|v| v.vr).max().unwrap() + 1;
        for vr in (0..beyond + 10).chain([u32::MAX]) {
            if by_vr(vr).is_none() {
                assert!(matches!(real_slot(vr), RealSlot::NotReal), "vr {vr}");
            }
            // Exactly the Real outputs have a getter.
            let is_output = matches!(real_slot(vr), RealSlot::Output { .. });
            assert_eq!(real_output(vr).is_some(), is_output, "vr {vr}");
        }
    }

    /// Each input's compile-time range accepts exactly what its row's range does: at its
    /// bounds, just inside and outside them, at signed zeros, infinities and NaN.
    #[test]
    fn input_ranges_are_the_rows_ranges() {
        let mut inputs = 0;
        for v in VARIABLES {
            let Access::Input(id, start) = v.access else {
                continue;
            };
            inputs += 1;
            let mut probes = vec![start, 0.0, -0.0, 1.0, -1.0, 1e300, -1e300];
            probes.extend([f64::INFINITY, -f64::INFINITY, f64::NAN]);
            for b in [v.range.min, v.range.max].into_iter().flatten() {
                let (below, above) = (b.value.next_down(), b.value.next_up());
                probes.extend([b.value, below, above]);
            }
            for x in probes {
                assert_eq!(
                    input_range_contains(id, x),
                    v.range.contains(x),
                    "{} at {x}",
                    v.name
                );
            }
        }
        assert_eq!(inputs, super::super::INPUTS, "every input probed");
    }
}
