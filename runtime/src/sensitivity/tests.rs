//! The exact derivatives against central finite differences of the public computations
//! (`linear_system_with`, `modes`, `frequency_response`), on models whose equilibrium moves
//! with the parameters.

use super::*;
use crate::model_file;
use crate::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
};

/// A mass hanging on a spring under gravity beside a pendulum with a torsional spring:
/// the spring's stretch at rest, so the operating point, depends on m1, k1, l and g; the
/// pendulum's angle is balanced by its torsional spring with an offset.
pub(crate) const HANGING: &str = r#"
pub model Hanging {
    parameters { m1 = 12 kg; k1 = 9 kN/m; c1 = 150 N*s/m; m2 = 3 kg; l = 0.4 m;
                 kt = 400 N*m/rad; ct = 2 N*m*s/rad; k2 = 5 kN/m; c2 = 40 N*s/m; }
    gravity 9.81 m/s^2 along -z;
    coordinates { z, a: angle }
    supports { seat }
    bodies {
        body: point(m1) at (0 m, z);
        bob: point(m2) at (l * sin(a), z + 0.3 m + l * cos(a));
    }
    springs { k1: body.z - seat.z; k2: bob.x - seat.x; kt: a - 0.05 rad; }
    dampers { c1: body.z - seat.z; c2: bob.x - seat.x; ct: a; }
    outputs { body_z: body.z; bob_x: bob.x; }
}
"#;

pub(crate) fn model(text: &str) -> FileModel {
    model_file::from_str(text, "m.hvm").unwrap().remove(0)
}

/// The relative difference, against the larger of the two and a floor.
fn close(a: f64, b: f64, floor: f64) -> bool {
    (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(floor)
}

fn fd<F: Fn(&[f64]) -> Vec<f64>>(values: &[f64], j: usize, f: F) -> Vec<f64> {
    let h = 1e-5 * values[j].abs().max(1e-8);
    let (mut up, mut down) = (values.to_vec(), values.to_vec());
    up[j] += h;
    down[j] -= h;
    f(&up)
        .iter()
        .zip(f(&down))
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect()
}

#[test]
fn the_operating_point_moves_with_the_parameters() {
    let m = model(HANGING);
    let values: Vec<f64> = m.parameters().iter().map(|p| p.value).collect();
    let all: Vec<usize> = (0..values.len()).collect();
    let lin = Linearized::new(&m, &values, &all).unwrap();
    // The hung mass sits at -(m1 + m2) g / k1 below the seat: dz/dk1 = (m1 + m2) g / k1^2.
    let expected = (12.0 + 3.0) * 9.81 / 9000f64.powi(2);
    let dz = lin.operating_point_derivatives[1][0];
    assert!(close(dz, expected, 0.0), "{dz} vs {expected}");
    assert!(
        lin.operating_point_derivatives[4][1] != 0.0,
        "the angle moves with l"
    );
}

#[test]
fn frequencies_and_shapes_match_central_differences() {
    let m = model(HANGING);
    let values: Vec<f64> = m.parameters().iter().map(|p| p.value).collect();
    let all: Vec<usize> = (0..values.len()).collect();
    let exact = frequencies(&Linearized::new(&m, &values, &all).unwrap()).unwrap();
    let freqs = |v: &[f64]| {
        m.linear_system_with(v)
            .unwrap()
            .modes()
            .unwrap()
            .frequencies_hz()
    };
    for j in all {
        let numeric = fd(&values, j, freqs);
        for (i, d) in numeric.iter().enumerate() {
            let scale = exact.frequencies_hz[i] / values[j];
            assert!(
                close(exact.derivatives[(i, j)], *d, scale),
                "f{i} / p{j}: {} vs {d}",
                exact.derivatives[(i, j)]
            );
        }
        let shape = |v: &[f64]| {
            let modes = m.linear_system_with(v).unwrap().modes().unwrap();
            modes
                .modes
                .iter()
                .flat_map(|m| m.shape.iter().copied().collect::<Vec<_>>())
                .collect()
        };
        let numeric = fd(&values, j, shape);
        let ds = &exact.shape_derivatives[j];
        let scale = exact.shapes.abs().max() / values[j];
        for (k, d) in numeric.iter().enumerate() {
            let (mode, entry) = (k / ds.nrows(), k % ds.nrows());
            assert!(
                close(ds[(entry, mode)], *d, scale),
                "shape {mode}[{entry}] / p{j}"
            );
        }
    }
}

fn public_response(
    m: &FileModel,
    v: &[f64],
    q: &Quantity,
    f: &[f64],
) -> Vec<nalgebra::Complex<f64>> {
    let system = DampedSystem::new(&m.linear_system_with(v).unwrap(), Damping::Model).unwrap();
    let input = Input::Support(Excitation::new(["seat"], Axis::Z));
    let grid = FrequencyGrid::from_frequencies(f.to_vec()).unwrap();
    system
        .frequency_response(&input, q, &grid, Method::Direct)
        .unwrap()
        .values
}

#[test]
fn responses_match_central_differences_in_modulus_and_phase() {
    let m = model(HANGING);
    let values: Vec<f64> = m.parameters().iter().map(|p| p.value).collect();
    let all: Vec<usize> = (0..values.len()).collect();
    let lin = Linearized::new(&m, &values, &all).unwrap();
    let at = [0.7, 3.0, 4.4, 9.0, 25.0];
    let excitation = Excitation::new(["seat"], Axis::Z);
    for q in [
        Quantity::ApparentMass,
        Quantity::Impedance,
        Quantity::Transmissibility {
            output: "body_z".into(),
        },
        Quantity::Transmissibility {
            output: "bob_x".into(),
        },
    ] {
        let exact = response(&lin, &excitation, &q, &at).unwrap();
        let public = public_response(&m, &values, &q, &at);
        for (a, b) in exact.values.iter().zip(&public) {
            assert!((a - b).norm() <= 1e-10 * b.norm(), "{q:?}: {a} vs {b}");
        }
        let (dm, dphase) = (exact.modulus_derivatives(), exact.phase_derivatives_deg());
        for &j in &all {
            let modulus = |v: &[f64]| {
                public_response(&m, v, &q, &at)
                    .iter()
                    .map(|z| z.norm())
                    .collect()
            };
            let phase = |v: &[f64]| {
                public_response(&m, v, &q, &at)
                    .iter()
                    .map(|&z| crate::response::phase_degrees(z))
                    .collect()
            };
            for (i, d) in fd(&values, j, modulus).iter().enumerate() {
                let scale = exact.values[i].norm() / values[j];
                assert!(
                    close(dm[(i, j)], *d, scale),
                    "{q:?} |v| at {} Hz / p{j}: {} vs {d}",
                    at[i],
                    dm[(i, j)]
                );
            }
            for (i, d) in fd(&values, j, phase).iter().enumerate() {
                assert!(
                    close(dphase[(i, j)], *d, 1.0 / values[j]),
                    "{q:?} phase at {} Hz / p{j}: {} vs {d}",
                    at[i],
                    dphase[(i, j)]
                );
            }
        }
    }
}

/// `m + h d`, every matrix.
fn shifted(m: &Matrices, d: &Matrices, h: f64) -> Matrices {
    let s = |a: &nalgebra::DMatrix<f64>, b: &nalgebra::DMatrix<f64>| a + b * h;
    Matrices {
        mass: s(&m.mass, &d.mass),
        stiffness: s(&m.stiffness, &d.stiffness),
        damping: s(&m.damping, &d.damping),
        support_mass: s(&m.support_mass, &d.support_mass),
        support_stiffness: s(&m.support_stiffness, &d.support_stiffness),
        support_damping: s(&m.support_damping, &d.support_damping),
        support_mass_uu: s(&m.support_mass_uu, &d.support_mass_uu),
        support_stiffness_uu: s(&m.support_stiffness_uu, &d.support_stiffness_uu),
        support_damping_uu: s(&m.support_damping_uu, &d.support_damping_uu),
        output_coordinates: s(&m.output_coordinates, &d.output_coordinates),
        output_supports: s(&m.output_supports, &d.output_supports),
    }
}

/// The response's derivative is the derivative of the response of the matrices
/// `M + p dM` (and so on) at p = 0, also when Z is not symmetric (a hand-made system),
/// where the adjoint needs Z's transpose factored on its own.
#[test]
fn a_hand_made_unsymmetric_system_differentiates_too() {
    let m = model(HANGING);
    let values: Vec<f64> = m.parameters().iter().map(|p| p.value).collect();
    let mut lin = Linearized::new(&m, &values, &[1, 2, 7]).unwrap();
    lin.system.matrices.stiffness[(0, 1)] += 900.0;
    lin.system.matrices.damping[(1, 0)] -= 7.0;
    lin.derivatives[0].stiffness[(1, 0)] = 0.4;
    lin.derivatives[2].mass[(0, 1)] = 0.01;
    lin.derivatives[1].support_stiffness[(1, 0)] = 0.2;
    lin.derivatives[2].output_coordinates[(1, 0)] = 0.03;
    let excitation = Excitation::new(["seat"], Axis::Z);
    let at = [0.9, 4.0, 11.0];
    for q in [
        Quantity::ApparentMass,
        Quantity::Transmissibility {
            output: "bob_x".into(),
        },
    ] {
        let exact = response(&lin, &excitation, &q, &at).unwrap();
        for j in 0..3 {
            let value = |h: f64| {
                let mut p = lin.clone();
                p.system.matrices = shifted(&lin.system.matrices, &lin.derivatives[j], h);
                p.derivatives.clear();
                response(&p, &excitation, &q, &at).unwrap().values
            };
            let h = 1e-4;
            let (up, down) = (value(h), value(-h));
            for i in 0..at.len() {
                let numeric = (up[i] - down[i]) / (2.0 * h);
                let d = exact.derivatives[(i, j)];
                assert!(
                    (d - numeric).norm() <= 1e-6 * numeric.norm().max(1e-9),
                    "{q:?} at {} Hz / direction {j}: {d} vs {numeric}",
                    at[i]
                );
            }
        }
    }
}

/// The sensitivity code's derivatives (first-order duals on the graph of second
/// derivatives) equal the nested dual numbers' (second-order over the state, first-order
/// in the parameters), for every parameter of every model file the project ships and of
/// the test models, with the coordinates moving too.
#[test]
fn the_sensitivity_code_agrees_with_the_nested_dual_numbers() {
    use crate::Model;
    let mut texts = vec![
        ("hanging", HANGING.to_string()),
        (
            "two-mass",
            include_str!("../../tests/data/two-mass.hvm").to_string(),
        ),
    ];
    for f in ["thesis-seated", "standing-15seg", "fairley-griffin-1989"] {
        let path = format!("{}/../examples/models/{f}.hvm", env!("CARGO_MANIFEST_DIR"));
        texts.push((f, std::fs::read_to_string(path).unwrap()));
    }
    let mut compared = 0;
    for (file, text) in &texts {
        for m in model_file::from_str(text, "m.hvm").unwrap() {
            let values: Vec<f64> = m.parameters().iter().map(|p| p.value).collect();
            let (_, q0) = m.linear_system_at(&values).unwrap();
            let info = m.info();
            let sizes = (info.dof(), info.support_vars());
            let e = m.energies().with_params(values.clone());
            let code = e
                .code()
                .unwrap_or_else(|| panic!("{file}: {} has no code", info.name));
            // The linear system from the code's values, settled and checked the same way.
            let (coded, q_coded) = code::system(&e, code, m.shared_info()).unwrap();
            let (system, _) = m.linear_system_at(&values).unwrap();
            for (x, y) in q_coded.iter().zip(&q0) {
                assert!(
                    (x - y).abs() <= 1e-9 * y.abs().max(1e-6),
                    "{file}: q0 {x} vs {y}"
                );
            }
            let same = |x: &nalgebra::DMatrix<f64>, y: &nalgebra::DMatrix<f64>| {
                (x - y).abs().max() <= 1e-10 * y.abs().max().max(1e-9)
            };
            let (a, b) = (&coded.matrices, &system.matrices);
            assert!(
                same(&a.mass, &b.mass)
                    && same(&a.stiffness, &b.stiffness)
                    && same(&a.damping, &b.damping)
                    && same(&a.support_mass, &b.support_mass)
                    && same(&a.support_stiffness, &b.support_stiffness)
                    && same(&a.support_damping, &b.support_damping)
                    && same(&a.support_mass_uu, &b.support_mass_uu)
                    && same(&a.support_stiffness_uu, &b.support_stiffness_uu)
                    && same(&a.support_damping_uu, &b.support_damping_uu)
                    && same(&a.output_coordinates, &b.output_coordinates)
                    && same(&a.output_supports, &b.output_supports),
                "{file}: {}'s system from the code differs",
                info.name
            );
            let all: Vec<usize> = (0..values.len()).collect();
            for chunk in all.chunks(matrices::CHUNK) {
                // Some motion of the coordinates along every direction.
                let dq: Vec<DVector<f64>> = (0..chunk.len())
                    .map(|k| DVector::from_fn(sizes.0, |i, _| 0.01 * (1.0 + i as f64 + k as f64)))
                    .collect();
                for potential_only in [true, false] {
                    let form = if potential_only {
                        matrices::Form::Potential
                    } else {
                        matrices::Form::Matrices
                    };
                    let a = code::directional(&e, code, chunk, sizes, &q0, &dq, form);
                    let b = matrices::nested(&e, chunk, sizes, &q0, &dq, potential_only);
                    let same =
                        |x: &nalgebra::DMatrix<f64>, y: &nalgebra::DMatrix<f64>, what: &str| {
                            let scale = y.abs().max().max(1e-9);
                            assert!(
                                (x - y).abs().max() <= 1e-9 * scale,
                                "{file}: {} {what} along {chunk:?}:\n{x}\nvs\n{y}",
                                info.name
                            );
                        };
                    same(&a.stiffness, &b.stiffness, "K");
                    for (x, y) in a.force.iter().zip(&b.force) {
                        let (x, y) = (
                            nalgebra::DMatrix::from_column_slice(x.len(), 1, x.as_slice()),
                            nalgebra::DMatrix::from_column_slice(y.len(), 1, y.as_slice()),
                        );
                        same(&x, &y, "d(dV/dq)");
                    }
                    if potential_only {
                        continue;
                    }
                    assert_eq!(a.matrices.len(), b.matrices.len());
                    for (x, y) in a.matrices.iter().zip(&b.matrices) {
                        same(&x.mass, &y.mass, "dM");
                        same(&x.stiffness, &y.stiffness, "dK");
                        same(&x.damping, &y.damping, "dC");
                        same(&x.support_mass, &y.support_mass, "dMu");
                        same(&x.support_stiffness, &y.support_stiffness, "dKu");
                        same(&x.support_damping, &y.support_damping, "dCu");
                        same(&x.support_mass_uu, &y.support_mass_uu, "dMuu");
                        same(&x.support_stiffness_uu, &y.support_stiffness_uu, "dKuu");
                        same(&x.support_damping_uu, &y.support_damping_uu, "dCuu");
                        same(&x.output_coordinates, &y.output_coordinates, "dYq");
                        same(&x.output_supports, &y.output_supports, "dYu");
                        compared += 1;
                    }
                }
            }
        }
    }
    assert!(compared > 50, "{compared} directions compared");
}

/// Where the model cannot be linearized, the code's system fails as the dual numbers' does,
/// with the same diagnostics: an inverted pendulum whose torsional spring is weaker than
/// gravity's pull (`kt < m g l`) is unstable at its equilibrium.
#[test]
fn the_code_system_fails_where_the_model_does() {
    let m = model(
        "pub model Inverted { parameters { m = 2 kg; l = 0.5 m; kt = 50 N*m/rad; }
            gravity 9.81 m/s^2 along -z; coordinates { a: angle } supports { seat }
            bodies { bob: point(m) at (l * sin(a), l * cos(a)); } springs { kt: a; } }",
    );
    let weak = [2.0, 0.5, 5.0];
    let e = m.energies().with_params(weak.to_vec());
    let coded = code::system(&e, e.code().unwrap(), m.shared_info()).unwrap_err();
    let dual = m.linear_system_at(&weak).unwrap_err();
    assert_eq!(coded.to_string(), dual.to_string());
    assert!(dual.to_string().contains("unstable"), "{dual}");
    // And stable above m g l = 9.81 N*m/rad.
    let stiff = e.with_params(vec![2.0, 0.5, 12.0]);
    assert!(code::system(&stiff, stiff.code().unwrap(), m.shared_info()).is_ok());
}

/// A chain of 40 links hanging from a pivot, torsional springs at its pins: past the
/// sensitivity code's budget.
fn long_chain() -> String {
    let n = 40;
    let params: String = (1..=n)
        .map(|i| format!("m{i} = 1.5 kg; k{i} = 40 N*m/rad; "))
        .collect();
    let coords: Vec<String> = (1..=n).map(|i| format!("th{i}: angle")).collect();
    let bodies: String = (1..=n)
        .map(|i| format!("link{i}: rigid(m{i}, m{i} * l^2 / 12); "))
        .collect();
    let joints: String = (1..=n)
        .map(|i| match i {
            1 => "j1: pin(th1) from pivot to link1, centre (0 m, -l / 2); ".to_string(),
            _ => format!(
                "j{i}: pin(th{i}) from link{} at (0 m, -l) to link{i}, centre (0 m, -l / 2); ",
                i - 1
            ),
        })
        .collect();
    let springs: String = (1..=n).map(|i| format!("k{i}: th{i}; ")).collect();
    format!(
        "pub model Chain {{ parameters {{ l = 0.5 m; {params} }} gravity 9.81 m/s^2 along -z;
         coordinates {{ {} }} supports {{ pivot }} bodies {{ {bodies} }} joints {{ {joints} }}
         springs {{ {springs} }} }}",
        coords.join(", ")
    )
}

/// A model past the sensitivity code's budget gets its sensitivities from the nested dual
/// numbers and `linear_system_at`: its frequencies' derivatives still equal central
/// differences.
#[test]
fn a_model_past_the_codes_budget_differentiates_by_the_nested_duals() {
    let m = model(&long_chain());
    let values: Vec<f64> = m.parameters().iter().map(|p| p.value).collect();
    assert!(
        m.energies().code().is_none(),
        "the chain should be past the budget"
    );
    let params = [0, 1, 2];
    let exact = frequencies(&Linearized::new(&m, &values, &params).unwrap()).unwrap();
    let freqs = |v: &[f64]| {
        let f = m
            .linear_system_with(v)
            .unwrap()
            .modes()
            .unwrap()
            .frequencies_hz();
        f[..3].to_vec()
    };
    for (c, &j) in params.iter().enumerate() {
        for (i, d) in fd(&values, j, freqs).iter().enumerate() {
            let scale = exact.frequencies_hz[i] / values[j];
            assert!(
                close(exact.derivatives[(i, c)], *d, scale),
                "f{i} / p{j}: {} vs {d}",
                exact.derivatives[(i, c)]
            );
        }
    }
}

/// A fit's form of the derivatives (the code's entries, no matrices per parameter) gives
/// the response derivatives that the matrices give, on every model with code: lumped
/// (one pass) and not, apparent mass and every output's transmissibility, each support
/// and all together.
/// To rounding: the terms are summed in another order, and at low frequencies they cancel
/// to a few 1e-9 of the largest derivative over the frequencies (or of `|v| / p` where a
/// parameter barely acts).
#[test]
fn a_fits_entries_give_the_matrices_response_derivatives() {
    use crate::Model;
    // A spring and a damper on two supports at once: cross terms between them.
    let between = "pub model Between { parameters { m = 10 kg; k = 1 kN/m; c = 20 N*s/m; \
        ks = 3 kN/m; cs = 30 N*s/m; r = 40 %; } coordinates { z } supports { floor, seat } \
        bodies { body: point(m) at (0 m, z); } \
        springs { k: body.z - floor.z; ks: body.z - 0.5 * seat.z - 0.5 * floor.z; } \
        dampers { c: body.z - seat.z; cs: body.z - 0.3 * seat.z - 0.7 * floor.z; } \
        outputs { body_z: body.z; lever: body.z - r * seat.z; } }";
    let mut texts = vec![
        HANGING.to_string(),
        include_str!("../../tests/data/two-mass.hvm").to_string(),
        between.to_string(),
    ];
    for f in ["thesis-seated", "fairley-griffin-1989"] {
        let path = format!("{}/../examples/models/{f}.hvm", env!("CARGO_MANIFEST_DIR"));
        texts.push(std::fs::read_to_string(path).unwrap());
    }
    let at = [0.7, 3.0, 9.0, 25.0];
    let mut compared = 0;
    for text in &texts {
        for m in model_file::from_str(text, "m.hvm").unwrap() {
            let values: Vec<f64> = m.parameters().iter().map(|p| p.value).collect();
            if m.energies().with_params(values.clone()).code().is_none() {
                continue;
            }
            let all: Vec<usize> = (0..values.len()).collect();
            let dense = Linearized::new(&m, &values, &all).unwrap();
            let coded = Linearized::for_fit(&m, &values, &all).unwrap();
            assert!(coded.derivatives.is_empty() && coded.entries.is_some());
            // The equilibrium's motion is the same too, over every chunk of parameters.
            assert_eq!(
                coded.operating_point_derivatives,
                dense.operating_point_derivatives
            );
            let info = m.info();
            let mut quantities = vec![Quantity::ApparentMass];
            quantities.extend(
                info.outputs
                    .iter()
                    .map(|o| Quantity::Transmissibility { output: o.into() }),
            );
            // Each support alone, and all together (the supports' cross terms).
            let mut inputs: Vec<Excitation> = (info.supports.iter())
                .map(|s| Excitation::new([s], Axis::Z))
                .collect();
            if info.supports.len() > 1 {
                inputs.push(Excitation::new(info.supports.iter(), Axis::Z));
            }
            for input in &inputs {
                let support = &input.supports;
                for q in &quantities {
                    let Ok(a) = response(&dense, input, q, &at) else {
                        continue;
                    };
                    let b = response(&coded, input, q, &at).unwrap();
                    assert_eq!(a.values, b.values);
                    for j in 0..all.len() {
                        // The column's largest, or a relative sensitivity (p/|v|) dv/dp
                        // of one where the parameter barely acts.
                        let floor = a.values.iter().map(|v| v.norm()).fold(0.0, f64::max)
                            / if values[j] != 0.0 {
                                values[j].abs()
                            } else {
                                1.0
                            };
                        let scale = (0..at.len())
                            .map(|i| a.derivatives[(i, j)].norm())
                            .fold(floor, f64::max);
                        for i in 0..at.len() {
                            let (x, y) = (a.derivatives[(i, j)], b.derivatives[(i, j)]);
                            assert!(
                                (x - y).norm() <= 1e-10 * scale,
                                "{} {q:?} from {support:?} at {} Hz / {}: {x} vs {y}",
                                info.name,
                                at[i],
                                m.parameters()[j].name
                            );
                        }
                    }
                    compared += 1;
                }
            }
        }
    }
    assert!(compared > 20, "{compared}");
}
