//! Emission of a model's [`Description`]: an associated function `describe()` on the
//! model's type that builds it at run time (the trait method `Model::describe` calls it).

use crate::description::{
    Anchor, BodyDescription, BodyKind, Component, Description, ElementDescription, ElementKind,
    JointDescription, JointKind, Read,
};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// `impl Type { pub fn describe() -> Description }` for the model type named `type_name`.
pub fn emit(type_name: &str, d: &Description) -> TokenStream {
    let ty = Ident::new(type_name, Span::call_site());
    let p = quote!(::humanvib::description);
    let bodies = d.bodies.iter().map(body);
    let springs = d.springs.iter().map(element);
    let dampers = d.dampers.iter().map(element);
    let supports = &d.supports;
    quote! {
        #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
        impl #ty {
            /// The model's own description: its bodies (where they sit at the operating point
            /// and how they move with the coordinates), its springs, dampers and supports.
            pub fn describe() -> #p::Description {
                #p::Description {
                    bodies: ::std::vec![#(#bodies),*],
                    springs: ::std::vec![#(#springs),*],
                    dampers: ::std::vec![#(#dampers),*],
                    supports: ::std::vec![#(::std::string::String::from(#supports)),*],
                }
            }
        }
    }
}

fn num(v: f64) -> TokenStream {
    if v.is_nan() {
        quote!(f64::NAN)
    } else if v.is_infinite() {
        if v > 0.0 {
            quote!(f64::INFINITY)
        } else {
            quote!(f64::NEG_INFINITY)
        }
    } else {
        let l = Literal::f64_suffixed(v);
        quote!(#l)
    }
}

fn numbers(v: &[f64]) -> TokenStream {
    let v = v.iter().map(|&x| num(x));
    quote!(::std::vec![#(#v),*])
}

fn body(b: &BodyDescription) -> TokenStream {
    let p = quote!(::humanvib::description);
    let name = &b.name;
    let kind = match b.kind {
        BodyKind::Point => quote!(#p::BodyKind::Point),
        BodyKind::Rigid { inertia } => {
            let i = num(inertia);
            quote!(#p::BodyKind::Rigid { inertia: #i })
        }
    };
    let (mass, x, z, angle) = (num(b.mass), num(b.x), num(b.z), num(b.angle));
    let (dx, dz, dangle) = (numbers(&b.dx), numbers(&b.dz), numbers(&b.dangle));
    let joint = match &b.joint {
        Some(j) => {
            let j = joint(j);
            quote!(::core::option::Option::Some(#j))
        }
        None => quote!(::core::option::Option::None),
    };
    let support = match b.support {
        Some(s) => quote!(::core::option::Option::Some(#s)),
        None => quote!(::core::option::Option::None),
    };
    quote! {
        #p::BodyDescription {
            name: ::std::string::String::from(#name),
            mass: #mass,
            kind: #kind,
            x: #x,
            z: #z,
            angle: #angle,
            dx: #dx,
            dz: #dz,
            dangle: #dangle,
            joint: #joint,
            support: #support,
        }
    }
}

fn joint(j: &JointDescription) -> TokenStream {
    let p = quote!(::humanvib::description);
    let name = &j.name;
    let kind = match j.kind {
        JointKind::Pin => quote!(#p::JointKind::Pin),
        JointKind::Slider => quote!(#p::JointKind::Slider),
    };
    let parent = match j.parent {
        Anchor::Body(i) => quote!(#p::Anchor::Body(#i)),
        Anchor::Support(i) => quote!(#p::Anchor::Support(#i)),
    };
    let coordinate = j.coordinate;
    let hinge = match j.hinge {
        Some((x, z)) => {
            let (x, z) = (num(x), num(z));
            quote!(::core::option::Option::Some((#x, #z)))
        }
        None => quote!(::core::option::Option::None),
    };
    quote! {
        #p::JointDescription {
            name: ::std::string::String::from(#name),
            kind: #kind,
            parent: #parent,
            coordinate: #coordinate,
            hinge: #hinge,
        }
    }
}

fn element(e: &ElementDescription) -> TokenStream {
    let p = quote!(::humanvib::description);
    let name = &e.name;
    let kind = match e.kind {
        ElementKind::Translational => quote!(#p::ElementKind::Translational),
        ElementKind::Torsional => quote!(#p::ElementKind::Torsional),
    };
    let (constant, stretch, gradient) = (num(e.constant), num(e.stretch), numbers(&e.gradient));
    let component = |c: Component| match c {
        Component::X => quote!(#p::Component::X),
        Component::Z => quote!(#p::Component::Z),
        Component::Angle => quote!(#p::Component::Angle),
    };
    let reads = e.reads.iter().map(|r| match *r {
        Read::Body(b, c) => {
            let c = component(c);
            quote!(#p::Read::Body(#b, #c))
        }
        Read::Support(s, c) => {
            let c = component(c);
            quote!(#p::Read::Support(#s, #c))
        }
        Read::Coordinate(k) => quote!(#p::Read::Coordinate(#k)),
    });
    quote! {
        #p::ElementDescription {
            name: ::std::string::String::from(#name),
            kind: #kind,
            constant: #constant,
            stretch: #stretch,
            gradient: #gradient,
            reads: ::std::vec![#(#reads),*],
        }
    }
}
