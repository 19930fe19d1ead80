//! The damped natural modes of a model with dampers, one for each undamped mode and in its
//! order (ascending undamped frequency), for damping of any kind, classical or not.
//!
//! In the undamped modes' coordinates (`q = Φ y`, `Φᵀ M Φ = I`, `Φᵀ K Φ = Ω²`) the damping is
//! `C̃ = Φᵀ C Φ`. Modes that `C̃` does not couple (each off-diagonal entry at most `1e-12`
//! of C̃'s largest entry) are one oscillator each, `y'' + c̃ y' + ω² y = 0`, solved in
//! closed form: classical damping `C = a M + b K` gives every mode its
//! `zeta = a / (2 w) + b w / 2`. The modes that `C̃` couples, directly or through others,
//! form a group whose state matrix `[[0, I], [-Ω², -C̃]]` is solved for its eigenvalues
//! `λ`; each is given to an undamped mode by its eigenvector, not by its size: the
//! displacement part `y` of the eigenvector (the null vector of `λ² I + λ C̃ + Ω²`, by an
//! SVD) has the participation `|y_i|² / |y|²` in mode i, and the eigenvalues are given to
//! the modes, two to each, so that the participations' sum is largest (the Hungarian
//! method); a conjugate pair that this splits between two modes is put in one of them, the
//! one that keeps the larger sum. A mode that receives a conjugate pair `-zeta w ± i w_d`
//! is underdamped; one that receives two real eigenvalues `r1`, `r2` is overdamped (or
//! critically damped), with `w = sqrt(r1 r2)` and `zeta = -(r1 + r2) / (2 w)`.

mod assign;

use crate::LinearSystem;
use crate::modal::Modes;
use assign::Entry;
use nalgebra::{Complex, DMatrix};

/// Off-diagonal entries of the modal damping at most this fraction of its largest entry do
/// not couple two modes (round-off of a classical `Φᵀ C Φ`).
const UNCOUPLED: f64 = 1e-12;

/// An eigenvalue whose imaginary part is at most this fraction of the group's largest
/// eigenvalue is real.
const REAL: f64 = 1e-12;

/// One damped mode: its natural frequency, damping ratio, damped natural frequency and
/// decay rates.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DampedMode {
    /// `w / 2 pi`, Hz: the modulus of the mode's eigenvalue, or `sqrt(r1 r2)` of its two
    /// real eigenvalues (the undamped mode's frequency when the mode is uncoupled).
    pub natural_frequency_hz: f64,
    /// `zeta = -Re(lambda) / |lambda|`, or `-(r1 + r2) / (2 w)` of an overdamped mode's two
    /// real eigenvalues (1 or more); infinite for a damped zero-frequency mode, 0 for an
    /// undamped one.
    pub damping_ratio: f64,
    /// `Im(lambda) / 2 pi`, Hz: `w sqrt(1 - zeta^2)`, 0 for an overdamped mode.
    pub damped_frequency_hz: f64,
    /// The rates at which the mode decays, 1/s: one, `zeta w = -Re(lambda)`, for an
    /// underdamped mode; two, `-r1` and `-r2` (the slower first), for an overdamped mode.
    pub decay_rates_per_s: Vec<f64>,
}

/// The damped modes of `system` (its own dampers, `C`), one for each undamped mode in the
/// order of [`LinearSystem::modes`], or `None` when the undamped modes cannot be had or the
/// eigenvalue iteration does not converge. See the [module](self) for how a state
/// eigenvalue is given to an undamped mode.
///
/// ```
/// use humanvib::{human_model, Model};
/// use humanvib::damped_modes::damped_modes;
///
/// human_model! {
///     /// A mass on a spring and a damper: zeta = c / (2 sqrt(k m)) = 0.1.
///     pub model Damped {
///         parameters { m = 4 kg; k = 400 N/m; c = 8 N*s/m; }
///         coordinates { z }
///         supports { floor }
///         bodies { b: point(m) at (0 m, z); }
///         springs { k: b.z - floor.z; }
///         dampers { c: b.z - floor.z; }
///     }
/// }
///
/// let modes = damped_modes(&Damped.linear_system()).unwrap();
/// let fn_hz = 10.0 / std::f64::consts::TAU;
/// assert!((modes[0].natural_frequency_hz - fn_hz).abs() < 1e-12);
/// assert!((modes[0].damping_ratio - 0.1).abs() < 1e-12);
/// assert!((modes[0].damped_frequency_hz - fn_hz * 0.99f64.sqrt()).abs() < 1e-12);
/// // zeta w = c / (2 m) = 1/s.
/// assert_eq!(modes[0].decay_rates_per_s.len(), 1);
/// assert!((modes[0].decay_rates_per_s[0] - 1.0).abs() < 1e-12);
/// ```
pub fn damped_modes(system: &LinearSystem) -> Option<Vec<DampedMode>> {
    let modes = system.modes().ok()?;
    damped_modes_of(&system.damping, &modes)
}

/// The damped modes of `system` with its own dampers, entry i that of undamped mode i
/// (`modes`, as [`LinearSystem::modes`] gives them); without dampers, or where the state
/// matrix's eigenvalues cannot be had, the undamped modes (ratio 0, decay rate 0). What
/// `humanvib modes` prints and its JSON's `damping_ratios` hold.
///
/// ```
/// use humanvib::{human_model, Model};
/// use humanvib::damped_modes::damped_or_undamped;
///
/// human_model! {
///     /// A mass on a spring, no damper.
///     pub model Bare {
///         parameters { m = 4 kg; k = 400 N/m; }
///         coordinates { z }
///         supports { floor }
///         bodies { b: point(m) at (0 m, z); }
///         springs { k: b.z - floor.z; }
///     }
/// }
///
/// let system = Bare.linear_system();
/// let modes = damped_or_undamped(&system, &system.modes().unwrap());
/// assert_eq!(modes[0].damping_ratio, 0.0);
/// assert_eq!(modes[0].damped_frequency_hz, modes[0].natural_frequency_hz);
/// ```
pub fn damped_or_undamped(system: &LinearSystem, modes: &Modes) -> Vec<DampedMode> {
    let undamped = || {
        modes
            .frequencies_hz()
            .into_iter()
            .map(|f| DampedMode {
                natural_frequency_hz: f,
                damping_ratio: 0.0,
                damped_frequency_hz: f,
                decay_rates_per_s: vec![0.0],
            })
            .collect()
    };
    if system.damping.iter().all(|v| *v == 0.0) {
        return undamped();
    }
    damped_modes_of(&system.damping, modes).unwrap_or_else(undamped)
}

/// The damped modes with the damping matrix `damping` of a model whose undamped modes are
/// `modes` (mass-normalized, as [`LinearSystem::modes`] gives them), in their order; `None`
/// when the eigenvalue iteration does not converge.
pub fn damped_modes_of(damping: &DMatrix<f64>, modes: &Modes) -> Option<Vec<DampedMode>> {
    let n = modes.len();
    let phi = DMatrix::from_fn(n, n, |i, j| modes.modes[j].shape[i]);
    let modal = phi.transpose() * damping * &phi;
    let omega: Vec<f64> = modes.modes.iter().map(|m| m.omega).collect();
    let mut result: Vec<Option<DampedMode>> = vec![None; n];
    for group in groups(&modal) {
        if let [i] = group[..] {
            result[i] = Some(oscillator(modal[(i, i)], omega[i]));
        } else {
            for (i, mode) in group.iter().zip(coupled(&group, &modal, &omega)?) {
                result[*i] = Some(mode);
            }
        }
    }
    result.into_iter().collect()
}

/// The modes coupled by the modal damping, directly or through others: each group
/// ascending, the groups in the order of their first mode.
fn groups(modal: &DMatrix<f64>) -> Vec<Vec<usize>> {
    let n = modal.nrows();
    let threshold = UNCOUPLED * modal.amax();
    let mut group_of: Vec<Option<usize>> = vec![None; n];
    let mut groups = Vec::new();
    for start in 0..n {
        if group_of[start].is_some() {
            continue;
        }
        let mut members = vec![start];
        group_of[start] = Some(groups.len());
        let mut next = 0;
        while next < members.len() {
            let i = members[next];
            next += 1;
            for j in 0..n {
                let coupled = modal[(i, j)].abs().max(modal[(j, i)].abs()) > threshold;
                if group_of[j].is_none() && coupled {
                    group_of[j] = Some(groups.len());
                    members.push(j);
                }
            }
        }
        members.sort_unstable();
        groups.push(members);
    }
    groups
}

/// One uncoupled mode `y'' + c y' + w^2 y = 0` in closed form.
fn oscillator(c: f64, w: f64) -> DampedMode {
    let half = c / 2.0;
    let tau = std::f64::consts::TAU;
    if half < w {
        let damped = ((w - half) * (w + half)).sqrt();
        return DampedMode {
            natural_frequency_hz: w / tau,
            damping_ratio: half / w,
            damped_frequency_hz: damped / tau,
            decay_rates_per_s: vec![half],
        };
    }
    // Two real roots -half -+ s; the slow one as w^2 / fast, free of cancellation.
    let fast = half + ((half - w) * (half + w)).sqrt();
    let slow = if fast > 0.0 { w * w / fast } else { 0.0 };
    overdamped(slow, fast)
}

/// An overdamped mode of the decay rates `-r1`, `-r2` (in either order).
fn overdamped(a: f64, b: f64) -> DampedMode {
    let (slow, fast) = if a <= b { (a, b) } else { (b, a) };
    let w = (slow * fast).abs().sqrt();
    let damping_ratio = if w > 0.0 {
        (slow + fast) / (2.0 * w)
    } else if slow + fast > 0.0 {
        f64::INFINITY
    } else {
        0.0
    };
    DampedMode {
        natural_frequency_hz: w / std::f64::consts::TAU,
        damping_ratio,
        damped_frequency_hz: 0.0,
        decay_rates_per_s: vec![slow, fast],
    }
}

/// An underdamped mode of the eigenvalue `lambda` (upper half plane).
fn underdamped(lambda: Complex<f64>) -> DampedMode {
    let tau = std::f64::consts::TAU;
    let w = lambda.norm();
    DampedMode {
        natural_frequency_hz: w / tau,
        damping_ratio: -lambda.re / w,
        damped_frequency_hz: lambda.im / tau,
        decay_rates_per_s: vec![-lambda.re],
    }
}

/// The damped modes of a group of coupled modes, in the group's order: see the
/// [module](self).
fn coupled(group: &[usize], modal: &DMatrix<f64>, omega: &[f64]) -> Option<Vec<DampedMode>> {
    let g = group.len();
    let damping = DMatrix::from_fn(g, g, |i, j| modal[(group[i], group[j])]);
    let squares: Vec<f64> = group.iter().map(|&i| omega[i] * omega[i]).collect();
    let mut a = DMatrix::zeros(2 * g, 2 * g);
    a.view_mut((0, g), (g, g)).fill_with_identity();
    for i in 0..g {
        a[(g + i, i)] = -squares[i];
    }
    a.view_mut((g, g), (g, g)).copy_from(&(-&damping));
    let lambdas = nalgebra::Schur::try_new(a, 1e-14, 100_000)?.complex_eigenvalues();
    let scale = lambdas.iter().fold(0.0f64, |m, l| m.max(l.norm()));
    // The real eigenvalues, and one of each conjugate pair followed by its conjugate.
    let mut values = Vec::with_capacity(2 * g);
    let mut entries = Vec::with_capacity(2 * g);
    for l in lambdas.iter() {
        if l.im.abs() <= REAL * scale {
            let real = Complex::new(l.re, 0.0);
            entries.push(entry(real, &damping, &squares, None)?);
            values.push(real);
        } else if l.im > 0.0 {
            let weights = entry(*l, &damping, &squares, Some(values.len() + 1))?;
            let partner = Entry {
                weights: weights.weights.clone(),
                partner: Some(values.len()),
            };
            entries.extend([weights, partner]);
            values.extend([*l, l.conj()]);
        }
    }
    if values.len() != 2 * g {
        return None;
    }
    let mode_of = assign::assign(&entries);
    let modes = (0..g).map(|m| {
        let mine: Vec<usize> = (0..2 * g).filter(|&e| mode_of[e] == m).collect();
        match entries[mine[0]].partner {
            Some(_) => underdamped(Complex::new(values[mine[0]].re, values[mine[0]].im.abs())),
            None => overdamped(-values[mine[0]].re, -values[mine[1]].re),
        }
    });
    Some(modes.collect())
}

/// The eigenvalue `lambda`'s participations in the group's modes: `|y_i|^2 / |y|^2` of the
/// null vector `y` of `lambda^2 I + lambda C + diag(squares)`.
fn entry(
    lambda: Complex<f64>,
    damping: &DMatrix<f64>,
    squares: &[f64],
    partner: Option<usize>,
) -> Option<Entry> {
    let g = squares.len();
    let pencil = DMatrix::from_fn(g, g, |i, j| {
        let diagonal = if i == j {
            lambda * lambda + squares[i]
        } else {
            Complex::new(0.0, 0.0)
        };
        diagonal + lambda * damping[(i, j)]
    });
    let svd = pencil.try_svd(false, true, f64::EPSILON, 10_000)?;
    let smallest = svd.singular_values.imin();
    let v_t = svd.v_t?;
    let y = v_t.row(smallest);
    let total: f64 = y.iter().map(|v| v.norm_sqr()).sum();
    if !(total > 0.0 && total.is_finite()) {
        return None;
    }
    Some(Entry {
        weights: y.iter().map(|v| v.norm_sqr() / total).collect(),
        partner,
    })
}
