//! The generic energy functions: an `Energies` implementation for the parameter struct,
//! printed from the same graph the compiler interpreted, operation for operation.

use super::{Names, f64_lit, ident, private};
use crate::eval::eval_constants;
use crate::model::{Model, Param};
use crate::tape::{NodeId, Op, Tape};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// `impl Energies for NameParams`.
pub(super) fn items(model: &Model, names: &Names) -> TokenStream {
    let params_ty = &names.params_ty;
    let p = private();
    let (t_stmts, t_out) = code(model, &[model.kinetic]);
    let (d_stmts, d_out) = code(model, &[model.dissipation]);
    let (g_stmts, g_out) = code(model, &[model.gravity_potential]);
    let stretch_roots: Vec<NodeId> = model.springs.iter().map(|e| e.stretch).collect();
    let (s_stmts, s_out) = code(model, &stretch_roots);
    let const_roots: Vec<NodeId> = model.springs.iter().map(|e| e.constant).collect();
    let (k_stmts, _) = code(model, &const_roots);
    let output_roots: Vec<NodeId> = model.outputs.iter().map(|o| o.node).collect();
    let (o_stmts, o_out) = code(model, &output_roots);
    let k_out = const_roots.iter().map(|r| format_ident!("v{}", r));
    let laws = spring_laws(model);
    let (t_out, d_out, g_out) = (&t_out[0], &d_out[0], &g_out[0]);
    // Check the constants evaluate (they do: resolve checked them finite and positive).
    debug_assert!(
        eval_constants(
            &model.tape,
            &model.params.iter().map(|p| p.si).collect::<Vec<_>>(),
            &const_roots
        )
        .iter()
        .all(|v| v.is_finite())
    );
    quote! {
        #[allow(
            unused_variables, clippy::excessive_precision, clippy::unreadable_literal,
            clippy::let_and_return, clippy::redundant_clone, clippy::neg_multiply,
            clippy::double_neg, clippy::identity_op, clippy::unnecessary_cast
        )]
        impl #p::Energies for #params_ty {
            fn kinetic<D: #p::num_dual::DualNum<Primitive = f64>>(&self, s: &#p::State<'_, D>) -> D {
                let (q, qd, u, ud) = (s.q, s.qd, s.u, s.ud);
                #t_stmts
                #t_out
            }
            fn dissipation<D: #p::num_dual::DualNum<Primitive = f64>>(&self, s: &#p::State<'_, D>) -> D {
                let (q, qd, u, ud) = (s.q, s.qd, s.u, s.ud);
                #d_stmts
                #d_out
            }
            fn gravity<D: #p::num_dual::DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> D {
                #g_stmts
                #g_out
            }
            fn stretches<D: #p::num_dual::DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> ::std::vec::Vec<D> {
                #s_stmts
                ::std::vec![#(#s_out),*]
            }
            fn outputs<D: #p::num_dual::DualNum<Primitive = f64>>(&self, q: &[D], u: &[D]) -> ::std::vec::Vec<D> {
                #o_stmts
                ::std::vec![#(#o_out),*]
            }
            fn spring_constants(&self) -> ::std::vec::Vec<f64> {
                #k_stmts
                ::std::vec![#(#k_out),*]
            }
            #laws
        }
    }
}

/// `spring_laws()`, for a model with a nonlinear spring (the trait's default, every spring
/// linear with its constant, serves the others): each law's terms printed from the graph.
fn spring_laws(model: &Model) -> TokenStream {
    if !model.nonlinear() {
        return TokenStream::new();
    }
    let p = private();
    let mut roots = Vec::new();
    for e in &model.springs {
        roots.push(e.constant);
        roots.extend(
            [e.law.quadratic, e.law.cubic, e.law.gap]
                .into_iter()
                .flatten(),
        );
    }
    let (stmts, _) = code(model, &roots);
    let term = |n: Option<NodeId>| match n {
        Some(n) => {
            let v = format_ident!("v{}", n);
            quote!(#v)
        }
        None => quote!(0.0),
    };
    let laws = model.springs.iter().map(|e| {
        let k = term(Some(e.constant));
        let (k2, k3, gap) = (term(e.law.quadratic), term(e.law.cubic), term(e.law.gap));
        let contact = e.law.contact;
        quote!(#p::SpringLaw { k: #k, quadratic: #k2, cubic: #k3, gap: #gap, contact: #contact })
    });
    quote! {
        fn spring_laws(&self) -> ::std::vec::Vec<#p::SpringLaw> {
            #stmts
            ::std::vec![#(#laws),*]
        }
    }
}

/// Straight-line code computing `roots` from the model's graph; returns (statements, root
/// exprs).
fn code(model: &Model, roots: &[NodeId]) -> (TokenStream, Vec<TokenStream>) {
    generic_code(&model.tape, &model.params, roots)
}

/// Straight-line code computing `roots` from `tape`, generic over the number type `D`:
/// `let vN: f64 = ...;` for parameter-only nodes, `let vN: D = ...;` for the others, leaves
/// read from `q`, `qd`, `u`, `ud`, `udd` and parameters from `self`. Returns the statements
/// and each root as an expression of type `D`.
pub(super) fn generic_code(
    tape: &Tape,
    params: &[Param],
    roots: &[NodeId],
) -> (TokenStream, Vec<TokenStream>) {
    let need = tape.needed(roots);
    let v = |n: NodeId| format_ident!("v{}", n);
    let varying = |n: NodeId| tape.deps(n).varying();
    let mut stmts = TokenStream::new();
    for (i, op) in tape.ops().iter().enumerate() {
        if !need[i] {
            continue;
        }
        let me = v(i as NodeId);
        let e = operation(tape, params, *op);
        let ty = if varying(i as NodeId) {
            quote!(D)
        } else {
            quote!(f64)
        };
        stmts.extend(quote!(let #me: #ty = #e;));
    }
    let outs = roots
        .iter()
        .map(|&r| {
            let vr = v(r);
            if varying(r) {
                quote!(#vr.clone())
            } else {
                quote!(D::from(#vr))
            }
        })
        .collect();
    (stmts, outs)
}

/// One operation's expression over the variables of its operands. Mirrors the interpreter
/// (eval.rs) operation for operation, so that both give the same bits: a commutative op with
/// a constant left operand puts it on the right.
fn operation(tape: &Tape, params: &[Param], op: Op) -> TokenStream {
    let v = |n: NodeId| format_ident!("v{}", n);
    let varying = |n: NodeId| tape.deps(n).varying();
    let bin = |a: NodeId, b: NodeId, sym: TokenStream, commutes: bool| -> TokenStream {
        let (va, vb) = (v(a), v(b));
        match (varying(a), varying(b)) {
            (false, false) => quote!(#va #sym #vb),
            (true, false) => quote!(#va.clone() #sym #vb),
            (true, true) => quote!(#va.clone() #sym &#vb),
            (false, true) if commutes => quote!(#vb.clone() #sym #va),
            (false, true) => quote!(D::from(#va) #sym &#vb),
        }
    };
    match op {
        Op::Const(bits) => f64_lit(f64::from_bits(bits)),
        Op::Param(p) => {
            let f = ident(&params[p as usize].id.name);
            quote!(self.#f)
        }
        Op::Coord(k) => {
            let k = k as usize;
            quote!(q[#k].clone())
        }
        Op::Rate(k) => {
            let k = k as usize;
            quote!(qd[#k].clone())
        }
        Op::Support(k) => {
            let k = k as usize;
            quote!(u[#k].clone())
        }
        Op::SupportRate(k) => {
            let k = k as usize;
            quote!(ud[#k].clone())
        }
        Op::SupportAccel(k) => {
            let k = k as usize;
            quote!(udd[#k].clone())
        }
        Op::Add(a, b) => bin(a, b, quote!(+), true),
        Op::Sub(a, b) => bin(a, b, quote!(-), false),
        Op::Mul(a, b) => bin(a, b, quote!(*), true),
        Op::Div(a, b) => bin(a, b, quote!(/), false),
        Op::Neg(a) => {
            let va = v(a);
            if varying(a) {
                quote!(-#va.clone())
            } else {
                quote!(-#va)
            }
        }
        Op::Sin(a) => {
            let va = v(a);
            quote!(#va.sin())
        }
        Op::Cos(a) => {
            let va = v(a);
            quote!(#va.cos())
        }
        Op::Tan(a) => {
            let va = v(a);
            quote!(#va.tan())
        }
        Op::Sqrt(a) => {
            let va = v(a);
            quote!(#va.sqrt())
        }
        Op::Powi(a, n) => {
            let va = v(a);
            quote!(#va.powi(#n))
        }
    }
}
