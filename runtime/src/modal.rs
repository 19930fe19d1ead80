//! Natural modes: the generalized symmetric eigenproblem `K φ = ω² M φ`.
//!
//! [`solve`] takes a mass matrix `M` (symmetric positive definite) and a
//! stiffness matrix `K` (symmetric positive semi-definite) and returns every
//! natural mode, ascending by frequency, with mass-normalized shapes.
//!
//! Method: `M = L Lᵀ` (Cholesky), `A = L⁻¹ K L⁻ᵀ` by triangular solves,
//! `A y = λ y` by [`nalgebra::SymmetricEigen`], `φ = L⁻ᵀ y`; then, when a
//! residual is above `1e-11`, up to [`SolveOptions::refinement_steps`]
//! Newton refinement steps on the whole decomposition (see [`SolveOptions`]).
//! The solver works with the symmetric parts `(M + Mᵀ)/2` and `(K + Kᵀ)/2`
//! of matrices that passed the symmetry check.

use std::fmt;

use humanvib_core::linalg::{
    self, CholeskyError, Factor, all_finite, lower_inverse_transposed, matmul, symmetric_part,
    symmetrized,
};
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// Eigenvalues with `|λ| <= ZERO_RELATIVE * max |λ|` may be zero-frequency
/// (free, rigid-body) modes. A dense symmetric solver's eigenvalues carry an
/// absolute error of a few `ε ‖A‖₂` (`ε` = 2.2e-16, `‖A‖₂ = max |λ|`), so this
/// leaves a margin of about 10⁶ over round-off.
const ZERO_RELATIVE: f64 = 1e-9;

/// Inside that band, a mode's eigenvalue still counts as non-zero when its
/// Rayleigh quotient exceeds this multiple of its error bound (the residual
/// in the `M⁻¹` norm plus the round-off of `φᵀKφ`): after refinement, soft
/// modes of models with stiffness ratios beyond 10⁹ are resolved, not zeroed.
const CERTIFY_FACTOR: f64 = 100.0;

/// Refinement runs only when some mode's residual is above this.
const REFINE_ABOVE: f64 = 1e-11;

/// A refinement step must not degrade `max |ΦᵀMΦ - I|` beyond this (or
/// beyond the previous value, if larger).
const ORTHONORMAL_OK: f64 = 1e-12;

/// One natural mode.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Mode {
    /// The eigenvalue `ω²`, in rad²/s²; exactly 0 for a zero-frequency mode.
    pub eigenvalue: f64,
    /// The circular natural frequency `ω = √λ`, in rad/s.
    pub omega: f64,
    /// The natural frequency `ω / 2π`, in Hz.
    pub frequency_hz: f64,
    /// The mode shape, mass-normalized (`φᵀ M φ = 1`); its sign is chosen so
    /// that its entry of largest magnitude is positive.
    pub shape: DVector<f64>,
    /// The same vector scaled so that its entry of largest magnitude (the
    /// lowest index among ties) is exactly `+1`.
    pub unit_shape: DVector<f64>,
    /// The relative residual `‖Kφ - λMφ‖ / max(‖Kφ‖, |λ| ‖Mφ‖)` (2-norms),
    /// 0 when the denominator is 0. For a zero-frequency mode `|λ|` is
    /// replaced by the zero threshold `1e-9 · max |λ|`, since its residual
    /// would otherwise be a ratio of two round-off errors.
    pub residual: f64,
}

/// All natural modes of a model, ascending by frequency.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Modes {
    /// The modes, ascending by eigenvalue (so by frequency).
    pub modes: Vec<Mode>,
}

impl Modes {
    /// The natural frequencies in Hz, ascending.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.frequency_hz).collect()
    }

    /// The number of modes (the number of coordinates).
    pub fn len(&self) -> usize {
        self.modes.len()
    }

    /// Whether there are no modes (never the case for a successful solve).
    pub fn is_empty(&self) -> bool {
        self.modes.is_empty()
    }

    /// The largest residual of any mode (0 when there are none): a check of
    /// the solution's quality, about 1e-13 or better for sound input.
    pub fn max_residual(&self) -> f64 {
        self.modes.iter().map(|m| m.residual).fold(0.0, f64::max)
    }
}

/// Settings of [`solve_with`]; [`Default`] gives those of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveOptions {
    /// Cap on the iterations of the symmetric eigen-solver (all its QR sweeps
    /// together); it usually needs about two per mode. Must be at least 1.
    /// Default 10 000.
    pub max_iterations: usize,
    /// Largest accepted relative asymmetry `|a_ij - a_ji| / s_ij`, with
    /// `s_ij = max(|a_ij|, |a_ji|, √(|a_ii| |a_jj|))`: round-off in assembled
    /// matrices passes, a wrong entry does not. Must not be negative or NaN;
    /// infinity disables the check. Default 1e-9.
    pub symmetry_tolerance: f64,
    /// Maximum number of refinement steps, taken only while some residual is
    /// above 1e-11; 0 disables refinement. Default 2.
    ///
    /// Why: the dense eigen-solver's error is about `ε max |λ|` in absolute
    /// terms, so in badly scaled models (stiffnesses of 1e6 N/m beside
    /// 10 N·m/rad) the low modes come out with residuals near 1e-9. Each step
    /// is a Newton step on `ΦᵀKΦ = Λ`, `ΦᵀMΦ = I` (Ogita & Aishima, 2018):
    /// Rayleigh quotients update the eigenvalues, and the correction
    /// `Φ ← Φ (I + E)` re-orthonormalizes symmetrically, without the order
    /// bias of Gram–Schmidt, which would pollute low modes with high ones.
    /// Modes whose eigenvalues are too close to be separated by the step are
    /// rotated by a Rayleigh–Ritz solve within their group, so repeated
    /// frequencies keep independent, M-orthonormal shapes. A step is kept
    /// only if it lowers the largest residual without spoiling
    /// orthonormality.
    pub refinement_steps: usize,
}

impl Default for SolveOptions {
    fn default() -> Self {
        Self {
            max_iterations: 10_000,
            symmetry_tolerance: 1e-9,
            refinement_steps: 2,
        }
    }
}

/// Which input matrix an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MatrixKind {
    /// The mass matrix `M`.
    Mass,
    /// The stiffness matrix `K`.
    Stiffness,
}

impl fmt::Display for MatrixKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            MatrixKind::Mass => "mass",
            MatrixKind::Stiffness => "stiffness",
        })
    }
}

/// Why the modes could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ModalError {
    /// A matrix is not square.
    #[error(
        "the {matrix} matrix is {rows}×{cols}, but it must be square \
         (one row and one column per coordinate)"
    )]
    NotSquare {
        /// The matrix.
        matrix: MatrixKind,
        /// Its number of rows.
        rows: usize,
        /// Its number of columns.
        cols: usize,
    },
    /// The two matrices have different sizes.
    #[error(
        "the mass matrix is {mass}×{mass} but the stiffness matrix is \
         {stiffness}×{stiffness}: both need one row and column per coordinate"
    )]
    SizeMismatch {
        /// Rows (and columns) of the mass matrix.
        mass: usize,
        /// Rows (and columns) of the stiffness matrix.
        stiffness: usize,
    },
    /// Both matrices are 0×0.
    #[error(
        "the mass and stiffness matrices are empty (0×0): a model needs at least one coordinate"
    )]
    Empty,
    /// An entry is NaN or infinite (the first one in row-major order).
    #[error(
        "the {matrix} matrix has a non-finite entry (NaN or infinity) \
         at row {row}, column {col}"
    )]
    NonFinite {
        /// The matrix.
        matrix: MatrixKind,
        /// Row of the entry (0-based).
        row: usize,
        /// Column of the entry (0-based).
        col: usize,
    },
    /// A matrix is not symmetric; reports its worst pair of entries.
    #[error(
        "the {matrix} matrix is not symmetric: entry ({row}, {col}) is {value} \
         but entry ({col}, {row}) is {mirror} (relative difference {asymmetry:.3e}, \
         tolerance {tolerance:e})"
    )]
    NotSymmetric {
        /// The matrix.
        matrix: MatrixKind,
        /// Row of the upper entry (0-based, `row < col`).
        row: usize,
        /// Column of the upper entry (0-based).
        col: usize,
        /// The entry at `(row, col)`.
        value: f64,
        /// The entry at `(col, row)`.
        mirror: f64,
        /// Their relative difference (see [`SolveOptions::symmetry_tolerance`]).
        asymmetry: f64,
        /// The tolerance it exceeds.
        tolerance: f64,
    },
    /// The mass matrix is not positive definite: a coordinate has zero or
    /// negative mass, or its mass row depends on earlier rows.
    #[error(
        "the mass matrix is not positive definite: coordinate {index} has no \
         mass of its own (pivot {pivot:e} at row {index}); give every coordinate \
         a positive mass or inertia and remove dependent coordinates"
    )]
    MassNotPositiveDefinite {
        /// The coordinate (0-based): the first with a non-positive diagonal
        /// entry, else the row where the Cholesky factorization breaks down.
        index: usize,
        /// The diagonal entry or Cholesky pivot found there.
        pivot: f64,
    },
    /// The eigen-solver did not converge within its iteration cap.
    #[error(
        "the eigenvalue iteration did not converge within {iterations} iterations; \
         raise SolveOptions::max_iterations or check the matrices for extreme values"
    )]
    NoConvergence {
        /// The cap that was reached ([`SolveOptions::max_iterations`]).
        iterations: usize,
    },
    /// The stiffness matrix has a clearly negative eigenvalue: the model is
    /// unstable and has no real natural frequency.
    #[error(
        "the model is unstable: mode {mode} has eigenvalue ω² = {eigenvalue:e} rad²/s² \
         < 0, so the stiffness matrix is not positive semi-definite (look for a \
         negative spring or a statically unstable configuration)"
    )]
    Unstable {
        /// Index of the mode in ascending order (0-based; the most negative).
        mode: usize,
        /// Its eigenvalue `ω²` (rad²/s², negative).
        eigenvalue: f64,
    },
    /// An option of [`SolveOptions`] is out of range.
    #[error("invalid solver option `{option}`: {requirement}")]
    InvalidOption {
        /// The option's field name.
        option: &'static str,
        /// What is required of it.
        requirement: &'static str,
    },
    /// Intermediate values overflowed: entries too large, too small or too
    /// badly scaled for double precision.
    #[error(
        "the computation overflowed: the matrix entries are too large, too small \
         or too badly scaled for double precision"
    )]
    Overflow,
}

/// Computes all natural modes of `K φ = ω² M φ`, ascending by frequency,
/// with [`SolveOptions::default`].
///
/// `mass` must be symmetric positive definite and `stiffness` symmetric
/// positive semi-definite, both n×n with finite entries (SI units give
/// eigenvalues in rad²/s²). An eigenvalue within round-off of zero (inside
/// `|λ| <= 1e-9 · max |λ|` and not resolved from 0 by its error bound) is a
/// free (rigid-body) mode of frequency exactly 0; a negative one beyond
/// round-off is [`ModalError::Unstable`]. Never panics: bad input gives a
/// [`ModalError`].
///
/// # Example
///
/// Two masses in a chain, ground–k₁–m₁–k₂–m₂:
///
/// ```
/// use humanvib::modal::solve;
/// use nalgebra::DMatrix;
///
/// let (m1, m2, k1, k2) = (2.0, 1.0, 300.0, 100.0);
/// let mass = DMatrix::from_row_slice(2, 2, &[m1, 0.0, 0.0, m2]);
/// let stiffness = DMatrix::from_row_slice(2, 2, &[k1 + k2, -k2, -k2, k2]);
/// let modes = solve(&mass, &stiffness)?;
///
/// // det(K - λM) = 0: m1 m2 λ² - (m1 k2 + m2 (k1 + k2)) λ + k1 k2 = 0,
/// // here 2 λ² - 600 λ + 30000 = 0, so λ = 150 ∓ 50√3.
/// let lowest = 150.0 - 50.0 * 3f64.sqrt();
/// assert_eq!(modes.len(), 2);
/// assert!((modes.modes[0].eigenvalue - lowest).abs() < 1e-9 * lowest);
/// assert!((modes.frequencies_hz()[0] - lowest.sqrt() / std::f64::consts::TAU).abs() < 1e-9);
/// assert!(modes.max_residual() < 1e-12);
/// # Ok::<(), humanvib::modal::ModalError>(())
/// ```
pub fn solve(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<Modes, ModalError> {
    solve_with(mass, stiffness, &SolveOptions::default())
}

/// Same as [`solve`], with explicit [`SolveOptions`] (notably the cap on the
/// symmetric-eigen iterations, past which it returns
/// [`ModalError::NoConvergence`]).
pub fn solve_with(
    mass: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
    options: &SolveOptions,
) -> Result<Modes, ModalError> {
    check_options(options)?;
    let n = check_shapes(mass, stiffness)?;
    check_finite(mass, MatrixKind::Mass)?;
    check_finite(stiffness, MatrixKind::Stiffness)?;
    check_symmetric(mass, MatrixKind::Mass, options.symmetry_tolerance)?;
    check_symmetric(stiffness, MatrixKind::Stiffness, options.symmetry_tolerance)?;
    // Matrices that passed the check are usually exactly symmetric: use them as they are.
    let m = symmetrized(mass);
    let k = symmetrized(stiffness);

    let l = cholesky(&m)?;
    // A = L⁻¹ K L⁻ᵀ with the explicit (triangular) L⁻¹: at n of about 10 its products in
    // plain loops cost less than the triangular solves' set-up, and φ = L⁻ᵀ y is one more.
    // `l_inv_t` is L⁻ᵀ (L⁻¹ by rows).
    // Mass and stiffness matrices of models are mostly zeros, and so is L⁻¹ when M is
    // nearly diagonal: the products go over the non-zero entries of these factors.
    let l_inv_t = lower_inverse_transposed(&l).ok_or(ModalError::Overflow)?;
    let l_inv = l_inv_t.transpose();
    let a = Factor::new(&l_inv).congruence(&k);
    if !all_finite(&a) {
        return Err(ModalError::Overflow);
    }
    let eigen = SymmetricEigen::try_new(a, f64::EPSILON, options.max_iterations).ok_or(
        ModalError::NoConvergence {
            iterations: options.max_iterations,
        },
    )?;

    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
    let lambda_max = eigen.eigenvalues.amax();
    let zero_tol = ZERO_RELATIVE * lambda_max;
    if let Some(mode) = order.iter().position(|&i| eigen.eigenvalues[i] < -zero_tol) {
        return Err(ModalError::Unstable {
            mode,
            eigenvalue: eigen.eigenvalues[order[mode]],
        });
    }

    // φ = L⁻ᵀ y, the columns in ascending order of eigenvalue, then mass-normalized; `M X`
    // is scaled with them and reused for the residuals.
    let mut x = Factor::new(&l_inv_t).mul_columns(&eigen.eigenvectors, &order);
    let (m_factor, k_factor) = (Factor::new(&m), Factor::new(&k));
    let mut mx = m_factor.mul(&x);
    for j in 0..n {
        let columns = j * n..(j + 1) * n;
        let norm = dot(&x.as_slice()[columns.clone()], &mx.as_slice()[columns]).sqrt();
        x.column_mut(j).unscale_mut(norm);
        mx.column_mut(j).unscale_mut(norm);
    }
    if !all_finite(&x) {
        return Err(ModalError::Overflow);
    }
    let kx = k_factor.mul(&x);

    let problem = Problem {
        k: &k,
        m: &m,
        l,
        zero_tol,
    };
    // The Gram matrix of the first shapes is needed only if they are to be refined.
    let gram_above = if options.refinement_steps > 0 {
        REFINE_ABOVE
    } else {
        f64::INFINITY
    };
    let mut state = State::from_products(&problem, x, &kx, &mx, gram_above);
    for _ in 0..options.refinement_steps {
        if state.worst <= REFINE_ABOVE {
            break;
        }
        let Some(refined) = newton_step(&problem, &state.x, options.max_iterations) else {
            break;
        };
        let candidate = State::new(&problem, refined, f64::NEG_INFINITY);
        let orthonormal_bound = state.orthonormality.max(ORTHONORMAL_OK);
        if candidate.worst < state.worst && candidate.orthonormality <= orthonormal_bound {
            state = candidate;
        } else {
            break;
        }
    }

    build_modes(state)
}

/// The symmetrized problem and what the refinement loop reuses.
struct Problem<'a> {
    k: &'a DMatrix<f64>,
    m: &'a DMatrix<f64>,
    /// Cholesky factor of `m`.
    l: DMatrix<f64>,
    /// Eigenvalues of at most this magnitude may be zero-frequency modes.
    zero_tol: f64,
}

/// A candidate set of shapes (columns of `x`, M-normalized) with their
/// reported eigenvalues and residuals.
struct State {
    x: DMatrix<f64>,
    eigenvalues: Vec<f64>,
    residuals: Vec<f64>,
    worst: f64,
    /// `max |ΦᵀMΦ - I|`, computed only when `worst` is above the threshold given to
    /// [`State::new`] (else NaN, and never read: no refinement follows).
    orthonormality: f64,
}

impl State {
    fn new(problem: &Problem<'_>, x: DMatrix<f64>, gram_above: f64) -> Self {
        let kx = Factor::new(problem.k).mul(&x);
        let mx = Factor::new(problem.m).mul(&x);
        Self::from_products(problem, x, &kx, &mx, gram_above)
    }

    /// [`State::new`] given `K X` and `M X`.
    fn from_products(
        problem: &Problem<'_>,
        x: DMatrix<f64>,
        kx: &DMatrix<f64>,
        mx: &DMatrix<f64>,
        gram_above: f64,
    ) -> Self {
        let Problem { k, l, zero_tol, .. } = problem;
        let zero_tol = *zero_tol;
        let n = x.ncols();
        let mut eigenvalues = Vec::with_capacity(n);
        let mut residuals = Vec::with_capacity(n);
        for j in 0..n {
            let columns = j * n..(j + 1) * n;
            let (phi, kp, mp) = (
                &x.as_slice()[columns.clone()],
                &kx.as_slice()[columns.clone()],
                &mx.as_slice()[columns],
            );
            // The four sums in one pass (independent chains, each in index order).
            let (mut phi_kp, mut phi_mp, mut kp_kp, mut mp_mp) = (0.0, 0.0, 0.0, 0.0);
            for ((&p, &a), &b) in phi.iter().zip(kp).zip(mp) {
                phi_kp += p * a;
                phi_mp += p * b;
                kp_kp += a * a;
                mp_mp += b * b;
            }
            // Rayleigh quotient: exact to second order in the shape's error,
            // so better than the eigen-solver's value once shapes are refined.
            let rq = phi_kp / phi_mp;
            let residual_entries = || kp.iter().zip(mp).map(|(a, b)| a - b * rq);
            // Zero within round-off: inside the coarse band and not resolved
            // from 0 by the error bound ‖r‖ in the M⁻¹ norm (φᵀMφ = 1) plus
            // the round-off of φᵀKφ (which also covers round-off in K).
            let zero = rq.abs() <= zero_tol && {
                let r = DVector::from_iterator(kp.len(), residual_entries());
                let error_bound = l
                    .solve_lower_triangular(&r)
                    .map_or(f64::INFINITY, |scaled| norm2(&scaled));
                let rounding = n as f64 * f64::EPSILON * abs_quadratic_form(k, phi);
                rq.abs() <= CERTIFY_FACTOR * (error_bound + rounding)
            };
            let lambda = if zero { 0.0 } else { rq };
            let floor = if zero { zero_tol } else { 0.0 };
            let kp_norm = norm2_from_squares(kp_kp, || kp.iter().copied());
            let numerator = if zero {
                kp_norm
            } else {
                norm2_iter(residual_entries)
            };
            let mp_norm = norm2_from_squares(mp_mp, || mp.iter().copied());
            let denominator = kp_norm.max(lambda.abs().max(floor) * mp_norm);
            let residual = if denominator > 0.0 {
                numerator / denominator
            } else {
                // Kφ = 0 and λ = 0: exactly a zero-frequency mode.
                0.0
            };
            eigenvalues.push(lambda);
            residuals.push(residual);
        }
        // NaN (from overflow) must never look like a small residual.
        let worst =
            residuals.iter().fold(
                0.0_f64,
                |w, &r| {
                    if r.is_nan() { f64::INFINITY } else { w.max(r) }
                },
            );
        let orthonormality = if worst > gram_above {
            let gram = matmul(&x.transpose(), mx);
            (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .map(|(i, j)| (gram[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs())
                .fold(
                    0.0_f64,
                    |w, d| if d.is_nan() { f64::INFINITY } else { w.max(d) },
                )
        } else {
            f64::NAN
        };
        Self {
            x,
            eigenvalues,
            residuals,
            worst,
            orthonormality,
        }
    }
}

/// `|φ|ᵀ |K| |φ|` (entrywise absolute values), the scale of the round-off of `φᵀKφ`.
fn abs_quadratic_form(k: &DMatrix<f64>, phi: &[f64]) -> f64 {
    let n = phi.len();
    k.as_slice()
        .chunks_exact(n)
        .zip(phi)
        .map(|(column, p)| p.abs() * dot_abs(column, phi))
        .sum()
}

fn dot_abs(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x * y).abs()).sum()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn build_modes(state: State) -> Result<Modes, ModalError> {
    let n = state.eigenvalues.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| state.eigenvalues[i].total_cmp(&state.eigenvalues[j]));
    let mut modes = Vec::with_capacity(n);
    for (position, &j) in order.iter().enumerate() {
        let eigenvalue = state.eigenvalues[j];
        // Zero modes are exactly 0 here: what remains negative is certified.
        if eigenvalue < 0.0 {
            return Err(ModalError::Unstable {
                mode: position,
                eigenvalue,
            });
        }
        let mut shape: DVector<f64> = state.x.column(j).into_owned();
        let peak = largest_entry(&shape);
        if shape[peak] < 0.0 {
            shape.neg_mut();
        }
        let mut unit_shape = &shape / shape[peak];
        unit_shape[peak] = 1.0;
        let omega = eigenvalue.sqrt();
        let residual = state.residuals[j];
        if !(eigenvalue.is_finite()
            && residual.is_finite()
            && all_finite(&shape)
            && all_finite(&unit_shape))
        {
            return Err(ModalError::Overflow);
        }
        modes.push(Mode {
            eigenvalue,
            omega,
            frequency_hz: omega / std::f64::consts::TAU,
            shape,
            unit_shape,
            residual,
        });
    }
    Ok(Modes { modes })
}

/// Index of the entry of largest magnitude; the lowest index among ties.
fn largest_entry(v: &DVector<f64>) -> usize {
    let mut best = 0;
    for i in 1..v.len() {
        if v[i].abs() > v[best].abs() {
            best = i;
        }
    }
    best
}

/// One Newton step on `ΦᵀKΦ = Λ`, `ΦᵀMΦ = I` (Ogita & Aishima, 2018, in
/// the generalized form), then Rayleigh–Ritz within groups of eigenvalues
/// too close for the step to separate. `None` if the small eigen-solves fail.
fn newton_step(
    problem: &Problem<'_>,
    x: &DMatrix<f64>,
    max_iterations: usize,
) -> Option<DMatrix<f64>> {
    let (k, m) = (problem.k, problem.m);
    let n = x.ncols();
    let s = symmetric_part(&(x.transpose() * (k * x)));
    let r = DMatrix::identity(n, n) - symmetric_part(&(x.transpose() * (m * x)));
    let lambda: Vec<f64> = (0..n).map(|i| s[(i, i)] / (1.0 - r[(i, i)])).collect();
    let off_diagonal = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .filter(|&(i, j)| i != j)
        .map(|(i, j)| s[(i, j)] * s[(i, j)])
        .sum::<f64>()
        .sqrt();
    let lambda_max = lambda.iter().fold(0.0_f64, |a, l| a.max(l.abs()));
    // Pairs closer than the current error level cannot be separated by the
    // linearized step (its corrections would not be small).
    let delta = 2.0 * (off_diagonal + lambda_max * r.norm());

    let mut e = DMatrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            e[(i, j)] = if i != j && (lambda[j] - lambda[i]).abs() > delta {
                (s[(i, j)] + lambda[j] * r[(i, j)]) / (lambda[j] - lambda[i])
            } else {
                r[(i, j)] / 2.0
            };
        }
    }
    let mut y = x + x * e;

    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| lambda[i].total_cmp(&lambda[j]));
    let mut start = 0;
    while start < n {
        let mut end = start + 1;
        while end < n && lambda[order[end]] - lambda[order[end - 1]] <= delta {
            end += 1;
        }
        if end - start > 1 {
            let group = &order[start..end];
            let sub = DMatrix::from_fn(n, group.len(), |row, c| y[(row, group[c])]);
            let projected = symmetric_part(&(sub.transpose() * (k * &sub)));
            let eigen = SymmetricEigen::try_new(projected, f64::EPSILON, max_iterations)?;
            let rotated = &sub * eigen.eigenvectors;
            for (c, &col) in group.iter().enumerate() {
                y.set_column(col, &rotated.column(c));
            }
        }
        start = end;
    }
    mass_normalize_columns(m, &mut y);
    all_finite(&y).then_some(y)
}

fn mass_normalize_columns(m: &DMatrix<f64>, x: &mut DMatrix<f64>) {
    let mx = matmul(m, x);
    for j in 0..x.ncols() {
        let norm = x.column(j).dot(&mx.column(j)).sqrt();
        x.column_mut(j).unscale_mut(norm);
    }
}

/// Euclidean norm without overflow for entries beyond 1e154.
fn norm2<S>(v: &nalgebra::Matrix<f64, nalgebra::Dyn, nalgebra::U1, S>) -> f64
where
    S: nalgebra::RawStorage<f64, nalgebra::Dyn, nalgebra::U1>,
{
    norm2_iter(|| v.iter().copied())
}

/// [`norm2_iter`] when the plain sum of squares of `v()` is already known.
fn norm2_from_squares<I: Iterator<Item = f64>>(squares: f64, v: impl Fn() -> I) -> f64 {
    if squares.is_finite() && squares > 1e-290 {
        squares.sqrt()
    } else {
        norm2_iter(v)
    }
}

/// [`norm2`] of the values `v()` gives (called again when the plain sum of squares over-
/// or underflows).
fn norm2_iter<I: Iterator<Item = f64>>(v: impl Fn() -> I) -> f64 {
    // The plain sum of squares is exact enough unless it left the normal range.
    let plain = v().map(|x| x * x).sum::<f64>();
    if plain.is_finite() && plain > 1e-290 {
        return plain.sqrt();
    }
    if v().any(|x| x.is_nan()) {
        return f64::NAN;
    }
    let scale = v().fold(0.0_f64, |a, x| a.max(x.abs()));
    if scale == 0.0 || scale.is_infinite() {
        return scale;
    }
    v().map(|x| (x / scale) * (x / scale)).sum::<f64>().sqrt() * scale
}

fn check_options(options: &SolveOptions) -> Result<(), ModalError> {
    if options.max_iterations == 0 {
        // nalgebra reads 0 as "no cap", which could loop forever.
        return Err(ModalError::InvalidOption {
            option: "max_iterations",
            requirement: "must be at least 1",
        });
    }
    if options.symmetry_tolerance.is_nan() || options.symmetry_tolerance < 0.0 {
        return Err(ModalError::InvalidOption {
            option: "symmetry_tolerance",
            requirement: "must be zero or positive (infinity disables the check)",
        });
    }
    Ok(())
}

fn check_shapes(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<usize, ModalError> {
    for (a, matrix) in [(mass, MatrixKind::Mass), (stiffness, MatrixKind::Stiffness)] {
        if a.nrows() != a.ncols() {
            return Err(ModalError::NotSquare {
                matrix,
                rows: a.nrows(),
                cols: a.ncols(),
            });
        }
    }
    if mass.nrows() != stiffness.nrows() {
        return Err(ModalError::SizeMismatch {
            mass: mass.nrows(),
            stiffness: stiffness.nrows(),
        });
    }
    if mass.nrows() == 0 {
        return Err(ModalError::Empty);
    }
    Ok(mass.nrows())
}

fn check_finite(a: &DMatrix<f64>, matrix: MatrixKind) -> Result<(), ModalError> {
    if all_finite(a) {
        return Ok(());
    }
    for row in 0..a.nrows() {
        for col in 0..a.ncols() {
            if !a[(row, col)].is_finite() {
                return Err(ModalError::NonFinite { matrix, row, col });
            }
        }
    }
    Ok(())
}

fn check_symmetric(a: &DMatrix<f64>, matrix: MatrixKind, tolerance: f64) -> Result<(), ModalError> {
    let n = a.nrows();
    let mut worst: Option<(usize, usize, f64)> = None;
    for row in 0..n {
        for col in row + 1..n {
            let (upper, lower) = (a[(row, col)], a[(col, row)]);
            let difference = (upper - lower).abs();
            if difference == 0.0 {
                continue;
            }
            // √|a_ii| √|a_jj| bounds |a_ij| for a semi-definite matrix and
            // does not overflow.
            let scale = upper
                .abs()
                .max(lower.abs())
                .max(a[(row, row)].abs().sqrt() * a[(col, col)].abs().sqrt());
            let asymmetry = difference / scale;
            if worst.is_none_or(|(_, _, w)| asymmetry > w) {
                worst = Some((row, col, asymmetry));
            }
        }
    }
    match worst {
        Some((row, col, asymmetry)) if asymmetry > tolerance => Err(ModalError::NotSymmetric {
            matrix,
            row,
            col,
            value: a[(row, col)],
            mirror: a[(col, row)],
            asymmetry,
            tolerance,
        }),
        _ => Ok(()),
    }
}

/// `M = L Lᵀ`, reporting the coordinate where `M` stops being positive
/// definite.
fn cholesky(m: &DMatrix<f64>) -> Result<DMatrix<f64>, ModalError> {
    let n = m.nrows();
    // A massless coordinate is the usual cause; name it directly.
    if let Some(index) = (0..n).find(|&i| m[(i, i)] <= 0.0) {
        return Err(ModalError::MassNotPositiveDefinite {
            index,
            pivot: m[(index, index)],
        });
    }
    // A pivot that lost all but the last few digits of its diagonal entry
    // means the row is (numerically) a combination of earlier rows.
    linalg::cholesky(m, 16.0 * f64::EPSILON * n as f64).map_err(|e| match e {
        CholeskyError::NotPositive { index, pivot } => {
            ModalError::MassNotPositiveDefinite { index, pivot }
        }
        CholeskyError::NotFinite => ModalError::Overflow,
    })
}
