//! Prints the markdown tables of `docs/validation.md`: every number of the thesis's
//! Tables 3.2, 3.3, 3.4, 3.6, 3.7 and 6.1 beside the value the anthropometric chain
//! computes (I = 3.66), with the relative difference, and the 9-DOF frequencies of the
//! printed matrices beside the model's.
//!
//! Run with `cargo run -p humanvib-models --example validation_tables`. The printed values
//! below are typed from the thesis.

use humanvib::Model;
use humanvib::modal::solve;
use humanvib_models::anthropometry::{
    Anthropometry, Chain, ChainModel, GirthRadii, Segment, Truncation,
};
use humanvib_models::thesis::{Thesis9Dof, Thesis11Dof};
use nalgebra::DMatrix;
use std::fmt::Write as _;

#[path = "../tests/printed/mod.rs"]
mod printed;
use printed::TABLE_3_3;

/// Table 3.2: row label, segments, printed a, b, c (cm), mass symbol, printed mass (kg).
#[rustfmt::skip]
const TABLE_3_2: [(&str, Segment, [f64; 3], &str, f64); 10] = [
    ("Head", Segment::Head, [7.35, 7.35, 9.35], "M1", 2.247),
    ("Neck", Segment::Neck, [5.36, 5.36, 4.3], "M2", 0.549),
    ("Upper Torso", Segment::UpperTorso, [14.9, 10.05, 15.6], "M3", 10.395),
    ("Central Torso", Segment::CentralTorso, [12.95, 9.60, 17.525], "M8", 9.695),
    ("Lower Torso", Segment::LowerTorso, [16.55, 11.25, 9.725], "M9", 8.058),
    ("Upper Arms", Segment::RightUpperArm, [3.88, 3.88, 15.6], "M4, M5", 1.046),
    ("Lower Arms", Segment::RightLowerArm, [3.63, 3.63, 19.45], "M6, M7", 1.138),
    ("Upper Legs", Segment::RightUpperLeg, [6.74, 27.9, 6.745], "M10, M11", 5.648),
    ("Lower legs", Segment::RightLowerLeg, [5.08, 5.07, 22.9], "M12, M13", 2.624),
    ("Feet", Segment::RightFoot, [4.7, 12.4, 3.05], "M14, M15", 0.791),
];

/// Table 3.4: designation, combination as printed, printed vertical, horizontal (kN/m).
const TABLE_3_4: [(&str, &str, f64, f64); 14] = [
    ("K1", "H", 645.93, 1045.29),
    ("K2", "N, UT", 440.50, 405.36),
    ("K3", "UT, CT", 456.04, 1306.99),
    ("K4", "UT, RUA", 98.11, 1041.52),
    ("K5", "UT, LUA", 98.11, 1041.52),
    ("K6", "RLA", 75.61, 2174.44),
    ("K7", "LLA", 75.61, 2174.44),
    ("K8", "CT, LT", 578.66, 996.42),
    ("K9", "LT, RUL", 1269.34, 163.65),
    ("K10", "LT, LUL", 1269.34, 163.65),
    ("K11", "RUL, RLL", 120.86, 170.18),
    ("K12", "LUL, LLL", 120.86, 170.18),
    ("K13", "RF", 2136.23, 129.24),
    ("K14", "LF", 2136.23, 129.24),
];

/// Table 3.6: designation, the formula as the code reads it, printed value (kN/m).
const TABLE_3_6: [(&str, &str, f64); 12] = [
    ("k34", "K3h", 1306.99),
    ("k2h", "S9h", 1599.42),
    ("k21", "K9h + K10h", 327.28),
    ("k1h", "K11h, K13h in series + K12h, K14h in series", 146.91),
    ("k54", "K1v, K2v in series", 261.90),
    ("k43", "K3v", 456.04),
    ("k32", "K8v", 578.66),
    ("k42", "S3v, S9v in series", 714.77),
    ("k2v", "S9v", 2140.37),
    (
        "k1v",
        "K9v, K11v, K13v in series + K10v, K12v, K14v in series",
        209.86,
    ),
    ("k4h", "S8h (printed: S9h, contradiction 3)", 2642.92),
    ("k4v", "S8v (printed: S9v, contradiction 3)", 793.07),
];

/// The printed 9-DOF matrices of section 3.8 (rows z1 x1 z2 x2 z3 x3 z4 x4 z5).
const MASS_9: [f64; 9] = [18.13, 18.13, 8.06, 8.06, 9.70, 9.70, 14.76, 14.76, 2.80];
#[rustfmt::skip]
const STIFFNESS_9: [f64; 81] = [
    209860.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 474190.0, 0.0, -327280.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 3433800.0, 0.0, -578660.0, 0.0, -714770.0, 0.0, 0.0,
    0.0, -327280.0, 0.0, 1926700.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, -578660.0, 0.0, 1034700.0, 0.0, -456040.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 1306990.0, 0.0, -1306990.0, 0.0,
    0.0, 0.0, -714770.0, 0.0, -456040.0, 0.0, 2225780.0, 0.0, -261900.0,
    0.0, 0.0, 0.0, 0.0, 0.0, -1306990.0, 0.0, 3949910.0, 0.0,
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -261900.0, 0.0, 261900.0,
];

/// Table 6.1 and the lists of sections 6.1.1 and 6.2.1, Hz.
const LPM_TABLE_6_1: [f64; 9] = [17.12, 24.0, 33.6, 41.7, 48.68, 68.27, 78.36, 91.26, 106.54];
const LPM_6_1_1: [f64; 9] = [17.12, 24.0, 35.0, 43.08, 48.68, 62.27, 78.33, 91.26, 106.74];
const MB_TABLE_6_1: [f64; 9] = [17.12, 24.01, 33.6, 41.7, 48.7, 63.2, 78.36, 83.92, 106.37];
const MB_6_2_1: [f64; 9] = [17.12, 24.0, 35.0, 43.08, 48.68, 76.92, 78.33, 98.91, 107.78];

fn diff(computed: f64, printed: f64) -> String {
    let r = 100.0 * (computed / printed - 1.0);
    // A difference that rounds to zero prints as +0.000, whatever its sign.
    let r = if r.abs() < 5e-4 { 0.0 } else { r };
    format!("{r:+.3} %")
}

fn main() {
    print!("{}", tables());
}

/// A line of the tables' markdown (writing to a `String` cannot fail).
macro_rules! line {
    ($o:expr, $($t:tt)*) => {{
        let _ = writeln!($o, $($t)*);
    }};
}

/// The tables of `docs/validation.md`, as markdown (a test holds the document to them).
pub fn tables() -> String {
    let mut o = String::new();
    let subject = Anthropometry::indian_male_50();
    let c = Chain::new(&subject, Truncation::Printed);
    parameters(&mut o, &subject, &c);
    frequencies(&mut o, &subject, &c);
    o
}

/// A row of two printed values (kN/m), each beside the computed one and the difference.
fn two_printed_row(o: &mut String, label: &str, name: &str, printed: [f64; 2], computed: [f64; 2]) {
    let ([p1, p2], [c1, c2]) = (printed, computed);
    line!(
        o,
        "| {label} | {name} | {p1:.2} | {c1:.2} | {} | {p2:.2} | {c2:.2} | {} |",
        diff(c1, p1),
        diff(c2, p2)
    );
}

/// Tables 3.2 to 3.7: the chain's segments, stiffnesses, springs and masses against the
/// printed ones.
fn parameters(o: &mut String, subject: &Anthropometry, c: &Chain) {
    segments(o, subject, c);
    springs_and_masses(o, c);
}

/// Table 3.2: the ellipsoid segments, with the printed and the exact girth radii.
fn segments(o: &mut String, subject: &Anthropometry, c: &Chain) {
    let exact_radii = Chain::with(subject, Truncation::Printed, GirthRadii::Exact);

    line!(
        o,
        "### Table 3.2: ellipsoid semi-axes (cm) and masses (kg)\n"
    );
    line!(
        o,
        "Computed: the girth radii L / 2 pi rounded to 0.01 cm as the table prints them (the \
         chain's default); the last two columns with them unrounded (`GirthRadii::Exact`).\n"
    );
    line!(
        o,
        "| segment | quantity | printed | computed | difference | exact radii | difference |"
    );
    line!(o, "| --- | --- | ---: | ---: | ---: | ---: | ---: |");
    let mut printed_sum = 0.0;
    for (label, seg, axes, symbol, mass) in TABLE_3_2 {
        let p = c.segment(seg);
        let x = exact_radii.segment(seg);
        let (e, ex) = (p.ellipsoid, x.ellipsoid);
        let got = [e.a_m * 100.0, e.b_m * 100.0, e.c_m * 100.0];
        let got_exact = [ex.a_m * 100.0, ex.b_m * 100.0, ex.c_m * 100.0];
        for (i, axis) in ["a", "b", "c"].iter().enumerate() {
            line!(
                o,
                "| {label} | {axis} | {} | {:.4} | {} | {:.4} | {} |",
                axes[i],
                got[i],
                diff(got[i], axes[i]),
                got_exact[i],
                diff(got_exact[i], axes[i])
            );
        }
        line!(
            o,
            "| {label} | {symbol} | {mass} | {:.4} | {} | {:.4} | {} |",
            p.mass_kg,
            diff(p.mass_kg, mass),
            x.mass_kg,
            diff(x.mass_kg, mass)
        );
        printed_sum += if symbol.contains(',') { 2.0 } else { 1.0 } * mass;
    }
    let total = c.segment_mass_kg();
    let total_exact = exact_radii.segment_mass_kg();
    line!(
        o,
        "| all 15 | sum of masses | {printed_sum:.3} | {total:.4} | {} | {total_exact:.4} | {} |",
        diff(total, printed_sum),
        diff(total_exact, printed_sum)
    );
    line!(
        o,
        "| all 15 | stated body mass | 54 | {total:.4} | {} | {total_exact:.4} | {} |",
        diff(total, 54.0),
        diff(total_exact, 54.0)
    );
}

/// Tables 3.3 to 3.7: stiffnesses, springs and masses.
fn springs_and_masses(o: &mut String, c: &Chain) {
    line!(o, "\n### Table 3.3: segment stiffness (kN/m)\n");
    line!(
        o,
        "| S_i | segment | S_v printed | S_v computed | difference | S_h printed | S_h computed | difference |"
    );
    line!(o, "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |");
    for (i, sv, sh) in TABLE_3_3 {
        let s = Segment::from_number(i).expect("1 ... 15");
        let p = c.segment(s);
        let computed = [p.sv_n_per_m / 1e3, p.sh_n_per_m / 1e3];
        two_printed_row(o, &format!("S{i}"), &s.to_string(), [sv, sh], computed);
    }

    line!(o, "\n### Table 3.4: joint springs (kN/m)\n");
    line!(
        o,
        "| K | segments | vertical printed | computed | difference | horizontal printed | computed | difference |"
    );
    line!(o, "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |");
    for (k, parts, pv, ph) in TABLE_3_4 {
        let j = c.joint_spring(k).expect("K1 ... K14");
        let computed = [j.vertical_n_per_m / 1e3, j.horizontal_n_per_m / 1e3];
        two_printed_row(o, k, parts, [pv, ph], computed);
    }

    line!(o, "\n### Table 3.6 (= Table 4.2): model springs (kN/m)\n");
    line!(
        o,
        "| spring | combination | printed | computed | difference |"
    );
    line!(o, "| --- | --- | ---: | ---: | ---: |");
    let ms = c.model_springs;
    let value = |k: &str| match k {
        "k34" => ms.k34,
        "k2h" => ms.k2h,
        "k21" => ms.k21,
        "k1h" => ms.k1h,
        "k54" => ms.k54,
        "k43" => ms.k43,
        "k32" => ms.k32,
        "k42" => ms.k42,
        "k2v" => ms.k2v,
        "k1v" => ms.k1v,
        "k4h" => ms.k4h,
        _ => ms.k4v,
    };
    for (k, how, printed) in TABLE_3_6 {
        let v = value(k) / 1e3;
        line!(
            o,
            "| {k} | {how} | {printed:.2} | {v:.2} | {} |",
            diff(v, printed)
        );
    }
    let k8h = ms.k8h / 1e3;
    line!(
        o,
        "| k8h | K8h (Table 3.4), the variants without backrest | 996.42 | {k8h:.2} | {} |",
        diff(k8h, 996.42)
    );

    line!(o, "\n### Table 3.7 and Table 4.3: model masses (kg)\n");
    line!(
        o,
        "| mass | combination | printed | computed | difference |"
    );
    line!(o, "| --- | --- | ---: | ---: | ---: |");
    let m = c.model_masses;
    for (name, how, printed, got) in [
        ("m5", "M1 + M2", 2.80, m.m5),
        (
            "m4 (Table 3.7)",
            "M3 + M4 + M5 + M6 + M7 (contradiction 1)",
            10.34,
            m.m4_lumped(),
        ),
        (
            "m4 (9-DOF mass matrix)",
            "M3 + M4 + M5 + M6 + M7",
            14.76,
            m.m4_lumped(),
        ),
        ("m4 (Table 4.3)", "M3 (contradiction 2)", 14.76, m.m4),
        ("m4 = M3 (Table 3.2)", "M3, pendulum arms", 10.395, m.m4),
        ("m3", "M8", 9.70, m.m3),
        ("m2", "M9", 8.06, m.m2),
        ("m1", "M10 + ... + M15", 18.13, m.m1),
        ("m6", "M4 + M5 (2 x 1.046, Table 3.2)", 2.092, m.m6),
        ("m7", "M6 + M7 (2 x 1.138, Table 3.2)", 2.276, m.m7),
    ] {
        line!(
            o,
            "| {name} | {how} | {printed} | {got:.4} | {} |",
            diff(got, printed)
        );
    }
}

/// The 9-DOF, 11-DOF and standing models' natural frequencies against the printed ones.
fn frequencies(o: &mut String, subject: &Anthropometry, c: &Chain) {
    // The printed 9-DOF matrices, solved by the runtime's modal solver.
    let mass = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&MASS_9));
    let stiffness = DMatrix::from_row_slice(9, 9, &STIFFNESS_9);
    let printed_matrices = solve(&mass, &stiffness)
        .expect("the printed 9-DOF matrices are sound")
        .frequencies_hz();
    let compile_time = Thesis9Dof
        .linear_system()
        .modes()
        .expect("sound")
        .frequencies_hz();
    let f9 = ChainModel::Thesis9Dof
        .frequencies_hz(c)
        .expect("the chain gives a sound model");
    let f9_exact = ChainModel::Thesis9Dof
        .frequencies_hz(&Chain::new(subject, Truncation::Exact))
        .expect("sound");
    line!(o, "\n### The 9-DOF model's natural frequencies (Hz)\n");
    line!(
        o,
        "| mode | printed matrices (sec. 3.8) | thesis-9dof, printed parameters | difference | thesis-9dof, chain I = 3.66 | difference | chain I = ln 39 | difference |"
    );
    line!(
        o,
        "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
    );
    for i in 0..9 {
        let p = printed_matrices[i];
        line!(
            o,
            "| {} | {p:.3} | {:.3} | {} | {:.3} | {} | {:.3} | {} |",
            i + 1,
            compile_time[i],
            diff(compile_time[i], p),
            f9[i],
            diff(f9[i], p),
            f9_exact[i],
            diff(f9_exact[i], p)
        );
    }

    line!(o, "\n### Table 6.1: LPM (9-DOF) frequencies (Hz)\n");
    line!(
        o,
        "| mode | Table 6.1 | sec. 6.1.1 | thesis-9dof, chain | difference to Table 6.1 | difference to sec. 6.1.1 |"
    );
    line!(o, "| ---: | ---: | ---: | ---: | ---: | ---: |");
    for i in 0..9 {
        line!(
            o,
            "| {} | {} | {} | {:.3} | {} | {} |",
            i + 1,
            LPM_TABLE_6_1[i],
            LPM_6_1_1[i],
            f9[i],
            diff(f9[i], LPM_TABLE_6_1[i]),
            diff(f9[i], LPM_6_1_1[i])
        );
    }

    let f11 = ChainModel::Thesis11Dof
        .frequencies_hz(c)
        .expect("the chain gives a sound model");
    let f11_printed = Thesis11Dof
        .linear_system()
        .modes()
        .expect("sound")
        .frequencies_hz();
    line!(o, "\n### Table 6.1: multibody (11-DOF) frequencies (Hz)\n");
    line!(
        o,
        "| mode | Table 6.1 | sec. 6.2.1 | thesis-11dof, printed parameters | thesis-11dof, chain | difference to Table 6.1 | difference to sec. 6.2.1 |"
    );
    line!(o, "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    for (i, (t, s)) in [(1.129, 1.129), (1.163, 1.163)].iter().enumerate() {
        line!(
            o,
            "| {} (arms) | theta{} = {t} | theta{} = {s} | {:.3} | {:.3} | (unit not stated) | |",
            i + 1,
            i + 1,
            i + 1,
            f11_printed[i],
            f11[i]
        );
    }
    for i in 0..9 {
        let f = f11[i + 2];
        line!(
            o,
            "| {} | {} | {} | {:.3} | {f:.3} | {} | {} |",
            i + 3,
            MB_TABLE_6_1[i],
            MB_6_2_1[i],
            f11_printed[i + 2],
            diff(f, MB_TABLE_6_1[i]),
            diff(f, MB_6_2_1[i])
        );
    }

    // The standing body has no printed frequencies; its parameters are Tables 3.2 and 3.4.
    line!(
        o,
        "\n### standing-15seg: the printed parameters against the chain (Hz)\n"
    );
    line!(
        o,
        "The thesis prints no frequencies for the standing body; its parameters are Table \
         3.2's masses and Table 3.4's springs, printed or from the chain.\n"
    );
    line!(o, "| mode | printed parameters | chain | difference |");
    line!(o, "| ---: | ---: | ---: | ---: |");
    let standing_printed = humanvib_models::standing::Standing15Seg
        .linear_system()
        .modes()
        .expect("sound")
        .frequencies_hz();
    let standing = ChainModel::Standing15Seg.frequencies_hz(c).expect("sound");
    for (i, (p, f)) in standing_printed.iter().zip(&standing).enumerate() {
        line!(o, "| {} | {p:.3} | {f:.3} | {} |", i + 1, diff(*f, *p));
    }
}
