//! The 15 ellipsoid segments (Table 3.2) and their stiffnesses (Table 3.3).

use super::dimensions::{Anthropometry, Dimension, Dimension::*};
use std::f64::consts::{PI, TAU};
use std::fmt;

/// Density of every segment, kg/m^3 (the thesis's 1.062e-3 kg/cm^3).
pub const DENSITY_KG_PER_M3: f64 = 1062.0;

/// Elastic modulus of bone, Pa (the thesis's 2.26e11 dyne/cm^2).
pub const BONE_MODULUS_PA: f64 = 2.26e10;

/// Elastic modulus of soft tissue, Pa (the thesis's 7.5e4 dyne/cm^2).
pub const TISSUE_MODULUS_PA: f64 = 7.5e3;

/// The truncation factor t = 1 - d/c of every segment (d = 0.95 c, eq. 3.2).
pub const TRUNCATION_FACTOR: f64 = 0.05;

/// I = ln((2 - t)/t) as the thesis prints and uses it: 3.66.
pub const TRUNCATION_LOG_PRINTED: f64 = 3.66;

/// I = ln((2 - t)/t) = ln 39 for t = 0.05, unrounded.
pub const TRUNCATION_LOG_EXACT: f64 = 3.663_561_646_129_646_3;

/// The segments' elastic modulus E = sqrt(Eb Et), Pa (1.3019e7 Pa).
///
/// ```
/// use humanvib_models::anthropometry::elastic_modulus_pa;
///
/// assert!((elastic_modulus_pa() - 1.3019e7).abs() < 1e3);
/// ```
pub fn elastic_modulus_pa() -> f64 {
    (BONE_MODULUS_PA * TISSUE_MODULUS_PA).sqrt()
}

/// Which value of the truncation integral I = ln((2 - t)/t) the stiffnesses use.
///
/// ```
/// use humanvib_models::anthropometry::Truncation;
///
/// assert_eq!(Truncation::default(), Truncation::Printed);
/// assert_eq!(Truncation::Printed.log_factor(), 3.66);
/// assert!((Truncation::Exact.log_factor() - 39f64.ln()).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Truncation {
    /// I = 3.66, as printed: reproduces the thesis's Tables 3.3-3.6.
    #[default]
    Printed,
    /// I = ln 39 = 3.6636: every stiffness 0.097 % lower (ratio 3.66 / 3.6636).
    Exact,
}

impl Truncation {
    /// The value of I.
    pub fn log_factor(self) -> f64 {
        match self {
            Truncation::Printed => TRUNCATION_LOG_PRINTED,
            Truncation::Exact => TRUNCATION_LOG_EXACT,
        }
    }

    /// `printed` or `exact`.
    pub fn name(self) -> &'static str {
        match self {
            Truncation::Printed => "printed",
            Truncation::Exact => "exact",
        }
    }
}

/// How the radii of the round segments, a girth over 2 pi (neck, arms, legs), are taken.
///
/// They are the only semi-axes that are not exact in 0.005 cm (the others are halves and
/// quarters of dimensions measured to 0.1 cm), and Table 3.2 prints them rounded to
/// 0.01 cm; the thesis computed its masses and stiffnesses from the rounded radii (the
/// neck: a = 33.7 / 2 pi = 5.3635 cm printed and used as 5.36 cm, M2 = 0.549 kg).
///
/// ```
/// use humanvib_models::anthropometry::GirthRadii;
///
/// assert_eq!(GirthRadii::default(), GirthRadii::Printed);
/// assert_eq!(GirthRadii::Printed.apply(0.053635), 0.0536);
/// assert_eq!(GirthRadii::Exact.apply(0.053635), 0.053635);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum GirthRadii {
    /// Rounded to 0.01 cm, as Table 3.2 prints them: reproduces the thesis's masses.
    #[default]
    Printed,
    /// Unrounded, L / 2 pi.
    Exact,
}

impl GirthRadii {
    /// A girth radius (m) taken this way.
    pub fn apply(self, radius_m: f64) -> f64 {
        match self {
            // 0.01 cm = 1e-4 m.
            GirthRadii::Printed => (radius_m * 1e4).round() / 1e4,
            GirthRadii::Exact => radius_m,
        }
    }

    /// `printed` or `exact`.
    pub fn name(self) -> &'static str {
        match self {
            GirthRadii::Printed => "printed",
            GirthRadii::Exact => "exact",
        }
    }
}

/// One of the 15 ellipsoid segments of the Nigam-Malik body.
///
/// ```
/// use humanvib_models::anthropometry::Segment;
///
/// assert_eq!(Segment::ALL.len(), 15);
/// assert_eq!(Segment::UpperTorso.name(), "upper_torso");
/// assert_eq!(Segment::UpperTorso.number(), 3); // M3, S3 in the thesis
/// assert_eq!(Segment::CentralTorso.number(), 8);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Segment {
    /// Head (M1).
    Head,
    /// Neck (M2).
    Neck,
    /// Upper torso (M3).
    UpperTorso,
    /// Central torso (M8).
    CentralTorso,
    /// Lower torso, the pelvis (M9).
    LowerTorso,
    /// Right upper arm (M4).
    RightUpperArm,
    /// Left upper arm (M5).
    LeftUpperArm,
    /// Right lower arm with hand (M6).
    RightLowerArm,
    /// Left lower arm with hand (M7).
    LeftLowerArm,
    /// Right upper leg, the thigh (M10).
    RightUpperLeg,
    /// Left upper leg (M11).
    LeftUpperLeg,
    /// Right lower leg, the shank (M12).
    RightLowerLeg,
    /// Left lower leg (M13).
    LeftLowerLeg,
    /// Right foot (M14).
    RightFoot,
    /// Left foot (M15).
    LeftFoot,
}

impl Segment {
    /// Every segment, in Table 3.2's row order (left and right after one another).
    pub const ALL: [Segment; 15] = [
        Segment::Head,
        Segment::Neck,
        Segment::UpperTorso,
        Segment::CentralTorso,
        Segment::LowerTorso,
        Segment::RightUpperArm,
        Segment::LeftUpperArm,
        Segment::RightLowerArm,
        Segment::LeftLowerArm,
        Segment::RightUpperLeg,
        Segment::LeftUpperLeg,
        Segment::RightLowerLeg,
        Segment::LeftLowerLeg,
        Segment::RightFoot,
        Segment::LeftFoot,
    ];

    /// Snake-case name, e.g. `right_upper_arm`.
    pub fn name(self) -> &'static str {
        match self {
            Segment::Head => "head",
            Segment::Neck => "neck",
            Segment::UpperTorso => "upper_torso",
            Segment::CentralTorso => "central_torso",
            Segment::LowerTorso => "lower_torso",
            Segment::RightUpperArm => "right_upper_arm",
            Segment::LeftUpperArm => "left_upper_arm",
            Segment::RightLowerArm => "right_lower_arm",
            Segment::LeftLowerArm => "left_lower_arm",
            Segment::RightUpperLeg => "right_upper_leg",
            Segment::LeftUpperLeg => "left_upper_leg",
            Segment::RightLowerLeg => "right_lower_leg",
            Segment::LeftLowerLeg => "left_lower_leg",
            Segment::RightFoot => "right_foot",
            Segment::LeftFoot => "left_foot",
        }
    }

    /// The segment with the given snake-case name.
    pub fn from_name(name: &str) -> Option<Segment> {
        Segment::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The thesis's index i of M_i and S_i (1 head, 2 neck, 3 upper torso, 4-5 upper arms,
    /// 6-7 lower arms, 8 central torso, 9 lower torso, 10-11 upper legs, 12-13 lower legs,
    /// 14-15 feet; right before left).
    pub fn number(self) -> usize {
        match self {
            Segment::Head => 1,
            Segment::Neck => 2,
            Segment::UpperTorso => 3,
            Segment::RightUpperArm => 4,
            Segment::LeftUpperArm => 5,
            Segment::RightLowerArm => 6,
            Segment::LeftLowerArm => 7,
            Segment::CentralTorso => 8,
            Segment::LowerTorso => 9,
            Segment::RightUpperLeg => 10,
            Segment::LeftUpperLeg => 11,
            Segment::RightLowerLeg => 12,
            Segment::LeftLowerLeg => 13,
            Segment::RightFoot => 14,
            Segment::LeftFoot => 15,
        }
    }

    /// The segment with the thesis's index i (1 ... 15).
    pub fn from_number(i: usize) -> Option<Segment> {
        Segment::ALL.into_iter().find(|s| s.number() == i)
    }

    /// Position in [`Segment::ALL`].
    pub fn index(self) -> usize {
        // The variants are declared in `ALL`'s order.
        self as usize
    }

    /// The semi-axes in the physically consistent reading of Table 3.2 (see
    /// `docs/anthropometry.md`): a side-to-side, b fore-and-aft, c vertical, so that
    /// S_v = pi E a b / (c I) is the stiffness along the vertical axis and
    /// S_h = pi E a c / (b I) the fore-and-aft one.
    ///
    /// Two rows differ from the printed formulas, and follow the printed values instead:
    /// upper legs a = c = L25 / 2 pi, b = L33 (the formula c = (L2 - L17 - L23) / 2 is
    /// negative), and lower legs b = L27 / 2 pi (not L25 / 2 pi).
    ///
    /// The girth radii are unrounded here; [`Segment::semi_axes_with`] rounds them as
    /// printed.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Segment};
    ///
    /// let e = Segment::Head.semi_axes(&Anthropometry::indian_male_50());
    /// assert!((e.a_m - 0.0735).abs() < 1e-12 && (e.c_m - 0.0935).abs() < 1e-12);
    /// ```
    pub fn semi_axes(self, s: &Anthropometry) -> Ellipsoid {
        self.semi_axes_with(s, GirthRadii::Exact)
    }

    /// The semi-axes with the girth radii (L / 2 pi) taken as `radii` says.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, GirthRadii, Segment};
    ///
    /// let e = Segment::Neck.semi_axes_with(&Anthropometry::indian_male_50(), GirthRadii::Printed);
    /// assert_eq!((e.a_m, e.b_m), (0.0536, 0.0536)); // Table 3.2: 5.36 cm
    /// ```
    pub fn semi_axes_with(self, s: &Anthropometry, radii: GirthRadii) -> Ellipsoid {
        let l = |d: Dimension| s.get(d);
        let round = |d: Dimension| radii.apply(s.get(d) / TAU); // radius of a circular girth
        let (a, b, c) = match self {
            Segment::Head => (l(L7) / 2.0, l(L7) / 2.0, l(L6) / 2.0),
            Segment::Neck => (round(L9), round(L9), l(L32)),
            Segment::UpperTorso => (l(L12) / 2.0, l(L11) / 2.0, l(L17) / 2.0),
            Segment::CentralTorso => (l(L14) / 2.0, l(L13) / 2.0, (l(L17) + l(L18)) / 4.0),
            Segment::LowerTorso => (l(L16) / 2.0, l(L15) / 2.0, l(L18) / 4.0),
            Segment::RightUpperArm | Segment::LeftUpperArm => {
                (round(L19), round(L19), l(L17) / 2.0)
            }
            Segment::RightLowerArm | Segment::LeftLowerArm => {
                (round(L21), round(L21), l(L18) / 2.0)
            }
            // Seated, the thigh's long axis (b = L33) is horizontal; its round cross-section
            // gives the other two (contradiction 8).
            Segment::RightUpperLeg | Segment::LeftUpperLeg => (round(L25), l(L33), round(L25)),
            // The calf girth for both horizontal axes (contradiction 9).
            Segment::RightLowerLeg | Segment::LeftLowerLeg => {
                (round(L27), round(L27), (l(L23) - l(L29)) / 2.0)
            }
            Segment::RightFoot | Segment::LeftFoot => (l(L30) / 2.0, l(L31) / 2.0, l(L29) / 2.0),
        };
        Ellipsoid {
            a_m: a,
            b_m: b,
            c_m: c,
        }
    }

    /// Which dimensions each semi-axis is made of, as (a, b, c); used by the scaling rule.
    pub(crate) fn axis_dimensions(self) -> [&'static [Dimension]; 3] {
        match self {
            Segment::Head => [&[L7], &[L7], &[L6]],
            Segment::Neck => [&[L9], &[L9], &[L32]],
            Segment::UpperTorso => [&[L12], &[L11], &[L17]],
            Segment::CentralTorso => [&[L14], &[L13], &[L17, L18]],
            Segment::LowerTorso => [&[L16], &[L15], &[L18]],
            Segment::RightUpperArm | Segment::LeftUpperArm => [&[L19], &[L19], &[L17]],
            Segment::RightLowerArm | Segment::LeftLowerArm => [&[L21], &[L21], &[L18]],
            Segment::RightUpperLeg | Segment::LeftUpperLeg => [&[L25], &[L33], &[L25]],
            Segment::RightLowerLeg | Segment::LeftLowerLeg => [&[L27], &[L27], &[L23, L29]],
            Segment::RightFoot | Segment::LeftFoot => [&[L30], &[L31], &[L29]],
        }
    }
}

impl fmt::Display for Segment {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The semi-axes of an ellipsoid, m: a side-to-side, b fore-and-aft, c vertical.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipsoid {
    /// Semi-axis a, m.
    pub a_m: f64,
    /// Semi-axis b, m.
    pub b_m: f64,
    /// Semi-axis c (vertical), m.
    pub c_m: f64,
}

impl Ellipsoid {
    /// The full ellipsoid's volume 4/3 pi a b c, m^3.
    pub fn volume_m3(&self) -> f64 {
        4.0 / 3.0 * PI * self.a_m * self.b_m * self.c_m
    }

    /// Mass at [`DENSITY_KG_PER_M3`], kg.
    ///
    /// ```
    /// use humanvib_models::anthropometry::Ellipsoid;
    ///
    /// // The thesis's head: a = b = 7.35 cm, c = 9.35 cm, M1 = 2.247 kg.
    /// let head = Ellipsoid { a_m: 0.0735, b_m: 0.0735, c_m: 0.0935 };
    /// assert!((head.mass_kg() - 2.247).abs() < 5e-4);
    /// ```
    pub fn mass_kg(&self) -> f64 {
        DENSITY_KG_PER_M3 * self.volume_m3()
    }

    /// Vertical (axial) stiffness S_v = pi E a b / (c I), N/m.
    pub fn vertical_stiffness(&self, truncation: Truncation) -> f64 {
        PI * elastic_modulus_pa() * self.a_m * self.b_m / (self.c_m * truncation.log_factor())
    }

    /// Horizontal stiffness S_h = pi E a c / (b I), N/m.
    pub fn horizontal_stiffness(&self, truncation: Truncation) -> f64 {
        PI * elastic_modulus_pa() * self.a_m * self.c_m / (self.b_m * truncation.log_factor())
    }
}

/// A segment with its geometry, mass and stiffnesses (a row of Tables 3.2 and 3.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentProperties {
    /// Which segment.
    pub segment: Segment,
    /// Its semi-axes.
    pub ellipsoid: Ellipsoid,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Vertical stiffness S_v, N/m.
    pub sv_n_per_m: f64,
    /// Horizontal stiffness S_h, N/m.
    pub sh_n_per_m: f64,
}

impl SegmentProperties {
    /// The properties of `segment` for `subject`, with the girth radii rounded as printed
    /// ([`GirthRadii::Printed`]).
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Segment, SegmentProperties, Truncation};
    ///
    /// let p = SegmentProperties::of(Segment::Head, &Anthropometry::indian_male_50(), Truncation::Printed);
    /// assert!((p.sv_n_per_m / 645.93e3 - 1.0).abs() < 2e-3); // Table 3.3, S1
    /// ```
    pub fn of(segment: Segment, subject: &Anthropometry, truncation: Truncation) -> Self {
        Self::with(segment, subject, truncation, GirthRadii::Printed)
    }

    /// The properties of `segment` for `subject`, the girth radii taken as `radii` says.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{
    ///     Anthropometry, GirthRadii, Segment, SegmentProperties, Truncation,
    /// };
    ///
    /// let s = Anthropometry::indian_male_50();
    /// let exact = SegmentProperties::with(Segment::Neck, &s, Truncation::Printed, GirthRadii::Exact);
    /// assert!((exact.mass_kg / 0.549 - 1.0 - 0.0023).abs() < 1e-4); // 0.23 % above M2
    /// ```
    pub fn with(
        segment: Segment,
        subject: &Anthropometry,
        truncation: Truncation,
        radii: GirthRadii,
    ) -> Self {
        let e = segment.semi_axes_with(subject, radii);
        Self {
            segment,
            ellipsoid: e,
            mass_kg: e.mass_kg(),
            sv_n_per_m: e.vertical_stiffness(truncation),
            sh_n_per_m: e.horizontal_stiffness(truncation),
        }
    }
}
