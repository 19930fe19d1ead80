//! Snapshots of the generated matrices, with fixed significant digits so that harmless
//! rounding does not churn them. They were checked by eye against the thesis's printed
//! matrices (sections 3.8 and 4.6) and the hand formulas of `thesis_11dof.rs`.

use humanvib_models::thesis::{Thesis9Dof, Thesis11Dof};
use nalgebra::SMatrix;
use std::fmt::Write;

/// One row per line, coordinate names as column and row headers, `{:.6e}` per entry
/// (seven significant digits).
fn table<const N: usize>(m: &SMatrix<f64, N, N>, coords: &[&str; N]) -> String {
    let mut out = String::new();
    write!(out, "{:>4}", "").unwrap();
    for c in coords {
        write!(out, " {c:>13}").unwrap();
    }
    out.push('\n');
    for (i, r) in coords.iter().enumerate() {
        write!(out, "{r:>4}").unwrap();
        for j in 0..N {
            // `+ 0.0` turns a negative zero into zero.
            write!(out, " {:>13.6e}", m[(i, j)] + 0.0).unwrap();
        }
        out.push('\n');
    }
    out
}

#[test]
fn thesis_9dof_mass() {
    insta::assert_snapshot!(table(&Thesis9Dof::MASS, &Thesis9Dof::COORDINATES));
}

#[test]
fn thesis_9dof_stiffness() {
    insta::assert_snapshot!(table(&Thesis9Dof::STIFFNESS, &Thesis9Dof::COORDINATES));
}

#[test]
fn thesis_11dof_mass() {
    insta::assert_snapshot!(table(&Thesis11Dof::MASS, &Thesis11Dof::COORDINATES));
}

#[test]
fn thesis_11dof_stiffness() {
    insta::assert_snapshot!(table(&Thesis11Dof::STIFFNESS, &Thesis11Dof::COORDINATES));
}
