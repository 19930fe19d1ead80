//! What a fit's numbers do not say by themselves: that it stopped on its iteration limit,
//! that a parameter ran off (to a bound, or by a factor of a million from its start), that
//! two parameters are correlated too closely to be told apart, or that one became
//! non-identifiable during the fit. Each finding is a [`Warning`] naming its parameters;
//! a fit that stopped on its limit or has a parameter that ran off did not converge.

use super::lm::Stop;
use super::transform::Map;
use nalgebra::DMatrix;

/// The factor from its start beyond which a parameter has run off (and its inverse, towards
/// zero or a bound).
pub const RUN_OFF: f64 = 1e6;

/// The magnitude of a correlation above which two parameters are reported as inseparable.
pub const CORRELATED: f64 = 0.999;

/// The number of standard deviations below the count noise gives at which a data set's
/// runs of residuals of one sign are [`Finding::Systematic`]: with `n₊` residuals above
/// the data and `n₋` below (`n = n₊ + n₋`, at least [`SYSTEMATIC_POINTS`]), independent
/// noise gives `μ = 1 + 2 n₊ n₋ / n` runs with variance `(μ - 1)(μ - 2) / (n - 1)`
/// (Wald and Wolfowitz's runs test); fewer than `μ - 4σ` runs, or one sign only, is
/// systematic (by chance about once in 30 000 fits).
pub const SYSTEMATIC: f64 = 4.0;

/// The fewest residuals of a data set (modulus, or phase) whose runs are counted.
pub const SYSTEMATIC_POINTS: usize = 20;

/// What a [`Warning`] found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Finding {
    /// The reported fit stopped on its iteration limit.
    IterationLimit,
    /// A parameter ended at one of its bounds (closer to it than 1e-6 of its start's
    /// distance).
    AtBound,
    /// A parameter ran off: to 1e-6 or 1e6 times its start (a positive one), or beyond 1e6
    /// times its start's magnitude.
    RanOff,
    /// Two parameters correlated above [`CORRELATED`] in magnitude.
    Correlated,
    /// Parameters the data no longer determine at the optimum (see
    /// [`super::FitError::NotIdentifiable`] for the test).
    NotIdentifiable,
    /// A data set's residuals keep their sign over runs of neighbouring frequencies, far
    /// longer than noise gives (see [`SYSTEMATIC`]): the fit stopped where the model does
    /// not follow the data, at a local minimum (another start may find a lower one) or
    /// where the model cannot follow them.
    Systematic,
}

impl Finding {
    /// The JSON `kind`.
    pub fn name(self) -> &'static str {
        match self {
            Finding::IterationLimit => "iteration-limit",
            Finding::AtBound => "at-bound",
            Finding::RanOff => "ran-off",
            Finding::Correlated => "correlated",
            Finding::NotIdentifiable => "not-identifiable",
            Finding::Systematic => "systematic",
        }
    }

    /// Whether a fit with this finding did not converge.
    pub fn unconverged(self) -> bool {
        matches!(
            self,
            Finding::IterationLimit | Finding::AtBound | Finding::RanOff
        )
    }
}

/// One finding about a fit, in words, naming its parameters.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Warning {
    /// What was found.
    pub finding: Finding,
    /// The parameters it concerns (none for the iteration limit).
    pub parameters: Vec<String>,
    /// In words, with the numbers.
    pub message: String,
}

/// One free parameter as the verdict sees it.
pub(crate) struct Judged<'a> {
    pub name: &'a str,
    pub unit: &'a str,
    pub map: Map,
    pub start: f64,
    pub fitted: f64,
}

/// The warnings of a fit that stopped for `stop`, with its parameters `params` and their
/// correlation matrix.
pub(crate) fn warnings(stop: Stop, params: &[Judged], correlation: &DMatrix<f64>) -> Vec<Warning> {
    let mut out = Vec::new();
    if stop == Stop::MaxIterations {
        out.push(Warning {
            finding: Finding::IterationLimit,
            parameters: vec![],
            message: "the fit stopped on its iteration limit, not at a minimum".into(),
        });
    }
    out.extend(params.iter().filter_map(ran_off));
    for a in 0..params.len() {
        for b in a + 1..params.len() {
            let c = correlation[(a, b)];
            if c.abs() > CORRELATED {
                out.push(Warning {
                    finding: Finding::Correlated,
                    parameters: vec![params[a].name.to_string(), params[b].name.to_string()],
                    message: format!(
                        "`{}` and `{}` are correlated {c:.4}: the data determine a \
                         combination of them, not each",
                        params[a].name, params[b].name
                    ),
                });
            }
        }
    }
    out
}

/// The warnings of parameters not identifiable at the optimum: `unused`, on which the data
/// no longer depend, and `groups` that act only together there.
pub(crate) fn unidentified(unused: &[String], groups: &[Vec<String>]) -> Vec<Warning> {
    let names = |g: &[String]| {
        g.iter()
            .map(|n| format!("`{n}`"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let tail = "unbounded standard error and interval; the others' are those with it held at \
                its fitted value";
    let mut out: Vec<Warning> = unused
        .iter()
        .map(|n| Warning {
            finding: Finding::NotIdentifiable,
            parameters: vec![n.clone()],
            message: format!("the data do not depend on `{n}` at the optimum: {tail}"),
        })
        .collect();
    out.extend(groups.iter().map(|g| Warning {
        finding: Finding::NotIdentifiable,
        parameters: g.clone(),
        message: format!(
            "{} act only together at the optimum (the data determine a combination of them, \
             not each): {tail}",
            names(g)
        ),
    }));
    out
}

/// The runs of one sign in `residuals` (zeros left out), and whether there are too few for
/// noise ([`SYSTEMATIC`]); `None` for fewer than [`SYSTEMATIC_POINTS`].
pub(crate) fn runs(residuals: impl Iterator<Item = f64>) -> Option<(usize, f64, bool)> {
    let signs: Vec<bool> = residuals.filter(|r| *r != 0.0).map(|r| r > 0.0).collect();
    let n = signs.len();
    if n < SYSTEMATIC_POINTS {
        return None;
    }
    let count = 1 + signs.windows(2).filter(|w| w[0] != w[1]).count();
    let above = signs.iter().filter(|&&s| s).count() as f64;
    let below = n as f64 - above;
    let mean = 1.0 + 2.0 * above * below / n as f64;
    let variance = (mean - 1.0) * (mean - 2.0) / (n as f64 - 1.0);
    let few = count == 1 || (count as f64) < mean - SYSTEMATIC * variance.max(0.0).sqrt();
    Some((count, mean, few))
}

/// The warning of a data set at `path` whose `what` residuals (`modulus` or `phase`) ran
/// in `count` runs of one sign where noise gives `mean`.
pub(crate) fn systematic(path: &str, what: &str, count: usize, mean: f64) -> Warning {
    Warning {
        finding: Finding::Systematic,
        parameters: vec![],
        message: format!(
            "the {what} residuals of `{path}` are systematic ({count} runs of one sign where \
             noise gives {mean:.0}): the model does not follow these data; the fit stopped \
             at a local minimum (try other starting values) or the model cannot follow them"
        ),
    }
}

/// A parameter at a bound or run off, in words.
fn ran_off(p: &Judged) -> Option<Warning> {
    let (v, s, u) = (p.fitted, p.start, p.unit);
    let at = |bound: f64, side: &str| Warning {
        finding: Finding::AtBound,
        parameters: vec![p.name.to_string()],
        message: format!(
            "`{}` ended at {v:.4e} {u}, at its {side} bound {bound:e} {u}",
            p.name
        ),
    };
    let off = |how: String| Warning {
        finding: Finding::RanOff,
        parameters: vec![p.name.to_string()],
        message: format!(
            "`{}` ran off to {v:.4e} {u}, {how} its start {s:e} {u}: the data do not hold it",
            p.name
        ),
    };
    let near = |bound: f64| (v - bound).abs() <= (s - bound).abs() / RUN_OFF;
    match p.map {
        Map::Logistic { lo, .. } if near(lo) => Some(at(lo, "lower")),
        Map::Logistic { hi, .. } if near(hi) => Some(at(hi, "upper")),
        Map::Above(lo) if lo == 0.0 && v <= s / RUN_OFF => Some(off("below 1e-6 times".into())),
        Map::Above(lo) if near(lo) => Some(at(lo, "lower")),
        Map::Above(lo) if v - lo >= RUN_OFF * (s - lo) => Some(off("above 1e6 times".into())),
        Map::Below(hi) if near(hi) => Some(at(hi, "upper")),
        Map::Below(hi) if hi - v >= RUN_OFF * (hi - s) => {
            Some(off("below its bound by 1e6 times the distance of".into()))
        }
        Map::Free if s != 0.0 && v.abs() >= RUN_OFF * s.abs() => {
            Some(off("above 1e6 times the magnitude of".into()))
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn judged(map: Map, start: f64, fitted: f64) -> Judged<'static> {
        Judged {
            name: "p",
            unit: "N/m",
            map,
            start,
            fitted,
        }
    }

    fn finding(map: Map, start: f64, fitted: f64) -> Option<Finding> {
        ran_off(&judged(map, start, fitted)).map(|w| w.finding)
    }

    /// Each side of each rule, just inside and just outside.
    #[test]
    fn a_parameter_runs_off_past_a_million_times_its_start_or_to_a_bound() {
        let positive = Map::Above(0.0);
        assert_eq!(finding(positive, 1e3, 1.01e9), Some(Finding::RanOff));
        assert_eq!(finding(positive, 1e3, 0.99e9), None);
        assert_eq!(finding(positive, 1e3, 0.99e-3), Some(Finding::RanOff));
        assert_eq!(finding(positive, 1e3, 1.01e-3), None);
        let bounded = Map::Logistic { lo: 10.0, hi: 20.0 };
        assert_eq!(finding(bounded, 15.0, 10.0 + 4e-6), Some(Finding::AtBound));
        assert_eq!(finding(bounded, 15.0, 10.0 + 6e-6), None);
        assert_eq!(finding(bounded, 15.0, 20.0 - 4e-6), Some(Finding::AtBound));
        assert_eq!(
            finding(Map::Above(5.0), 6.0, 5.0 + 0.9e-6),
            Some(Finding::AtBound)
        );
        assert_eq!(
            finding(Map::Below(5.0), 4.0, 5.0 - 0.9e-6),
            Some(Finding::AtBound)
        );
        assert_eq!(
            finding(Map::Below(5.0), 4.0, 5.0 - 1.1e6),
            Some(Finding::RanOff)
        );
        assert_eq!(finding(Map::Free, -2.0, 2.1e6), Some(Finding::RanOff));
        assert_eq!(finding(Map::Free, -2.0, 1.9e6), None);
        let w = ran_off(&judged(positive, 1e3, 6.1e17)).unwrap();
        assert!(
            w.message.contains("`p` ran off to 6.1000e17 N/m"),
            "{}",
            w.message
        );
    }

    #[test]
    fn the_iteration_limit_and_close_correlations_are_found() {
        let params = [
            judged(Map::Above(0.0), 1.0, 2.0),
            Judged {
                name: "q",
                ..judged(Map::Above(0.0), 1.0, 2.0)
            },
        ];
        let c = |r: f64| DMatrix::from_row_slice(2, 2, &[1.0, r, r, 1.0]);
        let w = warnings(Stop::MaxIterations, &params, &c(-0.9995));
        assert_eq!(w.len(), 2);
        assert_eq!(w[0].finding, Finding::IterationLimit);
        assert!(w[0].finding.unconverged() && !w[1].finding.unconverged());
        assert_eq!(w[1].parameters, ["p", "q"]);
        assert!(warnings(Stop::SmallStep, &params, &c(0.998)).is_empty());
    }
}
