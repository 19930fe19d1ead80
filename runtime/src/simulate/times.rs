//! The times a run reports, checked: the given ones or an even grid, computed one at a time
//! (a long run at a fine step holds no list of them), with 0 first, where every
//! integration starts.

use super::SimulateError;
use super::options::SimulateOptions;

/// The times to integrate through, ascending from 0.
#[derive(Clone, Copy, Debug)]
pub(super) enum Times<'a> {
    /// `0, step, 2 step, ...`: `count + 1` times, the last clipped to `duration`.
    Even {
        step: f64,
        count: usize,
        duration: f64,
    },
    /// The times given, after a 0 that is not reported when they do not start with it.
    Given { times: &'a [f64], from_zero: bool },
}

impl Times<'_> {
    /// How many times, the unreported 0 included.
    pub(super) fn len(&self) -> usize {
        match *self {
            Times::Even { count, .. } => count + 1,
            Times::Given { times, from_zero } => times.len() + usize::from(!from_zero),
        }
    }

    /// Time `k`.
    pub(super) fn get(&self, k: usize) -> f64 {
        match *self {
            Times::Even { step, duration, .. } => (k as f64 * step).min(duration),
            Times::Given { times, from_zero } => match (from_zero, k) {
                (true, _) => times[k],
                (false, 0) => 0.0,
                (false, _) => times[k - 1],
            },
        }
    }

    /// The last time.
    pub(super) fn end(&self) -> f64 {
        self.get(self.len() - 1)
    }

    /// Whether the first time (0) is reported: not when the given times start after it.
    pub(super) fn reports_zero(&self) -> bool {
        match *self {
            Times::Even { .. } => true,
            Times::Given { from_zero, .. } => from_zero,
        }
    }
}

/// The times to integrate through: `options.times`, checked, or `0, step, ..., duration`,
/// with 0 put first if it is not there (and then not reported).
pub(super) fn output_times(options: &SimulateOptions) -> Result<Times<'_>, SimulateError> {
    let bad = |option: &str, value: f64, requirement| {
        Err(SimulateError::Option {
            option: option.to_string(),
            value,
            requirement,
        })
    };
    let duration = options.duration;
    if !(duration.is_finite() && duration > 0.0) {
        return bad("duration", duration, "must be finite and > 0");
    }
    match &options.times {
        Some(times) => {
            for (i, &t) in times.iter().enumerate() {
                if !(t.is_finite() && (0.0..=duration).contains(&t)) {
                    return bad(&format!("times[{i}]"), t, "must be in [0, duration]");
                }
                if i > 0 && t <= times[i - 1] {
                    return bad(
                        &format!("times[{i}]"),
                        t,
                        "must be after the time before it",
                    );
                }
            }
            // The integration runs from 0; a first reported time after 0 is reached from there.
            let from_zero = times.first() == Some(&0.0);
            Ok(Times::Given { times, from_zero })
        }
        None => {
            let step = options.output_step.unwrap_or(duration / 1000.0);
            if !(step.is_finite() && step > 0.0) {
                return bad("output_step", step, "must be finite and > 0");
            }
            let count = (duration / step * (1.0 - 1e-12)).ceil();
            if count > 1e8 {
                return bad("output_step", step, "must give at most 1e8 reported times");
            }
            Ok(Times::Even {
                step,
                count: count as usize,
                duration,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The grid is the list the times would make written out: `k step` clipped to the
    /// duration, and the given times after a 0 when they do not start with one.
    #[test]
    fn the_times_are_those_written_out() {
        let options = SimulateOptions {
            output_step: Some(0.3),
            ..SimulateOptions::new(1.0)
        };
        let even = output_times(&options).unwrap();
        let got: Vec<f64> = (0..even.len()).map(|k| even.get(k)).collect();
        assert_eq!(got, [0.0, 0.3, 2.0 * 0.3, 3.0 * 0.3, 1.0]);
        assert!(even.reports_zero());
        let given = vec![0.25, 0.5];
        let options = SimulateOptions {
            times: Some(given),
            ..SimulateOptions::new(1.0)
        };
        let after = output_times(&options).unwrap();
        let got: Vec<f64> = (0..after.len()).map(|k| after.get(k)).collect();
        assert_eq!(got, [0.0, 0.25, 0.5]);
        assert_eq!(after.end(), 0.5);
        assert!(!after.reports_zero());
    }
}
