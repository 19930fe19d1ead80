//! Measured sets made in memory, from points, checked as a file's lines are.

use super::{MeasuredError, MeasuredPoint, MeasuredQuantity, MeasuredSet, Problem};
use std::path::PathBuf;

impl MeasuredPoint {
    /// A point of `modulus` (in its set's [`MeasuredQuantity::unit`]) at `frequency_hz`,
    /// without a phase, a standard deviation or a weight.
    pub fn new(frequency_hz: f64, modulus: f64) -> MeasuredPoint {
        MeasuredPoint {
            frequency_hz,
            modulus,
            phase_deg: None,
            sd: None,
            weight: None,
            sd_phase_deg: None,
        }
    }

    /// The point with the phase `phase_deg`, degrees.
    pub fn with_phase(self, phase_deg: f64) -> MeasuredPoint {
        MeasuredPoint {
            phase_deg: Some(phase_deg),
            ..self
        }
    }

    /// The point with the modulus's standard deviation `sd` (its unit).
    pub fn with_sd(self, sd: f64) -> MeasuredPoint {
        MeasuredPoint {
            sd: Some(sd),
            ..self
        }
    }

    /// The point with the relative weight `weight` (in place of a standard deviation).
    pub fn with_weight(self, weight: f64) -> MeasuredPoint {
        MeasuredPoint {
            weight: Some(weight),
            ..self
        }
    }
}

impl MeasuredSet {
    /// The name [`MeasuredSet::from_points`] gives a set as its [`MeasuredSet::path`].
    pub const IN_MEMORY: &'static str = "points";

    /// A set of `quantity` made of `points` in memory, checked as a file's lines are (see
    /// the [module](super)): frequencies positive and strictly increasing, every number
    /// finite, moduli and weights not negative, standard deviations positive, a phase on
    /// every point or none, a phase's standard deviation only with a phase, a standard
    /// deviation or a weight on every point or none, not only zero weights. Its
    /// [`path`](MeasuredSet::path) is [`MeasuredSet::IN_MEMORY`] (set it to name the set
    /// otherwise in a fit's report); an error names the point by its index in `points`.
    ///
    /// ```
    /// use humanvib::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
    ///
    /// let f = [2.0, 4.0, 6.0];
    /// let kg = [60.0, 71.5, 40.2];
    /// let points = f.iter().zip(kg).map(|(&f, m)| MeasuredPoint::new(f, m)).collect();
    /// let set = MeasuredSet::from_points(MeasuredQuantity::ApparentMass, points)?;
    /// assert_eq!(set.points[1].modulus, 71.5);
    ///
    /// let late = vec![MeasuredPoint::new(4.0, 60.0), MeasuredPoint::new(2.0, 71.5)];
    /// let e = MeasuredSet::from_points(MeasuredQuantity::ApparentMass, late).unwrap_err();
    /// assert_eq!(
    ///     e.to_string(),
    ///     "point 1 (from 0): frequency 2 Hz does not exceed the previous 4 Hz; frequencies must be strictly increasing"
    /// );
    /// # Ok::<(), humanvib::measured::MeasuredError>(())
    /// ```
    pub fn from_points(
        quantity: MeasuredQuantity,
        points: Vec<MeasuredPoint>,
    ) -> Result<MeasuredSet, MeasuredError> {
        let at = |index: usize, problem: Problem| MeasuredError::Point { index, problem };
        let Some(first) = points.first() else {
            return Err(MeasuredError::NoPoints);
        };
        let unit = quantity.unit();
        let same = |has: fn(&MeasuredPoint) -> bool, what: String| match points
            .iter()
            .position(|p| has(p) != has(first))
        {
            Some(i) => Err(at(i, Problem::Uneven(what))),
            None => Ok(()),
        };
        same(|p| p.phase_deg.is_some(), "phase_deg".into())?;
        same(|p| p.sd.is_some(), format!("sd_{unit}"))?;
        same(|p| p.weight.is_some(), "weight".into())?;
        same(|p| p.sd_phase_deg.is_some(), "sd_phase_deg".into())?;
        if first.sd.is_some() && first.weight.is_some() {
            return Err(at(0, Problem::DuplicateColumn("weight".into())));
        }
        if first.sd_phase_deg.is_some() && first.phase_deg.is_none() {
            return Err(at(0, Problem::SdPhaseWithoutPhase));
        }
        for (i, p) in points.iter().enumerate() {
            let previous = i.checked_sub(1).map(|k| &points[k]);
            check(p, previous, unit).map_err(|problem| at(i, problem))?;
        }
        if points.iter().all(|p| p.weight == Some(0.0)) {
            return Err(at(points.len() - 1, Problem::AllWeightsZero));
        }
        Ok(MeasuredSet {
            path: PathBuf::from(MeasuredSet::IN_MEMORY),
            quantity,
            points,
            comments: Vec::new(),
        })
    }
}

/// A point's numbers, against the rules of a file's line.
fn check(p: &MeasuredPoint, previous: Option<&MeasuredPoint>, unit: &str) -> Result<(), Problem> {
    let fields = [
        ("frequency_hz".to_string(), Some(p.frequency_hz)),
        (format!("modulus_{unit}"), Some(p.modulus)),
        ("phase_deg".to_string(), p.phase_deg),
        (format!("sd_{unit}"), p.sd),
        ("weight".to_string(), p.weight),
        ("sd_phase_deg".to_string(), p.sd_phase_deg),
    ];
    for (k, (column, value)) in fields.into_iter().enumerate() {
        let Some(v) = value else { continue };
        let text = v.to_string();
        if !v.is_finite() {
            return Err(Problem::NotFinite { column, text });
        }
        match k {
            1 | 4 if v < 0.0 => return Err(Problem::Negative { column, text }),
            0 | 3 | 5 if v <= 0.0 => return Err(Problem::NotPositive { column, text }),
            _ => {}
        }
    }
    if let Some(prev) = previous
        && p.frequency_hz <= prev.frequency_hz
    {
        return Err(Problem::NotIncreasing {
            previous: prev.frequency_hz,
            found: p.frequency_hz,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problem(points: Vec<MeasuredPoint>) -> (usize, Problem) {
        match MeasuredSet::from_points(MeasuredQuantity::Transmissibility, points) {
            Err(MeasuredError::Point { index, problem }) => (index, problem),
            other => panic!("not a point's error: {other:?}"),
        }
    }

    #[test]
    fn points_are_checked_as_a_files_lines_are() {
        let p = MeasuredPoint::new;
        let none = MeasuredSet::from_points(MeasuredQuantity::ApparentMass, vec![]);
        assert_eq!(
            none.unwrap_err().to_string(),
            "no points: a measured set has at least one"
        );
        let (i, e) = problem(vec![p(1.0, 1.0), p(0.5, 1.0)]);
        assert_eq!(i, 1);
        assert_eq!(
            e.to_string(),
            "frequency 0.5 Hz does not exceed the previous 1 Hz; frequencies must be strictly increasing"
        );
        // A file's line is checked field by field before the order: 0 Hz is not positive.
        let (i, e) = problem(vec![p(1.0, 1.0), p(0.0, 1.0)]);
        assert_eq!(
            (i, e.to_string()),
            (1, "frequency_hz 0 must be positive".into())
        );
        let (i, e) = problem(vec![p(-1.0, 1.0)]);
        assert_eq!(
            (i, e.to_string()),
            (0, "frequency_hz -1 must be positive".into())
        );
        let (i, e) = problem(vec![p(1.0, 1.0), p(2.0, -0.5)]);
        assert_eq!((i, e.to_string()), (1, "modulus_1 -0.5 is negative".into()));
        let (i, e) = problem(vec![p(1.0, f64::NAN)]);
        assert_eq!(
            (i, e.to_string()),
            (0, "modulus_1 NaN is not finite".into())
        );
        let (i, e) = problem(vec![p(1.0, 1.0).with_phase(3.0), p(2.0, 1.0)]);
        assert_eq!(i, 1);
        assert_eq!(e, Problem::Uneven("phase_deg".into()));
        let (i, e) = problem(vec![p(1.0, 1.0).with_sd(0.0)]);
        assert_eq!((i, e.to_string()), (0, "sd_1 0 must be positive".into()));
        let zero = |f| p(f, 1.0).with_weight(0.0);
        assert_eq!(
            problem(vec![zero(1.0), zero(2.0)]),
            (1, Problem::AllWeightsZero)
        );
        let both = p(1.0, 1.0).with_sd(0.1).with_weight(1.0);
        assert_eq!(
            problem(vec![both]),
            (0, Problem::DuplicateColumn("weight".into()))
        );
        let e = MeasuredSet::from_points(MeasuredQuantity::ApparentMass, vec![p(2.0, -1.0)])
            .unwrap_err();
        assert_eq!(e.to_string(), "point 0 (from 0): modulus_kg -1 is negative");
    }

    #[test]
    fn a_set_of_points_is_what_its_file_would_read() {
        let text = "frequency_hz,modulus_kg,phase_deg,sd_kg\n0.5,52.1,-1.2,0.8\n1,53,-3,0.9\n";
        let read = super::super::from_str(text, MeasuredSet::IN_MEMORY).unwrap();
        let made = MeasuredSet::from_points(
            MeasuredQuantity::ApparentMass,
            vec![
                MeasuredPoint::new(0.5, 52.1).with_phase(-1.2).with_sd(0.8),
                MeasuredPoint::new(1.0, 53.0).with_phase(-3.0).with_sd(0.9),
            ],
        )
        .unwrap();
        assert_eq!(made, read);
    }
}
