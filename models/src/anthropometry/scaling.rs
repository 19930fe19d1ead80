//! Geometric scaling of a subject to another stature and body mass.

use super::dimensions::{Anthropometry, Dimension, InvalidValue};
use super::segments::Segment;

/// The two factors of [`Anthropometry::scaled`].
///
/// ```
/// use humanvib_models::anthropometry::Anthropometry;
///
/// let s = Anthropometry::indian_male_50();
/// let f = s.scale_factors(s.stature_m(), 2.0 * 54.0)?;
/// // Twice the mass at the same stature: cross-sections about sqrt 2 wider.
/// assert_eq!(f.length, 1.0);
/// assert!((f.cross_section - 2f64.sqrt()).abs() < 0.01);
/// # Ok::<(), humanvib_models::anthropometry::InvalidValue>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScaleFactors {
    /// s = target stature / stature: multiplies every length (heights, limb lengths).
    pub length: f64,
    /// w: multiplies every girth, breadth and depth; set so that the segments' mass scales
    /// by target mass / body mass.
    pub cross_section: f64,
}

/// For each segment: its mass and how many of its semi-axes are lengths (the rest are
/// cross-section dimensions), so that its mass scales as s^p w^(3 - p).
fn mass_exponents(subject: &Anthropometry) -> [(f64, i32); 15] {
    Segment::ALL.map(|seg| {
        let lengths = seg
            .axis_dimensions()
            .iter()
            .filter(|dims| dims.iter().all(|d| d.kind().scales_with_stature()))
            .count() as i32;
        (seg.semi_axes(subject).mass_kg(), lengths)
    })
}

impl Anthropometry {
    /// The factors that [`Anthropometry::scaled`] applies.
    ///
    /// s = `stature_m` / L1. Each semi-axis of Table 3.2 is made of lengths only or of
    /// girths, breadths and depths only, so a segment's mass scales as s^p w^(3-p), with p
    /// its number of length axes (p = 1 for 13 segments, 2 for the feet: foot length and
    /// ankle height). w is the one positive root of
    /// sum_i M_i s^p_i w^(3-p_i) = (target mass / body mass) sum_i M_i,
    /// which is increasing in w (found by Newton's method from sqrt(mu / s)).
    ///
    /// ```
    /// use humanvib_models::anthropometry::Anthropometry;
    ///
    /// let s = Anthropometry::indian_male_50();
    /// let f = s.scale_factors(1.648, 54.0)?;
    /// assert!((f.length - 1.0).abs() < 1e-15 && (f.cross_section - 1.0).abs() < 1e-12);
    /// # Ok::<(), humanvib_models::anthropometry::InvalidValue>(())
    /// ```
    pub fn scale_factors(
        &self,
        stature_m: f64,
        body_mass_kg: f64,
    ) -> Result<ScaleFactors, InvalidValue> {
        for (what, value) in [("stature", stature_m), ("body mass", body_mass_kg)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(InvalidValue::ScalingTarget { what, value });
            }
        }
        let s = stature_m / self.stature_m();
        let mu = body_mass_kg / self.body_mass_kg();
        let parts = mass_exponents(self);
        let total: f64 = parts.iter().map(|(m, _)| m).sum();
        let target = mu * total;
        // f(w) = sum c_i w^q_i - target is increasing and convex for w > 0: Newton's
        // iterates reach the root from either side and then decrease onto it.
        let f = |w: f64| {
            parts.iter().fold((-target, 0.0), |(v, dv), &(m, p)| {
                let q = 3 - p;
                let c = m * s.powi(p);
                (v + c * w.powi(q), dv + c * f64::from(q) * w.powi(q - 1))
            })
        };
        let mut w = (mu / s).sqrt();
        for _ in 0..100 {
            let (v, dv) = f(w);
            if v == 0.0 || dv.is_nan() || dv <= 0.0 {
                break;
            }
            let next = w - v / dv;
            let done = (next - w).abs() <= 4.0 * f64::EPSILON * w;
            w = if next > 0.0 { next } else { w / 2.0 };
            if done {
                break;
            }
        }
        if !(w.is_finite() && w > 0.0 && s.is_finite() && s > 0.0) {
            return Err(InvalidValue::ScalingTarget {
                what: "body mass",
                value: body_mass_kg,
            });
        }
        Ok(ScaleFactors {
            length: s,
            cross_section: w,
        })
    }

    /// The subject geometrically scaled to `stature_m` and `body_mass_kg`: every length
    /// times s = `stature_m` / L1, every girth, breadth and depth times w, with w such that
    /// the 15 segments' mass scales exactly as the body mass does (see
    /// [`Anthropometry::scale_factors`] and `docs/anthropometry.md`). The result has the
    /// given stature (L1) and body mass, and keeps the name. The rule is exact for the
    /// unrounded ellipsoids ([`GirthRadii::Exact`](super::GirthRadii)); with the girth radii
    /// rounded to 0.01 cm as printed, the masses scale to within that rounding (< 0.2 %).
    ///
    /// ```
    /// use humanvib_models::anthropometry::{Anthropometry, Chain, GirthRadii, Truncation};
    ///
    /// let base = Anthropometry::indian_male_50();
    /// let big = base.scaled(1.80, 75.0)?;
    /// assert!((big.stature_m() - 1.80).abs() < 1e-12);
    /// let mass = |s: &Anthropometry| {
    ///     Chain::with(s, Truncation::Printed, GirthRadii::Exact).segment_mass_kg()
    /// };
    /// assert!((mass(&big) / mass(&base) - 75.0 / 54.0).abs() < 1e-12);
    /// # Ok::<(), humanvib_models::anthropometry::InvalidValue>(())
    /// ```
    pub fn scaled(&self, stature_m: f64, body_mass_kg: f64) -> Result<Anthropometry, InvalidValue> {
        let f = self.scale_factors(stature_m, body_mass_kg)?;
        let mut dims = *self.dimensions_m();
        for d in Dimension::ALL {
            let k = if d.kind().scales_with_stature() {
                f.length
            } else {
                f.cross_section
            };
            dims[d.index()] *= k;
        }
        dims[Dimension::L1.index()] = stature_m;
        Anthropometry::new(self.name(), body_mass_kg, dims)
    }
}
