//! `docs/validation.md` holds, row by row: every row's printed value against the value
//! computed here through the library (`Chain`, `ChainModel`, the models' own matrices), to
//! the difference the row documents, and its summary's claims as bounds.
//!
//! `validation_doc.rs` checks that the document is the example's output; this test checks
//! that what the document says is true of the library: for each row, the computed value
//! rounds to the row's "computed" column, and 100 (computed / printed - 1) rounds to its
//! "difference" column (to 0.0005 %, half of the last printed digit). So a row that reads
//! -0.039 % is held at -0.039 %, not at the 0.2 % that `anthropometry.rs` allows every value.
//! The 9-DOF column "printed matrices" is solved here by nalgebra's symmetric eigensolver,
//! a second method beside the runtime's modal solver.

mod common;
use common::{chain, exact_radii_chain};
use std::collections::BTreeMap;

use humanvib::Model;
use humanvib_models::anthropometry::{Anthropometry, Chain, ChainModel, Segment, Truncation};
use humanvib_models::standing::Standing15Seg;
use humanvib_models::thesis::{Thesis9Dof, Thesis11Dof};
use nalgebra::{DMatrix, SymmetricEigen};

const DOC: &str = include_str!("../../docs/validation.md");

/// The document's tables by heading (the text after `### `), each as its rows of cells,
/// header and rule left out.
fn tables() -> BTreeMap<String, Vec<Vec<String>>> {
    let mut out: BTreeMap<String, Vec<Vec<String>>> = BTreeMap::new();
    let mut heading = None;
    for line in DOC.lines() {
        if let Some(h) = line.strip_prefix("### ") {
            heading = Some(h.to_owned());
            out.insert(h.to_owned(), Vec::new());
        } else if let (Some(h), Some(row)) = (&heading, line.strip_prefix("| ")) {
            let cells: Vec<String> = row
                .trim_end_matches(" |")
                .split(" | ")
                .map(str::to_owned)
                .collect();
            out.get_mut(h).unwrap().push(cells);
        }
    }
    // Drop each table's header and its `| --- |` rule.
    for rows in out.values_mut() {
        assert!(rows.len() > 2, "a table with rows");
        assert!(rows[1][0].starts_with("--") || rows[1][0].starts_with("-:"));
        rows.drain(..2);
    }
    out
}

fn table(tables: &BTreeMap<String, Vec<Vec<String>>>, prefix: &str) -> Vec<Vec<String>> {
    let (_, rows) = tables
        .iter()
        .find(|(h, _)| h.starts_with(prefix))
        .unwrap_or_else(|| panic!("no table `{prefix}` in docs/validation.md"));
    rows.clone()
}

fn number(cell: &str) -> f64 {
    cell.parse()
        .unwrap_or_else(|_| panic!("`{cell}` is not a number"))
}

/// A "difference" cell, `+0.101 %`, in per cent.
fn percent(cell: &str) -> f64 {
    number(cell.strip_suffix(" %").expect("a difference in %"))
}

/// Half of the last digit of a printed number: 5e-5 for `10.3918`.
fn half_digit(cell: &str) -> f64 {
    let decimals = cell.split('.').nth(1).map_or(0, str::len);
    0.5 * 10f64.powi(-(decimals as i32))
}

/// The row's claim: `computed` (the library's value) prints as `computed_cell`, and its
/// difference to `printed` as `difference_cell`. Returns the difference in per cent.
#[track_caller]
fn holds(
    what: &str,
    printed: f64,
    computed: f64,
    computed_cell: &str,
    difference_cell: &str,
) -> f64 {
    let doc_value = number(computed_cell);
    assert!(
        (computed - doc_value).abs() <= half_digit(computed_cell) * (1.0 + 1e-9),
        "{what}: the document prints {computed_cell}, the library computes {computed}"
    );
    let r = 100.0 * (computed / printed - 1.0);
    let d = percent(difference_cell);
    assert!(
        (r - d).abs() <= 0.0005 + 1e-9,
        "{what}: the document says {difference_cell}, the library is {r:+.4} % off {printed}"
    );
    r
}

fn table_3_2_segment(label: &str) -> Segment {
    match label {
        "Head" => Segment::Head,
        "Neck" => Segment::Neck,
        "Upper Torso" => Segment::UpperTorso,
        "Central Torso" => Segment::CentralTorso,
        "Lower Torso" => Segment::LowerTorso,
        "Upper Arms" => Segment::RightUpperArm,
        "Lower Arms" => Segment::RightLowerArm,
        "Upper Legs" => Segment::RightUpperLeg,
        "Lower legs" => Segment::RightLowerLeg,
        "Feet" => Segment::RightFoot,
        _ => panic!("no segment `{label}`"),
    }
}

/// One Table 3.2 value (a semi-axis in cm or a mass in kg) of a chain.
fn table_3_2_value(c: &Chain, label: &str, quantity: &str) -> f64 {
    if label == "all 15" {
        return c.segment_mass_kg();
    }
    let s = c.segment(table_3_2_segment(label));
    match quantity {
        "a" => s.ellipsoid.a_m * 100.0,
        "b" => s.ellipsoid.b_m * 100.0,
        "c" => s.ellipsoid.c_m * 100.0,
        _ => s.mass_kg,
    }
}

/// Table 3.2, both computed columns; the summary: every mass within 0.19 % of the print,
/// with unrounded radii the neck +0.233 % and every other mass within 0.12 %, the sum
/// +0.030 % (+0.012 % unrounded).
#[test]
fn table_3_2_rows_hold() {
    let (c, x) = (chain(), exact_radii_chain());
    let rows = table(&tables(), "Table 3.2");
    assert_eq!(rows.len(), 42);
    for row in &rows {
        let [label, quantity, printed, computed, diff, exact, exact_diff] = &row[..] else {
            panic!("a Table 3.2 row has 7 cells: {row:?}");
        };
        let what = format!("{label} {quantity}");
        let p = number(printed);
        let r = holds(
            &what,
            p,
            table_3_2_value(&c, label, quantity),
            computed,
            diff,
        );
        let rx = holds(
            &format!("{what}, exact radii"),
            p,
            table_3_2_value(&x, label, quantity),
            exact,
            exact_diff,
        );
        if quantity.starts_with('M') {
            assert!(r.abs() < 0.19, "{what}: {r:+.3} %");
            if label == "Neck" {
                assert!((rx - 0.233).abs() < 5e-4, "neck, exact radii: {rx:+.4} %");
            } else {
                assert!(rx.abs() < 0.12, "{what}, exact radii: {rx:+.3} %");
            }
        } else if quantity == "sum of masses" {
            assert!((r - 0.030).abs() < 5e-4 && (rx - 0.012).abs() < 5e-4);
        }
    }
}

/// A row of Table 3.3 or 3.4 (name, segment or joint, then printed, computed and difference
/// for the vertical and then the horizontal stiffness, kN/m): both hold within 0.17 %.
/// Returns the number of cells checked.
fn vertical_and_horizontal_hold(row: &[String], vertical: f64, horizontal: f64) -> usize {
    for (what, printed, computed, cell, diff) in [
        ("v", &row[2], vertical, &row[3], &row[4]),
        ("h", &row[5], horizontal, &row[6], &row[7]),
    ] {
        let r = holds(
            &format!("{}{what}", row[0]),
            number(printed),
            computed / 1e3,
            cell,
            diff,
        );
        assert!(r.abs() < 0.17, "{}{what}: {r:+.3} %", row[0]);
    }
    2
}

/// Tables 3.3, 3.4 and 3.6; the summary: within 0.17 % everywhere.
#[test]
fn stiffness_rows_hold_within_0_17_percent() {
    let c = chain();
    let t = tables();
    let mut checked = 0;
    for row in table(&t, "Table 3.3") {
        let s = Segment::from_number(number(&row[0][1..]) as usize).expect("S1 ... S15");
        assert_eq!(row[1], s.name());
        let p = c.segment(s);
        checked += vertical_and_horizontal_hold(&row, p.sv_n_per_m, p.sh_n_per_m);
    }
    for row in table(&t, "Table 3.4") {
        let j = c.joint_spring(&row[0]).expect("K1 ... K14");
        checked += vertical_and_horizontal_hold(&row, j.vertical_n_per_m, j.horizontal_n_per_m);
    }
    let k = c.model_springs;
    for row in table(&t, "Table 3.6") {
        let computed = k
            .get(&row[0])
            .unwrap_or_else(|| panic!("no spring `{}`", row[0]));
        let r = holds(&row[0], number(&row[2]), computed / 1e3, &row[3], &row[4]);
        assert!(r.abs() < 0.17, "{}: {r:+.3} %", row[0]);
        checked += 1;
    }
    assert_eq!(checked, 30 + 28 + 13);
}

/// Table 3.7 and 4.3, row by row, within the summary's 0.19 % (m5 is -0.124 % and
/// m7 (= M6 + M7) +0.185 %, the lower arms' Table 3.2 difference): every row is within the
/// 0.19 % of the Table 3.2 masses it sums, except the two printed m4 values that
/// contradict their own formulas (+42.761 % and -29.595 %).
#[test]
fn model_mass_rows_hold() {
    let m = chain().model_masses;
    let rows = table(&tables(), "Table 3.7");
    assert_eq!(rows.len(), 10);
    for row in rows {
        let computed = match row[0].as_str() {
            "m5" => m.m5,
            "m4 (Table 3.7)" | "m4 (9-DOF mass matrix)" => m.m4_lumped(),
            "m4 (Table 4.3)" | "m4 = M3 (Table 3.2)" => m.m4,
            "m3" => m.m3,
            "m2" => m.m2,
            "m1" => m.m1,
            "m6" => m.m6,
            "m7" => m.m7,
            other => panic!("no mass `{other}`"),
        };
        let r = holds(&row[0], number(&row[2]), computed, &row[3], &row[4]);
        if row[0] == "m4 (Table 3.7)" {
            assert!(r > 42.0, "contradiction 1: {r}");
        } else if row[0] == "m4 (Table 4.3)" {
            assert!(r < -29.0, "contradiction 2: {r}");
        } else {
            assert!(r.abs() < 0.19, "{}: {r:+.3} %", row[0]);
        }
    }
}

/// The eigenvalues of M^-1 K by nalgebra's symmetric eigensolver on L^-1 K L^-T (M = L L^T),
/// as frequencies in Hz, ascending.
fn frequencies_by_nalgebra(m: DMatrix<f64>, k: DMatrix<f64>) -> Vec<f64> {
    let l = m.cholesky().expect("M positive definite").l();
    let li = l.try_inverse().expect("L invertible");
    let a = &li * k * li.transpose();
    let a = (&a + a.transpose()) / 2.0;
    let mut f: Vec<f64> = SymmetricEigen::new(a)
        .eigenvalues
        .iter()
        .map(|l| l.sqrt() / std::f64::consts::TAU)
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

fn modes_hz(model: &dyn Model) -> Vec<f64> {
    model
        .linear_system()
        .modes()
        .expect("sound")
        .frequencies_hz()
}

/// The 9-DOF table; the summary: the printed parameters give the printed matrices'
/// eigenvalues (below 0.0005 %), the chain every mode within 0.04 % of them (I = 3.66) and
/// within 0.08 % with I = ln 39.
#[test]
fn nine_dof_frequency_rows_hold() {
    let subject = Anthropometry::indian_male_50();
    let printed_matrices = frequencies_by_nalgebra(
        DMatrix::from_fn(9, 9, |i, j| Thesis9Dof::MASS[(i, j)]),
        DMatrix::from_fn(9, 9, |i, j| Thesis9Dof::STIFFNESS[(i, j)]),
    );
    let compile_time = modes_hz(&Thesis9Dof);
    let f9 = ChainModel::Thesis9Dof.frequencies_hz(&chain()).unwrap();
    let f9_exact = ChainModel::Thesis9Dof
        .frequencies_hz(&Chain::new(&subject, Truncation::Exact))
        .unwrap();
    let t = tables();
    let rows = table(&t, "The 9-DOF model");
    assert_eq!(rows.len(), 9);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(number(&row[0]) as usize, i + 1);
        let p = printed_matrices[i];
        assert!(
            (p - number(&row[1])).abs() <= half_digit(&row[1]),
            "mode {}: {p}",
            i + 1
        );
        let what = format!("mode {}", i + 1);
        let r0 = holds(&what, p, compile_time[i], &row[2], &row[3]);
        let r1 = holds(&format!("{what}, chain"), p, f9[i], &row[4], &row[5]);
        let r2 = holds(&format!("{what}, ln 39"), p, f9_exact[i], &row[6], &row[7]);
        assert!(r0.abs() < 0.0005, "{what}: {r0:+.5} %");
        assert!(r1.abs() < 0.04, "{what}, chain: {r1:+.3} %");
        assert!(r2.abs() < 0.08, "{what}, ln 39: {r2:+.3} %");
    }
    // Table 6.1 (LPM): the chain against both of the thesis's lists.
    let rows = table(&t, "Table 6.1: LPM");
    assert_eq!(rows.len(), 9);
    for (i, row) in rows.iter().enumerate() {
        let what = format!("LPM mode {}", i + 1);
        holds(&what, number(&row[1]), f9[i], &row[3], &row[4]);
        holds(&what, number(&row[2]), f9[i], &row[3], &row[5]);
    }
}

/// The 11-DOF and standing tables: each computed column, and each difference.
#[test]
fn eleven_dof_and_standing_rows_hold() {
    let c = chain();
    let f11 = ChainModel::Thesis11Dof.frequencies_hz(&c).unwrap();
    let f11_printed = modes_hz(&Thesis11Dof);
    let t = tables();
    let rows = table(&t, "Table 6.1: multibody");
    assert_eq!(rows.len(), 11);
    for (i, row) in rows.iter().enumerate() {
        let what = format!("11-DOF mode {}", i + 1);
        for (computed, cell) in [(f11_printed[i], &row[3]), (f11[i], &row[4])] {
            assert!(
                (computed - number(cell)).abs() <= half_digit(cell) * (1.0 + 1e-9),
                "{what}: the document prints {cell}, the library computes {computed}"
            );
        }
        if i >= 2 {
            holds(&what, number(&row[1]), f11[i], &row[4], &row[5]);
            holds(&what, number(&row[2]), f11[i], &row[4], &row[6]);
        }
    }
    let standing_printed = modes_hz(&Standing15Seg);
    let standing = ChainModel::Standing15Seg.frequencies_hz(&c).unwrap();
    let rows = table(&t, "standing-15seg");
    assert_eq!(rows.len(), 13);
    for (i, row) in rows.iter().enumerate() {
        let p = standing_printed[i];
        assert!((p - number(&row[1])).abs() <= half_digit(&row[1]) * (1.0 + 1e-9));
        holds(
            &format!("standing mode {}", i + 1),
            p,
            standing[i],
            &row[2],
            &row[3],
        );
    }
}
