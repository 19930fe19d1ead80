//! Models whose parameters can be differentiated and fitted: a model file, and a
//! `human_model!` model itself (its declaration compiled again at run time, once per
//! process), with its parameter values by name and its parameters by typed name.

use super::{Linearized, SensitivityError, parameter_indices};
use crate::__private::Generated;
use crate::model_file::FileModel;
use crate::{Model, ParameterValues};

/// A model whose parameters a sensitivity or a fit can vary: a model file ([`FileModel`],
/// its values in declaration order) or a model of `human_model!` (its values in its
/// parameter struct `NameParams`, its parameters by their typed names
/// `Name::PARAMETER.k`), the same calls for both.
///
/// ```
/// use humanvib::human_model;
/// use humanvib::sensitivity::{self, Parametric};
///
/// human_model! {
///     pub model Bouncer {
///         parameters { m = 70 kg; k = 35 kN/m; }
///         coordinates { z }
///         supports { floor }
///         bodies { body: point(m) at (0 m, z); }
///         springs { k: body.z - floor.z; }
///     }
/// }
///
/// let heavier = BouncerParams { m: 80.0, ..Default::default() };
/// let lin = Bouncer.linearized(&heavier, &[Bouncer::PARAMETER.k])?;
/// let f = sensitivity::frequencies(&lin)?;
/// // f = sqrt(k/m) / 2π: df/dk = f / 2k.
/// let f0 = (35e3f64 / 80.0).sqrt() / std::f64::consts::TAU;
/// assert!((f.frequencies_hz[0] - f0).abs() < 1e-12 * f0);
/// let k = lin.column(Bouncer::PARAMETER.k).unwrap();
/// assert!((f.derivatives[(0, k)] - f0 / 70e3).abs() < 1e-12 * f0);
/// # Ok::<(), humanvib::sensitivity::SensitivityError>(())
/// ```
pub trait Parametric: Model {
    /// Its parameter values: `NameParams` for a generated model, `[f64]` (SI, in
    /// declaration order) for a model file.
    type Values: ParameterValues + ?Sized;

    /// The model as a model file: itself, or a generated model's declaration compiled at
    /// run time (the first call compiles it; an error then is
    /// [`SensitivityError::Recompile`]).
    fn file_model(&self) -> Result<&FileModel, SensitivityError>;

    /// The model linearized at `values`, with the derivatives of its matrices with respect
    /// to the parameters `params` (names: strings or typed names); see [`Linearized::new`].
    /// An unknown name is [`SensitivityError::UnknownParameter`], values that are not one
    /// per parameter [`SensitivityError::ValueCount`].
    fn linearized<S: AsRef<str>>(
        &self,
        values: &Self::Values,
        params: &[S],
    ) -> Result<Linearized, SensitivityError> {
        let file = self.file_model()?;
        let indices = parameter_indices(file, params)?;
        Linearized::new(file, &values.to_si(), &indices)
    }
}

impl Parametric for FileModel {
    type Values = [f64];

    fn file_model(&self) -> Result<&FileModel, SensitivityError> {
        Ok(self)
    }
}

impl<T: Generated> Parametric for T {
    type Values = T::Params;

    fn file_model(&self) -> Result<&FileModel, SensitivityError> {
        self.recompiled()
            .get(self)
            .map_err(|message| SensitivityError::Recompile {
                model: self.info().name.to_string(),
                message: message.to_string(),
            })
    }
}
