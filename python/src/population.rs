//! The anthropometric chain from Python: `humanvib.anthropometry(...)` (one subject's
//! tables and models, `humanvib anthropometry --json`) and `humanvib.population(...)` (the
//! natural frequencies of a sampled population, `humanvib population --json`), as the
//! JSON's objects: dicts, lists and numbers.

use std::path::PathBuf;

use humanvib_models::anthropometry::{
    Anthropometry, ChainModel, GirthRadii, PRESETS, PopulationConfig, Spread, SubjectTables,
    Truncation, run_population,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::errors::DataError;
use crate::options::choice;

/// The subject of `preset` or `file` (a dimension file, TOML), refused as the CLI refuses
/// it: an unknown preset as `ValueError`, a file as `DataError`.
fn subject(py: Python<'_>, preset: &str, file: Option<PathBuf>) -> PyResult<Anthropometry> {
    let Some(path) = file else {
        return Anthropometry::preset(preset).ok_or_else(|| {
            PyValueError::new_err(format!(
                "unknown preset `{preset}`; the presets are: {}",
                PRESETS.join(", ")
            ))
        });
    };
    let limit = humanvib::input::DATA_FILE_LIMIT;
    let text = py
        .detach(|| humanvib::input::read_capped(&path, limit, "a subject file"))
        .map_err(|e| DataError::new_err(format!("cannot read `{}`: {e}", path.display())))?;
    Anthropometry::from_toml_str(&text)
        .map_err(|e| DataError::new_err(format!("{}: {e}", path.display())))
}

/// `truncation=` as `--truncation` takes it.
fn truncation(text: &str) -> PyResult<Truncation> {
    match text.trim().to_ascii_lowercase().as_str() {
        "printed" => Ok(Truncation::Printed),
        "exact" => Ok(Truncation::Exact),
        _ => Err(PyValueError::new_err(format!(
            "truncation: `{text}`: expected `printed` (I = 3.66) or `exact` (I = ln 39)"
        ))),
    }
}

/// `girth_radii=` as `--girth-radii` takes it.
fn girth_radii(text: &str) -> PyResult<GirthRadii> {
    let radii = [
        ("printed", GirthRadii::Printed),
        ("exact", GirthRadii::Exact),
    ];
    choice("girth_radii", text, &radii)
}

/// `value` serialized as the CLI's JSON and read back by Python's `json`: the same keys and
/// the same numbers to the last bit.
fn as_python<'py, T: serde::Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value)
        .map_err(|e| PyValueError::new_err(format!("the result cannot be written: {e}")))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// The thesis's anthropometric chain for one subject, as `humanvib anthropometry --json`
/// gives it: a dict with `subject`, `constants`, `segments`, `joint_springs`,
/// `model_springs`, `model_masses`, `arm_lengths_m` and `models` (each model of the chain
/// with its natural frequencies). The subject is the `preset` or the dimension `file`
/// (TOML, L1 ... L33 in cm); `truncation` (`printed` or `exact`) and `girth_radii`
/// (`printed` or `exact`) are the CLI's options.
///
/// >>> tables = humanvib.anthropometry()
/// >>> tables["subject"]["name"]
/// 'indian-male-50'
#[pyfunction]
#[pyo3(signature = (*, preset="indian-male-50", file=None, truncation="printed", girth_radii="printed"))]
pub fn anthropometry<'py>(
    py: Python<'py>,
    preset: &str,
    file: Option<PathBuf>,
    truncation: &str,
    girth_radii: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let (t, g) = (
        self::truncation(truncation)?,
        self::girth_radii(girth_radii)?,
    );
    let subject = subject(py, preset, file)?;
    let tables = py
        .detach(|| SubjectTables::with(&subject, t, g))
        .map_err(|e| PyValueError::new_err(format!("subject `{}`: {e}", subject.name())))?;
    as_python(py, &tables)
}

/// The natural frequencies of `subjects` people sampled around a subject (every dimension
/// normal and independent with coefficient of variation `cv`, reproducibly from `seed`),
/// each built into `model` by the anthropometric chain, as `humanvib population --json`
/// gives them: a dict with `model`, `base`, `subjects`, `seed`, `spread_cv`,
/// `truncation`, `truncation_log`, `girth_radii`, `succeeded`, `failed`, `failures` and
/// `modes` (per mode: `mode`, `count`, `mean_hz`, `std_dev_hz`, `p5_hz`, `p95_hz`,
/// `min_hz`, `max_hz`). The subject options are those of `anthropometry`. Computed in
/// parallel without the GIL.
///
/// >>> p = humanvib.population(subjects=20, seed=1, model="thesis-9dof")
/// >>> p["succeeded"], len(p["modes"])
/// (20, 9)
// The keyword arguments are `humanvib population`'s options.
#[allow(clippy::too_many_arguments)]
#[pyfunction]
#[pyo3(signature = (*, subjects=1000, seed=0, model="thesis-11dof", cv=0.05, preset="indian-male-50", file=None, truncation="printed", girth_radii="printed"))]
pub fn population<'py>(
    py: Python<'py>,
    subjects: i64,
    seed: u64,
    model: &str,
    cv: f64,
    preset: &str,
    file: Option<PathBuf>,
    truncation: &str,
    girth_radii: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let subjects = usize::try_from(subjects)
        .ok()
        .filter(|n| (1..=10_000_000).contains(n))
        .ok_or_else(|| {
            PyValueError::new_err(format!("subjects: {subjects} is not in 1..=10000000"))
        })?;
    let model = model
        .parse::<ChainModel>()
        .map_err(|e| PyValueError::new_err(format!("model: {e}")))?;
    if !(cv.is_finite() && (0.0..1.0).contains(&cv)) {
        return Err(PyValueError::new_err(format!(
            "cv: a coefficient of variation must be in [0, 1), not {cv}"
        )));
    }
    let (truncation, girth_radii) = (
        self::truncation(truncation)?,
        self::girth_radii(girth_radii)?,
    );
    let config = PopulationConfig {
        base: subject(py, preset, file)?,
        subjects,
        seed,
        model,
        spread: Spread::uniform(cv).map_err(|e| PyValueError::new_err(e.to_string()))?,
        truncation,
        girth_radii,
    };
    let summary = py.detach(|| run_population(&config, |_| {}));
    as_python(py, &summary)
}
