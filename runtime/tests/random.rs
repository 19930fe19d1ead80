//! Random response of linear models: closed forms of one oscillator under white noise, and
//! the PSD file's errors.

use humanvib::Model;
use humanvib::random::{Band, Psd, PsdError, random_response, trapezoid};
use humanvib::response::{Axis, DampedSystem, Damping, Excitation};
use nalgebra::Complex;
use std::f64::consts::PI;

const ZETA: f64 = 0.2;

/// `∫_a^b |T(r)|² dr` for `T = (1 + 2iζr) / (1 - r² + 2iζr)`, by hand.
///
/// `|T|² = (1 + 4ζ²r²) / ((1 - r²)² + 4ζ²r²)`, and `∫_0^∞ dr / ((1 - r²)² + 4ζ²r²) =
/// ∫_0^∞ r² dr / ((1 - r²)² + 4ζ²r²) = π / (4ζ)` (residues), so the whole integral is
/// `π (1 + 4ζ²) / (4ζ)`. The head `∫_0^a` is `a + 2a³/3 + O(a⁵)` (`|T|² = 1 + 2r² + ...`),
/// and with `β = 4ζ² - 2` the tail `∫_b^∞` is `4ζ²/b + (1 - 4ζ²β)/(3b³) + (4ζ²(β² - 1) -
/// β)/(5b⁵) + O(b⁻⁷)` (`|T|² = 4ζ²r⁻² + (1 - 4ζ²β) r⁻⁴ + (4ζ²(β² - 1) - β) r⁻⁶ + ...`).
fn transmissibility_integral(a: f64, b: f64) -> f64 {
    let z2 = ZETA * ZETA;
    let beta = 4.0 * z2 - 2.0;
    let whole = PI * (1.0 + 4.0 * z2) / (4.0 * ZETA);
    let head = a + 2.0 * a.powi(3) / 3.0;
    let tail = 4.0 * z2 / b
        + (1.0 - 4.0 * z2 * beta) / (3.0 * b.powi(3))
        + (4.0 * z2 * (beta * beta - 1.0) - beta) / (5.0 * b.powi(5));
    whole - head - tail
}

/// One mass on a spring and a damper to the seat: f0 = 1 Hz, zeta = 0.2.
fn system() -> DampedSystem {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/one-oscillator.hvm");
    let model = &humanvib::model_file::from_path(path).unwrap()[0];
    DampedSystem::new(&model.linear_system(), Damping::Model).unwrap()
}

#[test]
fn white_noise_through_one_oscillator_gives_the_closed_form_rms() {
    let (g0, a, b) = (0.04, 1e-3, 1000.0);
    let white = Psd::new(vec![a, b], vec![g0, g0]).unwrap();
    let band = Band {
        points: 100_001,
        ..Band::default()
    };
    let seat = Excitation::new(["seat"], Axis::Z);
    let r = random_response(&system(), &seat, &["body_z".into()], &white, &band, None).unwrap();
    // f0 = 1 Hz, so df = f0 dr = dr.
    let expected = (g0 * transmissibility_integral(a, b)).sqrt();
    let rms = r.outputs[0].rms;
    assert!(
        ((rms - expected) / expected).abs() < 1e-6,
        "{rms} vs {expected}"
    );
    assert!((r.input.rms - (g0 * (b - a)).sqrt()).abs() < 1e-12 * r.input.rms);
    assert_eq!(r.outputs[0].weighted_rms, None);
    // The output PSD is |H|^2 G with H = (k + i w c) / (k - m w^2 + i w c).
    let (k, c) = ((2.0 * PI).powi(2), 0.8 * PI);
    for i in [0, 1000, 30_000] {
        let w = 2.0 * PI * r.frequency_hz[i];
        let h = Complex::new(k, w * c) / Complex::new(k - w * w, w * c);
        let by_hand = h.norm_sqr() * g0;
        assert!((r.outputs[0].psd[i] - by_hand).abs() < 1e-12 * by_hand);
    }
}

#[test]
fn the_grid_passes_through_the_psd_frequencies_with_the_step_asked() {
    let psd = Psd::new(vec![1.0, 2.5, 3.0, 10.0], vec![1.0, 2.0, 0.5, 0.1]).unwrap();
    let band = Band {
        from_hz: Some(2.0),
        to_hz: Some(4.0),
        points: 5,
    };
    let grid = humanvib::random::band_grid(&psd, &band).unwrap();
    // Step at most 0.5: [2, 2.5] whole, [2.5, 3] whole, [3, 4] in two.
    assert_eq!(grid, vec![2.0, 2.5, 3.0, 3.5, 4.0]);
    // A band beyond the PSD is refused.
    let beyond = Band {
        to_hz: Some(11.0),
        ..band
    };
    let e = humanvib::random::band_grid(&psd, &beyond).unwrap_err();
    assert!(e.to_string().contains("not extrapolated"), "{e}");
}

#[test]
fn the_input_mean_square_is_exact_for_a_piecewise_linear_psd() {
    let psd = Psd::new(vec![1.0, 2.0, 4.0], vec![1.0, 3.0, 0.0]).unwrap();
    // By hand: 1 * (1 + 3) / 2 + 2 * (3 + 0) / 2 = 5.
    assert_eq!(psd.mean_square(), 5.0);
    assert_eq!(trapezoid(psd.frequency_hz(), psd.values()), 5.0);
    assert_eq!(psd.value_at(3.0), Some(1.5));
}

fn psd_error(text: &str) -> String {
    match Psd::from_text(text, "floor.csv") {
        Err(e @ PsdError::At(_)) => e.to_string(),
        other => panic!("expected an error at a place, got {other:?}"),
    }
}

#[test]
fn psd_file_errors_name_the_file_line_and_column() {
    let h = "frequency_hz,psd_m2_s4_per_hz\n";
    let cases = [
        (
            format!("{h}1,0.1\n2,-0.1\n"),
            "3:3: psd_m2_s4_per_hz -0.1 is negative; a power spectral density is >= 0",
        ),
        (
            format!("# floor\n{h}2,0.1\n1.5,0.1\n"),
            "4:1: frequency 1.5 Hz does not exceed the previous 2 Hz; frequencies must be \
             strictly increasing",
        ),
        (
            format!("{h}1,0.1\n2,x\n"),
            "3:3: psd_m2_s4_per_hz `x` is not a number",
        ),
        (
            format!("{h}1,0.1,3\n"),
            "2:7: 3 fields, but a PSD line has 2 (frequency_hz, psd_m2_s4_per_hz)",
        ),
        (
            "frequency_hz,psd\n1,0.1\n".to_string(),
            "1:1: the header must be `frequency_hz,psd_m2_s4_per_hz`, not `frequency_hz,psd`",
        ),
        (
            format!("{h}1,0.1\n"),
            "2:1: a PSD needs at least 2 frequencies, but it has 1",
        ),
        (
            format!("{h}0,0.1\n1,0.1\n"),
            "2:1: frequency_hz 0 must be positive",
        ),
    ];
    for (text, expected) in cases {
        assert_eq!(psd_error(&text), format!("floor.csv:{expected}"));
    }
}

#[test]
fn a_psd_file_reads_back_bit_for_bit() {
    let psd = Psd::new(vec![0.1, 1.0 / 3.0, 7.0], vec![1e-3, 0.1 + 0.2, 0.0]).unwrap();
    assert_eq!(Psd::from_text(&psd.to_csv(), "x.csv").unwrap(), psd);
}
