//! The matrices' derivatives from the model's sensitivity code (see
//! `humanvib_engine::sensitivity_code`): its graph of every second-derivative entry,
//! evaluated with first-order dual numbers in the parameters' directions, the coordinates
//! moving with the operating point. The same derivatives as the nested dual numbers of
//! [`super::matrices`], for a fraction of the work: the second derivatives over the state
//! were taken once, symbolically, when the model was loaded.

use super::matrices::{CHUNK, Directional, P, along, lane};
use crate::file_energies::{Code, FileEnergies};
use humanvib_core::{Matrices, State};
use humanvib_engine::eval::eval_all;
use humanvib_engine::sensitivity_code::Upper;
use nalgebra::{DMatrix, DVector};

/// [`super::matrices::directional`] through `code`.
pub(crate) fn directional(
    e: &FileEnergies,
    code: &Code,
    directions: &[usize],
    sizes: (usize, usize),
    q0: &[f64],
    dq: &[DVector<f64>],
    potential_only: bool,
) -> Directional {
    let (n, s) = sizes;
    let w = n + s;
    let params: Vec<P> = e
        .params()
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            let mut eps = [0.0; CHUNK];
            for (k, &j) in directions.iter().enumerate() {
                if j == i {
                    eps[k] = 1.0;
                }
            }
            along(v, eps)
        })
        .collect();
    let q: Vec<P> = (0..n)
        .map(|i| {
            let mut eps = [0.0; CHUNK];
            for (k, d) in dq.iter().enumerate() {
                eps[k] = d[i];
            }
            along(q0[i], eps)
        })
        .collect();
    let none: [P; 0] = [];
    let at = State {
        q: &q,
        qd: &none,
        u: &none,
        ud: &none,
    };
    let need = if potential_only {
        &code.potential
    } else {
        &code.all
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
    let symmetric = |entries: &Upper, size: usize, of: &dyn Fn(&P) -> f64| {
        let mut m = DMatrix::zeros(size, size);
        for &(i, j, node) in entries {
            if i < size && j < size {
                let x = of(&value(node));
                m[(i, j)] = x;
                m[(j, i)] = x;
            }
        }
        m
    };
    let stiffness = symmetric(&c.potential_hessian, n, &|x| x.re);
    let matrices = if potential_only {
        Vec::new()
    } else {
        (0..lanes)
            .map(|k| {
                let of = |x: &P| lane(x, k);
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
                Matrices::from_hessians(
                    [
                        &symmetric(&c.kinetic_hessian, w, &of),
                        &symmetric(&c.potential_hessian, w, &of),
                        &symmetric(&c.dissipation_hessian, w, &of),
                    ],
                    n,
                    s,
                    output_coordinates,
                    output_supports,
                )
            })
            .collect()
    };
    Directional {
        matrices,
        force,
        stiffness,
    }
}
