//! The checks' contract, each check triggered by a hand-made linearization whose numbers
//! are worked out by hand.

use super::*;
use crate::linearize::Matrices;
use CoordinateKind::{Angle, Length};

/// A model with `n` coordinates, no supports or outputs, the given M and K (row-major),
/// stretch gradients (one row per spring, row-major) and no load.
fn model(n: usize, mass: &[f64], stiffness: &[f64], gradients: &[f64]) -> Linearization {
    let m = |v: &[f64]| DMatrix::from_row_slice(n, n, v);
    let z = |r: usize, c: usize| DMatrix::zeros(r, c);
    Linearization {
        matrices: Matrices {
            mass: m(mass),
            stiffness: m(stiffness),
            damping: z(n, n),
            support_mass: z(n, 0),
            support_stiffness: z(n, 0),
            support_damping: z(n, 0),
            support_mass_uu: z(0, 0),
            support_stiffness_uu: z(0, 0),
            support_damping_uu: z(0, 0),
            output_coordinates: z(0, n),
            output_supports: z(0, 0),
        },
        gradient: DVector::zeros(n),
        gravity_force: DVector::zeros(n),
        force_scale: DVector::zeros(n),
        spring_forces: vec![0.0; gradients.len() / n.max(1)],
        spring_kinks: vec![],
        stretch_gradients: DMatrix::from_row_slice(gradients.len() / n.max(1), n, gradients),
    }
}

fn names<'a>(
    coordinates: &'a [&'a str],
    kinds: &'a [CoordinateKind],
    springs: &'a [&'a str],
) -> Names<'a> {
    Names {
        coordinates,
        kinds,
        springs,
        allow_free_modes: false,
    }
}

const TWO: [&str; 2] = ["z1", "z2"];
const LENGTHS: [CoordinateKind; 2] = [Length, Length];

/// Two lengths `z1`, `z2`, each on its own spring (`k1`, `k2`), of the given M and K
/// (row-major).
fn two(mass: &[f64; 4], stiffness: &[f64; 4]) -> Linearization {
    model(2, mass, stiffness, &[1.0, 0.0, 0.0, 1.0])
}

/// The one problem the checks find in `lin`, a model of [`two`].
fn only_problem_of_two(lin: &Linearization) -> Diagnostic {
    let mut d = check(lin, &names(&TWO, &LENGTHS, &["k1", "k2"]));
    assert_eq!(d.len(), 1, "{d:?}");
    d.remove(0)
}

#[test]
fn a_sound_model_passes() {
    // A mass m = 2 kg on a spring k = 100 N/m under gravity, the spring carrying m g:
    // M = 2, K = 100, no residual force.
    let mut lin = model(1, &[2.0], &[100.0], &[1.0]);
    lin.gravity_force[0] = -2.0 * 9.81;
    lin.force_scale[0] = 2.0 * 9.81;
    lin.spring_forces[0] = -2.0 * 9.81;
    assert_eq!(check(&lin, &names(&["z"], &[Length], &["k"])), vec![]);
}

#[test]
fn matrices_that_are_not_finite_stop_the_checks() {
    // Also massless and not an equilibrium: only the first finding is reported.
    let mut lin = model(1, &[f64::NAN], &[100.0], &[0.0]);
    lin.gradient[0] = 5.0;
    let d = check(&lin, &names(&["z"], &[Length], &["k"]));
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].culprit, Culprit::Model);
    assert_eq!(
        d[0].message,
        "the model's matrices are not finite at the operating point"
    );
}

#[test]
fn a_spring_acting_on_nothing_is_named() {
    // Springs k1 on z1, k2 on nothing, k3 on z2 - z1.
    let lin = model(
        2,
        &[1.0, 0.0, 0.0, 1.0],
        &[200.0, -100.0, -100.0, 100.0],
        &[1.0, 0.0, 0.0, 0.0, -1.0, 1.0],
    );
    let d = check(&lin, &names(&TWO, &LENGTHS, &["k1", "k2", "k3"]));
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].culprit, Culprit::Spring(1));
    assert_eq!(
        d[0].to_string(),
        "spring `k2` does not depend on any coordinate at the operating point (help: its \
         stretch must change when the model moves, e.g. `head.z - upper_torso.z`)"
    );
}

#[test]
fn a_coordinate_without_mass_is_named_once() {
    // M = diag(1, 0): z2 has no inertia; the mass matrix is then singular too, which is not
    // reported a second time.
    let lin = two(&[1.0, 0.0, 0.0, 0.0], &[100.0, 0.0, 0.0, 100.0]);
    let d = only_problem_of_two(&lin);
    assert_eq!(d.culprit, Culprit::Coordinate(1));
    assert!(d.message.starts_with("coordinate `z2` has no inertia"));
}

#[test]
fn a_combination_of_coordinates_without_mass_is_named_largest_first() {
    // M = [[4, 2], [2, 1]] has rank 1: (1, -2) / sqrt(5) moves no mass. Its larger entry
    // is z2's, so z2 comes first and is the culprit; both diagonal entries are positive.
    let lin = two(&[4.0, 2.0, 2.0, 1.0], &[100.0, 0.0, 0.0, 100.0]);
    let d = only_problem_of_two(&lin);
    assert_eq!(d.culprit, Culprit::Coordinate(1));
    assert_eq!(
        d.message,
        "the mass matrix is not positive definite: a combination of `z2`, `z1` moves no mass"
    );
}

#[test]
fn dampers_that_gain_energy_are_refused() {
    // C = [-1]: the motion gains energy 1/2 * 1 * q'^2 per unit rate.
    let mut lin = model(1, &[1.0], &[100.0], &[1.0]);
    lin.matrices.damping[(0, 0)] = -1.0;
    let d = check(&lin, &names(&["z"], &[Length], &["k"]));
    assert_eq!(d.len(), 1);
    assert!(
        d[0].message
            .starts_with("the damping matrix is not positive semi-definite")
    );
}

#[test]
fn a_force_no_spring_balances_is_reported_in_the_coordinates_unit() {
    // A 2 kg mass on z2 that no spring holds vertically: dV/dq = m g = 19.62 N, and on the
    // angle th a torque of 0.5 * 19.62 = 9.81 N*m.
    let mut lin = two(&[1.0, 0.0, 0.0, 1.0], &[100.0, 0.0, 0.0, 100.0]);
    lin.gradient[1] = 19.62;
    lin.gravity_force[1] = -19.62;
    lin.force_scale[1] = 19.62;
    let d = only_problem_of_two(&lin);
    assert_eq!(d.culprit, Culprit::Kinematics(1));
    assert!(d.message.starts_with(
        "the operating point is not an equilibrium of the potential as written: an unbalanced \
         generalized force of -19.62 N acts on `z2`"
    ));
    assert!(d.help.as_ref().unwrap().contains("operating_point settle"));
    lin.gradient[1] = 9.81;
    let d = check(&lin, &names(&["z", "th"], &[Length, Angle], &["k1", "k2"]));
    assert!(d[0].message.contains("of -9.810 N*m acts on `th`"));
    // A residual below 1e-9 of the coordinate's force scale is rounding, not a force; the
    // same residual is a force where the scale is small.
    lin.gradient[1] = 19.62e-10;
    assert_eq!(check(&lin, &names(&TWO, &LENGTHS, &["k1", "k2"])), vec![]);
    lin.force_scale[1] = 1.0;
    assert_eq!(check(&lin, &names(&TWO, &LENGTHS, &["k1", "k2"])).len(), 1);
}

#[test]
fn an_inverted_pendulum_is_unstable() {
    // A point mass m = 2 kg at l = 0.5 m above a pin: M = m l^2 = 0.5, K = -m g l = -9.81,
    // omega^2 = K / M = -19.62.
    let lin = model(1, &[0.5], &[-9.81], &[]);
    let d = check(&lin, &names(&["th"], &[Angle], &[]));
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].culprit, Culprit::Kinematics(0));
    assert_eq!(
        d[0].message,
        "the operating point is an unstable equilibrium: a mode in `th` has negative \
         stiffness (omega^2 = -19.62 rad^2/s^2); `th` has stiffness -9.810 N*m/rad"
    );
    // Hanging, or standing on a spring stiffer than m g l = 9.81 N*m/rad.
    let help = d[0].help.as_deref().unwrap();
    assert!(help.contains("meant to hang rests below its pin"), "{help}");
    assert!(
        help.contains("needs at least 9.810 N*m/rad more on `th`"),
        "{help}"
    );
}

#[test]
fn a_free_mode_is_refused_unless_allowed() {
    // Masses 4 and 1 kg joined by k = 100 N/m, nothing to the ground: omega^2 = 0 for the
    // rigid motion (1, 1) and k (1/4 + 1/1) = 125 for the other. In the energy norm z1
    // (sqrt(4)) outweighs z2 (sqrt(1)).
    let lin = model(
        2,
        &[4.0, 0.0, 0.0, 1.0],
        &[100.0, -100.0, -100.0, 100.0],
        &[-1.0, 1.0],
    );
    let mut n = names(&TWO, &LENGTHS, &["k"]);
    let d = check(&lin, &n);
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].culprit, Culprit::Coordinate(0));
    assert_eq!(
        d[0].message,
        "the model has a free (zero-stiffness) mode: `z1`, `z2` can move without any spring \
         resisting"
    );
    n.allow_free_modes = true;
    assert_eq!(check(&lin, &n), vec![]);
}

#[test]
fn a_weak_spring_is_named_for_what_was_measured_not_as_no_spring() {
    // Two unit masses, one on k = 1e12 N/m, the other on k = 100 N/m: omega^2 = 1e12 and
    // 100, 1e-10 of the stiffest, too weak to tell from free, but a spring does hold z2.
    let lin = two(&[1.0, 0.0, 0.0, 1.0], &[1e12, 0.0, 0.0, 100.0]);
    let d = only_problem_of_two(&lin);
    assert_eq!(d.culprit, Culprit::Coordinate(1));
    assert_eq!(
        d.message,
        "the model has a nearly free mode: `z2` is held only by omega^2 = 100.0 rad^2/s^2, \
         below 1e-9 of its stiffest mode's 1.000e12 rad^2/s^2, too weak to tell from a free mode"
    );
    // Within 1e9 of the stiffest, the same weak spring is sound.
    let lin = two(&[1.0, 0.0, 0.0, 1.0], &[1e10, 0.0, 0.0, 100.0]);
    assert_eq!(check(&lin, &names(&TWO, &LENGTHS, &["k1", "k2"])), vec![]);
}

#[test]
fn parameters_must_be_finite_and_positive_where_asked() {
    let d = check_parameters(&[
        ("m", 70.0, true),
        ("k", 0.0, true),
        ("x", f64::NAN, false),
        ("y", -1.0, false),
    ]);
    assert_eq!(d.len(), 2);
    assert_eq!(d[0].culprit, Culprit::Parameter(1));
    assert_eq!(
        d[0].to_string(),
        "parameter `k` must be finite and positive, but it is 0"
    );
    assert_eq!(d[1].culprit, Culprit::Parameter(2));
    assert_eq!(
        d[1].to_string(),
        "parameter `x` must be finite, but it is NaN"
    );
}
