//! Expressions as sums of terms, each a number times a product of powers of atoms (a
//! parameter, a coordinate, a rate, a support variable, `sin`, `cos`, `tan` or `sqrt` of an
//! expression, or a sum kept whole). Like terms are collected as they are made: a sum is a
//! map from products to their numbers, so `k1 + k2 - k1` is `k2`.

use std::cmp::Ordering;
use std::collections::BTreeMap;

/// A number that orders and compares by its bits' total order (so that expressions, which
/// hold numbers, can be map keys).
#[derive(Clone, Copy, Debug)]
pub struct Coef(pub f64);

impl PartialEq for Coef {
    fn eq(&self, o: &Coef) -> bool {
        self.0.total_cmp(&o.0) == Ordering::Equal
    }
}
impl Eq for Coef {}
impl PartialOrd for Coef {
    fn partial_cmp(&self, o: &Coef) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Coef {
    fn cmp(&self, o: &Coef) -> Ordering {
        self.0.total_cmp(&o.0)
    }
}

/// A factor of a term.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Atom {
    /// A model parameter, by index.
    Param(u32),
    /// A generalized coordinate, by index.
    Coord(u32),
    /// The rate of a coordinate.
    Rate(u32),
    /// A support displacement variable (2 per support: x, z).
    Support(u32),
    /// Its rate.
    SupportRate(u32),
    /// Its acceleration.
    SupportAccel(u32),
    /// sin of an expression whose first term's number is positive (the number alone
    /// counts last).
    Sin(Box<Expr>),
    /// cos of an expression whose first term's number is positive.
    Cos(Box<Expr>),
    /// tan of an expression whose first term's number is positive.
    Tan(Box<Expr>),
    /// sqrt of an expression whose first term's number is 1.
    Sqrt(Box<Expr>),
    /// A sum of several terms kept whole, its first term's number 1: a denominator, or a
    /// stretch squared in a potential.
    Group(Box<Expr>),
}

/// A product of powers of atoms, sorted by atom, no zero power; empty for a number.
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct Monomial(pub Vec<(Atom, i32)>);

impl Monomial {
    /// The product of two monomials.
    pub fn times(&self, o: &Monomial) -> Monomial {
        let mut out: BTreeMap<Atom, i32> = self.0.iter().cloned().collect();
        for (a, p) in &o.0 {
            *out.entry(a.clone()).or_insert(0) += p;
        }
        Monomial(out.into_iter().filter(|(_, p)| *p != 0).collect())
    }

    /// The monomial to the power `n`.
    pub fn pow(&self, n: i32) -> Monomial {
        if n == 0 {
            return Monomial::default();
        }
        Monomial(self.0.iter().map(|(a, p)| (a.clone(), p * n)).collect())
    }

    /// The power of `a` in it (0 if absent).
    pub fn power(&self, a: &Atom) -> i32 {
        self.0
            .iter()
            .find(|(b, _)| b == a)
            .map(|(_, p)| *p)
            .unwrap_or(0)
    }

    /// The monomial with the power of `a` changed by `d`.
    pub fn with(&self, a: &Atom, d: i32) -> Monomial {
        self.times(&Monomial(vec![(a.clone(), d)]))
    }
}

/// A sum of terms: each product and its number; like terms collected.
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct Expr {
    /// The terms, in the order they print.
    pub terms: BTreeMap<Monomial, Coef>,
}

/// Relative size below which the sum of two numbers is zero (rounding in what cancels).
const CANCEL: f64 = 1e-12;

impl Expr {
    /// Zero.
    pub fn zero() -> Expr {
        Expr::default()
    }

    /// A number.
    pub fn num(c: f64) -> Expr {
        Expr::term(Monomial::default(), c)
    }

    /// `c` times `m`.
    pub fn term(m: Monomial, c: f64) -> Expr {
        let mut e = Expr::zero();
        if c != 0.0 {
            e.terms.insert(m, Coef(c));
        }
        e
    }

    /// An atom.
    pub fn atom(a: Atom) -> Expr {
        Expr::term(Monomial(vec![(a, 1)]), 1.0)
    }

    /// Whether it is zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// Its value if it is a number.
    pub fn as_number(&self) -> Option<f64> {
        match self.terms.len() {
            0 => Some(0.0),
            1 => {
                let (m, c) = self.terms.iter().next().expect("one term");
                m.0.is_empty().then_some(c.0)
            }
            _ => None,
        }
    }

    /// The number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether it has no term (is zero).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// Adds `c m` to the sum, dropping what cancels.
    pub fn add_term(&mut self, m: Monomial, c: f64) {
        if c == 0.0 {
            return;
        }
        match self.terms.get(&m) {
            Some(&Coef(x)) => {
                let s = x + c;
                if s.abs() <= CANCEL * x.abs().max(c.abs()) {
                    self.terms.remove(&m);
                } else {
                    self.terms.insert(m, Coef(s));
                }
            }
            None => {
                self.terms.insert(m, Coef(c));
            }
        }
    }

    /// a + b
    pub fn add(&self, o: &Expr) -> Expr {
        let mut out = self.clone();
        for (m, c) in &o.terms {
            out.add_term(m.clone(), c.0);
        }
        out
    }

    /// a - b
    pub fn sub(&self, o: &Expr) -> Expr {
        self.add(&o.scale(-1.0))
    }

    /// c a
    pub fn scale(&self, c: f64) -> Expr {
        let mut out = Expr::zero();
        for (m, x) in &self.terms {
            out.add_term(m.clone(), x.0 * c);
        }
        out
    }

    /// -a
    pub fn neg(&self) -> Expr {
        self.scale(-1.0)
    }

    /// a b, multiplied out.
    pub fn mul(&self, o: &Expr) -> Expr {
        let mut out = Expr::zero();
        for (ma, ca) in &self.terms {
            for (mb, cb) in &o.terms {
                let t = normal_term(ma.times(mb), ca.0 * cb.0);
                for (m, c) in t.terms {
                    out.add_term(m, c.0);
                }
            }
        }
        out
    }

    /// a^n: multiplied out for n > 0, a denominator for n < 0.
    pub fn powi(&self, n: i32) -> Expr {
        if n == 0 {
            return Expr::num(1.0);
        }
        if let Some((m, c)) = self.single() {
            return normal_term(m.pow(n), c.powi(n));
        }
        if n < 0 {
            return Expr::num(1.0).div(&self.powi(-n));
        }
        let mut out = self.clone();
        for _ in 1..n {
            out = out.mul(self);
        }
        out
    }

    /// a^n, a sum of several terms kept whole (`(z1 - z2)^2`).
    pub fn power_whole(&self, n: i32) -> Expr {
        match self.single() {
            Some(_) => self.powi(n),
            None => {
                let (c, rest) = self.leading_one();
                Expr::term(Monomial(vec![(Atom::Group(Box::new(rest)), n)]), c.powi(n))
            }
        }
    }

    /// a / b: a denominator of several terms kept whole, its first number taken out.
    pub fn div(&self, o: &Expr) -> Expr {
        if let Some((m, c)) = o.single() {
            return self.mul(&normal_term(m.pow(-1), 1.0 / c));
        }
        let (c, rest) = o.leading_one();
        let inverse = Expr::term(Monomial(vec![(Atom::Group(Box::new(rest)), -1)]), 1.0 / c);
        self.mul(&inverse)
    }

    /// sqrt a.
    pub fn sqrt(&self) -> Expr {
        if let Some(x) = self.as_number() {
            return Expr::num(x.sqrt());
        }
        if let Some((m, c)) = self.single()
            && c > 0.0
            && m.0.iter().all(|(_, p)| p % 2 == 0)
        {
            return Expr::term(
                Monomial(m.0.iter().map(|(a, p)| (a.clone(), p / 2)).collect()),
                c.sqrt(),
            );
        }
        let (c, rest) = self.leading_one();
        if c > 0.0 {
            return Expr::atom(Atom::Sqrt(Box::new(rest))).scale(c.sqrt());
        }
        Expr::atom(Atom::Sqrt(Box::new(self.clone())))
    }

    /// sin a.
    pub fn sin(&self) -> Expr {
        self.trig(f64::sin, |e| Atom::Sin(Box::new(e)), -1.0)
    }

    /// cos a.
    pub fn cos(&self) -> Expr {
        self.trig(f64::cos, |e| Atom::Cos(Box::new(e)), 1.0)
    }

    /// tan a.
    pub fn tan(&self) -> Expr {
        self.trig(f64::tan, |e| Atom::Tan(Box::new(e)), -1.0)
    }

    /// f(a): a number for a number; else the atom of `a` or of `-a` (whose first number is
    /// positive), times `parity` for `-a` (1 for an even function, -1 for an odd one).
    fn trig(&self, f: fn(f64) -> f64, atom: fn(Expr) -> Atom, parity: f64) -> Expr {
        if let Some(x) = self.as_number() {
            return Expr::num(f(x));
        }
        if self.leading() < 0.0 {
            Expr::atom(atom(self.neg())).scale(parity)
        } else {
            Expr::atom(atom(self.clone()))
        }
    }

    /// The first term's number, the number alone last (the term that prints first).
    fn leading(&self) -> f64 {
        self.in_print_order().next().map(|(_, c)| c).unwrap_or(0.0)
    }

    /// The terms in the order they print: products, then the number alone.
    pub fn in_print_order(&self) -> impl Iterator<Item = (&Monomial, f64)> {
        let products = self.terms.iter().filter(|(m, _)| !m.0.is_empty());
        let number = self.terms.iter().filter(|(m, _)| m.0.is_empty());
        products.chain(number).map(|(m, c)| (m, c.0))
    }

    /// `(c, a / c)` with `c` the first term's number.
    fn leading_one(&self) -> (f64, Expr) {
        let c = self.leading();
        (c, self.scale(1.0 / c))
    }

    /// Its only term, if it has one.
    pub fn single(&self) -> Option<(Monomial, f64)> {
        (self.terms.len() == 1).then(|| {
            let (m, c) = self.terms.iter().next().expect("one term");
            (m.clone(), c.0)
        })
    }

    /// The expression with atoms replaced: `f` gives an atom's replacement, or `None` to
    /// keep it (atoms inside functions and groups are replaced too).
    pub fn substitute(&self, f: &dyn Fn(&Atom) -> Option<Expr>) -> Expr {
        let mut out = Expr::zero();
        for (m, c) in &self.terms {
            let mut t = Expr::num(c.0);
            for (a, p) in &m.0 {
                let r = match f(a) {
                    Some(r) => r,
                    None => a.substitute(f),
                };
                t = t.mul(&r.powi(*p));
            }
            out = out.add(&t);
        }
        out
    }

    /// Whether any atom satisfies `f` (inside functions and groups too).
    pub fn any_atom(&self, f: &dyn Fn(&Atom) -> bool) -> bool {
        self.terms
            .keys()
            .flat_map(|m| m.0.iter())
            .any(|(a, _)| f(a) || a.inner().is_some_and(|e| e.any_atom(f)))
    }
}

impl Atom {
    /// The expression inside a function or group.
    pub fn inner(&self) -> Option<&Expr> {
        match self {
            Atom::Sin(e) | Atom::Cos(e) | Atom::Tan(e) | Atom::Sqrt(e) | Atom::Group(e) => Some(e),
            _ => None,
        }
    }

    /// The atom, with `f` applied inside a function or group, as an expression.
    fn substitute(&self, f: &dyn Fn(&Atom) -> Option<Expr>) -> Expr {
        match self {
            Atom::Sin(e) => e.substitute(f).sin(),
            Atom::Cos(e) => e.substitute(f).cos(),
            Atom::Tan(e) => e.substitute(f).tan(),
            Atom::Sqrt(e) => e.substitute(f).sqrt(),
            Atom::Group(e) => {
                let s = e.substitute(f);
                match s.single() {
                    Some(_) => s,
                    None => s.power_whole(1),
                }
            }
            a => Expr::atom(a.clone()),
        }
    }
}

/// `c m` with the powers of square roots and of groups that can go made plain:
/// `sqrt(x)^2` is `x`, a group to the power 0 is gone.
fn normal_term(m: Monomial, c: f64) -> Expr {
    if !m
        .0
        .iter()
        .any(|(a, p)| matches!(a, Atom::Sqrt(_)) && p.abs() >= 2)
    {
        return Expr::term(m, c);
    }
    let mut out = Expr::term(Monomial::default(), c);
    let mut rest = Vec::new();
    for (a, p) in m.0 {
        match &a {
            Atom::Sqrt(e) if p.abs() >= 2 => {
                let whole = p / 2;
                let x = if whole > 0 {
                    e.powi(whole)
                } else {
                    Expr::num(1.0).div(&e.powi(-whole))
                };
                out = out.mul(&x);
                if p % 2 != 0 {
                    rest.push((a, p.signum()));
                }
            }
            _ => rest.push((a, p)),
        }
    }
    out.mul(&Expr::term(Monomial(rest), 1.0))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Parameter `i`.
    pub(crate) fn p(i: u32) -> Expr {
        Expr::atom(Atom::Param(i))
    }
    /// Coordinate `i`.
    pub(crate) fn q(i: u32) -> Expr {
        Expr::atom(Atom::Coord(i))
    }

    #[test]
    fn like_terms_are_collected_and_what_cancels_goes() {
        // (k1 + k2) - k1 = k2; 2 k1 + 3 k1 = 5 k1.
        let e = p(0).add(&p(1)).sub(&p(0));
        assert_eq!(e, p(1));
        assert_eq!(p(0).scale(2.0).add(&p(0).scale(3.0)), p(0).scale(5.0));
        // (a + b)(a - b) = a^2 - b^2: the cross terms cancel.
        let d = p(0).add(&p(1)).mul(&p(0).sub(&p(1)));
        assert_eq!(d, p(0).powi(2).sub(&p(1).powi(2)));
        assert_eq!(d.len(), 2);
    }

    #[test]
    fn quotients_keep_a_sum_whole_and_cancel_monomials() {
        // (k1 k2) / k2 = k1; a / (k1 + k2) keeps the sum as one factor to the power -1.
        assert_eq!(p(0).mul(&p(1)).div(&p(1)), p(0));
        let r = p(2).div(&p(0).add(&p(1)));
        assert_eq!(r.len(), 1);
        // times (k1 + k2) kept whole gives back a.
        let back = r.mul(&p(0).add(&p(1)).power_whole(1));
        assert_eq!(back, p(2));
        // 2 / (2 k1 + 2 k2) = 1 / (k1 + k2): the denominator's first number taken out.
        let two = Expr::num(2.0).div(&p(0).scale(2.0).add(&p(1).scale(2.0)));
        assert_eq!(two, Expr::num(1.0).div(&p(0).add(&p(1))));
    }

    #[test]
    fn functions_fold_numbers_and_take_the_sign_out() {
        assert_eq!(Expr::num(0.5).sin(), Expr::num(0.5f64.sin()));
        // sin(-q) = -sin(q), cos(-q) = cos(q)
        assert_eq!(q(0).neg().sin(), q(0).sin().neg());
        assert_eq!(q(0).neg().cos(), q(0).cos());
        // sqrt(l^2) = l, sqrt(x)^2 = x
        assert_eq!(p(0).powi(2).sqrt(), p(0));
        let x = p(0).add(&q(0).powi(2));
        assert_eq!(x.sqrt().mul(&x.sqrt()), x);
    }

    #[test]
    fn substitution_evaluates_what_becomes_a_number() {
        // m cos(q) at q = 0.3 is 0.955 m.
        let e = p(0).mul(&q(0).cos());
        let at = e.substitute(&|a| (*a == Atom::Coord(0)).then(|| Expr::num(0.3)));
        assert_eq!(at, p(0).scale(0.3f64.cos()));
        assert!(e.any_atom(&|a| *a == Atom::Coord(0)));
        assert!(!at.any_atom(&|a| *a == Atom::Coord(0)));
    }
}
