//! The model at parameter values, and its matrices' derivatives, from the model's
//! sensitivity code (see `humanvib_engine::sensitivity_code`): its graph of every
//! second-derivative entry, evaluated in `f64` for the linear system ([`system`]) and with
//! first-order dual numbers in the parameters' directions, the coordinates moving with the
//! operating point, for the derivatives ([`directional`]). The same results as the dual
//! numbers of `linear_system_with` and of [`super::matrices`], for a fraction of the work:
//! the second derivatives over the state were taken once, symbolically, when the model was
//! first asked for a sensitivity.

use super::matrices::{Directional, Form, P, lane, seeds};
use crate::file_energies::{Code, FileEnergies};
use crate::model_file::FileModel;
use crate::model_info::ModelInfo;
use crate::system::{LinearSystem, ModelError, linearize_checked_at, linearize_checked_with};
use humanvib_core::dual::Sparse;
use humanvib_core::equilibrium::{Potential, operating_point_with, written};
use humanvib_core::linearize::{Parts, assemble};
use humanvib_core::{Matrices, SpringLaw, State};
use humanvib_engine::eval::eval_all;
use humanvib_engine::sensitivity_code::{Entries, SensitivityCode, Upper};
use nalgebra::{DMatrix, DVector};
use std::cell::RefCell;
use std::sync::Arc;

/// [`FileModel::linear_system_with`] with the operating point, through the model's
/// sensitivity code when it has one (the same system to rounding, for the many evaluations
/// of the sensitivities and fits), with the energies at `values`.
pub(crate) fn model_system(
    model: &FileModel,
    values: &[f64],
) -> Result<(LinearSystem, Vec<f64>, FileEnergies), ModelError> {
    let energies = model.energies_at(values)?;
    let (system, q0) = match energies.code() {
        Some(code) => system(&energies, code, model.shared_info())?,
        None => linearize_checked_at(&energies, model.shared_info())?,
    };
    Ok((system, q0, energies))
}

/// The linear system at the energies' parameter values and where it is, as
/// [`crate::system::linearize_checked_at`] finds them, from the code's `f64` values:
/// Newton's equilibrium on the potential's parts, the linearization assembled from them
/// (the core's [`assemble`], the same as the dual numbers'), the same checks.
pub(crate) fn system(
    e: &FileEnergies,
    code: &Code,
    info: &Arc<ModelInfo>,
) -> Result<(LinearSystem, Vec<f64>), ModelError> {
    let n = info.dof();
    // The node values' storage, shared by Newton's potentials and the linearization.
    let scratch = RefCell::new(Values::default());
    linearize_checked_with(
        info,
        || {
            let potential = |q: &[f64]| potential(e, code, q, n, &mut scratch.borrow_mut());
            operating_point_with(potential, &info.declared_point, info.settle)
        },
        |layout| {
            let mut scratch = scratch.borrow_mut();
            let v = scratch.at(e, code, &code.linear, &layout.q0);
            let w = code.code.vars;
            let c = &code.code;
            let hessian = |entries: &Upper| symmetric(entries, w, |node| v[node as usize]);
            assemble(
                Parts {
                    kinetic: hessian(&c.kinetic_hessian),
                    dissipation: hessian(&c.dissipation_hessian),
                    gravity: dense(&c.gravity, v, w),
                    stretches: c.stretches.iter().map(|s| sparse(s, v, w)).collect(),
                    spring_laws: c
                        .constants
                        .iter()
                        .map(|&k| SpringLaw::linear(v[k as usize]))
                        .collect(),
                    outputs: c.outputs.iter().map(|o| gradient(o, v, w)).collect(),
                },
                layout.dof,
                layout.support_vars,
            )
        },
    )
}

/// The potential over the `n` coordinates at `q`, supports at rest.
fn potential(
    e: &FileEnergies,
    code: &Code,
    q: &[f64],
    n: usize,
    scratch: &mut Values,
) -> Potential {
    let v = scratch.at(e, code, &code.parts, q);
    let c = &code.code;
    // Over the first `n` variables: the supports' entries are left out.
    let stretches: Vec<Sparse> = c.stretches.iter().map(|s| sparse(s, v, n)).collect();
    // The code exists for models whose springs are all linear (`FileEnergies::code`).
    let laws: Vec<SpringLaw> = c
        .constants
        .iter()
        .map(|&k| SpringLaw::linear(v[k as usize]))
        .collect();
    written(dense(&c.gravity, v, n), &laws, &stretches)
}

/// The code's node values in `f64`, their storage kept from one evaluation to the next.
#[derive(Default)]
struct Values {
    work: Vec<Option<f64>>,
    values: Vec<f64>,
}

impl Values {
    /// The nodes that `need` marks at the energies' parameter values and the coordinates
    /// `q` (NaN where not needed).
    fn at(&mut self, e: &FileEnergies, code: &Code, need: &[bool], q: &[f64]) -> &[f64] {
        let (work, values) = (&mut self.work, &mut self.values);
        code.code
            .evaluate_needed_into(need, e.params(), q, work, values);
        &self.values
    }
}

/// A symmetric `size x size` matrix from its upper entries (those inside it), each node's
/// entry `of(node)`.
fn symmetric(entries: &Upper, size: usize, of: impl Fn(u32) -> f64) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(size, size);
    for &(i, j, node) in entries {
        if i < size && j < size {
            let x = of(node);
            m[(i, j)] = x;
            m[(j, i)] = x;
        }
    }
    m
}

/// The blocks of a symmetric `(n + s) x (n + s)` matrix given by its upper entries, as
/// [`Matrices::from_hessians`] cuts them (`n x n`, `n x s`, `s x s`), filled directly.
fn blocks(entries: &Upper, n: usize, s: usize, of: impl Fn(u32) -> f64) -> [DMatrix<f64>; 3] {
    let [mut qq, mut qu, mut uu] = [(n, n), (n, s), (s, s)].map(|(r, c)| DMatrix::zeros(r, c));
    for &(i, j, node) in entries {
        let (i, j) = (i.min(j), i.max(j));
        let x = of(node);
        if j < n {
            (qq[(i, j)], qq[(j, i)]) = (x, x);
        } else if i < n {
            qu[(i, j - n)] = x;
        } else {
            (uu[(i - n, j - n)], uu[(j - n, i - n)]) = (x, x);
        }
    }
    [qq, qu, uu]
}

/// A gradient over the first `w` variables from its entries `(i, node)` (those past them
/// left out).
fn gradient(entries: &[(usize, u32)], v: &[f64], w: usize) -> DVector<f64> {
    let mut g = DVector::zeros(w);
    for &(i, node) in entries.iter().filter(|e| e.0 < w) {
        g[i] = v[node as usize];
    }
    g
}

/// A value with its gradient and Hessian over the first `w` variables (the entries of
/// those past them left out).
fn dense(s: &Entries, v: &[f64], w: usize) -> (f64, DVector<f64>, DMatrix<f64>) {
    let (value, g, h) = sparse(s, v, w);
    (value, g, h.unwrap_or_else(|| DMatrix::zeros(w, w)))
}

/// [`dense`], without a Hessian where it has no entry inside (a lumped model's stretches).
fn sparse(s: &Entries, v: &[f64], w: usize) -> Sparse {
    let g = gradient(&s.gradient, v, w);
    let inside = s.hessian.iter().any(|&(i, j, _)| i < w && j < w);
    let h = inside.then(|| symmetric(&s.hessian, w, |node| v[node as usize]));
    (v[s.value as usize], g, h)
}

/// [`super::directional`] through `code`.
pub(crate) fn directional(
    e: &FileEnergies,
    code: &Code,
    directions: &[usize],
    sizes: (usize, usize),
    q0: &[f64],
    dq: &[DVector<f64>],
    form: Form,
) -> Directional {
    let (n, s) = sizes;
    let (params, q) = seeds(e.params(), directions, q0, dq);
    let none: [P; 0] = [];
    let at = State {
        q: &q,
        qd: &none,
        u: &none,
        ud: &none,
    };
    let need = if form == Form::Potential {
        &code.potential
    } else {
        &code.derivatives
    };
    let vals = eval_all(&code.code.tape, need, &params, &at);
    let value = |node: u32| vals[node as usize].unwrap_or(P::from(0.0));
    let c = &code.code;
    let lanes = directions.len();
    let force = (0..lanes)
        .map(|k| {
            let mut f = DVector::zeros(n);
            for &(i, node) in &c.potential_gradient {
                f[i] = lane(&value(node), k);
            }
            f
        })
        .collect();
    let stiffness = symmetric(&c.potential_hessian, n, |node| value(node).re);
    let entries = if form == Form::Entries {
        let mut d = Vec::with_capacity(lanes * entry_count(c));
        for k in 0..lanes {
            d.extend(entry_nodes(c).map(|node| lane(&value(node), k)));
        }
        d
    } else {
        Vec::new()
    };
    let matrices = if form != Form::Matrices {
        Vec::new()
    } else {
        (0..lanes)
            .map(|k| {
                let of = |node: u32| lane(&value(node), k);
                let o = c.outputs.len();
                let mut output_coordinates = DMatrix::zeros(o, n);
                let mut output_supports = DMatrix::zeros(o, s);
                for (r, entries) in c.outputs.iter().enumerate() {
                    for &(i, node) in entries {
                        let x = lane(&value(node), k);
                        if i < n {
                            output_coordinates[(r, i)] = x;
                        } else {
                            output_supports[(r, i - n)] = x;
                        }
                    }
                }
                let [mass, support_mass, support_mass_uu] = blocks(&c.kinetic_hessian, n, s, of);
                let [stiffness, support_stiffness, support_stiffness_uu] =
                    blocks(&c.potential_hessian, n, s, of);
                let [damping, support_damping, support_damping_uu] =
                    blocks(&c.dissipation_hessian, n, s, of);
                Matrices {
                    mass,
                    stiffness,
                    damping,
                    support_mass,
                    support_stiffness,
                    support_damping,
                    support_mass_uu,
                    support_stiffness_uu,
                    support_damping_uu,
                    output_coordinates,
                    output_supports,
                }
            })
            .collect()
    };
    Directional {
        matrices,
        entries,
        force,
        stiffness,
    }
}

/// The number of the code's entries: those of T's, V's and D's Hessians and of the
/// outputs' gradients.
pub(crate) fn entry_count(c: &SensitivityCode) -> usize {
    let o: usize = c.outputs.iter().map(Vec::len).sum();
    c.potential_hessian.len() + c.kinetic_hessian.len() + c.dissipation_hessian.len() + o
}

/// The nodes of the code's entries in the order [`entries`] lists their derivatives.
fn entry_nodes(c: &SensitivityCode) -> impl Iterator<Item = u32> + '_ {
    c.potential_hessian
        .iter()
        .chain(&c.kinetic_hessian)
        .chain(&c.dissipation_hessian)
        .map(|e| e.2)
        .chain(c.outputs.iter().flatten().map(|e| e.1))
}

/// One direction's derivatives of the code's entries, `d` (as [`Form::Entries`] gives
/// them: V's Hessian's, T's, D's, then each output's gradient's), split into those lists.
pub(crate) fn entries<'a>(c: &SensitivityCode, d: &'a [f64]) -> Entry<'a> {
    let (v, rest) = d.split_at(c.potential_hessian.len());
    let (t, rest) = rest.split_at(c.kinetic_hessian.len());
    let (dd, outputs) = rest.split_at(c.dissipation_hessian.len());
    Entry {
        hessians: [v, t, dd],
        outputs,
    }
}

/// One direction's derivatives of the code's entries, as [`entries`] splits them.
pub(crate) struct Entry<'a> {
    /// `dV''`, `dT''`, `dD''` over the code's upper entries of each.
    pub hessians: [&'a [f64]; 3],
    /// The outputs' gradients' entries, one output after the other.
    pub outputs: &'a [f64],
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Kept storage gives what a fresh evaluation gives, whatever was evaluated in it
    /// before: the linearization's nodes after the potential's, at another point.
    #[test]
    fn reused_values_equal_fresh_ones() {
        let text = include_str!("../../tests/data/two-mass.hvm");
        let model = crate::model_file::from_str(text, "two.hvm")
            .unwrap()
            .remove(0);
        let values: Vec<f64> = model.parameters().iter().map(|p| p.value).collect();
        let (_, q0, e) = model_system(&model, &values).unwrap();
        let code = e.code().expect("a lumped model has code");
        let mut kept = Values::default();
        let moved: Vec<f64> = q0.iter().map(|q| q + 0.01).collect();
        kept.at(&e, code, &code.parts, &moved);
        let reused = kept.at(&e, code, &code.linear, &q0).to_vec();
        let fresh = code.code.evaluate_needed(&code.linear, e.params(), &q0);
        assert_eq!(reused.len(), fresh.len());
        // NaN where not needed in both, the same bits elsewhere.
        assert!(
            reused
                .iter()
                .zip(&fresh)
                .all(|(a, b)| a.to_bits() == b.to_bits())
        );
        assert!(fresh.iter().any(|v| v.is_nan()) && fresh.iter().any(|v| !v.is_nan()));
    }
}
