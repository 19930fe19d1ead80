//! The model's typed names: one struct per kind of name (parameters, coordinates, supports,
//! outputs) whose fields are the model's names, and a constant of each on the model's
//! type, so that `Name::OUTPUT.head_z` is checked by the Rust compiler and a misspelt one
//! is a compile error listing the names there are.

use super::{Names, ident};
use crate::Compiled;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// `struct NameParameterNames { .. }` and the three others, and `Name::PARAMETER`,
/// `Name::COORDINATE`, `Name::SUPPORT`, `Name::OUTPUT`.
pub(super) fn items(c: &Compiled, names: &Names) -> TokenStream {
    let model = &c.model;
    let params: Vec<&str> = model.params.iter().map(|p| p.id.name.as_str()).collect();
    let coords: Vec<&str> = model.coords.iter().map(|c| c.id.name.as_str()).collect();
    let supports: Vec<&str> = model.supports.iter().map(|s| s.name.as_str()).collect();
    let outputs: Vec<&str> = model.outputs.iter().map(|o| o.id.name.as_str()).collect();
    let kinds = [
        ("Parameter", "PARAMETER", "parameters", &params),
        ("Coordinate", "COORDINATE", "coordinates", &coords),
        ("Support", "SUPPORT", "supports", &supports),
        ("Output", "OUTPUT", "outputs", &outputs),
    ];
    let mut out = TokenStream::new();
    for (kind, constant, plural, list) in kinds {
        out.extend(kind_items(c, names, (kind, constant, plural), list));
    }
    out
}

/// The struct of one kind's names and its constant on the model's type.
fn kind_items(
    c: &Compiled,
    names: &Names,
    (kind, constant, plural): (&str, &str, &str),
    list: &[&str],
) -> TokenStream {
    let (vis, ty) = (&c.vis, &names.ty);
    let struct_ty = format_ident!("{}{}Names", ty, kind);
    let name_ty = format_ident!("{}Name", kind);
    let constant = ident(constant);
    let fields: Vec<_> = list.iter().map(|n| ident(n)).collect();
    let field_docs = list.iter().map(|n| format!("`{n}`"));
    let listed = if list.is_empty() {
        format!("[`{ty}`] has no {plural}.")
    } else {
        let quoted: Vec<String> = list.iter().map(|n| format!("`{n}`")).collect();
        format!("[`{ty}`]'s {plural}: {}.", quoted.join(", "))
    };
    let struct_doc = format!(
        "The typed names of {listed} Read them from [`{ty}::{constant}`]; a misspelt one \
         is a compile error."
    );
    let const_doc = format!("The typed names of the model's {plural}: {listed}");
    quote! {
        #[doc = #struct_doc]
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[allow(non_snake_case)]
        #vis struct #struct_ty {
            #(#[doc = #field_docs] pub #fields: ::humanvib::#name_ty,)*
        }

        impl #ty {
            #[doc = #const_doc]
            pub const #constant: #struct_ty = #struct_ty {
                #(#fields: ::humanvib::#name_ty::new(#list),)*
            };
        }
    }
}
