//! `humanvib report`: the HTML page, its structure, its inline SVG (well-formed XML), and
//! its rendering in headless Chromium (no console errors, a screenshot).

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};
use std::{env, fs};

mod common;

use common::svg::{polyline_points, polyline_y};
use common::{fairley_griffin_apparent_mass, words, words_with};

/// A fresh, empty directory for one test.
fn scratch(name: &str) -> PathBuf {
    common::scratch(&format!("report-{name}"))
}

/// Runs the binary with `args` in `cwd`; it must succeed.
fn humanvib(args: &[&str], cwd: &Path) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("the binary runs");
    assert!(
        out.status.success(),
        "humanvib {args:?} failed: {}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Runs `humanvib report ARGS --out DIR/out` in `dir`, which must succeed; the page it
/// wrote.
fn report_page(dir: &Path, args: &[&str]) -> String {
    let target = dir.join("out");
    let mut all = vec!["report"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", target.to_str().unwrap()]);
    humanvib(&all, dir);
    fs::read_to_string(target.join("index.html")).unwrap()
}

/// The last line of the output: the report's path.
fn last_line(out: &Output) -> String {
    let stdout = String::from_utf8(out.stdout.clone()).expect("UTF-8 output");
    stdout.lines().last().expect("some output").to_string()
}

/// Writes the report into `dir/out` and returns the page's path and text.
fn write_report(dir: &Path) -> (PathBuf, String, Output) {
    let target = dir.join("out");
    let out = humanvib(&["report", "--out", target.to_str().unwrap()], dir);
    let path = target.join("index.html");
    assert_eq!(
        Path::new(&last_line(&out)),
        path,
        "the last line names the report"
    );
    let html = fs::read_to_string(&path).expect("the report exists");
    (path, html, out)
}

/// Every inline `<svg>...</svg>` of the page (the page does not nest them).
fn svgs(html: &str) -> Vec<&str> {
    let mut found = Vec::new();
    let mut rest = html;
    while let Some(start) = rest.find("<svg") {
        let end =
            rest[start..].find("</svg>").expect("every <svg> is closed") + start + "</svg>".len();
        found.push(&rest[start..end]);
        rest = &rest[end..];
    }
    found
}

/// The texts of an SVG document, trimmed.
fn svg_texts(doc: &roxmltree::Document) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect()
}

/// The SVG documents of one figure class in `html` (`transmissibility`, `apparent-mass`).
fn figure_svgs<'a>(html: &'a str, class: &str) -> Vec<&'a str> {
    let open = format!("<figure class=\"{class}\">");
    html.match_indices(&open)
        .filter_map(|(i, _)| svgs(&html[i..]).first().copied())
        .collect()
}

/// The model's section of the page.
fn section<'a>(html: &'a str, name: &str) -> &'a str {
    let open = format!("data-model=\"{name}\"");
    let start = html
        .find(&open)
        .unwrap_or_else(|| panic!("no section for {name}"));
    let end = html[start..].find("</section>").expect("section closed") + start;
    &html[start..end]
}

#[test]
fn report_writes_a_page_with_a_section_per_model() {
    let dir = scratch("out");
    let (_, html, out) = write_report(&dir);
    let stdout = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = stdout.lines().collect();
    let models = humanvib_models::builtin();
    assert_eq!(lines.len(), models.len() + 1, "{stdout}");

    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains("<style>"), "inline CSS");
    assert!(html.contains("id=\"introduction\""));
    assert!(html.contains("<nav id=\"contents\">"));
    assert!(html.contains("id=\"validation\""));
    for forbidden in [
        "<script", "<link", "<img", "<iframe", "@import", "url(", "src=",
    ] {
        assert!(
            !html.contains(forbidden),
            "the page loads nothing: {forbidden}"
        );
    }
    let without_xmlns = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    assert!(!without_xmlns.contains("http://") && !without_xmlns.contains("https://"));

    for (model, line) in models.iter().zip(&lines) {
        let info = model.info();
        let name = &*info.name;
        assert!(
            line.starts_with(&format!("{name}: {} dof, ", info.dof())),
            "summary line {line:?}"
        );
        assert!(
            html.contains(&format!("href=\"#model-{name}\"")),
            "{name} in the contents"
        );
        let s = section(&html, name);
        assert!(s.contains(&format!("<h2>{name}</h2>")), "{name}'s heading");
        assert_eq!(s.matches("<svg").count(), s.matches("</svg>").count());
        assert_eq!(s.matches("class=\"diagram\"").count(), 2, "{name}: diagram");
        assert_eq!(
            s.matches("<figure class=\"mode\">").count(),
            info.dof(),
            "{name}: one picture per mode"
        );
        let table_start = s
            .find("<table class=\"frequencies\">")
            .expect("frequency table");
        let table = &s[table_start..s[table_start..].find("</table>").unwrap() + table_start];
        assert_eq!(
            table.matches("<tr>").count(),
            info.dof() + 1,
            "{name}: a row per mode and the heading"
        );
        let modes = model.linear_system().modes().unwrap();
        assert!(table.contains(&format!("{:.3}", modes.modes[0].frequency_hz)));
        let vertical = info.outputs.iter().any(|o| o.ends_with("_z"));
        let supported = !info.supports.is_empty();
        assert_eq!(
            s.contains("<figure class=\"transmissibility\">"),
            vertical && supported,
            "{name}: transmissibility plot"
        );
        assert_eq!(
            s.contains("<figure class=\"apparent-mass\">"),
            supported,
            "{name}: apparent-mass plot"
        );
        if vertical && info.supports.iter().any(|n| n == "seat") {
            assert!(s.contains("seat to "), "{name}: seat curve");
        }
        if info.outputs.iter().any(|n| n == "head_z") && info.supports.iter().any(|n| n == "floor")
        {
            assert!(s.contains("foot (floor) to head"), "{name}: floor curve");
        }
    }

    // The thesis's printed frequencies beside the 9-DOF model's.
    let nine = section(&html, "thesis-9dof");
    for printed in [
        "17.123",
        "35.26",
        "106.786",
        "Table 6.1",
        "6.1.1",
        "33.6",
        "62.27",
    ] {
        assert!(nine.contains(printed), "thesis-9dof lacks {printed}");
    }
    let eleven = section(&html, "thesis-11dof");
    assert!(eleven.contains("83.92"), "Table 6.1's multibody column");
    // Undamped models say their plot's damping is added; damped ones use their own.
    assert!(nine.contains("light modal damping of 5 %"));
    assert!(section(&html, "seated-lumped-backrest-damped").contains("own dampers"));
    // The validation table and the contradictions.
    let validation = &html[html.find("id=\"validation\"").unwrap()..];
    assert!(validation.contains("<table class=\"validation\">"));
    assert!(validation.contains("10.34") && validation.contains("S8v"));
    assert_eq!(validation.matches("<li>").count(), 11, "the contradictions");
}

#[test]
fn every_inline_svg_is_well_formed_xml() {
    let dir = scratch("svg");
    let (_, html, _) = write_report(&dir);
    let all = svgs(&html);
    let dofs: usize = humanvib_models::builtin()
        .iter()
        .map(|m| m.info().dof() + 1)
        .sum();
    assert!(all.len() > dofs, "{} pictures", all.len());
    for (i, svg) in all.iter().enumerate() {
        let doc = roxmltree::Document::parse(svg)
            .unwrap_or_else(|e| panic!("SVG {i} is not well-formed XML: {e}\n{svg:.400}"));
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "svg");
        assert_eq!(
            root.tag_name().namespace(),
            Some("http://www.w3.org/2000/svg")
        );
        assert!(root.attribute("viewBox").is_some(), "SVG {i} has a viewBox");
        assert!(root.descendants().count() > 3, "SVG {i} draws something");
    }
    // The response plots draw curves, long polylines or paths, under a title naming the
    // damping, on a frequency axis labelled at 1, 2 and 5 of each decade.
    let plots: Vec<&&str> = all
        .iter()
        .filter(|s| s.contains("transmissibility |") || s.contains("apparent mass |F / a|"))
        .collect();
    assert!(
        plots.len() >= 2 * humanvib_models::builtin().len() - 4,
        "{}",
        plots.len()
    );
    for p in plots {
        let doc = roxmltree::Document::parse(p).unwrap();
        let texts = svg_texts(&doc);
        assert!(
            texts.iter().any(|t| t.starts_with("damping: ")),
            "the title names the damping: {texts:?}"
        );
        for tick in ["0.5", "1", "2", "5", "10", "20", "50"] {
            assert!(texts.iter().any(|t| t == tick), "tick {tick}: {texts:?}");
        }
        let longest = doc
            .descendants()
            .filter_map(|n| n.attribute("points").or_else(|| n.attribute("d")))
            .map(str::len)
            .max()
            .unwrap_or(0);
        assert!(longest > 1000, "a curve of many points");
    }
}

#[test]
fn no_arguments_write_the_report_into_the_current_directory() {
    let dir = scratch("default");
    let out = humanvib(&[], &dir);
    let last = last_line(&out);
    assert!(
        last.ends_with("humanvib-report/index.html"),
        "the last line names the report: {last}"
    );
    let page = dir.join("humanvib-report").join("index.html");
    assert!(page.is_file(), "{} exists", page.display());
    let html = fs::read_to_string(page).unwrap();
    assert!(html.contains("data-model=\"thesis-9dof\""));
}

#[test]
fn an_unwritable_directory_is_named_in_the_error() {
    let dir = scratch("unwritable");
    let file = dir.join("a-file");
    fs::write(&file, "not a directory").unwrap();
    let target = file.join("report");
    let out = Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(["report", "--out", target.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("a-file"),
        "the error names the path: {stderr}"
    );
}

/// The Chromium binary, if installed.
fn chromium() -> Option<PathBuf> {
    let path = env::var_os("PATH")?;
    env::split_paths(&path)
        .map(|d| d.join("chromium"))
        .find(|p| p.is_file())
}

/// Renders the pages in headless Chromium (Debian's `chromium`, which `.ci/run` installs):
/// the default report, whose screenshot becomes `docs/report-screenshot.png` (the README's
/// picture, kept current by this test), and a report of a user model file and a built-in
/// model with measured data overlaid. A machine without Chromium fails this test, so that a
/// missing browser never passes for a clean page; to run the suite there anyway, opt out
/// explicitly with `HUMANVIB_SKIP_BROWSER=1`, which skips this check with a printed note.
#[test]
fn headless_chromium_renders_the_page_without_console_errors() {
    let skip = env::var_os("HUMANVIB_SKIP_BROWSER").is_some_and(|v| v == "1");
    let Some(chromium) = chromium() else {
        if skip {
            eprintln!(
                "note: HUMANVIB_SKIP_BROWSER=1 and chromium is not installed: the page is not \
                 rendered"
            );
            return;
        }
        panic!(
            "chromium is not installed: install Debian's chromium \
             (apt-get update && apt-get install -y chromium; .ci/run does), or set \
             HUMANVIB_SKIP_BROWSER=1 to skip this check"
        );
    };
    let dir = scratch("chromium");
    let (page, _, _) = write_report(&dir);
    let shot = render(&chromium, &page, &dir.join("default"));
    fs::copy(
        &shot,
        Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/report-screenshot.png"),
    )
    .expect("the screenshot is copied into docs/");

    let file = two_mass_file(&dir);
    let (am, imp) = measured_files(&dir);
    let target = dir.join("user");
    let mut args = vec!["report", file.to_str().unwrap(), "fairley-griffin-1989"];
    args.extend([
        "--measured",
        am.to_str().unwrap(),
        "--measured",
        imp.to_str().unwrap(),
    ]);
    args.extend(["--out", target.to_str().unwrap()]);
    humanvib(&args, &dir);
    let html = fs::read_to_string(target.join("index.html")).unwrap();
    assert!(html.contains("data-model=\"two-mass-test\"") && html.contains("measured: am.csv"));
    for svg in svgs(&html) {
        roxmltree::Document::parse(svg).expect("every SVG parses");
    }
    render(
        &chromium,
        &target.join("index.html"),
        &dir.join("user-page"),
    );
}

/// Renders `page` in headless Chromium with a fresh profile under `work`, requires no console
/// message and a screenshot with content, and returns the screenshot's path.
fn render(chromium: &Path, page: &Path, work: &Path) -> PathBuf {
    fs::create_dir_all(work).unwrap();
    let profile = work.join("profile");
    let shot = work.join("shot.png");
    let url = format!("file://{}", page.canonicalize().unwrap().display());
    let mut child = Command::new(chromium)
        .args(words("--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking --disable-component-update --disable-sync --enable-logging=stderr --v=0 --window-size=1280,3400"))
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("--screenshot={}", shot.display()))
        .arg(&url)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("chromium starts");
    let deadline = Instant::now() + Duration::from_secs(180);
    while child.try_wait().unwrap().is_none() {
        if Instant::now() > deadline {
            child.kill().unwrap();
            panic!("chromium did not finish within 180 s");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    // The page has no script: any console message (an uncaught error, a failed load,
    // which Chromium logs as `INFO:CONSOLE` or `ERROR:CONSOLE`) is a fault.
    let errors: Vec<&str> = stderr
        .lines()
        .filter(|l| {
            l.contains("Uncaught")
                || l.contains(":CONSOLE")
                || l.contains("Failed to load resource")
        })
        .collect();
    assert!(errors.is_empty(), "console errors:\n{}", errors.join("\n"));
    assert!(
        out.status.success(),
        "chromium failed: {}\n{stderr}",
        out.status
    );
    let size = fs::metadata(&shot)
        .unwrap_or_else(|e| panic!("no screenshot {}: {e}\n{stderr}", shot.display()))
        .len();
    assert!(size > 10_000, "the screenshot has content ({size} bytes)");
    shot
}

/// A user model file the report is asked for: two masses stacked on springs over a shaker
/// table, M = diag(10, 5) kg, K = [[60, -20], [-20, 20]] kN/m, whose eigenvalues
/// det(K - w^2 M) = 0 are w^2 = 2000 and 8000 s^-2 by hand: 7.118 and 14.235 Hz.
const TWO_MASS: &str = "\
/// Two masses on springs over a shaker table.
#[name = \"two-mass-test\"]
pub model TwoMass {
    parameters { m1 = 10 kg; m2 = 5 kg; }
    gravity 9.81 m/s^2 along -z;
    coordinates { z1, z2 }
    supports { table }
    bodies {
        lower: point(m1) at (0 m, z1);
        upper: point(m2) at (0 m, z2);
    }
    springs {
        k1: lower.z - table.z, stiffness 40 kN/m;
        k2: upper.z - lower.z, stiffness 20 kN/m;
    }
    outputs { top_z: upper.z; }
}
";

/// Writes the two-mass model file into `dir` and returns its path.
fn two_mass_file(dir: &Path) -> PathBuf {
    let path = dir.join("two-mass.hvm");
    fs::write(&path, TWO_MASS).unwrap();
    path
}

#[test]
fn named_models_and_a_model_file_get_a_page_of_their_own() {
    let dir = scratch("named");
    let file = two_mass_file(&dir);
    let target = dir.join("out");
    let out = humanvib(
        &words_with(
            "report {} fairley-griffin-1989 --out {}",
            &[file.to_str().unwrap(), target.to_str().unwrap()],
        ),
        &dir,
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 3, "two summary lines and the path: {stdout}");
    let (w1, w2) = (2000f64.sqrt(), 8000f64.sqrt());
    let tau = std::f64::consts::TAU;
    assert_eq!(
        lines[0],
        format!("two-mass-test: 2 dof, {:.2}, {:.2} Hz", w1 / tau, w2 / tau)
    );
    assert!(
        lines[1].starts_with("fairley-griffin-1989: 1 dof"),
        "{}",
        lines[1]
    );
    let html = fs::read_to_string(target.join("index.html")).unwrap();
    let s = section(&html, "two-mass-test");
    assert!(s.contains("Two masses on springs over a shaker table."));
    assert_eq!(s.matches("<figure class=\"mode\">").count(), 2);
    assert!(s.contains(&format!("{:.3}", w2 / tau)), "the second mode");
    section(&html, "fairley-griffin-1989");
    assert_eq!(
        html.matches("<section class=\"model\"").count(),
        2,
        "only those"
    );
    assert!(!html.contains("id=\"validation\""), "no thesis validation");
}

#[test]
fn an_unknown_model_or_a_bad_file_exits_2_naming_it_and_writes_nothing() {
    let dir = scratch("bad-names");
    let bad = dir.join("bad.hvm");
    fs::write(&bad, "model {\n").unwrap();
    let good = two_mass_file(&dir);
    for (name, named) in [
        ("no-such-model", "no-such-model".to_string()),
        (bad.to_str().unwrap(), "bad.hvm:1:".to_string()),
    ] {
        let target = dir.join("out");
        let out = Command::new(env!("CARGO_BIN_EXE_humanvib"))
            .args(["report", good.to_str().unwrap(), name, "--out"])
            .arg(&target)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{name}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(&named), "{name}: {stderr}");
        assert!(!target.exists(), "{name}: nothing is written");
    }
}

#[test]
fn the_plots_name_the_damping_as_frf_does_and_fairley_griffin_gets_its_apparent_mass() {
    let dir = scratch("responses");
    let target = dir.join("out");
    let names = [
        "seated-lumped-backrest-damped",
        "fairley-griffin-1989",
        "thesis-9dof",
    ];
    let mut args = vec!["report"];
    args.extend(names);
    args.extend(["--out", target.to_str().unwrap()]);
    humanvib(&args, &dir);
    let html = fs::read_to_string(target.join("index.html")).unwrap();
    for name in names {
        let s = section(&html, name);
        // frf's damping label for this model, from frf itself.
        let frf = humanvib(
            &words_with(
                "frf {} --input seat --quantity apparent-mass --json",
                &[name],
            ),
            &dir,
        );
        let json: serde_json::Value = serde_json::from_slice(&frf.stdout).unwrap();
        let label = json["damping_label"].as_str().unwrap();
        for class in ["transmissibility", "apparent-mass"] {
            let svg = figure_svgs(s, class);
            assert_eq!(svg.len(), 1, "{name}: one {class} plot");
            let doc = roxmltree::Document::parse(svg[0]).unwrap();
            let texts = svg_texts(&doc);
            let expected = if name == "thesis-9dof" {
                assert!(label.starts_with("none"), "{label}");
                "damping: 5 % modal damping added (the model has no dampers)".to_string()
            } else {
                format!("damping: {label}")
            };
            assert!(texts.contains(&expected), "{name} {class}: {texts:?}");
            assert!(
                texts.iter().any(|t| t == "phase (degrees)"),
                "{name}: phase"
            );
        }
    }
    // Fairley and Griffin's apparent mass at 0.5 Hz, the plot's first frequency.
    let low = fairley_griffin_apparent_mass(0.5);
    let fg = section(&html, "fairley-griffin-1989");
    assert!(fg.contains(&format!("seat {low:.2} kg")), "{low:.2} kg");
    assert!(!fg.contains("No transmissibility plot"));
    assert!(
        fg.contains("<title>spring k, dashpot (damper) c</title>"),
        "the dashpot says what it is"
    );
    assert!(
        fg.contains("dashpots: the dampers (c)"),
        "the dashpot named"
    );
}

/// Writes measured data into `dir`: the same apparent mass, M = 60 kg at 2 Hz (phase 0) and
/// 30 kg at 8 Hz (phase -60 degrees), once as an apparent mass and once as the impedance
/// Z = i w M (|Z| = 2 pi f |M|, phase 90 degrees more). Returns both paths.
fn measured_files(dir: &Path) -> (PathBuf, PathBuf) {
    let tau = std::f64::consts::TAU;
    let am = dir.join("am.csv");
    fs::write(
        &am,
        "# two points\nfrequency_hz,modulus_kg,phase_deg,sd_kg\n2,60,0,4\n8,30,-60,3\n",
    )
    .unwrap();
    let imp = dir.join("imp.csv");
    fs::write(
        &imp,
        format!(
            "frequency_hz,modulus_N_s_per_m,phase_deg\n2,{},90\n8,{},30\n",
            60.0 * tau * 2.0,
            30.0 * tau * 8.0
        ),
    )
    .unwrap();
    (am, imp)
}

/// The centres of an SVG's circles, grouped by their fill.
fn circles_by_fill(svg: &str) -> std::collections::BTreeMap<String, Vec<(String, String)>> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let mut by_fill = std::collections::BTreeMap::<String, Vec<(String, String)>>::new();
    for n in doc.descendants().filter(|n| n.has_tag_name("circle")) {
        let at = (
            n.attribute("cx").unwrap().into(),
            n.attribute("cy").unwrap().into(),
        );
        by_fill
            .entry(n.attribute("fill").unwrap_or("").to_string())
            .or_default()
            .push(at);
    }
    by_fill
}

#[test]
fn measured_data_is_overlaid_on_the_plot_of_its_quantity() {
    let dir = scratch("measured");
    let (am, imp) = measured_files(&dir);
    let html = report_page(
        &dir,
        &words_with(
            "fairley-griffin-1989 --measured {} --measured {}",
            &[am.to_str().unwrap(), imp.to_str().unwrap()],
        ),
    );
    let s = section(&html, "fairley-griffin-1989");
    assert!(
        s.contains("measured: am.csv (2 points)"),
        "the caption names it"
    );
    let svg = figure_svgs(s, "apparent-mass")[0];
    let by_fill = circles_by_fill(svg);
    assert_eq!(by_fill.len(), 2, "two sets: {by_fill:?}");
    let sets: Vec<&Vec<(String, String)>> = by_fill.values().collect();
    // Each: 2 points on the modulus, 2 on the phase, 1 in the legend.
    assert!(sets.iter().all(|v| v.len() == 5), "{by_fill:?}");
    let same = sets[0].iter().filter(|p| sets[1].contains(p)).count();
    assert_eq!(
        same, 4,
        "the impedance lands on the apparent mass: {by_fill:?}"
    );
    // No measured transmissibility: none on the transmissibility plot.
    assert!(circles_by_fill(figure_svgs(s, "transmissibility")[0]).is_empty());

    // A transmissibility goes on the transmissibility: one point without phase and its
    // legend's dot.
    let tr = dir.join("tr.csv");
    fs::write(
        &tr,
        "frequency_hz,modulus_ratio
2,1.1
",
    )
    .unwrap();
    let html = report_page(
        &dir,
        &words_with(
            "fairley-griffin-1989 --measured {}",
            &[tr.to_str().unwrap()],
        ),
    );
    let s = section(&html, "fairley-griffin-1989");
    let on_t = circles_by_fill(figure_svgs(s, "transmissibility")[0]);
    assert_eq!(on_t.values().map(Vec::len).sum::<usize>(), 2, "{on_t:?}");
    assert!(circles_by_fill(figure_svgs(s, "apparent-mass")[0]).is_empty());
}

#[test]
fn a_bad_measured_file_exits_2_naming_its_line_and_writes_nothing() {
    let dir = scratch("measured-bad");
    let bad = dir.join("bad.csv");
    fs::write(&bad, "frequency_hz,modulus_kg\n2,-60\n").unwrap();
    let target = dir.join("out");
    let out = Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(["report", "fairley-griffin-1989", "--measured"])
        .arg(&bad)
        .arg("--out")
        .arg(&target)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("bad.csv:2:3"), "{stderr}");
    assert!(!target.exists(), "nothing is written");
}

/// The plot of `docs/` that the report also holds.
const PEOPLE_SVG: &str = "docs/apparent-mass-vs-people.svg";

/// The numbers of a table row's numeric cells, the row found by its first cell's text.
fn row_numbers(html: &str, first: &str) -> Vec<f64> {
    let start = html.find(first).unwrap_or_else(|| panic!("no row {first}"));
    let row = &html[start..start + html[start..].find("</tr>").unwrap()];
    row.split("<td class=\"num\">")
        .skip(1)
        .map(|c| c[..c.find('<').unwrap()].parse().unwrap())
        .collect()
}

/// The thesis's models against people: the 17.1 Hz lowest vertical mode (the thesis's printed
/// matrices' first eigenvalue, 17.123 Hz), the 4-6 Hz of measurements, the sources, and
/// Fairley and Griffin's apparent-mass peak where its closed form has it; the plot in `docs/`
/// is the report's (`HUMANVIB_BLESS=1` rewrites it).
#[test]
fn the_report_says_where_the_thesis_models_stand_against_people() {
    let dir = scratch("people");
    let (_, html, _) = write_report(&dir);
    let start = html
        .find("<section id=\"against-people\">")
        .expect("the section");
    let s = &html[start..start + html[start..].find("</section>").unwrap()];
    for words in [
        "lowest vertical mode is at 17.1 Hz",
        "near 4-6 Hz",
        "Journal of Biomechanics</i> 22(2), 81-94",
        "ISO 5982:2001",
        "Handbook of Human Vibration",
    ] {
        assert!(s.contains(words), "{words}");
    }
    assert!(html.contains("href=\"#against-people\""), "in the contents");
    // Fairley and Griffin's apparent mass scanned in 1e-4 Hz steps for its maximum.
    let modulus = fairley_griffin_apparent_mass;
    let (m, f) = (10_000..100_000)
        .map(|i| f64::from(i) * 1e-4)
        .map(|f| (modulus(f), f))
        .fold((0.0, 0.0), |best, p| if p.0 > best.0 { p } else { best });
    let table = &s[s.find("<table class=\"against-people\">").expect("a table")..];
    let fg = row_numbers(table, "<code>fairley-griffin-1989</code>");
    assert_eq!(fg.len(), 3, "{fg:?}");
    assert!((fg[0] - 5.0).abs() < 1e-9, "its natural frequency, 5 Hz");
    assert!((fg[1] - f).abs() < 0.03, "peak at {f} Hz: {fg:?}");
    assert!((fg[2] - m).abs() < 0.06, "peak {m} kg: {fg:?}");
    let nine = row_numbers(table, "<code>thesis-9dof</code>");
    assert!((nine[0] - 17.12).abs() < 0.006, "{nine:?}");
    // docs/validation.md says the same figures.
    let doc = fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/validation.md"))
        .unwrap();
    assert!(doc.contains("lowest vertical mode at 17.1 Hz") && doc.contains("near 4-6 Hz"));
    for name in [
        "thesis-9dof",
        "seated-lumped-backrest-damped",
        "seated-lumped-free",
    ] {
        let peak = row_numbers(table, &format!("<code>{name}</code>"))[1];
        assert!(
            doc.contains(&format!("at {peak:.1} Hz")),
            "{name}: {peak:.1} Hz"
        );
    }
    assert!(doc.contains(&format!("peak at {:.2} Hz ({:.1} kg)", fg[1], fg[2])));

    let svg = figure_svgs(&html, "against-people")[0];
    roxmltree::Document::parse(svg).expect("well-formed");
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join(PEOPLE_SVG);
    if env::var_os("HUMANVIB_BLESS").is_some_and(|v| v == "1") {
        fs::write(&docs, svg).unwrap();
    }
    let kept = fs::read_to_string(&docs).unwrap_or_default();
    assert!(
        kept == svg,
        "{PEOPLE_SVG} is not the report's plot: rewrite it with \
         HUMANVIB_BLESS=1 cargo test --test report"
    );
}

/// Two masses on springs and dampers over a shaker table: its top's transmissibility runs
/// from 0 to -360 degrees through two resonances (7.1 and 14.2 Hz undamped), passing -180
/// between them.
const TWO_MASS_DAMPED: &str = "\
/// Two damped masses over a shaker table.
#[name = \"two-mass-damped\"]
pub model TwoMassDamped {
    parameters { m1 = 10 kg; m2 = 5 kg; }
    coordinates { z1, z2 }
    supports { table }
    bodies {
        lower: point(m1) at (0 m, z1);
        upper: point(m2) at (0 m, z2);
    }
    springs {
        k1: lower.z - table.z, stiffness 40 kN/m;
        k2: upper.z - lower.z, stiffness 20 kN/m;
    }
    dampers {
        c1: lower.z - table.z, damping 60 N*s/m;
        c2: upper.z - lower.z, damping 30 N*s/m;
    }
    outputs { top_z: upper.z; }
}
";

/// The top's transmissibility of [`TWO_MASS_DAMPED`] at `f` Hz by hand: with
/// a = k1 + i w c1, b = k2 + i w c2, the equations
/// (a + b - w^2 m1) Z1 - b Z2 = a U and -b Z1 + (b - w^2 m2) Z2 = 0 give
/// Z2 / U = a b / ((a + b - w^2 m1)(b - w^2 m2) - b^2).
fn two_mass_damped_transmissibility(f: f64) -> nalgebra::Complex<f64> {
    use nalgebra::Complex;
    let w = std::f64::consts::TAU * f;
    let (m1, m2) = (10.0, 5.0);
    let a = Complex::new(40e3, w * 60.0);
    let b = Complex::new(20e3, w * 30.0);
    a * b / ((a + b - w * w * m1) * (b - w * w * m2) - b * b)
}

/// A measured transmissibility whose phases, given in (-180, 180] as measurements are,
/// run past -180 degrees: on the plot each point lies on the model's curve, which runs on
/// continuously below -180 (the phases computed by hand, the curve by the program).
#[test]
fn measured_phases_lie_on_the_unwrapped_curve() {
    let dir = scratch("phase-branch");
    let model = dir.join("two-mass-damped.hvm");
    fs::write(&model, TWO_MASS_DAMPED).unwrap();
    let frequencies = [1.0, 3.0, 6.0, 9.0, 12.0, 16.0, 25.0, 40.0, 70.0];
    let mut csv = String::from("frequency_hz,modulus_ratio,phase_deg\n");
    let mut true_phase = Vec::new();
    let mut unwrapped = 0.0f64;
    for f in frequencies {
        let h = two_mass_damped_transmissibility(f);
        let wrapped = h.arg().to_degrees();
        // Continuous from 0 at low frequency: the nearest of wrapped + 360 k to the last.
        unwrapped = wrapped + 360.0 * ((unwrapped - wrapped) / 360.0).round();
        true_phase.push(unwrapped);
        csv += &format!("{f},{},{wrapped}\n", h.norm());
    }
    assert!(
        true_phase[4] < -180.0 && true_phase[6] < -300.0,
        "the phase passes -180 degrees: {true_phase:?}"
    );
    let data = dir.join("top.csv");
    fs::write(&data, csv).unwrap();
    let html = report_page(
        &dir,
        &words_with(
            "{} --measured {}",
            &[model.to_str().unwrap(), data.to_str().unwrap()],
        ),
    );
    let svg = figure_svgs(section(&html, "two-mass-damped"), "transmissibility")[0];
    let doc = roxmltree::Document::parse(svg).unwrap();
    // The phase panel's scale from its tick labels: the y of "0" and "-180" (labels of one
    // axis share their offset from the tick).
    let label_y = |label: &str| {
        doc.descendants()
            .filter(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(label))
            .map(|n| n.attribute("y").unwrap().parse::<f64>().unwrap())
            .next_back()
            .unwrap_or_else(|| panic!("no tick {label}: {:?}", svg_texts(&doc)))
    };
    let (y0, y180) = (label_y("0"), label_y("-180"));
    let per_degree = (y180 - y0) / 180.0;
    // The curve: the longest polylines, the modulus's first and the phase's second.
    let mut lines: Vec<Vec<(f64, f64)>> = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .map(|n| polyline_points(n.attribute("points").unwrap()))
        .filter(|l| l.len() > 100)
        .collect();
    assert_eq!(lines.len(), 2, "modulus and phase curves");
    let phase_curve = lines.pop().unwrap();
    // The curve itself, at its right end (80 Hz), is on the branch below -180 degrees.
    let end = phase_curve.last().unwrap().1;
    let end_deg = -(end - y0) / per_degree;
    let wrapped = two_mass_damped_transmissibility(80.0).arg().to_degrees();
    let by_hand = wrapped + 360.0 * ((true_phase[8] - wrapped) / 360.0).round();
    assert!(
        (end_deg - by_hand).abs() < 3.0,
        "the curve ends at {end_deg} degrees, {by_hand} by hand"
    );
    // The measured points: the circles after the modulus's and the legend's.
    let circles: Vec<(f64, f64)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .map(|n| {
            let c = |a| n.attribute(a).unwrap().parse::<f64>().unwrap();
            (c("cx"), c("cy"))
        })
        .collect();
    let n = frequencies.len();
    assert_eq!(circles.len(), 2 * n + 1, "{circles:?}");
    for (i, &(x, y)) in circles[n + 1..].iter().enumerate() {
        let off = (y - polyline_y(&phase_curve, x)) / per_degree;
        assert!(
            off.abs() < 3.0,
            "{} Hz: {off:.1} degrees off the curve (by hand {:.1})",
            frequencies[i],
            true_phase[i]
        );
        let at = -(y - y0) / per_degree;
        assert!(
            (at - true_phase[i]).abs() < 3.0,
            "{} Hz drawn at {at:.1} degrees, by hand {:.1}",
            frequencies[i],
            true_phase[i]
        );
    }
}

/// A figure file's text sizes in points: the SVG's `font-size`s scaled by its width in
/// millimetres over its viewBox's width.
fn figure_font_points(doc: &roxmltree::Document) -> Vec<f64> {
    let root = doc.root_element();
    let width_mm: f64 = root
        .attribute("width")
        .and_then(|w| w.strip_suffix("mm"))
        .expect("a width in mm")
        .parse()
        .unwrap();
    let view_width: f64 = root
        .attribute("viewBox")
        .unwrap()
        .split_whitespace()
        .nth(2)
        .unwrap()
        .parse()
        .unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            let size: f64 = n.attribute("font-size").unwrap().parse().unwrap();
            size * width_mm / view_width / 25.4 * 72.0
        })
        .collect()
}

/// The error bars of an SVG: the lengths of its vertical black polylines through the centre
/// of a circle (a measured point's), in the circles' order.
fn error_bars(doc: &roxmltree::Document) -> Vec<f64> {
    let number = |n: roxmltree::Node, a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap();
    let lines: Vec<Vec<(f64, f64)>> = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some("#000000"))
        .map(|n| polyline_points(n.attribute("points").unwrap()))
        .filter(|p| p.len() == 2 && p[0].0 == p[1].0)
        .collect();
    doc.descendants()
        .filter(|n| n.has_tag_name("circle"))
        .filter_map(|c| {
            let (x, y) = (number(c, "cx"), number(c, "cy"));
            lines
                .iter()
                .find(|l| l[0].0 == x && l[0].1.min(l[1].1) < y && l[0].1.max(l[1].1) > y)
                .map(|l| (l[0].1 - l[1].1).abs())
        })
        .collect()
}

/// A PDF's first page as a PPM image at `dpi` (poppler's `pdftoppm`): width, height and the
/// RGB bytes.
fn pdf_page(pdf: &Path, dpi: u32) -> (usize, usize, Vec<u8>) {
    let prefix = pdf.with_file_name("page");
    let out = Command::new("pdftoppm")
        .args(["-r", &dpi.to_string(), "-f", "1", "-l", "1", "-singlefile"])
        .arg(pdf)
        .arg(&prefix)
        .output()
        .expect(
            "pdftoppm runs (Debian's poppler-utils: apt-get install -y poppler-utils; .ci/run does)",
        );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let bytes = fs::read(prefix.with_extension("ppm")).unwrap();
    // P6 header: magic, width, height, maximum value, each followed by whitespace.
    let mut fields = Vec::new();
    let mut at = 0;
    while fields.len() < 4 {
        while bytes[at].is_ascii_whitespace() {
            at += 1;
        }
        let start = at;
        while !bytes[at].is_ascii_whitespace() {
            at += 1;
        }
        fields.push(String::from_utf8(bytes[start..at].to_vec()).unwrap());
    }
    assert_eq!(fields[0], "P6");
    let (w, h) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    (w, h, bytes[at + 1..].to_vec())
}

/// Every plot is also a figure file: `figures/MODEL-OUTPUT-transmissibility` and
/// `figures/MODEL-apparent-mass`, as SVG 85 mm wide with its text at 8-9 pt and as PDF of
/// the same size, its text kept (pdftotext) and its page drawn (pdftoppm); the measured
/// standard deviations as error bars.
#[test]
fn every_plot_is_also_a_figure_file_for_a_journal_column() {
    let dir = scratch("figures");
    let am = dir.join("am.csv");
    fs::write(
        &am,
        "frequency_hz,modulus_kg,phase_deg,sd_kg\n2,60,0,30\n8,30,-60,10\n",
    )
    .unwrap();
    let target = dir.join("out");
    humanvib(
        &words_with(
            "report thesis-9dof fairley-griffin-1989 --measured {} --out {}",
            &[am.to_str().unwrap(), target.to_str().unwrap()],
        ),
        &dir,
    );
    let figures = target.join("figures");
    let mut names: Vec<String> = fs::read_dir(&figures)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    let expected: Vec<String> = [
        "fairley-griffin-1989-apparent-mass",
        "fairley-griffin-1989-upper_body_z-transmissibility",
        "thesis-9dof-apparent-mass",
        "thesis-9dof-head_z-transmissibility",
    ]
    .iter()
    .flat_map(|s| [format!("{s}.pdf"), format!("{s}.svg")])
    .collect();
    assert_eq!(names, expected);
    for name in names.iter().filter(|n| n.ends_with(".svg")) {
        let text = fs::read_to_string(figures.join(name)).unwrap();
        let doc = roxmltree::Document::parse(&text).expect("the figure parses");
        assert_eq!(
            doc.root_element().attribute("width"),
            Some("85.0mm"),
            "{name}"
        );
        let points = figure_font_points(&doc);
        assert!(points.len() > 10, "{name}: {points:?}");
        for p in &points {
            assert!((8.0..=9.0).contains(p), "{name}: text at {p:.2} pt");
        }
    }
    // The measured apparent mass: 60 +- 30 kg and 30 +- 10 kg, bars on a logarithmic axis
    // whose lengths are in the ratio ln(90/30) / ln(40/20).
    let fg = fs::read_to_string(figures.join("fairley-griffin-1989-apparent-mass.svg")).unwrap();
    let bars = error_bars(&roxmltree::Document::parse(&fg).unwrap());
    assert_eq!(bars.len(), 2, "{bars:?}");
    let ratio = 3f64.ln() / 2f64.ln();
    assert!(
        (bars[0] / bars[1] - ratio).abs() < 0.02,
        "{bars:?}: ratio {ratio}"
    );

    let pdf = figures.join("thesis-9dof-head_z-transmissibility.pdf");
    let info = Command::new("pdfinfo")
        .arg(&pdf)
        .output()
        .expect("pdfinfo runs");
    let info = String::from_utf8_lossy(&info.stdout);
    let size = info
        .lines()
        .find_map(|l| l.strip_prefix("Page size:"))
        .unwrap_or_else(|| panic!("{info}"));
    let pts: Vec<f64> = size
        .split_whitespace()
        .filter_map(|v| v.parse().ok())
        .collect();
    assert!((pts[0] - 85.0 / 25.4 * 72.0).abs() < 0.1, "85 mm: {size}");
    let text = Command::new("pdftotext")
        .arg(&pdf)
        .arg("-")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&text.stdout);
    for words in ["frequency (Hz)", "phase (°)", "seat to head"] {
        assert!(text.contains(words), "the PDF's text has {words:?}: {text}");
    }
    let (w, h, rgb) = pdf_page(&pdf, 100);
    assert_eq!(w, (85.0f64 / 25.4 * 100.0).round() as usize, "{w} x {h}");
    let inked = rgb.chunks(3).filter(|p| p.iter().any(|v| *v < 200)).count();
    let share = inked as f64 / (w * h) as f64;
    assert!(
        share > 0.02 && share < 0.5,
        "{inked} of {} pixels drawn",
        w * h
    );
}
