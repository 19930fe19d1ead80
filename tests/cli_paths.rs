//! Command-line paths that the other tests leave out, each against an outcome known without
//! the program: `--axis x` and `--damping rayleigh:A,B` on a one-mass model whose
//! transmissibility is a closed form, `--truncation exact` as the ratio 3.66 / ln 39 it
//! stands for, `population --cv 0` (every subject is the base), `--file` with a subject twice
//! the size (frequencies halve), `--preset`, exit status 1 when standard output cannot be
//! written, and `list --json` naming exactly the built-in models of `humanvib_models`.

mod common;
use common::{assert_rel, humanvib, json, numbers, ok, words, words_with};

use std::f64::consts::TAU;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use serde_json::Value;

#[track_caller]
/// A file in this test's scratch directory.
fn scratch(name: &str, text: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli-paths");
    std::fs::create_dir_all(&dir).expect("the scratch directory");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write the scratch file");
    path
}

// ---- --axis x and --damping rayleigh on one mass swaying on a spring ----

const M: f64 = 20.0; // kg
const K: f64 = 8000.0; // N/m: omega_n = sqrt(K / M) = 20 rad/s
const C: f64 = 300.0; // N*s/m

/// One mass moving fore and aft on a spring (and, with `damper`, a damper) to the seat; it
/// does not move vertically.
fn sway_model(damper: bool) -> PathBuf {
    let dampers = if damper {
        "dampers { c_b: b.x - seat.x; }"
    } else {
        ""
    };
    let c = if damper { " c_b = 300 N*s/m;" } else { "" };
    let text = format!(
        "/// One mass swaying on a spring to the seat.\n\
         #[name = \"sway\"]\n\
         model Sway {{\n\
             parameters {{ m_b = 20 kg; k_b = 8 kN/m;{c} }}\n\
             gravity 9.81 m/s^2 along -z;\n\
             coordinates {{ x1 }}\n\
             supports {{ seat }}\n\
             bodies {{ b: point(m_b) at (x1, 0 m); }}\n\
             springs {{ k_b: b.x - seat.x; }}\n\
             {dampers}\n\
             outputs {{ b_x: b.x; }}\n\
         }}\n"
    );
    scratch(&format!("sway-{damper}.hvm"), &text)
}

/// Base excitation of one mass on k and c: with r = omega / omega_n and
/// zeta = c / (2 sqrt(k m)), |T| = sqrt((1 + (2 zeta r)^2) / ((1 - r^2)^2 + (2 zeta r)^2)).
fn transmissibility(f_hz: f64, c: f64) -> f64 {
    let r = TAU * f_hz / (K / M).sqrt();
    let zeta = c / (2.0 * (K * M).sqrt());
    let d = (2.0 * zeta * r).powi(2);
    ((1.0 + d) / ((1.0 - r * r).powi(2) + d)).sqrt()
}

fn sway_frf(model: &Path, axis: &str, damping: &str) -> (Vec<f64>, Vec<f64>) {
    let v = json(&words_with(
        "frf {} --input seat --output b_x --axis {} --damping {} --from 0.5 --to 12 --points 24 --json",
        &[model.to_str().unwrap(), axis, damping],
    ));
    assert_eq!(v["axis"], axis);
    (numbers(&v["frequency_hz"]), numbers(&v["magnitude"]))
}

#[test]
fn axis_x_drives_the_fore_and_aft_spring() {
    let model = sway_model(true);
    let (f, m) = sway_frf(&model, "x", "none");
    assert_eq!(f.len(), 24);
    for (f, m) in f.iter().zip(&m) {
        assert_rel(
            *m,
            transmissibility(*f, C),
            1e-9,
            &format!("|T({f} Hz)|, x"),
        );
    }
    // The seat moving vertically does not move a mass that only sways.
    let (_, m) = sway_frf(&model, "z", "none");
    assert!(m.iter().all(|m| m.abs() < 1e-12), "{m:?}");
}

#[test]
fn rayleigh_damping_is_a_damper_alpha_m_plus_beta_k() {
    // C = 2 M + 0.003 K = 40 + 24 = 64 N*s/m (zeta = 0.08), on the model without dampers.
    let (alpha, beta) = (2.0, 0.003);
    let c = alpha * M + beta * K;
    assert_rel(c / (2.0 * (K * M).sqrt()), 0.08, 1e-12, "zeta");
    let model = sway_model(false);
    let (f, m) = sway_frf(&model, "x", "rayleigh:2,0.003");
    for (f, m) in f.iter().zip(&m) {
        assert_rel(*m, transmissibility(*f, c), 1e-9, &format!("|T({f} Hz)|"));
    }
    // And it replaces the model's own damper: the damped file gives the same numbers.
    let (_, with_damper) = sway_frf(&sway_model(true), "x", "rayleigh:2,0.003");
    for (a, b) in m.iter().zip(&with_damper) {
        assert_rel(*b, *a, 1e-12, "the model's damper replaced");
    }
    // Each part alone: alpha M, then beta K.
    let (f, m) = sway_frf(&model, "x", "rayleigh:2,0");
    assert_rel(m[5], transmissibility(f[5], alpha * M), 1e-9, "alpha alone");
    let (f, m) = sway_frf(&model, "x", "rayleigh:0,0.003");
    assert_rel(m[5], transmissibility(f[5], beta * K), 1e-9, "beta alone");
}

// ---- --truncation ----

/// I = ln 39 instead of 3.66 divides every stiffness by ln 39 / 3.66 and leaves the masses:
/// every frequency of a model without gravity stiffness scales by sqrt(3.66 / ln 39).
#[test]
fn truncation_exact_scales_stiffnesses_by_3_66_over_ln_39() {
    let printed = json(&["anthropometry", "--json"]);
    let exact = json(&["anthropometry", "--truncation", "exact", "--json"]);
    let ratio = 3.66 / 39f64.ln();
    assert_eq!(printed["constants"]["truncation_log"], 3.66);
    assert_rel(
        exact["constants"]["truncation_log"].as_f64().unwrap(),
        39f64.ln(),
        1e-15,
        "I",
    );
    let segments = |v: &Value| v["segments"].as_array().unwrap().clone();
    for (p, e) in segments(&printed).iter().zip(&segments(&exact)) {
        for key in ["sv_n_per_m", "sh_n_per_m"] {
            let (p, e) = (p[key].as_f64().unwrap(), e[key].as_f64().unwrap());
            assert_rel(e, p * ratio, 1e-13, key);
        }
        assert_eq!(p["mass_kg"], e["mass_kg"]);
    }
    let f = |v: &Value| numbers(&v["models"]["thesis-9dof"]["frequencies_hz"]);
    for (p, e) in f(&printed).iter().zip(f(&exact)) {
        assert_rel(e, p * ratio.sqrt(), 1e-10, "thesis-9dof frequency");
    }
    // The population takes the option too.
    let v = json(&words(
        "population --subjects 3 --cv 0 --model thesis-9dof --truncation exact --json",
    ));
    assert_eq!(v["truncation"], "exact");
    for (m, e) in v["modes"].as_array().unwrap().iter().zip(f(&exact)) {
        assert_rel(
            m["mean_hz"].as_f64().unwrap(),
            e,
            1e-10,
            "population, exact",
        );
    }
}

// ---- population --cv, --preset, --file ----

/// The population's per-mode mean, min and max, and that every subject gave the same value.
fn identical_population(args: &[&str]) -> Vec<f64> {
    let v = json(&[&["population", "--subjects", "4"][..], args, &["--json"]].concat());
    assert_eq!(v["succeeded"], 4);
    assert!(numbers(&v["spread_cv"]).iter().all(|cv| *cv == 0.0), "{v}");
    v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            let get = |k: &str| m[k].as_f64().unwrap();
            assert_eq!(get("std_dev_hz"), 0.0, "{m}");
            assert_eq!(get("min_hz"), get("max_hz"), "{m}");
            get("mean_hz")
        })
        .collect()
}

/// With cv = 0 every subject is the base (mean times 1 + 0 z), so the population's
/// frequencies are the base subject's, as `anthropometry` computes them.
#[test]
fn population_cv_0_and_preset_give_the_base_subject() {
    let base = json(&["anthropometry", "--preset", "indian-male-50", "--json"]);
    for model in ["thesis-9dof", "thesis-11dof"] {
        let want = numbers(&base["models"][model]["frequencies_hz"]);
        let got =
            identical_population(&["--cv", "0", "--preset", "indian-male-50", "--model", model]);
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(&want) {
            assert_rel(*g, *w, 1e-10, model);
        }
    }
    // A cv above 0 spreads them; the same cv and seed, the same statistics.
    let spread = |cv: &str| {
        json(&words_with(
            "population --subjects 40 --cv {} --model thesis-9dof --json",
            &[cv],
        ))
    };
    let (a, b) = (spread("0.02"), spread("0.1"));
    assert!(numbers(&a["spread_cv"]).iter().all(|cv| *cv == 0.02), "{a}");
    let sd = |v: &Value| v["modes"][0]["std_dev_hz"].as_f64().unwrap();
    assert!(0.0 < sd(&a) && sd(&a) < sd(&b), "{} {}", sd(&a), sd(&b));
    assert_eq!(spread("0.02"), a);
    // The same name is refused the same way as by `anthropometry`.
    let o = humanvib(&["population", "--preset", "nobody", "--subjects", "2"]);
    assert_eq!(o.status.code(), Some(2));
}

/// A subject with every dimension doubled has every semi-axis doubled (with the girth radii
/// unrounded), so masses x 8 (a b c) and stiffnesses x 2 (pi E a b / (c I)): the 9-DOF
/// model, whose stiffness is all springs, has omega^2 / 4, every frequency halved.
#[test]
fn population_file_of_a_subject_twice_the_size_halves_the_frequencies() {
    let preset = include_str!("../examples/subjects/indian-male-50.toml");
    let doubled: String = preset
        .lines()
        .map(|line| {
            let (Some(key), Some(rest)) = (line.split(" = ").next(), line.split(" = ").nth(1))
            else {
                return format!("{line}\n");
            };
            if !key.starts_with('L') {
                return format!("{line}\n");
            }
            let value: f64 = rest
                .split('#')
                .next()
                .unwrap()
                .trim()
                .parse()
                .expect("a dimension in cm");
            format!("{key} = {}\n", 2.0 * value)
        })
        .collect::<String>()
        .replace("name = \"indian-male-50\"", "name = \"twice\"");
    assert_eq!(doubled.matches("\nL").count(), 33, "{doubled}");
    let file = scratch("twice.toml", &doubled);
    let base = json(&["anthropometry", "--girth-radii", "exact", "--json"]);
    let want = numbers(&base["models"]["thesis-9dof"]["frequencies_hz"]);
    let got = identical_population(&words_with(
        "--cv 0 --file {} --girth-radii exact --model thesis-9dof",
        &[file.to_str().unwrap()],
    ));
    for (g, w) in got.iter().zip(&want) {
        assert_rel(*g, w / 2.0, 1e-10, "doubled subject");
    }
    // --file and --preset name the subject twice: a usage error.
    let o = humanvib(&words_with(
        "population --file {} --preset indian-male-50",
        &[file.to_str().unwrap()],
    ));
    assert_eq!(o.status.code(), Some(2));
}

// ---- exit status 1 ----

/// Standard output that cannot be written (a full disk: /dev/full) is exit status 1 with
/// the reason on standard error; a path given with `--out` that cannot be written is 2.
#[test]
fn an_error_writing_standard_output_exits_1() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let o = Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(["list", "--json"])
        .stdout(full)
        .stderr(Stdio::piped())
        .output()
        .expect("the binary runs");
    assert_eq!(o.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("cannot write the output"), "{stderr}");
    let out = scratch("a-file", "not a directory").join("m.json");
    let o = humanvib(&["matrices", "thesis-9dof", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
}

// ---- list --json ----

/// Every built-in model is listed, no other, in the library's order, with its own DOF,
/// coordinates and description.
#[test]
fn list_json_names_every_builtin_model() {
    let v = json(&["list", "--json"]);
    let listed: Vec<&str> = v
        .as_array()
        .expect("an array")
        .iter()
        .map(|m| m["name"].as_str().expect("a name"))
        .collect();
    assert_eq!(listed, humanvib_models::names());
    for (m, model) in v.as_array().unwrap().iter().zip(humanvib_models::builtin()) {
        let info = model.info();
        assert_eq!(m["dof"], info.coordinates.len(), "{}", info.name);
        let coordinates: Vec<&str> = m["coordinates"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_str().unwrap())
            .collect();
        assert_eq!(coordinates, *info.coordinates, "{}", info.name);
        // The listing joins the description's lines into one.
        assert_eq!(
            m["description"],
            info.description.replace('\n', " "),
            "{}",
            info.name
        );
    }
    // And the text form lists the same names, one line each.
    let text = ok(&["list"]);
    for name in humanvib_models::names() {
        assert_eq!(
            text.lines()
                .filter(|l| l.split_whitespace().next() == Some(name))
                .count(),
            1,
            "{name}: {text}"
        );
    }
}

/// An endless input (`/dev/zero`) as a model file, a record or a subject file is refused
/// once it passes its cap, with exit 2 and the cap named, instead of filling memory.
#[cfg(unix)]
#[test]
fn endless_input_files_are_refused_at_their_cap() {
    for (args, message) in [
        (
            vec!["modes", "/dev/zero"],
            "larger than the 16 MiB a model file may be",
        ),
        (
            vec![
                "time",
                "thesis-9dof",
                "--input",
                "seat",
                "--output",
                "head_z",
                "--record",
                "/dev/zero",
                "--duration",
                "1",
            ],
            "larger than the 512 MiB a record file may be",
        ),
        (
            vec!["anthropometry", "--file", "/dev/zero"],
            "larger than the 16 MiB a subject file may be",
        ),
    ] {
        let o = humanvib(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(stderr.contains(message), "{args:?}: {stderr}");
        assert!(o.stdout.is_empty(), "{args:?}");
    }
}

/// A measured-data file of exactly 16 MiB is read whole (its mistake on the last line is
/// named, line and column); one byte more is refused at the cap, before any of it is read.
#[test]
fn measured_data_is_read_up_to_16_mib_and_refused_past_it() {
    let cap = 16 << 20;
    let (header, last) = ("frequency_hz,modulus_kg\n1,2\n", "3,x\n");
    let comment = format!("#{}\n", "-".repeat(1022));
    let comments = (cap - header.len() - last.len()) / comment.len();
    let pad = cap - header.len() - last.len() - comments * comment.len();
    let mut text = String::with_capacity(cap + 1);
    text.push_str(header);
    for _ in 0..comments {
        text.push_str(&comment);
    }
    text.push_str(&format!("#{}\n", "-".repeat(pad - 2)));
    text.push_str(last);
    assert_eq!(text.len(), cap);
    let lines = text.lines().count();
    let fit = |path: &Path| {
        humanvib(&words_with(
            "fit thesis-9dof --data {} --quantity apparent-mass --input seat --free k2v",
            &[path.to_str().unwrap()],
        ))
    };
    let at_cap = scratch("at-cap.csv", &text);
    let o = fit(&at_cap);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains(&format!("at-cap.csv:{lines}:3")),
        "{stderr}"
    );
    text.insert(header.len(), '#');
    let past = scratch("past-cap.csv", &text);
    let o = fit(&past);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("larger than the 16 MiB a measured-data file may be"),
        "{stderr}"
    );
    assert!(stderr.contains("past-cap.csv"), "{stderr}");
    for path in [at_cap, past] {
        std::fs::remove_file(path).expect("clean up");
    }
}

/// A frequency far above every weighting's band prints finite numbers (no `null`), for
/// every weighting: the gain there has rolled off to (nearly) zero.
#[test]
fn weighting_far_above_its_band_prints_finite_numbers() {
    for w in ["wk", "wd", "wf", "wc", "we", "wj"] {
        let v = json(&["weighting", w, "--at", "1e100,1.7e308", "--json"]);
        for key in ["magnitude", "phase_deg"] {
            let values = numbers(&v[key]);
            assert_eq!(values.len(), 2, "{w} {key}");
            assert!(
                values.iter().all(|x| x.is_finite()),
                "{w} {key}: {values:?}"
            );
        }
        assert!(numbers(&v["magnitude"]).iter().all(|&m| m < 1e-50), "{w}");
    }
}

/// Where `v` holds a `null` (what serde_json writes for a NaN or an infinity), by path.
fn nulls(v: &Value, at: &str, out: &mut Vec<String>) {
    match v {
        Value::Null => out.push(at.to_string()),
        Value::Array(a) => a.iter().for_each(|x| nulls(x, &format!("{at}[]"), out)),
        Value::Object(o) => o
            .iter()
            .for_each(|(k, x)| nulls(x, &format!("{at}.{k}"), out)),
        _ => {}
    }
}

/// Every command given values at the edges of what it accepts either prints finite numbers
/// (no `null` in its JSON but where a value was not asked for) or exits 2 naming what could
/// not be computed; none succeeds with a NaN. A log grid from 1e-300 to 1e300 Hz is built
/// (its ends' ratio overflows) and refused at the first frequency where the dynamic
/// stiffness overflows, named in a readable form. `simulate` under a sine of 1e300 m/s^2,
/// or of 1e-300 Hz (its displacement overflows), names the time and the quantity that
/// overflowed.
#[test]
fn commands_at_the_edges_print_finite_numbers_or_name_what_failed() {
    let cases: [(&[&str], Option<&str>); 11] = [
        (
            &words(
                "frf thesis-9dof --input seat --output head_z --from 1e-300 --to 1e300 --points 5 --json",
            ),
            Some("not finite at 1e300 Hz"),
        ),
        (
            &words(
                "frf fairley-griffin-1989 --input seat --quantity apparent-mass --from 1e-300 --to 1e300 --points 5 --json",
            ),
            Some("e150 Hz: the dynamic stiffness"),
        ),
        (
            &words(
                "frf fairley-griffin-1989 --input seat --quantity impedance --from 1e-9 --to 1e9 --points 7 --json",
            ),
            None,
        ),
        (
            &words(
                "time fairley-griffin-1989 --input seat --output upper_body_z --sine 4,1e300 --duration 1 --json",
            ),
            Some("must stay finite"),
        ),
        (
            &words(
                "time fairley-griffin-1989 --input seat --output upper_body_z --sine 4,1e-300 --duration 0.5 --json",
            ),
            None,
        ),
        (&["weighting", "wk", "--at", "1e-300,1e300", "--json"], None),
        (&["modes", "thesis-11dof", "--json"], None),
        (
            &words("simulate fairley-griffin-1989 --input seat --sine 1e300,4 --duration 1 --json"),
            Some("became non-finite at t = 0"),
        ),
        (
            &words(
                "simulate fairley-griffin-1989 --input seat --sine 1,1e-300 --duration 0.5 --json",
            ),
            Some("`z` became non-finite"),
        ),
        (
            &words(
                "simulate fairley-griffin-1989 --input seat --sine 1e-300,4 --duration 0.5 --json",
            ),
            None,
        ),
        (
            &words("simulate fairley-griffin-1989 --initial z=1e-300 --duration 0.5 --json"),
            None,
        ),
    ];
    for (args, refused) in cases {
        let o = humanvib(args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        match refused {
            Some(why) => {
                assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
                assert!(stderr.contains(why), "{args:?}: {stderr}");
            }
            None => {
                assert!(o.status.success(), "{args:?}: {stderr}");
                let v: Value = serde_json::from_slice(&o.stdout).expect("JSON");
                let mut found = Vec::new();
                nulls(&v, "", &mut found);
                // Not asked for: no weighting, no output of an apparent mass or impedance.
                found.retain(|p| p != ".evaluation" && p != ".output");
                assert!(found.is_empty(), "{args:?}: null at {found:?}");
            }
        }
    }
}

/// `humanvib matrices MODEL --format npy --out OUT`, started (its stderr kept).
fn export_npy(model: &str, out: &Path) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(["matrices", model, "--format", "npy", "--out"])
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs")
}

/// The shape a `.npy` file's header declares and whether the file holds exactly that many
/// doubles: a file cut short (or still empty) says so.
fn npy_whole(bytes: &[u8]) -> Option<Vec<usize>> {
    let header_len = u16::from_le_bytes([*bytes.get(8)?, *bytes.get(9)?]) as usize;
    let header = std::str::from_utf8(bytes.get(10..10 + header_len)?).ok()?;
    let shape = header.split("'shape': (").nth(1)?.split(')').next()?;
    let dims: Vec<usize> = shape
        .split(',')
        .filter(|d| !d.trim().is_empty())
        .map(|d| d.trim().parse().ok())
        .collect::<Option<_>>()?;
    let doubles: usize = dims.iter().product();
    (bytes.len() == 10 + header_len + 8 * doubles).then_some(dims)
}

/// The names of the entries of `dir`, sorted.
fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("the directory")
        .map(|e| {
            e.expect("an entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    names.sort();
    names
}

/// Writers killed (SIGKILL) at every moment of an export never leave a file cut short: each
/// matrix file is whole, the old model's (9 coordinates) or the new one's (11), and no
/// file of the old set is lost.
#[test]
fn a_killed_writer_leaves_every_file_whole() {
    let base = common::scratch("cli-paths-killed");
    let out = base.join("npy");
    let export = |model: &str| export_npy(model, &out);
    assert!(export("thesis-9dof").wait().expect("it ends").success());
    let names = |dir: &Path| -> Vec<String> {
        let mut v = entries(dir);
        v.retain(|n| !n.starts_with('.'));
        v
    };
    let old_names = names(&out);
    for delay_ms in (0..40).map(|i| i * 5) {
        let mut run = export("thesis-11dof");
        std::thread::sleep(std::time::Duration::from_millis(delay_ms));
        let _ = run.kill();
        let _ = run.wait();
        assert_eq!(names(&out), old_names, "killed after {delay_ms} ms");
        for name in old_names.iter().filter(|n| n.ends_with(".npy")) {
            let bytes = std::fs::read(out.join(name)).expect("a matrix file");
            let dims = npy_whole(&bytes)
                .unwrap_or_else(|| panic!("{name} cut short, killed after {delay_ms} ms"));
            assert!(
                dims.iter().all(|&d| [1, 2, 4, 6, 9, 11].contains(&d)),
                "{name}: {dims:?}"
            );
        }
    }
    std::fs::remove_dir_all(&base).expect("clean up");
}

/// The files of the directory `dir`, by name, with their bytes (temporary ones too).
fn contents(dir: &Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .expect("the directory")
        .map(|e| {
            let e = e.expect("an entry");
            let name = e.file_name().to_string_lossy().into_owned();
            (name, std::fs::read(e.path()).expect("a file"))
        })
        .collect()
}

/// `humanvib matrices MODEL --format npy --out OUT`, stopped as a kill would stop it at
/// `stop` (`temp:N`: after N temporary files are written; `rename:N`: after N are renamed
/// into place), through the test hook `HUMANVIB_STOP_AFTER` of `src/output.rs`.
fn export_stopped(model: &str, out: &Path, stop: &str) {
    let o = Command::new(env!("CARGO_BIN_EXE_humanvib"))
        .args(["matrices", model, "--format", "npy", "--out"])
        .arg(out)
        .env("HUMANVIB_STOP_AFTER", stop)
        .output()
        .expect("the binary runs");
    assert!(!o.status.success(), "{stop}: it ran to the end");
    assert!(o.stdout.is_empty(), "{stop}");
}

/// A multi-file export killed while it writes its temporary files leaves the old set
/// untouched and its whole temporary files `.humanvib-*` (one per file written); killed
/// between two renames, it leaves each file whole, the new ones renamed so far beside the
/// old others, and the temporary files of the rest. No file is ever cut short.
#[test]
fn an_export_killed_between_its_files_leaves_each_file_whole_and_its_temporaries() {
    let base = std::env::temp_dir().join(format!("humanvib-stopped-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    std::fs::create_dir_all(&base).expect("scratch directory");
    let (out, fresh) = (base.join("npy"), base.join("fresh"));
    // Every one of the eleven files differs between the two models: 9 and 11 coordinates,
    // three supports and two.
    let (old_model, new_model) = ("thesis-9dof", "seated-pendulum-free");
    assert!(
        export_npy(new_model, &fresh)
            .wait()
            .expect("it ends")
            .success()
    );
    let new = contents(&fresh);
    let restore = || {
        std::fs::remove_dir_all(&out).expect("clean up");
        assert!(
            export_npy(old_model, &out)
                .wait()
                .expect("it ends")
                .success()
        );
        contents(&out)
    };
    std::fs::create_dir_all(&out).expect("the export directory");
    let old = restore();
    assert_eq!(old.len(), 11, "{:?}", old.keys());
    assert!(old.iter().all(|(name, bytes)| new[name] != *bytes));
    let temporaries = |now: &std::collections::BTreeMap<String, Vec<u8>>| -> Vec<Vec<u8>> {
        (now.iter())
            .filter(|(name, _)| name.starts_with(".humanvib-"))
            .map(|(_, bytes)| bytes.clone())
            .collect()
    };
    for n in 1..=old.len() {
        export_stopped(new_model, &out, &format!("temp:{n}"));
        let now = contents(&out);
        let temps = temporaries(&now);
        assert_eq!(temps.len(), n, "temp:{n}: {:?}", now.keys());
        assert!(
            temps.iter().all(|t| new.values().any(|b| b == t)),
            "temp:{n}"
        );
        for (name, bytes) in &old {
            assert!(now[name] == *bytes, "temp:{n}: {name} is not the old one");
        }
        assert_eq!(now.len(), old.len() + n, "temp:{n}: {:?}", now.keys());
        restore();
    }
    for n in 1..old.len() {
        export_stopped(new_model, &out, &format!("rename:{n}"));
        let now = contents(&out);
        let renamed: Vec<&String> = old.keys().filter(|name| now[*name] == new[*name]).collect();
        assert_eq!(renamed.len(), n, "rename:{n}: {renamed:?}");
        for (name, bytes) in &old {
            assert!(
                now[name] == *bytes || renamed.contains(&name),
                "rename:{n}: {name} is neither old nor new"
            );
        }
        // The rest are the temporary files, whole.
        let mut rest: Vec<Vec<u8>> = (new.iter())
            .filter(|(name, _)| !renamed.contains(name))
            .map(|(_, bytes)| bytes.clone())
            .collect();
        let mut temps = temporaries(&now);
        rest.sort();
        temps.sort();
        assert!(
            temps == rest,
            "rename:{n}: the temporaries are not the rest"
        );
        restore();
    }
    std::fs::remove_dir_all(&base).expect("clean up");
}

/// Several runs exporting into the same new directory at once all succeed, and leave
/// complete files and no temporary ones (each file is written beside its path and renamed).
#[test]
fn concurrent_exports_into_one_new_directory_all_succeed() {
    let base = common::scratch("cli-paths-concurrent");
    let out = base.join("npy");
    let runs: Vec<_> = (0..4).map(|_| export_npy("thesis-9dof", &out)).collect();
    for run in runs {
        let o = run.wait_with_output().expect("it ends");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let names = entries(&out);
    // The nine matrices (M, K, C, Mu, Ku, Cu, Muu, Kuu, Cuu) and the two name lists.
    assert_eq!(names.len(), 11, "{names:?}");
    assert!(names.iter().all(|n| !n.starts_with('.')), "{names:?}");
    // Each file whole: the mass matrix is 128 bytes of header and 81 doubles.
    let mass = std::fs::metadata(out.join("mass.npy"))
        .expect("mass.npy")
        .len();
    assert_eq!(mass, 128 + 81 * 8);
    std::fs::remove_dir_all(&base).expect("clean up");
}

/// The undamped 9-DOF model's apparent mass is real: positive below its first resonance,
/// negative above it (phase 180 degrees, not -180, since phases are in (-180, 180]).
#[test]
fn phases_stay_in_their_documented_range() {
    let v = json(&words(
        "frf thesis-9dof --input seat --quantity apparent-mass --json",
    ));
    let phases = numbers(&v["phase_deg"]);
    assert!(
        phases.iter().all(|&p| p > -180.0 && p <= 180.0),
        "{phases:?}"
    );
    assert!(phases.contains(&180.0), "{phases:?}");
}

/// A model file whose name smuggles a line into the MATLAB script (`evil\n disp(1)`) is
/// refused before anything is exported: exit 2, the name's literal pointed at, nothing on
/// standard output.
#[test]
fn a_name_with_a_newline_is_refused_before_any_export() {
    let path = scratch(
        "evil.hvm",
        "#[name = \"evil\\n disp(1)\"]\npub model M {\n  parameters { m = 1 kg; k = 1 kN/m; }\n  \
         coordinates { z }\n  supports { floor }\n  bodies { b: point(m) at (0 m, z); }\n  \
         springs { k: b.z - floor.z; }\n}\n",
    );
    let o = humanvib(&["matrices", path.to_str().unwrap(), "--format", "matlab"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("evil.hvm:1:10: a model's name may not contain control characters"),
        "{stderr}"
    );
}

/// A model file nested far beyond the limit (parentheses 100 000 deep) is refused with the
/// place and the limit, exit 2, not a crash of the process (a stack overflow aborts with
/// SIGSEGV/SIGABRT and no exit code).
#[test]
fn a_model_file_nested_too_deep_is_refused_not_a_crash() {
    let depth = 100_000;
    let path = scratch(
        "deep.hvm",
        &format!(
            "pub model M {{\n  parameters {{ m = 1 kg; k = 1 kN/m; }}\n  coordinates {{ z }}\n  \
             supports {{ floor }}\n  bodies {{ b: point(m) at (0 m, z); }}\n  \
             springs {{ k: b.z - floor.z - {}1 cm{}; }}\n}}\n",
            "(".repeat(depth),
            ")".repeat(depth)
        ),
    );
    let o = humanvib(&["modes", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("deep.hvm:6:") && stderr.contains("nest more than"),
        "{stderr}"
    );
}

/// With standard output closed (`>&-`), a command that prints exits 1 naming the output,
/// as the help promises; `>/dev/null` still succeeds. Unix shells only.
#[cfg(unix)]
#[test]
fn a_closed_standard_output_is_an_error_not_success() {
    let exe = env!("CARGO_BIN_EXE_humanvib");
    for (redirect, code) in [(">&-", 1), (">/dev/null", 0)] {
        for command in ["list", "modes thesis-9dof --json"] {
            let o = Command::new("sh")
                .arg("-c")
                .arg(format!("exec \"$0\" {command} {redirect}"))
                .arg(exe)
                .output()
                .expect("sh runs");
            assert_eq!(o.status.code(), Some(code), "{command} {redirect}: {o:?}");
            if code == 1 {
                let stderr = String::from_utf8_lossy(&o.stderr);
                assert!(stderr.contains("standard output is closed"), "{stderr}");
            }
        }
    }
}

/// An unknown variant of a model file is named with that file's models, not as an unknown
/// built-in model.
#[test]
fn an_unknown_variant_lists_the_files_models() {
    let path = scratch(
        "family.hvm",
        "pub model Fam {\n  options { arm: down | up; }\n  parameters { m = 1 kg; k = 1 kN/m; }\n  \
         coordinates { z }\n  supports { floor }\n  bodies { b: point(m) at (0 m, z); }\n  \
         springs { k: b.z - floor.z; }\n}\n",
    );
    let name = format!("{}:nope", path.to_str().unwrap());
    let o = humanvib(&["modes", &name]);
    assert_eq!(o.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("has no model `nope`; its models are: fam-down, fam-up"),
        "{stderr}"
    );
    assert!(!stderr.contains("built-in"), "{stderr}");
}

/// Every command that takes a model NAME says in its help that a model file works too.
#[test]
fn every_help_that_takes_a_name_says_a_model_file_works() {
    for command in ["modes", "frf", "time", "matrices", "simulate"] {
        let help = ok(&[command, "--help"]);
        assert!(help.contains("<NAME>"), "{command}");
        assert!(help.contains("model file `FILE.hvm`"), "{command}: {help}");
    }
}
