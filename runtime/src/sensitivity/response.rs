//! Derivatives of frequency responses through their linear solve.

use super::code::{self, Entry, entry_count};
use super::{Linearized, SensitivityError};
use crate::Matrices;
use crate::response::{Excitation, ItemKind, Quantity, ResponseError, phase_degrees};
use humanvib_engine::sensitivity_code::SensitivityCode;
use nalgebra::allocator::Allocator;
use nalgebra::{Complex, Const, DMatrix, DVector, DefaultAllocator, Dim, Dyn, OMatrix, U1, U2};
use std::f64::consts::TAU;

type C = Complex<f64>;

/// A frequency response and its derivatives.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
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
        self.polar_derivatives(|(d_modulus, _)| d_modulus)
    }

    /// `d arg v / dp_j` in degrees per SI unit of the parameter.
    pub fn phase_derivatives_deg(&self) -> DMatrix<f64> {
        self.polar_derivatives(|(_, d_phase)| d_phase.to_degrees())
    }

    fn polar_derivatives(&self, part: impl Fn((f64, f64)) -> f64) -> DMatrix<f64> {
        DMatrix::from_fn(
            self.derivatives.nrows(),
            self.derivatives.ncols(),
            |i, j| {
                let v = self.values[i];
                part(polar(v, v.norm(), self.derivatives[(i, j)]))
            },
        )
    }
}

/// The derivatives of the modulus and of the phase (radians) of `v`, whose modulus is
/// `modulus`, from the derivative `dv`: with `w = v̄ dv`, `d|v| = Re w / |v|` and
/// `d arg v = Im(dv / v) = Im w / |v|²`.
fn polar(v: C, modulus: f64, dv: C) -> (f64, f64) {
    let w = v.conj() * dv;
    (w.re / modulus, w.im / (modulus * modulus))
}

/// What a response is made of, independent of the frequency: `Z(ω) = K - ω² M + iω C`,
/// the forcing `F = ke + iω ce - ω² me` (`Z Q = -F`), and the value `v = l(ω)·Q + h(ω)`.
struct Parts<'a> {
    m: &'a Matrices,
    /// `Ku e`, `Cu e`, `Mu e`.
    ke: DVector<f64>,
    ce: DVector<f64>,
    me: DVector<f64>,
    /// The output row `Yq` (transmissibility), or `None` for the supports' force, whose
    /// `l` is the forcing `F`.
    row: Option<DVector<f64>>,
    /// `h = h0 + iω h1 - ω² h2`.
    h: [f64; 3],
}

impl<'a> Parts<'a> {
    fn new(m: &'a Matrices, target: &Target, e: &DVector<f64>) -> Parts<'a> {
        let times = |x: &DMatrix<f64>| DVector::from_fn(x.nrows(), |r, _| row_dot(x, r, e));
        Parts {
            m,
            ke: times(&m.support_stiffness),
            ce: times(&m.support_damping),
            me: times(&m.support_mass),
            row: match target {
                Target::Output(o) => Some(m.output_coordinates.row(*o).transpose()),
                Target::Support => None,
            },
            h: h_of(m, target, e),
        }
    }

    /// Whether `Z` is symmetric at every frequency (M, K and C are), so that `Zᵀ a = l` is
    /// solved with `Z`'s own factors.
    fn symmetric(&self) -> bool {
        let m = self.m;
        let n = m.stiffness.nrows();
        [&m.stiffness, &m.mass, &m.damping]
            .iter()
            .all(|x| (0..n).all(|c| (c + 1..n).all(|r| x[(r, c)] == x[(c, r)])))
    }
}

/// `h = h0 + iω h1 - ω² h2` at `omega`.
fn h_at(h: &[f64; 3], omega: f64) -> C {
    C::new(h[0] - omega * omega * h[2], omega * h[1])
}

/// Row `r` of `x e`, without the product vector.
fn row_dot(x: &DMatrix<f64>, r: usize, e: &DVector<f64>) -> f64 {
    x.row(r).iter().zip(e.iter()).map(|(a, b)| a * b).sum()
}

/// `h`'s coefficients `[h0, h1, h2]` of `m` for `target` under the support motion `e`.
fn h_of(m: &Matrices, target: &Target, e: &DVector<f64>) -> [f64; 3] {
    match target {
        Target::Output(o) => [row_dot(&m.output_supports, *o, e), 0.0, 0.0],
        Target::Support => {
            // `eᵀ k e` without a product vector.
            let quad = |k: &DMatrix<f64>| -> f64 {
                k.column_iter()
                    .zip(e.iter())
                    .map(|(c, x)| x * c.dot(e))
                    .sum()
            };
            [
                quad(&m.support_stiffness_uu),
                quad(&m.support_damping_uu),
                quad(&m.support_mass_uu),
            ]
        }
    }
}

/// One parameter's derivatives of a response's [`Parts`], as their nonzero entries: a
/// spring or a damper touches a few entries of one matrix.
#[derive(Default)]
struct Along {
    /// `(r, c, dK, dM, dC)` where any is not zero.
    z: Vec<(usize, usize, f64, f64, f64)>,
    /// `(r, dke, dce, dme)` where any is not zero.
    forcing: Vec<(usize, f64, f64, f64)>,
    /// `(r, dYq)` where it is not zero (none for the supports' force).
    row: Vec<(usize, f64)>,
    /// `dh`.
    h: [f64; 3],
}

impl Along {
    /// Refilled from the derivatives `m` of the matrices (read directly: no [`Parts`] of
    /// its own), its lists' storage kept.
    fn fill(&mut self, m: &Matrices, target: &Target, e: &DVector<f64>) {
        let n = m.stiffness.nrows();
        self.z.clear();
        for c in 0..n {
            for r in 0..n {
                let e = (m.stiffness[(r, c)], m.mass[(r, c)], m.damping[(r, c)]);
                if e != (0.0, 0.0, 0.0) {
                    self.z.push((r, c, e.0, e.1, e.2));
                }
            }
        }
        self.forcing.clear();
        let (sk, sc, sm) = (&m.support_stiffness, &m.support_damping, &m.support_mass);
        self.forcing.extend(
            (0..n)
                .map(|r| (r, row_dot(sk, r, e), row_dot(sc, r, e), row_dot(sm, r, e)))
                .filter(|&(_, k, c, m)| (k, c, m) != (0.0, 0.0, 0.0)),
        );
        self.row.clear();
        if let Target::Output(o) = target {
            self.row.extend(
                m.output_coordinates
                    .row(*o)
                    .iter()
                    .enumerate()
                    .filter(|(_, x)| **x != 0.0)
                    .map(|(r, &x)| (r, x)),
            );
        }
        self.h = h_of(m, target, e);
    }

    /// Refilled from one parameter's derivatives of the code's entries `d` (see
    /// [`code::entries`]) over `n` coordinates: the same lists as [`Along::fill`] reads
    /// from the matrices, each entry where it falls (a coordinate's, a coordinate's and a
    /// support's, two supports').
    fn fill_entries(
        &mut self,
        c: &SensitivityCode,
        d: Entry,
        n: usize,
        target: &Target,
        e: &DVector<f64>,
    ) {
        self.z.clear();
        self.row.clear();
        self.forcing.clear();
        self.forcing.extend((0..n).map(|r| (r, 0.0, 0.0, 0.0)));
        self.h = [0.0; 3];
        let support = matches!(target, Target::Support);
        let lists = [
            &c.potential_hessian,
            &c.kinetic_hessian,
            &c.dissipation_hessian,
        ];
        for (which, (list, values)) in lists.into_iter().zip(d.hessians).enumerate() {
            for (&(i, j, _), &x) in list.iter().zip(values) {
                if x == 0.0 {
                    continue;
                }
                let (i, j) = (i.min(j), i.max(j));
                // `(dK, dM, dC)`, the one of this list.
                let mut t = [0.0; 3];
                t[which] = x;
                let [k, m, cc] = t;
                if j < n {
                    self.z.push((i, j, k, m, cc));
                    if i != j {
                        self.z.push((j, i, k, m, cc));
                    }
                } else if i < n {
                    // The forcing's `(dke, dce, dme)`.
                    let (f, u) = (&mut self.forcing[i], e[j - n]);
                    (f.1, f.2, f.3) = (f.1 + k * u, f.2 + cc * u, f.3 + m * u);
                } else if support {
                    // `h`'s `[K, C, M]` parts, both halves of an entry off the diagonal.
                    let pair = if i == j { 1.0 } else { 2.0 } * e[i - n] * e[j - n];
                    (self.h[0], self.h[1], self.h[2]) = (
                        self.h[0] + pair * k,
                        self.h[1] + pair * cc,
                        self.h[2] + pair * m,
                    );
                }
            }
        }
        self.forcing
            .retain(|&(_, k, c, m)| (k, c, m) != (0.0, 0.0, 0.0));
        // One term per entry of Z: a parameter in both K and C (stiffness-proportional
        // damping) makes one pass over the frequencies there, not two.
        self.z.sort_unstable_by_key(|t| (t.1, t.0));
        self.z.dedup_by(|later, kept| {
            let same = (later.0, later.1) == (kept.0, kept.1);
            if same {
                (kept.2, kept.3, kept.4) = (kept.2 + later.2, kept.3 + later.3, kept.4 + later.4);
            }
            same
        });
        if let Target::Output(o) = target {
            let start: usize = c.outputs[..*o].iter().map(Vec::len).sum();
            for (&(i, _), &x) in c.outputs[*o].iter().zip(&d.outputs[start..]) {
                if i < n {
                    if x != 0.0 {
                        self.row.push((i, x));
                    }
                } else {
                    self.h[0] += x * e[i - n];
                }
            }
        }
    }

    /// Adds `dv - dh` (before the quantity's scale) at every frequency to `out`, from the
    /// solutions `q` of `Z Q = -F` and the adjoints `a` of `Zᵀ a = l` (each a coordinate's
    /// values over the frequencies): `dv = dl·Q - aᵀ (dF + dZ Q) + dh`, where the
    /// supports' force has `dl = dF`. Term by term over the frequencies, so that each
    /// inner loop is the same few operations on contiguous values. `a` is `None` for
    /// `a = -q` (the supports' force of a symmetric `Z`).
    fn dv(&self, omega: &[f64], q: &[Vec<C>], a: Option<&[Vec<C>]>, support: bool, out: &mut [C]) {
        // `out += x (k - ω² m + iω d)`; a spring's or a damper's term has one of the three.
        fn terms(out: &mut [C], omega: &[f64], (k, m, d): (f64, f64, f64), x: impl Fn(usize) -> C) {
            let pairs = out.iter_mut().zip(omega).enumerate();
            match (k != 0.0, m != 0.0, d != 0.0) {
                (_, false, false) => pairs.for_each(|(i, (o, _))| *o += x(i) * k),
                (false, false, true) => pairs.for_each(|(i, (o, &w))| {
                    let x = x(i) * (w * d);
                    *o += C::new(-x.im, x.re);
                }),
                _ => pairs.for_each(|(i, (o, &w))| *o += x(i) * C::new(k - w * w * m, w * d)),
            }
        }
        for &(r, c, k, m, d) in &self.z {
            let (qr, qc) = (&q[r], &q[c]);
            match a.map(|a| &a[r]) {
                None => terms(out, omega, (k, m, d), |i| qr[i] * qc[i]),
                Some(ar) => terms(out, omega, (k, m, d), |i| -(ar[i] * qc[i])),
            }
        }
        for &(r, k, d, m) in &self.forcing {
            let qr = &q[r];
            match a.map(|a| &a[r]) {
                None => terms(out, omega, (k, m, d), |i| qr[i] + qr[i]),
                Some(ar) if support => terms(out, omega, (k, m, d), |i| qr[i] - ar[i]),
                Some(ar) => terms(out, omega, (k, m, d), |i| -ar[i]),
            }
        }
        for &(r, y) in &self.row {
            for (o, x) in out.iter_mut().zip(&q[r]) {
                *o += x * y;
            }
        }
    }
}

/// A sweep's results and its working storage, kept from one sweep to the next so that
/// repeated sweeps of the same size (a fit's evaluations) allocate nothing.
#[derive(Default)]
pub(crate) struct Sweeps {
    /// The values, one per frequency, in the quantity's SI unit.
    pub(crate) values: Vec<C>,
    /// `dv / dp_j` by columns: frequency `i`, parameter `j` at `j * nf + i`.
    pub(crate) derivatives: Vec<C>,
    /// `q` and `a`: per coordinate, its values over the frequencies.
    q: Vec<Vec<C>>,
    a: Vec<Vec<C>>,
    omegas: Vec<f64>,
    /// `1`, `-1/ω²` or `-i/ω`: the quantity over the force.
    scales: Vec<C>,
    along: Vec<Along>,
}

/// The response and its derivatives over the frequencies.
struct Sweep<'a, 'b> {
    base: &'a Parts<'b>,
    along: &'a [Along],
    /// `None` for a transmissibility, `Some(true)` for an apparent mass (the force over
    /// `-ω²`), `Some(false)` for an impedance (over `iω`).
    per: Option<bool>,
}

impl Sweep<'_, '_> {
    /// At every frequency, with `n` (the system's size) as `D`, into `out`. Per frequency,
    /// `Z` is factored once and solved for `Q` and for the adjoint `a` (`Zᵀ a = l`), so
    /// that each parameter's derivative `l·dQ = -aᵀ (dF + dZ Q)` costs no solve, only the
    /// entries its matrices have.
    fn run<D: Dim>(
        &self,
        dim: D,
        frequencies_hz: &[f64],
        out: &mut Sweeps,
    ) -> Result<(), SensitivityError>
    where
        DefaultAllocator: Allocator<D, D> + Allocator<D> + Allocator<D, U2>,
    {
        if let Some(f) = frequencies_hz
            .iter()
            .find(|f| !(**f > 0.0 && f.is_finite()))
        {
            return Err(ResponseError::InvalidGrid {
                reason: format!("frequency {f} Hz is not positive"),
            }
            .into());
        }
        let (base, nf, n) = (self.base, frequencies_hz.len(), dim.value());
        let support = base.row.is_none();
        let symmetric = base.symmetric();
        // With `a = -q` (the supports' force of a symmetric `Z`), `a` is not kept.
        let negated = symmetric && support;
        // Without parameters (a forward-difference fit's evaluations) no adjoint is needed.
        let single = negated || self.along.is_empty();
        let Sweeps {
            values,
            derivatives,
            q,
            a,
            omegas,
            scales,
            ..
        } = out;
        // Filled frequency by frequency (not zeroed first).
        let room = |x: &mut Vec<Vec<C>>, k: usize| {
            x.resize_with(n, Vec::new);
            for v in x.iter_mut() {
                v.clear();
                v.reserve(k);
            }
        };
        room(q, nf);
        room(a, if single { 0 } else { nf });
        values.clear();
        // The matrices in `D`'s storage (on the stack for small systems), copied once.
        let fixed =
            |x: &DMatrix<f64>| OMatrix::<f64, D, D>::from_fn_generic(dim, dim, |r, c| x[(r, c)]);
        let (k, m, c) = (
            fixed(&base.m.stiffness),
            fixed(&base.m.mass),
            fixed(&base.m.damping),
        );
        let column =
            |x: &DVector<f64>| OMatrix::<f64, D, U1>::from_fn_generic(dim, U1, |r, _| x[r]);
        let (ke, ce, me) = (column(&base.ke), column(&base.ce), column(&base.me));
        let row = base.row.as_ref().map(column);
        // Before the loop, so that the divisions pipeline.
        omegas.clear();
        omegas.extend(frequencies_hz.iter().map(|f| TAU * f));
        scales.clear();
        scales.extend(omegas.iter().map(|&omega| match self.per {
            None => C::new(1.0, 0.0),
            Some(true) => C::new(-1.0 / (omega * omega), 0.0),
            Some(false) => C::new(0.0, -1.0 / omega),
        }));
        // Each frequency's Z, F and right-hand sides, overwritten: a large system's are on
        // the heap, allocated once per sweep rather than per frequency.
        let mut z = OMatrix::<C, D, D>::zeros_generic(dim, dim);
        let mut forcing = OMatrix::<C, D, U1>::zeros_generic(dim, U1);
        let mut x1 = OMatrix::<C, D, U1>::zeros_generic(dim, U1);
        let mut x2 = OMatrix::<C, D, U2>::zeros_generic(dim, U2);
        let fill = |out: &mut [C], (k, m, c): (&[f64], &[f64], &[f64]), w2: f64, omega: f64| {
            for (o, ((k, m), c)) in out.iter_mut().zip(k.iter().zip(m).zip(c)) {
                *o = C::new(k - w2 * m, omega * c);
            }
        };
        for (i, &f) in frequencies_hz.iter().enumerate() {
            let (omega, inverse_scale) = (omegas[i], scales[i]);
            let w2 = omega * omega;
            let singular = || ResponseError::Singular { frequency_hz: f };
            fill(
                z.as_mut_slice(),
                (k.as_slice(), m.as_slice(), c.as_slice()),
                w2,
                omega,
            );
            let columns = (ke.as_slice(), me.as_slice(), ce.as_slice());
            fill(forcing.as_mut_slice(), columns, w2, omega);
            let l = |r: usize| match &row {
                Some(row) => C::new(row[r], 0.0),
                None => forcing[r],
            };
            let solved = if single {
                // `a = -q` (`l = F`), or no `a` at all: one solve.
                let x = &mut x1;
                for r in 0..n {
                    x[r] = -forcing[r];
                }
                let ok = solve(&mut z, x);
                for r in 0..n {
                    q[r].push(x[r]);
                }
                ok
            } else {
                let x = &mut x2;
                for r in 0..n {
                    (x[(r, 0)], x[(r, 1)]) = (-forcing[r], l(r));
                }
                let ok = if symmetric {
                    solve(&mut z, x)
                } else {
                    let mut zt = z.transpose();
                    let (mut q, mut l) = (x.column(0).into_owned(), x.column(1).into_owned());
                    let ok = solve(&mut zt, &mut l) && solve(&mut z, &mut q);
                    x.set_column(0, &q);
                    x.set_column(1, &l);
                    ok
                };
                for r in 0..n {
                    q[r].push(x[(r, 0)]);
                    a[r].push(x[(r, 1)]);
                }
                ok
            };
            if !solved {
                return Err(singular().into());
            }
            let mut v = h_at(&base.h, omega);
            for r in 0..n {
                v += q[r][i] * l(r);
            }
            let v = v * inverse_scale;
            if !(v.re.is_finite() && v.im.is_finite()) {
                return Err(singular().into());
            }
            values.push(v);
        }
        let adjoint = (!negated).then_some(&a[..]);
        self.columns(omegas, scales, (q, adjoint), derivatives);
        Ok(())
    }

    /// Each parameter's derivatives over the frequencies into `out`, column after column,
    /// each started by its h term, from the solutions `q` and the adjoints `a` (`None` for
    /// `a = -q`).
    fn columns(&self, omegas: &[f64], scales: &[C], (q, a): Solved, out: &mut Vec<C>) {
        let support = self.base.row.is_none();
        out.clear();
        out.reserve(omegas.len() * self.along.len());
        for d in self.along {
            let start = out.len();
            out.extend(omegas.iter().map(|&w| h_at(&d.h, w)));
            let column = &mut out[start..];
            d.dv(omegas, q, a, support, column);
            for (o, s) in column.iter_mut().zip(scales) {
                *o *= s;
            }
        }
    }
}

/// A sweep's solutions `q` and adjoints `a` (`None` for `a = -q`), per coordinate.
type Solved<'a> = (&'a [Vec<C>], Option<&'a [Vec<C>]>);

/// Solves `z x = rhs` in place (`rhs` becomes `x`, `z` is overwritten) by Gaussian
/// elimination with partial pivoting on `|re| + |im|` (LAPACK's choice for complex
/// matrices), dividing once per pivot; `false` when a pivot is zero.
fn solve<D: Dim, K: Dim>(z: &mut OMatrix<C, D, D>, rhs: &mut OMatrix<C, D, K>) -> bool
where
    DefaultAllocator: Allocator<D, D> + Allocator<D, K>,
{
    let (n, cols) = (z.nrows(), rhs.ncols());
    let size = |x: C| x.re.abs() + x.im.abs();
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&i, &j| size(z[(i, col)]).total_cmp(&size(z[(j, col)])))
            .expect("a row");
        if size(z[(pivot, col)]) == 0.0 {
            return false;
        }
        if pivot != col {
            z.swap_rows(pivot, col);
            rhs.swap_rows(pivot, col);
        }
        // Kept on the diagonal for the back-substitution: one division per pivot.
        let d = z[(col, col)];
        let inverse = d.conj() * (1.0 / d.norm_sqr());
        z[(col, col)] = inverse;
        for r in col + 1..n {
            let factor = z[(r, col)] * inverse;
            if factor == C::default() {
                continue;
            }
            for c in col + 1..n {
                let above = z[(col, c)];
                z[(r, c)] -= factor * above;
            }
            for c in 0..cols {
                let above = rhs[(col, c)];
                rhs[(r, c)] -= factor * above;
            }
        }
    }
    for col in (0..n).rev() {
        let inverse = z[(col, col)];
        for c in 0..cols {
            let mut x = rhs[(col, c)];
            for j in col + 1..n {
                x -= z[(col, j)] * rhs[(j, c)];
            }
            rhs[(col, c)] = x * inverse;
        }
    }
    true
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
    let mut out = Sweeps::default();
    response_into(lin, input, quantity, frequencies_hz, &mut out)?;
    let p = lin.params.len();
    Ok(ResponseSensitivity {
        frequency_hz: frequencies_hz.to_vec(),
        values: out.values,
        derivatives: DMatrix::from_vec(frequencies_hz.len(), p, out.derivatives),
    })
}

/// [`response`] into `out`, whose storage is reused.
pub(crate) fn response_into(
    lin: &Linearized,
    input: &Excitation,
    quantity: &Quantity,
    frequencies_hz: &[f64],
    out: &mut Sweeps,
) -> Result<(), SensitivityError> {
    let s = &lin.system;
    let e = input.vector(s)?;
    let (target, per) = match quantity {
        Quantity::Transmissibility { output } => (
            Target::Output(output.resolve(ItemKind::Output, &s.info.outputs)?),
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
    // Taken out while the sweep fills the rest of `out`.
    let mut along = std::mem::take(&mut out.along);
    along.resize_with(lin.params.len(), Along::default);
    match &lin.entries {
        Some(entries) => {
            let c = &entries
                .energies
                .code()
                .expect("entries are the code's")
                .code;
            let count = entry_count(c);
            for (k, a) in along.iter_mut().enumerate() {
                let d = code::entries(c, &entries.values[k * count..(k + 1) * count]);
                a.fill_entries(c, d, s.dof(), &target, &e);
            }
        }
        None => {
            for (a, d) in along.iter_mut().zip(&lin.derivatives) {
                a.fill(d, &target, &e);
            }
        }
    }
    // Small systems on the stack: a Z and its LU per frequency allocate nothing.
    let sweep = Sweep {
        base: &base,
        along: &along,
        per,
    };
    let f = frequencies_hz;
    let done = match s.dof() {
        1 => sweep.run(Const::<1>, f, out),
        2 => sweep.run(Const::<2>, f, out),
        3 => sweep.run(Const::<3>, f, out),
        4 => sweep.run(Const::<4>, f, out),
        5 => sweep.run(Const::<5>, f, out),
        6 => sweep.run(Const::<6>, f, out),
        n => sweep.run(Dyn(n), f, out),
    };
    out.along = along;
    done
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Matrix3x2};

    /// Against nalgebra's LU, on a system whose first pivot is zero (so rows must swap).
    #[test]
    fn the_elimination_pivots_and_agrees_with_lu() {
        let z = Matrix3::new(
            C::new(0.0, 0.0),
            C::new(2.0, 1.0),
            C::new(-1.0, 0.5),
            C::new(3.0, -2.0),
            C::new(0.5, 0.0),
            C::new(1.0, 1.0),
            C::new(-4.0, 0.25),
            C::new(1.0, -3.0),
            C::new(2.0, 0.0),
        );
        let rhs = Matrix3x2::from_fn(|r, c| C::new(r as f64 + 1.0, c as f64 - 0.5));
        let (mut zz, mut x) = (z, rhs);
        assert!(solve(&mut zz, &mut x));
        let expected = z.lu().solve(&rhs).unwrap();
        assert!(
            (x - expected).norm() < 1e-13 * expected.norm(),
            "{x} vs {expected}"
        );
        assert!((z * x - rhs).norm() < 1e-13 * rhs.norm());
        let mut singular = Matrix3::from_fn(|r, _| C::new(r as f64, 1.0));
        let mut b = Matrix3x2::from_element(C::new(1.0, 0.0));
        assert!(!solve(&mut singular, &mut b));
    }
}
