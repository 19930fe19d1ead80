//! The body of `mass_and_stiffness()`: the specialized graph (see `specialize`) printed as
//! straight-line `f64` code, or, for a model too large to specialize, the full
//! linearization.

use super::{Names, f64_lit, ident, private};
use crate::Compiled;
use crate::specialize::MassStiffnessCode;
use crate::tape::{NodeId, Op};
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

/// The method's body: checks, then the parts filled by straight-line code and checked.
pub(super) fn body(c: &Compiled, names: &Names, param_checks: &[TokenStream]) -> TokenStream {
    let ty = &names.ty;
    let p = private();
    let Some(code) = &c.mass_stiffness else {
        // Too large to specialize: the full linearization.
        return quote! {
            self.linearize().map(|sys| ::humanvib::MassStiffness::from(&sys))
        };
    };
    let n = c.model.dof();
    let nk = c.model.springs.len();
    let nd = c.model.dampers.len();
    let fill = fill(c, code);
    quote! {
        #p::check_parameters(&#ty::INFO, &[#(#param_checks),*])?;
        let mut parts = #p::MassStiffnessParts::zeros(#n, #nk, #nd);
        #fill
        #p::mass_stiffness_checked(&#ty::INFO, parts, || self.linearize())
    }
}

/// Straight-line `f64` code that fills a `MassStiffnessParts` named `parts` from the
/// specialized graph.
fn fill(c: &Compiled, code: &MassStiffnessCode) -> TokenStream {
    let mut out = statements(c, code);
    let v = |n: NodeId| format_ident!("s{}", n);
    let sym = |field: Ident, entries: &[(usize, usize, NodeId)]| {
        let mut t = TokenStream::new();
        for &(i, j, n) in entries {
            let x = v(n);
            t.extend(quote!(parts.#field[(#i, #j)] = #x;));
            if i != j {
                t.extend(quote!(parts.#field[(#j, #i)] = #x;));
            }
        }
        t
    };
    out.extend(sym(ident("mass"), &code.mass));
    out.extend(sym(ident("damping"), &code.damping));
    out.extend(sym(ident("gravity_hessian"), &code.gravity_hessian));
    for &(i, n) in &code.gravity_gradient {
        let x = v(n);
        out.extend(quote!(parts.gravity_gradient[#i] = #x;));
    }
    for (k, &n) in code.spring_constants.iter().enumerate() {
        let x = v(n);
        out.extend(quote!(parts.spring_constants[#k] = #x;));
    }
    for (k, &n) in code.damper_constants.iter().enumerate() {
        let x = v(n);
        out.extend(quote!(parts.damper_constants[#k] = #x;));
    }
    for &(s, i, n) in &code.stretch_gradients {
        let x = v(n);
        out.extend(quote!(parts.stretch_gradients[(#s, #i)] = #x;));
    }
    for &(s, i, j, n) in &code.stretch_hessians {
        let x = v(n);
        out.extend(quote!(parts.stretch_hessians.push((#s, #i, #j, #x));));
    }
    for (k, &n) in code.stretch_values.iter().enumerate() {
        let x = v(n);
        out.extend(quote!(parts.stretch_values[#k] = #x;));
    }
    let settle = code.settle;
    let linear = &code.linear;
    out.extend(quote!(parts.settle = #settle; parts.linear = ::std::vec![#(#linear),*];));
    out
}

/// `let sN: f64 = ...;` for every node the parts read, in graph order.
fn statements(c: &Compiled, code: &MassStiffnessCode) -> TokenStream {
    let tape = &code.tape;
    let need = tape.needed(&code.roots());
    let v = |n: NodeId| format_ident!("s{}", n);
    let mut out = TokenStream::new();
    for (i, op) in tape.ops().iter().enumerate() {
        if !need[i] {
            continue;
        }
        let me = v(i as NodeId);
        let e = match *op {
            Op::Const(bits) => f64_lit(f64::from_bits(bits)),
            Op::Param(p) => {
                let f = ident(&c.model.params[p as usize].id.name);
                quote!(self.#f)
            }
            Op::Coord(_)
            | Op::Rate(_)
            | Op::Support(_)
            | Op::SupportRate(_)
            | Op::SupportAccel(_) => {
                unreachable!("a specialized graph has parameters only")
            }
            Op::Add(a, b) => {
                let (a, b) = (v(a), v(b));
                quote!(#a + #b)
            }
            Op::Sub(a, b) => {
                let (a, b) = (v(a), v(b));
                quote!(#a - #b)
            }
            Op::Mul(a, b) => {
                let (a, b) = (v(a), v(b));
                quote!(#a * #b)
            }
            Op::Div(a, b) => {
                let (a, b) = (v(a), v(b));
                quote!(#a / #b)
            }
            Op::Neg(a) => {
                let a = v(a);
                quote!(-#a)
            }
            Op::Sin(a) => {
                let a = v(a);
                quote!(#a.sin())
            }
            Op::Cos(a) => {
                let a = v(a);
                quote!(#a.cos())
            }
            Op::Tan(a) => {
                let a = v(a);
                quote!(#a.tan())
            }
            Op::Sqrt(a) => {
                let a = v(a);
                quote!(#a.sqrt())
            }
            Op::Powi(a, n) => {
                let a = v(a);
                quote!(#a.powi(#n))
            }
        };
        out.extend(quote!(let #me: f64 = #e;));
    }
    out
}
