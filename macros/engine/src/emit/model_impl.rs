//! The runtime's `Model` trait for the model's unit type, and the hook through which its
//! sensitivities and fits compile its declaration again at run time, once.

use super::Names;
use proc_macro2::{Ident, TokenStream};
use quote::quote;

/// `impl ::humanvib::Model for Name`: its constants, its default linearization and
/// its nonlinear equations of motion, outputs and energy with the default parameters.
///
/// A model with a nonlinear spring also gives its springs' stretches and laws
/// (`springs_at`), which a simulation watches for contacts and end stops.
pub(super) fn items(names: &Names, home: &Ident, nonlinear: bool) -> TokenStream {
    let Names { ty, params_ty } = names;
    let springs_at = if nonlinear {
        quote! {
            fn springs_at(
                &self,
                q: &[f64],
                u: &[f64],
            ) -> ::core::result::Result<
                ::std::vec::Vec<(f64, ::humanvib::__private::SpringLaw)>,
                ::humanvib::motion::StateError,
            > {
                ::humanvib::__private::springs_checked(
                    &<#params_ty as ::core::default::Default>::default(),
                    &#ty::INFO,
                    q,
                    u,
                )
            }
        }
    } else {
        TokenStream::new()
    };
    quote! {
        impl ::humanvib::__private::Generated for #ty {
            type Params = #params_ty;
            fn recompiled(&self) -> &'static ::humanvib::__private::Recompiled {
                static RECOMPILED: ::humanvib::__private::Recompiled =
                    ::humanvib::__private::Recompiled::new();
                &RECOMPILED
            }
        }

        impl ::humanvib::Model for #ty {
            fn info(&self) -> &::humanvib::ModelInfo {
                static INFO: ::humanvib::ModelInfo = #ty::INFO;
                &INFO
            }
            fn source(&self) -> ::core::option::Option<&str> {
                ::core::option::Option::Some(#home::SOURCE)
            }
            fn describe(&self) -> ::humanvib::Description { #ty::describe() }
            fn linear_system(&self) -> ::humanvib::LinearSystem {
                ::humanvib::__private::linear_system_from_constants(
                    &#ty::INFO,
                    [
                        #ty::MASS.as_slice(),
                        #ty::STIFFNESS.as_slice(),
                        #ty::DAMPING.as_slice(),
                        #ty::SUPPORT_MASS.as_slice(),
                        #ty::SUPPORT_STIFFNESS.as_slice(),
                        #ty::SUPPORT_DAMPING.as_slice(),
                        #ty::SUPPORT_MASS_UU.as_slice(),
                        #ty::SUPPORT_STIFFNESS_UU.as_slice(),
                        #ty::SUPPORT_DAMPING_UU.as_slice(),
                    ],
                    #ty::OUTPUT_COORDINATES.as_slice(),
                    #ty::OUTPUT_SUPPORTS.as_slice(),
                )
            }
            fn linearize_default(&self) -> ::core::result::Result<::humanvib::LinearSystem, ::humanvib::ModelError> {
                <#params_ty as ::core::default::Default>::default().linearize()
            }
            fn motion(
                &self,
                state: &::humanvib::motion::MotionState<'_>,
            ) -> ::core::result::Result<::humanvib::motion::Motion, ::humanvib::motion::StateError> {
                <#params_ty as ::core::default::Default>::default().motion(state)
            }
            fn motion_into(
                &self,
                state: &::humanvib::motion::MotionState<'_>,
                mass: &mut ::humanvib::nalgebra::DMatrix<f64>,
                force: &mut ::humanvib::nalgebra::DVector<f64>,
            ) -> ::core::result::Result<(), ::humanvib::motion::StateError> {
                <#params_ty as ::core::default::Default>::default().motion_into(state, mass, force)
            }
            fn outputs_at(
                &self,
                q: &[f64],
                u: &[f64],
            ) -> ::core::result::Result<::std::vec::Vec<f64>, ::humanvib::motion::StateError> {
                <#params_ty as ::core::default::Default>::default().outputs_at(q, u)
            }
            fn energy(
                &self,
                state: &::humanvib::motion::MotionState<'_>,
            ) -> ::core::result::Result<::humanvib::motion::Energy, ::humanvib::motion::StateError> {
                <#params_ty as ::core::default::Default>::default().energy(state)
            }
            fn power(
                &self,
                state: &::humanvib::motion::MotionState<'_>,
                qdd: &[f64],
            ) -> ::core::result::Result<::humanvib::power::Power, ::humanvib::motion::StateError> {
                <#params_ty as ::core::default::Default>::default().power(state, qdd)
            }
            #springs_at
        }
    }
}
