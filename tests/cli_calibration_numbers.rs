//! Every number `docs/calibration.md` shows the program printing is what it prints: each
//! `humanvib ...` command of the tutorial's `sh` blocks runs in a directory holding the
//! tutorial's files, in order, and each line of the `text` block that follows it (its
//! output; `...` stands for lines left out) is a line of what it printed. The numbers the
//! tutorial's prose quotes are checked against the same commands' JSON.

mod common;

use std::path::Path;

use common::{humanvib_in, tutorial_dir, words_with};

const DOC: &str = include_str!("../docs/calibration.md");

/// The tutorial's commands, each with the output lines shown after it (none when no
/// `text` block follows).
fn commands_and_outputs() -> Vec<(Vec<String>, Vec<String>)> {
    let tutorial = &DOC[DOC.find("## Tutorial").expect("the tutorial")..];
    let mut out: Vec<(Vec<String>, Vec<String>)> = Vec::new();
    let mut block: Option<&str> = None;
    for line in tutorial.lines() {
        if let Some(info) = line.strip_prefix("```") {
            block = if block.is_some() { None } else { Some(info) };
            continue;
        }
        match block {
            Some("sh") => {
                if let Some(rest) = line.strip_prefix("humanvib ") {
                    out.push((rest.split_whitespace().map(String::from).collect(), vec![]));
                }
            }
            Some("text") if line != "..." => {
                if let Some(last) = out.last_mut() {
                    last.1.push(line.trim_end().to_string());
                }
            }
            _ => {}
        }
    }
    out
}

#[test]
fn the_tutorials_printed_lines_are_what_the_commands_print() {
    let dir = tutorial_dir("printed");
    let list = commands_and_outputs();
    let shown: usize = list.iter().filter(|(_, lines)| !lines.is_empty()).count();
    assert!(shown >= 3, "{list:?}");
    for (args, lines) in &list {
        let o = humanvib_in(&dir, args);
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let printed = String::from_utf8(o.stdout).unwrap();
        let printed: Vec<&str> = printed.lines().map(str::trim_end).collect();
        for line in lines {
            assert!(
                printed.contains(&line.as_str()),
                "docs/calibration.md shows `{line}` after `humanvib {}`, which prints:\n{}",
                args.join(" "),
                printed.join("\n")
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The fit's JSON in the tutorial's directory.
fn fit_json(dir: &Path, free: &str) -> serde_json::Value {
    let args = words_with(
        "fit seated-2dof.hvm --data seated-am.csv --quantity apparent-mass --input seat --free {} --json --out fitted.hvm",
        &[free],
    );
    let o = humanvib_in(dir, args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// Asserts that the tutorial's prose says `text`.
fn says(text: &str) {
    let prose: String = DOC.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        prose.contains(text),
        "docs/calibration.md does not say `{text}`"
    );
}

/// The numbers the prose quotes, from the commands' JSON, rounded as quoted.
#[test]
fn the_tutorials_prose_quotes_what_the_commands_print() {
    let dir = tutorial_dir("prose");
    let v = fit_json(&dir, "k1,c1,k2,c2");
    says(&format!(
        "converges in {} iterations",
        v["direct"]["iterations"]
    ));
    says(&format!(
        "over {} bands (0.5 to",
        v["continuation"]["bands"]
    ));
    let rel = v["data"][0]["relative_rms"].as_f64().unwrap();
    says(&format!("the modulus is {:.0} % off r.m.s.", 100.0 * rel));
    let k2 = v["params"][2]["value"].as_f64().unwrap();
    says(&format!("k2 ends at {:.0} kN/m", k2 / 1e3));
    let v = fit_json(&dir, "m0,m1,k1,c1,m2,k2,c2");
    assert_eq!(v["converged"], true);
    let d = &v["data"][0];
    says(&format!(
        "falls to {:.2} % of the modulus and {:.2} degrees",
        100.0 * d["relative_rms"].as_f64().unwrap(),
        d["phase_rms_deg"].as_f64().unwrap()
    ));
    let p = |i: usize, scale: f64, digits: usize| {
        let q = &v["params"][i];
        let f = |x: &serde_json::Value| format!("{:.*}", digits, x.as_f64().unwrap() / scale);
        (
            f(&q["value"]),
            f(&q["interval_95"][0]),
            f(&q["interval_95"][1]),
        )
    };
    let (k1, lo, hi) = p(2, 1e3, 1);
    says(&format!("k1 {k1} kN/m, {lo} to {hi}"));
    let (k2, lo, hi) = p(5, 1e3, 0);
    says(&format!("k2 {k2} kN/m, {lo} to {hi}"));
    let (m0, lo, hi) = p(0, 1.0, 1);
    says(&format!("m0 {m0} kg, {lo} to {hi}"));
    let s2 = v["residual_variance"].as_f64().unwrap();
    says(&format!("estimated from the residuals ({s2:.2} here"));
    let c = |a: usize, b: usize| v["correlation"][a][b].as_f64().unwrap();
    says(&format!("m0 against m1 is {:.2}", c(0, 1)));
    let (a, b, e) = (c(4, 5), c(4, 6), c(5, 6));
    let (least, most) = (a.min(b).min(e), a.max(b).max(e));
    says(&format!(
        "m2, k2, c2 are correlated {least:.2} to {most:.2}"
    ));
    let o = humanvib_in(&dir, ["modes", "fitted.hvm", "--json"]);
    let modes: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let f1 = modes["frequencies_hz"][0].as_f64().unwrap();
    says(&format!("Its first natural frequency is {f1:.1} Hz"));
    std::fs::remove_dir_all(&dir).unwrap();
}
