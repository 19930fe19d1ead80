//! The map from the optimizer's unconstrained variables to parameter values, which keeps a
//! positive parameter positive and a bounded one inside its bounds:
//!
//! | bounds | map `p(x)` |
//! | --- | --- |
//! | `lo` and `hi` | `lo + (hi - lo) / (1 + e^-x)` (logistic) |
//! | `lo` only (or 0 for a positive parameter) | `lo + e^x` |
//! | `hi` only | `hi - e^-x` |
//! | none, a parameter that may be negative | `x` |
//!
//! A positive parameter without bounds is therefore fitted in `ln p`: its relative changes
//! are what the optimizer sees, whatever its unit.

/// Bounds of one fitted parameter, SI; `None` is no bound on that side.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Bounds {
    /// The lowest value allowed.
    pub lo: Option<f64>,
    /// The highest value allowed.
    pub hi: Option<f64>,
}

/// How one parameter is mapped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Map {
    Logistic { lo: f64, hi: f64 },
    Above(f64),
    Below(f64),
    Free,
}

impl Map {
    /// The map of a parameter with `bounds`, positive or not.
    pub(crate) fn new(bounds: Bounds, positive: bool) -> Map {
        let lo = match (bounds.lo, positive) {
            (Some(l), true) => Some(l.max(0.0)),
            (None, true) => Some(0.0),
            (l, false) => l,
        };
        match (lo, bounds.hi) {
            (Some(lo), Some(hi)) => Map::Logistic { lo, hi },
            (Some(lo), None) => Map::Above(lo),
            (None, Some(hi)) => Map::Below(hi),
            (None, None) => Map::Free,
        }
    }

    /// `p(x)`.
    pub(crate) fn value(self, x: f64) -> f64 {
        match self {
            Map::Logistic { lo, hi } => lo + (hi - lo) / (1.0 + (-x).exp()),
            Map::Above(lo) => lo + x.exp(),
            Map::Below(hi) => hi - (-x).exp(),
            Map::Free => x,
        }
    }

    /// `dp/dx`.
    pub(crate) fn slope(self, x: f64) -> f64 {
        match self {
            Map::Logistic { lo, hi } => {
                let s = 1.0 / (1.0 + (-x).exp());
                (hi - lo) * s * (1.0 - s)
            }
            Map::Above(_) => x.exp(),
            Map::Below(_) => (-x).exp(),
            Map::Free => 1.0,
        }
    }

    /// `x(p)`, for a `p` strictly inside the bounds.
    pub(crate) fn inverse(self, p: f64) -> Option<f64> {
        let x = match self {
            Map::Logistic { lo, hi } if p > lo && p < hi => {
                let s = (p - lo) / (hi - lo);
                (s / (1.0 - s)).ln()
            }
            Map::Above(lo) if p > lo => (p - lo).ln(),
            Map::Below(hi) if p < hi => -(hi - p).ln(),
            Map::Free => p,
            _ => return None,
        };
        Some(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_map_inverts_and_its_slope_is_its_derivative() {
        let maps = [
            Map::Logistic { lo: 2.0, hi: 5.0 },
            Map::Above(1.0),
            Map::Below(-3.0),
            Map::Free,
        ];
        for map in maps {
            for x in [-2.0, -0.3, 0.0, 0.7, 3.0] {
                let p = map.value(x);
                assert!(
                    (map.inverse(p).unwrap() - x).abs() < 1e-12,
                    "{map:?} at {x}"
                );
                let h = 1e-6;
                let numeric = (map.value(x + h) - map.value(x - h)) / (2.0 * h);
                assert!((map.slope(x) - numeric).abs() < 1e-8 * numeric.abs().max(1.0));
            }
        }
        assert_eq!(Map::new(Bounds::default(), true), Map::Above(0.0));
        assert_eq!(Map::new(Bounds::default(), false), Map::Free);
        assert_eq!(Map::Above(1.0).inverse(0.5), None);
        assert_eq!(Map::Logistic { lo: 2.0, hi: 5.0 }.inverse(5.0), None);
    }
}
