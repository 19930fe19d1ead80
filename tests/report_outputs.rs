//! `humanvib report --measured FILE.csv:OUTPUT`: a measured transmissibility goes on the plot
//! of the output it names (without a name, on the model's vertical output's), an output no
//! model has is refused naming those they have; and a model file's page says nothing of
//! the thesis.

mod common;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A fresh, empty directory for one test.
fn scratch(name: &str) -> PathBuf {
    common::scratch(&format!("report-outputs-{name}"))
}

/// Runs the binary with `args` in `dir`.
fn humanvib(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}

/// `report ARGS --out out` in `dir`; it must succeed. The page's text.
fn report(dir: &Path, args: &[&str]) -> String {
    let mut all = vec!["report"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", "out"]);
    let o = humanvib(dir, &all);
    assert!(
        o.status.success(),
        "{all:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    fs::read_to_string(dir.join("out/index.html")).unwrap()
}

/// The transmissibility figures of the page: (the output in the plot's title, the number of
/// circles drawn: measured points and their legend's dot).
fn transmissibility_figures(html: &str) -> Vec<(String, usize)> {
    let open = "<figure class=\"transmissibility\">";
    html.match_indices(open)
        .map(|(i, _)| {
            let figure = &html[i..i + html[i..].find("</figure>").unwrap()];
            let title = figure
                .split("thesis-9dof: ")
                .nth(1)
                .and_then(|t| t.split(" transmissibility").next())
                .unwrap_or("")
                .to_string();
            (title, figure.matches("<circle").count())
        })
        .collect()
}

/// A transmissibility of one point, 1.1 at 2 Hz, in `dir/tr.csv`.
fn transmissibility_file(dir: &Path) {
    fs::write(dir.join("tr.csv"), "frequency_hz,modulus_1\n2,1.1\n").unwrap();
}

#[test]
fn a_transmissibility_goes_on_the_plot_of_the_output_it_names() {
    let dir = scratch("named");
    transmissibility_file(&dir);
    // Without a name: on head_z, the model's vertical output; one point and its legend.
    let html = report(&dir, &["thesis-9dof", "--measured", "tr.csv"]);
    assert_eq!(transmissibility_figures(&html), [("head_z".to_string(), 2)]);
    // Named: on a plot of its own output, head_z's left without it.
    let html = report(&dir, &["thesis-9dof", "--measured", "tr.csv:pelvis_z"]);
    assert_eq!(
        transmissibility_figures(&html),
        [("head_z".to_string(), 0), ("pelvis_z".to_string(), 2)]
    );
    assert!(
        html.contains("measured: tr.csv (1 point)"),
        "the caption counts one point"
    );
    // Naming the vertical output is the same as naming none.
    let html = report(&dir, &["thesis-9dof", "--measured", "tr.csv:head_z"]);
    assert_eq!(transmissibility_figures(&html), [("head_z".to_string(), 2)]);
}

#[test]
fn an_output_no_model_has_or_a_set_that_is_no_transmissibility_is_refused() {
    let dir = scratch("refused");
    transmissibility_file(&dir);
    fs::write(dir.join("am.csv"), "frequency_hz,modulus_kg\n2,60\n").unwrap();
    for (measured, needles) in [
        (
            "tr.csv:hed_z",
            &[
                "no model of the report has the output `hed_z` (did you mean `head_z`?)",
                "`thesis-9dof`: head_z, pelvis_z, upper_torso_x, upper_torso_z",
            ][..],
        ),
        ("am.csv:head_z", &["am.csv holds an apparent mass (kg)"][..]),
        ("tr.csv:", &["the output after `:` is missing"][..]),
    ] {
        let o = humanvib(
            &dir,
            &[
                "report",
                "thesis-9dof",
                "--measured",
                measured,
                "--out",
                "out",
            ],
        );
        assert_eq!(o.status.code(), Some(2), "{measured}");
        let err = String::from_utf8_lossy(&o.stderr);
        for n in needles {
            assert!(err.contains(n), "{measured}: `{n}` not in {err}");
        }
        assert!(!dir.join("out").exists(), "{measured}: nothing written");
    }
}

#[test]
fn a_model_files_page_says_nothing_of_the_thesis() {
    let dir = scratch("thesis");
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/models/fairley-griffin-1989.hvm");
    let note = "The thesis prints no frequencies for this model.";
    // The built-in model: the thesis has no list for it, and the page says so.
    assert!(report(&dir, &["fairley-griffin-1989"]).contains(note));
    // The same model read from its file is a user's model: no word of the thesis.
    let html = report(&dir, &[file.to_str().unwrap()]);
    assert!(
        html.contains("data-model=\"fairley-griffin-1989\""),
        "its section"
    );
    assert!(!html.contains(note));
    assert!(
        !html.contains("thesis"),
        "no thesis text on a model file's page"
    );
}

/// Each model's parameters as a table in engineering units with 4 significant figures, the
/// prefix making the number 1 to below 1000 (written here by hand from the file's values:
/// 999.96 N/m rounds up to the next prefix).
#[test]
fn the_parameters_table_is_in_engineering_units() {
    let dir = scratch("parameters");
    fs::write(
        dir.join("seat.hvm"),
        "pub model Seat {
            parameters {
                m = 55 kg; m2 = 0.5 kg; k1 = 39.7 kN/m; c2 = 0.9 kN*s/m; k3 = 999.96 N/m;
                l = 350 mm;
            }
            gravity 9.81 m/s^2 along -z;
            coordinates { z1, z2 }
            supports { seat }
            bodies { body: point(m) at (0 m, z1); head: point(m2) at (l, z2); }
            springs { k1: body.z - seat.z; k3: head.z - body.z; }
            dampers { c2: body.z - seat.z; }
        }",
    )
    .unwrap();
    let html = report(&dir, &["seat.hvm"]);
    let start = html
        .find("<table class=\"parameters\">")
        .expect("a parameters table");
    let table = &html[start..start + html[start..].find("</table>").unwrap()];
    let rows: Vec<(String, String)> = table
        .split("<tr><td><code>")
        .skip(1)
        .map(|r| {
            let (name, rest) = r.split_once("</code></td><td class=\"num\">").unwrap();
            (
                name.to_string(),
                rest.split('<').next().unwrap().to_string(),
            )
        })
        .collect();
    let expected = [
        ("m", "55.00 kg"),
        ("m2", "500.0 g"),
        ("k1", "39.70 kN/m"),
        ("c2", "0.9000 kN*s/m"),
        ("k3", "1.000 kN/m"),
        ("l", "350.0 mm"),
    ];
    assert_eq!(
        rows,
        expected.map(|(n, v)| (n.to_string(), v.to_string())),
        "{table}"
    );
    // A built-in model's too, from the file it is compiled from.
    let html = report(&dir, &["fairley-griffin-1989"]);
    assert!(
        html.contains("<td><code>m_suspended</code></td><td class=\"num\">45.60 kg</td>"),
        "Fairley and Griffin's table"
    );
}
