//! The model's unit type and its constants: names, the operating point, and the matrices
//! the compiler computed at the operating point.

use super::{f64_lit, matrix, private};
use crate::Compiled;
use crate::model::CoordinateKind;
use nalgebra::DMatrix;
use proc_macro2::TokenStream;
use quote::quote;

/// `struct Name;` and `impl Name { const ... }`.
pub(super) fn items(c: &Compiled) -> TokenStream {
    let (model, lin, vis) = (&c.model, &c.linearization, &c.vis);
    let ty = super::ident(&model.type_name);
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
    let spring_kinds = model.springs.iter().map(|s| match s.kind() {
        CoordinateKind::Length => quote!(::humanvib::CoordinateKind::Length),
        CoordinateKind::Angle => quote!(::humanvib::CoordinateKind::Angle),
    });
    let q0 = model.q0.iter().map(|v| f64_lit(*v));
    let declared = model.declared.iter().map(|v| f64_lit(*v));
    let deflection = model
        .q0
        .iter()
        .zip(&model.declared)
        .map(|(q, d)| f64_lit(q - d));
    let settle = model.settle;
    let allow_free = model.allow_free_modes;
    let output_names: Vec<&str> = model.outputs.iter().map(|o| o.id.name.as_str()).collect();
    let no = output_names.len();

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
    let out_q = matrix(&lin.output_coordinates);
    let out_u = matrix(&lin.output_supports);
    let p = private();
    let cow = quote!(::std::borrow::Cow);

    let type_doc = if description.is_empty() {
        format!("The model `{name}`.")
    } else {
        description.clone()
    };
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
            /// Whether each spring's stretch is a length (force in N) or an angle (N*m).
            pub const SPRING_KINDS: [::humanvib::CoordinateKind; #nk] = [#(#spring_kinds),*];
            /// Output names.
            pub const OUTPUTS: [&'static str; #no] = [#(#output_names),*];
            /// dy/dq: each output's linear dependence on the coordinates (one row per output).
            pub const OUTPUT_COORDINATES: #p::nalgebra::SMatrix<f64, #no, #n> = #out_q;
            /// dy/du: each output's linear dependence on the support displacements.
            pub const OUTPUT_SUPPORTS: #p::nalgebra::SMatrix<f64, #no, #s> = #out_u;
            /// The operating point, SI: where the matrices are taken. A static equilibrium
            /// of the potential as written: the one reached from the declared
            /// configuration, or the `operating_point` the model declares.
            pub const OPERATING_POINT: [f64; #n] = [#(#q0),*];
            /// The static equilibrium, SI: the same as [`Self::OPERATING_POINT`].
            pub const EQUILIBRIUM: [f64; #n] = Self::OPERATING_POINT;
            /// The declared configuration, SI: the `operating_point` as written
            /// (unlisted coordinates zero), where the search for equilibrium starts.
            pub const DECLARED_POINT: [f64; #n] = [#(#declared),*];
            /// How far the model settled from its declared configuration under its own
            /// weight and its springs' tensions: `EQUILIBRIUM - DECLARED_POINT`, SI.
            pub const STATIC_DEFLECTION: [f64; #n] = [#(#deflection),*];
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
            /// The static force `k s` each spring carries at the operating point (N or N*m),
            /// positive in tension.
            pub const SPRING_FORCES: [f64; #nk] = [#(#forces),*];
            /// What the runtime needs to know of the model.
            pub const INFO: ::humanvib::ModelInfo = ::humanvib::ModelInfo {
                name: #cow::Borrowed(#name),
                description: #cow::Borrowed(#description),
                coordinates: #cow::Borrowed(&[#(#cow::Borrowed(#coord_names)),*]),
                kinds: #cow::Borrowed(&Self::COORDINATE_KINDS),
                supports: #cow::Borrowed(&[#(#cow::Borrowed(#supports)),*]),
                springs: #cow::Borrowed(&[#(#cow::Borrowed(#springs)),*]),
                spring_kinds: #cow::Borrowed(&Self::SPRING_KINDS),
                spring_forces: #cow::Borrowed(&Self::SPRING_FORCES),
                outputs: #cow::Borrowed(&[#(#cow::Borrowed(#output_names)),*]),
                operating_point: #cow::Borrowed(&Self::OPERATING_POINT),
                declared_point: #cow::Borrowed(&Self::DECLARED_POINT),
                settle: #settle,
                allow_free_modes: #allow_free,
            };
        }
    }
}
