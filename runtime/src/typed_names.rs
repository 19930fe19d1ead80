//! Typed names of a model's items: what `human_model!` generates for each of a model's
//! parameters, coordinates, supports and outputs (`Model::PARAMETER.k`,
//! `Model::COORDINATE.z`, `Model::SUPPORT.seat`, `Model::OUTPUT.head_z`), so that a
//! misspelt name is a compile error instead of a refusal at run time.
//!
//! Every API that takes a name takes these as it takes a string (a [`Selector`], or
//! `AsRef<str>`): a model read from a file at run time keeps its names as strings.
//!
//! ```
//! use humanvib::response::{Axis, Excitation, Quantity, Selector};
//! use humanvib::{human_model, Model};
//!
//! human_model! {
//!     pub model Cushion {
//!         parameters { m = 60 kg; k = 60 kN/m; }
//!         gravity 9.81 m/s^2 along -z;
//!         coordinates { z }
//!         supports { seat }
//!         bodies { body: point(m) at (0 m, z); }
//!         springs { k: body.z - seat.z; }
//!         outputs { body_z: body.z; }
//!     }
//! }
//!
//! let seat = Excitation::new([Cushion::SUPPORT.seat], Axis::Z);
//! assert_eq!(seat, Excitation::new(["seat"], Axis::Z));
//! let t = Quantity::Transmissibility { output: Cushion::OUTPUT.body_z.into() };
//! assert_eq!(t, Quantity::Transmissibility { output: Selector::from("body_z") });
//! assert_eq!(Cushion.linear_system().output(Cushion::OUTPUT.body_z), Some(0));
//! assert_eq!(Cushion::PARAMETER.k.as_str(), "k");
//! ```

use crate::response::Selector;
use std::fmt;

/// One typed-name type: a `&'static str` that converts into a [`Selector`] and reads as a
/// `str`.
macro_rules! typed_name {
    ($(#[$doc:meta])* $ty:ident, $kind:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub struct $ty(&'static str);

        impl $ty {
            #[doc = concat!("The ", $kind, " called `name`. `human_model!` makes these for its ",
                "models' names; one made by hand names whatever it says, and a name the model ",
                "does not have is refused where it is used, as a string would be.")]
            pub const fn new(name: &'static str) -> Self {
                $ty(name)
            }

            #[doc = concat!("The ", $kind, "'s name.")]
            pub const fn as_str(self) -> &'static str {
                self.0
            }
        }

        impl AsRef<str> for $ty {
            fn as_ref(&self) -> &str {
                self.0
            }
        }

        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.0)
            }
        }

        impl From<$ty> for Selector {
            fn from(name: $ty) -> Self {
                Selector::Name(name.0.to_string())
            }
        }

        impl From<$ty> for String {
            fn from(name: $ty) -> Self {
                name.0.to_string()
            }
        }
    };
}

typed_name!(
    /// The name of one of a model's parameters (`Model::PARAMETER.k`): what a sensitivity
    /// is taken with respect to and a fit frees.
    ParameterName,
    "parameter"
);
typed_name!(
    /// The name of one of a model's generalized coordinates (`Model::COORDINATE.z`): where
    /// a force is applied, a simulation's initial value.
    CoordinateName,
    "coordinate"
);
typed_name!(
    /// The name of one of a model's supports (`Model::SUPPORT.seat`): what moves in an
    /// [`Excitation`](crate::response::Excitation).
    SupportName,
    "support"
);
typed_name!(
    /// The name of one of a model's outputs (`Model::OUTPUT.head_z`): what a
    /// transmissibility is of.
    OutputName,
    "output"
);
