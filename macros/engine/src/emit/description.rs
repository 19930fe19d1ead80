//! Emission of a model's [`Description`]: an associated function `describe()` on the
//! model's type (the trait method `Model::describe` calls it) that reads the description
//! back from one string literal ([`Description::to_text`]). One literal costs the macro and
//! the compiler far less than the same data written out as nested struct literals.

use crate::description::Description;
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// `impl Type { pub fn describe() -> Description }` for the model type named `type_name`.
pub fn emit(type_name: &str, d: &Description) -> TokenStream {
    let ty = Ident::new(type_name, Span::call_site());
    let text = Literal::string(&d.to_text());
    quote! {
        impl #ty {
            /// The model's own description: its bodies (where they sit at the operating point
            /// and how they move with the coordinates), its springs, dampers and supports.
            pub fn describe() -> ::humanvib::Description {
                ::humanvib::Description::from_text(#text)
                    .expect("the model compiler writes a description that reads back")
            }
        }
    }
}
