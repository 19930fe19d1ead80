//! Exact sensitivities: derivatives, with respect to any of a model's parameters, of its
//! matrices, natural frequencies and mode shapes, and frequency responses.
//!
//! Nothing here is a finite difference. The model's energies are evaluated with a dual
//! number in the parameter's direction nested inside the second-order dual numbers of the
//! linearization, which gives every matrix entry's derivative ([`Linearized`]); where the
//! model settles, the operating point's own motion (`dq*/dp = -K^-1 d(dV/dq)/dp`) is
//! carried through. From the matrices' derivatives:
//!
//! * a natural frequency: `dλ = φᵀ (dK - λ dM) φ` for the mass-normalized shape `φ`, and
//!   `df = dλ / (8π² f)` (a simple eigenvalue; repeated ones have no derivative);
//! * a mode shape: the full modal expansion (exact, since every mode is kept),
//!   `dφᵢ = Σ_{j≠i} φⱼ φⱼᵀ (dK - λᵢ dM) φᵢ / (λᵢ - λⱼ) - ½ (φᵢᵀ dM φᵢ) φᵢ`;
//! * a frequency response `v = l·Q + h` with `Z Q = R`: `dQ = Z⁻¹ (dR - dZ Q)` and
//!   `dv = dl·Q + l·dQ + dh`, where `l·dQ = aᵀ (dR - dZ Q)` with the adjoint `Zᵀ a = l`
//!   (one solve per frequency, however many parameters; then each parameter costs only
//!   its matrices' nonzero entries); its modulus `d|v| = Re(v̄ dv) / |v|` and phase
//!   `d arg v = Im(dv / v)`.
//!
//! The models are model files ([`FileModel`]) and the models of `human_model!` themselves
//! (through [`Parametric`], which compiles a generated model's declaration again at run
//! time, once): [`Parametric::linearized`] takes the values in the generated parameter
//! struct and the parameters by their typed names.
//!
//! ```
//! use humanvib::sensitivity;
//!
//! let text = "pub model B { parameters { m = 70 kg; k = 35 kN/m; } coordinates { z } \
//!     supports { floor } bodies { body: point(m) at (0 m, z); } springs { k: body.z - floor.z; } }";
//! let model = &humanvib::model_file::from_str(text, "b.hvm").unwrap()[0];
//! let values = [70.0, 35_000.0];
//! let lin = sensitivity::Linearized::new(model, &values, &[0, 1])?;
//! let f = sensitivity::frequencies(&lin)?;
//! // f = sqrt(k/m) / 2π: df/dm = -f / 2m, df/dk = f / 2k.
//! let f0 = f.frequencies_hz[0];
//! assert!((f.derivatives[(0, 0)] + f0 / 140.0).abs() < 1e-12 * f0);
//! assert!((f.derivatives[(0, 1)] - f0 / 70_000.0).abs() < 1e-12 * f0);
//! # Ok::<(), humanvib::sensitivity::SensitivityError>(())
//! ```

mod code;
mod matrices;
mod modal;
mod parametric;
mod response;

pub use modal::{FrequencySensitivity, frequencies};
pub use parametric::Parametric;
pub use response::{ResponseSensitivity, response};
pub(crate) use response::{Sweeps, response_into};

use crate::file_energies::FileEnergies;
use crate::modal::ModalError;
use crate::model_file::FileModel;
use crate::response::ResponseError;
use crate::{LinearSystem, Matrices, ModelError};
use matrices::{CHUNK, Directional, Form};
use nalgebra::DVector;

/// Why a sensitivity could not be computed.
#[derive(Clone, Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SensitivityError {
    /// The model cannot be linearized at these parameter values.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The modes cannot be computed.
    #[error(transparent)]
    Modal(#[from] ModalError),
    /// The response cannot be computed (an unknown support or output, a singular system at
    /// a frequency, a quantity that does not go with the input).
    #[error(transparent)]
    Response(#[from] ResponseError),
    /// A parameter the model does not have.
    #[error(
        "the model {model} has no parameter `{name}`{}; its parameters are: {}",
        humanvib_core::names::did_you_mean_aside(.name, .known.iter().map(String::as_str)),
        .known.join(", ")
    )]
    UnknownParameter {
        /// The model.
        model: String,
        /// The name given.
        name: String,
        /// The model's parameters.
        known: Vec<String>,
    },
    /// Not one value per parameter of the model.
    #[error(
        "the model {model} takes one value per parameter, SI, in declaration order: {} ({}), but {given} were given",
        .known.len(),
        .known.join(", ")
    )]
    ValueCount {
        /// The model.
        model: String,
        /// How many values were given.
        given: usize,
        /// The model's parameters.
        known: Vec<String>,
    },
    /// A parameter index past the model's parameters.
    #[error(
        "the model {model} has no parameter number {index}: its {} parameters ({}) are numbered 0 to {}",
        .known.len(),
        .known.join(", "),
        .known.len().saturating_sub(1)
    )]
    ParameterIndex {
        /// The model.
        model: String,
        /// The index given.
        index: usize,
        /// The model's parameters.
        known: Vec<String>,
    },
    /// The operating point moves with the parameters but its stiffness is singular, so how
    /// it moves is not determined.
    #[error(
        "the equilibrium of {model} is not isolated (its stiffness is singular), so its motion with `{parameter}` is not determined"
    )]
    SingularEquilibrium {
        /// The model.
        model: String,
        /// The parameter.
        parameter: String,
    },
    /// A generated model's declaration did not compile again at run time (the runtime's
    /// model compiler is not the one the macro ran).
    #[error("the declaration of {model} does not compile at run time: {message}")]
    Recompile {
        /// The model.
        model: String,
        /// The compiler's message.
        message: String,
    },
    /// A spring with a nonlinear law: the sensitivities and fits are for linear springs.
    #[error(
        "spring `{spring}` of {model} has a nonlinear law (quadratic, cubic, gap or contact): sensitivities and fits are computed for models whose springs are all linear"
    )]
    NonlinearSpring {
        /// The model.
        model: String,
        /// The first nonlinear spring.
        spring: String,
    },
    /// Two natural frequencies coincide: neither has a derivative.
    #[error(
        "modes {first} and {second} have the same frequency ({frequency_hz} Hz): a repeated eigenvalue has no derivative"
    )]
    RepeatedFrequency {
        /// The first mode, from 1.
        first: usize,
        /// The second mode, from 1.
        second: usize,
        /// Their frequency, Hz.
        frequency_hz: f64,
    },
}

/// The indices of the parameters called `names` in `model`, or the first unknown one named.
pub fn parameter_indices<S: AsRef<str>>(
    model: &FileModel,
    names: &[S],
) -> Result<Vec<usize>, SensitivityError> {
    use crate::Model;
    names
        .iter()
        .map(|n| {
            model
                .parameter_index(n.as_ref())
                .ok_or_else(|| SensitivityError::UnknownParameter {
                    model: model.info().name.to_string(),
                    name: n.as_ref().to_string(),
                    known: model.parameters().iter().map(|p| p.name.clone()).collect(),
                })
        })
        .collect()
}

/// Checks that `values` holds one value per parameter of `model`, and `params` only indices
/// of its parameters.
pub(crate) fn check_request(
    model: &FileModel,
    values: &[f64],
    params: &[usize],
) -> Result<(), SensitivityError> {
    use crate::Model;
    let known = || model.parameters().iter().map(|p| p.name.clone()).collect();
    let count = model.parameters().len();
    if values.len() != count {
        return Err(SensitivityError::ValueCount {
            model: model.info().name.to_string(),
            given: values.len(),
            known: known(),
        });
    }
    match params.iter().find(|&&j| j >= count) {
        Some(&index) => Err(SensitivityError::ParameterIndex {
            model: model.info().name.to_string(),
            index,
            known: known(),
        }),
        None => Ok(()),
    }
}

/// A model linearized at some parameter values, with the derivatives of all its matrices
/// with respect to some of its parameters.
#[derive(Clone, Debug)]
pub struct Linearized {
    /// The linear system at the values.
    pub system: LinearSystem,
    /// The parameter values, SI.
    pub values: Vec<f64>,
    /// The parameters differentiated, as indices into the model's parameters.
    pub params: Vec<usize>,
    /// Their names.
    pub names: Vec<String>,
    /// The operating point, SI.
    pub operating_point: Vec<f64>,
    /// How the operating point moves per unit of each parameter (one vector per parameter).
    pub operating_point_derivatives: Vec<DVector<f64>>,
    /// The derivatives of every matrix, one [`Matrices`] per parameter.
    pub derivatives: Vec<Matrices>,
    /// A fit's form of the derivatives instead (`derivatives` is then empty).
    pub(crate) entries: Option<CodeEntries>,
}

/// The derivatives of a model's sensitivity-code entries, per parameter (see
/// `code::entries`): what a fit's response sweeps read, without a [`Matrices`] per
/// parameter.
#[derive(Clone, Debug)]
pub(crate) struct CodeEntries {
    /// The energies whose code lists the entries.
    pub energies: FileEnergies,
    /// One parameter's derivatives after the other's.
    pub values: Vec<f64>,
}

impl Linearized {
    /// The column of the parameter `name` (a string or a typed name) in the derivatives
    /// (`derivatives[j]`, the `j`-th column of a sensitivity's matrices), if it was
    /// differentiated.
    pub fn column(&self, name: impl AsRef<str>) -> Option<usize> {
        let name = name.as_ref();
        self.names.iter().position(|n| *n == name)
    }

    /// Linearizes `model` at `values` (SI, one per parameter) and differentiates its
    /// matrices with respect to the parameters `params` (indices, from
    /// [`parameter_indices`]).
    ///
    /// `values` not one per parameter is refused with [`SensitivityError::ValueCount`], an
    /// index past the parameters with [`SensitivityError::ParameterIndex`].
    pub fn new(
        model: &FileModel,
        values: &[f64],
        params: &[usize],
    ) -> Result<Linearized, SensitivityError> {
        Linearized::build(model, values, params, Form::Matrices)
    }

    /// [`Linearized::new`] with the derivatives as the code's entries where the model has
    /// code (a fit's evaluations: the response reads them the same).
    pub(crate) fn for_fit(
        model: &FileModel,
        values: &[f64],
        params: &[usize],
    ) -> Result<Linearized, SensitivityError> {
        Linearized::build(model, values, params, Form::Entries)
    }

    fn build(
        model: &FileModel,
        values: &[f64],
        params: &[usize],
        form: Form,
    ) -> Result<Linearized, SensitivityError> {
        use crate::Model;
        check_request(model, values, params)?;
        let (system, q0, e) = code::model_system(model, values)?;
        let info = model.info();
        if let Some(i) = e.nonlinear_spring() {
            return Err(SensitivityError::NonlinearSpring {
                model: info.name.to_string(),
                spring: info.springs[i].to_string(),
            });
        }
        let sizes = (info.dof(), info.support_vars());
        let form = if e.code().is_none() {
            Form::Matrices
        } else {
            form
        };
        let mut entries = Vec::new();
        let (mut derivatives, mut moves) = (Vec::new(), Vec::new());
        for chunk in params.chunks(CHUNK) {
            // A parameter the potential does not read does not move the equilibrium.
            let moving: Vec<bool> = chunk
                .iter()
                .map(|&j| info.settle && e.potential_uses(j))
                .collect();
            let still = vec![DVector::zeros(sizes.0); chunk.len()];
            // Matrices that do not read the coordinates need no second pass with them
            // moving: one pass gives both the forces that move the equilibrium and them.
            let (moves_any, fixed) = (
                moving.contains(&true),
                e.code().is_some_and(|c| c.fixed_matrices),
            );
            let first = (moves_any || fixed).then(|| {
                let first = if fixed { form } else { Form::Potential };
                directional(&e, chunk, sizes, &q0, &still, first)
            });
            let dq = if let Some(first) = first.as_ref().filter(|_| moves_any) {
                let lu = first.stiffness.clone().lu();
                chunk
                    .iter()
                    .zip(&moving)
                    .zip(&first.force)
                    .map(|((&j, &moves), force)| {
                        if !moves {
                            return Ok(DVector::zeros(sizes.0));
                        }
                        lu.solve(&-force)
                            .filter(|d| d.iter().all(|x| x.is_finite()))
                            .ok_or_else(|| SensitivityError::SingularEquilibrium {
                                model: info.name.to_string(),
                                parameter: model.parameters()[j].name.clone(),
                            })
                    })
                    .collect::<Result<Vec<_>, _>>()?
            } else {
                still
            };
            let d = match first {
                Some(first) if fixed => first,
                _ => directional(&e, chunk, sizes, &q0, &dq, form),
            };
            entries.extend(d.entries);
            // The first chunk's lists taken whole (the only one, usually): no second list.
            if moves.is_empty() {
                (derivatives, moves) = (d.matrices, dq);
            } else {
                derivatives.extend(d.matrices);
                moves.extend(dq);
            }
        }
        Ok(Linearized {
            system,
            values: values.to_vec(),
            params: params.to_vec(),
            names: params
                .iter()
                .map(|&j| model.parameters()[j].name.clone())
                .collect(),
            operating_point: q0,
            operating_point_derivatives: moves,
            derivatives,
            entries: (form == Form::Entries).then(|| CodeEntries {
                energies: e,
                values: entries,
            }),
        })
    }
}

/// The energies' matrices differentiated along the parameters `params` (at most
/// [`CHUNK`], one direction each) with the coordinates moving at `dq[k]` per unit of
/// parameter `params[k]`, at the operating point `q0`, in the form `form` (entries only
/// for a model with code).
fn directional(
    e: &FileEnergies,
    params: &[usize],
    sizes: (usize, usize),
    q0: &[f64],
    dq: &[DVector<f64>],
    form: Form,
) -> Directional {
    assert!(params.len() <= CHUNK && dq.len() == params.len());
    match e.code() {
        Some(code) => code::directional(e, code, params, sizes, q0, dq, form),
        None => {
            assert!(form != Form::Entries, "entries are the code's");
            matrices::nested(e, params, sizes, q0, dq, form == Form::Potential)
        }
    }
}

#[cfg(test)]
mod tests;
