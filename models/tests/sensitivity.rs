//! Every built-in model's exact sensitivities against central finite differences of the
//! public computations: natural frequencies, and apparent mass and transmissibility
//! (modulus and phase) at several frequencies, with respect to every parameter. The seated
//! models settle under gravity, so parameters that move their equilibrium are among them.

use humanvib::model_file::FileModel;
use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity, phase_degrees,
};
use humanvib::sensitivity::{Linearized, frequencies, response};
use humanvib::{Model, nalgebra::Complex};

fn close(a: f64, b: f64, floor: f64) -> bool {
    (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(floor)
}

/// Central differences of `f` in parameter `j`; `wrap` folds differences of angles into
/// (-180, 180].
fn fd(values: &[f64], j: usize, wrap: bool, f: &dyn Fn(&[f64]) -> Vec<f64>) -> Vec<f64> {
    let h = 1e-5 * values[j].abs().max(1e-6);
    let (mut up, mut down) = (values.to_vec(), values.to_vec());
    up[j] += h;
    down[j] -= h;
    f(&up)
        .iter()
        .zip(f(&down))
        .map(|(a, b)| {
            let mut d = a - b;
            if wrap {
                d = (d + 180.0).rem_euclid(360.0) - 180.0;
            }
            d / (2.0 * h)
        })
        .collect()
}

fn values(m: &FileModel) -> Vec<f64> {
    m.parameters().iter().map(|p| p.value).collect()
}

fn public(m: &FileModel, v: &[f64], q: &Quantity, at: &[f64]) -> Vec<Complex<f64>> {
    let system = DampedSystem::new(&m.linear_system_with(v).unwrap(), Damping::Model).unwrap();
    let support = &m.info().supports[0];
    let input = Input::Support(Excitation::new([support], Axis::Z));
    let grid = FrequencyGrid::from_frequencies(at.to_vec()).unwrap();
    let r = system.frequency_response(&input, q, &grid, Method::Direct);
    r.unwrap().values
}

fn check_model(name: &str) {
    let m = humanvib_models::file_model(name).unwrap();
    let v = values(&m);
    let all: Vec<usize> = (0..v.len()).collect();
    let lin = Linearized::new(&m, &v, &all).unwrap();
    let exact = frequencies(&lin).unwrap();
    let freqs = |p: &[f64]| {
        m.linear_system_with(p)
            .unwrap()
            .modes()
            .unwrap()
            .frequencies_hz()
    };
    for &j in &all {
        for (i, d) in fd(&v, j, false, &freqs).iter().enumerate() {
            let floor = exact.frequencies_hz[i] / v[j].abs();
            let got = exact.derivatives[(i, j)];
            assert!(
                close(got, *d, floor),
                "{name}: f{i} / {}: {got} vs {d}",
                lin.names[j]
            );
        }
    }
    let at = [1.0, 4.5, 11.0, 30.0];
    let mut quantities = vec![Quantity::ApparentMass];
    if let Some(o) = m.info().outputs.iter().find(|o| o.ends_with("_z")) {
        quantities.push(Quantity::Transmissibility { output: o.into() });
    }
    let excitation = Excitation::new([&m.info().supports[0]], Axis::Z);
    for q in &quantities {
        let r = response(&lin, &excitation, q, &at).unwrap();
        let (dm, dp) = (r.modulus_derivatives(), r.phase_derivatives_deg());
        let modulus = |p: &[f64]| public(&m, p, q, &at).iter().map(|z| z.norm()).collect();
        let phase = |p: &[f64]| {
            public(&m, p, q, &at)
                .into_iter()
                .map(phase_degrees)
                .collect()
        };
        for &j in &all {
            for (i, d) in fd(&v, j, false, &modulus).iter().enumerate() {
                let floor = r.values[i].norm() / v[j].abs();
                let got = dm[(i, j)];
                let what = format!("{name}: |{q:?}| at {} Hz / {}", at[i], lin.names[j]);
                assert!(close(got, *d, floor), "{what}: {got} vs {d}");
            }
            for (i, d) in fd(&v, j, true, &phase).iter().enumerate() {
                let got = dp[(i, j)];
                let what = format!("{name}: arg {q:?} at {} Hz / {}", at[i], lin.names[j]);
                assert!(close(got, *d, 1.0 / v[j].abs()), "{what}: {got} vs {d}");
            }
        }
    }
}

#[test]
fn every_builtin_models_sensitivities_equal_central_differences() {
    for name in humanvib_models::names() {
        check_model(name);
    }
}

/// The equilibrium the model settles to at `values`.
fn equilibrium(m: &FileModel, values: &[f64]) -> Vec<f64> {
    Linearized::new(m, values, &[]).unwrap().operating_point
}

/// dq*/dp, the equilibrium's motion with each parameter, against central differences of
/// the equilibrium itself (found again by Newton's method at p +- h), for every seated
/// model, which settles under gravity: lumped (linear) and with pendulum arms.
#[test]
fn the_seated_models_equilibrium_moves_with_their_parameters_as_differences_say() {
    for name in humanvib_models::names()
        .into_iter()
        .filter(|n| n.starts_with("seated-") || n.starts_with("thesis-"))
    {
        let m = humanvib_models::file_model(name).unwrap();
        assert!(m.info().settle, "{name} settles");
        let v = values(&m);
        let all: Vec<usize> = (0..v.len()).collect();
        let lin = Linearized::new(&m, &v, &all).unwrap();
        let mut moved = 0;
        for &j in &all {
            let h = 1e-4 * v[j].abs();
            let (mut up, mut down) = (v.clone(), v.clone());
            up[j] += h;
            down[j] -= h;
            let (a, b) = (equilibrium(&m, &up), equilibrium(&m, &down));
            let fd: Vec<f64> = a.iter().zip(&b).map(|(a, b)| (a - b) / (2.0 * h)).collect();
            let got = &lin.operating_point_derivatives[j];
            // Measured: within 1e-8 (the differences' h^2) of the largest entry. A
            // parameter the potential reads moves some coordinate by a sizeable fraction
            // of the sag; one it does not read moves none.
            let largest = fd.iter().fold(0.0f64, |a, d| a.max(d.abs()));
            moved += usize::from(largest * v[j].abs() > 1e-7);
            for (i, (g, d)) in got.iter().zip(&fd).enumerate() {
                assert!(
                    (g - d).abs() <= 1e-7 * largest + 1e-12 / v[j].abs(),
                    "{name}: d{}/d{}: {g:e} vs {d:e}",
                    m.info().coordinates[i],
                    lin.names[j]
                );
            }
        }
        assert!(moved > 0, "{name}: some parameter moves the equilibrium");
    }
}
