//! What collecting like terms alone does not do: the identities of sines and cosines a
//! model's kinematics produce (`sin^2 + cos^2 = 1`, the angle of a sum or a difference), and
//! the factor common to every term of a sum, taken out for printing.

use super::expr::{Atom, Coef, Expr, Monomial};

/// Rounds of rewriting at most (each removes at least one term).
const ROUNDS: usize = 10_000;

/// Relative difference below which two numbers are equal.
const SAME: f64 = 1e-12;

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME * a.abs().max(b.abs())
}

/// `e` with `c M cos^2 x + c M sin^2 x` made `c M`, and `c M cos a cos b + c M sin a sin b`
/// made `c M cos(a - b)` (and the three other angle-sum forms), until none applies.
pub fn simplify(e: &Expr) -> Expr {
    let mut e = e.clone();
    for _ in 0..ROUNDS {
        match pythagoras(&e).or_else(|| angle_sum(&e)) {
            Some(next) => e = next,
            None => break,
        }
    }
    e
}

/// One `c M cos^2 x + c M sin^2 x = c M`, if there is one.
fn pythagoras(e: &Expr) -> Option<Expr> {
    for (m, c) in &e.terms {
        for (a, p) in &m.0 {
            let Atom::Cos(x) = a else { continue };
            if *p < 2 {
                continue;
            }
            let sin = Atom::Sin(x.clone());
            let partner = m.with(a, -2).with(&sin, 2);
            if let Some(c2) = e.terms.get(&partner)
                && same(c.0, c2.0)
            {
                let mut out = e.clone();
                out.terms.remove(m);
                out.terms.remove(&partner);
                out.add_term(m.with(a, -2), c.0);
                return Some(out);
            }
        }
    }
    None
}

/// One of `cos a cos b +- sin a sin b = cos(a -+ b)`, `sin a cos b -+ cos a sin b =
/// sin(a -+ b)` on two terms with the same rest and equal or opposite numbers.
fn angle_sum(e: &Expr) -> Option<Expr> {
    for (m, c) in &e.terms {
        let first: Vec<&Atom> =
            m.0.iter()
                .filter(|(_, p)| *p == 1)
                .map(|(a, _)| a)
                .collect();
        for &a in &first {
            for &b in &first {
                let (x, y, kind) = match (a, b) {
                    (Atom::Cos(x), Atom::Cos(y)) if x < y => (x, y, Kind::Cos),
                    (Atom::Sin(x), Atom::Cos(y)) if x != y => (x, y, Kind::Sin),
                    _ => continue,
                };
                let (pa, pb) = match kind {
                    // cos x cos y pairs with sin x sin y; sin x cos y with cos x sin y.
                    Kind::Cos => (Atom::Sin(x.clone()), Atom::Sin(y.clone())),
                    Kind::Sin => (Atom::Cos(x.clone()), Atom::Sin(y.clone())),
                };
                let rest = m.with(a, -1).with(b, -1);
                let partner = rest.with(&pa, 1).with(&pb, 1);
                let Some(c2) = e.terms.get(&partner) else {
                    continue;
                };
                let angle = if same(c.0, c2.0) {
                    // cos x cos y + sin x sin y = cos(x - y); sin x cos y + cos x sin y = sin(x + y)
                    match kind {
                        Kind::Cos => x.sub(y).cos(),
                        Kind::Sin => x.add(y).sin(),
                    }
                } else if same(c.0, -c2.0) {
                    match kind {
                        Kind::Cos => x.add(y).cos(),
                        Kind::Sin => x.sub(y).sin(),
                    }
                } else {
                    continue;
                };
                let mut out = e.clone();
                out.terms.remove(m);
                out.terms.remove(&partner);
                return Some(out.add(&angle.mul(&Expr::term(rest, c.0))));
            }
        }
    }
    None
}

#[derive(Clone, Copy)]
enum Kind {
    Cos,
    Sin,
}

/// A sum written as `c m (rest)`: the number and the product common to every term taken
/// out, negative when every term's number is.
#[derive(Clone, Debug, PartialEq)]
pub struct Factored {
    /// The number taken out (1 if none).
    pub number: f64,
    /// The product taken out (empty if none).
    pub common: Monomial,
    /// What is left (a single term is left whole: `number` 1, `common` empty).
    pub rest: Expr,
}

/// `e` with its common factor taken out (see [`Factored`]). The number taken out is the
/// smallest one in size when every other is a whole multiple of it, its sign negative when
/// every term's is.
pub fn factor(e: &Expr) -> Factored {
    let whole = Factored {
        number: 1.0,
        common: Monomial::default(),
        rest: e.clone(),
    };
    if e.len() < 2 {
        return whole;
    }
    let mut monos = e.terms.keys();
    let first = monos.next().expect("two terms");
    let mut common: Vec<(Atom, i32)> = first.0.clone();
    for m in monos {
        common = common
            .into_iter()
            .filter_map(|(a, p)| {
                let q = m.power(&a);
                if q == 0 || q.signum() != p.signum() {
                    None
                } else {
                    Some((a, if p > 0 { p.min(q) } else { p.max(q) }))
                }
            })
            .collect();
    }
    let common = Monomial(common);
    let coefs: Vec<f64> = e.terms.values().map(|c| c.0).collect();
    let smallest = coefs.iter().map(|c| c.abs()).fold(f64::INFINITY, f64::min);
    let multiples = coefs.iter().all(|c| {
        let r = c.abs() / smallest;
        (r - r.round()).abs() <= 1e-9 * r
    });
    let mut number = if multiples { smallest } else { 1.0 };
    if coefs.iter().all(|c| *c < 0.0) {
        number = -number;
    }
    let inverse = common.pow(-1);
    let mut rest = Expr::zero();
    for (m, c) in &e.terms {
        rest.terms.insert(m.times(&inverse), Coef(c.0 / number));
    }
    Factored {
        number,
        common,
        rest,
    }
}

#[cfg(test)]
mod tests {
    use super::super::expr::tests::{p, q};
    use super::*;

    #[test]
    fn sines_and_cosines_squared_add_to_one() {
        // m l^2 (cos^2 q + sin^2 q) + I = m l^2 + I
        let ml2 = p(0).mul(&p(1).powi(2));
        let e = ml2
            .mul(&q(0).cos().powi(2).add(&q(0).sin().powi(2)))
            .add(&p(2));
        assert_eq!(simplify(&e), ml2.add(&p(2)));
        // Unequal numbers stay: 2 cos^2 + sin^2 is not simplified to a number.
        let u = q(0).cos().powi(2).scale(2.0).add(&q(0).sin().powi(2));
        assert_eq!(simplify(&u), u);
    }

    #[test]
    fn products_of_two_angles_become_the_angle_of_the_difference() {
        // cos a cos b + sin a sin b = cos(a - b); sin a cos b - cos a sin b = sin(a - b)
        let (a, b) = (q(0), q(1));
        let c = a.cos().mul(&b.cos()).add(&a.sin().mul(&b.sin())).mul(&p(0));
        assert_eq!(simplify(&c), a.sub(&b).cos().mul(&p(0)));
        let s = a.sin().mul(&b.cos()).sub(&a.cos().mul(&b.sin()));
        assert_eq!(simplify(&s), a.sub(&b).sin());
        // cos a cos(a + b) + sin a sin(a + b) = cos(-b) = cos b (relative angles).
        let ab = a.add(&b);
        let r = a.cos().mul(&ab.cos()).add(&a.sin().mul(&ab.sin()));
        assert_eq!(simplify(&r), b.cos());
    }

    #[test]
    fn the_common_number_and_product_are_taken_out() {
        // 1/2 m1 v1^2 + 1/2 m2 v2^2 = 1/2 (m1 v1^2 + m2 v2^2)
        let t = p(0)
            .mul(&q(0).powi(2))
            .add(&p(1).mul(&q(1).powi(2)))
            .scale(0.5);
        let f = factor(&t);
        assert_eq!((f.number, f.common.0.len()), (0.5, 0));
        assert_eq!(f.rest, t.scale(2.0));
        // -9.81 m l sin q - m l u = -m l (9.81 sin q + u)
        let g = p(0).mul(&p(1)).mul(&q(0).sin().scale(-9.81).sub(&q(1)));
        let f = factor(&g);
        assert_eq!(f.number, -1.0);
        assert_eq!(f.common, p(0).mul(&p(1)).single().unwrap().0);
        assert_eq!(f.rest, q(0).sin().scale(9.81).add(&q(1)));
        // k1 - k2: nothing common.
        let d = factor(&p(0).sub(&p(1)));
        assert_eq!((d.number, d.common.0.len()), (1.0, 0));
    }
}
