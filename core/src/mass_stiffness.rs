//! M and K from their parts: what the code `human_model!` specializes at compile time
//! computes for given parameter values, assembled as [`linearize`](fn@crate::linearize)
//! assembles them (the written potential's Hessian, geometric stiffness included), after
//! one Newton step to the equilibrium when the model settles.

use crate::equilibrium::step;
use nalgebra::{DMatrix, DVector};

/// The parts of M and K at the operating point for given parameter values, as the code that
/// `human_model!` specializes at compile time computes them (the engine's `specialize`): all
/// derivatives are taken over the coordinates (or their rates) alone, at the operating
/// point of the model's literal parameter values.
///
/// ```
/// use humanvib_core::{assemble_mass_stiffness, MassStiffnessParts};
///
/// // One mass m on a spring k under gravity g, unstressed at z = 0 and settling: M = m,
/// // K = k, and the spring carries m g.
/// let (m, k, g) = (2.0, 100.0, 9.81);
/// let mut p = MassStiffnessParts::zeros(1, 1, 0);
/// p.mass[(0, 0)] = m;
/// p.gravity_gradient[0] = m * g; // V_g = m g z
/// p.spring_constants[0] = k;
/// p.stretch_gradients[(0, 0)] = 1.0; // s = z
/// p.settle = true;
/// p.linear = vec![true]; // V = m g z + 1/2 k z^2 is quadratic in z
/// let lin = assemble_mass_stiffness(p);
/// assert_eq!((lin.mass[(0, 0)], lin.stiffness[(0, 0)]), (m, k));
/// assert!((lin.spring_forces[0] + m * g).abs() < 1e-12);
/// assert!(lin.gradient[0].abs() < 1e-12); // an equilibrium
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MassStiffnessParts {
    /// M = d2T/dq' dq' (n x n).
    pub mass: DMatrix<f64>,
    /// C = d2D/dq' dq' (n x n).
    pub damping: DMatrix<f64>,
    /// dV_g/dq (n).
    pub gravity_gradient: DVector<f64>,
    /// d2V_g/dq dq (n x n).
    pub gravity_hessian: DMatrix<f64>,
    /// Each spring's constant.
    pub spring_constants: Vec<f64>,
    /// Each damper's constant.
    pub damper_constants: Vec<f64>,
    /// ds/dq, one row per spring.
    pub stretch_gradients: DMatrix<f64>,
    /// The non-zero entries (spring, i, j, value), i <= j, of each stretch's d2s/dq dq.
    pub stretch_hessians: Vec<(usize, usize, usize, f64)>,
    /// Each stretch's value s (m or rad).
    pub stretch_values: Vec<f64>,
    /// Whether the model settles to its equilibrium (then one Newton step is taken from
    /// these parts' point), or its operating point is declared (then the parts are taken
    /// as they stand).
    pub settle: bool,
    /// The coordinates along which the model's potential is quadratic and M, C constant:
    /// a step that moves only these lands on the equilibrium exactly and keeps M, C and K.
    pub linear: Vec<bool>,
}

impl MassStiffnessParts {
    /// All zero, for `dof` coordinates, `springs` springs and `dampers` dampers (see the
    /// example on [`MassStiffnessParts`]).
    pub fn zeros(dof: usize, springs: usize, dampers: usize) -> MassStiffnessParts {
        MassStiffnessParts {
            mass: DMatrix::zeros(dof, dof),
            damping: DMatrix::zeros(dof, dof),
            gravity_gradient: DVector::zeros(dof),
            gravity_hessian: DMatrix::zeros(dof, dof),
            spring_constants: vec![0.0; springs],
            damper_constants: vec![0.0; dampers],
            stretch_gradients: DMatrix::zeros(springs, dof),
            stretch_hessians: Vec::new(),
            stretch_values: vec![0.0; springs],
            settle: false,
            linear: vec![false; dof],
        }
    }
}

/// The coordinate block of a [`Linearization`](crate::Linearization): what natural frequencies and the checks on
/// them need, assembled from [`MassStiffnessParts`] by [`assemble_mass_stiffness`] (see
/// the example there).
#[derive(Clone, Debug, PartialEq)]
pub struct MassStiffnessLinearization {
    /// Mass matrix M (n x n).
    pub mass: DMatrix<f64>,
    /// Stiffness matrix K (n x n), gravity's and the tensioned springs' geometric stiffness
    /// included.
    pub stiffness: DMatrix<f64>,
    /// Damping matrix C (n x n).
    pub damping: DMatrix<f64>,
    /// dV/dq at the operating point, springs' static forces included.
    pub gradient: DVector<f64>,
    /// Gravity's generalized force -dV_g/dq.
    pub gravity_force: DVector<f64>,
    /// Per coordinate, the largest generalized force a single term exerts (see
    /// [`Linearization::force_scale`](crate::Linearization::force_scale)).
    pub force_scale: DVector<f64>,
    /// The static force in each spring.
    pub spring_forces: Vec<f64>,
    /// ds_i/dq, one row per spring.
    pub stretch_gradients: DMatrix<f64>,
    /// Each damper's constant.
    pub damper_constants: Vec<f64>,
    /// Whether these are the matrices at the equilibrium: false when the step to it moved
    /// a coordinate along which the model is not quadratic (then M, K, C there are not
    /// these, and the full linearization must decide).
    pub exact: bool,
}

/// M and K from their parts, as [`linearize`](fn@crate::linearize) assembles them (the
/// written potential's Hessian, geometric stiffness included), restricted to the
/// coordinates. A settling model takes one Newton step `K dq = -dV/dq` first, which moves
/// each stretch by `ds/dq dq`; the engine specializes settling models only when their
/// potential is quadratic in the coordinates (stretches linear, gravity at most quadratic,
/// M and C constant), where that step lands on the equilibrium exactly.
///
/// ```
/// use humanvib_core::{assemble_mass_stiffness, MassStiffnessParts};
///
/// // The mass on a spring of the example above, its operating point declared at the
/// // spring's unstressed length: not an equilibrium (m g is left unbalanced).
/// let (m, k, g) = (2.0, 100.0, 9.81);
/// let mut p = MassStiffnessParts::zeros(1, 1, 0);
/// p.mass[(0, 0)] = m;
/// p.gravity_gradient[0] = m * g;
/// p.spring_constants[0] = k;
/// p.stretch_gradients[(0, 0)] = 1.0;
/// let lin = assemble_mass_stiffness(p);
/// assert_eq!(lin.stiffness[(0, 0)], k);
/// assert_eq!((lin.spring_forces[0], lin.gradient[0]), (0.0, m * g));
/// ```
pub fn assemble_mass_stiffness(p: MassStiffnessParts) -> MassStiffnessLinearization {
    let n = p.mass.nrows();
    let g = &p.stretch_gradients;
    // K = d2V_g + sum k ds ds^T + k s d2s over each spring's non-zero gradient entries (one
    // or two for most).
    let mut stiffness = p.gravity_hessian;
    let mut nz: Vec<(usize, f64)> = Vec::with_capacity(n);
    for (i, &k) in p.spring_constants.iter().enumerate() {
        nz.clear();
        nz.extend((0..n).map(|j| (j, g[(i, j)])).filter(|e| e.1 != 0.0));
        for &(a, ga) in &nz {
            let kga = k * ga;
            for &(b, gb) in &nz {
                stiffness[(a, b)] += kga * gb;
            }
        }
    }
    for &(s, i, j, h) in &p.stretch_hessians {
        let v = p.spring_constants[s] * p.stretch_values[s] * h;
        stiffness[(i, j)] += v;
        if i != j {
            stiffness[(j, i)] += v;
        }
    }
    let gq = p.gravity_gradient;
    let forces = |values: &[f64]| -> Vec<f64> {
        p.spring_constants
            .iter()
            .zip(values)
            .map(|(k, s)| k * s)
            .collect()
    };
    let gradient_at =
        |forces: &[f64]| -> DVector<f64> { &gq + g.tr_mul(&DVector::from_column_slice(forces)) };
    let mut stretch_values = p.stretch_values;
    let mut gradient = gradient_at(&forces(&stretch_values));
    let mut exact = true;
    if p.settle && gradient.iter().any(|v| *v != 0.0) {
        let dq = step(&stiffness, &gradient);
        exact = dq
            .iter()
            .zip(&p.linear)
            .all(|(d, linear)| *linear || *d == 0.0);
        let ds = g * &dq;
        for (s, d) in stretch_values.iter_mut().zip(ds.iter()) {
            *s += d;
        }
        gradient = gradient_at(&forces(&stretch_values));
    }
    let spring_forces = forces(&stretch_values);
    let mut force_scale = gq.abs();
    for (i, f) in spring_forces.iter().enumerate() {
        for j in 0..n {
            force_scale[j] = force_scale[j].max((f * g[(i, j)]).abs());
        }
    }
    MassStiffnessLinearization {
        mass: p.mass,
        stiffness,
        damping: p.damping,
        gradient,
        gravity_force: -gq,
        force_scale,
        spring_forces,
        stretch_gradients: p.stretch_gradients,
        damper_constants: p.damper_constants,
        exact,
    }
}
