//! What makes a linearized model wrong, found from its matrices.
//!
//! These checks run in the compiler (as errors on the culprit's span) and again at run time
//! whenever a model is linearized for other parameter values (as `Err`).

use crate::linearize::Linearization;
use crate::model::CoordinateKind;
use nalgebra::{DMatrix, DVector};
use std::fmt;

/// What a diagnostic is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Culprit {
    /// The model as a whole.
    Model,
    /// A generalized coordinate's declaration, by index.
    Coordinate(usize),
    /// The kinematics a coordinate drives (its joint, or its declaration), by index.
    Kinematics(usize),
    /// A spring, by index.
    Spring(usize),
    /// A parameter, by index.
    Parameter(usize),
}

/// A finding of the checks.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    /// What it is about.
    pub culprit: Culprit,
    /// What is wrong.
    pub message: String,
    /// How to put it right.
    pub help: Option<String>,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)?;
        if let Some(h) = &self.help {
            write!(f, " (help: {h})")?;
        }
        Ok(())
    }
}

/// The names the checks speak of.
#[derive(Clone, Copy, Debug)]
pub struct Names<'a> {
    /// Coordinate names, in matrix order.
    pub coordinates: &'a [&'a str],
    /// Coordinate kinds.
    pub kinds: &'a [CoordinateKind],
    /// Spring names.
    pub springs: &'a [&'a str],
    /// Whether the model accepts zero-stiffness modes.
    pub allow_free_modes: bool,
}

fn diag(culprit: Culprit, message: String, help: &str) -> Diagnostic {
    Diagnostic {
        culprit,
        message,
        help: (!help.is_empty()).then(|| help.to_string()),
    }
}

/// Formats a number with 4 significant digits.
pub fn sig(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let mag = v.abs().log10().floor() as i32;
    if (-3..6).contains(&mag) {
        let decimals = (3 - mag).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        format!("{v:.3e}")
    }
}

/// The coordinates that dominate a vector, largest first, in the energy norm of `m`.
fn dominant(v: &DVector<f64>, m: &DMatrix<f64>, names: &Names<'_>) -> Vec<usize> {
    let w: Vec<f64> = (0..v.len())
        .map(|i| (v[i] * v[i] * m[(i, i)].abs().max(1e-300)).sqrt())
        .collect();
    let max = w.iter().cloned().fold(0.0, f64::max);
    let mut idx: Vec<usize> = (0..v.len()).filter(|&i| w[i] >= 0.25 * max).collect();
    idx.sort_by(|a, b| w[*b].total_cmp(&w[*a]));
    let _ = names;
    idx
}

fn list(idx: &[usize], names: &Names<'_>) -> String {
    idx.iter()
        .map(|&i| format!("`{}`", names.coordinates[i]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Checks parameter values given at run time: (name, value, whether it must be positive).
pub fn check_parameters(values: &[(&str, f64, bool)]) -> Vec<Diagnostic> {
    values
        .iter()
        .enumerate()
        .filter(|(_, (_, v, positive))| !v.is_finite() || (*positive && *v <= 0.0))
        .map(|(i, (name, v, positive))| {
            diag(
                Culprit::Parameter(i),
                if *positive {
                    format!("parameter `{name}` must be finite and positive, but it is {v}")
                } else {
                    format!("parameter `{name}` must be finite, but it is {v}")
                },
                "",
            )
        })
        .collect()
}

/// Runs every check; an empty result means the model is sound.
pub fn check(lin: &Linearization, names: &Names<'_>) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let n = lin.mass.nrows();
    let finite = |m: &DMatrix<f64>| m.iter().all(|v| v.is_finite());
    if !(finite(&lin.mass)
        && finite(&lin.stiffness)
        && finite(&lin.damping)
        && finite(&lin.support_mass)
        && finite(&lin.support_stiffness)
        && lin.gradient.iter().all(|v| v.is_finite()))
    {
        out.push(diag(
            Culprit::Model,
            "the model's matrices are not finite at the operating point".into(),
            "look for a division by zero or the square root of a negative number at the operating point",
        ));
        return out;
    }

    // A spring whose stretch does not change with any coordinate does nothing to the model.
    for (i, name) in names.springs.iter().enumerate() {
        let g = lin.stretch_gradients.row(i);
        if g.iter().all(|v| *v == 0.0) {
            out.push(diag(
                Culprit::Spring(i),
                format!("spring `{name}` does not depend on any coordinate at the operating point"),
                "its stretch must change when the model moves, e.g. `head.z - upper_torso.z`",
            ));
        }
    }

    // Mass matrix: symmetric positive definite.
    let mass_scale = lin.mass.amax().max(f64::MIN_POSITIVE);
    let mut inertia_ok = true;
    for i in 0..n {
        if lin.mass[(i, i)] <= 1e-12 * mass_scale {
            inertia_ok = false;
            out.push(diag(
                Culprit::Coordinate(i),
                format!(
                    "coordinate `{}` has no inertia: no body moves when it changes, so the mass matrix is singular",
                    names.coordinates[i]
                ),
                "place a body with it (`at (..., ...)`) or let it drive a joint that carries a body",
            ));
        }
    }
    // Positive definite to a relative tolerance: a Cholesky that succeeds on a matrix that
    // is singular but for rounding would hide a combination of coordinates without mass.
    let mass_eig = nalgebra::SymmetricEigen::try_new(lin.mass.clone(), 1e-14, 10_000);
    let min_eig = mass_eig.as_ref().and_then(|e| {
        e.eigenvalues
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, v)| (k, *v))
    });
    let singular = match min_eig {
        Some((_, v)) => v <= 1e-10 * mass_scale,
        None => true,
    };
    let chol = if singular {
        None
    } else {
        nalgebra::Cholesky::new(lin.mass.clone())
    };
    if inertia_ok && chol.is_none() {
        let dom = match (&mass_eig, min_eig) {
            (Some(e), Some((k, _))) => dominant(
                &e.eigenvectors.column(k).into_owned(),
                &DMatrix::identity(n, n),
                names,
            ),
            _ => vec![],
        };
        out.push(diag(
            dom.first()
                .map_or(Culprit::Model, |&i| Culprit::Coordinate(i)),
            format!(
                "the mass matrix is not positive definite: a combination of {} moves no mass",
                list(&dom, names)
            ),
            "two coordinates may describe the same motion; remove one",
        ));
    }

    // Damping: dissipation is never negative.
    if lin.damping.amax() > 0.0
        && let Some(e) = nalgebra::SymmetricEigen::try_new(lin.damping.clone(), 1e-14, 10_000)
    {
        let scale = e.eigenvalues.amax();
        if e.eigenvalues.iter().any(|&l| l < -1e-9 * scale) {
            out.push(diag(
                Culprit::Model,
                "the damping matrix is not positive semi-definite: some motion would gain energy from the dampers".into(),
                "every damper's constant must be positive",
            ));
        }
    }

    // Equilibrium: what gravity does that no spring balances.
    let gscale = lin
        .gravity_force
        .amax()
        .max(lin.gradient.amax())
        .max(f64::MIN_POSITIVE);
    for i in 0..n {
        let r = lin.gradient[i];
        if r.abs() > 1e-9 * gscale && r.abs() > 1e-12 {
            let kind = names.kinds[i];
            out.push(diag(
                Culprit::Kinematics(i),
                format!(
                    "the operating point is not an equilibrium: gravity exerts a generalized force of {} {} on `{}` that no spring balances",
                    sig(-r),
                    kind.force_unit(),
                    names.coordinates[i]
                ),
                "add a spring that carries this load, or move the operating point to where the forces balance (a pendulum hangs straight down: check the signs of its kinematics)",
            ));
        }
    }
    if !out.is_empty() {
        return out;
    }

    // Stability and free modes, from the generalized eigenvalues (Cholesky of M).
    let Some(chol) = chol else { return out };
    let l = chol.l();
    let Some(a) = l
        .solve_lower_triangular(&lin.stiffness)
        .and_then(|x| l.solve_lower_triangular(&x.transpose()))
    else {
        return out;
    };
    let a = (&a + a.transpose()) * 0.5;
    let Some(eig) = nalgebra::SymmetricEigen::try_new(a, 1e-14, 10_000) else {
        out.push(diag(
            Culprit::Model,
            "the eigenvalue iteration did not converge while checking stability".into(),
            "",
        ));
        return out;
    };
    let scale = eig.eigenvalues.amax().max(f64::MIN_POSITIVE);
    let lt = l.transpose();
    let mut free: Vec<usize> = Vec::new();
    for (k, &lambda) in eig.eigenvalues.iter().enumerate() {
        let y = eig.eigenvectors.column(k).into_owned();
        let phi = lt.solve_upper_triangular(&y).unwrap_or(y);
        if lambda < -1e-9 * scale {
            let dom = dominant(&phi, &lin.mass, names);
            let negs: Vec<String> = dom
                .iter()
                .filter(|&&i| lin.stiffness[(i, i)] < 0.0)
                .map(|&i| {
                    format!(
                        "`{}` has stiffness {} {}",
                        names.coordinates[i],
                        sig(lin.stiffness[(i, i)]),
                        match names.kinds[i] {
                            CoordinateKind::Length => "N/m",
                            CoordinateKind::Angle => "N*m/rad",
                        }
                    )
                })
                .collect();
            let detail = if negs.is_empty() {
                String::new()
            } else {
                format!("; {}", negs.join(", "))
            };
            out.push(diag(
                dom.first().map_or(Culprit::Model, |&i| Culprit::Kinematics(i)),
                format!(
                    "the operating point is an unstable equilibrium: a mode in {} has negative stiffness (omega^2 = {} rad^2/s^2){detail}",
                    list(&dom, names),
                    sig(lambda)
                ),
                "an inverted pendulum falls over: a body hanging from a pin rests below it (`centre (0 m, -l/2)`)",
            ));
        } else if lambda.abs() <= 1e-9 * scale && !names.allow_free_modes {
            for i in dominant(&phi, &lin.mass, names) {
                if !free.contains(&i) {
                    free.push(i);
                }
            }
        }
    }
    if !free.is_empty() {
        out.push(diag(
            Culprit::Coordinate(free[0]),
            format!(
                "the model has a free (zero-stiffness) mode: {} can move without any spring resisting",
                list(&free, names)
            ),
            "add a spring that holds them, or write `allow free_modes;` if the model is meant to float",
        ));
    }
    out
}
