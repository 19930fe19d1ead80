//! The damped modes of `seated-pendulum-backrest-damped`, whose dampers (one beside every
//! spring) make its damping nearly, not exactly, proportional to its stiffness: each mode's
//! ratio is close to the modal projection `phi^T C phi / (2 w)` of its undamped mode,
//! computed here, at the same index, the top two overdamped.

use humanvib::Model;
use humanvib::damped_modes::damped_modes;
use humanvib_models::thesis::SeatedPendulumBackrestDamped;

#[test]
fn the_damped_seated_model_has_its_modal_projections_mode_by_mode() {
    let system = SeatedPendulumBackrestDamped.linear_system();
    let modes = system.modes().unwrap();
    let damped = damped_modes(&system).unwrap();
    assert_eq!(damped.len(), modes.len());
    let projections: Vec<f64> = modes
        .modes
        .iter()
        .map(|m| (m.shape.transpose() * &system.damping * &m.shape)[(0, 0)] / (2.0 * m.omega))
        .collect();
    for (i, (mode, projection)) in damped.iter().zip(&projections).enumerate() {
        let what = format!("mode {i}: {mode:?}, projection {projection}");
        assert!(
            (mode.damping_ratio - projection).abs() < TOLERANCE,
            "{what}"
        );
        let overdamped = *projection > 1.0;
        assert_eq!(
            mode.decay_rates_per_s.len(),
            1 + usize::from(overdamped),
            "{what}"
        );
        assert_eq!(mode.damped_frequency_hz == 0.0, overdamped, "{what}");
    }
    let n = damped.len();
    for (i, expected) in [(n - 2, 1.228), (n - 1, 1.248)] {
        assert!((projections[i] - expected).abs() < 5e-4, "{projections:?}");
        assert!(
            (damped[i].damping_ratio - expected).abs() < 5e-4,
            "{damped:?}"
        );
    }
    let at_68 = modes
        .modes
        .iter()
        .position(|m| (m.frequency_hz - 68.3).abs() < 0.05)
        .expect("a 68.3 Hz mode");
    assert!(
        (damped[at_68].damping_ratio - 0.798).abs() < 5e-4,
        "{damped:?}"
    );
}

/// How far the ratios may be from the modal projections: the damping's coupling of the modes
/// moves them by at most 3.3e-7 (measured; the modes it does not couple agree exactly).
const TOLERANCE: f64 = 1e-6;
