//! A model's parameter values as a sensitivity or a fit takes them: by name, in a generated
//! model's parameter struct (`NameParams { k: 50e3, ..Default::default() }`), or in
//! declaration order for a model file (`[f64]`).

/// Parameter values, SI: a generated model's `NameParams` (by name), or a slice, array or
/// vector of one value per parameter in declaration order (a model file's; a count that
/// is not the model's is refused where they are used, not here).
///
/// ```
/// use humanvib::{human_model, ParameterValues};
///
/// human_model! {
///     pub model Bouncer {
///         parameters { m = 70 kg; k = 35 kN/m; }
///         coordinates { z }
///         supports { floor }
///         bodies { body: point(m) at (0 m, z); }
///         springs { k: body.z - floor.z; }
///     }
/// }
///
/// let heavier = BouncerParams { m: 90.0, ..Default::default() };
/// assert_eq!(heavier.to_si(), [90.0, 35e3]);
/// assert_eq!([90.0, 35e3].to_si(), heavier.to_si());
/// ```
pub trait ParameterValues {
    /// The values, SI, one per parameter in the model's declaration order.
    fn to_si(&self) -> Vec<f64>;
}

impl ParameterValues for [f64] {
    fn to_si(&self) -> Vec<f64> {
        self.to_vec()
    }
}

impl<const N: usize> ParameterValues for [f64; N] {
    fn to_si(&self) -> Vec<f64> {
        self.to_vec()
    }
}

impl ParameterValues for Vec<f64> {
    fn to_si(&self) -> Vec<f64> {
        self.clone()
    }
}
