//! The equations of motion of the parameter struct: `motion_into` (allocation-free, from the
//! derived graph printed as straight-line code generic over the number type, see
//! `motion_code`) and `motion` through it. A model too large for the derived graph evaluates
//! them with dual numbers instead.

use super::energies::generic_code;
use super::{Names, private};
use crate::Compiled;
use crate::motion_code::MotionCode;
use proc_macro2::TokenStream;
use quote::quote;

/// `impl NameParams { motion_into, motion }`, and the generic code they run.
pub(super) fn items(c: &Compiled, names: &Names) -> TokenStream {
    let Names { ty, params_ty } = names;
    let p = private();
    let n = c.model.dof();
    let (into_body, generic) = match &c.motion {
        Some(code) => {
            let s = c.model.support_vars();
            let nn = n * n;
            let body = quote! {
                let (x, m, f) = #p::motion_arrays::<#n, #s, #nn>(&#ty::INFO, state, mass, force)?;
                self.motion_generic::<f64>(x.q, x.qd, x.u, x.ud, x.udd, m, f);
                ::core::result::Result::Ok(())
            };
            (body, generic_fn(c, code))
        }
        None => (
            quote!(#p::motion_checked_into(self, &#ty::INFO, state, mass, force)),
            TokenStream::new(),
        ),
    };
    quote! {
        impl #params_ty {
            /// The nonlinear equations of motion `M(q) q'' = f(q, q', u, u', u'')` at `state`
            /// with these parameter values: the mass matrix into `mass` (n x n) and the
            /// generalized forces into `force` (n), replaced by zeros of the right shape
            /// first if theirs is wrong (the only allocation); see [`::humanvib::motion`].
            pub fn motion_into(
                &self,
                state: &::humanvib::motion::MotionState<'_>,
                mass: &mut ::humanvib::nalgebra::DMatrix<f64>,
                force: &mut ::humanvib::nalgebra::DVector<f64>,
            ) -> ::core::result::Result<(), ::humanvib::motion::StateError> {
                #into_body
            }

            /// The nonlinear equations of motion `M(q) q'' = f` at `state` with these
            /// parameter values (see [`motion_into`](Self::motion_into)): the mass matrix
            /// and the generalized forces, exact; see [`::humanvib::motion`].
            pub fn motion(
                &self,
                state: &::humanvib::motion::MotionState<'_>,
            ) -> ::core::result::Result<::humanvib::motion::Motion, ::humanvib::motion::StateError> {
                let mut mass = ::humanvib::nalgebra::DMatrix::zeros(#n, #n);
                let mut force = ::humanvib::nalgebra::DVector::zeros(#n);
                self.motion_into(state, &mut mass, &mut force)?;
                ::core::result::Result::Ok(::humanvib::motion::Motion { mass, force })
            }

            #generic
        }
    }
}

/// `fn motion_generic<D>`: M (column-major, every entry) and f from straight-line code.
fn generic_fn(c: &Compiled, code: &MotionCode) -> TokenStream {
    let p = private();
    let (n, s) = (code.dof(), code.support_vars());
    let nn = n * n;
    let mut roots: Vec<_> = code.mass_entries().iter().map(|e| e.2).collect();
    roots.extend(code.force_nodes());
    let (stmts, outs) = generic_code(code.tape(), &c.model.params, &roots);
    let (m_outs, f_outs) = outs.split_at(code.mass_entries().len());
    let mut assign = TokenStream::new();
    for (&(i, j, _), e) in code.mass_entries().iter().zip(m_outs) {
        let (ij, ji) = (i + j * n, j + i * n);
        assign.extend(quote!(mass[#ij] = #e;));
        if i != j {
            assign.extend(quote!(mass[#ji] = mass[#ij].clone();));
        }
    }
    for (i, e) in f_outs.iter().enumerate() {
        assign.extend(quote!(force[#i] = #e;));
    }
    quote! {
        /// M and f by straight-line code over any number type (f64 for `motion_into`; dual
        /// numbers differentiate it).
        #[allow(
            clippy::too_many_arguments, unused_variables, clippy::excessive_precision,
            clippy::unreadable_literal, clippy::let_and_return, clippy::redundant_clone,
            clippy::neg_multiply, clippy::double_neg, clippy::identity_op,
            clippy::unnecessary_cast, clippy::erasing_op
        )]
        fn motion_generic<D: #p::num_dual::DualNum<Primitive = f64>>(
            &self,
            q: &[D; #n],
            qd: &[D; #n],
            u: &[D; #s],
            ud: &[D; #s],
            udd: &[D; #s],
            mass: &mut [D; #nn],
            force: &mut [D; #n],
        ) {
            for m in mass.iter_mut() {
                *m = D::from(0.0);
            }
            #stmts
            #assign
        }
    }
}
