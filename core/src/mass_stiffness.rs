//! M and K from their parts: what the code `human_model!` specializes at compile time
//! computes for given parameter values, assembled as [`linearize`](fn@crate::linearize) assembles them
//! (the same static preloads, see [`crate::preload`], and geometric stiffness).

use crate::preload::preload_displacement;
use nalgebra::{DMatrix, DVector};

/// The parts of M and K at the operating point for given parameter values, as the code that
/// `human_model!` specializes at compile time computes them (the engine's `specialize`): all
/// derivatives are taken over the coordinates (or their rates) alone.
///
/// ```
/// use humanvib_core::{assemble_mass_stiffness, MassStiffnessParts};
///
/// // One mass m on a spring k under gravity g: M = m, K = k, and the spring carries m g.
/// let (m, k, g) = (2.0, 100.0, 9.81);
/// let mut p = MassStiffnessParts::zeros(1, 1, 0);
/// p.mass[(0, 0)] = m;
/// p.gravity_gradient[0] = m * g; // V_g = m g z
/// p.spring_constants[0] = k;
/// p.stretch_gradients[(0, 0)] = 1.0; // s = z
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
    /// Stiffness matrix K (n x n), gravity's and the preloads' geometric stiffness included.
    pub stiffness: DMatrix<f64>,
    /// Damping matrix C (n x n).
    pub damping: DMatrix<f64>,
    /// dV/dq at the operating point, springs' static forces included.
    pub gradient: DVector<f64>,
    /// Gravity's generalized force -dV_g/dq.
    pub gravity_force: DVector<f64>,
    /// The static force in each spring.
    pub spring_forces: Vec<f64>,
    /// ds_i/dq, one row per spring.
    pub stretch_gradients: DMatrix<f64>,
    /// Each damper's constant.
    pub damper_constants: Vec<f64>,
}

/// M and K from their parts, as [`linearize`](fn@crate::linearize) assembles them (the same static preloads and
/// geometric stiffness), restricted to the coordinates.
///
/// ```
/// use humanvib_core::{assemble_mass_stiffness, MassStiffnessParts};
///
/// // One mass m on a spring k under gravity g: M = m, K = k, and the spring carries m g.
/// let (m, k, g) = (2.0, 100.0, 9.81);
/// let mut p = MassStiffnessParts::zeros(1, 1, 0);
/// p.mass[(0, 0)] = m;
/// p.gravity_gradient[0] = m * g; // V_g = m g z
/// p.spring_constants[0] = k;
/// p.stretch_gradients[(0, 0)] = 1.0; // s = z
/// let lin = assemble_mass_stiffness(p);
/// assert_eq!((lin.mass[(0, 0)], lin.stiffness[(0, 0)]), (m, k));
/// assert!((lin.spring_forces[0] + m * g).abs() < 1e-12);
/// assert!(lin.gradient[0].abs() < 1e-12); // an equilibrium
/// ```
pub fn assemble_mass_stiffness(p: MassStiffnessParts) -> MassStiffnessLinearization {
    let n = p.mass.nrows();
    let g = &p.stretch_gradients;
    // K_s = G^T diag(k) G over each spring's non-zero gradient entries (one or two for most).
    let mut ks = DMatrix::zeros(n, n);
    let mut nz: Vec<(usize, f64)> = Vec::with_capacity(n);
    for (i, &k) in p.spring_constants.iter().enumerate() {
        nz.clear();
        nz.extend((0..n).map(|j| (j, g[(i, j)])).filter(|e| e.1 != 0.0));
        for &(a, ga) in &nz {
            let kga = k * ga;
            for &(b, gb) in &nz {
                ks[(a, b)] += kga * gb;
            }
        }
    }
    let gq = p.gravity_gradient;
    let dq = preload_displacement(&ks, g, &(-&gq));
    let gradient = &gq + &ks * &dq;
    let elong = g * &dq;
    let spring_forces: Vec<f64> = p
        .spring_constants
        .iter()
        .zip(elong.iter())
        .map(|(k, e)| k * e)
        .collect();
    let mut stiffness = p.gravity_hessian + ks;
    for &(s, i, j, h) in &p.stretch_hessians {
        let v = spring_forces[s] * h;
        stiffness[(i, j)] += v;
        if i != j {
            stiffness[(j, i)] += v;
        }
    }
    MassStiffnessLinearization {
        mass: p.mass,
        stiffness,
        damping: p.damping,
        gradient,
        gravity_force: -gq,
        spring_forces,
        stretch_gradients: p.stretch_gradients,
        damper_constants: p.damper_constants,
    }
}
