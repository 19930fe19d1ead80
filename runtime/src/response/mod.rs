//! Forced responses: damping chosen at run time, frequency responses under prescribed support
//! motion or an applied force, and Newmark time responses.
//!
//! # The equations
//!
//! A [`LinearSystem`] with coordinates `q` (n) and support variables `u`
//! (2s: `x` then `z` of each support, in order) obeys
//!
//! ```text
//! M q'' + C q' + K q = -(Mu u'' + Cu u' + Ku u) + F
//! ```
//!
//! and its outputs are displacements `y = Yq q + Yu u`. [`DampedSystem`] fixes `C`, `Cu` and
//! `Cuu` from a [`Damping`] choice; everything else comes from the model.
//!
//! # Sign conventions
//!
//! * Harmonic quantities are complex amplitudes of `e^{iωt}`: `u(t) = Re(U e^{iωt})`, so
//!   `u' = iω U` and `u'' = -ω² U`, and a positive phase is a lead.
//! * The **support force** `F_j` on support variable `j` is the force the support exerts on
//!   the body along the positive axis, which is the force that must be applied to the
//!   (massless) support to prescribe its motion. From Lagrange's equation for the prescribed
//!   coordinate `u_j`, `d/dt ∂T/∂u_j' - ∂T/∂u_j + ∂D/∂u_j' + ∂V/∂u_j = F_j`, linearized:
//!
//!   ```text
//!   F = Mu^T q'' + Muu u'' + Cu^T q' + Cuu u' + Ku^T q + Kuu u
//!   ```
//!
//!   Check with one mass `m` on a spring `k` to a support: `V = k (q - u)² / 2` gives
//!   `Ku = -k`, `Kuu = k`, so `F = k (u - q)`: positive when the support is above the mass
//!   and the spring pushes it up, and the mass's own equation `m q'' = k (u - q) = F` says
//!   that `F` is what accelerates it. At low frequency `q → u` and `F → m u''`: the
//!   apparent mass tends to the mass that moves with the supports.
//! * **Transmissibility** is an output's acceleration over the support acceleration, which
//!   equals the ratio of displacement amplitudes `Y / U` (both carry the factor `-ω²`).
//! * **Apparent mass** is `Σ F_j / u''` over the moving support variables, in kg;
//!   **mechanical impedance** is `Σ F_j / u'` in N·s/m, so `Z = iω · apparent mass`.
//! * Under an applied force at a coordinate, **receptance** is displacement over force
//!   (m/N) and **accelerance** acceleration over force (`-ω²` times the receptance).
//!
//! # Example
//!
//! A seated mass on a cushion (spring and damper), shaken vertically by the seat:
//!
//! ```
//! use humanvib::{human_model, Model};
//! use humanvib::response::{
//!     Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
//! };
//!
//! human_model! {
//!     pub model Cushion {
//!         parameters { m = 60 kg; k = 60 kN/m; c = 1.2 kN*s/m; }
//!         gravity 9.81 m/s^2 along -z;
//!         coordinates { z }
//!         supports { seat }
//!         bodies { body: point(m) at (0 m, z); }
//!         springs { k: body.z - seat.z; }
//!         dampers { c: body.z - seat.z; }
//!         outputs { body_z: body.z; }
//!     }
//! }
//!
//! let system = DampedSystem::new(&Cushion.linear_system(), Damping::Model)?;
//! let input = Input::Support(Excitation::new(["seat"], Axis::Z));
//! let grid = FrequencyGrid::log(0.5, 50.0, 200)?;
//! let t = system.frequency_response(
//!     &input,
//!     &Quantity::Transmissibility { output: "body_z".into() },
//!     &grid,
//!     Method::Auto,
//! )?;
//! // ζ = c / (2√(km)) = 0.32: a peak of about √(1 + 4ζ²) / (2ζ) = 1.9 near
//! // √(k/m) / 2π = 5.03 Hz, and attenuation at 50 Hz.
//! let peak = t.magnitude().into_iter().fold(0.0, f64::max);
//! assert!(peak > 1.8 && peak < 2.0);
//! assert!(*t.magnitude().last().unwrap() < 0.1);
//! # Ok::<(), humanvib::response::ResponseError>(())
//! ```

mod damping;
mod error;
mod frequency;
mod grid;
mod record;
mod time;

pub use damping::{DampedSystem, Damping};
pub use error::ResponseError;
pub use frequency::{FrequencyResponse, Input, Method, Quantity, phase_degrees};
pub use grid::FrequencyGrid;
pub use record::{Record, RecordError};
pub(crate) use time::trapezoidal_rms;
pub use time::{OutputHistory, Signal, Sine, TimeInput, TimeOptions, TimeResponse};

use crate::LinearSystem;
use crate::model_info::owned;
use std::borrow::Cow;
use std::fmt;
use std::str::FromStr;

/// An item named by its index or by its name: a support, an output or a coordinate.
///
/// ```
/// use humanvib::response::Selector;
///
/// assert_eq!(Selector::from("seat"), Selector::Name("seat".to_string()));
/// assert_eq!(Selector::from(2), Selector::Index(2));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Selector {
    /// The item at this index (0-based, in the model's order).
    Index(usize),
    /// The item with this name.
    Name(String),
}

impl From<usize> for Selector {
    fn from(index: usize) -> Self {
        Selector::Index(index)
    }
}

impl From<&str> for Selector {
    fn from(name: &str) -> Self {
        Selector::Name(name.to_string())
    }
}

impl From<String> for Selector {
    fn from(name: String) -> Self {
        Selector::Name(name)
    }
}

impl From<&String> for Selector {
    fn from(name: &String) -> Self {
        Selector::Name(name.clone())
    }
}

/// A name of a [`ModelInfo`](crate::ModelInfo), as its lists hold them.
impl From<&Cow<'_, str>> for Selector {
    fn from(name: &Cow<'_, str>) -> Self {
        Selector::Name(name.to_string())
    }
}

/// A name of a [`ModelInfo`](crate::ModelInfo), as its lists hold them.
impl From<Cow<'_, str>> for Selector {
    fn from(name: Cow<'_, str>) -> Self {
        Selector::Name(name.into_owned())
    }
}

impl fmt::Display for Selector {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Selector::Index(i) => write!(f, "#{i}"),
            Selector::Name(n) => write!(f, "`{n}`"),
        }
    }
}

/// The kind of item a [`Selector`] names, for error messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ItemKind {
    /// A support of the model.
    Support,
    /// An output of the model.
    Output,
    /// A generalized coordinate of the model.
    Coordinate,
}

impl fmt::Display for ItemKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ItemKind::Support => "support",
            ItemKind::Output => "output",
            ItemKind::Coordinate => "coordinate",
        })
    }
}

impl Selector {
    /// The index this selector names among `names`, or the error naming it.
    pub(crate) fn resolve(
        &self,
        kind: ItemKind,
        names: &[Cow<'static, str>],
    ) -> Result<usize, ResponseError> {
        match self {
            Selector::Index(i) if *i < names.len() => Ok(*i),
            Selector::Name(n) => {
                names
                    .iter()
                    .position(|k| k == n)
                    .ok_or_else(|| ResponseError::Unknown {
                        kind,
                        name: self.to_string(),
                        known: owned(names),
                    })
            }
            Selector::Index(_) => Err(ResponseError::Unknown {
                kind,
                name: self.to_string(),
                known: owned(names),
            }),
        }
    }
}

/// A direction of support motion in the model's plane.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// Horizontal, fore-and-aft: the support's variable `x` (column `2 i`).
    X,
    /// Vertical: the support's variable `z` (column `2 i + 1`).
    Z,
}

impl Axis {
    /// Offset of this axis's variable within a support's pair of columns (x: 0, z: 1).
    pub fn offset(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Z => 1,
        }
    }

    /// `"x"` or `"z"`.
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Z => "z",
        }
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Axis {
    type Err = ResponseError;

    /// Parses `x` or `z` (either case).
    ///
    /// ```
    /// use humanvib::response::Axis;
    /// assert_eq!("Z".parse::<Axis>().unwrap(), Axis::Z);
    /// assert!("y".parse::<Axis>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "x" => Ok(Axis::X),
            "z" => Ok(Axis::Z),
            _ => Err(ResponseError::Parse {
                what: "axis",
                text: s.to_string(),
                expected: "`x` (fore-and-aft) or `z` (vertical)",
            }),
        }
    }
}

/// Prescribed support motion: one support, or several moving together (the same
/// displacement at every instant), along one axis.
///
/// ```
/// use humanvib::response::{Axis, Excitation};
///
/// let seat_and_floor = Excitation::new(["seat", "floor"], Axis::Z);
/// assert_eq!(seat_and_floor.supports.len(), 2);
/// let first = Excitation::new([0usize], Axis::X);
/// assert_eq!(first.axis, Axis::X);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Excitation {
    /// The moving supports, by name or index; at least one, none twice.
    pub supports: Vec<Selector>,
    /// The direction of their motion.
    pub axis: Axis,
}

impl Excitation {
    /// The supports `supports` moving together along `axis`.
    pub fn new<I, S>(supports: I, axis: Axis) -> Self
    where
        I: IntoIterator<Item = S>,
        S: Into<Selector>,
    {
        Excitation {
            supports: supports.into_iter().map(Into::into).collect(),
            axis,
        }
    }

    /// The support variables (columns of the support matrices) that move, ascending.
    pub(crate) fn columns(&self, system: &LinearSystem) -> Result<Vec<usize>, ResponseError> {
        if self.supports.is_empty() {
            return Err(ResponseError::NoSupportSelected {
                known: owned(&system.info.supports),
            });
        }
        let mut columns = Vec::with_capacity(self.supports.len());
        for selector in &self.supports {
            let index = selector.resolve(ItemKind::Support, &system.info.supports)?;
            let column = 2 * index + self.axis.offset();
            if columns.contains(&column) {
                return Err(ResponseError::DuplicateSupport {
                    name: system.info.supports[index].to_string(),
                });
            }
            columns.push(column);
        }
        columns.sort_unstable();
        Ok(columns)
    }

    /// The influence vector `e` (2s): 1 on every moving support variable.
    pub(crate) fn vector(&self, system: &LinearSystem) -> Result<Vec<f64>, ResponseError> {
        let mut e = vec![0.0; system.info.support_vars()];
        for c in self.columns(system)? {
            e[c] = 1.0;
        }
        Ok(e)
    }

    /// A label such as `seat.z+floor.z`.
    pub(crate) fn label(&self, system: &LinearSystem) -> Result<String, ResponseError> {
        let names: Vec<String> = self
            .columns(system)?
            .into_iter()
            .map(|c| format!("{}.{}", system.info.supports[c / 2], self.axis))
            .collect();
        Ok(names.join("+"))
    }
}
