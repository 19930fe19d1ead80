//! [`Fit`]: a fit's request, named piece by piece, and run as `humanvib fit` runs it.

use super::driver::{prepare, solve};
use super::{Bounds, DataSet, FitError, FitOptions, FitReport, Tolerances};
use crate::model_file::FileModel;
use crate::sensitivity::{Parametric, SensitivityError, parameter_indices};

/// A fit of a model's parameters to measured data, built up and then [run](Fit::run):
/// the free parameters, their starting values (the model's written ones unless given),
/// their bounds, the data sets and the options. `humanvib fit` builds one from its options,
/// so the same request gives the same report, to the last bit, from the library and from
/// the command line; the defaults are the command line's (frequency continuation when the
/// direct fit does not match its data, the verdicts as [`FitReport::warnings`]). See the
/// [module](super) for what is fitted and reported.
///
/// Every mistake in the request is an error of [`Fit::run`], naming the culprit: an unknown
/// parameter (with the model's names), one named twice, bounds or a start for a parameter
/// named twice, bounds for a parameter that is not free, a start outside its bounds or not
/// finite, no data, data of another quantity than they are fitted as.
///
/// ```
/// use humanvib::fit::{Bounds, DataSet, Fit};
/// use humanvib::measured::{MeasuredPoint, MeasuredQuantity, MeasuredSet};
/// use humanvib::response::{Axis, Excitation};
///
/// let text = "pub model S { parameters { m = 50 kg; k = 40 kN/m; c = 800 N*s/m; }
///     coordinates { z } supports { seat } bodies { body: point(m) at (0 m, z); }
///     springs { k: body.z - seat.z; } dampers { c: body.z - seat.z; } }";
/// let model = &humanvib::model_file::from_str(text, "s.hvm")?[0];
/// // The apparent mass m (k + iωc) / (k - ω²m + iωc) of k = 50 kN/m, c = 1 kN*s/m.
/// let (m, k, c) = (50.0, 50e3, 1e3);
/// let points = (1..=40).map(|i| {
///     let f = 0.5 * i as f64;
///     let w = std::f64::consts::TAU * f;
///     let h = humanvib::nalgebra::Complex::new(k, w * c) * m
///         / humanvib::nalgebra::Complex::new(k - w * w * m, w * c);
///     MeasuredPoint::new(f, h.norm()).with_phase(h.arg().to_degrees())
/// });
/// let measured = MeasuredSet::from_points(MeasuredQuantity::ApparentMass, points.collect())?;
/// let report = Fit::new(model)
///     .free(["k", "c"])
///     .start("k", 30e3)
///     .bounds("c", Bounds { lo: Some(100.0), hi: Some(5e3) })
///     .data(DataSet::new(measured, Excitation::new(["seat"], Axis::Z))?)
///     .run()?;
/// assert!(report.converged && report.warnings.is_empty());
/// assert!((report.fitted[0] - k).abs() < 1e-8 * k);
/// assert!((report.fitted[1] - c).abs() < 1e-8 * c);
///
/// // Bounds on a parameter that is not fitted are a mistake, not ignored.
/// let e = Fit::new(model).free(["k"]).bounds("m", Bounds::default()).run().unwrap_err();
/// assert_eq!(e.to_string(), "bounds are given for `m`, which is not among the free parameters (k)");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct Fit<'m> {
    /// The model as a model file, or why a generated model's declaration did not compile.
    model: Result<&'m FileModel, SensitivityError>,
    free: Vec<String>,
    start: Vec<(String, f64)>,
    bounds: Vec<(String, Bounds)>,
    data: Vec<DataSet>,
    options: FitOptions,
}

impl<'m> Fit<'m> {
    /// A fit of `model` (a model file, or a `human_model!` model itself: see
    /// [`Parametric`]; its parameters then by their typed names, `Name::PARAMETER.k`), with
    /// nothing free, no data and the default [`FitOptions`].
    pub fn new<M: Parametric>(model: &'m M) -> Fit<'m> {
        Fit {
            model: model.file_model(),
            free: Vec::new(),
            start: Vec::new(),
            bounds: Vec::new(),
            data: Vec::new(),
            options: FitOptions::default(),
        }
    }

    /// Frees the parameters `names` (added to those freed before), fitted in this order.
    pub fn free<S: AsRef<str>>(mut self, names: impl IntoIterator<Item = S>) -> Fit<'m> {
        self.free
            .extend(names.into_iter().map(|n| n.as_ref().to_string()));
        self
    }

    /// Starts the parameter `name` at `value` (SI) in place of the model's written value;
    /// a parameter that is not free is held at it.
    pub fn start(mut self, name: impl AsRef<str>, value: f64) -> Fit<'m> {
        self.start.push((name.as_ref().to_string(), value));
        self
    }

    /// Keeps the free parameter `name` inside `bounds` (SI; see [`Bounds`]).
    pub fn bounds(mut self, name: impl AsRef<str>, bounds: Bounds) -> Fit<'m> {
        self.bounds.push((name.as_ref().to_string(), bounds));
        self
    }

    /// Adds the data set `set`.
    pub fn data(mut self, set: DataSet) -> Fit<'m> {
        self.data.push(set);
        self
    }

    /// The weight of a phase residual (radians) against a relative modulus residual
    /// ([`FitOptions::phase_weight`], 1 unless given).
    pub fn phase_weight(mut self, weight: f64) -> Fit<'m> {
        self.options.phase_weight = weight;
        self
    }

    /// Whether a fit that does not match its data is tried again by frequency continuation
    /// ([`FitOptions::continuation`], on unless turned off).
    pub fn continuation(mut self, on: bool) -> Fit<'m> {
        self.options.continuation = on;
        self
    }

    /// The optimizer's tolerances ([`FitOptions::tolerances`]).
    pub fn tolerances(mut self, tolerances: Tolerances) -> Fit<'m> {
        self.options.tolerances = tolerances;
        self
    }

    /// All the options at once, in place of those set before.
    pub fn options(mut self, options: FitOptions) -> Fit<'m> {
        self.options = options;
        self
    }

    /// The data sets, in the order given (a report's [`FitReport::sets`] follow it).
    pub fn data_sets(&self) -> &[DataSet] {
        &self.data
    }

    /// Fits. See the [type](Fit) for the mistakes refused, and the [module](super) for
    /// what is done and reported.
    pub fn run(&self) -> Result<FitReport, FitError> {
        let model = self.model.clone()?;
        let mut values: Vec<f64> = model.parameters().iter().map(|p| p.value).collect();
        let names: Vec<&str> = self.start.iter().map(|p| p.0.as_str()).collect();
        let named = parameter_indices(model, &names)?;
        for (i, (&j, (name, value))) in named.iter().zip(&self.start).enumerate() {
            if named[..i].contains(&j) {
                return Err(FitError::Repeated {
                    name: name.clone(),
                    what: "starting values",
                });
            }
            if !value.is_finite() {
                return Err(FitError::NotFinite {
                    name: name.clone(),
                    value: *value,
                });
            }
            values[j] = *value;
        }
        let (free, maps) = prepare(model, &values, &self.free, &self.bounds, &self.data)?;
        solve(model, &values, &free, &maps, &self.data, &self.options)
    }
}
