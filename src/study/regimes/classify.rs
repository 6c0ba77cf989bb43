//! The regime of a settled run, from its time fractions and severity: a jammed bit, then a
//! bit off bottom all the window, then bit bounce, then stick-slip, then riding on the depth-of-cut limit, then an oscillation in
//! full contact, else steady. Ordered rules: a new class is one more row. One place for the
//! thresholds: the maps, the studies and the sweeps all classify here.

use crate::measures::Summary;
use plotters::style::RGBColor;

/// A time fraction above this counts (stick, the depth-of-cut limit, a jammed bit), -.
pub const FRACTION: f64 = 1e-3;
/// An off-bottom time fraction above this is bit bounce, -: a bit that leaves the rock for
/// single steps now and then (a coarse step landing a step late) is not bouncing.
pub const BOUNCE: f64 = 1e-2;
/// A stick-slip severity above this, without stick or lift-off, is a limit cycle, -.
pub const SEVERITY: f64 = 0.02;
/// An off-bottom time fraction above this is a bit that never drills, not bit bounce, -
/// (the threshold of the run's warning, `driver::trust`).
pub const OFF_BOTTOM: f64 = crate::driver::trust::OFF_BOTTOM;

/// What a settled run does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// The bit is stuck while the pipe's torque exceeds what its laws can resist at rest:
    /// a defect of the model, never a drilling regime (`Summary::jammed_fraction`).
    Jammed,
    /// The stationary state (or an oscillation below [`SEVERITY`]).
    Steady,
    /// A limit cycle in full contact, no stick, no lift-off (the axial regenerative cycle).
    Oscillating,
    /// Torsional stick-slip: the bit stops.
    StickSlip,
    /// Bit bounce: the bit leaves the rock.
    BitBounce,
    /// The bit body rides on the rock at the depth-of-cut limit (`docs/model.md` 11).
    DocLimited,
    /// The bit hangs off bottom (nearly) all the window: nothing is drilled.
    OffBottom,
}

impl Regime {
    /// All regimes in the order of [`Regime::index`].
    pub const ALL: [Regime; 7] = [
        Regime::Jammed,
        Regime::Steady,
        Regime::Oscillating,
        Regime::StickSlip,
        Regime::BitBounce,
        Regime::DocLimited,
        Regime::OffBottom,
    ];
    /// Name for tables and legends.
    pub fn label(&self) -> &'static str {
        match self {
            Regime::Jammed => "jammed",
            Regime::Steady => "steady",
            Regime::Oscillating => "oscillating",
            Regime::StickSlip => "stick-slip",
            Regime::BitBounce => "bit bounce",
            Regime::DocLimited => "doc-limited",
            Regime::OffBottom => "off bottom",
        }
    }
    /// Position in [`Regime::ALL`].
    pub fn index(&self) -> usize {
        Regime::ALL.iter().position(|r| r == self).expect("listed")
    }
    pub(crate) fn colour(&self) -> RGBColor {
        match self {
            Regime::Jammed => RGBColor(255, 0, 255),
            Regime::Steady => RGBColor(120, 190, 120),
            Regime::Oscillating => RGBColor(240, 200, 80),
            Regime::StickSlip => RGBColor(210, 60, 50),
            Regime::BitBounce => RGBColor(90, 80, 200),
            Regime::DocLimited => RGBColor(60, 60, 60),
            Regime::OffBottom => RGBColor(170, 170, 170),
        }
    }
}

/// A predicate on a settled window.
type Rule = fn(&Summary) -> bool;

/// The classifier: the first rule that holds names the regime, else steady.
const RULES: &[(Regime, Rule)] = &[
    (Regime::Jammed, |s| s.jammed_fraction > FRACTION),
    (Regime::OffBottom, |s| s.off_bottom_fraction > OFF_BOTTOM),
    (Regime::BitBounce, |s| s.off_bottom_fraction > BOUNCE),
    (Regime::StickSlip, |s| s.stick_fraction > FRACTION),
    (Regime::DocLimited, |s| s.doc_limited_fraction > FRACTION),
    (Regime::Oscillating, |s| s.severity > SEVERITY),
];

/// The regime of a settled window.
pub fn classify(s: &Summary) -> Regime {
    RULES
        .iter()
        .find(|(_, holds)| holds(s))
        .map_or(Regime::Steady, |r| r.0)
}
