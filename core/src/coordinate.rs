//! The kinds of generalized coordinates.

/// The kind of a generalized coordinate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CoordinateKind {
    /// A translation, in metres.
    Length,
    /// A rotation, in radians.
    Angle,
}

impl CoordinateKind {
    /// `"length"` or `"angle"`.
    pub fn as_str(self) -> &'static str {
        match self {
            CoordinateKind::Length => "length",
            CoordinateKind::Angle => "angle",
        }
    }
    /// The SI unit of the coordinate (`m` or `rad`).
    pub fn unit(self) -> &'static str {
        match self {
            CoordinateKind::Length => "m",
            CoordinateKind::Angle => "rad",
        }
    }
    /// The SI unit of a generalized force on the coordinate (`N` or `N*m`).
    pub fn force_unit(self) -> &'static str {
        match self {
            CoordinateKind::Length => "N",
            CoordinateKind::Angle => "N*m",
        }
    }
    /// The SI unit of a diagonal stiffness on the coordinate (`N/m` or `N*m/rad`).
    pub fn stiffness_unit(self) -> &'static str {
        match self {
            CoordinateKind::Length => "N/m",
            CoordinateKind::Angle => "N*m/rad",
        }
    }
}
