//! The 33 body dimensions of the thesis's Table 3.1 and the type that holds them.

use std::fmt;

/// How a dimension is measured; decides how it scales (see [`Anthropometry::scaled`]).
///
/// ```
/// use humanvib_models::anthropometry::{Dimension, DimensionKind};
///
/// assert_eq!(Dimension::L11.kind(), DimensionKind::Depth); // chest depth
/// assert!(!DimensionKind::Girth.scales_with_stature());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DimensionKind {
    /// A height or a length along a limb: scales with stature.
    Length,
    /// A circumference.
    Girth,
    /// A side-to-side width.
    Breadth,
    /// A front-to-back thickness.
    Depth,
}

impl DimensionKind {
    /// Whether the dimension scales with stature (a length) rather than with the
    /// cross-section factor that sets the body mass.
    pub fn scales_with_stature(self) -> bool {
        self == DimensionKind::Length
    }

    /// Lower-case name: `length`, `girth`, `breadth` or `depth`.
    pub fn name(self) -> &'static str {
        match self {
            DimensionKind::Length => "length",
            DimensionKind::Girth => "girth",
            DimensionKind::Breadth => "breadth",
            DimensionKind::Depth => "depth",
        }
    }
}

macro_rules! dimensions {
    ($($var:ident = $idx:literal, $name:literal, $label:literal, $kind:ident, $cm:literal;)*) => {
        /// One of the 33 dimensions of the thesis's Table 3.1, `L1` ... `L33`.
        ///
        /// ```
        /// use humanvib_models::anthropometry::{Dimension, DimensionKind};
        ///
        /// let d = Dimension::L17;
        /// assert_eq!((d.key(), d.name(), d.number()), ("L17", "shoulder_to_elbow_length", 17));
        /// assert_eq!(d.kind(), DimensionKind::Length);
        /// assert_eq!(Dimension::from_key("L9"), Some(Dimension::L9));
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Dimension {
            $(
                #[doc = concat!($label, " (", stringify!($kind), ").")]
                $var,
            )*
        }

        impl Dimension {
            /// Every dimension, in the table's order (`L1` first).
            pub const ALL: [Dimension; 33] = [$(Dimension::$var),*];

            /// The key used in dimension files, `L1` ... `L33`.
            pub fn key(self) -> &'static str {
                match self { $(Dimension::$var => stringify!($var),)* }
            }

            /// The table's number, 1 ... 33.
            pub fn number(self) -> usize {
                match self { $(Dimension::$var => $idx,)* }
            }

            /// Snake-case name, e.g. `standing_height`.
            pub fn name(self) -> &'static str {
                match self { $(Dimension::$var => $name,)* }
            }

            /// The table's wording, e.g. `Standing Height`.
            pub fn label(self) -> &'static str {
                match self { $(Dimension::$var => $label,)* }
            }

            /// How the dimension is measured.
            pub fn kind(self) -> DimensionKind {
                match self { $(Dimension::$var => DimensionKind::$kind,)* }
            }
        }

        /// The thesis's 50th-percentile Indian male (Table 3.1), in cm.
        const INDIAN_MALE_50_CM: [f64; 33] = [$($cm),*];
    };
}

dimensions! {
    L1 = 1, "standing_height", "Standing Height", Length, 164.8;
    L2 = 2, "shoulder_height", "Shoulder Height", Length, 57.6;
    L3 = 3, "armpit_height", "Armpit Height", Length, 41.7;
    L4 = 4, "waist_height", "Waist Height", Length, 18.8;
    L5 = 5, "seated_height", "Seated Height", Length, 83.7;
    L6 = 6, "head_length", "Head Length", Length, 18.7;
    L7 = 7, "head_breadth", "Head Breadth", Breadth, 14.7;
    L8 = 8, "head_to_chin_height", "Head to Chin Height", Length, 24.3;
    L9 = 9, "neck_circumference", "Neck Circumference", Girth, 33.7;
    L10 = 10, "shoulder_breadth", "Shoulder Breadth", Breadth, 38.0;
    L11 = 11, "chest_depth", "Chest Depth", Depth, 20.1;
    L12 = 12, "chest_breadth", "Chest Breadth", Breadth, 29.8;
    L13 = 13, "waist_depth", "Waist Depth", Depth, 19.2;
    L14 = 14, "waist_breadth", "Waist Breadth", Breadth, 25.9;
    L15 = 15, "buttock_depth", "Buttock Depth", Depth, 22.5;
    L16 = 16, "hip_breadth_standing", "Hip Breadth Standing", Breadth, 33.1;
    L17 = 17, "shoulder_to_elbow_length", "Shoulder to Elbow Length", Length, 31.2;
    L18 = 18, "forearm_hand_length", "Forearm Hand Length", Length, 38.9;
    L19 = 19, "biceps_circumference", "Biceps Circumference", Girth, 24.4;
    L20 = 20, "elbow_circumference", "Elbow Circumference", Girth, 27.3;
    L21 = 21, "forearm_circumference", "Forearm Circumference", Girth, 22.8;
    L22 = 22, "wrist_circumference", "Wrist Circumference", Girth, 15.6;
    L23 = 23, "knee_height_seated", "Knee Height Seated", Length, 51.9;
    L24 = 24, "thigh_circumference", "Thigh Circumference", Girth, 46.7;
    L25 = 25, "upper_leg_circumference", "Upper leg Circumference", Girth, 42.4;
    L26 = 26, "knee_circumference", "Knee Circumference", Girth, 35.1;
    L27 = 27, "calf_circumference", "Calf Circumference", Girth, 31.9;
    L28 = 28, "ankle_circumference", "Ankle Circumference", Girth, 23.9;
    L29 = 29, "ankle_height_outside", "Ankle Height Outside", Length, 6.1;
    L30 = 30, "foot_breadth", "Foot Breadth", Breadth, 9.4;
    L31 = 31, "foot_length", "Foot Length", Length, 24.8;
    L32 = 32, "neck_height", "Neck Height", Length, 4.3;
    L33 = 33, "upper_leg_length", "Upper Leg Length", Length, 27.9;
}

impl Dimension {
    /// The dimension with file key `L1` ... `L33` (exactly so: upper-case `L`, no padding).
    pub fn from_key(key: &str) -> Option<Dimension> {
        Dimension::ALL.into_iter().find(|d| d.key() == key)
    }

    /// The dimension with the given snake-case name (e.g. `neck_circumference`).
    pub fn from_name(name: &str) -> Option<Dimension> {
        Dimension::ALL.into_iter().find(|d| d.name() == name)
    }

    /// Position in [`Dimension::ALL`] (the number minus one).
    pub fn index(self) -> usize {
        self.number() - 1
    }
}

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({})", self.key(), self.label())
    }
}

/// The names of the built-in subjects, for [`Anthropometry::preset`].
pub const PRESETS: [&str; 1] = ["indian-male-50"];

/// A value that an [`Anthropometry`] refuses.
///
/// ```
/// use humanvib_models::anthropometry::{Anthropometry, InvalidValue};
///
/// let err = Anthropometry::indian_male_50().with_body_mass(-3.0).unwrap_err();
/// assert_eq!(err, InvalidValue::BodyMass { value_kg: -3.0 });
/// assert_eq!(err.to_string(), "the body mass must be positive, got -3 kg");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InvalidValue {
    /// A dimension is zero, negative or not finite.
    #[error("dimension {dimension} must be a positive length, got {} cm", .value_m * 100.0)]
    Dimension {
        /// Which.
        dimension: Dimension,
        /// The refused value, in m.
        value_m: f64,
    },
    /// The body mass is zero, negative or not finite.
    #[error("the body mass must be positive, got {value_kg} kg")]
    BodyMass {
        /// The refused value, in kg.
        value_kg: f64,
    },
    /// A scaling target (stature or body mass) is zero, negative or not finite.
    #[error("the target {what} must be positive, got {value}")]
    ScalingTarget {
        /// `stature` or `body mass`.
        what: &'static str,
        /// The refused value (m or kg).
        value: f64,
    },
}

fn positive(v: f64) -> bool {
    v.is_finite() && v > 0.0
}

/// A subject: the 33 dimensions of Table 3.1 (held in metres) and a stated body mass.
///
/// The body mass is what the subject weighs; the chain does not use it (segment masses come
/// from the ellipsoids' volumes), but [`Anthropometry::scaled`] scales to a new one. For
/// the thesis's subject the 15 ellipsoids weigh 53.4 kg against the stated 54 kg.
///
/// ```
/// use humanvib_models::anthropometry::{Anthropometry, Dimension};
///
/// let s = Anthropometry::indian_male_50();
/// assert_eq!(s.name(), "indian-male-50");
/// assert!((s.get(Dimension::L1) - 1.648).abs() < 1e-12); // SI inside
/// assert!((s.get_cm(Dimension::L1) - 164.8).abs() < 1e-9);
/// assert_eq!(s.body_mass_kg(), 54.0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Anthropometry {
    name: String,
    body_mass_kg: f64,
    dimensions_m: [f64; 33],
}

impl Anthropometry {
    /// A subject from its dimensions in metres (in [`Dimension::ALL`] order) and body mass.
    ///
    /// Every dimension and the body mass must be positive and finite.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Dimension, InvalidValue};
    ///
    /// let mut dims = *Anthropometry::indian_male_50().dimensions_m();
    /// dims[Dimension::L9.index()] = 0.0;
    /// let err = Anthropometry::new("bad", 54.0, dims).unwrap_err();
    /// assert_eq!(err, InvalidValue::Dimension { dimension: Dimension::L9, value_m: 0.0 });
    /// ```
    pub fn new(
        name: impl Into<String>,
        body_mass_kg: f64,
        dimensions_m: [f64; 33],
    ) -> Result<Self, InvalidValue> {
        if let Some(d) = Dimension::ALL
            .into_iter()
            .find(|d| !positive(dimensions_m[d.index()]))
        {
            return Err(InvalidValue::Dimension {
                dimension: d,
                value_m: dimensions_m[d.index()],
            });
        }
        if !positive(body_mass_kg) {
            return Err(InvalidValue::BodyMass {
                value_kg: body_mass_kg,
            });
        }
        Ok(Self {
            name: name.into(),
            body_mass_kg,
            dimensions_m,
        })
    }

    /// The same, with the dimensions in centimetres.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Dimension};
    ///
    /// let cm = Anthropometry::indian_male_50().dimensions_cm();
    /// let again = Anthropometry::from_cm("copy", 54.0, cm)?;
    /// assert!((again.get(Dimension::L33) - 0.279).abs() < 1e-12);
    /// # Ok::<(), humanvib_models::anthropometry::InvalidValue>(())
    /// ```
    pub fn from_cm(
        name: impl Into<String>,
        body_mass_kg: f64,
        dimensions_cm: [f64; 33],
    ) -> Result<Self, InvalidValue> {
        Self::new(name, body_mass_kg, dimensions_cm.map(|v| v / 100.0))
    }

    /// The thesis's 50th-percentile Indian male, 54 kg (Table 3.1): preset `indian-male-50`.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Dimension};
    ///
    /// let s = Anthropometry::indian_male_50();
    /// assert!((s.get_cm(Dimension::L25) - 42.4).abs() < 1e-9);
    /// ```
    pub fn indian_male_50() -> Self {
        Self {
            name: PRESETS[0].to_owned(),
            body_mass_kg: 54.0,
            dimensions_m: INDIAN_MALE_50_CM.map(|v| v / 100.0),
        }
    }

    /// A built-in subject by name (see [`PRESETS`]).
    ///
    /// ```
    /// use humanvib_models::anthropometry::Anthropometry;
    ///
    /// assert_eq!(Anthropometry::preset("indian-male-50"), Some(Anthropometry::indian_male_50()));
    /// assert_eq!(Anthropometry::preset("nobody"), None);
    /// ```
    pub fn preset(name: &str) -> Option<Self> {
        match name {
            "indian-male-50" => Some(Self::indian_male_50()),
            _ => None,
        }
    }

    /// The subject's name (a preset's name, a file's `name`, or what the caller gave).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The same subject under another name.
    pub fn with_name(mut self, name: impl Into<String>) -> Self {
        self.name = name.into();
        self
    }

    /// The stated body mass, in kg.
    pub fn body_mass_kg(&self) -> f64 {
        self.body_mass_kg
    }

    /// The stature (standing height, `L1`), in m.
    pub fn stature_m(&self) -> f64 {
        self.get(Dimension::L1)
    }

    /// A dimension, in m.
    pub fn get(&self, d: Dimension) -> f64 {
        self.dimensions_m[d.index()]
    }

    /// A dimension, in cm.
    pub fn get_cm(&self, d: Dimension) -> f64 {
        self.get(d) * 100.0
    }

    /// Every dimension in m, in [`Dimension::ALL`] order.
    pub fn dimensions_m(&self) -> &[f64; 33] {
        &self.dimensions_m
    }

    /// Every dimension in cm, in [`Dimension::ALL`] order.
    pub fn dimensions_cm(&self) -> [f64; 33] {
        self.dimensions_m.map(|v| v * 100.0)
    }

    /// The same subject with one dimension (in m) replaced.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Dimension};
    ///
    /// let s = Anthropometry::indian_male_50().with(Dimension::L6, 0.20)?;
    /// assert_eq!(s.get(Dimension::L6), 0.20);
    /// assert!(Anthropometry::indian_male_50().with(Dimension::L6, -1.0).is_err());
    /// # Ok::<(), humanvib_models::anthropometry::InvalidValue>(())
    /// ```
    pub fn with(mut self, d: Dimension, value_m: f64) -> Result<Self, InvalidValue> {
        if !positive(value_m) {
            return Err(InvalidValue::Dimension {
                dimension: d,
                value_m,
            });
        }
        self.dimensions_m[d.index()] = value_m;
        Ok(self)
    }

    /// The same subject with another stated body mass (kg); the dimensions are unchanged.
    pub fn with_body_mass(mut self, body_mass_kg: f64) -> Result<Self, InvalidValue> {
        if !positive(body_mass_kg) {
            return Err(InvalidValue::BodyMass {
                value_kg: body_mass_kg,
            });
        }
        self.body_mass_kg = body_mass_kg;
        Ok(self)
    }

    /// Built without checks, for callers that derived every value from checked ones.
    pub(crate) fn from_parts(name: String, body_mass_kg: f64, dimensions_m: [f64; 33]) -> Self {
        Self {
            name,
            body_mass_kg,
            dimensions_m,
        }
    }
}
