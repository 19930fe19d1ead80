//! Physical dimensions and the unit symbols of the model language.
//!
//! Everything inside the engine is SI. A dimension is a vector of exponents of mass, length,
//! time and plane angle. The angle is tracked as its own base so that the engine can tell a
//! torsional spring (N*m/rad) from a translational one (N/m) and refuse the sine of a length.

use std::fmt;

/// Exponents of mass, length, time and angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Dim {
    /// Exponent of mass (kg).
    pub mass: i8,
    /// Exponent of length (m).
    pub length: i8,
    /// Exponent of time (s).
    pub time: i8,
    /// Exponent of plane angle (rad).
    pub angle: i8,
}

impl Dim {
    /// A pure number.
    pub const NONE: Dim = Dim::new(0, 0, 0, 0);
    /// kg
    pub const MASS: Dim = Dim::new(1, 0, 0, 0);
    /// m
    pub const LENGTH: Dim = Dim::new(0, 1, 0, 0);
    /// s
    pub const TIME: Dim = Dim::new(0, 0, 1, 0);
    /// rad
    pub const ANGLE: Dim = Dim::new(0, 0, 0, 1);
    /// N = kg*m/s^2
    pub const FORCE: Dim = Dim::new(1, 1, -2, 0);
    /// N*m (torque, and energy)
    pub const TORQUE: Dim = Dim::new(1, 2, -2, 0);
    /// m/s^2
    pub const ACCELERATION: Dim = Dim::new(0, 1, -2, 0);
    /// kg*m^2
    pub const INERTIA: Dim = Dim::new(1, 2, 0, 0);
    /// N/m
    pub const STIFFNESS: Dim = Dim::new(1, 0, -2, 0);
    /// N*m/rad
    pub const TORSIONAL_STIFFNESS: Dim = Dim::new(1, 2, -2, -1);
    /// N*s/m
    pub const DAMPING: Dim = Dim::new(1, 0, -1, 0);
    /// N*m*s/rad
    pub const TORSIONAL_DAMPING: Dim = Dim::new(1, 2, -1, -1);

    /// A dimension from its exponents.
    pub const fn new(mass: i8, length: i8, time: i8, angle: i8) -> Dim {
        Dim {
            mass,
            length,
            time,
            angle,
        }
    }

    /// The product of two dimensions.
    pub fn times(self, o: Dim) -> Dim {
        Dim::new(
            self.mass.saturating_add(o.mass),
            self.length.saturating_add(o.length),
            self.time.saturating_add(o.time),
            self.angle.saturating_add(o.angle),
        )
    }

    /// The quotient of two dimensions.
    pub fn per(self, o: Dim) -> Dim {
        self.times(o.powi(-1))
    }

    /// An integer power.
    pub fn powi(self, n: i32) -> Dim {
        let p = |e: i8| (e as i64 * n as i64).clamp(i8::MIN as i64, i8::MAX as i64) as i8;
        Dim::new(p(self.mass), p(self.length), p(self.time), p(self.angle))
    }

    /// The square root, if every exponent is even.
    pub fn sqrt(self) -> Option<Dim> {
        let h = |e: i8| (e % 2 == 0).then_some(e / 2);
        Some(Dim::new(
            h(self.mass)?,
            h(self.length)?,
            h(self.time)?,
            h(self.angle)?,
        ))
    }

    /// The SI unit a generalized force on a coordinate of this dimension has
    /// (N for a length, N*m for an angle).
    pub fn generalized_force(self) -> Dim {
        // Energy per unit of the coordinate; the radian of a torque is dropped by convention.
        let energy_per = Dim::TORQUE.per(self);
        if self == Dim::ANGLE {
            Dim::TORQUE
        } else {
            energy_per
        }
    }

    /// Whether a parameter of this dimension must be positive: masses, lengths, inertias
    /// and spring and damper constants.
    pub fn must_be_positive(self) -> bool {
        [
            Dim::MASS,
            Dim::LENGTH,
            Dim::INERTIA,
            Dim::STIFFNESS,
            Dim::TORSIONAL_STIFFNESS,
            Dim::DAMPING,
            Dim::TORSIONAL_DAMPING,
        ]
        .contains(&self)
    }

    /// The unit of a linear spring constant acting on a stretch of this dimension.
    pub fn spring_constant(self) -> Dim {
        if self == Dim::ANGLE {
            Dim::TORSIONAL_STIFFNESS
        } else {
            Dim::TORQUE.per(self.powi(2))
        }
    }

    /// The unit of a linear damping constant acting on a stretch of this dimension.
    pub fn damper_constant(self) -> Dim {
        self.spring_constant().times(Dim::TIME)
    }
}

impl fmt::Display for Dim {
    /// Prints the dimension as the SI unit people write: `N/m`, `N*m/rad`, `kg*m^2`, ...
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (d, name) in NAMED {
            if d == self {
                return f.write_str(name);
            }
        }
        if *self == Dim::NONE {
            return f.write_str("1 (a pure number)");
        }
        let mut num = Vec::new();
        let mut den = Vec::new();
        for (e, s) in [
            (self.mass, "kg"),
            (self.length, "m"),
            (self.time, "s"),
            (self.angle, "rad"),
        ] {
            let part = |e: i8| {
                if e == 1 {
                    s.to_string()
                } else {
                    format!("{s}^{e}")
                }
            };
            if e > 0 {
                num.push(part(e));
            } else if e < 0 {
                den.push(part(-e));
            }
        }
        let n = if num.is_empty() {
            "1".to_string()
        } else {
            num.join("*")
        };
        if den.is_empty() {
            f.write_str(&n)
        } else {
            write!(f, "{n}/{}", den.join("/"))
        }
    }
}

const NAMED: &[(Dim, &str)] = &[
    (Dim::MASS, "kg"),
    (Dim::LENGTH, "m"),
    (Dim::TIME, "s"),
    (Dim::ANGLE, "rad"),
    (Dim::FORCE, "N"),
    (Dim::TORQUE, "N*m"),
    (Dim::ACCELERATION, "m/s^2"),
    (Dim::INERTIA, "kg*m^2"),
    (Dim::STIFFNESS, "N/m"),
    (Dim::TORSIONAL_STIFFNESS, "N*m/rad"),
    (Dim::DAMPING, "N*s/m"),
    (Dim::TORSIONAL_DAMPING, "N*m*s/rad"),
];

/// A unit symbol: its factor to SI and its dimension.
#[derive(Clone, Copy, Debug)]
pub struct UnitSymbol {
    /// The symbol as written, e.g. `kN`.
    pub symbol: &'static str,
    /// Multiply a value in this unit by this to get SI.
    pub factor: f64,
    /// Its dimension.
    pub dim: Dim,
}

const fn u(symbol: &'static str, factor: f64, dim: Dim) -> UnitSymbol {
    UnitSymbol {
        symbol,
        factor,
        dim,
    }
}

/// Every unit symbol the language knows.
pub const UNITS: &[UnitSymbol] = &[
    u("kg", 1.0, Dim::MASS),
    u("m", 1.0, Dim::LENGTH),
    u("cm", 1e-2, Dim::LENGTH),
    u("mm", 1e-3, Dim::LENGTH),
    u("km", 1e3, Dim::LENGTH),
    u("s", 1.0, Dim::TIME),
    u("ms", 1e-3, Dim::TIME),
    u("min", 60.0, Dim::TIME),
    u("Hz", 1.0, Dim::new(0, 0, -1, 0)),
    u("N", 1.0, Dim::FORCE),
    u("kN", 1e3, Dim::FORCE),
    u("MN", 1e6, Dim::FORCE),
    u("J", 1.0, Dim::TORQUE),
    u("rad", 1.0, Dim::ANGLE),
    u("deg", std::f64::consts::PI / 180.0, Dim::ANGLE),
];

/// Percent: a pure number in hundredths (written after a number, `20 %`).
pub const PERCENT: UnitSymbol = u("%", 0.01, Dim::NONE);

/// Looks a unit symbol up.
pub fn lookup(symbol: &str) -> Option<UnitSymbol> {
    UNITS.iter().copied().find(|u| u.symbol == symbol)
}

/// `grams` grams written in kilograms, as a user would write it: `5.5e-3` for 5.5 (the
/// number as written, in thousandths) below 100 g, `0.25` for 250 from 100 g on.
pub fn grams_in_kg(grams: f64) -> String {
    if grams.abs() >= 100.0 {
        format!("{}", grams / 1000.0)
    } else {
        format!("{grams}e-3")
    }
}

/// Whether `name` is a unit symbol (such names are not allowed as model names).
pub fn is_unit_symbol(name: &str) -> bool {
    lookup(name).is_some()
}

/// The list of unit symbols, for help texts.
pub fn symbol_list() -> String {
    UNITS
        .iter()
        .map(|u| u.symbol)
        .chain(["% (a pure number)"])
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_and_names() {
        let n_per_m = Dim::FORCE.per(Dim::LENGTH);
        assert_eq!(n_per_m, Dim::STIFFNESS);
        assert_eq!(n_per_m.to_string(), "N/m");
        assert_eq!(Dim::TORQUE.per(Dim::ANGLE).to_string(), "N*m/rad");
        assert_eq!(Dim::new(0, 3, -1, 0).to_string(), "m^3/s");
        assert_eq!(Dim::LENGTH.spring_constant(), Dim::STIFFNESS);
        assert_eq!(Dim::ANGLE.spring_constant(), Dim::TORSIONAL_STIFFNESS);
        assert_eq!(Dim::LENGTH.generalized_force(), Dim::FORCE);
        assert_eq!(Dim::ANGLE.generalized_force(), Dim::TORQUE);
        assert_eq!(Dim::LENGTH.damper_constant(), Dim::DAMPING);
        assert_eq!(Dim::INERTIA.sqrt(), None);
        assert_eq!(Dim::LENGTH.powi(2).sqrt(), Some(Dim::LENGTH));
    }

    #[test]
    fn grams_are_written_in_kilograms() {
        assert_eq!(grams_in_kg(5.5), "5.5e-3");
        assert_eq!(grams_in_kg(250.0), "0.25");
        assert_eq!(grams_in_kg(70000.0), "70");
        assert_eq!(grams_in_kg(-5.5), "-5.5e-3");
    }

    #[test]
    fn factors() {
        assert_eq!(lookup("kN").unwrap().factor, 1000.0);
        assert!((lookup("deg").unwrap().factor * 180.0 - std::f64::consts::PI).abs() < 1e-15);
        assert!(lookup("furlong").is_none());
    }
}
