//! Models read from text at run time: the model language without recompiling.
//!
//! A model file holds exactly what a `human_model! { ... }` invocation holds. It is compiled
//! by the same engine the macro uses (the same parser, checks and dual-number linearization),
//! so a built-in model and the file it is written in give identical matrices.
//!
//! ```
//! use humanvib::Model;
//!
//! let text = r#"
//!     pub model Bouncer {
//!         parameters { m = 70 kg; k = 35 kN/m; }
//!         coordinates { z }
//!         supports { floor }
//!         bodies { body: point(m) at (0 m, z); }
//!         springs { k: body.z - floor.z; }
//!     }"#;
//! let models = humanvib::model_file::from_str(text, "bouncer.hvm").unwrap();
//! assert_eq!(models[0].info().name, "bouncer");
//! let err = humanvib::model_file::from_str("pub model M { bodies { b: point(1 kgs); } }", "bad.hvm")
//!     .unwrap_err();
//! assert!(err.to_string().starts_with("bad.hvm:1:"));
//! ```

use crate::file_energies::FileEnergies;
use crate::model_info::ModelInfo;
use crate::motion::{Energy, Motion, MotionState, StateError};
use crate::system::{LinearSystem, Model, ModelError};
use humanvib_core::checks::{Culprit, Diagnostic};
use humanvib_engine::motion_code::{MotionCode, motion_code};
use humanvib_engine::{Compiled, TextError};
use nalgebra::{DMatrix, DVector};
use std::borrow::Cow;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A model compiled from text at run time.
#[derive(Clone, Debug)]
pub struct FileModel {
    /// Its names and operating point, shared with its linear systems.
    info: Arc<ModelInfo>,
    system: LinearSystem,
    description: crate::Description,
    /// Its energies, which the nonlinear methods interpret (shared by clones).
    energies: Arc<FileEnergies>,
    /// Its equations of motion derived on the graph, and its parameter values; `None` for
    /// a model too large to derive them (then the energies' dual numbers do).
    motion: Option<Arc<(MotionCode, Vec<f64>)>>,
    /// Its parameters as written.
    parameters: Arc<[Parameter]>,
    /// The operating point at its parameter values, SI.
    operating_point: Arc<[f64]>,
}

/// A parameter of a model file, as written.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// Its name.
    pub name: String,
    /// Its value, SI.
    pub value: f64,
    /// Its SI unit (`kg`, `N/m`, ...).
    pub unit: String,
    /// Whether it must be positive (a mass, a length, a stiffness, a damping constant...).
    pub positive: bool,
}

impl FileModel {
    /// The model's parameters as written, in declaration order.
    ///
    /// ```
    /// let text = "pub model B { parameters { m = 70 kg; k = 35 kN/m; } coordinates { z } \
    ///     supports { floor } bodies { body: point(m) at (0 m, z); } springs { k: body.z - floor.z; } }";
    /// let model = &humanvib::model_file::from_str(text, "b.hvm").unwrap()[0];
    /// let k = &model.parameters()[1];
    /// assert_eq!((k.name.as_str(), k.value, k.unit.as_str(), k.positive), ("k", 35_000.0, "N/m", true));
    /// ```
    pub fn parameters(&self) -> &[Parameter] {
        &self.parameters
    }

    /// The index of the parameter called `name` (a string or a model's typed
    /// [`ParameterName`](crate::ParameterName)).
    pub fn parameter_index(&self, name: impl AsRef<str>) -> Option<usize> {
        let name = name.as_ref();
        self.parameters.iter().position(|p| p.name == name)
    }

    /// The model linearized with the parameter values `values` (SI, one per parameter in
    /// declaration order), checked as the compiler checks the written ones: its operating
    /// point found again when the model settles. `info` keeps the names (and the written
    /// operating point); the matrices are those at `values`.
    ///
    /// ```
    /// use humanvib::Model;
    /// let text = "pub model B { parameters { m = 70 kg; k = 35 kN/m; } coordinates { z } \
    ///     supports { floor } bodies { body: point(m) at (0 m, z); } springs { k: body.z - floor.z; } }";
    /// let model = &humanvib::model_file::from_str(text, "b.hvm").unwrap()[0];
    /// let s = model.linear_system_with(&[80.0, 40_000.0]).unwrap();
    /// assert_eq!((s.mass[(0, 0)], s.stiffness[(0, 0)]), (80.0, 40_000.0));
    /// assert!(model.linear_system_with(&[-1.0, 40_000.0]).is_err());
    /// ```
    ///
    /// `values` not one per parameter is refused with an error naming the model, its
    /// parameters and the count given.
    pub fn linear_system_with(&self, values: &[f64]) -> Result<LinearSystem, ModelError> {
        self.linear_system_at(values).map(|(system, _)| system)
    }

    /// [`linear_system_with`](Self::linear_system_with), with the operating point (SI).
    pub(crate) fn linear_system_at(
        &self,
        values: &[f64],
    ) -> Result<(LinearSystem, Vec<f64>), ModelError> {
        let energies = self.energies_at(values)?;
        crate::system::linearize_checked_at(&energies, &self.info)
    }

    /// The energies at `values`, which must be one per parameter and allowed.
    pub(crate) fn energies_at(&self, values: &[f64]) -> Result<FileEnergies, ModelError> {
        if values.len() != self.parameters.len() {
            let names: Vec<&str> = self.parameters.iter().map(|p| p.name.as_str()).collect();
            return Err(ModelError {
                model: self.info.name.to_string(),
                diagnostics: vec![Diagnostic {
                    culprit: Culprit::Model,
                    message: format!(
                        "{} values given for its {} parameters ({})",
                        values.len(),
                        names.len(),
                        names.join(", ")
                    ),
                    help: Some(
                        "give one value per parameter, SI, in declaration order".to_string(),
                    ),
                }],
            });
        }
        let checks: Vec<(&str, f64, bool)> = self
            .parameters
            .iter()
            .zip(values)
            .map(|(p, &v)| (p.name.as_str(), v, p.positive))
            .collect();
        crate::hooks::check_parameters(&self.info, &checks)?;
        Ok(self.energies.with_params(values.to_vec()))
    }

    /// The model with other parameter values: its linear system at them, and its energies
    /// and equations of motion evaluated with them. Errors as
    /// [`linear_system_with`](Self::linear_system_with).
    pub fn with_parameters(&self, values: &[f64]) -> Result<FileModel, ModelError> {
        let (system, operating_point) = self.linear_system_at(values)?;
        let mut parameters: Vec<Parameter> = self.parameters.to_vec();
        for (p, &v) in parameters.iter_mut().zip(values) {
            p.value = v;
        }
        Ok(FileModel {
            info: Arc::clone(&self.info),
            system,
            description: self.description.clone(),
            energies: Arc::new(self.energies.with_params(values.to_vec())),
            motion: self
                .motion
                .as_ref()
                .map(|m| Arc::new((m.0.clone(), values.to_vec()))),
            parameters: parameters.into(),
            operating_point: operating_point.into(),
        })
    }

    /// The operating point the linear system is taken at, SI, one value per coordinate: the
    /// static equilibrium at the model's parameter values (those of
    /// [`with_parameters`](Self::with_parameters) for a model made by it), where
    /// `info().operating_point` stays the one at the values written.
    ///
    /// ```
    /// use humanvib::Model;
    /// // A 70 kg body on a 35 kN/m spring under gravity sits m g / k below the floor's z.
    /// let text = "pub model B { parameters { m = 70 kg; k = 35 kN/m; } gravity 9.81 m/s^2 along -z; \
    ///     coordinates { z } supports { floor } bodies { body: point(m) at (0 m, z); } \
    ///     springs { k: body.z - floor.z; } }";
    /// let model = &humanvib::model_file::from_str(text, "b.hvm").unwrap()[0];
    /// assert!((model.operating_point()[0] + 70.0 * 9.81 / 35_000.0).abs() < 1e-15);
    /// let heavier = model.with_parameters(&[140.0, 35_000.0]).unwrap();
    /// assert!((heavier.operating_point()[0] + 140.0 * 9.81 / 35_000.0).abs() < 1e-15);
    /// assert_eq!(heavier.info().operating_point, model.operating_point());
    /// ```
    pub fn operating_point(&self) -> &[f64] {
        &self.operating_point
    }

    /// Its [`ModelInfo`] as shared with its linear systems.
    pub(crate) fn shared_info(&self) -> &Arc<ModelInfo> {
        &self.info
    }

    /// Its energies (the sensitivities' tests compare their two methods on them).
    #[cfg(test)]
    pub(crate) fn energies(&self) -> &FileEnergies {
        &self.energies
    }
}

impl Model for FileModel {
    fn info(&self) -> &ModelInfo {
        &self.info
    }
    fn describe(&self) -> crate::Description {
        self.description.clone()
    }
    fn linear_system(&self) -> LinearSystem {
        self.system.clone()
    }
    fn linearize_default(&self) -> Result<LinearSystem, ModelError> {
        // Compiled through the interpreter, which is this model's run-time path.
        Ok(self.system.clone())
    }
    fn motion(&self, state: &MotionState<'_>) -> Result<Motion, StateError> {
        let n = self.info.dof();
        let (mut mass, mut force) = (DMatrix::zeros(n, n), DVector::zeros(n));
        self.motion_into(state, &mut mass, &mut force)?;
        Ok(Motion { mass, force })
    }
    fn motion_into(
        &self,
        state: &MotionState<'_>,
        mass: &mut DMatrix<f64>,
        force: &mut DVector<f64>,
    ) -> Result<(), StateError> {
        let Some(code) = &self.motion else {
            return crate::motion::motion_checked_into(
                &*self.energies,
                &self.info,
                state,
                mass,
                force,
            );
        };
        let info = &self.info;
        crate::motion::check_state(&info.name, info.dof(), info.support_vars(), state)?;
        let (code, params) = &**code;
        code.evaluate(params, state, mass, force)
            .expect("the state's lengths were checked");
        Ok(())
    }
    fn outputs_at(&self, q: &[f64], u: &[f64]) -> Result<Vec<f64>, StateError> {
        crate::motion::outputs_checked(&*self.energies, &self.info, q, u)
    }
    fn energy(&self, state: &MotionState<'_>) -> Result<Energy, StateError> {
        crate::motion::energy_checked(&*self.energies, &self.info, state)
    }
    fn springs_at(
        &self,
        q: &[f64],
        u: &[f64],
    ) -> Result<Vec<(f64, humanvib_core::SpringLaw)>, StateError> {
        crate::motion::springs_checked(&*self.energies, &self.info, q, u)
    }
    fn power(
        &self,
        state: &MotionState<'_>,
        qdd: &[f64],
    ) -> Result<crate::power::Power, StateError> {
        crate::power::power_checked(&*self.energies, &self.info, state, qdd)
    }
}

/// Why a model file was refused.
///
/// ```
/// use humanvib::model_file::{self, LoadError};
/// use std::error::Error;
///
/// let e = model_file::from_path("no/such/model.hvm").unwrap_err();
/// assert!(matches!(e, LoadError::Read { .. }));
/// let io = e.source().unwrap().downcast_ref::<std::io::Error>().unwrap();
/// assert_eq!(io.kind(), std::io::ErrorKind::NotFound);
///
/// // The unknown unit `kgs` starts at column 35.
/// let e = model_file::from_str("pub model M { bodies { b: point(1 kgs); } }", "m.hvm").unwrap_err();
/// assert_eq!((e.errors()[0].line, e.errors()[0].column), (1, 35));
/// assert!(e.to_string().starts_with("m.hvm:1:35: "));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LoadError {
    /// The file could not be read (missing, not UTF-8, larger than
    /// [`crate::input::MODEL_FILE_LIMIT`]); the system's error is the [`source`](std::error::Error::source).
    #[error("{}: cannot read the file: {source}", .path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why it could not be read.
        #[source]
        source: std::io::Error,
    },
    /// Mistakes in the text, each with its line and column.
    #[error(transparent)]
    Text(Mistakes),
    /// [`of_model`] of a model that has no source text (it was not made by `human_model!`).
    #[error("{model}: the model has no source text (it was not made by `human_model!`)")]
    NoSource {
        /// The model's name.
        model: String,
    },
    /// [`of_model`] of a model whose source text declares no model of its name.
    #[error("{model}: its source text has no model named `{model}`")]
    NotInSource {
        /// The model's name.
        model: String,
    },
}

impl LoadError {
    /// The mistakes in the text, in source order (none when the file was not read or a
    /// model has no source).
    pub fn errors(&self) -> &[TextError] {
        match self {
            LoadError::Text(m) => &m.errors,
            _ => &[],
        }
    }
}

/// The mistakes of a model text: every one, with its position and source line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mistakes {
    /// The file's name as given.
    pub path: String,
    /// The mistakes, in source order.
    pub errors: Vec<TextError>,
    /// The file's lines, to show the offending ones.
    lines: Vec<String>,
}

/// At most this many mistakes are shown; then how many more there are.
const SHOWN_ERRORS: usize = 20;
/// A source line longer than this many characters is shown as a window of it around the
/// caret.
const SHOWN_LINE: usize = 120;

impl fmt::Display for Mistakes {
    /// `path:line:column: message`, then the line (a window of it around the column when it
    /// is long) and a caret under the column; at most twenty mistakes, then how many more
    /// there are.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.errors.iter().take(SHOWN_ERRORS).enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            let mut parts = e.message.splitn(2, "\n\n");
            let head = parts.next().unwrap_or("");
            write!(f, "{}:{}:{}: {head}", self.path, e.line, e.column)?;
            if let Some(src) = e.line.checked_sub(1).and_then(|i| self.lines.get(i)) {
                let (shown, pad) = window(src, e.column);
                write!(f, "\n    {shown}\n    {pad}^")?;
            }
            if let Some(rest) = parts.next() {
                for l in rest.lines().filter(|l| !l.is_empty()) {
                    write!(f, "\n    {l}")?;
                }
            }
        }
        let more = self.errors.len().saturating_sub(SHOWN_ERRORS);
        if more > 0 {
            let s = if more == 1 { "" } else { "s" };
            write!(f, "\n{}: ... and {more} more mistake{s}", self.path)?;
        }
        Ok(())
    }
}

/// The part of `src` to show for a caret at 1-based character `column`, and the padding
/// that puts the caret under it (tabs kept, so it lines up): the whole line when it is at
/// most [`SHOWN_LINE`] characters, else that many around the column, `...` marking what
/// is cut.
fn window(src: &str, column: usize) -> (String, String) {
    let chars: Vec<char> = src.chars().collect();
    let at = column.saturating_sub(1).min(chars.len());
    let (start, end) = if chars.len() <= SHOWN_LINE {
        (0, chars.len())
    } else {
        let start = at
            .saturating_sub(SHOWN_LINE / 2)
            .min(chars.len() - SHOWN_LINE);
        (start, start + SHOWN_LINE)
    };
    let mut shown = String::new();
    let mut pad = String::new();
    if start > 0 {
        shown.push_str("...");
        pad.push_str("   ");
    }
    shown.extend(&chars[start..end]);
    if end < chars.len() {
        shown.push_str("...");
    }
    pad.extend(
        chars[start..at]
            .iter()
            .map(|&c| if c == '\t' { '\t' } else { ' ' }),
    );
    (shown, pad)
}

impl std::error::Error for Mistakes {}

/// The run-time model of a compiled variant: it owns its names, which go with its last
/// clone and linear system.
fn file_model(c: &Compiled) -> FileModel {
    let m = &c.model;
    let names = |v: Vec<&str>| v.into_iter().map(|n| Cow::Owned(n.to_string())).collect();
    let info = Arc::new(ModelInfo {
        name: Cow::Owned(m.name.clone()),
        description: Cow::Owned(m.description.clone()),
        coordinates: names(m.coords.iter().map(|c| c.id.name.as_str()).collect()),
        kinds: m.coords.iter().map(|c| c.kind).collect(),
        supports: names(m.supports.iter().map(|s| s.name.as_str()).collect()),
        springs: names(m.springs.iter().map(|s| s.id.name.as_str()).collect()),
        spring_kinds: m.springs.iter().map(|s| s.kind()).collect(),
        spring_forces: Cow::Owned(c.linearization.spring_forces.clone()),
        outputs: names(m.outputs.iter().map(|o| o.id.name.as_str()).collect()),
        operating_point: Cow::Owned(m.q0.clone()),
        declared_point: Cow::Owned(m.declared.clone()),
        settle: m.settle,
        allow_free_modes: m.allow_free_modes,
    });
    FileModel {
        system: LinearSystem::from_linearization(&info, c.linearization.clone()),
        info,
        description: c.description.clone(),
        energies: Arc::new(FileEnergies::new(m)),
        motion: motion_code(m)
            .map(|code| Arc::new((code, m.params.iter().map(|p| p.si).collect()))),
        parameters: m
            .params
            .iter()
            .map(|p| Parameter {
                name: p.id.name.clone(),
                value: p.si,
                unit: p.unit.clone(),
                positive: p.dim.must_be_positive(),
            })
            .collect(),
        operating_point: m.q0.clone().into(),
    }
}

/// Compiles the model (or family of variants) in `text`; `origin` (its file's name) names
/// it in messages.
pub fn from_str(text: &str, origin: &str) -> Result<Vec<FileModel>, LoadError> {
    match humanvib_engine::compile_text(text) {
        Ok(family) => Ok(family.members.iter().map(file_model).collect()),
        Err(errors) => Err(LoadError::Text(Mistakes {
            path: origin.to_string(),
            errors,
            lines: text.lines().map(str::to_string).collect(),
        })),
    }
}

/// The model `human_model!` generated as `model`, compiled again from its declaration's
/// text ([`Model::source`]): the same matrices, and a model whose parameters can be set at
/// run time, so that a model in a user's crate can be fitted ([`crate::fit`]) or
/// differentiated ([`crate::sensitivity`]) by them. The variant is the one of `model`'s
/// name. An error when `model` has no source (it was not generated by `human_model!`).
///
/// ```
/// use humanvib::{human_model, Model};
///
/// human_model! {
///     /// One mass on a spring.
///     model Bouncer {
///         parameters { m = 70 kg; k = 35 kN/m; }
///         gravity 9.81 m/s^2 along -z;
///         coordinates { z }
///         supports { floor }
///         bodies { body: point(m) at (0 m, z); }
///         springs { k: body.z - floor.z; }
///     }
/// }
///
/// let file = humanvib::model_file::of_model(&Bouncer).unwrap();
/// assert_eq!(file.linear_system().stiffness, Bouncer.linear_system().stiffness);
/// let names: Vec<&str> = file.parameters().iter().map(|p| p.name.as_str()).collect();
/// assert_eq!(names, ["m", "k"]);
/// ```
pub fn of_model(model: &dyn Model) -> Result<FileModel, LoadError> {
    let name = &*model.info().name;
    let text = model.source().ok_or_else(|| LoadError::NoSource {
        model: name.to_string(),
    })?;
    from_str(text, name)?
        .into_iter()
        .find(|m| m.info().name == name)
        .ok_or_else(|| LoadError::NotInSource {
            model: name.to_string(),
        })
}

/// Reads and compiles the model file at `path` (at most
/// [`crate::input::MODEL_FILE_LIMIT`] bytes); see [`from_str`].
pub fn from_path(path: impl AsRef<Path>) -> Result<Vec<FileModel>, LoadError> {
    let path = path.as_ref();
    let text = crate::input::read_capped(path, crate::input::MODEL_FILE_LIMIT, "a model file")
        .map_err(|source| LoadError::Read {
            path: path.to_path_buf(),
            source,
        })?;
    from_str(&text, &path.display().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 2,000 mistakes on one long line print 20 of them, each with a bounded window of the
    /// line, then how many more there are: the output stays small however many there are.
    #[test]
    fn many_mistakes_on_one_long_line_print_a_bounded_message() {
        let params: String = (0..2000).map(|i| format!("a{i} = 1 kgs; ")).collect();
        let text = format!("pub model M {{ parameters {{ {params}}} }}");
        let e = from_str(&text, "m.hvm").unwrap_err();
        assert_eq!(e.errors().len(), 2000);
        let shown = e.to_string();
        assert!(shown.len() < 20 * 600, "{} bytes", shown.len());
        assert!(
            shown.ends_with("m.hvm: ... and 1980 more mistakes"),
            "{shown}"
        );
        assert_eq!(shown.matches("unknown unit `kgs`").count(), 20, "{shown}");
    }

    /// On a line of 10,000 characters the window shows at most 120 of them (and the
    /// `...` marks), with the caret under the culprit's first character.
    #[test]
    fn a_long_line_is_shown_as_a_window_with_the_caret_under_the_culprit() {
        let filler = "a = 1 kg; ".repeat(500);
        let text = format!("pub model M {{ parameters {{ {filler}zz = 1 kgs; {filler}}} }}");
        let e = from_str(&text, "m.hvm").unwrap_err();
        let shown = e.to_string();
        let lines: Vec<&str> = shown.lines().collect();
        let (source, caret) = (lines[1], lines[2]);
        assert!(source.chars().count() <= 4 + 3 + 120 + 3, "{source}");
        assert!(
            source.starts_with("    ...") && source.ends_with("..."),
            "{source}"
        );
        let at = caret.chars().count() - 1;
        assert_eq!(caret.chars().last(), Some('^'));
        let under: String = source.chars().skip(at).take(3).collect();
        assert_eq!(under, "kgs", "{source}\n{caret}");
    }

    /// A model file can be shared across threads, its nonlinear methods included.
    #[test]
    fn a_file_model_is_send_and_sync() {
        fn shared<T: Send + Sync>() {}
        shared::<FileModel>();
    }

    #[test]
    fn a_short_line_is_shown_whole() {
        let (shown, pad) = window("ab\tcd", 4);
        assert_eq!((shown.as_str(), pad.as_str()), ("ab\tcd", "  \t"));
    }
}
