//! State-space form `x' = A x + B w`, `y = C x + D w` of a damped system, for control
//! design and for simulation elsewhere.
//!
//! # States and inputs
//!
//! The state is `x = [q; q']` (the coordinates and their rates, in matrix order), followed,
//! when there are support-acceleration inputs, by `[u_1 ... u_m; u_1' ... u_m']`: the
//! displacement and velocity of each input's supports along its axis. The support motion
//! enters the equations through `Ku u` and `Cu u'` as well as `Mu u''`, so an input that is
//! an acceleration needs its integrals as states (`u_k' = v_k`, `v_k' = a_k`); the model is
//! then exactly `M q'' + C q' + K q = -Σ_k (Mu e_k a_k + Cu e_k v_k + Ku e_k u_k) + Σ_j F_j`,
//! with `e_k` the influence vector of input `k` (1 on each of its moving support
//! variables). Inputs are support accelerations (m/s²) or forces at coordinates (N, N·m).
//!
//! Outputs are the model's outputs (displacement, velocity, acceleration), a coordinate, or
//! the total support force of an excitation (see [`crate::response`] for its sign).
//!
//! ```
//! use humanvib::{human_model, Model};
//! use humanvib::response::{Axis, DampedSystem, Damping, Excitation};
//! use humanvib::state_space::{StateInput, StateOutput, StateSpace};
//!
//! human_model! {
//!     pub model Sprung {
//!         parameters { m = 50 kg; k = 50 kN/m; }
//!         gravity 9.81 m/s^2 along -z;
//!         coordinates { z }
//!         supports { seat }
//!         bodies { body: point(m) at (0 m, z); }
//!         springs { k: body.z - seat.z; }
//!         outputs { body_z: body.z; }
//!     }
//! }
//!
//! let system = DampedSystem::new(&Sprung.linear_system(), Damping::Modal(0.1))?;
//! let seat = Excitation::new(["seat"], Axis::Z);
//! let ss = StateSpace::new(
//!     &system,
//!     &[StateInput::SupportAcceleration(seat)],
//!     &[StateOutput::Acceleration("body_z".into())],
//! )?;
//! assert_eq!(ss.a.shape(), (4, 4)); // z, z', u, u'
//! assert_eq!(ss.states, ["z", "z'", "u[seat.z]", "u'[seat.z]"]);
//! // Far below resonance (5 Hz) the body follows the seat: |T| = 1 + O((f / 5 Hz)²).
//! assert!((ss.transfer(0.01)?[(0, 0)].norm() - 1.0).abs() < 1e-4);
//! # Ok::<(), humanvib::response::ResponseError>(())
//! ```

use crate::response::{DampedSystem, Excitation, ItemKind, ResponseError, Selector};
use nalgebra::{Complex, DMatrix, DVector, Dyn, MatrixViewMut1xX, U1};

/// A row of a column-major matrix, to fill in place.
type RowView<'a> = MatrixViewMut1xX<'a, f64, U1, Dyn>;

/// An input of the state-space form.
#[derive(Clone, Debug, PartialEq)]
pub enum StateInput {
    /// The acceleration (m/s²) of supports moving together along an axis.
    SupportAcceleration(Excitation),
    /// A generalized force at a coordinate (N on a length, N·m on an angle).
    Force(Selector),
}

/// An output of the state-space form.
#[derive(Clone, Debug, PartialEq)]
pub enum StateOutput {
    /// A model output's displacement `Yq q + Yu u`.
    Displacement(Selector),
    /// A model output's velocity `Yq q' + Yu u'`.
    Velocity(Selector),
    /// A model output's acceleration `Yq q'' + Yu u''`.
    Acceleration(Selector),
    /// A coordinate's displacement.
    Coordinate(Selector),
    /// The total force of an excitation's supports along its axis,
    /// `eᵀ (Mu^T q'' + Muu u'' + Cu^T q' + Cuu u' + Ku^T q + Kuu u)`.
    SupportForce(Excitation),
}

/// The matrices `A`, `B`, `C`, `D` and the names of states, inputs and outputs.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct StateSpace {
    /// State matrix (states × states).
    pub a: DMatrix<f64>,
    /// Input matrix (states × inputs).
    pub b: DMatrix<f64>,
    /// Output matrix (outputs × states).
    pub c: DMatrix<f64>,
    /// Feedthrough matrix (outputs × inputs).
    pub d: DMatrix<f64>,
    /// State names: coordinates `z1`, rates `z1'`, then `u[seat.z]`, `u'[seat.z]`.
    pub states: Vec<String>,
    /// Input names, e.g. `a[seat.z]` or `F[z1]`.
    pub inputs: Vec<String>,
    /// Output names, e.g. `acc[head_z]`, `F[seat.z]`.
    pub outputs: Vec<String>,
}

impl StateSpace {
    /// The state-space form of `system` for `inputs` and `outputs` (at least one of each).
    ///
    /// Errors: an unknown support, output or coordinate; no input or no output.
    pub fn new(
        system: &DampedSystem,
        inputs: &[StateInput],
        outputs: &[StateOutput],
    ) -> Result<Self, ResponseError> {
        let s = system.system();
        if inputs.is_empty() {
            return Err(ResponseError::NoInputSelected);
        }
        if outputs.is_empty() {
            return Err(ResponseError::NoOutputSelected {
                known: crate::model_info::owned(&s.info.outputs),
            });
        }
        let assembly = Assembly::new(system, inputs)?;
        let (a, b) = assembly.state_matrices(inputs.len());
        let mut c = DMatrix::zeros(outputs.len(), assembly.size);
        let mut d = DMatrix::zeros(outputs.len(), inputs.len());
        let mut output_names = Vec::with_capacity(outputs.len());
        for (r, output) in outputs.iter().enumerate() {
            let name = assembly.output_row(output, c.row_mut(r), d.row_mut(r))?;
            output_names.push(name);
        }
        Ok(StateSpace {
            a,
            b,
            c,
            d,
            states: assembly.state_names(),
            inputs: assembly.input_names(inputs)?,
            outputs: output_names,
        })
    }

    /// The transfer matrix `C (iω I - A)⁻¹ B + D` at `frequency_hz` (outputs × inputs), for
    /// checks against the frequency responses. Errors at a frequency where `iω I - A` is
    /// singular (0 Hz with support inputs, whose integrator states have poles there).
    pub fn transfer(&self, frequency_hz: f64) -> Result<DMatrix<Complex<f64>>, ResponseError> {
        if !frequency_hz.is_finite() || frequency_hz < 0.0 {
            return Err(ResponseError::InvalidGrid {
                reason: format!("frequency {frequency_hz} Hz must be finite and >= 0"),
            });
        }
        let omega = std::f64::consts::TAU * frequency_hz;
        let size = self.a.nrows();
        let sys = DMatrix::from_fn(size, size, |i, j| {
            let diagonal = if i == j { omega } else { 0.0 };
            Complex::new(-self.a[(i, j)], diagonal)
        });
        let b = self.b.map(|v| Complex::new(v, 0.0));
        let x = sys
            .lu()
            .solve(&b)
            .ok_or(ResponseError::Singular { frequency_hz })?;
        let result =
            self.c.map(|v| Complex::new(v, 0.0)) * x + self.d.map(|v| Complex::new(v, 0.0));
        if result.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
            Ok(result)
        } else {
            Err(ResponseError::Singular { frequency_hz })
        }
    }
}

/// One support-acceleration input: its place among the inputs, its influence vector `e`
/// and its label (`seat.z`).
struct SupportInput {
    input: usize,
    e: DVector<f64>,
    label: String,
}

/// What the rows of `A`, `B`, `C` and `D` are built from: the support inputs, in order, and
/// the acceleration rows `q'' = Aq x + Bq w` that the outputs reuse.
struct Assembly<'a> {
    system: &'a DampedSystem,
    supports: Vec<SupportInput>,
    /// Coordinates.
    n: usize,
    /// Support inputs.
    m: usize,
    /// States, `2 n + 2 m`.
    size: usize,
    aq: DMatrix<f64>,
    bq: DMatrix<f64>,
}

impl<'a> Assembly<'a> {
    fn new(system: &'a DampedSystem, inputs: &[StateInput]) -> Result<Self, ResponseError> {
        let s = system.system();
        let n = s.dof();
        let mut supports = Vec::new();
        for (k, input) in inputs.iter().enumerate() {
            if let StateInput::SupportAcceleration(e) = input {
                supports.push(SupportInput {
                    input: k,
                    e: DVector::from_vec(e.vector(s)?),
                    label: e.label(s)?,
                });
            }
        }
        let m = supports.len();
        let size = 2 * n + 2 * m;
        let mass = s.mass.clone().cholesky().ok_or(ResponseError::Modal(
            crate::modal::ModalError::MassNotPositiveDefinite {
                index: 0,
                pivot: s.mass[(0, 0)],
            },
        ))?;

        // The forces on the coordinates: from the states, then from the inputs.
        let mut forces_x = DMatrix::zeros(n, size);
        forces_x
            .view_mut((0, 0), (n, n))
            .copy_from(&(-&s.stiffness));
        forces_x
            .view_mut((0, n), (n, n))
            .copy_from(&(-system.damping_matrix()));
        for (i, support) in supports.iter().enumerate() {
            forces_x
                .column_mut(2 * n + i)
                .copy_from(&(-(&s.support_stiffness * &support.e)));
            forces_x
                .column_mut(2 * n + m + i)
                .copy_from(&(-(system.support_damping() * &support.e)));
        }
        let mut forces_w = DMatrix::zeros(n, inputs.len());
        for (k, input) in inputs.iter().enumerate() {
            match input {
                StateInput::SupportAcceleration(_) => {
                    let support = supports.iter().find(|p| p.input == k).unwrap();
                    forces_w
                        .column_mut(k)
                        .copy_from(&(-(&s.support_mass * &support.e)));
                }
                StateInput::Force(c) => {
                    let j = c.resolve(ItemKind::Coordinate, &s.info.coordinates)?;
                    forces_w[(j, k)] = 1.0;
                }
            }
        }
        Ok(Assembly {
            system,
            supports,
            n,
            m,
            size,
            aq: mass.solve(&forces_x),
            bq: mass.solve(&forces_w),
        })
    }

    /// `A` and `B`: `q' = q'`, the acceleration rows, and the supports' integrators
    /// `u' = v`, `v' = a`.
    fn state_matrices(&self, inputs: usize) -> (DMatrix<f64>, DMatrix<f64>) {
        let (n, m, size) = (self.n, self.m, self.size);
        let mut a = DMatrix::zeros(size, size);
        let mut b = DMatrix::zeros(size, inputs);
        a.view_mut((0, n), (n, n))
            .copy_from(&DMatrix::identity(n, n));
        a.view_mut((n, 0), (n, size)).copy_from(&self.aq);
        b.view_mut((n, 0), (n, inputs)).copy_from(&self.bq);
        for (i, support) in self.supports.iter().enumerate() {
            a[(2 * n + i, 2 * n + m + i)] = 1.0;
            b[(2 * n + m + i, support.input)] = 1.0;
        }
        (a, b)
    }

    /// Fills the rows of `C` and `D` of one output (both zero on entry) and returns its name.
    fn output_row(
        &self,
        output: &StateOutput,
        mut c: RowView<'_>,
        mut d: RowView<'_>,
    ) -> Result<String, ResponseError> {
        let s = self.system.system();
        let (n, m) = (self.n, self.m);
        Ok(match output {
            StateOutput::Displacement(o)
            | StateOutput::Velocity(o)
            | StateOutput::Acceleration(o) => {
                let o = o.resolve(ItemKind::Output, &s.info.outputs)?;
                let yq = s.output_coordinates.row(o);
                let yu = s.output_supports.row(o);
                let through: Vec<f64> = self
                    .supports
                    .iter()
                    .map(|p| yu.dot(&p.e.transpose()))
                    .collect();
                let name = &s.info.outputs[o];
                match output {
                    StateOutput::Displacement(_) => {
                        c.columns_mut(0, n).copy_from(&yq);
                        for (i, t) in through.iter().enumerate() {
                            c[2 * n + i] = *t;
                        }
                        format!("disp[{name}]")
                    }
                    StateOutput::Velocity(_) => {
                        c.columns_mut(n, n).copy_from(&yq);
                        for (i, t) in through.iter().enumerate() {
                            c[2 * n + m + i] = *t;
                        }
                        format!("vel[{name}]")
                    }
                    _ => {
                        c.copy_from(&(yq * &self.aq));
                        d.copy_from(&(yq * &self.bq));
                        for (i, p) in self.supports.iter().enumerate() {
                            d[p.input] += through[i];
                        }
                        format!("acc[{name}]")
                    }
                }
            }
            StateOutput::Coordinate(q) => {
                let j = q.resolve(ItemKind::Coordinate, &s.info.coordinates)?;
                c[j] = 1.0;
                s.info.coordinates[j].to_string()
            }
            StateOutput::SupportForce(excitation) => {
                let e = DVector::from_vec(excitation.vector(s)?);
                let row = |m: &DMatrix<f64>| (m * &e).transpose();
                let mu_t = row(&s.support_mass);
                c.copy_from(&(&mu_t * &self.aq));
                d.copy_from(&(&mu_t * &self.bq));
                let ku_t = row(&s.support_stiffness);
                let cu_t = row(self.system.support_damping());
                c.columns_mut(0, n).zip_apply(&ku_t, |x, y| *x += y);
                c.columns_mut(n, n).zip_apply(&cu_t, |x, y| *x += y);
                let cuu = self.system.support_damping_uu();
                for (i, p) in self.supports.iter().enumerate() {
                    c[2 * n + i] += e.dot(&(&s.support_stiffness_uu * &p.e));
                    c[2 * n + m + i] += e.dot(&(cuu * &p.e));
                    d[p.input] += e.dot(&(&s.support_mass_uu * &p.e));
                }
                format!("F[{}]", excitation.label(s)?)
            }
        })
    }

    /// Coordinates `z1`, rates `z1'`, then `u[seat.z]`, `u'[seat.z]`.
    fn state_names(&self) -> Vec<String> {
        let coordinates = &self.system.system().info.coordinates;
        let mut states: Vec<String> = coordinates.iter().map(|c| c.to_string()).collect();
        states.extend(coordinates.iter().map(|c| format!("{c}'")));
        states.extend(self.supports.iter().map(|p| format!("u[{}]", p.label)));
        states.extend(self.supports.iter().map(|p| format!("u'[{}]", p.label)));
        states
    }

    /// `a[seat.z]` for a support acceleration, `F[z1]` for a force.
    fn input_names(&self, inputs: &[StateInput]) -> Result<Vec<String>, ResponseError> {
        let s = self.system.system();
        inputs
            .iter()
            .map(|input| match input {
                StateInput::SupportAcceleration(e) => Ok(format!("a[{}]", e.label(s)?)),
                StateInput::Force(c) => {
                    let j = c.resolve(ItemKind::Coordinate, &s.info.coordinates)?;
                    Ok(format!("F[{}]", s.info.coordinates[j]))
                }
            })
            .collect()
    }
}
