//! The thesis's anthropometric chain: from a subject's 33 body dimensions to the parameters
//! and natural frequencies of every seated model.
//!
//! 1. [`Anthropometry`]: the dimensions of Table 3.1 (SI inside, cm in files), with the
//!    thesis's 50th-percentile Indian male as preset `indian-male-50`; other subjects from
//!    a dimension file ([`Anthropometry::from_toml_str`]) or by geometric scaling
//!    ([`Anthropometry::scaled`]).
//! 2. [`Segment`]: the 15 ellipsoids of Table 3.2, their masses (density 1062 kg/m^3) and
//!    their stiffnesses S_v = pi E a b / (c I), S_h = pi E a c / (b I) (Table 3.3), with
//!    I = 3.66 as printed or ln 39 ([`Truncation`]).
//! 3. [`Chain`]: the joint springs of Table 3.4 (series combinations), the model springs of
//!    Table 3.6 and the model masses of Table 3.7.
//! 4. [`ChainModel`]: the parameters of each seated variant (`From<&Chain>` for every
//!    `<Variant>Params` of [`crate::thesis`]), linearized through the generated run-time
//!    path, `Params::linearize()`.
//! 5. Populations ([`population_frequencies`], [`sample_subjects`],
//!    [`frequency_statistics`], [`run_population`]) and a subject's tables ([`SubjectTables`]).
//!
//! Where the thesis's printed formulas and values disagree the code follows the physically
//! consistent reading; `docs/anthropometry.md` lists each case and why.
//!
//! ```
//! use humanvib_models::anthropometry::{Anthropometry, Chain, ChainModel, Truncation};
//!
//! let subject = Anthropometry::indian_male_50().scaled(1.75, 68.0)?;
//! let chain = Chain::new(&subject, Truncation::Printed);
//! let f = ChainModel::Thesis9Dof.frequencies_hz(&chain).unwrap();
//! assert_eq!(f.len(), 9);
//! # Ok::<(), humanvib_models::anthropometry::InvalidValue>(())
//! ```

mod chain;
mod dimensions;
mod file;
mod population;
mod scaling;
mod segments;
mod subject_tables;

pub use chain::{
    ArmLengths, Chain, ChainModel, ChainSettings, FrequencyError, JointSpring, ModelMasses,
    ModelSprings, UnknownModel,
};
pub use dimensions::{Anthropometry, Dimension, DimensionKind, InvalidValue, PRESETS};
pub use file::{DimensionsError, DimensionsErrorKind};
pub use population::{
    InvalidSpread, ModeStatistics, PopulationConfig, PopulationFailure, PopulationSummary, Spread,
    frequency_statistics, percentile, population_frequencies, population_frequencies_with,
    run_population, sample_subjects,
};
pub use scaling::ScaleFactors;
pub use segments::{
    BONE_MODULUS_PA, DENSITY_KG_PER_M3, Ellipsoid, GirthRadii, Segment, SegmentProperties,
    TISSUE_MODULUS_PA, TRUNCATION_FACTOR, TRUNCATION_LOG_EXACT, TRUNCATION_LOG_PRINTED, Truncation,
    elastic_modulus_pa,
};
pub use subject_tables::{
    ConstantsSection, JointSpringRow, ModelSection, Ordered, SegmentRow, SubjectSection,
    SubjectTables,
};

/// The former name of [`SubjectTables`], kept while its callers move to the new one.
pub type Report = SubjectTables;
