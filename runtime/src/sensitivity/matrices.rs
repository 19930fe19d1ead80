//! The derivatives of a model's matrices with respect to parameters, exactly: the tape is
//! evaluated with first-order dual numbers in up to [`CHUNK`] parameters' directions at
//! once nested inside the second-order dual numbers over the state, so that every Hessian
//! entry carries its derivative along each. Through the equilibrium: where the model
//! settles, the operating point moves with a parameter, `dq*/dp = -K^-1 d(dV/dq)/dp` (the
//! implicit function theorem on `dV/dq (q*(p), p) = 0`), and the second evaluation seeds
//! the coordinates' inner parts with `dq*/dp`, which adds the matrices' derivatives along q
//! times `dq*/dp`.

use crate::file_energies::{FileEnergies, Part};
use humanvib_core::{Matrices, State};
use nalgebra::allocator::Allocator;
use nalgebra::{Const, DMatrix, DVector, DefaultAllocator, Dim, Dyn, SVector, U1};
use num_dual::{Derivative, Dual2Vec, DualSVec64};

/// The parameter directions one evaluation carries: as many parameters' derivatives for
/// about the cost of two of the one-direction passes.
pub(crate) const CHUNK: usize = 4;

/// A number with its derivatives along the chunk's directions.
pub(crate) type P = DualSVec64<CHUNK>;

/// A second-order dual over the state (`W` variables) whose parts are dual in the chunk's
/// parameters.
type H<W> = Dual2Vec<P, W>;

/// `re` with the derivatives `eps` along the directions.
pub(crate) fn along(re: f64, eps: [f64; CHUNK]) -> P {
    let eps = if eps == [0.0; CHUNK] {
        Derivative::none()
    } else {
        Derivative::some(SVector::from(eps))
    };
    P::new(re, eps)
}

/// The parameters, each moving along the directions `directions` names it in (a
/// parameter named twice along each), and the `q0.len()` coordinates, moving at `dq[k]`
/// along direction `k`.
pub(crate) fn seeds(
    params: &[f64],
    directions: &[usize],
    q0: &[f64],
    dq: &[DVector<f64>],
) -> (Vec<P>, Vec<P>) {
    let params = params
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            let mut eps = [0.0; CHUNK];
            for (k, &j) in directions.iter().enumerate() {
                if j == i {
                    eps[k] = 1.0;
                }
            }
            along(v, eps)
        })
        .collect();
    let q = (0..q0.len())
        .map(|i| {
            let mut eps = [0.0; CHUNK];
            for (k, d) in dq.iter().enumerate() {
                eps[k] = d[i];
            }
            along(q0[i], eps)
        })
        .collect();
    (params, q)
}

/// The derivative of `x` along direction `k`.
pub(crate) fn lane(x: &P, k: usize) -> f64 {
    x.eps.0.as_ref().map_or(0.0, |d| d[k])
}

/// Lifts a parameter-dual number into a constant over the state.
fn lift<W: Dim>(v: P) -> H<W>
where
    DefaultAllocator: Allocator<U1, W> + Allocator<W, W>,
{
    H::from_re(v)
}

/// `values` as variables `offset..` of `w`.
fn seeded<W: Dim>(values: &[P], w: W, offset: usize) -> Vec<H<W>>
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

/// Gradient and Hessian over `w` variables, each entry dual in the parameters.
fn split<W: Dim>(d: H<W>, w: W) -> (DVector<P>, DMatrix<P>)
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

/// The derivative along direction `k` of the entries of `m`, symmetrized.
fn symmetric_lane(m: &DMatrix<P>, k: usize) -> DMatrix<f64> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |r, c| {
        0.5 * (lane(&m[(r, c)], k) + lane(&m[(c, r)], k))
    })
}

/// What a pass gives besides the forces and the stiffness.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Form {
    /// Nothing more: the first pass, which only needs dV/dq.
    Potential,
    /// The derivatives of all matrices.
    Matrices,
    /// The derivatives of the sensitivity code's entries (see [`super::code::entries`]):
    /// a fit's form, for models with code only.
    Entries,
}

/// What one evaluation gives, per direction.
pub(crate) struct Directional {
    /// The derivatives of all matrices along each direction ([`Form::Matrices`] only).
    pub matrices: Vec<Matrices>,
    /// The derivatives of the code's entries, one direction after the other
    /// ([`Form::Entries`] only).
    pub entries: Vec<f64>,
    /// The derivative of dV/dq (n) along each direction.
    pub force: Vec<DVector<f64>>,
    /// K at the point (n x n).
    pub stiffness: DMatrix<f64>,
}

/// [`directional`](super::directional) with second-order dual numbers over the state nested around the
/// parameters' (for models without sensitivity code, and the second method its tests
/// compare with).
pub(crate) fn nested(
    e: &FileEnergies,
    params: &[usize],
    sizes: (usize, usize),
    q0: &[f64],
    dq: &[DVector<f64>],
    potential_only: bool,
) -> Directional {
    // Small models' dual numbers on the stack: the interpreter then allocates nothing per
    // node.
    let at = Along {
        e,
        params,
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

/// The arguments of [`directional`](super::directional).
struct Along<'a> {
    e: &'a FileEnergies,
    params: &'a [usize],
    sizes: (usize, usize),
    q0: &'a [f64],
    dq: &'a [DVector<f64>],
    potential_only: bool,
}

impl Along<'_> {
    /// [`directional`](super::directional) with the state's `n + s` variables as `W`.
    fn evaluate<W: Dim>(&self, w: W) -> Directional
    where
        DefaultAllocator: Allocator<U1, W> + Allocator<W, W>,
    {
        let Along {
            e,
            params: directions,
            sizes: (n, s),
            q0,
            dq,
            potential_only,
        } = *self;
        let lanes = directions.len();
        let (params, mut x) = seeds(e.params(), directions, q0, dq);
        let params: Vec<H<W>> = params.into_iter().map(lift).collect();
        x.extend(std::iter::repeat_n(P::from(0.0), s));
        let pos = seeded(&x, w, 0);
        let (qv, uv) = pos.split_at(n);
        let none: Vec<H<W>> = Vec::new();
        let at = State {
            q: qv,
            qd: &none,
            u: uv,
            ud: &none,
        };
        // The springs' constants depend on no state: evaluated with the positions.
        let mut parts = vec![Part::Gravity, Part::Stretches, Part::Constants];
        if !potential_only {
            parts.push(Part::Outputs);
        }
        let mut evaluated = e.all_dual(&parts, &params, &at).into_iter();
        let mut next = || evaluated.next().expect("one result per part");
        let (gravity, stretches, k) = (next().remove(0), next(), next());
        let outputs = if potential_only { Vec::new() } else { next() };
        let mut v = gravity;
        for (ki, si) in k.into_iter().zip(stretches) {
            v += ki * si.clone() * si * 0.5;
        }
        let (gv, hv) = split(v, w);
        let force = (0..lanes)
            .map(|k| DVector::from_fn(n, |i, _| lane(&gv[i], k)))
            .collect();
        let stiffness = hv.view((0, 0), (n, n)).map(|x| x.re);
        // The potential-only pass needs K and dV/dq alone.
        let matrices = if potential_only {
            Vec::new()
        } else {
            let q: Vec<H<W>> = x[..n].iter().map(|&v| lift(v)).collect();
            let u: Vec<H<W>> = x[n..].iter().map(|&v| lift(v)).collect();
            let rates = seeded(&vec![P::from(0.0); n + s], w, 0);
            let st = State {
                q: &q,
                qd: &rates[..n],
                u: &u,
                ud: &rates[n..],
            };
            let td: Vec<DMatrix<P>> = e
                .all_dual(&[Part::Kinetic, Part::Dissipation], &params, &st)
                .into_iter()
                .map(|mut r| split(r.remove(0), w).1)
                .collect();
            let outputs: Vec<DVector<P>> = outputs.into_iter().map(|y| split(y, w).0).collect();
            (0..lanes)
                .map(|k| {
                    let o = outputs.len();
                    let output_coordinates = DMatrix::from_fn(o, n, |i, c| lane(&outputs[i][c], k));
                    let output_supports =
                        DMatrix::from_fn(o, s, |i, c| lane(&outputs[i][n + c], k));
                    Matrices::from_hessians(
                        [
                            &symmetric_lane(&td[0], k),
                            &symmetric_lane(&hv, k),
                            &symmetric_lane(&td[1], k),
                        ],
                        n,
                        s,
                        output_coordinates,
                        output_supports,
                    )
                })
                .collect()
        };
        Directional {
            matrices,
            entries: Vec::new(),
            force,
            stiffness,
        }
    }
}
