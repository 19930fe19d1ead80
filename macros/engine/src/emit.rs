//! Emission: the Rust items of a checked model.
//!
//! For a model `Name`: the unit type `Name` with its constants (matrices computed at compile
//! time), the parameter struct `NameParams` whose `Default` is the literal values, the
//! generic energy functions (an `Energies` implementation printed from the same graph the
//! compiler interpreted), and the runtime's `Model` trait. Generated code names its
//! dependencies only through `::humanvib`, so a user crate needs that one dependency.

use crate::eval::eval_constants;
use crate::linearize::Linearization;
use crate::model::{CoordinateKind, Model};
use crate::tape::{NodeId, Op};
use nalgebra::DMatrix;
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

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

/// Straight-line code computing `roots` from the graph; returns (statements, root exprs).
fn code(model: &Model, roots: &[NodeId]) -> (TokenStream, Vec<TokenStream>) {
    let tape = &model.tape;
    let need = tape.needed(roots);
    let v = |n: NodeId| format_ident!("v{}", n);
    let varying = |n: NodeId| tape.deps(n).varying();
    let mut stmts = TokenStream::new();
    for (i, op) in tape.ops().iter().enumerate() {
        if !need[i] {
            continue;
        }
        let me = v(i as NodeId);
        // Mirrors the interpreter (eval.rs) operation for operation, so that both give the
        // same bits: a commutative op with a constant left operand puts it on the right.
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
        let e = match *op {
            Op::Const(bits) => f64_lit(f64::from_bits(bits)),
            Op::Param(p) => {
                let f = Ident::new(&model.params[p as usize].id.name, Span::call_site());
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
        };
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

/// The body of `mass_and_stiffness()`: straight-line `f64` code that fills a
/// `MassStiffnessParts` named `parts` from the specialized graph.
fn mass_stiffness_code(model: &Model, c: &crate::specialize::MassStiffnessCode) -> TokenStream {
    let tape = &c.tape;
    let roots = c.roots();
    let need = tape.needed(&roots);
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
                let f = Ident::new(&model.params[p as usize].id.name, Span::call_site());
                quote!(self.#f)
            }
            Op::Coord(_) | Op::Rate(_) | Op::Support(_) | Op::SupportRate(_) => {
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
    let id = |s: &str| Ident::new(s, Span::call_site());
    out.extend(sym(id("mass"), &c.mass));
    out.extend(sym(id("damping"), &c.damping));
    out.extend(sym(id("gravity_hessian"), &c.gravity_hessian));
    for &(i, n) in &c.gravity_gradient {
        let x = v(n);
        out.extend(quote!(parts.gravity_gradient[#i] = #x;));
    }
    for (k, &n) in c.spring_constants.iter().enumerate() {
        let x = v(n);
        out.extend(quote!(parts.spring_constants[#k] = #x;));
    }
    for (k, &n) in c.damper_constants.iter().enumerate() {
        let x = v(n);
        out.extend(quote!(parts.damper_constants[#k] = #x;));
    }
    for &(s, i, n) in &c.stretch_gradients {
        let x = v(n);
        out.extend(quote!(parts.stretch_gradients[(#s, #i)] = #x;));
    }
    for &(s, i, j, n) in &c.stretch_hessians {
        let x = v(n);
        out.extend(quote!(parts.stretch_hessians.push((#s, #i, #j, #x));));
    }
    out
}

/// The items of every variant of a declaration, and for a family, the family's type.
pub fn emit_family(f: &crate::Family) -> TokenStream {
    let mut out = TokenStream::new();
    for m in &f.members {
        out.extend(emit(&m.model, &m.vis, &m.linearization));
        out.extend(crate::emit_description::emit(
            &m.model.type_name,
            &m.description,
        ));
    }
    if f.has_options {
        let ty = &f.ident;
        let vis = &f.vis;
        let members = f
            .members
            .iter()
            .map(|m| Ident::new(&m.model.type_name, Span::call_site()));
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

/// The items of a model that passed every check.
pub fn emit(model: &Model, vis: &syn::Visibility, lin: &Linearization) -> TokenStream {
    let ty = Ident::new(&model.type_name, Span::call_site());
    let params_ty = format_ident!("{}Params", model.type_name);
    let n = model.dof();
    let s = model.support_vars();
    let name = &model.name;
    let description = &model.description;
    let coord_names: Vec<&str> = model.coords.iter().map(|c| c.id.name.as_str()).collect();
    let kinds = model.coords.iter().map(|c| match c.kind {
        CoordinateKind::Length => quote!(::humanvib::CoordinateKind::Length),
        CoordinateKind::Angle => quote!(::humanvib::CoordinateKind::Angle),
    });
    let supports: Vec<&str> = model.supports.iter().map(|s| s.name.as_str()).collect();
    let ns = supports.len();
    let springs: Vec<&str> = model.springs.iter().map(|s| s.id.name.as_str()).collect();
    let nk = springs.len();
    let q0 = model.q0.iter().map(|v| f64_lit(*v));
    let allow_free = model.allow_free_modes;

    let mass = matrix(&lin.mass);
    let stiffness = matrix(&lin.stiffness);
    let damping = matrix(&lin.damping);
    let smass = matrix(&lin.support_mass);
    let sstiff = matrix(&lin.support_stiffness);
    let sdamp = matrix(&lin.support_damping);
    let smass_uu = matrix(&lin.support_mass_uu);
    let sstiff_uu = matrix(&lin.support_stiffness_uu);
    let sdamp_uu = matrix(&lin.support_damping_uu);
    let gradient = matrix(&DMatrix::from_column_slice(n, 1, lin.gradient.as_slice()));
    let forces = lin.spring_forces.iter().map(|v| f64_lit(*v));

    let p = quote!(::humanvib::__private);
    let fields = model.params.iter().map(|p| {
        let f = Ident::new(&p.id.name, Span::call_site());
        let doc = format!("`{}`, in {} (SI).", p.id.name, p.unit);
        quote!(#[doc = #doc] pub #f: f64,)
    });
    let defaults = model.params.iter().map(|p| {
        let f = Ident::new(&p.id.name, Span::call_site());
        let v = f64_lit(p.si);
        quote!(#f: #v,)
    });

    let param_checks: Vec<TokenStream> = model
        .params
        .iter()
        .map(|p| {
            let f = Ident::new(&p.id.name, Span::call_site());
            let name = &p.id.name;
            let positive = crate::resolve::must_be_positive(p.dim);
            quote!((#name, self.#f, #positive))
        })
        .collect();
    let nd = model.dampers.len();
    let mass_stiffness_body = match crate::specialize::mass_stiffness_code(model) {
        Some(code) => {
            let fill = mass_stiffness_code(model, &code);
            quote! {
                #p::check_parameters(&#ty::INFO, &[#(#param_checks),*])?;
                let mut parts = #p::MassStiffnessParts::zeros(#n, #nk, #nd);
                #fill
                #p::mass_stiffness_checked(&#ty::INFO, parts, || self.linearize())
            }
        }
        // Too large to specialize: the full linearization.
        None => quote! {
            self.linearize().map(|sys| ::humanvib::MassStiffness::from(&sys))
        },
    };
    let param_values = model.params.iter().map(|p| {
        let f = Ident::new(&p.id.name, Span::call_site());
        let name = &p.id.name;
        quote!((#name, self.#f))
    });
    let (t_stmts, t_out) = code(model, &[model.kinetic]);
    let (d_stmts, d_out) = code(model, &[model.dissipation]);
    let (g_stmts, g_out) = code(model, &[model.gravity_potential]);
    let stretch_roots: Vec<NodeId> = model.springs.iter().map(|e| e.stretch).collect();
    let (s_stmts, s_out) = code(model, &stretch_roots);
    let const_roots: Vec<NodeId> = model.springs.iter().map(|e| e.constant).collect();
    let (k_stmts, _) = code(model, &const_roots);
    let output_roots: Vec<NodeId> = model.outputs.iter().map(|o| o.node).collect();
    let (o_stmts, o_out) = code(model, &output_roots);
    let output_names: Vec<&str> = model.outputs.iter().map(|o| o.id.name.as_str()).collect();
    let no = output_names.len();
    let out_q = matrix(&lin.output_coordinates);
    let out_u = matrix(&lin.output_supports);
    let k_out = const_roots.iter().map(|r| format_ident!("v{}", r));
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

    let type_doc = if description.is_empty() {
        format!("The model `{name}`.")
    } else {
        description.clone()
    };
    let params_doc = format!(
        "Parameters of [`{}`], in SI units; `Default` holds the values the model was written with.",
        model.type_name
    );
    quote! {
        #[doc = #type_doc]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        #vis struct #ty;

        #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
        impl #ty {
            /// The model's public name.
            pub const NAME: &'static str = #name;
            /// What the model is.
            pub const DESCRIPTION: &'static str = #description;
            /// Number of generalized coordinates.
            pub const DOF: usize = #n;
            /// Coordinate names, in matrix order.
            pub const COORDINATES: [&'static str; #n] = [#(#coord_names),*];
            /// Coordinate kinds, in matrix order.
            pub const COORDINATE_KINDS: [::humanvib::CoordinateKind; #n] = [#(#kinds),*];
            /// Support names; each has two displacement variables, x then z.
            pub const SUPPORTS: [&'static str; #ns] = [#(#supports),*];
            /// Spring names.
            pub const SPRINGS: [&'static str; #nk] = [#(#springs),*];
            /// Output names.
            pub const OUTPUTS: [&'static str; #no] = [#(#output_names),*];
            /// dy/dq: each output's linear dependence on the coordinates (one row per output).
            pub const OUTPUT_COORDINATES: #p::nalgebra::SMatrix<f64, #no, #n> = #out_q;
            /// dy/du: each output's linear dependence on the support displacements.
            pub const OUTPUT_SUPPORTS: #p::nalgebra::SMatrix<f64, #no, #s> = #out_u;
            /// The operating point, SI.
            pub const OPERATING_POINT: [f64; #n] = [#(#q0),*];
            /// Mass matrix M = d2T/dq' dq' at the operating point (kg, kg*m, kg*m^2).
            pub const MASS: #p::nalgebra::SMatrix<f64, #n, #n> = #mass;
            /// Stiffness matrix K = d2V/dq dq at the operating point (N/m, N, N*m/rad).
            pub const STIFFNESS: #p::nalgebra::SMatrix<f64, #n, #n> = #stiffness;
            /// Damping matrix C = d2D/dq' dq' of the model's dampers.
            pub const DAMPING: #p::nalgebra::SMatrix<f64, #n, #n> = #damping;
            /// d2T/dq' du': how support accelerations drive the coordinates.
            pub const SUPPORT_MASS: #p::nalgebra::SMatrix<f64, #n, #s> = #smass;
            /// d2V/dq du: how support displacements drive the coordinates.
            pub const SUPPORT_STIFFNESS: #p::nalgebra::SMatrix<f64, #n, #s> = #sstiff;
            /// d2D/dq' du': how support velocities drive the coordinates.
            pub const SUPPORT_DAMPING: #p::nalgebra::SMatrix<f64, #n, #s> = #sdamp;
            /// d2T/du' du': inertia moving rigidly with the supports.
            pub const SUPPORT_MASS_UU: #p::nalgebra::SMatrix<f64, #s, #s> = #smass_uu;
            /// d2V/du du.
            pub const SUPPORT_STIFFNESS_UU: #p::nalgebra::SMatrix<f64, #s, #s> = #sstiff_uu;
            /// d2D/du' du'.
            pub const SUPPORT_DAMPING_UU: #p::nalgebra::SMatrix<f64, #s, #s> = #sdamp_uu;
            /// dV/dq at the operating point (zero: the checks proved it an equilibrium).
            pub const GRADIENT: #p::nalgebra::SMatrix<f64, #n, 1> = #gradient;
            /// The static force each spring carries at the operating point (N or N*m).
            pub const SPRING_FORCES: [f64; #nk] = [#(#forces),*];
            /// What the runtime needs to know of the model.
            pub const INFO: ::humanvib::ModelInfo = ::humanvib::ModelInfo {
                name: #name,
                description: #description,
                coordinates: &Self::COORDINATES,
                kinds: &Self::COORDINATE_KINDS,
                supports: &Self::SUPPORTS,
                springs: &Self::SPRINGS,
                outputs: &Self::OUTPUTS,
                operating_point: &Self::OPERATING_POINT,
                allow_free_modes: #allow_free,
            };
        }

        #[doc = #params_doc]
        #[derive(Clone, Copy, Debug, PartialEq)]
        #vis struct #params_ty {
            #(#fields)*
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

            /// The parameters as (name, value in SI), in the model's declaration order.
            pub fn values(&self) -> ::std::vec::Vec<(&'static str, f64)> {
                ::std::vec![#(#param_values),*]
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
        }

        impl ::humanvib::Model for #ty {
            fn info(&self) -> &'static ::humanvib::ModelInfo {
                &#ty::INFO
            }
            fn describe(&self) -> ::humanvib::Description { #ty::describe() }
            fn linear_system(&self) -> ::humanvib::LinearSystem {
                ::humanvib::LinearSystem::from_constants(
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
        }
    }
}
