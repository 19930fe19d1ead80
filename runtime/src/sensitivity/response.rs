//! Derivatives of frequency responses through their linear solve.

use super::{Linearized, SensitivityError};
use crate::Matrices;
use crate::response::{Excitation, ItemKind, Quantity, ResponseError, phase_degrees};
use nalgebra::{Complex, DMatrix};

type C = Complex<f64>;

/// A frequency response and its derivatives.
#[derive(Clone, Debug)]
pub struct ResponseSensitivity {
    /// The frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// The complex values, one per frequency, in the quantity's SI unit.
    pub values: Vec<C>,
    /// `dv / dp_j`: one row per frequency, one column per parameter.
    pub derivatives: DMatrix<C>,
}

impl ResponseSensitivity {
    /// The moduli `|v|`.
    pub fn modulus(&self) -> Vec<f64> {
        self.values.iter().map(|v| v.norm()).collect()
    }

    /// The phases, degrees, in `(-180, 180]`.
    pub fn phase_deg(&self) -> Vec<f64> {
        self.values.iter().map(|&v| phase_degrees(v)).collect()
    }

    /// `d|v| / dp_j` (one row per frequency, one column per parameter).
    pub fn modulus_derivatives(&self) -> DMatrix<f64> {
        DMatrix::from_fn(
            self.derivatives.nrows(),
            self.derivatives.ncols(),
            |i, j| {
                let v = self.values[i];
                (v.conj() * self.derivatives[(i, j)]).re / v.norm()
            },
        )
    }

    /// `d arg v / dp_j` in degrees per SI unit of the parameter.
    pub fn phase_derivatives_deg(&self) -> DMatrix<f64> {
        DMatrix::from_fn(
            self.derivatives.nrows(),
            self.derivatives.ncols(),
            |i, j| (self.derivatives[(i, j)] / self.values[i]).im.to_degrees(),
        )
    }
}

/// `a + iω b - ω² c` of three matrices (or vectors, or numbers through 1 x 1).
fn poly(a: &DMatrix<f64>, b: &DMatrix<f64>, c: &DMatrix<f64>, omega: f64) -> DMatrix<C> {
    DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| {
        C::new(a[(i, j)] - omega * omega * c[(i, j)], omega * b[(i, j)])
    })
}

/// What a response is made of at one frequency: `Z Q = R`, `v = (l·Q + h) / scale`.
struct Parts {
    z: DMatrix<C>,
    r: DMatrix<C>,
    l: DMatrix<C>,
    h: C,
}

/// The parts of `quantity` from matrices `m` (the system's or their derivatives), with the
/// model's damping, at `omega`; `e` the influence vector (2s x 1).
fn parts(m: &Matrices, quantity: &Target, e: &DMatrix<f64>, omega: f64) -> Parts {
    let z = poly(&m.stiffness, &m.damping, &m.mass, omega);
    let ke = &m.support_stiffness * e;
    let ce = &m.support_damping * e;
    let me = &m.support_mass * e;
    let forcing = poly(&ke, &ce, &me, omega);
    let r = -&forcing;
    let (l, h) = match quantity {
        Target::Output(o) => {
            let row = m.output_coordinates.rows(*o, 1).into_owned();
            let zero = DMatrix::zeros(1, row.ncols());
            let hy = (m.output_supports.row(*o) * e)[(0, 0)];
            (poly(&row, &zero, &zero, omega), C::new(hy, 0.0))
        }
        Target::Support => {
            let quad = |k: &DMatrix<f64>| (e.transpose() * k * e)[(0, 0)];
            let h = C::new(
                quad(&m.support_stiffness_uu) - omega * omega * quad(&m.support_mass_uu),
                omega * quad(&m.support_damping_uu),
            );
            (forcing.transpose(), h)
        }
    };
    Parts { z, r, l, h }
}

/// What the response reads: an output (transmissibility) or the supports' force.
enum Target {
    Output(usize),
    Support,
}

/// The response `quantity` (transmissibility, apparent mass or impedance) under the support
/// motion `input`, with the model's own damping, at `frequencies_hz`, and its derivatives
/// with respect to `lin`'s parameters.
///
/// Errors: an unknown support or output, a quantity that needs an applied force, a
/// frequency that is not positive or where the system is singular.
pub fn response(
    lin: &Linearized,
    input: &Excitation,
    quantity: &Quantity,
    frequencies_hz: &[f64],
) -> Result<ResponseSensitivity, SensitivityError> {
    let s = &lin.system;
    let e = DMatrix::from_column_slice(s.info.support_vars(), 1, &input.vector(s)?);
    let (target, per) = match quantity {
        Quantity::Transmissibility { output } => (
            Target::Output(output.resolve(ItemKind::Output, s.info.outputs)?),
            None,
        ),
        Quantity::ApparentMass => (Target::Support, Some(true)),
        Quantity::Impedance => (Target::Support, Some(false)),
        other => {
            return Err(ResponseError::QuantityInput {
                quantity: other.name(),
                needs: "an applied force (Input::Force)",
            }
            .into());
        }
    };
    let p = lin.params.len();
    let mut values = Vec::with_capacity(frequencies_hz.len());
    let mut derivatives = DMatrix::zeros(frequencies_hz.len(), p);
    for (i, &f) in frequencies_hz.iter().enumerate() {
        if !(f > 0.0 && f.is_finite()) {
            return Err(ResponseError::InvalidGrid {
                reason: format!("frequency {f} Hz is not positive"),
            }
            .into());
        }
        let omega = std::f64::consts::TAU * f;
        let scale = match per {
            None => C::new(1.0, 0.0),
            Some(true) => C::new(-omega * omega, 0.0),
            Some(false) => C::new(0.0, omega),
        };
        let base = parts(&s.matrices, &target, &e, omega);
        let lu = base.z.clone().lu();
        let singular = || ResponseError::Singular { frequency_hz: f };
        let q = lu.solve(&base.r).ok_or_else(singular)?;
        let v = ((&base.l * &q)[(0, 0)] + base.h) / scale;
        if !(v.re.is_finite() && v.im.is_finite()) {
            return Err(singular().into());
        }
        values.push(v);
        for (j, d) in lin.derivatives.iter().enumerate() {
            let dp = parts(d, &target, &e, omega);
            let dq = lu.solve(&(&dp.r - &dp.z * &q)).ok_or_else(singular)?;
            let dv = (&dp.l * &q)[(0, 0)] + (&base.l * &dq)[(0, 0)] + dp.h;
            derivatives[(i, j)] = dv / scale;
        }
    }
    Ok(ResponseSensitivity {
        frequency_hz: frequencies_hz.to_vec(),
        values,
        derivatives,
    })
}
