//! Second-order dual numbers over a set of variables: seeded for a Hessian, and read back
//! as value, gradient and Hessian. The linearization, the equilibrium and the equations of
//! motion all evaluate a model's energies this way.

use nalgebra::{DMatrix, DVector, Dyn, U1};
use num_dual::{Derivative, Dual2DVec64};

/// Dual-number variables seeded for a Hessian with respect to all of `x`.
pub(crate) fn seed(x: &[f64]) -> Vec<Dual2DVec64> {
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
pub(crate) fn parts(d: Dual2DVec64, n: usize) -> (f64, DVector<f64>, DMatrix<f64>) {
    (
        d.re,
        d.v1.unwrap_generic(U1, Dyn(n)).transpose(),
        d.v2.unwrap_generic(Dyn(n), Dyn(n)),
    )
}

/// Value, gradient and, unless it is zero, Hessian of a seeded result: num-dual stores no
/// second derivative for what is linear in the variables (a lumped model's stretches), and
/// a dense zero over w variables is w^2 numbers that a large model has no room for.
pub type Sparse = (f64, DVector<f64>, Option<DMatrix<f64>>);

/// [`parts`], with the Hessian left out where num-dual holds none.
pub(crate) fn parts_lazy(d: Dual2DVec64, n: usize) -> Sparse {
    let hessian =
        d.v2.0
            .is_some()
            .then(|| d.v2.unwrap_generic(Dyn(n), Dyn(n)));
    (d.re, d.v1.unwrap_generic(U1, Dyn(n)).transpose(), hessian)
}

/// Constants: dual numbers with no derivative.
pub(crate) fn consts(v: &[f64]) -> Vec<Dual2DVec64> {
    v.iter().map(|&x| Dual2DVec64::from_re(x)).collect()
}
