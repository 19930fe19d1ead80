//! Linearization at the operating point with dual numbers.
//!
//! M = d2T/dq' dq', C = d2D/dq' dq' and K = d2V/dq dq are Hessians computed exactly (to
//! rounding) by second-order dual numbers; the support-coupling blocks are the mixed
//! Hessians with respect to the support displacements and their rates.
//!
//! Static loads. The coordinates are measured from the operating point, and the springs carry
//! the static load there: each spring holds the force it takes on when the model, built
//! unstressed at the operating point, settles under gravity (the linear static deflection).
//! Gravity is therefore balanced wherever springs can balance it, and what is left over is a
//! generalized force that no spring resists: the operating point is then not an equilibrium.
//! A preloaded spring whose stretch is a nonlinear function of the coordinates adds the
//! geometric stiffness `force * d2s/dq2`.

use crate::eval::{State, Val, eval};
use crate::model::Model;
use crate::tape::NodeId;
use nalgebra::{DMatrix, DVector, Dyn, U1};
use num_dual::{Derivative, Dual2DVec64, DualNum};

/// The energies of a model, generic over the number type. Implemented by the interpreter
/// ([`TapeEnergies`]) at compile time and by the code `human_model!` generates, at run time.
pub trait Energies {
    /// Kinetic energy T(q, q', u, u').
    fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D;
    /// Dissipation function D(q', u'; q) = sum 1/2 c s'^2.
    fn dissipation<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D;
    /// Potential energy of gravity V_g(q, u).
    fn gravity<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> D;
    /// The springs' stretches s_i(q, u).
    fn stretches<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D>;
    /// The springs' constants, SI.
    fn spring_constants(&self) -> Vec<f64>;
    /// The outputs y_i(q, u).
    fn outputs<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D>;
}

/// Sizes and operating point of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Number of generalized coordinates.
    pub dof: usize,
    /// Number of support displacement variables (x and z per support).
    pub support_vars: usize,
    /// The operating point, SI.
    pub q0: Vec<f64>,
}

/// The linearized model.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearization {
    /// Mass matrix M (n x n).
    pub mass: DMatrix<f64>,
    /// Stiffness matrix K (n x n), including gravity's and the preloads' geometric stiffness.
    pub stiffness: DMatrix<f64>,
    /// Damping matrix C (n x n) of the model's dampers.
    pub damping: DMatrix<f64>,
    /// d2T/dq' du' (n x s): support accelerations drive the coordinates through it.
    pub support_mass: DMatrix<f64>,
    /// d2V/dq du (n x s).
    pub support_stiffness: DMatrix<f64>,
    /// d2D/dq' du' (n x s).
    pub support_damping: DMatrix<f64>,
    /// d2T/du' du' (s x s).
    pub support_mass_uu: DMatrix<f64>,
    /// d2V/du du (s x s).
    pub support_stiffness_uu: DMatrix<f64>,
    /// d2D/du' du' (s x s).
    pub support_damping_uu: DMatrix<f64>,
    /// dV/dq at the operating point, springs' static forces included: zero at an equilibrium.
    pub gradient: DVector<f64>,
    /// Gravity's generalized force -dV_g/dq at the operating point.
    pub gravity_force: DVector<f64>,
    /// The static force in each spring (N, or N*m for a torsional spring), positive in tension.
    pub spring_forces: Vec<f64>,
    /// ds_i/dq for every spring (one row per spring).
    pub stretch_gradients: DMatrix<f64>,
    /// dy/dq of the outputs (one row per output).
    pub output_coordinates: DMatrix<f64>,
    /// dy/du of the outputs (one row per output).
    pub output_supports: DMatrix<f64>,
}

/// Dual-number variables seeded for a Hessian with respect to all of `x`.
fn seed(x: &[f64]) -> Vec<Dual2DVec64> {
    let n = x.len();
    x.iter()
        .enumerate()
        .map(|(i, &v)| {
            let mut d = Dual2DVec64::from_re(v);
            d.v1 = Derivative::derivative_generic(U1, Dyn(n), i);
            d
        })
        .collect()
}

/// Value, gradient and Hessian of a seeded result.
fn parts(d: Dual2DVec64, n: usize) -> (f64, DVector<f64>, DMatrix<f64>) {
    (
        d.re,
        d.v1.unwrap_generic(U1, Dyn(n)).transpose(),
        d.v2.unwrap_generic(Dyn(n), Dyn(n)),
    )
}

fn consts(v: &[f64]) -> Vec<Dual2DVec64> {
    v.iter().map(|&x| Dual2DVec64::from_re(x)).collect()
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
    let (_, _, ht) = parts(e.kinetic(&st), w);
    let (_, _, hd) = parts(e.dissipation(&st), w);

    // Positions.
    let mut x0 = layout.q0.clone();
    x0.extend(std::iter::repeat_n(0.0, s));
    let pos = seed(&x0);
    let (qv, uv) = pos.split_at(n);
    let (_, grad_g, hess_g) = parts(e.gravity(qv, uv), w);
    let k = e.spring_constants();
    let stretches: Vec<_> = e
        .stretches(qv, uv)
        .into_iter()
        .map(|d| parts(d, w))
        .collect();

    // Static preloads: solve K_s dq = -dV_g/dq in the least-squares sense.
    let mut ks = DMatrix::zeros(n, n);
    let mut stretch_gradients = DMatrix::zeros(stretches.len(), n);
    for (i, (_, g, _)) in stretches.iter().enumerate() {
        let gq = g.rows(0, n);
        ks += k[i] * gq * gq.transpose();
        stretch_gradients.row_mut(i).copy_from(&gq.transpose());
    }
    let gq = grad_g.rows(0, n).into_owned();
    let dq = least_squares_psd(&ks, &(-&gq));
    let gradient = &gq + &ks * &dq;

    let mut kfull = hess_g;
    let mut spring_forces = Vec::with_capacity(stretches.len());
    for (i, (_, g, h)) in stretches.iter().enumerate() {
        let elong = g.rows(0, n).dot(&dq);
        kfull += k[i] * (g * g.transpose() + elong * h);
        spring_forces.push(k[i] * elong);
    }
    let outs = e.outputs(qv, uv);
    let mut output_coordinates = DMatrix::zeros(outs.len(), n);
    let mut output_supports = DMatrix::zeros(outs.len(), s);
    for (i, o) in outs.into_iter().enumerate() {
        let (_, g, _) = parts(o, w);
        for j in 0..n {
            output_coordinates[(i, j)] = g[j];
        }
        for j in 0..s {
            output_supports[(i, j)] = g[n + j];
        }
    }
    let sym = |m: DMatrix<f64>| (&m + m.transpose()) * 0.5;
    let (ht, hd, kfull) = (sym(ht), sym(hd), sym(kfull));
    let blk = |m: &DMatrix<f64>, r0: usize, c0: usize, r: usize, c: usize| {
        m.view((r0, c0), (r, c)).into_owned()
    };
    Linearization {
        mass: blk(&ht, 0, 0, n, n),
        stiffness: blk(&kfull, 0, 0, n, n),
        damping: blk(&hd, 0, 0, n, n),
        support_mass: blk(&ht, 0, n, n, s),
        support_stiffness: blk(&kfull, 0, n, n, s),
        support_damping: blk(&hd, 0, n, n, s),
        support_mass_uu: blk(&ht, n, n, s, s),
        support_stiffness_uu: blk(&kfull, n, n, s, s),
        support_damping_uu: blk(&hd, n, n, s, s),
        gradient,
        gravity_force: -gq,
        spring_forces,
        stretch_gradients,
        output_coordinates,
        output_supports,
    }
}

/// x minimizing |A x - b| for symmetric positive semi-definite A, with the smallest norm.
fn least_squares_psd(a: &DMatrix<f64>, b: &DVector<f64>) -> DVector<f64> {
    let n = a.nrows();
    if n == 0 || b.iter().all(|v| *v == 0.0) {
        return DVector::zeros(n);
    }
    // Jacobi-like iteration on a small symmetric matrix converges; cap it anyway.
    let Some(eig) = nalgebra::SymmetricEigen::try_new(a.clone(), 1e-15, 10_000) else {
        return DVector::zeros(n);
    };
    let scale = eig.eigenvalues.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut x = DVector::zeros(n);
    for (i, &l) in eig.eigenvalues.iter().enumerate() {
        if l > 1e-12 * scale && l > 0.0 {
            let v = eig.eigenvectors.column(i);
            x += v * (v.dot(b) / l);
        }
    }
    x
}

/// The parts of M and K at the operating point for given parameter values, as the code that
/// `human_model!` specializes at compile time computes them (see [`crate::specialize`]): all
/// derivatives are taken over the coordinates (or their rates) alone.
///
/// ```
/// use humanvib_engine::{assemble_mass_stiffness, MassStiffnessParts};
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

/// The coordinate block of a [`Linearization`]: what natural frequencies and the checks on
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

/// M and K from their parts, as [`linearize`] assembles them (the same static preloads and
/// geometric stiffness), restricted to the coordinates.
///
/// ```
/// use humanvib_engine::{assemble_mass_stiffness, MassStiffnessParts};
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

/// `L^-1` for the Cholesky factor `L` of a symmetric positive definite `a` (`a = L L^T`;
/// only the lower triangle of `a` is read), or `None` if a pivot is not positive and finite.
/// Plain loops: at the sizes of human models (n about 10) they beat the general routines,
/// whose set-up costs more than the arithmetic. `|L^-1|_F^-2` bounds the smallest
/// eigenvalue of `a` from below, and `L^-1 K L^-T` has the generalized eigenvalues of
/// `(K, a)`.
///
/// ```
/// use humanvib_engine::linearize::inverse_cholesky_factor;
/// use nalgebra::DMatrix;
///
/// let a = DMatrix::from_row_slice(2, 2, &[4.0, 2.0, 2.0, 5.0]);
/// let li = inverse_cholesky_factor(&a).unwrap();
/// let back = (li.transpose() * &li).try_inverse().unwrap(); // (L^-T L^-1)^-1 = L L^T
/// assert!((back - &a).amax() < 1e-14);
/// assert!(inverse_cholesky_factor(&DMatrix::from_row_slice(1, 1, &[-1.0])).is_none());
/// ```
pub fn inverse_cholesky_factor(a: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    // Column by column, each an update with the earlier (contiguous) columns.
    let mut l = DMatrix::zeros(n, n);
    {
        let ld = l.as_mut_slice();
        let ad = a.as_slice();
        for j in 0..n {
            let (done, rest) = ld.split_at_mut(j * n);
            let col = &mut rest[j..n];
            col.copy_from_slice(&ad[j * n + j..(j + 1) * n]);
            for p in 0..j {
                let lp = &done[p * n + j..(p + 1) * n];
                let f = lp[0];
                for (c, v) in col.iter_mut().zip(lp) {
                    *c -= f * v;
                }
            }
            let d = col[0];
            if !(d.is_finite() && d > 0.0) {
                return None;
            }
            let d = d.sqrt();
            for c in col.iter_mut() {
                *c /= d;
            }
            col[0] = d;
        }
    }
    lower_inverse(&l)
}

/// The inverse of a lower-triangular matrix with a non-zero diagonal, by forward
/// substitution on each column of the identity (column-oriented, contiguous); `None` if it
/// is not finite.
fn lower_inverse(l: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = l.nrows();
    let mut inv = DMatrix::zeros(n, n);
    let ld = l.as_slice();
    let id = inv.as_mut_slice();
    for j in 0..n {
        let x = &mut id[j * n..(j + 1) * n];
        x[j] = 1.0;
        for p in j..n {
            let xp = x[p] / ld[p * n + p];
            x[p] = xp;
            for (xi, li) in x[p + 1..].iter_mut().zip(&ld[p * n + p + 1..(p + 1) * n]) {
                *xi -= li * xp;
            }
        }
    }
    inv.iter().all(|v| v.is_finite()).then_some(inv)
}

/// The static deflection `K_s dq = b` in the least-squares, smallest-norm sense, as
/// [`least_squares_psd`] gives it, for `K_s = G^T diag(k) G` with stretch gradients `G`.
///
/// Coordinates that no spring's stretch depends on (zero columns of `G`) span part of the
/// null space of `K_s` exactly; they get no deflection. On the others `K_s` is usually
/// positive definite: then a Cholesky solve gives the same solution, and is used when a
/// bound on the smallest eigenvalue (`1 / |L^-1|_F^2`) shows that the least-squares
/// solution would keep every eigenvalue (the bound exceeds `1e-10` of the trace, a margin
/// of 100 over its cut-off). Otherwise the eigen-decomposition decides.
fn preload_displacement(ks: &DMatrix<f64>, g: &DMatrix<f64>, b: &DVector<f64>) -> DVector<f64> {
    let n = ks.nrows();
    if n == 0 || b.iter().all(|v| *v == 0.0) {
        return DVector::zeros(n);
    }
    let active: Vec<usize> = (0..n)
        .filter(|&j| g.column(j).iter().any(|v| *v != 0.0))
        .collect();
    let m = active.len();
    if m > 0 {
        let kr = DMatrix::from_fn(m, m, |r, c| ks[(active[r], active[c])]);
        if let Some(li) = inverse_cholesky_factor(&kr) {
            let bound = 1.0 / li.norm_squared();
            if bound.is_finite() && bound > 1e-10 * kr.trace() {
                let br = DVector::from_fn(m, |r, _| b[active[r]]);
                let xr = li.tr_mul(&(&li * br));
                let mut x = DVector::zeros(n);
                for (r, &j) in active.iter().enumerate() {
                    x[j] = xr[r];
                }
                return x;
            }
        }
    }
    least_squares_psd(ks, b)
}

/// The interpreter's view of a resolved model: its tape evaluated with given parameters.
pub struct TapeEnergies<'a> {
    /// The model.
    pub model: &'a Model,
    /// Parameter values, SI, in declaration order.
    pub params: Vec<f64>,
}

impl<'a> TapeEnergies<'a> {
    /// With the model's literal parameter values.
    pub fn new(model: &'a Model) -> TapeEnergies<'a> {
        TapeEnergies {
            model,
            params: model.params.iter().map(|p| p.si).collect(),
        }
    }

    fn run<D: DualNum<Primitive = f64>>(&self, roots: &[NodeId], s: &State<'_, D>) -> Vec<D> {
        let need = self.model.tape.needed(roots);
        let vals = eval(&self.model.tape, &need, &self.params, s);
        roots
            .iter()
            .map(|&r| {
                vals[r as usize]
                    .clone()
                    .map_or(D::from(0.0), Val::into_dual)
            })
            .collect()
    }

    /// The model's layout.
    pub fn layout(&self) -> Layout {
        Layout {
            dof: self.model.dof(),
            support_vars: self.model.support_vars(),
            q0: self.model.q0.clone(),
        }
    }
}

impl Energies for TapeEnergies<'_> {
    fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D {
        self.run(&[self.model.kinetic], s).remove(0)
    }

    fn dissipation<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D {
        self.run(&[self.model.dissipation], s).remove(0)
    }

    fn gravity<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> D {
        let none: Vec<D> = Vec::new();
        let s = State {
            q,
            qd: &none,
            u,
            ud: &none,
        };
        self.run(&[self.model.gravity_potential], &s).remove(0)
    }

    fn stretches<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D> {
        let none: Vec<D> = Vec::new();
        let s = State {
            q,
            qd: &none,
            u,
            ud: &none,
        };
        let roots: Vec<NodeId> = self.model.springs.iter().map(|e| e.stretch).collect();
        self.run(&roots, &s)
    }

    fn spring_constants(&self) -> Vec<f64> {
        let roots: Vec<NodeId> = self.model.springs.iter().map(|e| e.constant).collect();
        crate::eval::eval_constants(&self.model.tape, &self.params, &roots)
    }

    fn outputs<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D> {
        let none: Vec<D> = Vec::new();
        let s = State {
            q,
            qd: &none,
            u,
            ud: &none,
        };
        let roots: Vec<NodeId> = self.model.outputs.iter().map(|o| o.node).collect();
        self.run(&roots, &s)
    }
}
