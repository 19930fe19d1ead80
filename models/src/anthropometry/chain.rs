//! From segments to the model: joint springs (Table 3.4), model springs (Table 3.6), model
//! masses (Table 3.7), and the parameters of every seated variant and of the standing body.

use super::dimensions::{Anthropometry, Dimension};
use super::segments::{GirthRadii, Segment, SegmentProperties, Truncation};
use crate::standing::{
    Standing15Seg, Standing15SegParams, Standing15SegPlanar, Standing15SegPlanarParams,
};
use crate::thesis::{
    SeatedLumpedBackrest, SeatedLumpedBackrestDamped, SeatedLumpedBackrestDampedParams,
    SeatedLumpedBackrestParams, SeatedLumpedFree, SeatedLumpedFreeDamped,
    SeatedLumpedFreeDampedParams, SeatedLumpedFreeParams, SeatedPendulumBackrest,
    SeatedPendulumBackrestDamped, SeatedPendulumBackrestDampedParams, SeatedPendulumBackrestParams,
    SeatedPendulumFree, SeatedPendulumFreeDamped, SeatedPendulumFreeDampedParams,
    SeatedPendulumFreeParams, Thesis9Dof, Thesis9DofParams, Thesis11Dof, Thesis11DofParams,
};
use humanvib::modal::ModalError;
use humanvib::{LinearSystem, MassStiffness, Model, ModelError};
use std::fmt;
use std::str::FromStr;

/// Two springs in series.
fn series(a: f64, b: f64) -> f64 {
    a * b / (a + b)
}

/// Three springs in series (Table 3.6's k1v form, abc / (ab + bc + ca)).
fn series3(a: f64, b: f64, c: f64) -> f64 {
    a * b * c / (a * b + b * c + c * a)
}

/// A spring of Table 3.4 joining adjacent segments (or one segment's own stiffness).
///
/// ```
/// use humanvib_models::anthropometry::{Anthropometry, Chain, Segment, Truncation};
///
/// let chain = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed);
/// let k2 = chain.joint_spring("K2").unwrap();
/// assert_eq!(k2.segments, [Segment::Neck, Segment::UpperTorso]);
/// let (n, ut) = (chain.segment(Segment::Neck), chain.segment(Segment::UpperTorso));
/// let series = n.sv_n_per_m * ut.sv_n_per_m / (n.sv_n_per_m + ut.sv_n_per_m);
/// assert_eq!(k2.vertical_n_per_m, series);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointSpring {
    /// The table's designation, `K1` ... `K14`.
    pub designation: &'static str,
    /// The segments it is made of: one (its own stiffness) or two (in series).
    pub segments: &'static [Segment],
    /// Vertical stiffness, N/m.
    pub vertical_n_per_m: f64,
    /// Horizontal stiffness, N/m.
    pub horizontal_n_per_m: f64,
}

use Segment::*;

/// Table 3.4's rows: designation and the segments in series.
const JOINTS: [(&str, &[Segment]); 14] = [
    ("K1", &[Head]),
    ("K2", &[Neck, UpperTorso]),
    ("K3", &[UpperTorso, CentralTorso]),
    ("K4", &[UpperTorso, RightUpperArm]),
    ("K5", &[UpperTorso, LeftUpperArm]),
    ("K6", &[RightLowerArm]),
    ("K7", &[LeftLowerArm]),
    ("K8", &[CentralTorso, LowerTorso]),
    ("K9", &[LowerTorso, RightUpperLeg]),
    ("K10", &[LowerTorso, LeftUpperLeg]),
    ("K11", &[RightUpperLeg, RightLowerLeg]),
    ("K12", &[LeftUpperLeg, LeftLowerLeg]),
    ("K13", &[RightFoot]),
    ("K14", &[LeftFoot]),
];

/// The lumped model's springs (Table 3.6 = Table 4.2), N/m, in the table's order; `k8h`
/// closes the torso's fore-and-aft chain in the variants without backrest.
///
/// ```
/// use humanvib_models::anthropometry::{Anthropometry, Chain, Truncation};
///
/// let k = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed).model_springs;
/// assert!((k.k1v / 209.86e3 - 1.0).abs() < 2e-3);
/// assert_eq!(k.k8h, Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed)
///     .joint_spring("K8").unwrap().horizontal_n_per_m);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ModelSprings {
    /// k34 = K3h: central to upper torso, horizontal.
    pub k34: f64,
    /// k2h = S9h: pelvis on the seat, horizontal.
    pub k2h: f64,
    /// k21 = K9h + K10h: pelvis to legs, horizontal.
    pub k21: f64,
    /// k1h = K11h K13h/(K11h + K13h) + K12h K14h/(K12h + K14h): legs to floor, horizontal.
    pub k1h: f64,
    /// k54 = K1v K2v/(K1v + K2v): head and neck on the upper torso.
    pub k54: f64,
    /// k43 = K3v: upper on central torso, vertical.
    pub k43: f64,
    /// k32 = K8v: central torso on the pelvis, vertical.
    pub k32: f64,
    /// k42 = S3v S9v/(S3v + S9v): upper torso to pelvis (the backbone), vertical.
    pub k42: f64,
    /// k2v = S9v: pelvis on the seat, vertical.
    pub k2v: f64,
    /// k1v = both legs' K9v, K11v, K13v in series, in parallel: legs to floor, vertical.
    pub k1v: f64,
    /// k4h = S8h (printed formula S9h, contradiction 3): upper torso on the backrest.
    pub k4h: f64,
    /// k4v = S8v (printed formula S9v, contradiction 3): upper torso on the backrest.
    pub k4v: f64,
    /// k8h = K8h (Table 3.4): central torso to pelvis, horizontal; only without backrest.
    pub k8h: f64,
}

impl ModelSprings {
    /// Every spring with its name in the model, in the order of Table 3.6, N/m.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Chain, Truncation};
    ///
    /// let k = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed).model_springs;
    /// assert_eq!(k.named()[0], ("k34", k.k34));
    /// assert_eq!(k.get("k8h"), Some(k.k8h));
    /// assert_eq!(k.get("k99"), None);
    /// ```
    pub fn named(&self) -> [(&'static str, f64); 13] {
        macro_rules! named {
            ($s:expr; $($k:ident),*) => { [$((stringify!($k), $s.$k)),*] };
        }
        named!(self; k34, k2h, k21, k1h, k54, k43, k32, k42, k2v, k1v, k4h, k4v, k8h)
    }

    /// The spring named `name` in the model, N/m.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.named()
            .into_iter()
            .find(|(n, _)| *n == name)
            .map(|(_, k)| k)
    }
}

/// The model's masses (Table 3.7 / 4.3 with the arms separate), kg.
///
/// ```
/// use humanvib_models::anthropometry::{Anthropometry, Chain, Truncation};
///
/// let chain = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed);
/// let m = chain.model_masses;
/// assert!((m.m4 - 10.395).abs() < 0.01); // M3, the upper torso alone
/// assert_eq!(m.m4_lumped(), m.m4 + m.m6 + m.m7);
/// assert!((m.total() - chain.segment_mass_kg()).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ModelMasses {
    /// m1 = M10 + ... + M15: legs and feet.
    pub m1: f64,
    /// m2 = M9: lower torso (pelvis).
    pub m2: f64,
    /// m3 = M8: central torso.
    pub m3: f64,
    /// m4 = M3: the upper torso alone (the lumped variants use [`ModelMasses::m4_lumped`]).
    pub m4: f64,
    /// m5 = M1 + M2: head and neck.
    pub m5: f64,
    /// m6 = M4 + M5: both upper arms.
    pub m6: f64,
    /// m7 = M6 + M7: both lower arms.
    pub m7: f64,
}

impl ModelMasses {
    /// The lumped variants' m4 = M3 + M4 + M5 + M6 + M7 (14.76 kg, not Table 3.7's 10.34).
    pub fn m4_lumped(&self) -> f64 {
        self.m4 + self.m6 + self.m7
    }

    /// All seven masses, m1 ... m7.
    pub fn total(&self) -> f64 {
        self.m1 + self.m2 + self.m3 + self.m4 + self.m5 + self.m6 + self.m7
    }
}

/// Lengths of the arms' double pendulum, m.
///
/// ```
/// use humanvib_models::anthropometry::{Anthropometry, Chain, Truncation};
///
/// let l = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed).arm_lengths;
/// assert_eq!((l.l1, l.l2), (0.312, 0.389));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ArmLengths {
    /// l1 = L17, the upper arm.
    pub l1: f64,
    /// l2 = L18, the forearm with hand.
    pub l2: f64,
}

/// How the chain rounds: the truncation integral and the girth radii. A [`Truncation`] alone
/// converts into settings with the girth radii as printed.
///
/// ```
/// use humanvib_models::anthropometry::{ChainSettings, GirthRadii, Truncation};
///
/// let s = ChainSettings::from(Truncation::Exact);
/// assert_eq!((s.truncation, s.girth_radii), (Truncation::Exact, GirthRadii::Printed));
/// assert_eq!(ChainSettings::default().truncation, Truncation::Printed);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct ChainSettings {
    /// The truncation integral I.
    pub truncation: Truncation,
    /// How the girth radii are taken.
    pub girth_radii: GirthRadii,
}

impl From<Truncation> for ChainSettings {
    fn from(truncation: Truncation) -> Self {
        ChainSettings {
            truncation,
            girth_radii: GirthRadii::Printed,
        }
    }
}

/// The whole calculation chain for one subject: segments, joint springs, model springs and
/// masses, from which every seated variant's parameters follow.
///
/// ```
/// use humanvib_models::anthropometry::{Anthropometry, Chain, Truncation};
///
/// let chain = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed);
/// assert!((chain.model_springs.k54 / 261.90e3 - 1.0).abs() < 2e-3); // Table 3.6
/// assert!((chain.model_masses.m4_lumped() - 14.76).abs() < 0.03); // the 9-DOF mass matrix
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// The truncation integral the stiffnesses use.
    pub truncation: Truncation,
    /// How the girth radii are taken.
    pub girth_radii: GirthRadii,
    /// The 15 segments, in [`Segment::ALL`] order.
    pub segments: [SegmentProperties; 15],
    /// Table 3.4's 14 springs, K1 ... K14.
    pub joint_springs: [JointSpring; 14],
    /// Table 3.6's springs (and k8h).
    pub model_springs: ModelSprings,
    /// Table 3.7's masses, arms separate.
    pub model_masses: ModelMasses,
    /// The arms' pendulum lengths.
    pub arm_lengths: ArmLengths,
}

impl Chain {
    /// Runs the chain for `subject`, the girth radii rounded as printed
    /// ([`GirthRadii::Printed`]).
    pub fn new(subject: &Anthropometry, truncation: Truncation) -> Self {
        Chain::with(subject, truncation, GirthRadii::Printed)
    }

    /// Runs the chain for `subject`, the girth radii taken as `radii` says.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Chain, GirthRadii, Segment, Truncation};
    ///
    /// let s = Anthropometry::indian_male_50();
    /// let printed = Chain::new(&s, Truncation::Printed);
    /// let exact = Chain::with(&s, Truncation::Printed, GirthRadii::Exact);
    /// let neck = |c: &Chain| c.segment(Segment::Neck).mass_kg;
    /// assert!((neck(&printed) / 0.549 - 1.0).abs() < 2e-3); // Table 3.2, M2
    /// assert!(neck(&exact) > neck(&printed));
    /// ```
    pub fn with(subject: &Anthropometry, truncation: Truncation, radii: GirthRadii) -> Self {
        let segments = Segment::ALL.map(|s| SegmentProperties::with(s, subject, truncation, radii));
        let seg = |s: Segment| segments[s.index()];
        let joint_springs = JOINTS.map(|(designation, parts)| {
            // One segment alone, or two in series.
            let combine = |f: fn(&SegmentProperties) -> f64| {
                parts
                    .iter()
                    .map(|s| f(&seg(*s)))
                    .reduce(series)
                    .unwrap_or(0.0)
            };
            JointSpring {
                designation,
                segments: parts,
                vertical_n_per_m: combine(|p| p.sv_n_per_m),
                horizontal_n_per_m: combine(|p| p.sh_n_per_m),
            }
        });
        let kv = |i: usize| joint_springs[i - 1].vertical_n_per_m;
        let kh = |i: usize| joint_springs[i - 1].horizontal_n_per_m;
        let (ut, ct, lt) = (seg(UpperTorso), seg(CentralTorso), seg(LowerTorso));
        let model_springs = ModelSprings {
            k34: kh(3),
            k2h: lt.sh_n_per_m,
            k21: kh(9) + kh(10),
            k1h: series(kh(11), kh(13)) + series(kh(12), kh(14)),
            k54: series(kv(1), kv(2)),
            k43: kv(3),
            k32: kv(8),
            k42: series(ut.sv_n_per_m, lt.sv_n_per_m),
            k2v: lt.sv_n_per_m,
            k1v: series3(kv(9), kv(11), kv(13)) + series3(kv(10), kv(12), kv(14)),
            k4h: ct.sh_n_per_m,
            k4v: ct.sv_n_per_m,
            k8h: kh(8),
        };
        let m = |s: Segment| seg(s).mass_kg;
        let model_masses = ModelMasses {
            m1: m(RightUpperLeg)
                + m(LeftUpperLeg)
                + m(RightLowerLeg)
                + m(LeftLowerLeg)
                + m(RightFoot)
                + m(LeftFoot),
            m2: m(LowerTorso),
            m3: m(CentralTorso),
            m4: m(UpperTorso),
            m5: m(Head) + m(Neck),
            m6: m(RightUpperArm) + m(LeftUpperArm),
            m7: m(RightLowerArm) + m(LeftLowerArm),
        };
        let arm_lengths = ArmLengths {
            l1: subject.get(Dimension::L17),
            l2: subject.get(Dimension::L18),
        };
        Chain {
            truncation,
            girth_radii: radii,
            segments,
            joint_springs,
            model_springs,
            model_masses,
            arm_lengths,
        }
    }

    /// A segment's row.
    pub fn segment(&self, s: Segment) -> &SegmentProperties {
        &self.segments[s.index()]
    }

    /// A joint spring by designation (`K1` ... `K14`).
    pub fn joint_spring(&self, designation: &str) -> Option<&JointSpring> {
        self.joint_springs
            .iter()
            .find(|j| j.designation == designation)
    }

    /// The mass of the 15 ellipsoids, kg.
    pub fn segment_mass_kg(&self) -> f64 {
        self.segments.iter().map(|s| s.mass_kg).sum()
    }
}

/// A built-in model whose parameters the anthropometric chain computes: the seated family's
/// variants (see [`crate::thesis`]) and the standing body (see [`crate::standing`]), by
/// public name.
///
/// The damped variants share their undamped twin's parameters and natural frequencies
/// (the modes are those of M and K); their damping coefficient `beta` is not anthropometric
/// and keeps the model's value.
///
/// ```
/// use humanvib_models::anthropometry::ChainModel;
///
/// let v: ChainModel = "thesis-11dof".parse()?;
/// assert_eq!(v, ChainModel::Thesis11Dof);
/// assert_eq!(v.dof(), 11);
/// assert_eq!(ChainModel::ALL.len(), 12);
/// assert!(ChainModel::Standing15Seg.is_standing());
/// # Ok::<(), humanvib_models::anthropometry::UnknownModel>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ChainModel {
    /// `thesis-9dof`: arms lumped, backrest.
    Thesis9Dof,
    /// `thesis-11dof`: arms as a double pendulum, backrest.
    Thesis11Dof,
    /// `seated-lumped-backrest`.
    SeatedLumpedBackrest,
    /// `seated-pendulum-backrest`.
    SeatedPendulumBackrest,
    /// `seated-lumped-free`: no backrest, the torso held fore-and-aft by k8h.
    SeatedLumpedFree,
    /// `seated-pendulum-free`.
    SeatedPendulumFree,
    /// `seated-lumped-backrest-damped`.
    SeatedLumpedBackrestDamped,
    /// `seated-pendulum-backrest-damped`.
    SeatedPendulumBackrestDamped,
    /// `seated-lumped-free-damped`.
    SeatedLumpedFreeDamped,
    /// `seated-pendulum-free-damped`.
    SeatedPendulumFreeDamped,
    /// `standing-15seg`: the 15-segment standing body, vertical motion.
    Standing15Seg,
    /// `standing-15seg-planar`: the 15-segment standing body, vertical and fore-and-aft.
    Standing15SegPlanar,
}

/// A model name that is not one of [`ChainModel::ALL`].
///
/// ```
/// use humanvib_models::anthropometry::ChainModel;
///
/// let e = "standing".parse::<ChainModel>().unwrap_err();
/// assert!(e.to_string().starts_with(
///     "`standing` is not a model of the anthropometric chain; expected one of thesis-9dof"
/// ));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "`{0}` is not a model of the anthropometric chain; expected one of {names}",
    names = ChainModel::ALL.map(ChainModel::name).join(", ")
)]
pub struct UnknownModel(pub String);

/// Every parameter a variant can take, from a chain; `lumped` chooses m4.
struct Values {
    m1: f64,
    m2: f64,
    m3: f64,
    m4: f64,
    m5: f64,
    m6: f64,
    m7: f64,
    l1: f64,
    l2: f64,
    k1v: f64,
    k1h: f64,
    k2v: f64,
    k2h: f64,
    k21: f64,
    k32: f64,
    k42: f64,
    k43: f64,
    k34: f64,
    k54: f64,
    k4v: f64,
    k4h: f64,
    k8h: f64,
}

impl Values {
    fn new(c: &Chain, lumped: bool) -> Self {
        let (m, k, l) = (c.model_masses, c.model_springs, c.arm_lengths);
        Values {
            m1: m.m1,
            m2: m.m2,
            m3: m.m3,
            m4: if lumped { m.m4_lumped() } else { m.m4 },
            m5: m.m5,
            m6: m.m6,
            m7: m.m7,
            l1: l.l1,
            l2: l.l2,
            k1v: k.k1v,
            k1h: k.k1h,
            k2v: k.k2v,
            k2h: k.k2h,
            k21: k.k21,
            k32: k.k32,
            k42: k.k42,
            k43: k.k43,
            k34: k.k34,
            k54: k.k54,
            k4v: k.k4v,
            k4h: k.k4h,
            k8h: k.k8h,
        }
    }
}

// Each seated variant is its own type with its own parameter struct. Every field is named
// here, so a parameter added to the model and not given a value from the chain fails to
// compile; the fields after `keep` are not anthropometric and keep the model's default.
macro_rules! seated_params {
    ($($params:ident, lumped = $lumped:literal, { $($field:ident),* } $(keep $keep:ident)?;)*) => {
        $(
            impl From<&Chain> for $params {
                #[doc = concat!("The parameters of `", stringify!($params), "` from an anthropometric chain.")]
                fn from(c: &Chain) -> Self {
                    let v = Values::new(c, $lumped);
                    Self {
                        $($field: v.$field,)*
                        $($keep: $params::default().$keep,)?
                    }
                }
            }
        )*
    };
}

seated_params! {
    Thesis9DofParams, lumped = true,
        { m1, m2, m3, m5, m4, k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k4v, k4h };
    Thesis11DofParams, lumped = false,
        { m1, m2, m3, m5, m4, m6, m7, l1, l2,
          k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k4v, k4h };
    SeatedLumpedBackrestParams, lumped = true,
        { m1, m2, m3, m5, m4, k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k4v, k4h };
    SeatedPendulumBackrestParams, lumped = false,
        { m1, m2, m3, m5, m4, m6, m7, l1, l2,
          k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k4v, k4h };
    SeatedLumpedFreeParams, lumped = true,
        { m1, m2, m3, m5, m4, k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k8h };
    SeatedPendulumFreeParams, lumped = false,
        { m1, m2, m3, m5, m4, m6, m7, l1, l2,
          k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k8h };
    SeatedLumpedBackrestDampedParams, lumped = true,
        { m1, m2, m3, m5, m4, k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k4v, k4h }
        keep beta;
    SeatedPendulumBackrestDampedParams, lumped = false,
        { m1, m2, m3, m5, m4, m6, m7, l1, l2,
          k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k4v, k4h }
        keep beta;
    SeatedLumpedFreeDampedParams, lumped = true,
        { m1, m2, m3, m5, m4, k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k8h }
        keep beta;
    SeatedPendulumFreeDampedParams, lumped = false,
        { m1, m2, m3, m5, m4, m6, m7, l1, l2,
          k1v, k1h, k2v, k2h, k21, k32, k42, k43, k34, k54, k8h }
        keep beta;
}

// The standing body's parameters are the chain's own tables: m_i = M_i (Table 3.2, by
// segment number), k_iv / k_ih = K_i (Table 3.4). Every field is named, so a parameter
// added to the model and not given a value here fails to compile.
macro_rules! standing_params {
    ($($params:ident { $($field:ident = $table:ident($i:literal)),* };)*) => {
        $(
            impl From<&Chain> for $params {
                #[doc = concat!("The parameters of `", stringify!($params), "` from an anthropometric chain: Table 3.2's masses and Table 3.4's springs.")]
                fn from(c: &Chain) -> Self {
                    Self { $($field: $table(c, $i),)* }
                }
            }
        )*
    };
}

/// M_i of Table 3.2, by segment number (1 ... 15, literals of the list below).
fn mass(c: &Chain, i: usize) -> f64 {
    Segment::from_number(i).map_or(f64::NAN, |s| c.segment(s).mass_kg)
}

/// K_i of Table 3.4, vertical.
fn vertical(c: &Chain, i: usize) -> f64 {
    c.joint_springs[i - 1].vertical_n_per_m
}

/// K_i of Table 3.4, horizontal.
fn horizontal(c: &Chain, i: usize) -> f64 {
    c.joint_springs[i - 1].horizontal_n_per_m
}

standing_params! {
    Standing15SegParams {
        m1 = mass(1), m2 = mass(2), m3 = mass(3), m4 = mass(4), m5 = mass(5), m6 =
        mass(6), m7 = mass(7), m8 = mass(8), m9 = mass(9), m10 = mass(10), m11 =
        mass(11), m12 = mass(12), m13 = mass(13), m14 = mass(14), m15 = mass(15), k1v =
        vertical(1), k2v = vertical(2), k3v = vertical(3), k4v = vertical(4), k5v =
        vertical(5), k6v = vertical(6), k7v = vertical(7), k8v = vertical(8), k9v =
        vertical(9), k10v = vertical(10), k11v = vertical(11), k12v = vertical(12), k13v
        = vertical(13), k14v = vertical(14)
    };
    Standing15SegPlanarParams {
        m1 = mass(1), m2 = mass(2), m3 = mass(3), m4 = mass(4), m5 = mass(5), m6 =
        mass(6), m7 = mass(7), m8 = mass(8), m9 = mass(9), m10 = mass(10), m11 =
        mass(11), m12 = mass(12), m13 = mass(13), m14 = mass(14), m15 = mass(15), k1v =
        vertical(1), k2v = vertical(2), k3v = vertical(3), k4v = vertical(4), k5v =
        vertical(5), k6v = vertical(6), k7v = vertical(7), k8v = vertical(8), k9v =
        vertical(9), k10v = vertical(10), k11v = vertical(11), k12v = vertical(12), k13v
        = vertical(13), k14v = vertical(14), k1h = horizontal(1), k2h = horizontal(2),
        k3h = horizontal(3), k4h = horizontal(4), k5h = horizontal(5), k6h =
        horizontal(6), k7h = horizontal(7), k8h = horizontal(8), k9h = horizontal(9),
        k10h = horizontal(10), k11h = horizontal(11), k12h = horizontal(12), k13h =
        horizontal(13), k14h = horizontal(14)
    };
}

// The enum's methods: one arm per model, its generated type and parameter struct.
macro_rules! chain_models {
    ($($variant:ident: $model:ident, $params:ident;)*) => {
        impl ChainModel {
            /// The generated model (compile-time matrices, printed parameters).
            pub fn model(self) -> &'static dyn Model {
                match self { $(ChainModel::$variant => &$model,)* }
            }

            /// Linearizes the model with the parameters of `chain`, through the generated
            /// run-time path (`<Variant>Params::from(chain).linearize()`).
            ///
            /// ```
            /// use humanvib_models::anthropometry::{Anthropometry, Chain, ChainModel, Truncation};
            ///
            /// let chain = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed);
            /// let sys = ChainModel::Thesis11Dof.linearize(&chain)?;
            /// assert_eq!(sys.dof(), 11);
            /// # Ok::<(), humanvib::ModelError>(())
            /// ```
            pub fn linearize(self, chain: &Chain) -> Result<LinearSystem, ModelError> {
                match self { $(ChainModel::$variant => $params::from(chain).linearize(),)* }
            }

            /// The mass and stiffness matrices with the parameters of `chain`, checked,
            /// through the generated code specialized at compile time
            /// (`<Variant>Params::from(chain).mass_and_stiffness()`): what natural
            /// frequencies need, faster than [`ChainModel::linearize`] and equal to its
            /// matrices to rounding.
            ///
            /// ```
            /// use humanvib_models::anthropometry::{Anthropometry, Chain, ChainModel, Truncation};
            ///
            /// let chain = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed);
            /// let fast = ChainModel::Thesis11Dof.mass_and_stiffness(&chain)?.frequencies_hz()?;
            /// let full = ChainModel::Thesis11Dof.frequencies_hz(&chain)?;
            /// assert!(fast.iter().zip(&full).all(|(a, b)| (a / b - 1.0).abs() < 1e-10));
            /// # Ok::<(), Box<dyn std::error::Error>>(())
            /// ```
            pub fn mass_and_stiffness(self, chain: &Chain) -> Result<MassStiffness, ModelError> {
                match self {
                    $(ChainModel::$variant => $params::from(chain).mass_and_stiffness(),)*
                }
            }

            /// The model's parameters from `chain`, as (name, SI value) in the parameter
            /// struct's field order.
            ///
            /// ```
            /// use humanvib_models::anthropometry::{Anthropometry, Chain, ChainModel, Truncation};
            ///
            /// let chain = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed);
            /// let p = ChainModel::SeatedLumpedFree.parameters(&chain);
            /// assert!(p.iter().any(|(n, _)| *n == "k8h"));
            /// assert!(!p.iter().any(|(n, _)| *n == "k4v"));
            /// ```
            pub fn parameters(self, chain: &Chain) -> Vec<(&'static str, f64)> {
                match self {
                    $(ChainModel::$variant => $params::from(chain).values(),)*
                }
            }
        }
    };
}

chain_models! {
    Thesis9Dof: Thesis9Dof, Thesis9DofParams;
    Thesis11Dof: Thesis11Dof, Thesis11DofParams;
    SeatedLumpedBackrest: SeatedLumpedBackrest, SeatedLumpedBackrestParams;
    SeatedPendulumBackrest: SeatedPendulumBackrest, SeatedPendulumBackrestParams;
    SeatedLumpedFree: SeatedLumpedFree, SeatedLumpedFreeParams;
    SeatedPendulumFree: SeatedPendulumFree, SeatedPendulumFreeParams;
    SeatedLumpedBackrestDamped: SeatedLumpedBackrestDamped, SeatedLumpedBackrestDampedParams;
    SeatedPendulumBackrestDamped: SeatedPendulumBackrestDamped, SeatedPendulumBackrestDampedParams;
    SeatedLumpedFreeDamped: SeatedLumpedFreeDamped, SeatedLumpedFreeDampedParams;
    SeatedPendulumFreeDamped: SeatedPendulumFreeDamped, SeatedPendulumFreeDampedParams;
    Standing15Seg: Standing15Seg, Standing15SegParams;
    Standing15SegPlanar: Standing15SegPlanar, Standing15SegPlanarParams;
}

impl ChainModel {
    /// Every model, the seated family in its declaration order, then the standing body.
    pub const ALL: [ChainModel; 12] = [
        ChainModel::Thesis9Dof,
        ChainModel::Thesis11Dof,
        ChainModel::SeatedLumpedBackrest,
        ChainModel::SeatedPendulumBackrest,
        ChainModel::SeatedLumpedFree,
        ChainModel::SeatedPendulumFree,
        ChainModel::SeatedLumpedBackrestDamped,
        ChainModel::SeatedPendulumBackrestDamped,
        ChainModel::SeatedLumpedFreeDamped,
        ChainModel::SeatedPendulumFreeDamped,
        ChainModel::Standing15Seg,
        ChainModel::Standing15SegPlanar,
    ];

    /// The public name, e.g. `thesis-9dof`.
    pub fn name(self) -> &'static str {
        self.model().info().name.as_ref()
    }

    /// The variant with that public name.
    pub fn from_name(name: &str) -> Option<ChainModel> {
        ChainModel::ALL.into_iter().find(|v| v.name() == name)
    }

    /// Number of coordinates (seated: 9 with lumped arms, 11 with the pendulum; standing:
    /// 13 vertical, 26 planar).
    pub fn dof(self) -> usize {
        self.model().info().dof()
    }

    /// Whether the arms are a double pendulum (m4 the upper torso alone, m6, m7, l1, l2).
    pub fn has_pendulum_arms(self) -> bool {
        use ChainModel::*;
        matches!(
            self,
            Thesis11Dof
                | SeatedPendulumBackrest
                | SeatedPendulumFree
                | SeatedPendulumBackrestDamped
                | SeatedPendulumFreeDamped
        )
    }

    /// Whether the upper torso leans on a backrest (k4v, k4h); a seated body without one
    /// is held fore-and-aft by k8h.
    pub fn has_backrest(self) -> bool {
        use ChainModel::*;
        !matches!(
            self,
            SeatedLumpedFree
                | SeatedPendulumFree
                | SeatedLumpedFreeDamped
                | SeatedPendulumFreeDamped
                | Standing15Seg
                | Standing15SegPlanar
        )
    }

    /// Whether this is the standing body (Table 3.2's masses and Table 3.4's springs as
    /// parameters) rather than a seated variant (Tables 3.6 and 3.7).
    pub fn is_standing(self) -> bool {
        matches!(
            self,
            ChainModel::Standing15Seg | ChainModel::Standing15SegPlanar
        )
    }

    /// Whether the variant has dampers (c = beta k beside every spring).
    pub fn is_damped(self) -> bool {
        use ChainModel::*;
        matches!(
            self,
            SeatedLumpedBackrestDamped
                | SeatedPendulumBackrestDamped
                | SeatedLumpedFreeDamped
                | SeatedPendulumFreeDamped
        )
    }

    /// The natural frequencies (Hz, ascending) of the model with the parameters of
    /// `chain`.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Chain, ChainModel, Truncation};
    ///
    /// let chain = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed);
    /// let f = ChainModel::Thesis9Dof.frequencies_hz(&chain)?;
    /// assert!((f[0] - 17.12).abs() < 0.05); // the thesis's lowest mode
    /// # Ok::<(), humanvib_models::anthropometry::FrequencyError>(())
    /// ```
    pub fn frequencies_hz(self, chain: &Chain) -> Result<Vec<f64>, FrequencyError> {
        let sys = self.linearize(chain)?;
        Ok(sys.modes()?.frequencies_hz())
    }
}

impl fmt::Display for ChainModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ChainModel {
    type Err = UnknownModel;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        ChainModel::from_name(s).ok_or_else(|| UnknownModel(s.to_owned()))
    }
}

/// Why a subject's frequencies could not be computed.
///
/// ```
/// use humanvib::modal::ModalError;
/// use humanvib_models::anthropometry::FrequencyError;
///
/// let e = FrequencyError::from(ModalError::Empty);
/// assert!(e.to_string().starts_with("the modes could not be computed"));
/// ```
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FrequencyError {
    /// The linearized model failed its checks.
    #[error("{0}")]
    Model(#[from] ModelError),
    /// The eigen-solution failed.
    #[error("the modes could not be computed: {0}")]
    Modal(#[from] ModalError),
}
