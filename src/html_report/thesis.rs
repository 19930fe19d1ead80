//! The thesis's printed numbers (typed from the thesis, see
//! `../shared/reference/thesis-notes.md` and `models/examples/validation_tables.rs`) and the
//! validation table of the anthropometric chain against them.

use std::fmt::Write as _;

use humanvib_models::anthropometry::{Anthropometry, Chain, ChainModel, Truncation};

use super::markup::escape;

/// The eigenvalues of the thesis's printed 9-DOF matrices (chapter 3.8), as frequencies, Hz.
pub const PRINTED_MATRICES_9DOF: [f64; 9] = [
    17.123, 24.014, 35.260, 43.098, 48.701, 68.294, 78.364, 91.292, 106.786,
];
/// Table 6.1, lumped (9-DOF) column, Hz.
pub const TABLE_6_1_LUMPED: [f64; 9] =
    [17.12, 24.0, 33.6, 41.7, 48.68, 68.27, 78.36, 91.26, 106.54];
/// Section 6.1.1's list for the 9-DOF model, Hz.
pub const SECTION_6_1_1: [f64; 9] = [17.12, 24.0, 35.0, 43.08, 48.68, 62.27, 78.33, 91.26, 106.74];
/// Table 6.1, multibody (11-DOF) column, Hz.
pub const TABLE_6_1_MULTIBODY: [f64; 9] =
    [17.12, 24.01, 33.6, 41.7, 48.7, 63.2, 78.36, 83.92, 106.37];

/// A column of printed frequencies beside a model's.
pub struct PrintedColumn {
    /// The column's heading.
    pub heading: &'static str,
    /// The values, Hz.
    pub values: &'static [f64],
}

/// The printed frequency lists the thesis gives for the model `name`, and a note on them.
pub fn printed_frequencies(name: &str) -> Option<(Vec<PrintedColumn>, &'static str)> {
    match name {
        "thesis-9dof" | "seated-lumped-backrest" => Some((
            vec![
                PrintedColumn {
                    heading: "eigenvalues of the printed matrices",
                    values: &PRINTED_MATRICES_9DOF,
                },
                PrintedColumn {
                    heading: "thesis Table 6.1",
                    values: &TABLE_6_1_LUMPED,
                },
                PrintedColumn {
                    heading: "thesis sec. 6.1.1",
                    values: &SECTION_6_1_1,
                },
            ],
            "The thesis prints two different lists for this model (section 6.1.1 and \
             Table 6.1); both are rounded or mistyped versions of the eigenvalues of its own \
             printed mass and stiffness matrices (third column, re-computed).",
        )),
        "thesis-11dof" | "seated-pendulum-backrest" => Some((
            vec![PrintedColumn {
                heading: "thesis Table 6.1 (multibody)",
                values: &TABLE_6_1_MULTIBODY,
            }],
            "Table 6.1's multibody column has 9 values for 11 coordinates; each is placed \
             beside the nearest computed mode, in order. Its printed model is not the one \
             computed here: its mass matrix is not symmetric and its arms are inverted \
             pendulums (contradictions 5 and 6 below), so differences above 24 Hz are expected.",
        )),
        _ => None,
    }
}

/// Places the ascending `printed` values beside the ascending `computed` ones, in order,
/// minimizing the total |log ratio|: `result[i]` is the printed value beside mode `i`.
pub fn align(computed: &[f64], printed: &[f64]) -> Vec<Option<f64>> {
    let (n, m) = (computed.len(), printed.len());
    if m > n {
        let mut out: Vec<Option<f64>> = printed.iter().copied().map(Some).collect();
        out.truncate(n);
        return out;
    }
    // cost[i][j]: the best cost of placing printed[..j] beside computed[..i].
    let inf = f64::INFINITY;
    let mut cost = vec![vec![inf; m + 1]; n + 1];
    for row in cost.iter_mut() {
        row[0] = 0.0;
    }
    let pair = |i: usize, j: usize| {
        let (a, b) = (computed[i].max(1e-9), printed[j].max(1e-9));
        (a / b).ln().abs()
    };
    for i in 1..=n {
        for j in 1..=m.min(i) {
            let skip = cost[i - 1][j];
            let take = cost[i - 1][j - 1] + pair(i - 1, j - 1);
            cost[i][j] = skip.min(take);
        }
    }
    let mut out = vec![None; n];
    let (mut i, mut j) = (n, m);
    while j > 0 && i > 0 {
        let take = cost[i - 1][j - 1] + pair(i - 1, j - 1);
        if (cost[i][j] - take).abs() <= 1e-12 * take.abs().max(1.0) {
            out[i - 1] = Some(printed[j - 1]);
            j -= 1;
        }
        i -= 1;
    }
    out
}

/// The thesis's contradictions, as the models resolve them.
const CONTRADICTIONS: [&str; 11] = [
    "Table 3.7 gives m4 = 10.34 kg for the lumped model, but m4 = M3 + M4 + M5 + M6 + M7 = \
     14.76 kg, which is what the printed 9-DOF mass matrix uses (and the models).",
    "Table 4.3 gives m4 = M3 = 14.76 kg for the multibody model, but M3 = 10.395 kg; with the \
     arms as bodies of their own the upper torso alone is M3.",
    "Tables 3.6/4.2 write K4h = S9h and K4v = S9v, but the values 2642.92 and 793.07 kN/m are \
     S8h and S8v (central torso).",
    "Eq. 4.12 writes the back springs as k4v (z4 - z1)^2 and k4h (x4 - x1)^2, but the printed \
     stiffness matrix has no z1-z4 or x1-x4 coupling: the back springs act between the upper \
     torso and the fixed backrest.",
    "Eqs. 4.5-4.6 put the arms above the shoulder while eq. 4.12's potential is that of \
     hanging arms; the models use consistent hanging-arm kinematics.",
    "The printed 11-DOF mass matrix is not symmetric (the x4 row holds m6 l1/2 and m7 l1 \
     separately, the th rows their Lagrangian sums).",
    "Eq. 4.11 contains 1/2 m5 x5'^2 although x5 is not a coordinate of the model.",
    "Table 3.2, upper legs: the formula c = (L2 - L17 - L23)/2 is negative (-12.75 cm); the \
     tabulated values are what reproduce M10 and S10.",
    "Table 3.2, lower legs: the formula b = L25/2pi gives 6.75 cm, but the tabulated 5.07 cm \
     (about L27/2pi) is what reproduces M12 and S12.",
    "The thesis applies its excitation as a force on one equation, not as a prescribed base \
     motion; the transmissibilities here move the seat or the floor as a support.",
    "The model is undamped; the thesis's chapter 7 asks for damping.",
];

/// One row of the validation table: quantity, printed value, computed value, unit, note.
struct Row {
    quantity: String,
    printed: f64,
    computed: f64,
    unit: &'static str,
    note: &'static str,
}

/// The validation section's HTML: the anthropometric chain for the thesis's subject
/// (I = 3.66 as printed) against the thesis's printed springs, masses and frequencies, then
/// the contradictions.
pub fn validation_html() -> String {
    let chain = Chain::new(&Anthropometry::indian_male_50(), Truncation::Printed);
    let k = chain.model_springs;
    let m = chain.model_masses;
    let kn = |v: f64| v / 1000.0;
    let mut rows: Vec<Row> = [
        ("k1v", 209.86, k.k1v, ""),
        ("k1h", 146.91, k.k1h, ""),
        ("k2v", 2140.37, k.k2v, ""),
        ("k2h", 1599.42, k.k2h, ""),
        ("k21", 327.28, k.k21, ""),
        ("k32", 578.66, k.k32, ""),
        ("k42", 714.77, k.k42, ""),
        ("k43", 456.04, k.k43, ""),
        ("k34", 1306.99, k.k34, ""),
        ("k54", 261.90, k.k54, ""),
        (
            "k4v",
            793.07,
            k.k4v,
            "printed formula S9v; the value is S8v (contradiction 3)",
        ),
        (
            "k4h",
            2642.92,
            k.k4h,
            "printed formula S9h; the value is S8h (contradiction 3)",
        ),
        (
            "k8h",
            996.42,
            k.k8h,
            "Table 3.4's K8h; only the variants without backrest",
        ),
    ]
    .into_iter()
    .map(|(q, printed, v, note)| Row {
        quantity: if q == "k8h" {
            format!("spring {q} (Table 3.4)")
        } else {
            format!("spring {q} (Table 3.6)")
        },
        printed,
        computed: kn(v),
        unit: "kN/m",
        note,
    })
    .collect();
    let masses = [
        ("m1 legs and feet (Table 3.7)", 18.13, m.m1, ""),
        ("m2 pelvis (Table 3.7)", 8.06, m.m2, ""),
        ("m3 central torso (Table 3.7)", 9.70, m.m3, ""),
        (
            "m4 lumped (Table 3.7)",
            10.34,
            m.m4_lumped(),
            "printed 10.34 kg, but M3 + M4 + ... + M7 = 14.76 kg (contradiction 1)",
        ),
        (
            "m4 multibody (Table 4.3)",
            14.76,
            m.m4,
            "printed 14.76 kg, but M3 = 10.395 kg (contradiction 2)",
        ),
        ("m5 head and neck (Table 3.7)", 2.80, m.m5, ""),
        ("m6 both upper arms", 2.092, m.m6, ""),
        ("m7 both lower arms", 2.276, m.m7, ""),
    ];
    rows.extend(masses.into_iter().map(|(q, printed, computed, note)| Row {
        quantity: q.to_string(),
        printed,
        computed,
        unit: "kg",
        note,
    }));
    let frequencies = ChainModel::Thesis9Dof.frequencies_hz(&chain);
    if let Ok(f) = &frequencies {
        for (i, (computed, printed)) in f.iter().zip(PRINTED_MATRICES_9DOF).enumerate() {
            rows.push(Row {
                quantity: format!(
                    "thesis-9dof f{} (eigenvalues of the printed matrices)",
                    i + 1
                ),
                printed,
                computed: *computed,
                unit: "Hz",
                note: "",
            });
        }
    }

    let mut s = String::new();
    s.push_str(
        "<p>The anthropometric chain (<code>humanvib_models::anthropometry</code>) recomputes \
         the seated models' springs and masses from the 33 body dimensions of the thesis's \
         subject (50th-percentile Indian male, Table 3.1), with the truncation integral \
         I = 3.66 as the thesis prints it. Each computed value stands beside the thesis's \
         printed one; the frequencies compare the chain's thesis-9dof with the eigenvalues of \
         the thesis's printed 9-DOF matrices.</p>\n",
    );
    s.push_str(
        "<table class=\"validation\"><thead><tr><th>quantity</th><th>printed</th>\
         <th>computed</th><th>unit</th><th>difference</th><th>note</th></tr></thead><tbody>\n",
    );
    for r in &rows {
        let diff = 100.0 * (r.computed / r.printed - 1.0);
        let class = if diff.abs() > 1.0 {
            " class=\"off\""
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "<tr{class}><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td>\
             <td class=\"num\">{diff:+.2} %</td><td>{}</td></tr>",
            escape(&r.quantity),
            r.printed,
            significant(r.computed),
            r.unit,
            escape(r.note)
        );
    }
    s.push_str("</tbody></table>\n");
    if let Err(e) = frequencies {
        let _ = writeln!(
            s,
            "<p class=\"warning\">The chain's frequencies could not be computed: {}</p>",
            escape(&e.to_string())
        );
    }
    s.push_str(
        "<p>Rows whose difference exceeds 1 % are highlighted; each is a contradiction of the \
         printed text.</p>\n<h3>The thesis's contradictions</h3>\n<ol class=\"contradictions\">\n",
    );
    for c in CONTRADICTIONS {
        let _ = writeln!(s, "<li>{}</li>", escape(c));
    }
    s.push_str("</ol>\n");
    s
}

/// A value with five significant digits.
fn significant(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let digits = 5 - 1 - v.abs().log10().floor() as i32;
    format!("{v:.*}", digits.max(0) as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alignment_skips_the_computed_modes_without_a_printed_value() {
        let computed = [0.8, 1.9, 17.1, 24.0, 35.0];
        let printed = [17.12, 24.01, 33.6];
        let a = align(&computed, &printed);
        assert_eq!(a, vec![None, None, Some(17.12), Some(24.01), Some(33.6)]);
    }

    #[test]
    fn significant_digits() {
        assert_eq!(significant(209.8612), "209.86");
        assert_eq!(significant(2.0921), "2.0921");
        assert_eq!(significant(2642.917), "2642.9");
    }
}
