//! The plot options of `report` and `fit --report`: `--from`/`--to` (the frequency axis),
//! `--modulus-axis linear|log` and `--normalize` (an apparent mass over its value at the
//! lowest frequency plotted), on the page's plots and the figure files alike, read from the
//! SVG's tick labels and coordinates against closed forms.

mod common;

use std::fs;
use std::path::{Path, PathBuf};

use common::svg::Plot;
use common::{
    fails, fairley_griffin_apparent_mass, humanvib_in, tutorial_dir, tutorial_fit, words,
};

/// A fresh, empty directory for one test.
fn scratch(name: &str) -> PathBuf {
    common::scratch(&format!("plot-options-{name}"))
}

/// Runs `humanvib report fairley-griffin-1989 ARGS --out DIR/out` in `dir`; it must
/// succeed. Returns the page and the apparent mass's figure file.
fn report(dir: &Path, args: &[&str]) -> (String, String) {
    let out = dir.join("out");
    let mut all = vec!["report", "fairley-griffin-1989"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = humanvib_in(dir, &all);
    assert!(
        o.status.success(),
        "{all:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    (
        fs::read_to_string(out.join("index.html")).unwrap(),
        fs::read_to_string(out.join("figures/fairley-griffin-1989-apparent-mass.svg")).unwrap(),
    )
}

/// The page's inline SVG of the figure of `class`.
fn page_svg<'a>(html: &'a str, class: &str) -> &'a str {
    let start = html
        .find(&format!("<figure class=\"{class}\">"))
        .unwrap_or_else(|| panic!("no {class} figure"));
    let from = start + html[start..].find("<svg").unwrap();
    let to = from + html[from..].find("</svg>").unwrap() + "</svg>".len();
    &html[from..to]
}

/// The figure's caption after `class`'s figure.
fn caption<'a>(html: &'a str, class: &str) -> &'a str {
    let start = html.find(&format!("<figure class=\"{class}\">")).unwrap();
    let from = start + html[start..].find("<figcaption>").unwrap();
    &html[from..from + html[from..].find("</figcaption>").unwrap()]
}

/// `--from 2 --to 20`: the frequency axis is labelled 2, 5, 10, 20 (0.5 to 50 without
/// them), the curve spans it, and a measured point outside it is not drawn.
#[test]
fn from_and_to_set_the_frequency_axis_of_the_page_and_the_figure_files() {
    let dir = scratch("range");
    fs::write(
        dir.join("am.csv"),
        "frequency_hz,modulus_kg\n1,50\n5,70\n30,20\n",
    )
    .unwrap();
    let (html, file) = report(&dir, &["--from", "2", "--to", "20", "--measured", "am.csv"]);
    for (what, svg) in [
        ("page", page_svg(&html, "apparent-mass")),
        ("file", file.as_str()),
    ] {
        let plot = Plot::read(svg);
        assert_eq!(plot.frequency_labels(), ["2", "5", "10", "20"], "{what}");
        let curve = &plot.modulus_curves[0];
        let (first, last) = (curve[0].0, curve.last().unwrap().0);
        assert!(
            (plot.frequency_at(first) / 2.0 - 1.0).abs() < 0.01
                && (plot.frequency_at(last) / 20.0 - 1.0).abs() < 0.01,
            "{what}: the curve runs from {} to {} Hz",
            plot.frequency_at(first),
            plot.frequency_at(last)
        );
        // The point at 5 Hz, 70 kg, and no other (1 and 30 Hz are off the axis).
        let inside: Vec<f64> = plot
            .modulus_points
            .iter()
            .filter(|p| (p.0 - plot.x_of(5.0)).abs() < 1.5)
            .map(|p| plot.log_modulus_at(p.1))
            .collect();
        assert_eq!(inside.len(), 1, "{what}: {:?}", plot.modulus_points);
        assert!((inside[0] / 70.0 - 1.0).abs() < 0.01, "{what}: {inside:?}");
        let legend = usize::from(what == "page");
        assert_eq!(plot.modulus_points.len(), 1 + legend, "{what}");
    }
    assert!(
        caption(&html, "apparent-mass").contains("2-20 Hz"),
        "{}",
        caption(&html, "apparent-mass")
    );
    // The transmissibility too.
    let plot = Plot::read(page_svg(&html, "transmissibility"));
    assert_eq!(plot.frequency_labels(), ["2", "5", "10", "20"]);
}

/// A frequency range that is not one: our own message, exit 2, nothing written.
#[test]
fn a_bad_frequency_range_exits_2_naming_it_and_writes_nothing() {
    let dir = scratch("bad-range");
    let out = dir.join("out");
    let out = out.to_str().unwrap();
    let report = |args: &[&str], needles: &[&str]| {
        let mut all = vec!["report", "fairley-griffin-1989", "--out", out];
        all.extend_from_slice(args);
        let err = fails(&all, needles);
        assert!(!err.contains("-- -1"), "no advice to write `--`: {err}");
        assert!(!Path::new(out).exists(), "{args:?}: nothing is written");
    };
    report(
        &["--from", "-1"],
        &["frequencies must be positive, not -1 Hz"],
    );
    report(&["--to", "0"], &["frequencies must be positive, not 0 Hz"]);
    report(
        &["--from", "10", "--to", "5"],
        &["--from 10 Hz must be below --to 5 Hz"],
    );
    report(&["--from", "100"], &["--from 100 Hz", "80 Hz"]);
    report(&["--to", "0.2"], &["--to 0.2 Hz", "0.5 Hz"]);
    report(&["--modulus-axis", "lin"], &["linear", "log"]);
}

/// `--modulus-axis linear`: the modulus labelled from 0 in equal steps at equal distances,
/// and the curve where the closed form puts it on that scale.
#[test]
fn a_linear_modulus_axis_is_linear_from_zero() {
    let dir = scratch("linear");
    let (html, file) = report(&dir, &["--modulus-axis", "linear"]);
    for (what, svg) in [
        ("page", page_svg(&html, "apparent-mass")),
        ("file", file.as_str()),
    ] {
        let plot = Plot::read(svg);
        let values = plot.modulus_values();
        assert_eq!(values[0], 0.0, "{what}: {values:?}");
        let step = values[1] - values[0];
        let n = values.len() - 1;
        let dy = (plot.modulus_ticks[n].1 - plot.modulus_ticks[0].1) / n as f64;
        for (i, (v, t)) in values.iter().zip(&plot.modulus_ticks).enumerate() {
            assert!((v - i as f64 * step).abs() < 1e-9, "{what}: {values:?}");
            // At equal distances, to the pixel's rounding.
            let y = plot.modulus_ticks[0].1 + i as f64 * dy;
            assert!((t.1 - y).abs() <= 1.0, "{what}: {:?}", plot.modulus_ticks);
        }
        // The curve at 0.5, 2, 5 and 10 Hz against the closed form, to the pixel's rounding.
        let curve = &plot.modulus_curves[0];
        let pixel = step / dy.abs();
        for f in [0.5, 2.0, 5.0, 10.0] {
            let drawn = plot.linear_modulus_at(common::svg::polyline_y(curve, plot.x_of(f)));
            let hand = fairley_griffin_apparent_mass(f);
            assert!(
                (drawn - hand).abs() < 2.0 * pixel + 0.01 * hand,
                "{what}: {f} Hz drawn at {drawn:.2} kg, by hand {hand:.2}"
            );
        }
    }
    assert!(caption(&html, "apparent-mass").contains("linear modulus axis"));
}

/// `--normalize`: the apparent mass over its value at the lowest frequency plotted (the
/// curve 1 there, and |M(f)| / |M(0.5 Hz)| elsewhere by the closed form), each measured set
/// over its own lowest point on the plot, its standard deviations with it; the
/// transmissibility as it was.
#[test]
fn normalize_draws_the_apparent_mass_over_its_lowest_frequency_value() {
    let dir = scratch("normalize");
    fs::write(
        dir.join("am.csv"),
        "frequency_hz,modulus_kg,sd_kg\n0.3,10,1\n1,50,5\n4,75,10\n",
    )
    .unwrap();
    let (html, file) = report(
        &dir,
        &[
            "--normalize",
            "--modulus-axis",
            "linear",
            "--measured",
            "am.csv",
        ],
    );
    let m0 = fairley_griffin_apparent_mass(0.5);
    for (what, svg) in [
        ("page", page_svg(&html, "apparent-mass")),
        ("file", file.as_str()),
    ] {
        let plot = Plot::read(svg);
        // `normalized apparent mass |M(f) / M(0.5 Hz)|`, or in a figure file's narrower
        // room its formula.
        assert!(
            plot.modulus_words.contains("|M(f) / M(0.5 Hz)|"),
            "{what}: {}",
            plot.modulus_words
        );
        let values = plot.modulus_values();
        let pixel =
            (values[1] - values[0]) / (plot.modulus_ticks[1].1 - plot.modulus_ticks[0].1).abs();
        let curve = &plot.modulus_curves[0];
        for f in [0.5, 3.0, 5.0, 20.0] {
            let drawn = plot.linear_modulus_at(common::svg::polyline_y(curve, plot.x_of(f)));
            let hand = fairley_griffin_apparent_mass(f) / m0;
            assert!(
                (drawn - hand).abs() < 2.0 * pixel + 0.01 * hand,
                "{what}: {f} Hz drawn at {drawn:.4}, by hand {hand:.4}"
            );
        }
        if what == "file" {
            // 50 and 75 kg over 50 (the set's lowest point on the plot; 0.3 Hz is off it).
            let points: Vec<f64> = plot
                .modulus_points
                .iter()
                .map(|p| plot.linear_modulus_at(p.1))
                .collect();
            assert_eq!(points.len(), 2, "{points:?}");
            for (drawn, hand) in points.iter().zip([1.0, 1.5]) {
                assert!((drawn - hand).abs() < 2.0 * pixel, "{points:?}");
            }
        }
    }
    assert!(caption(&html, "apparent-mass").contains("Normalized"));
    let t = Plot::read(page_svg(&html, "transmissibility"));
    assert!(!t.modulus_words.contains("M(f)"), "{}", t.modulus_words);
}

/// `fit --report` takes the same options: its figure file of the apparent mass on 1-10 Hz,
/// linear and normalized; without `--report` they are refused.
#[test]
fn fit_report_draws_its_plots_with_the_same_options() {
    let dir = tutorial_dir("plot-options");
    let fit = |rest: &[&str]| humanvib_in(&dir, tutorial_fit("k1", rest));
    let o = fit(&words("--from 1 --to 10 --modulus-axis linear --normalize"));
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--report"), "{err}");
    let o = fit(&["--from", "30", "--report", "r"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--from 30 Hz") && err.contains("seated-am.csv"),
        "{err}"
    );
    assert!(!dir.join("r").exists());
    let o = fit(&words(
        "--report r --from 1 --to 10 --modulus-axis linear --normalize",
    ));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let figure = dir.join("r/figures/seated2dof-seated-am-apparent-mass.svg");
    let plot = Plot::read(&fs::read_to_string(&figure).unwrap());
    assert_eq!(plot.frequency_labels(), ["1", "2", "5", "10"]);
    assert_eq!(plot.modulus_values()[0], 0.0);
    assert!(
        plot.modulus_words.contains("|M(f) / M(1 Hz)|"),
        "{}",
        plot.modulus_words
    );
    // The data's first point on the plot, at 1 Hz, is drawn at 1.
    let low = plot
        .modulus_points
        .iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap();
    assert!((plot.frequency_at(low.0) - 1.0).abs() < 0.02, "{low:?}");
    assert!(
        (plot.linear_modulus_at(low.1) - 1.0).abs() < 0.02,
        "{low:?}"
    );
    fs::remove_dir_all(&dir).unwrap();
}
