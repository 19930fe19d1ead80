//! Derivatives of frequency responses through their linear solve.

use super::{Linearized, SensitivityError};
use crate::Matrices;
use crate::response::{Excitation, ItemKind, Quantity, ResponseError, phase_degrees};
use nalgebra::allocator::Allocator;
use nalgebra::{
    Complex, Const, DMatrix, DVector, DefaultAllocator, Dim, DimMin, Dyn, OMatrix, OVector, U1,
};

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
        let mut d = DMatrix::zeros(self.derivatives.nrows(), self.derivatives.ncols());
        for (i, v) in self.values.iter().enumerate() {
            let u = v.conj() / v.norm();
            for j in 0..d.ncols() {
                d[(i, j)] = (u * self.derivatives[(i, j)]).re;
            }
        }
        d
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

/// What a response is made of, independent of the frequency, for one set of matrices (the
/// system's or their derivatives along a parameter): `Z(ω) = K - ω² M + iω C`, the forcing
/// `R = -(ke + iω ce - ω² me)`, and the value `v = l(ω)·Q + h(ω)`.
struct Parts<'a> {
    m: &'a Matrices,
    /// `Ku e`, `Cu e`, `Mu e`.
    ke: DVector<f64>,
    ce: DVector<f64>,
    me: DVector<f64>,
    /// The output row `Yq` (transmissibility), or `None` for the supports' force, whose
    /// `l` is the forcing's negative.
    row: Option<DVector<f64>>,
    /// `h = h0 + iω h1 - ω² h2`.
    h: [f64; 3],
}

impl<'a> Parts<'a> {
    fn new(m: &'a Matrices, target: &Target, e: &DVector<f64>) -> Parts<'a> {
        let (row, h) = match target {
            Target::Output(o) => (
                Some(m.output_coordinates.row(*o).transpose()),
                [m.output_supports.row(*o).dot(&e.transpose()), 0.0, 0.0],
            ),
            Target::Support => {
                let quad = |k: &nalgebra::DMatrix<f64>| e.dot(&(k * e));
                (
                    None,
                    [
                        quad(&m.support_stiffness_uu),
                        quad(&m.support_damping_uu),
                        quad(&m.support_mass_uu),
                    ],
                )
            }
        };
        Parts {
            m,
            ke: &m.support_stiffness * e,
            ce: &m.support_damping * e,
            me: &m.support_mass * e,
            row,
            h,
        }
    }

    /// The forcing's entry `ke + iω ce - ω² me` at `i` (`R = -` this).
    fn forcing(&self, i: usize, omega: f64) -> C {
        C::new(self.ke[i] - omega * omega * self.me[i], omega * self.ce[i])
    }

    /// `Z` at `omega`, into `z`.
    fn z_into<D: Dim>(&self, omega: f64, z: &mut OMatrix<C, D, D>)
    where
        DefaultAllocator: Allocator<D, D>,
    {
        let m = self.m;
        for c in 0..z.ncols() {
            for r in 0..z.nrows() {
                z[(r, c)] = C::new(
                    m.stiffness[(r, c)] - omega * omega * m.mass[(r, c)],
                    omega * m.damping[(r, c)],
                );
            }
        }
    }

    /// `l·Q + h` at `omega`, `Q` given by its entries and `forcing` this set's forcing at
    /// `omega` (the supports' force reads it).
    fn value_with<'c>(
        &self,
        q: impl Iterator<Item = C>,
        forcing: impl Iterator<Item = &'c C>,
        omega: f64,
    ) -> C {
        let mut v = C::new(self.h[0] - omega * omega * self.h[2], omega * self.h[1]);
        match &self.row {
            Some(row) => {
                for (qi, r) in q.zip(row.iter()) {
                    v += qi * r;
                }
            }
            None => {
                for (qi, f) in q.zip(forcing) {
                    v += qi * f;
                }
            }
        }
        v
    }
}

/// The response and its derivatives over the frequencies.
struct Sweep<'a, 'b> {
    base: &'a Parts<'b>,
    along: &'a [Parts<'b>],
    /// `None` for a transmissibility, `Some(true)` for an apparent mass (the force over
    /// `-ω²`), `Some(false)` for an impedance (over `iω`).
    per: Option<bool>,
}

impl Sweep<'_, '_> {
    /// At every frequency, with `n` (the system's size) as `D`.
    fn run<D: DimMin<D, Output = D>>(
        &self,
        n: D,
        frequencies_hz: &[f64],
    ) -> Result<(Vec<C>, DMatrix<C>), SensitivityError>
    where
        DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<D, Dyn>,
    {
        let (base, p) = (self.base, self.along.len());
        let mut values = Vec::with_capacity(frequencies_hz.len());
        let mut derivatives = DMatrix::zeros(frequencies_hz.len(), p);
        let mut z = OMatrix::<C, D, D>::zeros_generic(n, n);
        let mut q = OVector::<C, D>::zeros_generic(n, U1);
        let mut dq = OMatrix::<C, D, Dyn>::zeros_generic(n, Dyn(p));
        // The forcing and its derivatives at the frequency, each computed once.
        let mut forcing = OVector::<C, D>::zeros_generic(n, U1);
        let mut d_forcing = OMatrix::<C, D, Dyn>::zeros_generic(n, Dyn(p));
        let n = n.value();
        for (i, &f) in frequencies_hz.iter().enumerate() {
            if !(f > 0.0 && f.is_finite()) {
                return Err(ResponseError::InvalidGrid {
                    reason: format!("frequency {f} Hz is not positive"),
                }
                .into());
            }
            let omega = std::f64::consts::TAU * f;
            let scale = match self.per {
                None => C::new(1.0, 0.0),
                Some(true) => C::new(-omega * omega, 0.0),
                Some(false) => C::new(0.0, omega),
            };
            let singular = || ResponseError::Singular { frequency_hz: f };
            base.z_into(omega, &mut z);
            let lu = z.clone().lu();
            for k in 0..n {
                forcing[k] = base.forcing(k, omega);
                q[k] = -forcing[k];
            }
            if !lu.solve_mut(&mut q) {
                return Err(singular().into());
            }
            let v = base.value_with(q.iter().copied(), forcing.iter(), omega) / scale;
            if !(v.re.is_finite() && v.im.is_finite()) {
                return Err(singular().into());
            }
            values.push(v);
            // dQ = Z^-1 (dR - dZ Q), dR = -(dke + iω dce - ω² dme), all parameters at once.
            for (j, d) in self.along.iter().enumerate() {
                let dm = d.m;
                for r in 0..n {
                    d_forcing[(r, j)] = d.forcing(r, omega);
                    let mut x = -d_forcing[(r, j)];
                    for c in 0..n {
                        let dz = C::new(
                            dm.stiffness[(r, c)] - omega * omega * dm.mass[(r, c)],
                            omega * dm.damping[(r, c)],
                        );
                        x -= dz * q[c];
                    }
                    dq[(r, j)] = x;
                }
            }
            if p > 0 && !lu.solve_mut(&mut dq) {
                return Err(singular().into());
            }
            // dv = dl·Q + l·dQ + dh: `d.value(q)` is dl·Q + dh, `base.value(dq)` is l·dQ + h.
            let h = C::new(base.h[0] - omega * omega * base.h[2], omega * base.h[1]);
            for (j, d) in self.along.iter().enumerate() {
                let dv = d.value_with(q.iter().copied(), d_forcing.column(j).iter(), omega)
                    + base.value_with(dq.column(j).iter().copied(), forcing.iter(), omega)
                    - h;
                derivatives[(i, j)] = dv / scale;
            }
        }
        Ok((values, derivatives))
    }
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
    let e = input.vector(s)?;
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
    let e = DVector::from_column_slice(e.as_slice());
    let base = Parts::new(&s.matrices, &target, &e);
    let along: Vec<Parts<'_>> = lin
        .derivatives
        .iter()
        .map(|d| Parts::new(d, &target, &e))
        .collect();
    let n = s.dof();
    // Small systems on the stack: a Z and its LU per frequency allocate nothing.
    let sweep = Sweep {
        base: &base,
        along: &along,
        per,
    };
    let (values, derivatives) = match n {
        1 => sweep.run(Const::<1>, frequencies_hz),
        2 => sweep.run(Const::<2>, frequencies_hz),
        3 => sweep.run(Const::<3>, frequencies_hz),
        4 => sweep.run(Const::<4>, frequencies_hz),
        5 => sweep.run(Const::<5>, frequencies_hz),
        6 => sweep.run(Const::<6>, frequencies_hz),
        _ => sweep.run(Dyn(n), frequencies_hz),
    }?;
    Ok(ResponseSensitivity {
        frequency_hz: frequencies_hz.to_vec(),
        values,
        derivatives,
    })
}
