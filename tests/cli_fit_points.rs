//! `fit --report DIR` writes each data set's points beside the fit as CSV, and `fit --json`
//! gives the same per point: the fitted values are those `humanvib frf` computes for the
//! fitted model file at the data's frequencies, the measured ones the file's, and the
//! residuals measured minus fitted (docs/calibration.md).

mod common;

use std::fs;

use common::{humanvib_in, json, numbers, tutorial_dir, tutorial_fit};

/// The rows of a CSV without its header: each field a number, or `None` when empty.
fn rows(text: &str) -> Vec<Vec<Option<f64>>> {
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().ok()).collect())
        .collect()
}

/// `d` degrees folded into (-180, 180].
fn folded(d: f64) -> f64 {
    let r = d.rem_euclid(360.0);
    if r > 180.0 { r - 360.0 } else { r }
}

#[test]
fn the_fitted_points_are_the_fitted_models_frf_and_residuals_are_measured_minus_fitted() {
    let dir = tutorial_dir("fit-points");
    let o = humanvib_in(
        &dir,
        tutorial_fit(
            "m1,k1,c1",
            &["--out", "fitted.hvm", "--report", "r", "--json"],
        ),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let written = common::strings(&v["files_written"]);
    let csv_path = std::path::Path::new("r").join("seated-am-fit.csv");
    assert!(
        written.contains(&csv_path.display().to_string()),
        "{written:?}"
    );
    let text = fs::read_to_string(dir.join(&csv_path)).unwrap();
    assert_eq!(
        text.lines().next().unwrap(),
        "frequency_hz,measured_modulus_kg,fitted_modulus_kg,residual_modulus_kg,\
         measured_phase_deg,fitted_phase_deg,residual_phase_deg"
    );
    let table = rows(&text);
    // The measured values: the data file's rows (after its comments and header).
    let data = fs::read_to_string(dir.join("seated-am.csv")).unwrap();
    let measured: Vec<Vec<f64>> = data
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(table.len(), measured.len());
    // The fitted model evaluated on its own, at those frequencies.
    let at: Vec<String> = measured.iter().map(|m| m[0].to_string()).collect();
    let frf = json(&[
        "frf",
        dir.join("fitted.hvm").to_str().unwrap(),
        "--input",
        "seat",
        "--quantity",
        "apparent-mass",
        "--at",
        &at.join(","),
        "--json",
    ]);
    let (magnitude, phase) = (numbers(&frf["magnitude"]), numbers(&frf["phase_deg"]));
    let per_point = v["data"][0]["per_point"].as_array().expect("per_point");
    assert_eq!(per_point.len(), table.len());
    for (i, row) in table.iter().enumerate() {
        let [f, m, fitted, residual, mp, fp, rp] = row[..] else {
            panic!("row {i}: {row:?}")
        };
        let (f, m, fitted, residual) = (f.unwrap(), m.unwrap(), fitted.unwrap(), residual.unwrap());
        let (mp, fp, rp) = (mp.unwrap(), fp.unwrap(), rp.unwrap());
        assert_eq!((f, m, mp), (measured[i][0], measured[i][1], measured[i][2]));
        assert!(
            (fitted - magnitude[i]).abs() <= 1e-9 * magnitude[i],
            "{f} Hz: fitted {fitted} kg, frf {}",
            magnitude[i]
        );
        assert!(
            folded(fp - phase[i]).abs() < 1e-7,
            "{f} Hz: {fp} vs {}",
            phase[i]
        );
        // Not weighted: measured - fitted in kg, the phase's folded into (-180, 180].
        assert!((residual - (m - magnitude[i])).abs() <= 1e-9 * m, "{f} Hz");
        assert!((rp - folded(mp - phase[i])).abs() < 1e-7, "{f} Hz: {rp}");
        assert!(rp > -180.0 && rp <= 180.0);
        // The JSON has the same numbers (to serde_json's parsing, which may be off by an
        // ulp).
        let p = &per_point[i];
        let n = |k: &str| p[k].as_f64().unwrap_or_else(|| panic!("{k} in {p}"));
        let keys = [
            "frequency_hz",
            "measured_modulus",
            "fitted_modulus",
            "modulus_residual",
            "measured_phase_deg",
            "fitted_phase_deg",
            "phase_residual_deg",
        ];
        for (k, csv) in keys.iter().zip([f, m, fitted, residual, mp, fp, rp]) {
            assert!(
                (n(k) - csv).abs() <= 1e-15 * csv.abs(),
                "{k}: {} vs {csv}",
                n(k)
            );
        }
    }
    // The page's table in engineering units with 4 significant figures: the starting
    // values as the model file writes them, the fitted ones the JSON's (SI) rounded.
    let page = fs::read_to_string(dir.join("r/fit.html")).unwrap();
    let row = |name: &str| -> Vec<String> {
        let start = page
            .find(&format!("<tr><td>{name}</td>"))
            .unwrap_or_else(|| panic!("no row {name}"));
        let row = &page[start..start + page[start..].find("</tr>").unwrap()];
        row.split("<td>")
            .skip(1)
            .map(|c| c.split("</td>").next().unwrap().to_string())
            .collect()
    };
    assert_eq!(row("m1")[1], "30.00 kg");
    assert_eq!(row("k1")[1], "30.00 kN/m");
    assert_eq!(row("c1")[1], "0.8000 kN*s/m");
    let k1 = v["params"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "k1")
        .unwrap()["value"]
        .as_f64()
        .unwrap();
    let shown = row("k1")[2].clone();
    let number: f64 = shown
        .strip_suffix(" kN/m")
        .unwrap_or_else(|| panic!("{shown}"))
        .parse()
        .unwrap();
    assert_eq!(shown.len(), "39.70 kN/m".len(), "4 figures: {shown}");
    assert!((number * 1e3 - k1).abs() <= 0.005e3, "{shown} for {k1} N/m");
    // The r.m.s. the fit prints is the residuals' r.m.s.
    let rms =
        (table.iter().map(|r| r[3].unwrap().powi(2)).sum::<f64>() / table.len() as f64).sqrt();
    let printed = v["data"][0]["modulus_rms"].as_f64().unwrap();
    assert!((rms / printed - 1.0).abs() < 1e-9, "{rms} vs {printed}");
    fs::remove_dir_all(&dir).unwrap();
}

/// Without phases the phase fields are empty (CSV) and null (JSON); two data files of the
/// same name get `-fit.csv` and `-fit-2.csv`.
#[test]
fn points_without_phase_leave_the_phase_empty_and_names_stay_apart() {
    let dir = tutorial_dir("fit-points-plain");
    fs::create_dir_all(dir.join("b")).unwrap();
    let data = fs::read_to_string(dir.join("seated-am.csv")).unwrap();
    let plain: String = data
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            format!("{},{}\n", f[0], f[1])
        })
        .collect();
    fs::write(dir.join("b/seated-am.csv"), plain).unwrap();
    let o = humanvib_in(
        &dir,
        [
            "fit",
            "seated-2dof.hvm",
            "--data",
            "seated-am.csv",
            "--data",
            "b/seated-am.csv",
            "--input",
            "seat",
            "--free",
            "k1",
            "--report",
            "r",
            "--json",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let second = fs::read_to_string(dir.join("r/seated-am-fit-2.csv")).unwrap();
    assert!(dir.join("r/seated-am-fit.csv").is_file());
    let row = second.lines().nth(1).unwrap();
    let fields: Vec<&str> = row.split(',').collect();
    assert_eq!(fields.len(), 7, "{row}");
    assert_eq!((fields[4], fields[6]), ("", ""), "{row}");
    assert!(fields[5].parse::<f64>().is_ok(), "the fitted phase: {row}");
    let p = &v["data"][1]["per_point"][0];
    assert!(
        p["measured_phase_deg"].is_null() && p["phase_residual_deg"].is_null(),
        "{p}"
    );
    fs::remove_dir_all(&dir).unwrap();
}
