//! The built-in models under the potential exactly as written (issue 11's semantics, not
//! yet the pipeline's): each model file's potential `V_g + sum 1/2 k s^2`, settled from its
//! declared configuration by Newton's method (`humanvib_core::equilibrium`), has the
//! stiffness matrix and the spring forces that the static-preload rule gives today. A
//! second method for today's K and forces, and the guard for switching the linearization
//! to the written potential: the built-in models must not change.

use humanvib_core::equilibrium::{SettleOptions, settle};
use humanvib_engine::linearize::TapeEnergies;

#[test]
fn every_builtin_settles_to_todays_stiffness_and_spring_forces() {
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
            let name = &c.model.name;
            let e = TapeEnergies::new(&c.model);
            let s = settle(
                &e,
                &c.model.q0,
                c.model.support_vars(),
                SettleOptions::default(),
            )
            .unwrap_or_else(|err| panic!("{name}: {err}"));
            // The declared configuration has every spring unstressed; gravity moves it.
            assert!(s.iterations >= 1, "{name}");
            let k = &c.linearization.stiffness;
            let dk = (&s.potential.hessian - k).amax();
            assert!(dk <= 1e-12 * k.amax(), "{name}: K differs by {dk:e}");
            let today = &c.linearization.spring_forces;
            let largest = today.iter().fold(0.0f64, |m, f| m.max(f.abs()));
            for (i, (a, b)) in s.potential.spring_forces.iter().zip(today).enumerate() {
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
