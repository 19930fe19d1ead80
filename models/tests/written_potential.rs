//! The built-in models unchanged by the potential exactly as written: each built-in's
//! generated M, K, C and spring forces (the written potential's Hessians at the
//! equilibrium it settles to from its declared configuration) against the rule the
//! linearization followed before it, written out here as a second method. That rule took
//! the derivatives at the declared configuration, where every built-in's springs are
//! unstressed, let the model settle in the linear sense (`K_s dq = -dV_g/dq`, `K_s =
//! G^T diag(k) G`, smallest-norm least squares) and gave each spring the force `k G dq`;
//! a linear stretch adds no geometric stiffness, so K = d2V_g + K_s.

use humanvib_core::{Layout, linearize};
use humanvib_engine::degree::coordinate_degrees;
use humanvib_engine::linearize::TapeEnergies;
use nalgebra::{DMatrix, DVector};

fn close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>) {
    let d = (got - want).amax();
    assert!(d <= 1e-12 * want.amax(), "{what}: differs by {d:e}");
}

#[test]
fn every_builtin_keeps_its_matrices_and_spring_forces() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/models");
    let mut seen = 0;
    for f in [
        "thesis-seated.hvm",
        "standing-15seg.hvm",
        "fairley-griffin-1989.hvm",
    ] {
        let text = std::fs::read_to_string(format!("{dir}/{f}")).expect("the model file");
        let family = humanvib_engine::compile_text(&text).expect("it compiles");
        for c in &family.members {
            let (m, name) = (&c.model, c.model.name.as_str());
            let builtin = humanvib_models::find(name).expect("a built-in");
            let e = TapeEnergies::new(m);
            let at = |q0: Vec<f64>| Layout {
                dof: m.dof(),
                support_vars: m.support_vars(),
                q0,
            };
            // The old rule's ingredients, at the declared configuration.
            let lin = linearize(&e, &at(m.declared.clone()));
            assert!(
                lin.spring_forces.iter().all(|f| *f == 0.0),
                "{name}: unstressed"
            );
            let degrees = coordinate_degrees(&m.tape, &vec![true; m.dof()]);
            assert!(m.springs.iter().all(|s| degrees[s.stretch as usize] <= 1));
            let constants = humanvib_core::Energies::spring_constants(&e);
            let g = &lin.stretch_gradients;
            let ks =
                g.transpose() * DMatrix::from_diagonal(&DVector::from_vec(constants.clone())) * g;
            let gravity = -&lin.gravity_force;
            let dq = ks
                .clone()
                .pseudo_inverse(1e-12 * ks.amax())
                .expect("a pseudo-inverse")
                * -&gravity;
            let old_forces: Vec<f64> = (g * &dq)
                .iter()
                .zip(&constants)
                .map(|(s, k)| k * s)
                .collect();
            let sys = builtin.linear_system();
            close(&format!("{name} M"), &sys.mass, &lin.mass);
            close(&format!("{name} K"), &sys.stiffness, &lin.stiffness);
            close(&format!("{name} C"), &sys.damping, &lin.damping);
            close(
                &format!("{name} Ku"),
                &sys.support_stiffness,
                &lin.support_stiffness,
            );
            let largest = old_forces.iter().fold(0.0f64, |a, f| a.max(f.abs()));
            for (i, (a, b)) in builtin
                .info()
                .spring_forces
                .iter()
                .zip(&old_forces)
                .enumerate()
            {
                assert!(
                    (a - b).abs() <= 1e-11 * largest,
                    "{name}: spring {i}: {a} against {b}"
                );
            }
            seen += 1;
        }
    }
    assert_eq!(seen, humanvib_models::builtin().len());
}
