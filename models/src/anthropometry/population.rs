//! Populations: many subjects through one model, in parallel, and their statistics.

use super::chain::{Chain, ChainModel, ChainSettings, FrequencyError};
use super::dimensions::{Anthropometry, Dimension, DimensionKind};
use super::segments::{GirthRadii, Truncation};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;
use std::fmt;

/// Subjects per unit of parallel work: the progress callback runs once per chunk.
const CHUNK: usize = 64;

/// The natural frequencies (Hz, ascending) of `model` for every subject, computed in
/// parallel (rayon's global pool), in the subjects' order, with [`Truncation::Printed`].
///
/// ```
/// use humanvib_models::anthropometry::{population_frequencies, Anthropometry, ChainModel};
///
/// let subjects = vec![Anthropometry::indian_male_50(); 3];
/// let f = population_frequencies(&subjects, ChainModel::Thesis9Dof);
/// assert_eq!(f.len(), 3);
/// assert_eq!(f[0].as_ref().unwrap().len(), 9);
/// ```
pub fn population_frequencies(
    subjects: &[Anthropometry],
    model: ChainModel,
) -> Vec<Result<Vec<f64>, FrequencyError>> {
    population_frequencies_with(subjects, model, Truncation::Printed, |_| {})
}

/// As [`population_frequencies`], with the chain's settings (a [`Truncation`] alone, or
/// [`ChainSettings`] with the girth radii too) and a progress
/// callback. `progress(k)` is called from the worker threads, each time with the number of
/// subjects finished since its previous call (at most 64); the calls add up to
/// `subjects.len()`. An `indicatif::ProgressBar` fits as `|k| bar.inc(k as u64)`.
///
/// ```
/// use humanvib_models::anthropometry::{
///     population_frequencies_with, Anthropometry, ChainModel, Truncation,
/// };
/// use std::sync::atomic::{AtomicUsize, Ordering};
///
/// let subjects = vec![Anthropometry::indian_male_50(); 100];
/// let done = AtomicUsize::new(0);
/// let f = population_frequencies_with(&subjects, ChainModel::Thesis11Dof, Truncation::Printed, |k| {
///     done.fetch_add(k, Ordering::Relaxed);
/// });
/// assert_eq!(done.into_inner(), 100);
/// assert!(f.iter().all(|r| r.as_ref().is_ok_and(|v| v.len() == 11)));
/// ```
pub fn population_frequencies_with(
    subjects: &[Anthropometry],
    model: ChainModel,
    settings: impl Into<ChainSettings>,
    progress: impl Fn(usize) + Sync,
) -> Vec<Result<Vec<f64>, FrequencyError>> {
    let ChainSettings {
        truncation,
        girth_radii,
    } = settings.into();
    subjects
        .par_chunks(CHUNK)
        .flat_map_iter(|chunk| {
            let out: Vec<_> = chunk
                .iter()
                .map(|s| subject_frequencies(model, &Chain::with(s, truncation, girth_radii)))
                .collect();
            progress(chunk.len());
            out
        })
        .collect()
}

/// One subject's frequencies: what [`ChainModel::frequencies_hz`] gives, to rounding, with
/// the same errors, through the generated `mass_and_stiffness()` (M and K from straight-line
/// code specialized to the operating point, eigenvalues without eigenvectors) instead of the
/// full `linearize()` and `modes()`.
fn subject_frequencies(model: ChainModel, chain: &Chain) -> Result<Vec<f64>, FrequencyError> {
    Ok(model.mass_and_stiffness(chain)?.frequencies_hz()?)
}

/// A spread refused by [`Spread`]'s constructors.
///
/// ```
/// use humanvib_models::anthropometry::{Dimension, Spread};
///
/// let e = Spread::default().with(Dimension::L3, -0.1).unwrap_err();
/// assert_eq!(e.dimension, Some(Dimension::L3));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InvalidSpread {
    /// The dimension whose coefficient of variation is refused, if any one.
    pub dimension: Option<Dimension>,
    /// The refused value.
    pub cv: f64,
}

impl fmt::Display for InvalidSpread {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.dimension {
            Some(d) => write!(
                f,
                "coefficient of variation of {d} must be in [0, 1), got {}",
                self.cv
            ),
            None => write!(
                f,
                "a coefficient of variation must be in [0, 1), got {}",
                self.cv
            ),
        }
    }
}

impl std::error::Error for InvalidSpread {}

/// How sampled subjects spread around their base subject: each dimension independently
/// normal, with mean the base value and standard deviation `cv` times it. Draws that come
/// out zero or negative are drawn again (a 1-in-10^6 event at cv = 0.2).
///
/// The default is cv = 0.05 on every dimension.
///
/// ```
/// use humanvib_models::anthropometry::{Dimension, Spread};
///
/// assert_eq!(Spread::default().cv(Dimension::L1), 0.05);
/// let s = Spread::by_kind(0.04, 0.08)?;
/// assert_eq!((s.cv(Dimension::L1), s.cv(Dimension::L9)), (0.04, 0.08));
/// assert!(Spread::uniform(1.5).is_err());
/// # Ok::<(), humanvib_models::anthropometry::InvalidSpread>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    cv: [f64; 33],
}

fn check_cv(dimension: Option<Dimension>, cv: f64) -> Result<f64, InvalidSpread> {
    if (0.0..1.0).contains(&cv) {
        Ok(cv)
    } else {
        Err(InvalidSpread { dimension, cv })
    }
}

impl Default for Spread {
    fn default() -> Self {
        Spread { cv: [0.05; 33] }
    }
}

impl Spread {
    /// The same coefficient of variation on every dimension (0 <= cv < 1).
    pub fn uniform(cv: f64) -> Result<Self, InvalidSpread> {
        Ok(Spread {
            cv: [check_cv(None, cv)?; 33],
        })
    }

    /// One coefficient for the lengths, another for girths, breadths and depths.
    pub fn by_kind(length_cv: f64, cross_section_cv: f64) -> Result<Self, InvalidSpread> {
        let (l, w) = (
            check_cv(None, length_cv)?,
            check_cv(None, cross_section_cv)?,
        );
        Ok(Spread {
            cv: Dimension::ALL.map(|d| match d.kind() {
                DimensionKind::Length => l,
                _ => w,
            }),
        })
    }

    /// The same spread with one dimension's coefficient replaced.
    pub fn with(mut self, d: Dimension, cv: f64) -> Result<Self, InvalidSpread> {
        self.cv[d.index()] = check_cv(Some(d), cv)?;
        Ok(self)
    }

    /// A dimension's coefficient of variation.
    pub fn cv(&self, d: Dimension) -> f64 {
        self.cv[d.index()]
    }
}

/// `n` subjects drawn around `base` with `spread`, reproducibly from `seed` (ChaCha8).
///
/// Subjects are drawn one after the other, dimensions in `L1` ... `L33` order, so the
/// first k subjects of a larger sample with the same seed are the same. Subject i is named
/// `<base>#<i>` (from 0), and its body mass is the base's times the ratio of the segments'
/// masses.
///
/// ```
/// use humanvib_models::anthropometry::{sample_subjects, Anthropometry, Spread};
///
/// let base = Anthropometry::indian_male_50();
/// let a = sample_subjects(&base, 5, &Spread::default(), 7);
/// let b = sample_subjects(&base, 3, &Spread::default(), 7);
/// assert_eq!(&a[..3], &b[..]);
/// assert_eq!(a[4].name(), "indian-male-50#4");
/// assert_ne!(a[0], base);
/// ```
pub fn sample_subjects(
    base: &Anthropometry,
    n: usize,
    spread: &Spread,
    seed: u64,
) -> Vec<Anthropometry> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let base_mass = Chain::new(base, Truncation::Printed).segment_mass_kg();
    (0..n)
        .map(|i| {
            let dims = Dimension::ALL.map(|d| {
                let (mean, cv) = (base.get(d), spread.cv(d));
                loop {
                    let z: f64 = StandardNormal.sample(&mut rng);
                    let v = mean * (1.0 + cv * z);
                    if v > 0.0 {
                        break v;
                    }
                }
            });
            let s = Anthropometry::from_parts(format!("{}#{i}", base.name()), 1.0, dims);
            let mass = Chain::new(&s, Truncation::Printed).segment_mass_kg();
            s.with_body_mass(base.body_mass_kg() * mass / base_mass)
                .unwrap_or_else(|_| base.clone())
        })
        .collect()
}

/// Statistics of one mode's frequency over a population, Hz (see
/// [`frequency_statistics`]).
///
/// ```
/// use humanvib_models::anthropometry::frequency_statistics;
///
/// let s = &frequency_statistics(&[vec![1.0], vec![2.0], vec![3.0]])[0];
/// assert_eq!((s.mode, s.count, s.mean_hz, s.std_dev_hz), (1, 3, 2.0, 1.0));
/// assert_eq!((s.p5_hz, s.p95_hz), (1.1, 2.9));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ModeStatistics {
    /// The mode, from 1 (the lowest).
    pub mode: usize,
    /// Number of subjects.
    pub count: usize,
    /// Mean.
    pub mean_hz: f64,
    /// Sample standard deviation (divisor n - 1; 0 for a single subject).
    pub std_dev_hz: f64,
    /// 5th percentile.
    pub p5_hz: f64,
    /// 95th percentile.
    pub p95_hz: f64,
    /// Smallest.
    pub min_hz: f64,
    /// Largest.
    pub max_hz: f64,
}

/// The p-th quantile (0 <= p <= 1) of sorted values, by linear interpolation between
/// order statistics at h = (n - 1) p (Hyndman and Fan's type 7: R's default, NumPy's
/// `linear`, a spreadsheet's PERCENTILE.INC).
///
/// ```
/// use humanvib_models::anthropometry::percentile;
///
/// assert_eq!(percentile(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.05), 1.2);
/// assert_eq!(percentile(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.5), 3.0);
/// assert!(percentile(&[], 0.5).is_nan());
/// ```
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    if n == 0 {
        return f64::NAN;
    }
    let h = (n - 1) as f64 * p.clamp(0.0, 1.0);
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(n - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// Per-mode statistics of a population's frequencies (one `Vec` per subject, ascending, as
/// [`population_frequencies`] gives them). Mode i is each subject's i-th lowest frequency;
/// with fewer frequencies in some vectors, only the modes that all have are summarized.
///
/// ```
/// use humanvib_models::anthropometry::frequency_statistics;
///
/// let s = frequency_statistics(&[vec![10.0, 20.0], vec![12.0, 20.0]]);
/// assert_eq!((s[0].mean_hz, s[1].std_dev_hz), (11.0, 0.0));
/// assert!((s[0].std_dev_hz - 2f64.sqrt()).abs() < 1e-15);
/// ```
pub fn frequency_statistics(samples: &[Vec<f64>]) -> Vec<ModeStatistics> {
    let modes = samples.iter().map(Vec::len).min().unwrap_or(0);
    let n = samples.len();
    (0..modes)
        .map(|mode| {
            let mut v: Vec<f64> = samples.iter().map(|f| f[mode]).collect();
            v.sort_by(f64::total_cmp);
            // Shifted by the smallest value: exact for identical values, and no
            // cancellation when the spread is small beside the mean.
            let x0 = v[0];
            let mean = x0 + v.iter().map(|x| x - x0).sum::<f64>() / n as f64;
            let ss: f64 = v.iter().map(|x| (x - mean) * (x - mean)).sum();
            let std_dev = if n > 1 {
                (ss / (n - 1) as f64).sqrt()
            } else {
                0.0
            };
            ModeStatistics {
                mode: mode + 1,
                count: n,
                mean_hz: mean,
                std_dev_hz: std_dev,
                p5_hz: percentile(&v, 0.05),
                p95_hz: percentile(&v, 0.95),
                min_hz: v[0],
                max_hz: v[n - 1],
            }
        })
        .collect()
}

/// What `humanvib population` runs: `subjects` sampled around `base` with `spread` from
/// `seed`, through `model`.
///
/// ```
/// use humanvib_models::anthropometry::{PopulationConfig, ChainModel};
///
/// let c = PopulationConfig { subjects: 10_000, seed: 7, ..Default::default() };
/// assert_eq!(c.model, ChainModel::Thesis11Dof);
/// assert_eq!(c.base.name(), "indian-male-50");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PopulationConfig {
    /// The subject the population spreads around.
    pub base: Anthropometry,
    /// How many subjects.
    pub subjects: usize,
    /// Seed of the sampling.
    pub seed: u64,
    /// The model.
    pub model: ChainModel,
    /// The spread of the dimensions.
    pub spread: Spread,
    /// The truncation integral of the stiffnesses.
    pub truncation: Truncation,
    /// How the girth radii are taken.
    pub girth_radii: GirthRadii,
}

impl Default for PopulationConfig {
    /// 1000 subjects around `indian-male-50`, seed 0, `thesis-11dof`, 5 % spread, I = 3.66,
    /// girth radii as printed.
    fn default() -> Self {
        PopulationConfig {
            base: Anthropometry::indian_male_50(),
            subjects: 1000,
            seed: 0,
            model: ChainModel::Thesis11Dof,
            spread: Spread::default(),
            truncation: Truncation::Printed,
            girth_radii: GirthRadii::Printed,
        }
    }
}

/// A subject whose frequencies could not be computed.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PopulationFailure {
    /// Its index in the sample.
    pub subject: usize,
    /// Why.
    pub error: String,
}

/// The result of [`run_population`]: serializable for `--json`, `Display` for text.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PopulationSummary {
    /// The model's name.
    pub model: &'static str,
    /// The base subject's name.
    pub base: String,
    /// Subjects sampled.
    pub subjects: usize,
    /// The seed.
    pub seed: u64,
    /// The coefficient of variation of each dimension, `L1` ... `L33`.
    pub spread_cv: Vec<f64>,
    /// `printed` or `exact`.
    pub truncation: &'static str,
    /// The truncation integral I used.
    pub truncation_log: f64,
    /// `printed` (girth radii rounded to 0.01 cm) or `exact`.
    pub girth_radii: &'static str,
    /// Subjects whose frequencies were computed.
    pub succeeded: usize,
    /// The first (at most 10) subjects that failed.
    pub failures: Vec<PopulationFailure>,
    /// Number of subjects that failed.
    pub failed: usize,
    /// Per-mode statistics over the subjects that succeeded.
    pub modes: Vec<ModeStatistics>,
}

/// Samples the population of `config`, computes its frequencies in parallel and
/// summarizes them per mode; `progress` as in [`population_frequencies_with`].
///
/// ```
/// use humanvib_models::anthropometry::{run_population, PopulationConfig, ChainModel};
///
/// let config = PopulationConfig { subjects: 50, seed: 1, model: ChainModel::Thesis9Dof, ..Default::default() };
/// let summary = run_population(&config, |_| {});
/// assert_eq!((summary.succeeded, summary.failed), (50, 0));
/// assert_eq!(summary.modes.len(), 9);
/// assert!(summary.modes[0].p5_hz < summary.modes[0].mean_hz);
/// println!("{summary}");
/// ```
pub fn run_population(
    config: &PopulationConfig,
    progress: impl Fn(usize) + Sync,
) -> PopulationSummary {
    let subjects = sample_subjects(&config.base, config.subjects, &config.spread, config.seed);
    let settings = ChainSettings {
        truncation: config.truncation,
        girth_radii: config.girth_radii,
    };
    let results = population_frequencies_with(&subjects, config.model, settings, progress);
    let mut ok = Vec::with_capacity(results.len());
    let mut failures = Vec::new();
    let mut failed = 0;
    for (i, r) in results.into_iter().enumerate() {
        match r {
            Ok(f) => ok.push(f),
            Err(e) => {
                failed += 1;
                if failures.len() < 10 {
                    failures.push(PopulationFailure {
                        subject: i,
                        error: e.to_string(),
                    });
                }
            }
        }
    }
    PopulationSummary {
        model: config.model.name(),
        base: config.base.name().to_owned(),
        subjects: config.subjects,
        seed: config.seed,
        spread_cv: config.spread.cv.to_vec(),
        truncation: config.truncation.name(),
        truncation_log: config.truncation.log_factor(),
        girth_radii: config.girth_radii.name(),
        succeeded: ok.len(),
        failures,
        failed,
        modes: frequency_statistics(&ok),
    }
}

impl fmt::Display for PopulationSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (lo, hi) = self
            .spread_cv
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &c| (a.min(c), b.max(c)));
        let cv = if lo == hi {
            format!("{:.1} %", 100.0 * lo)
        } else {
            format!("{:.1} to {:.1} %", 100.0 * lo, 100.0 * hi)
        };
        writeln!(
            f,
            "Population: {} subjects around {} (normal, coefficient of variation {cv} per \
             dimension, seed {}), model {}, I = {} ({}), girth radii {}",
            self.subjects,
            self.base,
            self.seed,
            self.model,
            self.truncation_log,
            self.truncation,
            self.girth_radii
        )?;
        writeln!(f, "Succeeded: {}, failed: {}", self.succeeded, self.failed)?;
        for e in &self.failures {
            writeln!(f, "  subject {}: {}", e.subject, e.error)?;
        }
        writeln!(f)?;
        writeln!(
            f,
            "{:>4}  {:>10}  {:>9}  {:>10}  {:>10}  {:>10}  {:>10}",
            "mode", "mean Hz", "s.d. Hz", "p5 Hz", "p95 Hz", "min Hz", "max Hz"
        )?;
        for m in &self.modes {
            writeln!(
                f,
                "{:>4}  {:>10.3}  {:>9.3}  {:>10.3}  {:>10.3}  {:>10.3}  {:>10.3}",
                m.mode, m.mean_hz, m.std_dev_hz, m.p5_hz, m.p95_hz, m.min_hz, m.max_hz
            )?;
        }
        Ok(())
    }
}
