//! `humanvib equations`: the printed expressions, read back by a small evaluator written
//! here, give the runtime's numbers at random parameter values (the matrices, the energies,
//! and for `--nonlinear` M(q) and f at random states); the LaTeX form is well formed (and
//! compiles where the machine has `pdflatex`).

mod common;
use common::{humanvib, ok, words};

use std::collections::HashMap;

use humanvib::Model;
use humanvib::model_file::FileModel;
use humanvib::motion::MotionState;

// ---- a small evaluator: + - * / ^, parentheses, sin, cos, tan, sqrt, names, numbers ----

#[derive(Clone, Debug, PartialEq)]
enum Token {
    Num(f64),
    Name(String),
    Op(char),
}

fn tokens(s: &str) -> Vec<Token> {
    let c: Vec<char> = s.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        if ch == ' ' {
            i += 1;
        } else if ch.is_ascii_digit() || ch == '.' {
            let start = i;
            while i < c.len() && (c[i].is_ascii_digit() || c[i] == '.') {
                i += 1;
            }
            if i < c.len() && c[i] == 'e' {
                i += 1;
                if c[i] == '-' || c[i] == '+' {
                    i += 1;
                }
                while i < c.len() && c[i].is_ascii_digit() {
                    i += 1;
                }
            }
            let text: String = c[start..i].iter().collect();
            out.push(Token::Num(text.parse().expect("a number")));
        } else if ch.is_ascii_alphabetic() || ch == '_' {
            let start = i;
            while i < c.len() && (c[i].is_ascii_alphanumeric() || "_.'".contains(c[i])) {
                i += 1;
            }
            out.push(Token::Name(c[start..i].iter().collect()));
        } else {
            assert!("+-*/^()".contains(ch), "unexpected {ch:?} in {s}");
            out.push(Token::Op(ch));
            i += 1;
        }
    }
    out
}

struct Parser<'a> {
    t: Vec<Token>,
    i: usize,
    vars: &'a HashMap<String, f64>,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Token> {
        self.t.get(self.i)
    }
    fn eat(&mut self, op: char) -> bool {
        if self.peek() == Some(&Token::Op(op)) {
            self.i += 1;
            true
        } else {
            false
        }
    }
    /// sum := product (('+' | '-') product)*
    fn sum(&mut self) -> f64 {
        let mut v = self.product();
        loop {
            if self.eat('+') {
                v += self.product();
            } else if self.eat('-') {
                v -= self.product();
            } else {
                return v;
            }
        }
    }
    /// product := unary (('*' | '/') unary)*
    fn product(&mut self) -> f64 {
        let mut v = self.unary();
        loop {
            if self.eat('*') {
                v *= self.unary();
            } else if self.eat('/') {
                v /= self.unary();
            } else {
                return v;
            }
        }
    }
    /// unary := '-' unary | power
    fn unary(&mut self) -> f64 {
        if self.eat('-') {
            -self.unary()
        } else {
            self.power()
        }
    }
    /// power := atom ('^' unary)?
    fn power(&mut self) -> f64 {
        let base = self.atom();
        if self.eat('^') {
            base.powf(self.unary())
        } else {
            base
        }
    }
    fn atom(&mut self) -> f64 {
        let t = self.t[self.i].clone();
        self.i += 1;
        match t {
            Token::Num(x) => x,
            Token::Op('(') => {
                let v = self.sum();
                assert!(self.eat(')'), "a closing parenthesis");
                v
            }
            Token::Name(n) if ["sin", "cos", "tan", "sqrt"].contains(&n.as_str()) => {
                assert!(self.eat('('), "{n} takes parentheses");
                let x = self.sum();
                assert!(self.eat(')'), "a closing parenthesis after {n}");
                match n.as_str() {
                    "sin" => x.sin(),
                    "cos" => x.cos(),
                    "tan" => x.tan(),
                    _ => x.sqrt(),
                }
            }
            Token::Name(n) => *self
                .vars
                .get(&n)
                .unwrap_or_else(|| panic!("unknown name {n}")),
            Token::Op(o) => panic!("unexpected {o}"),
        }
    }
}

fn eval(expr: &str, vars: &HashMap<String, f64>) -> f64 {
    let mut p = Parser {
        t: tokens(expr),
        i: 0,
        vars,
    };
    let v = p.sum();
    assert_eq!(p.i, p.t.len(), "all of {expr} read");
    v
}

#[test]
fn the_evaluator_reads_precedence_powers_and_functions() {
    let vars = HashMap::from([("k1".to_string(), 3.0), ("z1'".to_string(), 2.0)]);
    assert_eq!(eval("1/2*(k1*z1'^2 + 2)", &vars), 7.0);
    assert_eq!(eval("-k1^2 - 2*3", &vars), -15.0);
    assert_eq!(eval("k1/(1 + 2)/2", &vars), 0.5);
    assert_eq!(eval("sqrt(cos(0)*4) + 2.5e-1", &vars), 2.25);
}

// ---- the printed text ----

/// How close a printed expression comes to the runtime's number, relative: its numbers
/// have 6 significant digits (each off by at most 5e-6 of itself).
const PRINTED: f64 = 1e-5;

/// The printed `NAME = EXPRESSION` lines, by name.
fn lines(text: &str) -> HashMap<String, String> {
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let (name, expr) = l.split_once(" = ").expect("NAME = EXPRESSION");
            (name.to_string(), expr.to_string())
        })
        .collect()
}

/// A small deterministic generator of numbers in [0, 1).
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The model with every parameter at a random multiple (0.5 to 1.5) of its value, and the
/// names of the printed expressions bound to those values.
fn perturbed(model: &FileModel, r: &mut Random) -> (FileModel, HashMap<String, f64>) {
    let values: Vec<f64> = model
        .parameters()
        .iter()
        .map(|p| p.value * (0.5 + r.next()))
        .collect();
    let vars = model
        .parameters()
        .iter()
        .zip(&values)
        .map(|(p, v)| (p.name.to_string(), *v))
        .collect();
    (
        model.with_parameters(&values).expect("allowed values"),
        vars,
    )
}

/// Every entry of `matrix` against its printed upper triangle (absent entries zero), to
/// `tol` of the matrix's largest entry.
fn compare(
    name: &str,
    matrix: &nalgebra::DMatrix<f64>,
    coords: &[std::borrow::Cow<'_, str>],
    printed: &HashMap<String, String>,
    vars: &HashMap<String, f64>,
) {
    let scale = matrix.amax().max(f64::MIN_POSITIVE);
    for i in 0..coords.len() {
        for j in i..coords.len() {
            let key = format!("{name}[{},{}]", coords[i], coords[j]);
            let value = printed.get(&key).map(|e| eval(e, vars)).unwrap_or(0.0);
            let want = matrix[(i, j)];
            assert!(
                (value - want).abs() <= PRINTED * scale,
                "{key}: printed {value}, the runtime's {want} ({:?})",
                printed.get(&key)
            );
        }
    }
}

fn linear_case(name: &str, seed: u64) {
    let text = ok(&["equations", name]);
    assert!(text.contains("# M: the entries on and above"), "{text}");
    let printed = lines(&text);
    let model = humanvib_models::file_model(name).expect("a built-in model");
    let coords = &model.info().coordinates;
    let mut r = Random(seed);
    for _ in 0..3 {
        let (at, mut vars) = perturbed(&model, &mut r);
        let sys = at.linear_system();
        compare("M", &sys.mass, coords, &printed, &vars);
        compare("K", &sys.stiffness, coords, &printed, &vars);
        compare("C", &sys.damping, coords, &printed, &vars);
        // T and V at a random state, against the runtime's energy; D = 1/2 q'^T C q' with
        // the supports still (the stretches are linear).
        let (n, s) = (coords.len(), model.info().supports.len() * 2);
        let mut pick = |k: usize, a: f64| (0..k).map(|_| a * (r.next() - 0.5)).collect::<Vec<_>>();
        let (q, qd, u, ud) = (pick(n, 0.02), pick(n, 0.5), pick(s, 0.02), vec![0.0; s]);
        bind_state(&mut vars, &at, &q, &qd, &u, &ud, &vec![0.0; s]);
        let state = MotionState {
            q: &q,
            qd: &qd,
            u: &u,
            ud: &ud,
            udd: &vec![0.0; s],
        };
        let e = at.energy(&state).expect("a finite state");
        let t = eval(&printed["T"], &vars);
        let v = eval(&printed["V"], &vars);
        assert!(
            (t - e.kinetic).abs() <= PRINTED * e.kinetic.abs(),
            "T {t} vs {}",
            e.kinetic
        );
        assert!(
            (v - e.potential).abs() <= PRINTED * e.potential.abs().max(1.0),
            "V {v} vs {}",
            e.potential
        );
        let qd = nalgebra::DVector::from_column_slice(&qd);
        let d_want = 0.5 * (qd.transpose() * &sys.damping * &qd)[(0, 0)];
        let d = eval(&printed["D"], &vars);
        assert!(
            (d - d_want).abs() <= PRINTED * d_want.abs().max(1e-12),
            "D {d} vs {d_want}"
        );
    }
}

/// Binds the coordinates, rates and support variables' names (`seat.z`, `seat.z'`, ...).
fn bind_state(
    vars: &mut HashMap<String, f64>,
    model: &FileModel,
    q: &[f64],
    qd: &[f64],
    u: &[f64],
    ud: &[f64],
    udd: &[f64],
) {
    let info = model.info();
    for (k, c) in info.coordinates.iter().enumerate() {
        vars.insert(c.to_string(), q[k]);
        vars.insert(format!("{c}'"), qd[k]);
    }
    for (k, s) in info.supports.iter().enumerate() {
        for (a, axis) in ["x", "z"].iter().enumerate() {
            let i = 2 * k + a;
            vars.insert(format!("{s}.{axis}"), u[i]);
            vars.insert(format!("{s}.{axis}'"), ud[i]);
            vars.insert(format!("{s}.{axis}''"), udd[i]);
        }
    }
}

#[test]
fn the_printed_matrices_of_thesis_9dof_are_the_runtimes_at_random_parameters() {
    linear_case("thesis-9dof", 0x9d0f);
}

#[test]
fn the_printed_matrices_of_fairley_griffin_are_the_runtimes_at_random_parameters() {
    let text = ok(&["equations", "fairley-griffin-1989"]);
    // k = m_suspended (2 pi 5 Hz)^2, printed as a number times the parameter.
    assert!(text.contains("K[z,z] = 986.96*m_suspended\n"), "{text}");
    linear_case("fairley-griffin-1989", 0xfa1e);
}

/// A pendulum on a pivot that moves, with a torsional spring and damper to a fixed angle,
/// and a second link: every kind of term of f (gravity, spring, damper, velocity products,
/// the support's acceleration).
const PENDULUM: &str = "\
pub model SwingingArm {
    parameters { m1 = 2 kg; m2 = 1.5 kg; l1 = 0.5 m; l2 = 0.4 m; kt = 30 N*m/rad; ct = 2 N*m*s/rad; }
    gravity 9.81 m/s^2 along -z;
    coordinates { th1: angle, th2: angle }
    supports { pivot }
    bodies { a: point(m1); b: point(m2); }
    joints {
        j1: pin(th1) from pivot to a, centre (0 m, -l1);
        j2: pin(th2) from a at (0 m, -l1) to b, centre (0 m, -l2);
    }
    springs { elbow: th2, stiffness kt; }
    dampers { elbow_d: th2, damping ct; }
}
";

fn nonlinear_case(path: &str, seed: u64) {
    let text = ok(&["equations", path, "--nonlinear"]);
    assert!(text.contains("M(q) q'' = f(q, q', u, u', u'')"), "{text}");
    let printed = lines(&text);
    let model = humanvib::model_file::from_path(path)
        .expect("the model file")
        .remove(0);
    let info = model.info();
    let (n, s) = (info.coordinates.len(), info.supports.len() * 2);
    let mut r = Random(seed);
    for _ in 0..5 {
        let (at, mut vars) = perturbed(&model, &mut r);
        let mut pick = |k: usize, a: f64| (0..k).map(|_| a * (r.next() - 0.5)).collect::<Vec<_>>();
        let (q, qd) = (pick(n, 6.0), pick(n, 4.0));
        let (u, ud, udd) = (pick(s, 0.2), pick(s, 1.0), pick(s, 10.0));
        bind_state(&mut vars, &at, &q, &qd, &u, &ud, &udd);
        let state = MotionState {
            q: &q,
            qd: &qd,
            u: &u,
            ud: &ud,
            udd: &udd,
        };
        let motion = at.motion(&state).expect("a finite state");
        compare("M", &motion.mass, &info.coordinates, &printed, &vars);
        let scale = motion.force.amax();
        for (i, c) in info.coordinates.iter().enumerate() {
            let f = eval(&printed[&format!("f[{c}]")], &vars);
            assert!(
                (f - motion.force[i]).abs() <= PRINTED * scale,
                "f[{c}]: printed {f}, the runtime's {}",
                motion.force[i]
            );
        }
    }
}

#[test]
fn the_printed_equations_of_motion_of_pendulums_are_the_runtimes_at_random_states() {
    let dir = std::env::temp_dir().join(format!("humanvib-eq-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("arm.hvm");
    std::fs::write(&path, PENDULUM).expect("write");
    let path = path.to_str().unwrap();
    nonlinear_case(path, 0xa7);
    // The two links' relative angle makes the coupling term m2 l1 l2 cos(th2).
    let text = ok(&["equations", path, "--nonlinear"]);
    assert!(
        text.contains("M[th1,th2] = ") && text.contains("cos(th2)"),
        "{text}"
    );
    assert!(
        !text.contains("sin(th1)^2"),
        "sin^2 + cos^2 left unsimplified: {text}"
    );
    nonlinear_case("examples/simulation/cart-pendulum.hvm", 0xca7);
}

#[test]
fn a_model_too_large_for_its_nonlinear_equations_is_refused_with_the_limit() {
    let o = humanvib(&["equations", "standing-15seg", "--nonlinear"]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("at most 12"), "{err}");
    let o = humanvib(&["equations", "thesis-9dof", "--latex", "--text"]);
    assert!(!o.status.success());
}

// ---- LaTeX ----

/// Balanced braces, `\begin`/`\end` and `\left`/`\right` matched, and every parameter's
/// name in its documented LaTeX form present.
fn check_latex(latex: &str, params: &[(&str, &str)]) {
    let mut depth = 0i64;
    for c in latex.chars() {
        depth += match c {
            '{' => 1,
            '}' => -1,
            _ => 0,
        };
        assert!(depth >= 0, "a brace closed before it opened");
    }
    assert_eq!(depth, 0, "braces balanced");
    let begins = latex.matches("\\begin{align*}").count();
    assert!(begins >= 2);
    assert_eq!(begins, latex.matches("\\end{align*}").count());
    assert_eq!(
        latex.matches("\\left(").count(),
        latex.matches("\\right)").count()
    );
    for (name, written) in params {
        assert!(latex.contains(written), "{name} as {written}");
    }
}

fn pdflatex_compiles(fragment: &str, tag: &str) -> Option<bool> {
    let found = std::process::Command::new("pdflatex")
        .arg("--version")
        .output();
    if !found.is_ok_and(|o| o.status.success()) {
        return None;
    }
    let dir = std::env::temp_dir().join(format!("humanvib-tex-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let doc = format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath}}\n\\begin{{document}}\n{fragment}\n\\end{{document}}\n"
    );
    std::fs::write(dir.join("eq.tex"), doc).expect("write");
    let o = std::process::Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", "eq.tex"])
        .current_dir(&dir)
        .output()
        .expect("pdflatex runs");
    Some(o.status.success() && dir.join("eq.pdf").is_file())
}

#[test]
fn the_latex_of_thesis_9dof_and_fairley_griffin_is_well_formed() {
    let thesis = ok(&["equations", "thesis-9dof", "--latex"]);
    check_latex(
        &thesis,
        &[
            ("m1", "m_{1}"),
            ("k1v", "k_{1v}"),
            ("k54", "k_{54}"),
            ("k4h", "k_{4h}"),
        ],
    );
    let fg = ok(&["equations", "fairley-griffin-1989", "--latex"]);
    check_latex(
        &fg,
        &[
            ("m_suspended", "m_{\\mathrm{suspended}}"),
            ("m_rigid", "m_{\\mathrm{rigid}}"),
        ],
    );
    let nonlinear = ok(&words(
        "equations examples/simulation/cart-pendulum.hvm --latex --nonlinear",
    ));
    check_latex(&nonlinear, &[("m_c", "m_{c}"), ("l1", "l_{1}")]);
    for (tag, fragment) in [("thesis", &thesis), ("fg", &fg), ("cart", &nonlinear)] {
        if let Some(compiled) = pdflatex_compiles(fragment, tag) {
            assert!(compiled, "pdflatex failed on {tag}");
        }
    }
}
