//! The derivatives of a model's matrices with respect to one parameter, exactly: the tape
//! is evaluated with a first-order dual number in the parameter's direction nested inside
//! the second-order dual numbers over the state, so that every Hessian entry carries its
//! derivative. Through the equilibrium: where the model settles, the operating point moves
//! with the parameter, `dq*/dp = -K^-1 d(dV/dq)/dp` (the implicit function theorem on
//! `dV/dq (q*(p), p) = 0`), and the second evaluation seeds the coordinates' inner parts
//! with `dq*/dp`, which adds the matrices' derivatives along q times `dq*/dp`.

use crate::file_energies::{FileEnergies, Part};
use humanvib_core::{Matrices, State};
use nalgebra::allocator::Allocator;
use nalgebra::{Const, DMatrix, DVector, DefaultAllocator, Dim, Dyn, U1};
use num_dual::{Derivative, Dual2Vec, Dual64};

/// A second-order dual over the state (`W` variables) whose parts are dual in one
/// parameter.
type H<W> = Dual2Vec<Dual64, W>;

/// Lifts a parameter-dual number into a constant over the state.
fn lift<W: Dim>(v: Dual64) -> H<W>
where
    DefaultAllocator: Allocator<U1, W> + Allocator<W, W>,
{
    H::from_re(v)
}

/// `values` as variables `offset..` of `w`.
fn seeded<W: Dim>(values: &[Dual64], w: W, offset: usize) -> Vec<H<W>>
where
    DefaultAllocator: Allocator<U1, W> + Allocator<W, W>,
{
    values
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            let mut d = lift(v);
            d.v1 = Derivative::derivative_generic(U1, w, offset + i);
            d
        })
        .collect()
}

/// Gradient and Hessian over `w` variables, each entry dual in the parameter.
fn split<W: Dim>(d: H<W>, w: W) -> (DVector<Dual64>, DMatrix<Dual64>)
where
    DefaultAllocator: Allocator<U1, W> + Allocator<W, W>,
{
    let g = d.v1.unwrap_generic(U1, w);
    let h = d.v2.unwrap_generic(w, w);
    let n = w.value();
    (
        DVector::from_fn(n, |i, _| g[i]),
        DMatrix::from_fn(n, n, |i, j| h[(i, j)]),
    )
}

/// The parameter derivative of the entries of `m`, symmetrized when `symmetric`.
fn eps(m: &DMatrix<Dual64>, symmetric: bool) -> DMatrix<f64> {
    let d = m.map(|x| x.eps);
    if symmetric {
        (&d + d.transpose()) * 0.5
    } else {
        d
    }
}

/// What one evaluation gives.
pub(crate) struct Directional {
    /// The derivatives of all matrices along the direction.
    pub matrices: Matrices,
    /// The derivative of dV/dq (n) along it.
    pub force: DVector<f64>,
    /// K at the point (n x n).
    pub stiffness: DMatrix<f64>,
}

/// The energies' matrices differentiated along parameter `j` with the coordinates moving
/// at `dq` per unit of it, at the operating point `q0`; `potential_only` skips T, D and the
/// outputs (for the first pass, which only needs dV/dq).
pub(crate) fn directional(
    e: &FileEnergies,
    j: usize,
    sizes: (usize, usize),
    q0: &[f64],
    dq: &[f64],
    potential_only: bool,
) -> Directional {
    // Small models' dual numbers on the stack: the interpreter then allocates nothing per
    // node.
    let at = Along {
        e,
        j,
        sizes,
        q0,
        dq,
        potential_only,
    };
    match sizes.0 + sizes.1 {
        1 => at.evaluate(Const::<1>),
        2 => at.evaluate(Const::<2>),
        3 => at.evaluate(Const::<3>),
        4 => at.evaluate(Const::<4>),
        5 => at.evaluate(Const::<5>),
        6 => at.evaluate(Const::<6>),
        w => at.evaluate(Dyn(w)),
    }
}

/// The arguments of [`directional`].
struct Along<'a> {
    e: &'a FileEnergies,
    j: usize,
    sizes: (usize, usize),
    q0: &'a [f64],
    dq: &'a [f64],
    potential_only: bool,
}

impl Along<'_> {
    /// [`directional`] with the state's `n + s` variables as `W`.
    fn evaluate<W: Dim>(&self, w: W) -> Directional
    where
        DefaultAllocator: Allocator<U1, W> + Allocator<W, W>,
    {
        let Along {
            e,
            j,
            sizes: (n, s),
            q0,
            dq,
            potential_only,
        } = *self;
        let params: Vec<H<W>> = e
            .params()
            .iter()
            .enumerate()
            .map(|(i, &v)| lift(Dual64::new(v, if i == j { 1.0 } else { 0.0 })))
            .collect();
        let mut x: Vec<Dual64> = q0
            .iter()
            .zip(dq)
            .map(|(&q, &d)| Dual64::new(q, d))
            .collect();
        x.extend(std::iter::repeat_n(Dual64::from(0.0), s));
        let pos = seeded(&x, w, 0);
        let (qv, uv) = pos.split_at(n);
        let none: Vec<H<W>> = Vec::new();
        let at = State {
            q: qv,
            qd: &none,
            u: uv,
            ud: &none,
        };
        let gravity = e.all_dual(Part::Gravity, &params, &at).remove(0);
        let stretches = e.all_dual(Part::Stretches, &params, &at);
        let empty = State {
            q: &none,
            qd: &none,
            u: &none,
            ud: &none,
        };
        let k = e.all_dual(Part::Constants, &params, &empty);
        let mut v = gravity;
        for (ki, si) in k.into_iter().zip(stretches) {
            v += ki * si.clone() * si * 0.5;
        }
        let (gv, hv) = split(v, w);
        let force = gv.rows(0, n).map(|x| x.eps);
        let stiffness = hv.view((0, 0), (n, n)).map(|x| x.re);
        let kd = eps(&hv, true);
        let (mut ht, mut hd) = (DMatrix::zeros(n + s, n + s), DMatrix::zeros(n + s, n + s));
        let outputs = if potential_only {
            Vec::new()
        } else {
            let q: Vec<H<W>> = x[..n].iter().map(|&v| lift(v)).collect();
            let u: Vec<H<W>> = x[n..].iter().map(|&v| lift(v)).collect();
            let rates = seeded(&vec![Dual64::from(0.0); n + s], w, 0);
            let st = State {
                q: &q,
                qd: &rates[..n],
                u: &u,
                ud: &rates[n..],
            };
            ht = eps(
                &split(e.all_dual(Part::Kinetic, &params, &st).remove(0), w).1,
                true,
            );
            hd = eps(
                &split(e.all_dual(Part::Dissipation, &params, &st).remove(0), w).1,
                true,
            );
            e.all_dual(Part::Outputs, &params, &at)
        };
        let o = outputs.len();
        let mut output_coordinates = DMatrix::zeros(o, n);
        let mut output_supports = DMatrix::zeros(o, s);
        for (i, y) in outputs.into_iter().enumerate() {
            let g = split(y, w).0;
            for c in 0..n {
                output_coordinates[(i, c)] = g[c].eps;
            }
            for c in 0..s {
                output_supports[(i, c)] = g[n + c].eps;
            }
        }
        Directional {
            matrices: Matrices::from_hessians(
                [&ht, &kd, &hd],
                n,
                s,
                output_coordinates,
                output_supports,
            ),
            force,
            stiffness,
        }
    }
}
