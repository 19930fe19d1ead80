//! Linearization at the operating point with dual numbers.
//!
//! M = d2T/dq' dq', C = d2D/dq' dq' and K = d2V/dq dq are Hessians computed exactly (to
//! rounding) by second-order dual numbers; the support-coupling blocks are the mixed
//! Hessians with respect to the support displacements and their rates. V is the potential
//! exactly as written, `V_g + sum 1/2 k s^2`: each spring's stretch at the operating point,
//! natural length and pretension included, gives its force `k s` and its geometric
//! stiffness `k s d2s/dq2`. Where the operating point is, is decided before (see
//! [`crate::equilibrium`]); the linearization only measures it. [`assemble`] makes the
//! linearization from its [`Parts`], which [`linearize`] computes with dual numbers (and a
//! model's sensitivity code, at run time, in numbers).

use crate::dual::{Sparse, consts, parts, parts_lazy, seed};
use crate::energies::{Energies, State};
use crate::spring_law::SpringLaw;
use nalgebra::{DMatrix, DVector};
use std::ops::{Deref, DerefMut};

/// Sizes and operating point of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Number of generalized coordinates.
    pub dof: usize,
    /// Number of support displacement variables (x and z per support).
    pub support_vars: usize,
    /// Where the model is linearized (its operating point), SI.
    pub q0: Vec<f64>,
}

/// The matrices of the linearized equations of motion
/// `M q'' + C q' + K q = -(Mu u'' + Cu u' + Ku u)` and of the outputs `y = Yq q + Yu u`,
/// for `n` coordinates, `s` support variables and `o` outputs. Declared once: the core's
/// `Linearization` and the runtime's `LinearSystem` both hold one (and read as one, through
/// `Deref`).
#[derive(Clone, Debug, PartialEq)]
pub struct Matrices {
    /// Mass matrix M (n x n).
    pub mass: DMatrix<f64>,
    /// Stiffness matrix K (n x n), including gravity's and the tensioned springs' geometric
    /// stiffness.
    pub stiffness: DMatrix<f64>,
    /// Damping matrix C (n x n) of the model's dampers.
    pub damping: DMatrix<f64>,
    /// Support-acceleration coupling Mu = d2T/dq' du' (n x s).
    pub support_mass: DMatrix<f64>,
    /// Support-displacement coupling Ku = d2V/dq du (n x s).
    pub support_stiffness: DMatrix<f64>,
    /// Support-velocity coupling Cu = d2D/dq' du' (n x s).
    pub support_damping: DMatrix<f64>,
    /// d2T/du' du' (s x s): inertia that moves rigidly with the supports.
    pub support_mass_uu: DMatrix<f64>,
    /// d2V/du du (s x s).
    pub support_stiffness_uu: DMatrix<f64>,
    /// d2D/du' du' (s x s).
    pub support_damping_uu: DMatrix<f64>,
    /// Yq = dy/dq of the outputs (o x n, one row per output).
    pub output_coordinates: DMatrix<f64>,
    /// Yu = dy/du of the outputs (o x s, one row per output).
    pub output_supports: DMatrix<f64>,
}

/// The linearized model: its [`Matrices`] (read through `Deref`, as `lin.mass`) and what
/// the checks need besides.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearization {
    /// M, K, C, the support couplings and the outputs.
    pub matrices: Matrices,
    /// dV/dq at the operating point, springs' forces included: zero at an equilibrium.
    pub gradient: DVector<f64>,
    /// Gravity's generalized force -dV_g/dq at the operating point.
    pub gravity_force: DVector<f64>,
    /// Per coordinate, the largest generalized force a single term exerts there (gravity's,
    /// or one spring's `k s ds/dq`): the scale the test of equilibrium is relative to.
    pub force_scale: DVector<f64>,
    /// The force `k s` in each spring at the operating point (N, or N*m for a torsional
    /// spring), positive in tension.
    pub spring_forces: Vec<f64>,
    /// ds_i/dq for every spring (one row per spring).
    pub stretch_gradients: DMatrix<f64>,
    /// The springs whose stretch sits on a kink of their law at the operating point (an
    /// edge of a clearance, a contact at its edge), with the edge's stretch: their
    /// stiffness is not defined there, and the checks refuse the linearization.
    pub spring_kinks: Vec<(usize, f64)>,
}

impl Matrices {
    /// The blocks of the Hessians of T, V and D over the n coordinates then the s support
    /// variables (each `(n + s) x (n + s)`), and the outputs' gradients.
    pub fn from_hessians(
        [t, v, d]: [&DMatrix<f64>; 3],
        n: usize,
        s: usize,
        output_coordinates: DMatrix<f64>,
        output_supports: DMatrix<f64>,
    ) -> Matrices {
        let blk = |m: &DMatrix<f64>, r0: usize, c0: usize, r: usize, c: usize| {
            m.view((r0, c0), (r, c)).into_owned()
        };
        Matrices {
            mass: blk(t, 0, 0, n, n),
            stiffness: blk(v, 0, 0, n, n),
            damping: blk(d, 0, 0, n, n),
            support_mass: blk(t, 0, n, n, s),
            support_stiffness: blk(v, 0, n, n, s),
            support_damping: blk(d, 0, n, n, s),
            support_mass_uu: blk(t, n, n, s, s),
            support_stiffness_uu: blk(v, n, n, s, s),
            support_damping_uu: blk(d, n, n, s, s),
            output_coordinates,
            output_supports,
        }
    }
}

impl Deref for Linearization {
    type Target = Matrices;
    fn deref(&self) -> &Matrices {
        &self.matrices
    }
}

impl DerefMut for Linearization {
    fn deref_mut(&mut self) -> &mut Matrices {
        &mut self.matrices
    }
}

/// What a linearization is assembled from, over the `n + s` variables (coordinates, then
/// support variables) at the operating point: the Hessians of T and D over the rates,
/// gravity's potential and each spring's stretch with their gradients and Hessians over
/// the positions, the springs' constants, and the outputs' gradients. [`linearize`]
/// computes them with dual numbers; a model's sensitivity code evaluates them too.
#[derive(Clone, Debug)]
pub struct Parts {
    /// d2T/dx' dx'.
    pub kinetic: DMatrix<f64>,
    /// d2D/dx' dx'.
    pub dissipation: DMatrix<f64>,
    /// V_g, its gradient and Hessian.
    pub gravity: (f64, DVector<f64>, DMatrix<f64>),
    /// Each stretch, its gradient and (unless zero) Hessian.
    pub stretches: Vec<Sparse>,
    /// Each spring's law.
    pub spring_laws: Vec<SpringLaw>,
    /// Each output's gradient.
    pub outputs: Vec<DVector<f64>>,
}

/// Linearizes `e` at the operating point of `layout`.
pub fn linearize<E: Energies>(e: &E, layout: &Layout) -> Linearization {
    let n = layout.dof;
    let s = layout.support_vars;
    let w = n + s;
    let zeros_w = vec![0.0; w];

    // Rates: T and D are quadratic in (q', u'), so their Hessians there are exact everywhere.
    let rates = seed(&zeros_w);
    let q0 = consts(&layout.q0);
    let u0 = consts(&vec![0.0; s]);
    let st = State {
        q: &q0,
        qd: &rates[..n],
        u: &u0,
        ud: &rates[n..],
    };
    let (_, _, kinetic) = parts(e.kinetic(&st), w);
    let (_, _, dissipation) = parts(e.dissipation(&st), w);

    // Positions.
    let mut x0 = layout.q0.clone();
    x0.extend(std::iter::repeat_n(0.0, s));
    let pos = seed(&x0);
    let (qv, uv) = pos.split_at(n);
    let gravity = parts(e.gravity(qv, uv), w);
    let stretches = e
        .stretches(qv, uv)
        .into_iter()
        .map(|d| parts_lazy(d, w))
        .collect();
    let outputs = e
        .outputs(qv, uv)
        .into_iter()
        .map(|o| parts(o, w).1)
        .collect();
    assemble(
        Parts {
            kinetic,
            dissipation,
            gravity,
            stretches,
            spring_laws: e.spring_laws(),
            outputs,
        },
        n,
        s,
    )
}

/// The linearization from its [`Parts`], for `n` coordinates and `s` support variables.
pub fn assemble(p: Parts, n: usize, s: usize) -> Linearization {
    let gq = p.gravity.1.rows(0, n).into_owned();
    let mut stretch_gradients = DMatrix::zeros(p.stretches.len(), n);
    for (i, (_, g, _)) in p.stretches.iter().enumerate() {
        stretch_gradients
            .row_mut(i)
            .copy_from(&g.rows(0, n).transpose());
    }
    // The written potential over coordinates and supports: each spring adds 1/2 k s^2, so
    // k (ds ds^T + s d2s) to K.
    let v = crate::equilibrium::written(p.gravity, &p.spring_laws, &p.stretches);
    let spring_kinks = p
        .spring_laws
        .iter()
        .zip(&p.stretches)
        .enumerate()
        .filter_map(|(i, (law, (s, _, _)))| law.kink_at(*s).map(|edge| (i, edge)))
        .collect();
    let (gradient, force_scale) = (
        v.gradient.rows(0, n).into_owned(),
        v.force_scale.rows(0, n).into_owned(),
    );
    let (kfull, spring_forces) = (v.hessian, v.spring_forces);
    let mut output_coordinates = DMatrix::zeros(p.outputs.len(), n);
    let mut output_supports = DMatrix::zeros(p.outputs.len(), s);
    for (i, g) in p.outputs.iter().enumerate() {
        for j in 0..n {
            output_coordinates[(i, j)] = g[j];
        }
        for j in 0..s {
            output_supports[(i, j)] = g[n + j];
        }
    }
    // (`written` gives K symmetric already.)
    let (mut ht, mut hd) = (p.kinetic, p.dissipation);
    crate::linalg::symmetrize(&mut ht);
    crate::linalg::symmetrize(&mut hd);
    Linearization {
        matrices: Matrices::from_hessians(
            [&ht, &kfull, &hd],
            n,
            s,
            output_coordinates,
            output_supports,
        ),
        gradient,
        gravity_force: -gq,
        force_scale,
        spring_forces,
        stretch_gradients,
        spring_kinks,
    }
}
