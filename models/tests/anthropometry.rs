//! The anthropometric chain against the thesis's printed tables (values typed from the
//! thesis: Tables 3.2, 3.3, 3.4, 3.6, 3.7 and the printed 9-DOF mass matrix), the
//! contradictions as `docs/anthropometry.md` describes them, the truncation integral, and
//! the seated models' frequencies from the chain against those from the printed parameters.

mod common;
mod printed;
use common::{CHAIN_MODEL_NAMES, chain, exact_radii_chain};
use humanvib::Model;
use humanvib_models::anthropometry::{
    Anthropometry, Chain, ChainModel, Dimension, Ellipsoid, Segment, TRUNCATION_LOG_EXACT,
    TRUNCATION_LOG_PRINTED, Truncation,
};
use humanvib_models::thesis::Thesis9Dof;
use printed::TABLE_3_3;

const TOL: f64 = 2e-3; // 0.2 %

fn rel(got: f64, want: f64) -> f64 {
    (got - want) / want
}

#[track_caller]
fn within(what: &str, got: f64, want: f64, tol: f64) {
    let r = rel(got, want);
    assert!(
        r.abs() <= tol,
        "{what}: {got} vs printed {want} ({:+.3} %, tolerance {} %)",
        100.0 * r,
        100.0 * tol
    );
}

/// Table 3.2: (segments of the row, printed a, b, c in cm, printed mass in kg).
#[rustfmt::skip]
const TABLE_3_2: [(&[Segment], [f64; 3], f64); 10] = [
    (&[Segment::Head], [7.35, 7.35, 9.35], 2.247),
    (&[Segment::Neck], [5.36, 5.36, 4.3], 0.549),
    (&[Segment::UpperTorso], [14.9, 10.05, 15.6], 10.395),
    (&[Segment::CentralTorso], [12.95, 9.60, 17.525], 9.695),
    (&[Segment::LowerTorso], [16.55, 11.25, 9.725], 8.058),
    (&[Segment::RightUpperArm, Segment::LeftUpperArm], [3.88, 3.88, 15.6], 1.046),
    (&[Segment::RightLowerArm, Segment::LeftLowerArm], [3.63, 3.63, 19.45], 1.138),
    (&[Segment::RightUpperLeg, Segment::LeftUpperLeg], [6.74, 27.9, 6.745], 5.648),
    (&[Segment::RightLowerLeg, Segment::LeftLowerLeg], [5.08, 5.07, 22.9], 2.624),
    (&[Segment::RightFoot, Segment::LeftFoot], [4.7, 12.4, 3.05], 0.791),
];

/// Table 3.4: designation, printed vertical and horizontal in kN/m.
const TABLE_3_4: [(&str, f64, f64); 14] = [
    ("K1", 645.93, 1045.29),
    ("K2", 440.50, 405.36),
    ("K3", 456.04, 1306.99),
    ("K4", 98.11, 1041.52),
    ("K5", 98.11, 1041.52),
    ("K6", 75.61, 2174.44),
    ("K7", 75.61, 2174.44),
    ("K8", 578.66, 996.42),
    ("K9", 1269.34, 163.65),
    ("K10", 1269.34, 163.65),
    ("K11", 120.86, 170.18),
    ("K12", 120.86, 170.18),
    ("K13", 2136.23, 129.24),
    ("K14", 2136.23, 129.24),
];

/// Table 3.6, kN/m.
const TABLE_3_6: [(&str, f64); 12] = [
    ("k34", 1306.99),
    ("k2h", 1599.42),
    ("k21", 327.28),
    ("k1h", 146.91),
    ("k54", 261.90),
    ("k43", 456.04),
    ("k32", 578.66),
    ("k42", 714.77),
    ("k2v", 2140.37),
    ("k1v", 209.86),
    ("k4h", 2642.92),
    ("k4v", 793.07),
];

fn model_spring(c: &Chain, name: &str) -> f64 {
    c.model_springs
        .get(name)
        .unwrap_or_else(|| panic!("no spring {name}"))
}

#[test]
fn table_3_2_masses_within_0_2_percent() {
    let c = chain();
    for (segments, _, mass) in TABLE_3_2 {
        for s in segments {
            within(s.name(), c.segment(*s).mass_kg, mass, TOL);
        }
    }
}

/// The neck: the thesis rounds a = b = L9 / 2 pi = 5.3635 cm to 5.36 cm (as Table 3.2
/// prints it) before computing M2. The unrounded radius gives 0.5503 kg, 0.23 % above the
/// printed 0.549 kg; the rounded one, the chain's default, 0.5496 kg. (docs/anthropometry.md)
#[test]
fn neck_mass_differs_by_the_rounding_of_its_semi_axis() {
    let exact = exact_radii_chain();
    let neck = exact.segment(Segment::Neck);
    let r = rel(neck.mass_kg, 0.549);
    assert!((0.0020..0.0025).contains(&r), "neck {:+.4} %", 100.0 * r);
    assert!((neck.ellipsoid.a_m * 100.0 - 33.7 / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
    let printed = chain();
    let rounded = printed.segment(Segment::Neck);
    assert_eq!(
        (rounded.ellipsoid.a_m, rounded.ellipsoid.b_m),
        (0.0536, 0.0536)
    );
    let by_hand = 1062.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.0536 * 0.0536 * 0.043;
    assert!((rounded.mass_kg - by_hand).abs() < 1e-12);
    within("neck with a = b = 5.36 cm", rounded.mass_kg, 0.549, TOL);
    // Only the girth radii are rounded: the other semi-axes are exact either way.
    for s in [
        Segment::Head,
        Segment::UpperTorso,
        Segment::CentralTorso,
        Segment::LowerTorso,
        Segment::RightFoot,
    ] {
        assert_eq!(exact.segment(s), printed.segment(s), "{s}");
    }
}

/// With unrounded girth radii every table value but the neck's mass is still within 0.2 %.
#[test]
fn exact_girth_radii_keep_every_other_value_within_0_2_percent() {
    let c = exact_radii_chain();
    for (segments, _, mass) in TABLE_3_2 {
        for s in segments.iter().filter(|s| **s != Segment::Neck) {
            within(s.name(), c.segment(*s).mass_kg, mass, TOL);
        }
    }
    for (i, sv, sh) in TABLE_3_3 {
        let p = c.segment(Segment::from_number(i).unwrap());
        within(&format!("S{i}v"), p.sv_n_per_m, sv * 1e3, TOL);
        within(&format!("S{i}h"), p.sh_n_per_m, sh * 1e3, TOL);
    }
    for (k, v, h) in TABLE_3_4 {
        let j = c.joint_spring(k).unwrap();
        within(&format!("{k}v"), j.vertical_n_per_m, v * 1e3, TOL);
        within(&format!("{k}h"), j.horizontal_n_per_m, h * 1e3, TOL);
    }
    for (k, v) in TABLE_3_6 {
        within(k, model_spring(&c, k), v * 1e3, TOL);
    }
}

#[test]
fn table_3_2_semi_axes_match_the_printed_values() {
    let c = chain();
    for (segments, [a, b, cc], _) in TABLE_3_2 {
        for s in segments {
            let e = c.segment(*s).ellipsoid;
            // The printed semi-axes are rounded to 0.01 cm (truncated for the legs' 6.74,
            // 5.07); the upper legs' c = 6.745 is a = L25 / 2 pi printed with a digit more.
            for (got, want, axis) in [(e.a_m, a, "a"), (e.b_m, b, "b"), (e.c_m, cc, "c")] {
                let got_cm = got * 100.0;
                assert!(
                    (got_cm - want).abs() <= 0.011,
                    "{s} {axis}: {got_cm} cm vs printed {want} cm"
                );
            }
        }
    }
}

#[test]
fn table_3_3_stiffnesses_within_0_2_percent() {
    let c = chain();
    for (i, sv, sh) in TABLE_3_3 {
        let s = Segment::from_number(i).unwrap();
        let p = c.segment(s);
        within(&format!("S{i}v ({s})"), p.sv_n_per_m, sv * 1e3, TOL);
        within(&format!("S{i}h ({s})"), p.sh_n_per_m, sh * 1e3, TOL);
    }
}

#[test]
fn table_3_4_joint_springs_within_0_2_percent() {
    let c = chain();
    assert_eq!(c.joint_springs.len(), 14);
    for (k, v, h) in TABLE_3_4 {
        let j = c.joint_spring(k).unwrap();
        within(&format!("{k}v"), j.vertical_n_per_m, v * 1e3, TOL);
        within(&format!("{k}h"), j.horizontal_n_per_m, h * 1e3, TOL);
    }
}

#[test]
fn table_3_6_model_springs_within_0_2_percent() {
    let c = chain();
    for (k, v) in TABLE_3_6 {
        within(k, model_spring(&c, k), v * 1e3, TOL);
    }
    // k8h of the variants without backrest is Table 3.4's K8 horizontal.
    within("k8h", c.model_springs.k8h, 996.42e3, TOL);
}

#[test]
fn table_3_7_model_masses_within_0_2_percent() {
    let c = chain();
    let m = c.model_masses;
    within("m1", m.m1, 18.13, TOL);
    within("m2", m.m2, 8.06, TOL);
    within("m3", m.m3, 9.70, TOL);
    within("m5", m.m5, 2.80, TOL);
    // The lumped m4 as the printed 9-DOF mass matrix has it (contradiction 1).
    within("m4 lumped", m.m4_lumped(), 14.76, TOL);
    // The arms from Table 3.2's M4 ... M7.
    within("m6", m.m6, 2.0 * 1.046, TOL);
    within("m7", m.m7, 2.0 * 1.138, TOL);
    assert_eq!(c.arm_lengths.l1, 0.312);
    assert_eq!(c.arm_lengths.l2, 0.389);
}

#[test]
fn segment_masses_sum_to_the_printed_sum_which_is_not_54_kg() {
    let printed: f64 = TABLE_3_2
        .iter()
        .map(|(segments, _, m)| segments.len() as f64 * m)
        .sum();
    assert!((printed - 53.438).abs() < 1e-9, "printed sum {printed}");
    within(
        "sum of the 15 masses",
        chain().segment_mass_kg(),
        printed,
        TOL,
    );
    // The thesis says 54 kg: the printed masses are 1 % short of it.
    let short = rel(printed, 54.0);
    assert!((-0.011..-0.010).contains(&short), "{short}");
}

// ---- The contradictions (docs/anthropometry.md) ----

/// 1. Table 3.7 prints m4 = M3 + M4 + M5 + M6 + M7 = 10.34 kg; the sum is 14.76 kg, as in
///    the printed 9-DOF mass matrix.
#[test]
fn contradiction_1_lumped_m4_is_the_sum_not_10_34() {
    let m = chain().model_masses;
    assert!(m.m4_lumped() - 10.34 > 4.0);
    let printed_sum: f64 = 10.395 + 2.0 * 1.046 + 2.0 * 1.138;
    assert!((printed_sum - 14.763).abs() < 1e-9);
    within("m4 lumped", m.m4_lumped(), printed_sum, TOL);
    assert_eq!(Thesis9Dof::MASS[(6, 6)], 14.76); // z4
    assert_eq!(Thesis9Dof::MASS[(7, 7)], 14.76); // x4
}

/// 2. Table 4.3 prints m4 = M3 = 14.76 kg; M3 is 10.395 kg. With the arms as their own
///    bodies the upper torso alone is M3, and m4 + m6 + m7 = 14.76 kg.
#[test]
fn contradiction_2_pendulum_m4_is_m3_alone() {
    let m = chain().model_masses;
    within("m4 = M3", m.m4, 10.395, TOL);
    assert!(14.76 - m.m4 > 4.0);
    within("m4 + m6 + m7", m.m4 + m.m6 + m.m7, 14.76, TOL);
}

/// 3. Tables 3.6/4.2 write K4h = S9h and K4v = S9v, but print 2642.92 and 793.07 kN/m:
///    those are S8h and S8v (Table 3.3), not S9h = 1599.42 and S9v = 2140.37.
#[test]
fn contradiction_3_back_springs_are_s8_not_s9() {
    let c = chain();
    let ct = c.segment(Segment::CentralTorso);
    let lt = c.segment(Segment::LowerTorso);
    assert_eq!(c.model_springs.k4h, ct.sh_n_per_m);
    assert_eq!(c.model_springs.k4v, ct.sv_n_per_m);
    within("k4h = S8h", c.model_springs.k4h, 2642.92e3, TOL);
    within("k4v = S8v", c.model_springs.k4v, 793.07e3, TOL);
    assert!(rel(lt.sh_n_per_m, 2642.92e3).abs() > 0.3);
    assert!(rel(lt.sv_n_per_m, 793.07e3).abs() > 1.0);
}

/// 8. Upper legs: the printed c = (L2 - L17 - L23) / 2 is -12.75 cm. The tabulated
///    a = 6.74, b = 27.9, c = 6.745 cm, which the code reads as a = c = L25 / 2 pi,
///    b = L33, reproduce M10 = 5.648 kg and S10.
#[test]
fn contradiction_8_upper_leg_formula_is_negative() {
    let s = Anthropometry::indian_male_50();
    let cm = |d| s.get_cm(d);
    let printed_c = (cm(Dimension::L2) - cm(Dimension::L17) - cm(Dimension::L23)) / 2.0;
    assert!((printed_c - -12.75).abs() < 1e-9, "{printed_c}");

    let tabulated = Ellipsoid {
        a_m: 0.0674,
        b_m: 0.279,
        c_m: 0.06745,
    };
    within(
        "M10 from the tabulated axes",
        tabulated.mass_kg(),
        5.648,
        TOL,
    );
    within(
        "S10v tabulated",
        tabulated.vertical_stiffness(Truncation::Printed),
        3119.12e3,
        TOL,
    );
    within(
        "S10h tabulated",
        tabulated.horizontal_stiffness(Truncation::Printed),
        182.30e3,
        TOL,
    );

    let ul = exact_radii_chain()
        .segment(Segment::RightUpperLeg)
        .ellipsoid;
    assert!((ul.a_m - ul.c_m).abs() < 1e-15);
    assert!((ul.a_m * 100.0 - cm(Dimension::L25) / std::f64::consts::TAU).abs() < 1e-12);
    // As printed, the radius rounded to 0.01 cm: 6.75 cm.
    let printed = chain().segment(Segment::RightUpperLeg).ellipsoid;
    assert_eq!((printed.a_m, printed.c_m), (0.0675, 0.0675));
    assert!((ul.b_m - s.get(Dimension::L33)).abs() < 1e-15);
}

/// 9. Lower legs: the printed b = L25 / 2 pi is 6.75 cm, and would make M12 3.49 kg; the
///    tabulated 5.07 cm is about L27 / 2 pi = 5.077 cm, which reproduces M12 = 2.624 kg.
#[test]
fn contradiction_9_lower_leg_b_is_the_calf_girth() {
    let s = Anthropometry::indian_male_50();
    let tau = std::f64::consts::TAU;
    let printed_b = s.get_cm(Dimension::L25) / tau;
    assert!((printed_b - 6.748).abs() < 1e-3, "{printed_b}");
    let ll = exact_radii_chain()
        .segment(Segment::RightLowerLeg)
        .ellipsoid;
    assert!((ll.b_m * 100.0 - s.get_cm(Dimension::L27) / tau).abs() < 1e-12);
    let with_printed_b = Ellipsoid {
        b_m: printed_b / 100.0,
        ..ll
    };
    let m = with_printed_b.mass_kg();
    assert!((3.48..3.50).contains(&m), "{m}");
    assert!(rel(m, 2.624) > 0.3);
}

// ---- The truncation integral ----

#[test]
fn truncation_constants() {
    assert_eq!(TRUNCATION_LOG_PRINTED, 3.66);
    assert!((TRUNCATION_LOG_EXACT - (1.95f64 / 0.05).ln()).abs() < 1e-15);
    assert!((TRUNCATION_LOG_EXACT - 3.6636).abs() < 1e-4);
}

/// With I = ln 39 every stiffness is 3.66 / 3.6636 = 0.99903 times the printed-I value
/// (0.097 % lower); masses do not change.
#[test]
fn exact_truncation_scales_every_stiffness_by_3_66_over_ln_39() {
    let printed = chain();
    let exact = Chain::new(&Anthropometry::indian_male_50(), Truncation::Exact);
    let ratio = 3.66 / 39f64.ln();
    assert!((ratio - 0.999028).abs() < 1e-6);
    let close = |a: f64, b: f64| (a / b - ratio).abs() < 1e-12;
    for (p, e) in printed.segments.iter().zip(&exact.segments) {
        assert!(close(e.sv_n_per_m, p.sv_n_per_m) && close(e.sh_n_per_m, p.sh_n_per_m));
        assert_eq!(e.mass_kg, p.mass_kg);
    }
    for (p, e) in printed.joint_springs.iter().zip(&exact.joint_springs) {
        assert!(close(e.vertical_n_per_m, p.vertical_n_per_m));
        assert!(close(e.horizontal_n_per_m, p.horizontal_n_per_m));
    }
    for (k, _) in TABLE_3_6 {
        assert!(
            close(model_spring(&exact, k), model_spring(&printed, k)),
            "{k}"
        );
    }
    // Frequencies scale with the square root of the stiffnesses.
    let f = |c: &Chain| ChainModel::Thesis9Dof.frequencies_hz(c).unwrap();
    for (p, e) in f(&printed).iter().zip(f(&exact)) {
        assert!((e / p - ratio.sqrt()).abs() < 1e-9);
    }
}

// ---- Frequencies: anthropometric chain against printed parameters ----

#[test]
fn seated_frequencies_from_the_chain_within_0_3_percent_of_the_printed_parameters() {
    let c = chain();
    for v in ChainModel::ALL {
        let from_chain = v.frequencies_hz(&c).unwrap();
        // Thesis9Dof: its compile-time constants; the others: their Default parameters
        // through the run-time path.
        let printed = if v == ChainModel::Thesis9Dof {
            Thesis9Dof.linear_system()
        } else {
            v.model().linearize_default().unwrap()
        }
        .modes()
        .unwrap()
        .frequencies_hz();
        assert_eq!(from_chain.len(), v.dof());
        assert_eq!(printed.len(), v.dof());
        for (i, (a, b)) in from_chain.iter().zip(&printed).enumerate() {
            let r = rel(*a, *b);
            assert!(
                r.abs() < 3e-3,
                "{v} mode {}: {a} vs {b} Hz ({:+.3} %)",
                i + 1,
                100.0 * r
            );
        }
    }
}

#[test]
fn variants_take_the_parameters_the_issue_names() {
    let c = chain();
    let m = c.model_masses;
    for v in ChainModel::ALL {
        let p = v.parameters(&c);
        let get = |n: &str| p.iter().find(|(k, _)| *k == n).map(|(_, x)| *x);
        if v.is_standing() {
            // Table 3.2's masses by segment number, Table 3.4's springs by joint.
            assert_eq!(get("m3"), Some(c.segment(Segment::UpperTorso).mass_kg));
            assert_eq!(get("m8"), Some(c.segment(Segment::CentralTorso).mass_kg));
            assert_eq!(get("m15"), Some(c.segment(Segment::LeftFoot).mass_kg));
            let k13 = c.joint_spring("K13").unwrap();
            assert_eq!(get("k13v"), Some(k13.vertical_n_per_m));
            let planar = v == ChainModel::Standing15SegPlanar;
            assert_eq!(get("k13h"), planar.then_some(k13.horizontal_n_per_m));
            assert_eq!(p.len(), if planar { 43 } else { 29 });
        } else if v.has_pendulum_arms() {
            assert_eq!(get("m4"), Some(m.m4));
            assert_eq!(get("m6"), Some(m.m6));
            assert_eq!(get("l2"), Some(0.389));
        } else {
            assert_eq!(get("m4"), Some(m.m4_lumped()));
            assert_eq!(get("m6"), None);
        }
        if v.is_standing() {
        } else if v.has_backrest() {
            assert_eq!(get("k4v"), Some(c.model_springs.k4v));
            assert_eq!(get("k8h"), None);
        } else {
            assert_eq!(
                get("k8h"),
                Some(c.joint_spring("K8").unwrap().horizontal_n_per_m)
            );
            assert_eq!(get("k4v"), None);
            assert_eq!(get("k4h"), None);
        }
        // Damped variants keep the model's beta; it is not anthropometric.
        if v.is_damped() {
            assert_eq!(get("beta"), Some(3.7186e-3));
        } else {
            assert_eq!(get("beta"), None);
        }
        // Same names as the model's generated parameter list: the linearized system's
        // springs are the model's.
        let sys = v.linearize(&c).unwrap();
        assert_eq!(sys.info.name, v.name());
        for spring in sys.info.springs.iter() {
            assert!(get(spring).is_some(), "{v}: {spring}");
        }
    }
}

#[test]
fn variant_names_round_trip() {
    for v in ChainModel::ALL {
        assert_eq!(v.name().parse::<ChainModel>(), Ok(v));
    }
    let names: Vec<_> = ChainModel::ALL.iter().map(|v| v.name()).collect();
    assert_eq!(names, CHAIN_MODEL_NAMES);
    let err = "thesis-10dof".parse::<ChainModel>().unwrap_err();
    assert!(err.to_string().contains("thesis-10dof") && err.to_string().contains("thesis-9dof"));
}
