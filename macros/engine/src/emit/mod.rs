//! Emission: the Rust items of a checked model, printed from what the earlier stages
//! computed (this stage computes nothing of its own).
//!
//! For a model `Name`: the unit type `Name` with its constants (matrices computed at compile
//! time, `constants`), the parameter struct `NameParams` whose `Default` is the literal values
//! (`params`), the typed names `Name::PARAMETER.k`, `Name::OUTPUT.head_z`, ... (`names`), the
//! generic energy functions (an `Energies` implementation printed from the
//! same graph the compiler interpreted, `energies`), the straight-line mass-and-stiffness code
//! (`mass_stiffness`), the runtime's `Model` trait (`model_impl`), and the model's
//! description (`description`). Generated code names its dependencies only through
//! `::humanvib`, so a user crate needs that one dependency.

mod constants;
mod description;
mod energies;
mod mass_stiffness;
mod model_impl;
mod motion;
mod names;
mod params;

use crate::{Compiled, Family};
use nalgebra::DMatrix;
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

/// The items of every variant of a declaration, and for a family, the family's type.
pub fn emit_family(f: &Family) -> TokenStream {
    let mut out = TokenStream::new();
    // The declaration's text once, on the family's type (or the model's own).
    let home = ident(&f.ident.to_string());
    let source = &f.source;
    out.extend(quote! {
        impl #home {
            /// The declaration as text: what `humanvib::model_file::of_model` compiles at
            /// run time into the same models, to fit or differentiate them by their
            /// parameters.
            pub const SOURCE: &'static str = #source;
        }
    });
    for m in &f.members {
        out.extend(emit(m, &home));
        out.extend(description::emit(&m.model.type_name, &m.description));
    }
    if f.has_options {
        let ty = &f.ident;
        let vis = &f.vis;
        let members = f.members.iter().map(|m| ident(&m.model.type_name));
        let count = f.members.len();
        let doc = if f.doc.is_empty() {
            format!("The family of models `{ty}`: its variants are each their own type.")
        } else {
            f.doc.clone()
        };
        out.extend(quote! {
            #[doc = #doc]
            #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
            #vis struct #ty;

            impl #ty {
                /// Every variant of the family, one per type.
                pub fn variants() -> [&'static dyn ::humanvib::Model; #count] {
                    [#(&#members),*]
                }
            }
        });
    }
    out
}

/// The items of a model that passed every check; `home` is the type whose `SOURCE` holds
/// its declaration's text.
pub fn emit(c: &Compiled, home: &Ident) -> TokenStream {
    let names = Names {
        ty: ident(&c.model.type_name),
        params_ty: format_ident!("{}Params", c.model.type_name),
    };
    let mut out = constants::items(c);
    out.extend(params::items(c, &names));
    out.extend(names::items(c, &names));
    out.extend(energies::items(&c.model, &names));
    out.extend(model_impl::items(&names, home, c.model.nonlinear()));
    out
}

/// The generated types' names.
struct Names {
    /// The model's unit type.
    ty: Ident,
    /// Its parameter struct.
    params_ty: Ident,
}

/// The path of the runtime's items for generated code.
fn private() -> TokenStream {
    quote!(::humanvib::__private)
}

/// An identifier of generated code.
fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

/// An `f64` literal (or constant, for the values without one).
fn f64_lit(v: f64) -> TokenStream {
    if v.is_nan() {
        quote!(f64::NAN)
    } else if v == f64::INFINITY {
        quote!(f64::INFINITY)
    } else if v == f64::NEG_INFINITY {
        quote!(f64::NEG_INFINITY)
    } else {
        let l = Literal::f64_suffixed(v);
        quote!(#l)
    }
}

/// A constant `SMatrix` expression, column by column.
fn matrix(m: &DMatrix<f64>) -> TokenStream {
    let (r, c) = (m.nrows(), m.ncols());
    let cols = (0..c).map(|j| {
        let entries = (0..r).map(|i| f64_lit(m[(i, j)]));
        quote!([#(#entries),*])
    });
    quote! {
        ::humanvib::__private::nalgebra::SMatrix::<f64, #r, #c>::from_array_storage(
            ::humanvib::__private::nalgebra::ArrayStorage::<f64, #r, #c>([#(#cols),*])
        )
    }
}
