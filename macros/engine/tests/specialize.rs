//! The specialized mass-and-stiffness graph against the dual-number linearization: the same
//! M, K, C, gradient and spring forces, to 1e-12 of each matrix's largest entry, for the
//! literal parameter values and for random ones.

mod support;

use humanvib_core::equilibrium::operating_point;
use humanvib_engine::degree::linear_coordinates;
use humanvib_engine::linearize::{TapeEnergies, linearize};
use humanvib_engine::model::Model;
use humanvib_engine::specialize::mass_stiffness_code;
use humanvib_engine::{MassStiffnessLinearization, assemble_mass_stiffness, compile_text};
use nalgebra::DMatrix;
use proptest::prelude::*;

const THESIS: &str = include_str!("../../../examples/models/thesis-seated.hvm");
const FAIRLEY_GRIFFIN: &str = include_str!("../../../examples/models/fairley-griffin-1989.hvm");

/// Models beyond the shared samples: tensioned springs with geometric stiffness, a quotient,
/// a tangent.
const MODELS: &[&str] = &[r#"
    /// A tilted pendulum on a spring, settling from 10 degrees: tensioned springs with
    /// geometric stiffness, a quotient and a tangent.
    pub model Tilted {
        parameters { m = 3 kg; l = 40 cm; k = 20 kN/m; kt = 80 N*m/rad; c = 50 N*s/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z, th: angle }
        supports { floor }
        bodies { base: point(m) at (0 m, z); bob: point(m / 2); }
        joints { hinge: pin(th) from base to bob, centre (0 m, -l); }
        springs {
            k: base.z - floor.z;
            kt: th;
            kd: (bob.z - floor.z) / (1 + tan(th) * 0.1), stiffness k / 10;
        }
        dampers { c: bob.x - floor.x; }
        operating_point settle { th = 10 deg; }
    }"#];

fn models() -> Vec<Model> {
    let mut texts: Vec<String> = support::SAMPLE_MODELS
        .iter()
        .chain(MODELS)
        .map(|s| s.to_string())
        .collect();
    texts.push(THESIS.to_string());
    texts.push(FAIRLEY_GRIFFIN.to_string());
    texts.push(support::chain_model(6));
    support::members(texts)
}

fn close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>) {
    assert_eq!(got.shape(), want.shape(), "{what}: shape");
    let tol = 1e-12 * want.amax().max(f64::MIN_POSITIVE);
    let d = (got - want).amax();
    assert!(d <= tol, "{what}: differs by {d:e}\n{got}\n{want}");
}

fn code_has_nonlinear(model: &Model) -> bool {
    linear_coordinates(model).iter().any(|l| !l)
}

fn compare(model: &Model, params: &[f64]) {
    let code = mass_stiffness_code(model).expect("small enough to specialize");
    let fast: MassStiffnessLinearization = assemble_mass_stiffness(code.evaluate(params));
    let e = TapeEnergies {
        model,
        params: params.to_vec(),
    };
    // The full linearization at these parameters' own operating point.
    let mut layout = e.layout();
    layout.q0 = operating_point(&e, &model.declared, model.support_vars(), model.settle)
        .expect("an equilibrium");
    let full = linearize(&e, &layout);
    if !fast.exact {
        // The step moved a coordinate along which the model is not quadratic: the runtime
        // takes the full linearization instead. Only a model with such a coordinate may.
        assert!(model.settle && code_has_nonlinear(model));
        return;
    }
    let name = &model.name;
    close(&format!("{name} M"), &fast.mass, &full.mass);
    close(&format!("{name} K"), &fast.stiffness, &full.stiffness);
    close(&format!("{name} C"), &fast.damping, &full.damping);
    let col = |v: &nalgebra::DVector<f64>| DMatrix::from_column_slice(v.len(), 1, v.as_slice());
    // The gradient is zero at an equilibrium: compared on the scale of the forces.
    let scale = full.force_scale.amax().max(f64::MIN_POSITIVE);
    let d = (&fast.gradient - &full.gradient).amax();
    assert!(d <= 1e-12 * scale, "{name} gradient: differs by {d:e}");
    close(
        &format!("{name} gravity"),
        &col(&fast.gravity_force),
        &col(&full.gravity_force),
    );
    let f = |v: &[f64]| DMatrix::from_column_slice(v.len(), 1, v);
    close(
        &format!("{name} spring forces"),
        &f(&fast.spring_forces),
        &f(&full.spring_forces),
    );
    close(
        &format!("{name} stretch gradients"),
        &fast.stretch_gradients,
        &full.stretch_gradients,
    );
}

#[test]
fn specialized_parts_equal_the_dual_numbers_at_the_literal_values() {
    let all = models();
    assert!(all.len() >= 17, "{} models", all.len());
    for m in &all {
        compare(m, &m.params.iter().map(|p| p.si).collect::<Vec<_>>());
    }
}

#[test]
fn specialized_graph_has_parameters_only_and_drops_linear_hessians() {
    let all = models();
    let thesis = all.iter().find(|m| m.name == "thesis-11dof").unwrap();
    let code = mass_stiffness_code(thesis).unwrap();
    use humanvib_engine::tape::Op;
    assert!(code.tape.ops().iter().all(|op| !matches!(
        op,
        Op::Coord(_) | Op::Rate(_) | Op::Support(_) | Op::SupportRate(_) | Op::SupportAccel(_)
    )));
    // Every spring of the thesis is linear in q; gravity is not (the arms' pendulum).
    assert!(code.stretch_hessians.is_empty());
    assert!(!code.gravity_hessian.is_empty());
    assert_eq!(code.spring_constants.len(), thesis.springs.len());
}

#[test]
fn large_models_are_not_specialized() {
    let family = compile_text(&support::chain_model(60)).unwrap();
    assert!(mass_stiffness_code(&family.members[0].model).is_none());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn specialized_parts_equal_the_dual_numbers_for_random_parameters(
        which in 0usize..17,
        factors in proptest::collection::vec(0.5f64..2.0, 40),
    ) {
        let all = models();
        let m = &all[which % all.len()];
        let params: Vec<f64> = m
            .params
            .iter()
            .zip(&factors)
            .map(|(p, f)| p.si * f)
            .collect();
        compare(m, &params);
    }
}
