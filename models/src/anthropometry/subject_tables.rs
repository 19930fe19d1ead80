//! A subject's tables (`humanvib anthropometry`): every intermediate table of the
//! anthropometric chain and every model's natural frequencies, as JSON or as text.

use super::chain::{ArmLengths, Chain, ChainModel, FrequencyError, ModelMasses, ModelSprings};
use super::dimensions::{Anthropometry, Dimension};
use super::segments::{
    BONE_MODULUS_PA, DENSITY_KG_PER_M3, GirthRadii, TISSUE_MODULUS_PA, TRUNCATION_FACTOR,
    Truncation, elastic_modulus_pa,
};
use serde::ser::{Serialize, SerializeMap, Serializer};
use std::fmt::{self, Write};

/// Name-value pairs serialized as a JSON object in their own order.
///
/// ```
/// use humanvib_models::anthropometry::Ordered;
///
/// let o = Ordered(vec![("b".to_owned(), 1.0), ("a".to_owned(), 2.0)]);
/// assert_eq!(o.get("a"), Some(&2.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Ordered<V>(pub Vec<(String, V)>);

impl<V> Ordered<V> {
    /// The value under `key`.
    pub fn get(&self, key: &str) -> Option<&V> {
        self.0.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }
}

impl<V: Serialize> Serialize for Ordered<V> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

/// The subject the tables are about.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SubjectSection {
    /// Its name.
    pub name: String,
    /// Stated body mass, kg.
    pub body_mass_kg: f64,
    /// Stature (L1), m.
    pub stature_m: f64,
    /// Mass of the 15 ellipsoids, kg.
    pub segment_mass_kg: f64,
    /// Table 3.1, `L1` ... `L33`, cm.
    pub dimensions_cm: Ordered<f64>,
}

/// The constants of the chain.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ConstantsSection {
    /// Segment density, kg/m^3.
    pub density_kg_per_m3: f64,
    /// Bone modulus, Pa.
    pub bone_modulus_pa: f64,
    /// Tissue modulus, Pa.
    pub tissue_modulus_pa: f64,
    /// E = sqrt(Eb Et), Pa.
    pub elastic_modulus_pa: f64,
    /// Truncation factor t.
    pub truncation_factor: f64,
    /// The I = ln((2 - t)/t) used.
    pub truncation_log: f64,
    /// `printed` (3.66) or `exact` (ln 39).
    pub truncation: &'static str,
    /// `printed` (girth radii L / 2 pi rounded to 0.01 cm, as Table 3.2) or `exact`.
    pub girth_radii: &'static str,
}

/// A row of Tables 3.2 and 3.3.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SegmentRow {
    /// Segment name, e.g. `upper_torso`.
    pub name: &'static str,
    /// The thesis's index i of M_i, S_i.
    pub number: usize,
    /// Semi-axis a (side-to-side), m.
    pub a_m: f64,
    /// Semi-axis b (fore-and-aft), m.
    pub b_m: f64,
    /// Semi-axis c (vertical), m.
    pub c_m: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Vertical stiffness, N/m.
    pub sv_n_per_m: f64,
    /// Horizontal stiffness, N/m.
    pub sh_n_per_m: f64,
}

/// A row of Table 3.4.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct JointSpringRow {
    /// Designation, `K1` ... `K14`.
    pub name: &'static str,
    /// The segments combined in series (one: the segment's own stiffness).
    pub segments: Vec<&'static str>,
    /// Vertical stiffness, N/m.
    pub vertical_n_per_m: f64,
    /// Horizontal stiffness, N/m.
    pub horizontal_n_per_m: f64,
}

/// One seated variant for this subject.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ModelSection {
    /// Natural frequencies, Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    /// The parameters it was linearized with, SI.
    pub parameters: Ordered<f64>,
}

/// A subject's tables, the output of `humanvib anthropometry`: every intermediate table of
/// the chain and every model's frequencies. Serialize it for `--json`, print it for text.
///
/// ```
/// use humanvib_models::anthropometry::{Anthropometry, SubjectTables, Truncation};
///
/// let r = SubjectTables::new(&Anthropometry::indian_male_50(), Truncation::Printed)?;
/// assert_eq!(r.segments.len(), 15);
/// assert_eq!(r.models.get("thesis-11dof").unwrap().frequencies_hz.len(), 11);
/// assert!(r.to_string().contains("Table 3.6"));
/// # Ok::<(), humanvib_models::anthropometry::FrequencyError>(())
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SubjectTables {
    /// The subject and its Table 3.1.
    pub subject: SubjectSection,
    /// The chain's constants.
    pub constants: ConstantsSection,
    /// Tables 3.2 and 3.3: the 15 segments.
    pub segments: Vec<SegmentRow>,
    /// Table 3.4.
    pub joint_springs: Vec<JointSpringRow>,
    /// Table 3.6 (and k8h).
    pub model_springs: ModelSprings,
    /// Table 3.7, arms separate: m4 is the upper torso alone.
    pub model_masses: ModelMasses,
    /// The arms' pendulum lengths l1 = L17, l2 = L18, m.
    pub arm_lengths_m: ArmLengths,
    /// Every model of [`ChainModel::ALL`] by name.
    pub models: Ordered<ModelSection>,
}

impl SubjectTables {
    /// Runs the chain for `subject` (girth radii rounded as printed) and linearizes every
    /// model of [`ChainModel::ALL`] with it.
    pub fn new(
        subject: &Anthropometry,
        truncation: Truncation,
    ) -> Result<SubjectTables, FrequencyError> {
        SubjectTables::with(subject, truncation, GirthRadii::Printed)
    }

    /// As [`SubjectTables::new`], the girth radii taken as `radii` says.
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, GirthRadii, SubjectTables, Truncation};
    ///
    /// let r = SubjectTables::with(&Anthropometry::indian_male_50(), Truncation::Exact, GirthRadii::Exact)?;
    /// assert_eq!((r.constants.truncation, r.constants.girth_radii), ("exact", "exact"));
    /// # Ok::<(), humanvib_models::anthropometry::FrequencyError>(())
    /// ```
    pub fn with(
        subject: &Anthropometry,
        truncation: Truncation,
        radii: GirthRadii,
    ) -> Result<SubjectTables, FrequencyError> {
        let chain = Chain::with(subject, truncation, radii);
        let mut models = Vec::new();
        for v in ChainModel::ALL {
            let parameters = v
                .parameters(&chain)
                .into_iter()
                .map(|(n, x)| (n.to_owned(), x))
                .collect();
            models.push((
                v.name().to_owned(),
                ModelSection {
                    frequencies_hz: v.frequencies_hz(&chain)?,
                    parameters: Ordered(parameters),
                },
            ));
        }
        Ok(SubjectTables {
            subject: SubjectSection {
                name: subject.name().to_owned(),
                body_mass_kg: subject.body_mass_kg(),
                stature_m: subject.stature_m(),
                segment_mass_kg: chain.segment_mass_kg(),
                dimensions_cm: Ordered(
                    Dimension::ALL
                        .iter()
                        .map(|d| (d.key().to_owned(), subject.get_cm(*d)))
                        .collect(),
                ),
            },
            constants: ConstantsSection {
                density_kg_per_m3: DENSITY_KG_PER_M3,
                bone_modulus_pa: BONE_MODULUS_PA,
                tissue_modulus_pa: TISSUE_MODULUS_PA,
                elastic_modulus_pa: elastic_modulus_pa(),
                truncation_factor: TRUNCATION_FACTOR,
                truncation_log: truncation.log_factor(),
                truncation: truncation.name(),
                girth_radii: radii.name(),
            },
            segments: chain
                .segments
                .iter()
                .map(|s| SegmentRow {
                    name: s.segment.name(),
                    number: s.segment.number(),
                    a_m: s.ellipsoid.a_m,
                    b_m: s.ellipsoid.b_m,
                    c_m: s.ellipsoid.c_m,
                    mass_kg: s.mass_kg,
                    sv_n_per_m: s.sv_n_per_m,
                    sh_n_per_m: s.sh_n_per_m,
                })
                .collect(),
            joint_springs: chain
                .joint_springs
                .iter()
                .map(|j| JointSpringRow {
                    name: j.designation,
                    segments: j.segments.iter().map(|s| s.name()).collect(),
                    vertical_n_per_m: j.vertical_n_per_m,
                    horizontal_n_per_m: j.horizontal_n_per_m,
                })
                .collect(),
            model_springs: chain.model_springs,
            model_masses: chain.model_masses,
            arm_lengths_m: chain.arm_lengths,
            models: Ordered(models),
        })
    }

    /// The text rendering (the same as `Display`).
    pub fn to_text(&self) -> String {
        self.to_string()
    }
}

/// `k` in kN/m with two decimals, as the thesis prints stiffnesses.
fn kn(k: f64) -> String {
    format!("{:.2}", k / 1e3)
}

impl SubjectTables {
    /// The subject, then the chain's constants.
    fn write_subject_and_constants(&self, o: &mut String) {
        let s = &self.subject;
        let c = &self.constants;
        let _ = writeln!(
            o,
            "Subject {}: stature {:.1} cm, body mass {} kg, 15 ellipsoids {:.3} kg",
            s.name,
            s.stature_m * 100.0,
            s.body_mass_kg,
            s.segment_mass_kg
        );
        let _ = writeln!(
            o,
            "Density {} kg/m^3; E = sqrt({:e} Pa x {:e} Pa) = {:.5e} Pa; t = {}, I = {} ({}); \
         girth radii {}",
            c.density_kg_per_m3,
            c.bone_modulus_pa,
            c.tissue_modulus_pa,
            c.elastic_modulus_pa,
            c.truncation_factor,
            c.truncation_log,
            c.truncation,
            if c.girth_radii == "printed" {
                "rounded to 0.01 cm as printed"
            } else {
                "exact"
            }
        );
    }

    /// Table 3.1: the dimensions.
    fn write_dimensions(&self, o: &mut String) {
        let s = &self.subject;
        let _ = writeln!(o, "\nTable 3.1  Dimensions (cm)");
        for (d, (_, v)) in Dimension::ALL.iter().zip(&s.dimensions_cm.0) {
            let _ = writeln!(
                o,
                "  {:<4} {:<26} {:<8} {:>8.2}",
                d.key(),
                d.label(),
                d.kind().name(),
                v
            );
        }
    }

    /// Table 3.2: the ellipsoids' semi-axes and masses.
    fn write_segments(&self, o: &mut String) {
        let _ = writeln!(o, "\nTable 3.2  Ellipsoid segments (semi-axes in cm)");
        let _ = writeln!(
            o,
            "  {:<16} {:>3} {:>8} {:>8} {:>8} {:>10}",
            "segment", "i", "a", "b", "c", "mass kg"
        );
        for r in &self.segments {
            let _ = writeln!(
                o,
                "  {:<16} {:>3} {:>8.3} {:>8.3} {:>8.3} {:>10.4}",
                r.name,
                r.number,
                r.a_m * 100.0,
                r.b_m * 100.0,
                r.c_m * 100.0,
                r.mass_kg
            );
        }
    }

    /// Table 3.3: the segments' stiffnesses, by the thesis's number.
    fn write_segment_stiffness(&self, o: &mut String) {
        let _ = writeln!(o, "\nTable 3.3  Segment stiffness (kN/m)");
        let _ = writeln!(
            o,
            "  {:<16} {:>4} {:>10} {:>10}",
            "segment", "S_i", "S_v", "S_h"
        );
        let mut by_number: Vec<&SegmentRow> = self.segments.iter().collect();
        by_number.sort_by_key(|r| r.number);
        for r in by_number {
            let _ = writeln!(
                o,
                "  {:<16} {:>4} {:>10} {:>10}",
                r.name,
                format!("S{}", r.number),
                kn(r.sv_n_per_m),
                kn(r.sh_n_per_m)
            );
        }
    }

    /// Table 3.4: the joint springs.
    fn write_joint_springs(&self, o: &mut String) {
        let _ = writeln!(o, "\nTable 3.4  Joint springs (kN/m)");
        let _ = writeln!(
            o,
            "  {:<4} {:<36} {:>10} {:>10}",
            "K", "segments", "vertical", "horizontal"
        );
        for j in &self.joint_springs {
            let _ = writeln!(
                o,
                "  {:<4} {:<36} {:>10} {:>10}",
                j.name,
                j.segments.join(" + "),
                kn(j.vertical_n_per_m),
                kn(j.horizontal_n_per_m)
            );
        }
    }

    /// Table 3.6 (and k8h): the model springs and how each is combined.
    fn write_model_springs(&self, o: &mut String) {
        let _ = writeln!(o, "\nTable 3.6  Model springs (kN/m)");
        // How each is formed from the segment stiffnesses, in the order of `named`.
        const HOW: [&str; 13] = [
            "K3h",
            "S9h",
            "K9h + K10h",
            "K11h K13h/(K11h+K13h) + K12h K14h/(K12h+K14h)",
            "K1v K2v/(K1v+K2v)",
            "K3v",
            "K8v",
            "S3v S9v/(S3v+S9v)",
            "S9v",
            "K9v, K11v, K13v in series + K10v, K12v, K14v in series",
            "S8h (printed formula: S9h)",
            "S8v (printed formula: S9v)",
            "K8h (variants without backrest)",
        ];
        for ((name, v), how) in self.model_springs.named().into_iter().zip(HOW) {
            let _ = writeln!(o, "  {name:<4} {:>10}   {how}", kn(v));
        }
    }

    /// Table 3.7: the model masses, then the arms' lengths.
    fn write_model_masses(&self, o: &mut String) {
        let m = &self.model_masses;
        let _ = writeln!(o, "\nTable 3.7  Model masses (kg)");
        for (name, v, how) in [
            ("m1", m.m1, "M10 + ... + M15 (legs, feet)"),
            ("m2", m.m2, "M9 (lower torso)"),
            ("m3", m.m3, "M8 (central torso)"),
            ("m4", m.m4, "M3 (upper torso alone, pendulum arms)"),
            ("m4", m.m4_lumped(), "M3 + M4 + ... + M7 (lumped arms)"),
            ("m5", m.m5, "M1 + M2 (head, neck)"),
            ("m6", m.m6, "M4 + M5 (upper arms)"),
            ("m7", m.m7, "M6 + M7 (lower arms)"),
        ] {
            let _ = writeln!(o, "  {name:<4} {v:>8.3}   {how}");
        }
        let a = &self.arm_lengths_m;
        let _ = writeln!(
            o,
            "  l1 = L17 = {:.1} cm, l2 = L18 = {:.1} cm",
            a.l1 * 100.0,
            a.l2 * 100.0
        );
    }

    /// Every model's natural frequencies, one line each.
    fn write_frequencies(&self, o: &mut String) {
        let _ = writeln!(o, "\nNatural frequencies (Hz)");
        let width = self
            .models
            .0
            .iter()
            .map(|(n, _)| n.len())
            .max()
            .unwrap_or(0);
        for (name, sec) in &self.models.0 {
            let fs: Vec<String> = sec
                .frequencies_hz
                .iter()
                .map(|x| format!("{x:.3}"))
                .collect();
            let _ = writeln!(o, "  {name:<width$}  {}", fs.join("  "));
        }
    }
}

impl fmt::Display for SubjectTables {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut o = String::new();
        self.write_subject_and_constants(&mut o);
        self.write_dimensions(&mut o);
        self.write_segments(&mut o);
        self.write_segment_stiffness(&mut o);
        self.write_joint_springs(&mut o);
        self.write_model_springs(&mut o);
        self.write_model_masses(&mut o);
        self.write_frequencies(&mut o);
        f.write_str(&o)
    }
}
