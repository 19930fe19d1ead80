//! The comfort reactions of ISO 2631-1, Annex C.

use super::WeightingError;
use std::fmt;

/// A reaction to vibration comfort in public transport (ISO 2631-1, Annex C).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ComfortReaction {
    /// `a_w < 0.315 m/s²`.
    NotUncomfortable,
    /// `0.315 ≤ a_w ≤ 0.63 m/s²`.
    ALittleUncomfortable,
    /// `0.5 ≤ a_w ≤ 1 m/s²`.
    FairlyUncomfortable,
    /// `0.8 ≤ a_w ≤ 1.6 m/s²`.
    Uncomfortable,
    /// `1.25 ≤ a_w ≤ 2.5 m/s²`.
    VeryUncomfortable,
    /// `a_w > 2 m/s²`.
    ExtremelyUncomfortable,
}

impl ComfortReaction {
    /// Every reaction, from the mildest.
    pub const ALL: [ComfortReaction; 6] = [
        ComfortReaction::NotUncomfortable,
        ComfortReaction::ALittleUncomfortable,
        ComfortReaction::FairlyUncomfortable,
        ComfortReaction::Uncomfortable,
        ComfortReaction::VeryUncomfortable,
        ComfortReaction::ExtremelyUncomfortable,
    ];

    /// The standard's wording, e.g. `a little uncomfortable`.
    pub fn description(self) -> &'static str {
        match self {
            ComfortReaction::NotUncomfortable => "not uncomfortable",
            ComfortReaction::ALittleUncomfortable => "a little uncomfortable",
            ComfortReaction::FairlyUncomfortable => "fairly uncomfortable",
            ComfortReaction::Uncomfortable => "uncomfortable",
            ComfortReaction::VeryUncomfortable => "very uncomfortable",
            ComfortReaction::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }

    /// The range of `a_w`, m/s²: lower and upper bound, `None` where it is open (the first
    /// range excludes 0.315, the last excludes 2; the others include their bounds).
    pub fn range(self) -> (Option<f64>, Option<f64>) {
        match self {
            ComfortReaction::NotUncomfortable => (None, Some(0.315)),
            ComfortReaction::ALittleUncomfortable => (Some(0.315), Some(0.63)),
            ComfortReaction::FairlyUncomfortable => (Some(0.5), Some(1.0)),
            ComfortReaction::Uncomfortable => (Some(0.8), Some(1.6)),
            ComfortReaction::VeryUncomfortable => (Some(1.25), Some(2.5)),
            ComfortReaction::ExtremelyUncomfortable => (Some(2.0), None),
        }
    }

    fn contains(self, a_w: f64) -> bool {
        match self.range() {
            (None, Some(hi)) => a_w < hi,
            (Some(lo), None) => a_w > lo,
            (Some(lo), Some(hi)) => (lo..=hi).contains(&a_w),
            (None, None) => true,
        }
    }
}

impl fmt::Display for ComfortReaction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.description())
    }
}

/// The reactions whose ranges contain `a_w`, mildest first.
pub(super) fn reactions_of(a_w: f64) -> Vec<ComfortReaction> {
    ComfortReaction::ALL
        .into_iter()
        .filter(|r| r.contains(a_w))
        .collect()
}

/// Every comfort reaction whose range contains `a_w` (m/s², finite, `>= 0`), mildest
/// first: the standard's ranges overlap, so a value may have two.
pub fn comfort_reactions(a_w: f64) -> Result<Vec<ComfortReaction>, WeightingError> {
    if !(a_w.is_finite() && a_w >= 0.0) {
        return Err(WeightingError::InvalidValue { value: a_w });
    }
    Ok(reactions_of(a_w))
}
