//! What a model's energies are, for the linearization: the trait the interpreter and
//! generated code implement, and the state it is evaluated at.

use crate::spring_law::SpringLaw;
use num_dual::DualNum;

/// The state the energies are evaluated at: coordinates, their rates, support displacements
/// and their rates.
pub struct State<'a, D> {
    /// Generalized coordinates.
    pub q: &'a [D],
    /// Their rates.
    pub qd: &'a [D],
    /// Support displacements (x, z per support).
    pub u: &'a [D],
    /// Their rates.
    pub ud: &'a [D],
}

/// The energies of a model, generic over the number type. Implemented by the engine's
/// interpreter at compile time and by the code `human_model!` generates, at run time.
pub trait Energies {
    /// Kinetic energy T(q, q', u, u').
    fn kinetic<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D;
    /// Dissipation function D(q', u'; q) = sum 1/2 c s'^2.
    fn dissipation<D: DualNum<Primitive = f64>>(&self, s: &State<'_, D>) -> D;
    /// Potential energy of gravity V_g(q, u).
    fn gravity<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> D;
    /// The springs' stretches s_i(q, u).
    fn stretches<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D>;
    /// The springs' constants, SI.
    fn spring_constants(&self) -> Vec<f64>;
    /// The springs' laws ([`SpringLaw`]): by default each linear with its constant.
    fn spring_laws(&self) -> Vec<SpringLaw> {
        self.spring_constants()
            .into_iter()
            .map(SpringLaw::linear)
            .collect()
    }
    /// The outputs y_i(q, u).
    fn outputs<D: DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> Vec<D>;
}
