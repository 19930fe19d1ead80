//! Damping chosen at run time, and the system it completes.

use super::ResponseError;
use crate::LinearSystem;
use crate::modal::{self, Modes};
use humanvib_core::linalg::symmetric_part;
use nalgebra::{DMatrix, SymmetricEigen};
use std::str::FromStr;

/// Largest relative coupling `|c̃_ab| / √(c̃_aa c̃_bb)` of `Φᵀ C Φ` for which the model's
/// own damping still counts as classical. Round-off in `Φᵀ C Φ` is about `n ε` relative, so
/// this passes a classical matrix computed in double precision and refuses any coupling
/// that would change a response beyond about 1e-8.
pub(crate) const CLASSICAL_TOLERANCE: f64 = 1e-8;

/// Eigenvalues closer than this fraction of the largest are one repeated eigenvalue, whose
/// shapes the damping may rotate among themselves.
const REPEATED_RELATIVE: f64 = 1e-10;

/// How the system dissipates energy.
///
/// [`Damping::Model`] keeps the dampers written in the model (`C`, `Cu`, `Cuu` as
/// linearized). The other choices **replace** them, and must say how the supports' motion
/// enters the damping forces (`Cu`, `Cuu`):
///
/// * a mass-proportional or modal matrix `C` acts on the coordinates' velocities relative
///   to their quasi-static motion `q_s = S u`, with `S = -K⁺ Ku` the displacement the
///   supports would impose if they moved slowly (`K⁺` inverts `K` on its non-zero modes):
///   `D = ½ (q' - S u')ᵀ C (q' - S u')`, so `Cu = -C S` and `Cuu = Sᵀ C S`. Supports
///   moving the body rigidly are not resisted, and for one mass on a spring to a support,
///   `C = c` acts as a damper `c` between the mass and the support;
/// * the stiffness-proportional part `β K` of Rayleigh damping is a damper `β k` beside
///   every spring `k`, to supports too: `Cu = β Ku`, `Cuu = β Kuu` (the same `Cu` as the
///   construction above, and the same `Cuu` when the supports move together).
///
/// ```
/// use humanvib::response::Damping;
///
/// assert_eq!("none".parse::<Damping>()?, Damping::Model);
/// assert_eq!("zero".parse::<Damping>()?, Damping::Zero);
/// assert_eq!("rayleigh:0.5,1e-4".parse::<Damping>()?, Damping::Rayleigh { alpha: 0.5, beta: 1e-4 });
/// assert_eq!("modal:0.2".parse::<Damping>()?, Damping::Modal(0.2));
/// assert_eq!("modal:0.1,0.2".parse::<Damping>()?, Damping::ModalPerMode(vec![0.1, 0.2]));
/// assert_eq!(Damping::default(), Damping::Model);
/// # Ok::<(), humanvib::response::ResponseError>(())
/// ```
#[derive(Clone, Debug, PartialEq, Default)]
pub enum Damping {
    /// The model's own dampers (zero if it declares none), nothing added or replaced: `model`
    /// or `none`, as the command line's `--damping none`.
    #[default]
    Model,
    /// No damping at all, the model's own dampers removed too: `C`, `Cu`, `Cuu` are zero
    /// (`zero`).
    Zero,
    /// Rayleigh damping `C = α M + β K` (`α` in 1/s, `β` in s), both finite and `>= 0`;
    /// mode `i` gets the ratio `ζ_i = α / (2 ω_i) + β ω_i / 2`.
    Rayleigh {
        /// The mass-proportional coefficient `α`, 1/s.
        alpha: f64,
        /// The stiffness-proportional coefficient `β`, s.
        beta: f64,
    },
    /// One damping ratio `ζ` (finite, `>= 0`) for every mode:
    /// `C = M Φ diag(2 ζ ω_i) Φᵀ M` with the mass-normalized shapes `Φ`.
    Modal(f64),
    /// One damping ratio per mode, in ascending order of frequency.
    ModalPerMode(Vec<f64>),
}

impl FromStr for Damping {
    type Err = ResponseError;

    /// Parses `model` or `none` (the model's own dampers, [`Damping::Model`]), `zero`,
    /// `rayleigh:ALPHA,BETA`, `modal:ZETA` or `modal:ZETA1,ZETA2,...` (one per mode), in
    /// any case.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let text = s.trim();
        let bad = || ResponseError::Parse {
            what: "damping",
            text: s.to_string(),
            expected: "`model` or `none` (the model's own dampers), `zero`, \
                       `rayleigh:ALPHA,BETA`, `modal:ZETA` or `modal:ZETA1,ZETA2,...`",
        };
        let numbers = |list: &str| -> Result<Vec<f64>, ResponseError> {
            list.split(',')
                .map(|v| v.trim().parse::<f64>().map_err(|_| bad()))
                .collect()
        };
        let lower = text.to_ascii_lowercase();
        match lower.as_str() {
            "model" | "none" => return Ok(Damping::Model),
            "zero" => return Ok(Damping::Zero),
            _ => {}
        }
        if let Some(rest) = lower.strip_prefix("rayleigh:") {
            match numbers(rest)?.as_slice() {
                &[alpha, beta] => Ok(Damping::Rayleigh { alpha, beta }),
                _ => Err(bad()),
            }
        } else if let Some(rest) = lower.strip_prefix("modal:") {
            let zetas = numbers(rest)?;
            match zetas.as_slice() {
                &[zeta] => Ok(Damping::Modal(zeta)),
                _ => Ok(Damping::ModalPerMode(zetas)),
            }
        } else {
            Err(bad())
        }
    }
}

/// The undamped modes with the damping's diagonal in them.
#[derive(Clone, Debug)]
pub(crate) struct ModalBasis {
    /// Mass-normalized shapes as columns (rotated within repeated eigenvalues so that
    /// `Φᵀ C Φ` is diagonal).
    pub(crate) shapes: DMatrix<f64>,
    /// `ω_i²`.
    pub(crate) eigenvalues: Vec<f64>,
    /// `(Φᵀ C Φ)_ii = 2 ζ_i ω_i`.
    pub(crate) damping: Vec<f64>,
}

/// A [`LinearSystem`] completed by a [`Damping`] choice: the matrices every response uses,
/// and the modes for modal superposition.
///
/// ```
/// use humanvib::{human_model, Model};
/// use humanvib::response::{DampedSystem, Damping};
///
/// human_model! {
///     pub model Bouncer {
///         parameters { m = 70 kg; k = 35 kN/m; }
///         gravity 9.81 m/s^2 along -z;
///         coordinates { z }
///         supports { floor }
///         bodies { body: point(m) at (0 m, z); }
///         springs { k: body.z - floor.z; }
///     }
/// }
///
/// let damped = DampedSystem::new(&Bouncer.linear_system(), Damping::Modal(0.3))?;
/// // One mode: C = 2 ζ ω m, and the damper acts between the body and the floor.
/// let omega = (35_000.0f64 / 70.0).sqrt();
/// assert!((damped.damping_matrix()[(0, 0)] - 2.0 * 0.3 * omega * 70.0).abs() < 1e-9);
/// assert!((damped.support_damping()[(0, 1)] + 2.0 * 0.3 * omega * 70.0).abs() < 1e-9);
/// assert!((damped.modal_damping_ratios().unwrap()[0] - 0.3).abs() < 1e-12);
/// # Ok::<(), humanvib::response::ResponseError>(())
/// ```
#[derive(Clone, Debug)]
pub struct DampedSystem {
    pub(crate) system: LinearSystem,
    damping: Damping,
    pub(crate) c: DMatrix<f64>,
    pub(crate) cu: DMatrix<f64>,
    pub(crate) cuu: DMatrix<f64>,
    modes: Modes,
    /// `S = -K⁺ Ku` (n × 2s).
    pub(crate) quasi_static: DMatrix<f64>,
    /// The modal basis, or the worst coupling `(a, b, coupling)` of a non-classical `C`.
    pub(crate) modal: Result<ModalBasis, (usize, usize, f64)>,
}

impl DampedSystem {
    /// Checks `system`'s matrices (shapes, finite entries), computes its modes and builds
    /// the damping matrices of `damping`.
    ///
    /// Errors: a matrix of the wrong shape or with a non-finite entry, modes that cannot
    /// be computed ([`ResponseError::Modal`]), damping parameters that are negative or not
    /// finite, or per-mode ratios whose number is not the number of modes. A model whose
    /// own damping is not classical is accepted (the direct method handles it); only the
    /// modal method refuses it.
    pub fn new(system: &LinearSystem, damping: Damping) -> Result<Self, ResponseError> {
        check_system(system)?;
        let modes = modal::solve(&system.mass, &system.stiffness)?;
        let n = system.dof();
        let phi = DMatrix::from_fn(n, n, |r, c| modes.modes[c].shape[r]);
        let eigenvalues: Vec<f64> = modes.modes.iter().map(|m| m.eigenvalue).collect();
        let omegas: Vec<f64> = modes.modes.iter().map(|m| m.omega).collect();

        // S = -Φ Λ⁺ Φᵀ Ku: K⁻¹ = Φ Λ⁻¹ Φᵀ on the non-zero modes.
        let mut scaled = phi.transpose() * &system.support_stiffness;
        for (i, &lambda) in eigenvalues.iter().enumerate() {
            let factor = if lambda > 0.0 { -1.0 / lambda } else { 0.0 };
            scaled.row_mut(i).scale_mut(factor);
        }
        let quasi_static = &phi * scaled;

        let diagonal: Option<Vec<f64>> = match &damping {
            Damping::Model => None,
            Damping::Zero => Some(vec![0.0; n]),
            Damping::Rayleigh { alpha, beta } => {
                check_nonnegative("alpha", *alpha)?;
                check_nonnegative("beta", *beta)?;
                Some(eigenvalues.iter().map(|l| alpha + beta * l).collect())
            }
            Damping::Modal(zeta) => {
                check_nonnegative("zeta", *zeta)?;
                Some(omegas.iter().map(|w| 2.0 * zeta * w).collect())
            }
            Damping::ModalPerMode(zetas) => {
                if zetas.len() != n {
                    return Err(ResponseError::DampingRatioCount {
                        expected: n,
                        found: zetas.len(),
                    });
                }
                for (i, z) in zetas.iter().enumerate() {
                    check_nonnegative(&format!("zeta[{i}]"), *z)?;
                }
                Some(
                    zetas
                        .iter()
                        .zip(&omegas)
                        .map(|(z, w)| 2.0 * z * w)
                        .collect(),
                )
            }
        };

        let (c, cu, cuu, modal) = match diagonal {
            None => {
                let c = system.damping.clone();
                let modal = classical_basis(phi, eigenvalues, &c);
                (
                    c,
                    system.support_damping.clone(),
                    system.support_damping_uu.clone(),
                    modal,
                )
            }
            Some(diagonal) => {
                let c = match &damping {
                    Damping::Zero => DMatrix::zeros(n, n),
                    Damping::Rayleigh { alpha, beta } => {
                        &system.mass * *alpha + &system.stiffness * *beta
                    }
                    // C = M Φ diag(c_i) Φᵀ M, so that Φᵀ C Φ = diag(c_i) as ΦᵀMΦ = I.
                    _ => {
                        let m_phi = &system.mass * &phi;
                        let mut scaled = m_phi.clone();
                        for (j, d) in diagonal.iter().enumerate() {
                            scaled.column_mut(j).scale_mut(*d);
                        }
                        symmetric_part(&(scaled * m_phi.transpose()))
                    }
                };
                // The stiffness-proportional part is a damper beside every spring, so it
                // takes the full Hessian: Cu = β Ku, Cuu = β Kuu; the rest acts on the
                // motion relative to the quasi-static one: Cu = -C S, Cuu = Sᵀ C S.
                let (relative_part, beta) = match &damping {
                    Damping::Rayleigh { alpha, beta } => (&system.mass * *alpha, *beta),
                    _ => (c.clone(), 0.0),
                };
                let cu = -(&relative_part * &quasi_static) + &system.support_stiffness * beta;
                let cuu = symmetric_part(
                    &(quasi_static.transpose() * &relative_part * &quasi_static
                        + &system.support_stiffness_uu * beta),
                );
                let modal = Ok(ModalBasis {
                    shapes: phi,
                    eigenvalues,
                    damping: diagonal,
                });
                (c, cu, cuu, modal)
            }
        };
        Ok(DampedSystem {
            system: system.clone(),
            damping,
            c,
            cu,
            cuu,
            modes,
            quasi_static,
            modal,
        })
    }

    /// The undamped system.
    pub fn system(&self) -> &LinearSystem {
        &self.system
    }

    /// The damping choice.
    pub fn damping(&self) -> &Damping {
        &self.damping
    }

    /// The damping matrix `C` (n × n) in use.
    pub fn damping_matrix(&self) -> &DMatrix<f64> {
        &self.c
    }

    /// The support-velocity coupling `Cu` (n × 2s) in use.
    pub fn support_damping(&self) -> &DMatrix<f64> {
        &self.cu
    }

    /// The support-support damping `Cuu` (2s × 2s) in use.
    pub fn support_damping_uu(&self) -> &DMatrix<f64> {
        &self.cuu
    }

    /// The undamped natural modes (those of `M` and `K`).
    pub fn modes(&self) -> &Modes {
        &self.modes
    }

    /// The quasi-static influence `S = -K⁺ Ku` (n × 2s): the coordinates' displacement per
    /// unit slow displacement of each support variable.
    pub fn quasi_static_influence(&self) -> &DMatrix<f64> {
        &self.quasi_static
    }

    /// Whether `Φᵀ C Φ` is diagonal (within 1e-8), so that modal superposition applies.
    /// Always true for [`Damping::Zero`], [`Damping::Rayleigh`] and the modal choices.
    pub fn is_classical(&self) -> bool {
        self.modal.is_ok()
    }

    /// The damping ratio of each mode, ascending by frequency, when the damping is
    /// classical: `ζ_i = (Φᵀ C Φ)_ii / (2 ω_i)`; a free (0 Hz) mode has 0 when undamped and
    /// infinity otherwise.
    pub fn modal_damping_ratios(&self) -> Option<Vec<f64>> {
        let basis = self.modal.as_ref().ok()?;
        Some(
            basis
                .eigenvalues
                .iter()
                .zip(&basis.damping)
                .map(|(l, c)| {
                    let omega = l.sqrt();
                    if omega > 0.0 {
                        c / (2.0 * omega)
                    } else if *c == 0.0 {
                        0.0
                    } else {
                        f64::INFINITY
                    }
                })
                .collect(),
        )
    }

    /// The modal basis, or the error saying why the modal method does not apply.
    pub(crate) fn modal_basis(&self) -> Result<&ModalBasis, ResponseError> {
        self.modal.as_ref().map_err(|&(mode_a, mode_b, coupling)| {
            ResponseError::NonClassicalDamping {
                mode_a,
                mode_b,
                coupling,
                tolerance: CLASSICAL_TOLERANCE,
            }
        })
    }
}

fn check_nonnegative(parameter: &str, value: f64) -> Result<(), ResponseError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ResponseError::InvalidDamping {
            parameter: parameter.to_string(),
            value,
            requirement: "must be finite and >= 0",
        })
    }
}

/// The modal basis of the model's own `C`, rotating shapes within repeated eigenvalues to
/// diagonalize it there (any basis of such a space is a set of modes), or the worst
/// off-diagonal coupling when `C` is not classical.
fn classical_basis(
    mut phi: DMatrix<f64>,
    eigenvalues: Vec<f64>,
    c: &DMatrix<f64>,
) -> Result<ModalBasis, (usize, usize, f64)> {
    let n = eigenvalues.len();
    let lambda_max = eigenvalues.iter().fold(0.0_f64, |a, l| a.max(l.abs()));
    let mut reduced = symmetric_part(&(phi.transpose() * c * &phi));
    let mut start = 0;
    while start < n {
        let mut end = start + 1;
        while end < n && eigenvalues[end] - eigenvalues[end - 1] <= REPEATED_RELATIVE * lambda_max {
            end += 1;
        }
        if end - start > 1 {
            let block = reduced.view((start, start), (end - start, end - start));
            if let Some(eigen) = SymmetricEigen::try_new(block.into_owned(), f64::EPSILON, 10_000) {
                let rotated = phi.columns(start, end - start) * &eigen.eigenvectors;
                phi.columns_mut(start, end - start).copy_from(&rotated);
            }
        }
        start = end;
    }
    if n > 1 {
        reduced = symmetric_part(&(phi.transpose() * c * &phi));
    }
    let diag_max = (0..n).fold(0.0_f64, |a, i| a.max(reduced[(i, i)].abs()));
    let mut worst: Option<(usize, usize, f64)> = None;
    for a in 0..n {
        for b in a + 1..n {
            let off = reduced[(a, b)].abs();
            if off == 0.0 {
                continue;
            }
            // The floor keeps round-off beside an undamped mode from counting as coupling.
            let scale = (reduced[(a, a)].abs() * reduced[(b, b)].abs())
                .sqrt()
                .max(1e-13 * diag_max);
            let coupling = if scale > 0.0 {
                off / scale
            } else {
                f64::INFINITY
            };
            if worst.is_none_or(|(_, _, w)| coupling > w) {
                worst = Some((a, b, coupling));
            }
        }
    }
    match worst {
        Some(w) if w.2 > CLASSICAL_TOLERANCE => Err(w),
        _ => Ok(ModalBasis {
            shapes: phi,
            damping: (0..n).map(|i| reduced[(i, i)]).collect(),
            eigenvalues,
        }),
    }
}

/// Checks every matrix's shape against the model's description, and that all are finite.
fn check_system(s: &LinearSystem) -> Result<(), ResponseError> {
    let n = s.info.dof();
    let v = s.info.support_vars();
    let o = s.info.outputs.len();
    let blocks: [(&'static str, &DMatrix<f64>, (usize, usize)); 11] = [
        ("mass", &s.mass, (n, n)),
        ("stiffness", &s.stiffness, (n, n)),
        ("damping", &s.damping, (n, n)),
        ("support_mass", &s.support_mass, (n, v)),
        ("support_stiffness", &s.support_stiffness, (n, v)),
        ("support_damping", &s.support_damping, (n, v)),
        ("support_mass_uu", &s.support_mass_uu, (v, v)),
        ("support_stiffness_uu", &s.support_stiffness_uu, (v, v)),
        ("support_damping_uu", &s.support_damping_uu, (v, v)),
        ("output_coordinates", &s.output_coordinates, (o, n)),
        ("output_supports", &s.output_supports, (o, v)),
    ];
    for (matrix, m, expected) in blocks {
        let found = (m.nrows(), m.ncols());
        if found != expected {
            return Err(ResponseError::Shape {
                matrix,
                expected,
                found,
            });
        }
        for row in 0..m.nrows() {
            for col in 0..m.ncols() {
                if !m[(row, col)].is_finite() {
                    return Err(ResponseError::NonFinite { matrix, row, col });
                }
            }
        }
    }
    Ok(())
}
