//! The static equilibrium of a model's potential exactly as written, supports at rest, and
//! the model's operating point ([`operating_point`]):
//!
//! `V(q) = V_g(q) + sum_i 1/2 k_i s_i(q)^2`
//!
//! with each stretch `s_i` as the model writes it (a natural length or a pretension in it
//! counts). [`potential`] gives V with its exact gradient and Hessian (second-order dual
//! numbers); [`settle`] finds where the gradient, the unbalanced generalized force, vanishes,
//! by Newton's method from a starting configuration.
//!
//! Newton's step solves `H dq = -g`. Where `H` is not positive definite (an unstable or a
//! flat direction on the way) the step uses `|H|`, the Hessian with its eigenvalues made
//! positive, and drops the directions with no stiffness at all; a backtracking line search
//! keeps V from rising, so the search goes downhill to a minimum. It stops when every
//! generalized force is below `tolerance` times the largest force any single term
//! (gravity, or one spring) exerts on that coordinate there (at least 1e-3 of the largest
//! on any coordinate), and says which coordinate is left unbalanced when it cannot get
//! there.

use crate::dual::{Sparse, consts, parts, parts_lazy, seed};
use crate::energies::Energies;
use crate::spring_law::SpringLaw;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// V, dV/dq and d2V/dq2 at one configuration, and the force scale the tests of balance use.
#[derive(Clone, Debug, PartialEq)]
pub struct Potential {
    /// V, J.
    pub value: f64,
    /// dV/dq: minus the unbalanced generalized force (N, or N*m for an angle).
    pub gradient: DVector<f64>,
    /// d2V/dq2: the stiffness of the written potential there.
    pub hessian: DMatrix<f64>,
    /// Per coordinate, the largest generalized force a single term exerts there (gravity's,
    /// or one spring's `k s ds/dq`): what "balanced" is measured against.
    pub force_scale: DVector<f64>,
    /// Each spring's force `k s` (N, or N*m), positive in tension.
    pub spring_forces: Vec<f64>,
}

/// The potential of `e` at `q`, its `support_vars` support displacements at rest.
///
/// ```
/// use humanvib_core::equilibrium::potential;
/// # use humanvib_core::{Energies, State};
/// # use num_dual::DualNum;
/// /// A mass of 2 kg on a spring of 100 N/m, natural length 0.5 m, hanging from z = 0.
/// struct Hung;
/// impl Energies for Hung {
///     fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D {
///         s.qd[0].powi(2)
///     }
///     fn dissipation<D: DualNum<Primitive = f64>>(&self, _: &State<'_, D>) -> D {
///         D::zero()
///     }
///     fn gravity<D: DualNum<Primitive = f64>>(&self, q: &[D], _: &[D]) -> D {
///         q[0].clone() * (2.0 * 9.81)
///     }
///     fn stretches<D: DualNum<Primitive = f64>>(&self, q: &[D], _: &[D]) -> Vec<D> {
///         vec![-q[0].clone() - 0.5]
///     }
///     fn spring_constants(&self) -> Vec<f64> {
///         vec![100.0]
///     }
///     fn outputs<D: DualNum<Primitive = f64>>(&self, _: &[D], _: &[D]) -> Vec<D> {
///         vec![]
///     }
/// }
/// // At z = -0.6 m the spring is 0.1 m long beyond its natural length: 10 N of tension.
/// let p = potential(&Hung, &[-0.6], 0);
/// assert!((p.spring_forces[0] - 10.0).abs() < 1e-12);
/// assert!((p.gradient[0] - (2.0 * 9.81 - 10.0)).abs() < 1e-12);
/// assert_eq!(p.hessian[(0, 0)], 100.0);
/// ```
pub fn potential<E: Energies>(e: &E, q: &[f64], support_vars: usize) -> Potential {
    let n = q.len();
    let x = seed(q);
    let u = consts(&vec![0.0; support_vars]);
    let stretches: Vec<_> = e
        .stretches(&x, &u)
        .into_iter()
        .map(|s| parts_lazy(s, n))
        .collect();
    written(parts(e.gravity(&x, &u), n), &e.spring_laws(), &stretches)
}

/// `V = V_g + sum V_i(s_i)` (each spring's law's potential, `1/2 k s^2` for a linear one)
/// with its gradient and Hessian from gravity's and each stretch's value, gradient and
/// Hessian (over the same variables, coordinates first): the
/// one place the written potential is assembled in numbers, for [`potential`], for
/// [`assemble`](crate::linearize::assemble) (whose variables also hold the supports'), and
/// so for a model's sensitivity code too, which assembles it once more on its symbolic
/// jets only for the parameters' derivatives.
pub fn written(
    gravity: (f64, DVector<f64>, DMatrix<f64>),
    laws: &[SpringLaw],
    stretches: &[Sparse],
) -> Potential {
    let (mut value, mut gradient, mut hessian) = gravity;
    let mut force_scale = gradient.abs();
    let mut spring_forces = Vec::with_capacity(laws.len());
    for (law, (s, g, h)) in laws.iter().zip(stretches) {
        let force = law.force(*s);
        value += law.potential(*s);
        gradient.axpy(force, g, 1.0);
        // In place: a model with many coordinates has no room for a w x w temporary per spring.
        hessian.ger(law.stiffness(*s), g, g, 1.0);
        if let Some(h) = h {
            hessian.zip_apply(h, |a, b| *a += force * b);
        }
        force_scale.zip_apply(g, |m, gi| *m = m.max((force * gi).abs()));
        spring_forces.push(force);
    }
    crate::linalg::symmetrize(&mut hessian);
    Potential {
        value,
        gradient,
        hessian,
        force_scale,
        spring_forces,
    }
}

/// A static equilibrium found by [`settle`].
#[derive(Clone, Debug, PartialEq)]
pub struct Settled {
    /// The coordinates there, SI.
    pub q: Vec<f64>,
    /// The potential there (its gradient is the force left unbalanced, below the tolerance).
    pub potential: Potential,
    /// Newton steps taken.
    pub iterations: usize,
}

/// Why no equilibrium was found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SettleError {
    /// The search stopped with a generalized force left unbalanced.
    #[error(
        "no static equilibrium found: after {iterations} steps, coordinate {coordinate} \
         still has an unbalanced generalized force of {force:e} (SI)"
    )]
    Unbalanced {
        /// The coordinate with the largest unbalanced force, relative to its scale.
        coordinate: usize,
        /// That force, `-dV/dq` (N, or N*m for an angle).
        force: f64,
        /// The configuration where the search stopped.
        q: Vec<f64>,
        /// Newton steps taken.
        iterations: usize,
    },
    /// The potential or its derivatives are not finite where the search arrived.
    #[error("the potential is not finite after {iterations} steps of the search for equilibrium")]
    NotFinite {
        /// Newton steps taken.
        iterations: usize,
    },
}

/// How [`settle`] searches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettleOptions {
    /// Balanced: every `|dV/dq_i|` at most this times the coordinate's force scale.
    pub tolerance: f64,
    /// Newton steps at most.
    pub max_iterations: usize,
}

impl Default for SettleOptions {
    fn default() -> Self {
        SettleOptions {
            tolerance: 1e-12,
            max_iterations: 100,
        }
    }
}

/// The coordinate least balanced relative to its scale, and its force `-dV/dq`, or `None`
/// when every one is within `tolerance`. A coordinate's scale is its own force scale, but
/// at least 1e-3 of the largest of any coordinate (so that one no term loads, where
/// rounding is all there is, is not held to zero).
fn unbalanced(p: &Potential, tolerance: f64) -> Option<(usize, f64)> {
    forces(&p.gradient, &p.force_scale, tolerance)
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .map(|(i, f, _)| (i, f))
}

/// Every coordinate whose `|dV/dq|` exceeds `tolerance` times its scale (its own force
/// scale, but at least 1e-3 of the largest): its index, the force `-dV/dq` and the ratio.
/// What [`settle`] stops on, and what the check of a declared operating point reports.
///
/// ```
/// use humanvib_core::equilibrium::unbalanced_forces;
/// use nalgebra::DVector;
///
/// // 1e-6 N left on a coordinate loaded with 100 N is a force at 1e-9, rounding at 1e-6.
/// let (g, scale) = (DVector::from_row_slice(&[1e-6]), DVector::from_row_slice(&[100.0]));
/// let u = unbalanced_forces(&g, &scale, 1e-9);
/// assert_eq!((u.len(), u[0].0, u[0].1), (1, 0, -1e-6));
/// assert!(unbalanced_forces(&g, &scale, 1e-6).is_empty());
/// ```
pub fn unbalanced_forces(
    gradient: &DVector<f64>,
    force_scale: &DVector<f64>,
    tolerance: f64,
) -> Vec<(usize, f64, f64)> {
    forces(gradient, force_scale, tolerance).collect()
}

/// [`unbalanced_forces`], as they come (Newton's test allocates nothing).
fn forces<'a>(
    gradient: &'a DVector<f64>,
    force_scale: &'a DVector<f64>,
    tolerance: f64,
) -> impl Iterator<Item = (usize, f64, f64)> + 'a {
    let largest = force_scale.amax();
    let scale = move |i: usize| (force_scale[i].max(1e-3 * largest)).max(f64::MIN_POSITIVE);
    (0..gradient.len())
        .map(move |i| (i, -gradient[i], gradient[i].abs() / scale(i)))
        .filter(move |&(_, f, r)| r > tolerance && f != 0.0)
}

/// The largest `|dV/dq_i|` relative to its coordinate's scale (as [`unbalanced_forces`]
/// measures it).
fn worst(p: &Potential) -> f64 {
    forces(&p.gradient, &p.force_scale, 0.0)
        .map(|(_, _, r)| r)
        .fold(0.0, f64::max)
}

fn finite(p: &Potential) -> bool {
    p.value.is_finite()
        && p.gradient.iter().all(|v| v.is_finite())
        && p.hessian.iter().all(|v| v.is_finite())
}

/// The Newton step `-|H|^+ g`: through the eigenvalues' magnitudes, without the directions
/// no term stiffens (eigenvalues below `1e-12` of the largest).
pub(crate) fn step(hessian: &DMatrix<f64>, gradient: &DVector<f64>) -> DVector<f64> {
    if let Some(c) = hessian.clone().cholesky() {
        return c.solve(&(-gradient));
    }
    let eig = SymmetricEigen::new(hessian.clone());
    let largest = eig.eigenvalues.amax();
    let mut dq = DVector::zeros(gradient.len());
    for (i, &l) in eig.eigenvalues.iter().enumerate() {
        if l.abs() > 1e-12 * largest {
            let v = eig.eigenvectors.column(i);
            dq -= v * (v.dot(gradient) / l.abs());
        }
    }
    dq
}

/// The static equilibrium of `e` reached from `q0` (supports at rest).
///
/// ```
/// use humanvib_core::equilibrium::{settle, SettleOptions};
/// # use humanvib_core::{Energies, State};
/// # use num_dual::DualNum;
/// # struct Hung;
/// # impl Energies for Hung {
/// #     fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D { s.qd[0].powi(2) }
/// #     fn dissipation<D: DualNum<Primitive = f64>>(&self, _: &State<'_, D>) -> D { D::zero() }
/// #     fn gravity<D: DualNum<Primitive = f64>>(&self, q: &[D], _: &[D]) -> D { q[0].clone() * (2.0 * 9.81) }
/// #     fn stretches<D: DualNum<Primitive = f64>>(&self, q: &[D], _: &[D]) -> Vec<D> { vec![-q[0].clone() - 0.5] }
/// #     fn spring_constants(&self) -> Vec<f64> { vec![100.0] }
/// #     fn outputs<D: DualNum<Primitive = f64>>(&self, _: &[D], _: &[D]) -> Vec<D> { vec![] }
/// # }
/// // The 2 kg mass on 100 N/m of natural length 0.5 m hangs 0.5 + 2 * 9.81 / 100 m down.
/// let s = settle(&Hung, &[0.0], 0, SettleOptions::default()).unwrap();
/// assert!((s.q[0] + 0.5 + 0.1962).abs() < 1e-12);
/// ```
pub fn settle<E: Energies>(
    e: &E,
    q0: &[f64],
    support_vars: usize,
    options: SettleOptions,
) -> Result<Settled, SettleError> {
    settle_with(|q| potential(e, q, support_vars), q0, options)
}

/// [`settle`] with the potential at a configuration given by `potential` (the same
/// quantities as [`potential`], computed another way).
pub fn settle_with(
    mut potential: impl FnMut(&[f64]) -> Potential,
    q0: &[f64],
    options: SettleOptions,
) -> Result<Settled, SettleError> {
    let mut q = DVector::from_column_slice(q0);
    let mut p = potential(q.as_slice());
    for iterations in 0..=options.max_iterations {
        if !finite(&p) {
            return Err(SettleError::NotFinite { iterations });
        }
        let Some((coordinate, force)) = unbalanced(&p, options.tolerance) else {
            return Ok(Settled {
                q: q.as_slice().to_vec(),
                potential: p,
                iterations,
            });
        };
        let dq = step(&p.hessian, &p.gradient);
        let slope = p.gradient.dot(&dq);
        // Backtrack until V falls enough (Armijo), or, once V no longer resolves the
        // change, until the force does.
        let mut alpha = 1.0;
        let mut next = None;
        for _ in 0..40 {
            let trial = &q + &dq * alpha;
            let t = potential(trial.as_slice());
            let falls = t.value <= p.value + 1e-4 * alpha * slope;
            let resolved = (t.value - p.value).abs() <= 1e-14 * p.value.abs().max(t.value.abs());
            if finite(&t) && (falls || (resolved && t.gradient.norm() < p.gradient.norm())) {
                next = Some((trial, t));
                break;
            }
            alpha *= 0.5;
        }
        match next {
            // Within the claim's tolerance, a step that no longer halves the worst force
            // is moving in rounding (a stretch of two long coordinates resolves its force
            // only to about k eps |q|): balanced as well as the numbers resolve.
            Some((trial, t))
                if slope < 0.0
                    && unbalanced(&t, CLAIM_TOLERANCE).is_none()
                    && worst(&t) > 0.5 * worst(&p) =>
            {
                let (q, p) = if worst(&t) < worst(&p) {
                    (trial, t)
                } else {
                    (q, p)
                };
                return Ok(Settled {
                    q: q.as_slice().to_vec(),
                    potential: p,
                    iterations: iterations + 1,
                });
            }
            Some((trial, t)) if slope < 0.0 => (q, p) = (trial, t),
            // No step improves on rounding: balanced as well as the numbers resolve, which
            // is as well as a declared operating point must be.
            _ if unbalanced(&p, CLAIM_TOLERANCE).is_none() => {
                return Ok(Settled {
                    q: q.as_slice().to_vec(),
                    potential: p,
                    iterations,
                });
            }
            _ => {
                return Err(SettleError::Unbalanced {
                    coordinate,
                    force,
                    q: q.as_slice().to_vec(),
                    iterations,
                });
            }
        }
    }
    let (coordinate, force) = unbalanced(&p, options.tolerance).unwrap_or((0, 0.0));
    Err(SettleError::Unbalanced {
        coordinate,
        force,
        q: q.as_slice().to_vec(),
        iterations: options.max_iterations,
    })
}

/// Balanced, for a declared operating point: every `|dV/dq_i|` at most this times the
/// coordinate's force scale (see [`crate::checks`]). Looser than [`settle`]'s `1e-12`, so
/// that an equilibrium worked out by hand to ten digits is one.
pub const CLAIM_TOLERANCE: f64 = 1e-9;

/// Where a model is linearized: its declared operating point `declared` as it stands (a
/// claim, that the checks test against [`CLAIM_TOLERANCE`]), or, when `settle`, the
/// equilibrium [`settle`] reaches from there.
///
/// ```
/// use humanvib_core::equilibrium::operating_point;
/// # use humanvib_core::{Energies, State};
/// # use num_dual::DualNum;
/// # struct Hung;
/// # impl Energies for Hung {
/// #     fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D { s.qd[0].powi(2) }
/// #     fn dissipation<D: DualNum<Primitive = f64>>(&self, _: &State<'_, D>) -> D { D::zero() }
/// #     fn gravity<D: DualNum<Primitive = f64>>(&self, q: &[D], _: &[D]) -> D { q[0].clone() * (2.0 * 9.81) }
/// #     fn stretches<D: DualNum<Primitive = f64>>(&self, q: &[D], _: &[D]) -> Vec<D> { vec![-q[0].clone() - 0.5] }
/// #     fn spring_constants(&self) -> Vec<f64> { vec![100.0] }
/// #     fn outputs<D: DualNum<Primitive = f64>>(&self, _: &[D], _: &[D]) -> Vec<D> { vec![] }
/// # }
/// // The hung mass of `settle`'s example: a claim stands as written; a search moves.
/// assert_eq!(operating_point(&Hung, &[-0.6], 0, false).unwrap(), vec![-0.6]);
/// let q = operating_point(&Hung, &[-0.6], 0, true).unwrap();
/// assert!((q[0] + 0.6962).abs() < 1e-12);
/// ```
pub fn operating_point<E: Energies>(
    e: &E,
    declared: &[f64],
    support_vars: usize,
    settle_from_it: bool,
) -> Result<Vec<f64>, SettleError> {
    operating_point_with(|q| potential(e, q, support_vars), declared, settle_from_it)
}

/// [`operating_point`] with the potential at a configuration given by `potential` (as for
/// [`settle_with`]).
///
/// ```
/// use humanvib_core::equilibrium::{Potential, operating_point_with};
/// use nalgebra::{DMatrix, DVector};
///
/// // A 70 kg mass on a 35 kN/m spring under gravity: V = k q^2 / 2 + m g q.
/// let (m, g, k) = (70.0, 9.81, 35_000.0);
/// let potential = |q: &[f64]| Potential {
///     value: 0.5 * k * q[0] * q[0] + m * g * q[0],
///     gradient: DVector::from_element(1, k * q[0] + m * g),
///     hessian: DMatrix::from_element(1, 1, k),
///     force_scale: DVector::from_element(1, (m * g).max((k * q[0]).abs())),
///     spring_forces: vec![k * q[0]],
/// };
/// let q = operating_point_with(potential, &[0.0], true).unwrap();
/// assert!((q[0] + m * g / k).abs() < 1e-12);
/// // Not settling keeps the declared point.
/// assert_eq!(operating_point_with(potential, &[0.0], false).unwrap(), vec![0.0]);
/// ```
pub fn operating_point_with(
    potential: impl FnMut(&[f64]) -> Potential,
    declared: &[f64],
    settle_from_it: bool,
) -> Result<Vec<f64>, SettleError> {
    if settle_from_it {
        settle_with(potential, declared, SettleOptions::default()).map(|s| s.q)
    } else {
        Ok(declared.to_vec())
    }
}

#[cfg(test)]
mod tests;
