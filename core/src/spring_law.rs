//! A spring's force as a law of its stretch: linear, polynomial (progressive or softening),
//! with a clearance (end stops), or one-sided (a contact that only pushes).
//!
//! The law acts on the engaged deflection `e` of the stretch `s`, with the clearance `g >= 0`:
//!
//! - two-sided (the default): `e = s - g` where `s > g`, `e = s + g` where `s < -g`, and the
//!   spring is idle (`e` undefined, no force) where `|s| <= g`;
//! - one-sided (`contact`): `e = s + g` where `s < -g` (compressed beyond the clearance),
//!   idle elsewhere: it pushes and never pulls.
//!
//! Engaged, the force (positive in tension) is `F = k e + k2 e^2 + k3 e^3` and the potential
//! `V = k e^2/2 + k2 e^3/3 + k3 e^4/4`; idle, both are zero. The tangent stiffness is
//! `dF/ds = k + 2 k2 e + 3 k3 e^2` engaged, 0 idle. A law whose clearance is zero and which
//! is two-sided is smooth; any other has kinks at the edges of its clearance
//! ([`SpringLaw::edges`]), where the stiffness jumps.

use num_dual::DualNum;

/// How close (m or rad) a stretch may come to an edge of a law's clearance and still be
/// judged off it: a linearization there is refused.
pub const KINK_TOLERANCE: f64 = 1e-12;

/// The law of one spring, SI (N/m, N/m^2, N/m^3 and m on a length; N*m/rad, ... and rad on
/// an angle).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringLaw {
    /// The linear coefficient k (positive).
    pub k: f64,
    /// The quadratic coefficient k2 (any sign).
    pub quadratic: f64,
    /// The cubic coefficient k3 (positive: progressive, negative: softening).
    pub cubic: f64,
    /// The clearance g (non-negative).
    pub gap: f64,
    /// Whether the spring only pushes (acts in compression only).
    pub contact: bool,
}

impl SpringLaw {
    /// A linear spring of stiffness `k`.
    ///
    /// ```
    /// use humanvib_core::SpringLaw;
    /// let l = SpringLaw::linear(100.0);
    /// assert_eq!(l.force(0.1), 10.0);
    /// assert!(l.is_linear());
    /// ```
    pub fn linear(k: f64) -> SpringLaw {
        SpringLaw {
            k,
            quadratic: 0.0,
            cubic: 0.0,
            gap: 0.0,
            contact: false,
        }
    }

    /// Whether the law is `F = k s`.
    pub fn is_linear(&self) -> bool {
        self.quadratic == 0.0 && self.cubic == 0.0 && self.gap == 0.0 && !self.contact
    }

    /// The engaged deflection at stretch `s`, or `None` where the spring is idle. An edge
    /// itself counts as engaged (e = 0: no force, the stiffness k), so that the search for
    /// the equilibrium from a spring just touching sees the stiffness it is about to meet.
    pub fn engaged(&self, s: f64) -> Option<f64> {
        let g = self.gap;
        if self.contact {
            (s <= -g).then_some(s + g)
        } else if s >= g {
            Some(s - g)
        } else if s <= -g {
            Some(s + g)
        } else {
            None
        }
    }

    /// The force at stretch `s`, positive in tension.
    ///
    /// ```
    /// use humanvib_core::SpringLaw;
    /// // A contact of 1000 N/m, 1 cm clearance: pushes 10 N at 2 cm of compression.
    /// let l = SpringLaw { gap: 0.01, contact: true, ..SpringLaw::linear(1000.0) };
    /// assert!((l.force(-0.02) + 10.0).abs() < 1e-12);
    /// assert_eq!(l.force(0.5), 0.0);
    /// ```
    pub fn force(&self, s: f64) -> f64 {
        self.engaged(s).map_or(0.0, |e| {
            e * (self.k + e * (self.quadratic + e * self.cubic))
        })
    }

    /// The tangent stiffness dF/ds at stretch `s` (zero where idle).
    pub fn stiffness(&self, s: f64) -> f64 {
        self.engaged(s).map_or(0.0, |e| {
            self.k + e * (2.0 * self.quadratic + 3.0 * e * self.cubic)
        })
    }

    /// The potential at the stretch `s`, in any number type (its derivatives are the
    /// force's and the stiffness's; the branch is taken at the real part).
    pub fn potential<D: DualNum<Primitive = f64>>(&self, s: D) -> D {
        let Some(_) = self.engaged(s.re()) else {
            return D::zero();
        };
        let g = self.gap;
        // (At s = 0 with g = 0 both branches agree.)
        let e = if self.contact || s.re() < 0.0 {
            s + g
        } else {
            s - g
        };
        let e2 = e.clone() * e.clone();
        e2.clone() * (e.clone() * (e * (0.25 * self.cubic) + self.quadratic / 3.0) + 0.5 * self.k)
    }

    /// The stretches where the stiffness jumps: none for a smooth law.
    pub fn edges(&self) -> Vec<f64> {
        if self.contact {
            vec![-self.gap]
        } else if self.gap > 0.0 {
            vec![-self.gap, self.gap]
        } else {
            vec![]
        }
    }

    /// The edge the stretch `s` sits on (within [`KINK_TOLERANCE`]), if any.
    pub fn kink_at(&self, s: f64) -> Option<f64> {
        self.edges()
            .into_iter()
            .find(|e| (s - e).abs() <= KINK_TOLERANCE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::{Dual2_64, second_derivative};

    fn laws() -> Vec<SpringLaw> {
        let base = SpringLaw {
            quadratic: -3.0e3,
            cubic: 4.0e5,
            ..SpringLaw::linear(200.0)
        };
        vec![
            base,
            SpringLaw { gap: 0.01, ..base },
            SpringLaw {
                contact: true,
                ..base
            },
            SpringLaw {
                gap: 0.02,
                contact: true,
                ..base
            },
        ]
    }

    /// The potential's first and second derivatives (dual numbers) are the force and the
    /// stiffness, and the force is the potential's central difference.
    #[test]
    fn potential_force_and_stiffness_agree() {
        for l in laws() {
            for s in [-0.05, -0.015, -0.005, 0.004, 0.013, 0.05] {
                let (_, d1, d2) = second_derivative(|x: Dual2_64| l.potential(x), s);
                assert!((d1 - l.force(s)).abs() <= 1e-12 * (1.0 + l.force(s).abs()));
                assert!((d2 - l.stiffness(s)).abs() <= 1e-9 * (1.0 + l.stiffness(s).abs()));
                let h = 1e-6;
                let fd = (l.potential::<f64>(s + h) - l.potential::<f64>(s - h)) / (2.0 * h);
                assert!((fd - l.force(s)).abs() < 1e-6, "{l:?} at {s}: {fd}");
            }
        }
    }

    /// By hand: the closed forms at one stretch.
    #[test]
    fn closed_forms() {
        let l = SpringLaw {
            quadratic: 10.0,
            cubic: 1000.0,
            ..SpringLaw::linear(100.0)
        };
        // F = 100 * 0.1 + 10 * 0.01 + 1000 * 0.001 = 11.1; V = 0.5 + 0.1/30 + 0.025
        assert!((l.force(0.1) - 11.1).abs() < 1e-13);
        assert!((l.potential(0.1_f64) - (0.5 + 0.01 / 3.0 + 0.025)).abs() < 1e-15);
        let stop = SpringLaw {
            gap: 0.01,
            ..SpringLaw::linear(100.0)
        };
        assert_eq!(stop.force(0.005), 0.0);
        assert!((stop.force(-0.03) + 2.0).abs() < 1e-13);
        assert_eq!(stop.kink_at(-0.01), Some(-0.01));
        assert_eq!(stop.kink_at(0.0), None);
        let contact = SpringLaw {
            contact: true,
            ..SpringLaw::linear(100.0)
        };
        assert_eq!(contact.force(0.2), 0.0);
        assert_eq!(contact.kink_at(0.0), Some(0.0));
        assert!(SpringLaw::linear(5.0).edges().is_empty());
    }
}
