//! The parameter struct `NameParams`: its fields, its `Default` (the values the model was
//! written with), and its methods (linearization, values, mass and stiffness).

use super::{Names, f64_lit, ident, mass_stiffness, motion, private};
use crate::Compiled;
use proc_macro2::TokenStream;
use quote::quote;

/// `struct NameParams`, its `Default` and its inherent methods.
pub(super) fn items(c: &Compiled, names: &Names) -> TokenStream {
    let model = &c.model;
    let vis = &c.vis;
    let Names { ty, params_ty } = names;
    let p = private();
    let fields = model.params.iter().map(|p| {
        let f = ident(&p.id.name);
        let doc = format!("`{}`, in {} (SI).", p.id.name, p.unit);
        quote!(#[doc = #doc] pub #f: f64,)
    });
    let defaults = model.params.iter().map(|p| {
        let f = ident(&p.id.name);
        let v = f64_lit(p.si);
        quote!(#f: #v,)
    });
    // (name, value, whether it must be positive), as the runtime checks them.
    let param_checks: Vec<TokenStream> = model
        .params
        .iter()
        .map(|p| {
            let f = ident(&p.id.name);
            let name = &p.id.name;
            let positive = p.dim.must_be_positive();
            quote!((#name, self.#f, #positive))
        })
        .collect();
    let param_values = model.params.iter().map(|p| {
        let f = ident(&p.id.name);
        let name = &p.id.name;
        quote!((#name, self.#f))
    });
    let fields_in_order: Vec<_> = model.params.iter().map(|p| ident(&p.id.name)).collect();
    let count = fields_in_order.len();
    let indices = 0..count;
    let mass_stiffness_body = mass_stiffness::body(c, names, &param_checks);
    let params_doc = format!(
        "Parameters of [`{}`], in SI units; `Default` holds the values the model was written with.",
        model.type_name
    );
    let motion = motion::items(c, names);
    quote! {
        #motion

        #[doc = #params_doc]
        #[derive(Clone, Copy, Debug, PartialEq)]
        #vis struct #params_ty {
            #(#fields)*
        }

        impl ::humanvib::ParameterValues for #params_ty {
            fn to_si(&self) -> ::std::vec::Vec<f64> {
                ::std::vec![#(self.#fields_in_order),*]
            }
        }

        #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
        impl ::core::default::Default for #params_ty {
            fn default() -> Self {
                Self { #(#defaults)* }
            }
        }

        impl #params_ty {
            /// Linearizes the model with these parameter values, through the generated energy
            /// functions, and checks the result as the compiler checked the literal values.
            pub fn linearize(&self) -> ::core::result::Result<::humanvib::LinearSystem, ::humanvib::ModelError> {
                #p::check_parameters(&#ty::INFO, &[#(#param_checks),*])?;
                #p::linearize_checked(self, &#ty::INFO)
            }

            /// The outputs `y(q, u)` with these parameter values, nonlinear (as written),
            /// in the order of the model's outputs; see [`::humanvib::Model::outputs_at`].
            pub fn outputs_at(
                &self,
                q: &[f64],
                u: &[f64],
            ) -> ::core::result::Result<::std::vec::Vec<f64>, ::humanvib::motion::StateError> {
                #p::outputs_checked(self, &#ty::INFO, q, u)
            }

            /// The mechanical energy `T` and `V` at `state` with these parameter values,
            /// exactly as written; see [`::humanvib::motion::Energy`].
            pub fn energy(
                &self,
                state: &::humanvib::motion::MotionState<'_>,
            ) -> ::core::result::Result<::humanvib::motion::Energy, ::humanvib::motion::StateError> {
                #p::energy_checked(self, &#ty::INFO, state)
            }

            /// The power flows at `state` with the coordinates' accelerations `qdd`, with
            /// these parameter values; see [`::humanvib::power::Power`].
            pub fn power(
                &self,
                state: &::humanvib::motion::MotionState<'_>,
                qdd: &[f64],
            ) -> ::core::result::Result<::humanvib::power::Power, ::humanvib::motion::StateError> {
                #p::power_checked(self, &#ty::INFO, state, qdd)
            }

            /// The parameters as (name, value in SI), in the model's declaration order.
            pub fn values(&self) -> ::std::vec::Vec<(&'static str, f64)> {
                ::std::vec![#(#param_values),*]
            }

            /// The parameters from their values (SI) in the model's declaration order, as a
            /// fit reports them (`FitReport::values`); `None` unless there is one value per
            /// parameter.
            pub fn from_values(values: &[f64]) -> ::core::option::Option<Self> {
                if values.len() != #count {
                    return ::core::option::Option::None;
                }
                ::core::option::Option::Some(Self { #(#fields_in_order: values[#indices],)* })
            }

            /// The mass and stiffness matrices with these parameter values, checked: what
            /// natural frequencies need, from straight-line code specialized to the operating
            /// point at compile time (no dual numbers, no support couplings or outputs). The
            /// matrices equal those of [`linearize`](Self::linearize) to rounding, and its
            /// errors are `linearize`'s; see [`::humanvib::MassStiffness`].
            #[allow(
                unused_mut, clippy::excessive_precision, clippy::unreadable_literal,
                clippy::neg_multiply, clippy::double_neg, clippy::identity_op
            )]
            pub fn mass_and_stiffness(&self) -> ::core::result::Result<::humanvib::MassStiffness, ::humanvib::ModelError> {
                #mass_stiffness_body
            }
        }
    }
}
