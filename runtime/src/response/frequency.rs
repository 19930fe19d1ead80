//! Frequency responses: direct solution and modal superposition.

use super::{DampedSystem, Excitation, FrequencyGrid, ItemKind, ResponseError, Selector};
use humanvib_core::linalg::{row_major, solve_complex_in_place};
use nalgebra::{Complex, DVector};
use std::fmt;

/// What drives the system.
#[derive(Clone, Debug, PartialEq)]
pub enum Input {
    /// Prescribed motion of one or several supports moving together.
    Support(Excitation),
    /// A harmonic generalized force at one coordinate (N on a length, N·m on an angle),
    /// with the supports held still: the thesis's chapter 5 setting.
    Force {
        /// The coordinate the force acts on.
        coordinate: Selector,
    },
}

/// The ratio a frequency response reports. The first three need [`Input::Support`], the
/// last two [`Input::Force`].
#[derive(Clone, Debug, PartialEq)]
pub enum Quantity {
    /// An output's acceleration over the support acceleration (dimensionless).
    Transmissibility {
        /// The output.
        output: Selector,
    },
    /// The moving supports' total force along the axis over their acceleration, kg.
    ApparentMass,
    /// The moving supports' total force along the axis over their velocity, N·s/m.
    Impedance,
    /// An output's displacement over the applied force, m/N.
    Receptance {
        /// The output.
        output: Selector,
    },
    /// An output's acceleration over the applied force, (m/s²)/N.
    Accelerance {
        /// The output.
        output: Selector,
    },
}

impl Quantity {
    /// The quantity's name, e.g. `apparent mass`.
    pub fn name(&self) -> &'static str {
        match self {
            Quantity::Transmissibility { .. } => "transmissibility",
            Quantity::ApparentMass => "apparent mass",
            Quantity::Impedance => "mechanical impedance",
            Quantity::Receptance { .. } => "receptance",
            Quantity::Accelerance { .. } => "accelerance",
        }
    }

    /// The SI unit of the quantity's values (`1` for a ratio of like quantities).
    pub fn unit(&self) -> &'static str {
        match self {
            Quantity::Transmissibility { .. } => "1",
            Quantity::ApparentMass => "kg",
            Quantity::Impedance => "N*s/m",
            Quantity::Receptance { .. } => "m/N",
            Quantity::Accelerance { .. } => "(m/s^2)/N",
        }
    }
}

/// How a frequency response is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Method {
    /// Solve `(K - ω² M + iω C) Q = R(ω)` at each frequency with a complex LU: any damping.
    Direct,
    /// Superpose the undamped modes: classical damping only (Rayleigh, modal, or a model
    /// `C` that `Φᵀ C Φ` diagonalizes); otherwise [`ResponseError::NonClassicalDamping`].
    /// All modes are kept, so it agrees with [`Method::Direct`] to round-off.
    Modal,
    /// [`Method::Modal`] when the damping is classical, else [`Method::Direct`].
    #[default]
    Auto,
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Method::Direct => "direct",
            Method::Modal => "modal",
            Method::Auto => "auto",
        })
    }
}

/// A computed frequency response: one complex value per frequency.
///
/// Values are complex amplitude ratios for the time dependence `e^{iωt}` (a positive phase
/// is a lead of the response over the input).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FrequencyResponse {
    /// The frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// The complex values, one per frequency, in [`FrequencyResponse::unit`].
    pub values: Vec<Complex<f64>>,
    /// The quantity, e.g. `transmissibility`.
    pub quantity: &'static str,
    /// What was computed, e.g. `transmissibility head_z / seat.z`.
    pub label: String,
    /// The SI unit of the values.
    pub unit: &'static str,
    /// The method that computed it ([`Method::Direct`] or [`Method::Modal`]).
    pub method: Method,
}

/// `arg z` in degrees, in `(-180, 180]`: a negative real `z` (whose `atan2` is -180 when its
/// imaginary part is -0.0, as a computed apparent mass's can be) is 180.
///
/// ```
/// use humanvib::response::phase_degrees;
/// use nalgebra::Complex;
///
/// assert_eq!(phase_degrees(Complex::new(-2.0, -0.0)), 180.0);
/// assert_eq!(phase_degrees(Complex::new(0.0, -1.0)), -90.0);
/// ```
pub fn phase_degrees(z: Complex<f64>) -> f64 {
    let d = z.arg().to_degrees();
    if d <= -180.0 {
        d + 360.0
    } else if d > 180.0 {
        d - 360.0
    } else {
        d
    }
}

impl FrequencyResponse {
    /// The magnitudes `|H|`.
    pub fn magnitude(&self) -> Vec<f64> {
        self.values.iter().map(|v| v.norm()).collect()
    }

    /// The phases `arg H` in degrees, in `(-180, 180]`.
    pub fn phase_deg(&self) -> Vec<f64> {
        self.values.iter().map(|&v| phase_degrees(v)).collect()
    }

    /// The number of frequencies.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether there are no values (never for a computed response).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
}

/// How the value `v = l(ω)·Q + h(ω)` becomes the quantity.
#[derive(Clone, Copy, Debug)]
enum Scale {
    One,
    /// Divided by the input acceleration `-ω²` (per unit displacement).
    PerAcceleration,
    /// Divided by the input velocity `iω`.
    PerVelocity,
    /// Times `-ω²` (an acceleration per unit force).
    Acceleration,
}

/// A response as polynomials in `iω`: the right-hand side
/// `R(ω) = r0 + iω r1 - ω² r2` per unit input amplitude (displacement of the moving supports,
/// or force), and the reported value `v = l(ω)·Q + h(ω)` with `l` and `h` alike.
struct Functional {
    r: [DVector<f64>; 3],
    l: [DVector<f64>; 3],
    h: [f64; 3],
    scale: Scale,
    label: String,
}

/// `p0 + iω p1 - ω² p2`.
#[inline]
fn poly(p: [f64; 3], omega: f64) -> Complex<f64> {
    Complex::new(p[0] - omega * omega * p[2], omega * p[1])
}

impl DampedSystem {
    /// The frequency response of `quantity` under `input`, at every frequency of `grid`,
    /// by `method`.
    ///
    /// Errors: an unknown support, output or coordinate; a quantity that does not go with
    /// the input; the apparent mass or impedance on a grid that contains 0 Hz; the modal
    /// method with non-classical damping; a non-finite value (an undamped resonance hit
    /// exactly), reported with its frequency.
    ///
    /// ```
    /// use humanvib::{human_model, Model};
    /// use humanvib::response::{
    ///     Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
    /// };
    ///
    /// human_model! {
    ///     pub model Sprung {
    ///         parameters { m = 50 kg; k = 50 kN/m; }
    ///         gravity 9.81 m/s^2 along -z;
    ///         coordinates { z }
    ///         supports { seat }
    ///         bodies { body: point(m) at (0 m, z); }
    ///         springs { k: body.z - seat.z; }
    ///     }
    /// }
    ///
    /// let system = DampedSystem::new(&Sprung.linear_system(), Damping::Modal(0.25))?;
    /// let input = Input::Support(Excitation::new(["seat"], Axis::Z));
    /// let grid = FrequencyGrid::linear(0.01, 20.0, 100)?;
    /// let m = system.frequency_response(&input, &Quantity::ApparentMass, &grid, Method::Direct)?;
    /// let z = system.frequency_response(&input, &Quantity::Impedance, &grid, Method::Modal)?;
    /// assert!((m.values[0].re - 50.0).abs() < 1e-3); // the whole mass moves at 0.01 Hz
    /// let omega = std::f64::consts::TAU * 20.0;
    /// let expected = m.values[99] * nalgebra::Complex::new(0.0, omega);
    /// assert!((z.values[99] - expected).norm() < 1e-9 * expected.norm());
    /// # Ok::<(), humanvib::response::ResponseError>(())
    /// ```
    pub fn frequency_response(
        &self,
        input: &Input,
        quantity: &Quantity,
        grid: &FrequencyGrid,
        method: Method,
    ) -> Result<FrequencyResponse, ResponseError> {
        let functional = self.functional(input, quantity)?;
        if matches!(
            functional.scale,
            Scale::PerAcceleration | Scale::PerVelocity
        ) && grid.frequencies_hz().first() == Some(&0.0)
        {
            return Err(ResponseError::ZeroFrequency {
                quantity: quantity.name(),
            });
        }
        let method = match method {
            Method::Auto if self.is_classical() => Method::Modal,
            Method::Auto => Method::Direct,
            m => m,
        };
        let raw = match method {
            Method::Modal => self.sweep_modal(&functional, grid)?,
            _ => self.sweep_direct(&functional, grid)?,
        };
        let values = grid
            .frequencies_hz()
            .iter()
            .zip(raw)
            .map(|(&f, v)| {
                let omega = std::f64::consts::TAU * f;
                match functional.scale {
                    Scale::One => v,
                    Scale::PerAcceleration => v / (-omega * omega),
                    Scale::PerVelocity => v / Complex::new(0.0, omega),
                    Scale::Acceleration => v * (-omega * omega),
                }
            })
            .collect();
        Ok(FrequencyResponse {
            frequency_hz: grid.frequencies_hz().to_vec(),
            values,
            quantity: quantity.name(),
            label: functional.label,
            unit: quantity.unit(),
            method,
        })
    }

    fn functional(&self, input: &Input, quantity: &Quantity) -> Result<Functional, ResponseError> {
        let s = &self.system;
        let n = s.dof();
        let zero = || DVector::zeros(n);
        let output_row = |output: &Selector| -> Result<(usize, DVector<f64>), ResponseError> {
            let o = output.resolve(ItemKind::Output, &s.info.outputs)?;
            Ok((o, s.output_coordinates.row(o).transpose()))
        };
        match (input, quantity) {
            (Input::Support(excitation), q) => {
                let e = DVector::from_vec(excitation.vector(s)?);
                let source = excitation.label(s)?;
                // R = -(Mu u'' + Cu u' + Ku u) per unit U: u = e U, u' = iω e U, u'' = -ω² e U.
                let r = [
                    -(&s.support_stiffness * &e),
                    -(&self.cu * &e),
                    -(&s.support_mass * &e),
                ];
                match q {
                    Quantity::Transmissibility { output } => {
                        let (o, row) = output_row(output)?;
                        let h0 = s.output_supports.row(o).dot(&e.transpose());
                        Ok(Functional {
                            r,
                            l: [row, zero(), zero()],
                            h: [h0, 0.0, 0.0],
                            scale: Scale::One,
                            label: format!("transmissibility {} / {source}", s.info.outputs[o]),
                        })
                    }
                    Quantity::ApparentMass | Quantity::Impedance => {
                        // eᵀF = eᵀ(Mu^T Q'' + Cu^T Q' + Ku^T Q) + eᵀ(Muu u'' + Cuu u' + Kuu u).
                        let l = [-r[0].clone(), -r[1].clone(), -r[2].clone()];
                        let quad = |m: &nalgebra::DMatrix<f64>| e.dot(&(m * &e));
                        let h = [
                            quad(&s.support_stiffness_uu),
                            quad(&self.cuu),
                            quad(&s.support_mass_uu),
                        ];
                        let (scale, what) = if matches!(q, Quantity::ApparentMass) {
                            (Scale::PerAcceleration, "apparent mass")
                        } else {
                            (Scale::PerVelocity, "mechanical impedance")
                        };
                        Ok(Functional {
                            r,
                            l,
                            h,
                            scale,
                            label: format!("{what} at {source}"),
                        })
                    }
                    other => Err(ResponseError::QuantityInput {
                        quantity: other.name(),
                        needs: "an applied force (Input::Force)",
                    }),
                }
            }
            (Input::Force { coordinate }, q) => {
                let j = coordinate.resolve(ItemKind::Coordinate, &s.info.coordinates)?;
                let mut r0 = zero();
                r0[j] = 1.0;
                let source = format!("force at {}", s.info.coordinates[j]);
                let (output, scale, what) = match q {
                    Quantity::Receptance { output } => (output, Scale::One, "receptance"),
                    Quantity::Accelerance { output } => {
                        (output, Scale::Acceleration, "accelerance")
                    }
                    other => {
                        return Err(ResponseError::QuantityInput {
                            quantity: other.name(),
                            needs: "prescribed support motion (Input::Support)",
                        });
                    }
                };
                let (o, row) = output_row(output)?;
                Ok(Functional {
                    r: [r0, zero(), zero()],
                    l: [row, zero(), zero()],
                    h: [0.0; 3],
                    scale,
                    label: format!("{what} {} / {source}", s.info.outputs[o]),
                })
            }
        }
    }

    /// `v(ω)` at every frequency, solving the full complex system at each.
    fn sweep_direct(
        &self,
        fun: &Functional,
        grid: &FrequencyGrid,
    ) -> Result<Vec<Complex<f64>>, ResponseError> {
        let s = &self.system;
        let n = s.dof();
        let (m, k, c) = (
            row_major(&s.mass),
            row_major(&s.stiffness),
            row_major(&self.c),
        );
        let mut a = vec![Complex::new(0.0, 0.0); n * n];
        let mut x = vec![Complex::new(0.0, 0.0); n];
        let mut out = Vec::with_capacity(grid.len());
        for &f in grid.frequencies_hz() {
            let omega = std::f64::consts::TAU * f;
            let w2 = omega * omega;
            for idx in 0..n * n {
                a[idx] = Complex::new(k[idx] - w2 * m[idx], omega * c[idx]);
            }
            for i in 0..n {
                x[i] = poly([fun.r[0][i], fun.r[1][i], fun.r[2][i]], omega);
            }
            if !solve_complex_in_place(&mut a, &mut x, n) {
                return Err(ResponseError::Singular { frequency_hz: f });
            }
            let mut v = poly(fun.h, omega);
            for i in 0..n {
                v += poly([fun.l[0][i], fun.l[1][i], fun.l[2][i]], omega) * x[i];
            }
            if !(v.re.is_finite() && v.im.is_finite()) {
                return Err(ResponseError::Singular { frequency_hz: f });
            }
            out.push(v);
        }
        Ok(out)
    }

    /// `v(ω)` at every frequency as `h + Σ_i (φᵢ·l)(φᵢ·R) / (ω_i² - ω² + iω c_i)`.
    fn sweep_modal(
        &self,
        fun: &Functional,
        grid: &FrequencyGrid,
    ) -> Result<Vec<Complex<f64>>, ResponseError> {
        let basis = self.modal_basis()?;
        let n = basis.eigenvalues.len();
        // Per mode: the projections of l and R, and the modal stiffness and damping.
        struct ModeTerm {
            l: [f64; 3],
            r: [f64; 3],
            lambda: f64,
            c: f64,
        }
        let terms: Vec<ModeTerm> = (0..n)
            .map(|i| {
                let phi = basis.shapes.column(i);
                let project =
                    |v: &[DVector<f64>; 3]| [phi.dot(&v[0]), phi.dot(&v[1]), phi.dot(&v[2])];
                ModeTerm {
                    l: project(&fun.l),
                    r: project(&fun.r),
                    lambda: basis.eigenvalues[i],
                    c: basis.damping[i],
                }
            })
            // A mode that neither the input nor the output sees adds nothing.
            .filter(|t| t.l.iter().any(|&v| v != 0.0) && t.r.iter().any(|&v| v != 0.0))
            .collect();
        let mut out = Vec::with_capacity(grid.len());
        for &f in grid.frequencies_hz() {
            let omega = std::f64::consts::TAU * f;
            let w2 = omega * omega;
            let mut v = poly(fun.h, omega);
            for t in &terms {
                let d = Complex::new(t.lambda - w2, omega * t.c);
                v += poly(t.l, omega) * poly(t.r, omega) / d;
            }
            if !(v.re.is_finite() && v.im.is_finite()) {
                return Err(ResponseError::Singular { frequency_hz: f });
            }
            out.push(v);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod phase_tests {
    use super::*;

    /// Every direction, the four signed zeros of the negative real axis included, has its
    /// phase in (-180, 180], equal to atan2 wherever atan2 is already in that range.
    #[test]
    fn phases_are_in_the_documented_range() {
        for (re, im) in [
            (-1.0, 0.0),
            (-1.0, -0.0),
            (-0.0, -0.0),
            (0.0, -0.0),
            (-3.0, -1e-300),
        ] {
            let p = phase_degrees(Complex::new(re, im));
            assert!(p > -180.0 && p <= 180.0, "{re} {im}: {p}");
        }
        assert_eq!(phase_degrees(Complex::new(-1.0, -0.0)), 180.0);
        for k in 0..3600 {
            let a = (k as f64 / 10.0 - 180.0).to_radians();
            let z = Complex::new(a.cos(), a.sin());
            let p = phase_degrees(z);
            assert!(p > -180.0 && p <= 180.0, "{k}: {p}");
            let raw = z.arg().to_degrees();
            if raw > -180.0 {
                assert_eq!(p, raw);
            }
        }
    }
}
