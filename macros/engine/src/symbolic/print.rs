//! Expressions as text (`1/2*(m1*z1'^2 + m2*z2'^2)`, which a calculator or a script reads
//! back) and as LaTeX (`\frac{1}{2} \left(m_{1} \dot{z}_{1}^{2} + \dots\right)`), with the
//! model's names.

use super::expr::{Atom, Expr, Monomial};
use super::simplify::factor;

/// The output's notation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Plain text: `*` between factors, `^` for powers, `'` for a rate.
    Text,
    /// LaTeX (amsmath): subscripts from the names, dots for rates, `\frac` for quotients.
    Latex,
}

/// The names atoms print with: parameters, coordinates and supports as the model writes
/// them.
#[derive(Clone, Debug, Default)]
pub struct Names {
    /// Parameters, in declaration order.
    pub params: Vec<String>,
    /// Coordinates, in matrix order.
    pub coords: Vec<String>,
    /// Supports (each has the variables x then z).
    pub supports: Vec<String>,
}

/// Significant digits of a number that is not a small fraction.
const DIGITS: usize = 6;

/// `c` as a fraction `p/q` with `q` one of 1, 2, 3, 4, 6, 8, 12 (decimal fractions print
/// as decimals), if it is one.
fn fraction(c: f64) -> Option<(i64, i64)> {
    [1, 2, 3, 4, 6, 8, 12].into_iter().find_map(|q| {
        let p = c * q as f64;
        let r = p.round();
        ((p - r).abs() <= 1e-9 * p.abs().max(1.0) && r.abs() < 1e4).then_some((r as i64, q))
    })
}

/// A positive number: a whole number or a small fraction exactly, else 6
/// significant digits.
pub fn number(c: f64, style: Style) -> String {
    if let Some((p, q)) = fraction(c) {
        return match (q, style) {
            (1, _) => format!("{p}"),
            (_, Style::Text) => format!("{p}/{q}"),
            (_, Style::Latex) => format!("\\frac{{{p}}}{{{q}}}"),
        };
    }
    let a = c.abs();
    if (1e-3..1e6).contains(&a) {
        let decimals = DIGITS.saturating_sub(1 + a.log10().floor() as usize);
        let s = format!("{c:.decimals$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
        return s;
    }
    let s = format!("{:.*e}", DIGITS - 1, c);
    let (mantissa, exponent) = s.split_once('e').expect("an exponent");
    let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
    match style {
        Style::Text => format!("{mantissa}e{exponent}"),
        Style::Latex => format!("{mantissa} \\times 10^{{{exponent}}}"),
    }
}

/// A name in LaTeX: `k1v` is `k_{1v}`, `m_suspended` is `m_{\mathrm{suspended}}`, `th1` is
/// `\theta_{1}` (Greek letters' names and `th` as letters), other names of several letters
/// upright (`\mathrm{abc}`). Returns the base and the subscript.
pub fn latex_name(name: &str) -> (String, Option<String>) {
    let (base, sub) = match name.split_once('_') {
        Some((b, s)) if !b.is_empty() && !s.is_empty() => (b, Some(s)),
        _ => match name.find(|c: char| c.is_ascii_digit()) {
            Some(i) if i > 0 => (&name[..i], Some(&name[i..])),
            _ => (name, None),
        },
    };
    let base = greek(base).map(str::to_string).unwrap_or_else(|| {
        if base.chars().count() == 1 {
            base.to_string()
        } else {
            format!("\\mathrm{{{}}}", base.replace('_', "\\_"))
        }
    });
    let sub = sub.map(|s| {
        let s = s.replace('_', "\\_");
        if s.chars().count() > 1 && s.chars().all(|c| c.is_ascii_alphabetic() || c == '\\') {
            format!("\\mathrm{{{s}}}")
        } else {
            s
        }
    });
    (base, sub)
}

fn greek(s: &str) -> Option<&'static str> {
    Some(match s {
        "alpha" => "\\alpha",
        "beta" => "\\beta",
        "gamma" => "\\gamma",
        "delta" => "\\delta",
        "epsilon" => "\\epsilon",
        "zeta" => "\\zeta",
        "eta" => "\\eta",
        "theta" | "th" => "\\theta",
        "kappa" => "\\kappa",
        "lambda" => "\\lambda",
        "mu" => "\\mu",
        "nu" => "\\nu",
        "xi" => "\\xi",
        "rho" => "\\rho",
        "sigma" => "\\sigma",
        "tau" => "\\tau",
        "phi" => "\\phi",
        "chi" => "\\chi",
        "psi" => "\\psi",
        "omega" => "\\omega",
        _ => return None,
    })
}

impl Names {
    /// A coordinate's or support variable's name with `dots` dots (0 position, 1 rate, 2
    /// acceleration).
    fn variable(&self, base: &str, sub: Option<&str>, dots: usize, style: Style) -> String {
        match style {
            Style::Text => {
                let name = match sub {
                    Some(s) => format!("{s}.{base}"),
                    None => base.to_string(),
                };
                format!("{name}{}", "'".repeat(dots))
            }
            Style::Latex => {
                let (b, s) = match sub {
                    // A support's variable: its axis, the support's name as the subscript.
                    Some(support) => (base.to_string(), Some(latex_upright(support))),
                    None => latex_name(base),
                };
                let b = match dots {
                    0 => b,
                    1 => format!("\\dot{{{b}}}"),
                    _ => format!("\\ddot{{{b}}}"),
                };
                match s {
                    Some(s) => format!("{b}_{{{s}}}"),
                    None => b,
                }
            }
        }
    }

    fn support(&self, k: u32) -> (&str, &str) {
        let axis = if k.is_multiple_of(2) { "x" } else { "z" };
        (axis, &self.supports[(k / 2) as usize])
    }

    /// An atom.
    pub fn atom(&self, a: &Atom, style: Style) -> String {
        let func = |name: &str, e: &Expr| match style {
            Style::Text => format!("{name}({})", self.expr(e, style)),
            Style::Latex => format!("\\{name}\\left({}\\right)", self.expr(e, style)),
        };
        match a {
            Atom::Param(i) => self.param(*i, style),
            Atom::Coord(i) => self.variable(&self.coords[*i as usize], None, 0, style),
            Atom::Rate(i) => self.variable(&self.coords[*i as usize], None, 1, style),
            Atom::Support(k) | Atom::SupportRate(k) | Atom::SupportAccel(k) => {
                let dots = match a {
                    Atom::Support(_) => 0,
                    Atom::SupportRate(_) => 1,
                    _ => 2,
                };
                let (axis, support) = self.support(*k);
                self.variable(axis, Some(support), dots, style)
            }
            Atom::Sin(e) => func("sin", e),
            Atom::Cos(e) => func("cos", e),
            Atom::Tan(e) => func("tan", e),
            Atom::Sqrt(e) => match style {
                Style::Text => format!("sqrt({})", self.expr(e, style)),
                Style::Latex => format!("\\sqrt{{{}}}", self.expr(e, style)),
            },
            Atom::Group(e) => match style {
                Style::Text => format!("({})", self.expr(e, style)),
                Style::Latex => format!("\\left({}\\right)", self.expr(e, style)),
            },
        }
    }

    fn param(&self, i: u32, style: Style) -> String {
        let name = &self.params[i as usize];
        match style {
            Style::Text => name.clone(),
            Style::Latex => match latex_name(name) {
                (b, Some(s)) => format!("{b}_{{{s}}}"),
                (b, None) => b,
            },
        }
    }

    fn power(&self, a: &Atom, p: i32, style: Style) -> String {
        let s = self.atom(a, style);
        match (p, style) {
            (1, _) => s,
            (_, Style::Text) => format!("{s}^{p}"),
            (_, Style::Latex) => format!("{{{s}}}^{{{p}}}"),
        }
    }

    /// A product: its positive powers, then its negative ones as a denominator; `inner`
    /// (a sum in parentheses) among the factors.
    fn product(&self, c: f64, m: &Monomial, inner: Option<&str>, style: Style) -> String {
        let mut top: Vec<String> = Vec::new();
        let mut bottom: Vec<String> = Vec::new();
        for (a, p) in &m.0 {
            if *p > 0 {
                top.push(self.power(a, *p, style));
            } else {
                bottom.push(self.power(a, -p, style));
            }
        }
        if let Some(i) = inner {
            top.push(i.to_string());
        }
        let c = c.abs();
        let (sep, times) = match style {
            Style::Text => ("*", "*"),
            Style::Latex => (" ", " "),
        };
        match style {
            Style::Latex if !bottom.is_empty() => {
                let num = if top.is_empty() {
                    String::new()
                } else {
                    top.join(sep)
                };
                let coef = if c == 1.0 {
                    String::new()
                } else {
                    format!("{} ", number(c, style))
                };
                let num = if num.is_empty() { "1".to_string() } else { num };
                format!("{coef}\\frac{{{num}}}{{{}}}", bottom.join(sep))
            }
            _ => {
                let mut s = if c != 1.0 || top.is_empty() {
                    let n = number(c, style);
                    if top.is_empty() {
                        n
                    } else {
                        format!("{n}{times}{}", top.join(sep))
                    }
                } else {
                    top.join(sep)
                };
                if !bottom.is_empty() {
                    let den = bottom.join(sep);
                    if bottom.len() > 1 {
                        s = format!("{s}/({den})");
                    } else {
                        s = format!("{s}/{den}");
                    }
                }
                s
            }
        }
    }

    /// A sum, term by term, without taking out common factors.
    fn sum(&self, e: &Expr, style: Style) -> String {
        if e.is_zero() {
            return "0".to_string();
        }
        let mut s = String::new();
        for (i, (m, c)) in e.in_print_order().enumerate() {
            let t = self.product(c, m, None, style);
            match (i, c < 0.0) {
                (0, true) => s.push_str(&format!("-{t}")),
                (0, false) => s.push_str(&t),
                (_, true) => s.push_str(&format!(" - {t}")),
                (_, false) => s.push_str(&format!(" + {t}")),
            }
        }
        s
    }

    /// An expression, its common factor taken out: `-m*l*(9.81*sin(th) + cos(th)*pivot.x'')`.
    pub fn expr(&self, e: &Expr, style: Style) -> String {
        let f = factor(e);
        if f.number == 1.0 && f.common.0.is_empty() {
            return self.sum(e, style);
        }
        let inner = self.sum(&f.rest, style);
        let inner = match style {
            Style::Text => format!("({inner})"),
            Style::Latex => format!("\\left({inner}\\right)"),
        };
        let t = self.product(f.number, &f.common, Some(&inner), style);
        if f.number < 0.0 { format!("-{t}") } else { t }
    }
}

fn latex_upright(s: &str) -> String {
    format!("\\mathrm{{{}}}", s.replace('_', "\\_"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> Names {
        Names {
            params: vec!["m1".into(), "k_back".into(), "l".into()],
            coords: vec!["z1".into(), "th".into()],
            supports: vec!["seat".into()],
        }
    }

    #[test]
    fn numbers_as_fractions_or_six_digits() {
        assert_eq!(number(0.5, Style::Text), "1/2");
        assert_eq!(number(0.5, Style::Latex), "\\frac{1}{2}");
        assert_eq!(number(9.81, Style::Text), "9.81");
        assert_eq!(
            number(4.0 * std::f64::consts::PI.powi(2) * 25.0, Style::Text),
            "986.96"
        );
        assert_eq!(number(3.7186e-5, Style::Text), "3.7186e-5");
        assert_eq!(number(3.7186e-5, Style::Latex), "3.7186 \\times 10^{-5}");
        assert_eq!(number(2.0e6, Style::Text), "2e6");
    }

    #[test]
    fn names_in_latex() {
        assert_eq!(latex_name("k1v"), ("k".into(), Some("1v".into())));
        assert_eq!(
            latex_name("m_suspended"),
            ("m".into(), Some("\\mathrm{suspended}".into()))
        );
        assert_eq!(latex_name("th2"), ("\\theta".into(), Some("2".into())));
        assert_eq!(latex_name("beta"), ("\\beta".into(), None));
        assert_eq!(latex_name("abc"), ("\\mathrm{abc}".into(), None));
    }

    #[test]
    fn text_and_latex_of_a_sum_with_its_factor_out() {
        let n = names();
        let (m1, kb, l) = (
            Expr::atom(Atom::Param(0)),
            Expr::atom(Atom::Param(1)),
            Expr::atom(Atom::Param(2)),
        );
        let (z, th) = (Expr::atom(Atom::Coord(0)), Expr::atom(Atom::Coord(1)));
        let zd = Expr::atom(Atom::Rate(0));
        let seat = Expr::atom(Atom::Support(1));
        // 1/2 m1 z1'^2 + 1/2 k_back (z1 - seat.z)^2
        let t = m1
            .mul(&zd.powi(2))
            .add(&kb.mul(&z.sub(&seat).power_whole(2)))
            .scale(0.5);
        assert_eq!(
            n.expr(&t, Style::Text),
            "1/2*(m1*z1'^2 + k_back*(z1 - seat.z)^2)"
        );
        assert_eq!(
            n.expr(&t, Style::Latex),
            "\\frac{1}{2} \\left(m_{1} {\\dot{z}_{1}}^{2} + k_{\\mathrm{back}} \
             {\\left(z_{1} - z_{\\mathrm{seat}}\\right)}^{2}\\right)"
        );
        // -l m1 (9.81 sin th + cos th) / k_back
        let f = m1
            .mul(&l)
            .mul(&th.sin().scale(9.81).add(&th.cos()))
            .div(&kb)
            .neg();
        assert_eq!(
            n.expr(&f, Style::Text),
            "-m1*l*(9.81*sin(th) + cos(th))/k_back"
        );
        assert_eq!(n.expr(&kb.neg(), Style::Text), "-k_back");
        assert_eq!(
            n.expr(&Expr::num(1.0).div(&m1.add(&l)), Style::Text),
            "1/(m1 + l)"
        );
    }
}
