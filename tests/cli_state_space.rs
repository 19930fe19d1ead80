//! `humanvib matrices NAME --state-space`: A, B, C, D against a hand-derived two-mass chain,
//! in every format (JSON, the tidy CSV, the MATLAB script run in Octave, NumPy files).

mod common;
use common::{
    assert_rows, humanvib, json, matrix, octave_or_skip, ok, read_npy, strings, words, words_with,
};

use std::path::PathBuf;

/// A base, k1 and c1 to m1, k2 and c2 to m2 (vertical), its output the top mass.
const CHAIN: &str = "\
pub model Chain {
    parameters { m1 = 8 kg; m2 = 3 kg; k1 = 60 kN/m; k2 = 20 kN/m; c1 = 300 N*s/m; c2 = 80 N*s/m; }
    coordinates { z1, z2 }
    supports { base }
    bodies { b1: point(m1) at (0 m, z1); b2: point(m2) at (0 m, z2); }
    springs { k1: b1.z - base.z; k2: b2.z - b1.z; }
    dampers { c1: b1.z - base.z; c2: b2.z - b1.z; }
    outputs { top: b2.z; }
}
";
const M1: f64 = 8.0;
const M2: f64 = 3.0;
const K1: f64 = 60e3;
const K2: f64 = 20e3;
const C1: f64 = 300.0;
const C2: f64 = 80.0;

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("humanvib-ss-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// The chain's model file in `dir`.
fn chain_file(dir: &std::path::Path) -> String {
    let path = dir.join("chain.hvm");
    std::fs::write(&path, CHAIN).expect("write");
    path.to_str().unwrap().to_string()
}

/// By hand, x = [z1, z2, z1', z2', u, u'] and w = a (the base's acceleration): from
/// m1 z1'' = -k1 (z1 - u) - c1 (z1' - u') + k2 (z2 - z1) + c2 (z2' - z1') and
/// m2 z2'' = -k2 (z2 - z1) - c2 (z2' - z1'), with u' = v, v' = a. The output is z2'', the
/// second acceleration row, with no feedthrough (m2 does not touch the base).
fn expected() -> [Vec<Vec<f64>>; 4] {
    let a = vec![
        vec![0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        vec![
            -(K1 + K2) / M1,
            K2 / M1,
            -(C1 + C2) / M1,
            C2 / M1,
            K1 / M1,
            C1 / M1,
        ],
        vec![K2 / M2, -K2 / M2, C2 / M2, -C2 / M2, 0.0, 0.0],
        vec![0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        vec![0.0; 6],
    ];
    let b = vec![
        vec![0.0],
        vec![0.0],
        vec![0.0],
        vec![0.0],
        vec![0.0],
        vec![1.0],
    ];
    let c = vec![a[3].clone()];
    let d = vec![vec![0.0]];
    [a, b, c, d]
}

fn assert_close(found: &[Vec<f64>], expected: &[Vec<f64>], what: &str) {
    assert_rows(found, expected, what, |x, y| {
        (x - y).abs() <= 1e-12 * y.abs().max(1.0)
    });
}

#[test]
fn state_space_json_is_the_hand_derived_chain() {
    let dir = temp_dir("json");
    let file = chain_file(&dir);
    let v = json(&["matrices", &file, "--state-space", "--input", "base"]);
    assert_eq!(
        strings(&v["states"]),
        ["z1", "z2", "z1'", "z2'", "u[base.z]", "u'[base.z]"]
    );
    assert_eq!(strings(&v["inputs"]), ["a[base.z]"]);
    assert_eq!(strings(&v["outputs"]), ["acc[top]"]);
    assert_eq!(
        strings(&v["state_units"]),
        ["m", "m", "m/s", "m/s", "m", "m/s"]
    );
    assert_eq!(strings(&v["output_units"]), ["m/s^2"]);
    for (key, e) in ["a", "b", "c", "d"].iter().zip(expected()) {
        assert_close(&matrix(&v[*key]), &e, key);
    }
    // Two inputs: seat and floor of the 9-DOF model, one column each.
    let v = json(&words(
        "matrices thesis-9dof --state-space --input seat,floor --output head_z",
    ));
    assert_eq!(strings(&v["inputs"]), ["a[seat.z]", "a[floor.z]"]);
    assert_eq!(matrix(&v["b"])[0].len(), 2);
    assert_eq!(matrix(&v["a"]).len(), 2 * 9 + 2 * 2);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn state_space_csv_matlab_and_npy_hold_the_same_matrices() {
    let dir = temp_dir("formats");
    let file = chain_file(&dir);
    let base = words_with("matrices {} --state-space --input base", &[file.as_str()]);
    let [a, b, c, d] = expected();
    // CSV: the tidy table, A's entry (z1', z1) = -(k1 + k2)/m1 in 1/s^2.
    let text = ok(&[&base[..], &["--format", "csv"]].concat());
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("matrix,row,column,value,unit"));
    let entries: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(entries.len(), 36 + 6 + 6 + 1);
    let find = |m: &str, r: &str, col: &str| {
        entries
            .iter()
            .find(|e| e[0] == m && e[1] == r && e[2] == col)
            .unwrap_or_else(|| panic!("{m} {r} {col}"))
            .clone()
    };
    let value = |e: &[&str]| vec![vec![e[3].parse::<f64>().unwrap()]];
    let e = find("A", "z1'", "z1");
    assert_close(&value(&e), &[vec![a[2][0]]], "A[z1', z1]");
    assert_eq!(e[4], "1/s^2");
    assert_eq!(find("A", "z1'", "z1'")[4], "1/s");
    assert_eq!(find("B", "u'[base.z]", "a[base.z]")[4], "1");
    assert_eq!(
        find("C", "acc[top]", "z2")[3].parse::<f64>().unwrap(),
        c[0][1]
    );
    assert_eq!(find("D", "acc[top]", "a[base.z]")[4], "1");
    // NumPy: a.npy ... d.npy and the names.
    let npy = dir.join("npy");
    ok(&[
        &base[..],
        &["--format", "npy", "--out", npy.to_str().unwrap()],
    ]
    .concat());
    for (name, want) in ["a", "b", "c", "d"].iter().zip([&a, &b, &c, &d]) {
        let (rows, columns, values) = read_npy(&npy.join(format!("{name}.npy")));
        assert_eq!((rows, columns), (want.len(), want[0].len()), "{name}.npy");
        let found: Vec<Vec<f64>> = values.chunks(columns).map(<[f64]>::to_vec).collect();
        assert_close(&found, want, &format!("{name}.npy"));
    }
    let names = |file: &str| -> Vec<String> {
        let text = std::fs::read_to_string(npy.join(file)).expect(file);
        text.lines().map(String::from).collect()
    };
    assert_eq!(
        names("states.txt"),
        ["z1", "z2", "z1'", "z2'", "u[base.z]", "u'[base.z]"]
    );
    assert_eq!(names("inputs.txt"), ["a[base.z]"]);
    assert_eq!(names("outputs.txt"), ["acc[top]"]);
    // MATLAB: run in Octave, which prints the matrices back at full precision.
    let script = dir.join("chain_ss.m");
    ok(&[
        &base[..],
        &["--format", "matlab", "--out", script.to_str().unwrap()],
    ]
    .concat());
    let Some(octave) = octave_or_skip("the state-space MATLAB script") else {
        return;
    };
    let eval = format!(
        "run('{}'); printf('%.17g\\n', A'(:), B'(:), C'(:), D'(:));",
        script.display()
    );
    let out = octave
        .command()
        .args(["--quiet", "--no-init-file", "--eval", &eval])
        .output()
        .expect("octave runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed: Vec<f64> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.trim().parse().ok())
        .collect();
    let flat: Vec<f64> = [a, b, c, d].iter().flatten().flatten().copied().collect();
    assert_close(&[printed], &[flat], "Octave's A, B, C, D");
    std::fs::remove_dir_all(&dir).ok();
}

/// --state-space needs --input; --input without --state-space is a usage error; an unknown
/// support or output is named with the model's.
#[test]
fn state_space_errors_exit_2() {
    for (args, needle) in [
        (&["matrices", "thesis-9dof", "--state-space"][..], "--input"),
        (
            &["matrices", "thesis-9dof", "--input", "seat"],
            "--state-space",
        ),
        (
            &words("matrices thesis-9dof --state-space --input armrest"),
            "seat",
        ),
        (
            &words("matrices thesis-9dof --state-space --input seat --output nose"),
            "head_z",
        ),
    ] {
        let o = humanvib(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}
