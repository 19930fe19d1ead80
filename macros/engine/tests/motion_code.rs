//! The derived equations of motion (`motion_code`, interpreted) against the dual-number
//! reference `humanvib_core::motion::motion` on the same tape: a second method. At random
//! states off equilibrium, with rates and support motion, M and f agree to 1e-12 of their
//! largest entries, for every model the engine's tests share, the built-in model files and
//! a chain of pendulums.

#[path = "support/parts.rs"]
mod parts;
#[path = "support/random.rs"]
mod random;
mod support;

use humanvib_core::motion::{MotionState, motion};
use humanvib_engine::compile_text;
use humanvib_engine::linearize::TapeEnergies;
use humanvib_engine::model::Model;
use humanvib_engine::motion_code::{BUDGET, LengthError, motion_code};
use nalgebra::{DMatrix, DVector};
use parts::view;
use random::Xorshift;

const THESIS: &str = include_str!("../../../examples/models/thesis-seated.hvm");
const FAIRLEY_GRIFFIN: &str = include_str!("../../../examples/models/fairley-griffin-1989.hvm");
const STANDING: &str = include_str!("../../../examples/models/standing-15seg.hvm");

fn models() -> Vec<Model> {
    let mut texts: Vec<String> = support::SAMPLE_MODELS
        .iter()
        .map(|s| s.to_string())
        .collect();
    texts.extend([THESIS, FAIRLEY_GRIFFIN, STANDING].map(String::from));
    texts.push(support::chain_model(6));
    support::members(texts)
}

/// A state off equilibrium: the operating point moved by up to 0.1 (m or rad), rates up to
/// 1.5, support displacements 2 cm, their rates 0.5 m/s, their accelerations 3 m/s^2.
fn state(model: &Model, r: &mut Xorshift) -> [Vec<f64>; 5] {
    let (n, s) = (model.dof(), model.support_vars());
    let q = model.q0.iter().map(|q| q + 0.1 * r.signed()).collect();
    [
        q,
        r.signed_vec(n, 1.5),
        r.signed_vec(s, 0.02),
        r.signed_vec(s, 0.5),
        r.signed_vec(s, 3.0),
    ]
}

/// Entry by entry within 1e-12 of the largest entry of `want`.
fn close(what: &str, got: &[f64], want: &[f64]) {
    let largest = want.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!((g - w).abs() <= 1e-12 * largest, "{what}[{i}]: {g} vs {w}");
    }
}

#[test]
fn interpreted_equations_of_motion_are_lagranges_by_dual_numbers() {
    let mut r = Xorshift(0x9e37_79b9_7f4a_7c15);
    for model in models() {
        let code = motion_code(&model).unwrap_or_else(|| panic!("{}: within budget", model.name));
        let params: Vec<f64> = model.params.iter().map(|p| p.si).collect();
        let energies = TapeEnergies::new(&model);
        let n = model.dof();
        let (mut mass, mut force) = (DMatrix::zeros(n, n), DVector::zeros(n));
        for _ in 0..4 {
            let x = state(&model, &mut r);
            let want = motion(&energies, &view(&x));
            code.evaluate(&params, &view(&x), &mut mass, &mut force)
                .expect("lengths match");
            close(
                &format!("{}: M", model.name),
                mass.as_slice(),
                want.mass.as_slice(),
            );
            close(
                &format!("{}: f", model.name),
                force.as_slice(),
                want.force.as_slice(),
            );
        }
        eprintln!(
            "{}: n = {n}, {} nodes (model {})",
            model.name,
            code.nodes(),
            model.tape.len()
        );
    }
}

#[test]
fn wrong_lengths_are_errors_and_wrong_buffers_are_resized() {
    let model = &models()[0];
    let code = motion_code(model).expect("within budget");
    let x = state(model, &mut Xorshift(7));
    let (mut mass, mut force) = (DMatrix::zeros(0, 0), DVector::zeros(3));
    code.evaluate(&[70.0, 35e3, 1e3], &view(&x), &mut mass, &mut force)
        .expect("lengths match");
    assert_eq!((mass.shape(), force.len()), ((1, 1), 1));
    let short = MotionState {
        udd: &[],
        ..view(&x)
    };
    let e = code.evaluate(&[70.0, 35e3, 1e3], &short, &mut mass, &mut force);
    let want = LengthError {
        part: "udd",
        expected: 2,
        found: 0,
    };
    assert_eq!(e, Err(want.clone()));
    assert_eq!(want.to_string(), "`udd` has 0 entries; the model has 2");
}

#[test]
fn a_chain_of_30_links_fits_the_budget_and_one_of_40_does_not() {
    let code =
        |links| motion_code(&compile_text(&support::chain_model(links)).unwrap().members[0].model);
    assert!(code(30).is_some_and(|c| c.nodes() <= BUDGET));
    assert!(code(40).is_none());
}
