//! A description as one line of text: what generated code carries (a single string literal
//! costs the macro and the compiler far less than the same data as nested struct literals)
//! and reads back at run time.
//!
//! The text is a sequence of whitespace-separated words, in this order:
//!
//! ```text
//! humanvib-description 1 <n coordinates>
//! supports <count> <name>...
//! bodies <count>, each:
//!   <name> <mass> point|rigid <inertia if rigid> <x> <z> <angle> <dx>*n <dz>*n <dangle>*n
//!   joint <name> pin|slider <parent> <coordinate> <hinge x|-> <hinge z|->  or  -
//!   <support index|->
//! springs <count>, dampers <count>, each:
//!   <name> translational|torsional <constant> <stretch> <gradient>*n <count> <read>...
//! ```
//!
//! A parent is `b<i>` (a body) or `s<i>` (a support); a read is `b<i>.<x|z|angle>`,
//! `s<i>.<x|z|angle>` or `q<i>`. Numbers are written in Rust's shortest round-trip form
//! (`NaN`, `inf` included), so reading gives back the same bits.

use super::{
    Anchor, BodyDescription, BodyKind, Component, Description, ElementDescription, ElementKind,
    JointDescription, JointKind, Read,
};
use std::fmt::Write;

const MAGIC: &str = "humanvib-description";
const VERSION: &str = "1";

/// Why a text is not a description: the word where reading stopped, and what was expected.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("not a model description: at word {word}, expected {expected}, found `{found}`")]
pub struct DescriptionTextError {
    /// The index of the offending word, from 0.
    pub word: usize,
    /// What the format has there.
    pub expected: &'static str,
    /// The word found (empty at the end of the text).
    pub found: String,
}

impl Description {
    /// The description as text, read back by [`Description::from_text`].
    ///
    /// ```
    /// use humanvib_core::description::Description;
    ///
    /// let d = Description { supports: vec!["seat".into()], ..Description::default() };
    /// assert_eq!(Description::from_text(&d.to_text()), Ok(d));
    /// ```
    pub fn to_text(&self) -> String {
        let n = self
            .bodies
            .first()
            .map(|b| b.dx.len())
            .or_else(|| self.springs.first().map(|e| e.gradient.len()))
            .or_else(|| self.dampers.first().map(|e| e.gradient.len()))
            .unwrap_or(0);
        let mut w = Writer::default();
        w.words([MAGIC, VERSION]);
        w.index(n);
        w.word("supports");
        w.index(self.supports.len());
        w.words(self.supports.iter().map(String::as_str));
        w.word("bodies");
        w.index(self.bodies.len());
        for b in &self.bodies {
            w.body(b);
        }
        for (label, elements) in [("springs", &self.springs), ("dampers", &self.dampers)] {
            w.word(label);
            w.index(elements.len());
            for e in elements {
                w.element(e);
            }
        }
        w.out
    }

    /// Reads a description written by [`Description::to_text`].
    pub fn from_text(text: &str) -> Result<Description, DescriptionTextError> {
        let mut r = Reader {
            words: text.split_whitespace(),
            at: 0,
        };
        r.expect(MAGIC)?;
        r.expect(VERSION)?;
        let n = r.index()?;
        r.expect("supports")?;
        let count = r.index()?;
        let supports = (0..count)
            .map(|_| r.word("a support's name").map(str::to_string))
            .collect::<Result<_, _>>()?;
        r.expect("bodies")?;
        let count = r.index()?;
        let bodies = (0..count).map(|_| r.body(n)).collect::<Result<_, _>>()?;
        let mut elements = |label: &'static str| {
            r.expect(label)?;
            let count = r.index()?;
            (0..count).map(|_| r.element(n)).collect::<Result<_, _>>()
        };
        let springs = elements("springs")?;
        let dampers = elements("dampers")?;
        r.end()?;
        Ok(Description {
            bodies,
            springs,
            dampers,
            supports,
        })
    }
}

#[derive(Default)]
struct Writer {
    out: String,
}

impl Writer {
    fn word(&mut self, w: &str) {
        if !self.out.is_empty() {
            self.out.push(' ');
        }
        self.out.push_str(w);
    }

    fn words<'a>(&mut self, ws: impl IntoIterator<Item = &'a str>) {
        ws.into_iter().for_each(|w| self.word(w));
    }

    fn number(&mut self, v: f64) {
        self.word("");
        // `{:?}` is the shortest text that reads back as the same f64.
        let _ = write!(self.out, "{v:?}");
    }

    fn numbers(&mut self, v: &[f64]) {
        v.iter().for_each(|&x| self.number(x));
    }

    fn index(&mut self, i: usize) {
        self.word("");
        let _ = write!(self.out, "{i}");
    }

    fn optional(&mut self, v: Option<f64>) {
        match v {
            Some(v) => self.number(v),
            None => self.word("-"),
        }
    }

    fn body(&mut self, b: &BodyDescription) {
        self.word(&b.name);
        self.number(b.mass);
        match b.kind {
            BodyKind::Point => self.word("point"),
            BodyKind::Rigid { inertia } => {
                self.word("rigid");
                self.number(inertia);
            }
        }
        self.numbers(&[b.x, b.z, b.angle]);
        self.numbers(&b.dx);
        self.numbers(&b.dz);
        self.numbers(&b.dangle);
        match &b.joint {
            Some(j) => {
                self.word("joint");
                self.word(&j.name);
                self.word(match j.kind {
                    JointKind::Pin => "pin",
                    JointKind::Slider => "slider",
                });
                self.word(&anchor(j.parent));
                self.index(j.coordinate);
                self.optional(j.hinge.map(|h| h.0));
                self.optional(j.hinge.map(|h| h.1));
            }
            None => self.word("-"),
        }
        match b.support {
            Some(s) => self.index(s),
            None => self.word("-"),
        }
    }

    fn element(&mut self, e: &ElementDescription) {
        self.word(&e.name);
        self.word(match e.kind {
            ElementKind::Translational => "translational",
            ElementKind::Torsional => "torsional",
        });
        self.numbers(&[e.constant, e.stretch]);
        self.numbers(&e.gradient);
        self.index(e.reads.len());
        for r in &e.reads {
            let word = match *r {
                Read::Body(b, c) => format!("{}.{}", anchor(Anchor::Body(b)), component(c)),
                Read::Support(s, c) => format!("{}.{}", anchor(Anchor::Support(s)), component(c)),
                Read::Coordinate(k) => format!("q{k}"),
            };
            self.word(&word);
        }
    }
}

fn anchor(a: Anchor) -> String {
    match a {
        Anchor::Body(i) => format!("b{i}"),
        Anchor::Support(i) => format!("s{i}"),
    }
}

fn component(c: Component) -> &'static str {
    match c {
        Component::X => "x",
        Component::Z => "z",
        Component::Angle => "angle",
    }
}

struct Reader<'a> {
    words: std::str::SplitWhitespace<'a>,
    at: usize,
}

impl<'a> Reader<'a> {
    fn fail(&self, expected: &'static str, found: &str) -> DescriptionTextError {
        DescriptionTextError {
            word: self.at.saturating_sub(1),
            expected,
            found: found.to_string(),
        }
    }

    fn word(&mut self, expected: &'static str) -> Result<&'a str, DescriptionTextError> {
        self.at += 1;
        self.words.next().ok_or_else(|| self.fail(expected, ""))
    }

    fn expect(&mut self, w: &'static str) -> Result<(), DescriptionTextError> {
        match self.word(w)? {
            found if found == w => Ok(()),
            found => Err(self.fail(w, found)),
        }
    }

    fn end(&mut self) -> Result<(), DescriptionTextError> {
        match self.words.next() {
            None => Ok(()),
            Some(found) => {
                self.at += 1;
                Err(self.fail("the end of the text", found))
            }
        }
    }

    fn number(&mut self) -> Result<f64, DescriptionTextError> {
        let w = self.word("a number")?;
        w.parse().map_err(|_| self.fail("a number", w))
    }

    fn numbers(&mut self, n: usize) -> Result<Vec<f64>, DescriptionTextError> {
        (0..n).map(|_| self.number()).collect()
    }

    fn index(&mut self) -> Result<usize, DescriptionTextError> {
        let w = self.word("a count or an index")?;
        w.parse().map_err(|_| self.fail("a count or an index", w))
    }

    /// `-` for none, else what `read` makes of the word.
    fn optional<T>(
        &mut self,
        expected: &'static str,
        read: impl FnOnce(&str) -> Option<T>,
    ) -> Result<Option<T>, DescriptionTextError> {
        match self.word(expected)? {
            "-" => Ok(None),
            w => read(w).map(Some).ok_or_else(|| self.fail(expected, w)),
        }
    }

    fn anchor(&mut self) -> Result<Anchor, DescriptionTextError> {
        let w = self.word("a parent (b<i> or s<i>)")?;
        parse_anchor(w).ok_or_else(|| self.fail("a parent (b<i> or s<i>)", w))
    }

    fn body(&mut self, n: usize) -> Result<BodyDescription, DescriptionTextError> {
        let name = self.word("a body's name")?.to_string();
        let mass = self.number()?;
        let kind = match self.word("point or rigid")? {
            "point" => BodyKind::Point,
            "rigid" => BodyKind::Rigid {
                inertia: self.number()?,
            },
            w => return Err(self.fail("point or rigid", w)),
        };
        let (x, z, angle) = (self.number()?, self.number()?, self.number()?);
        let (dx, dz, dangle) = (self.numbers(n)?, self.numbers(n)?, self.numbers(n)?);
        let joint = match self.word("joint or -")? {
            "-" => None,
            "joint" => Some(self.joint()?),
            w => return Err(self.fail("joint or -", w)),
        };
        let support = self.optional("a support's index or -", |w| w.parse().ok())?;
        Ok(BodyDescription {
            name,
            mass,
            kind,
            x,
            z,
            angle,
            dx,
            dz,
            dangle,
            joint,
            support,
        })
    }

    fn joint(&mut self) -> Result<JointDescription, DescriptionTextError> {
        let name = self.word("a joint's name")?.to_string();
        let kind = match self.word("pin or slider")? {
            "pin" => JointKind::Pin,
            "slider" => JointKind::Slider,
            w => return Err(self.fail("pin or slider", w)),
        };
        let parent = self.anchor()?;
        let coordinate = self.index()?;
        let hx = self.optional("a number or -", |w| w.parse().ok())?;
        let hz = self.optional("a number or -", |w| w.parse().ok())?;
        Ok(JointDescription {
            name,
            kind,
            parent,
            coordinate,
            hinge: hx.zip(hz),
        })
    }

    fn element(&mut self, n: usize) -> Result<ElementDescription, DescriptionTextError> {
        let name = self.word("an element's name")?.to_string();
        let kind = match self.word("translational or torsional")? {
            "translational" => ElementKind::Translational,
            "torsional" => ElementKind::Torsional,
            w => return Err(self.fail("translational or torsional", w)),
        };
        let (constant, stretch) = (self.number()?, self.number()?);
        let gradient = self.numbers(n)?;
        let count = self.index()?;
        let reads = (0..count)
            .map(|_| {
                let w = self.word("a read (b<i>.x, s<i>.z, q<i>)")?;
                parse_read(w).ok_or_else(|| self.fail("a read (b<i>.x, s<i>.z, q<i>)", w))
            })
            .collect::<Result<_, _>>()?;
        Ok(ElementDescription {
            name,
            kind,
            constant,
            stretch,
            gradient,
            reads,
        })
    }
}

fn parse_anchor(w: &str) -> Option<Anchor> {
    let (kind, i) = w.split_at_checked(1)?;
    let i = i.parse().ok()?;
    match kind {
        "b" => Some(Anchor::Body(i)),
        "s" => Some(Anchor::Support(i)),
        _ => None,
    }
}

fn parse_read(w: &str) -> Option<Read> {
    if let Some(k) = w.strip_prefix('q') {
        return k.parse().ok().map(Read::Coordinate);
    }
    let (a, c) = w.split_once('.')?;
    let c = match c {
        "x" => Component::X,
        "z" => Component::Z,
        "angle" => Component::Angle,
        _ => return None,
    };
    Some(match parse_anchor(a)? {
        Anchor::Body(b) => Read::Body(b, c),
        Anchor::Support(s) => Read::Support(s, c),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Description {
        let body = |name: &str, joint, support| BodyDescription {
            name: name.into(),
            mass: 18.13,
            kind: BodyKind::Rigid { inertia: 0.1 / 3.0 },
            x: -0.0,
            z: f64::NAN,
            angle: 1e-300,
            dx: vec![1.0, 0.0],
            dz: vec![f64::INFINITY, f64::NEG_INFINITY],
            dangle: vec![0.0, -2.5],
            joint,
            support,
        };
        let joint = JointDescription {
            name: "hip".into(),
            kind: JointKind::Pin,
            parent: Anchor::Support(1),
            coordinate: 1,
            hinge: Some((0.25, -0.5)),
        };
        let element = |name: &str, kind| ElementDescription {
            name: name.into(),
            kind,
            constant: 209_860.0,
            stretch: 0.0,
            gradient: vec![1.0, std::f64::consts::PI],
            reads: vec![
                Read::Body(0, Component::Z),
                Read::Support(1, Component::Angle),
                Read::Coordinate(1),
            ],
        };
        Description {
            bodies: vec![
                body("legs", None, Some(0)),
                body("trunk", Some(joint), None),
            ],
            springs: vec![element("k1v", ElementKind::Translational)],
            dampers: vec![element("c1", ElementKind::Torsional)],
            supports: vec!["seat".into(), "floor".into()],
        }
    }

    /// Equal as data, NaN included (which `==` on f64 does not hold equal).
    fn same(a: &Description, b: &Description) -> bool {
        format!("{a:?}") == format!("{b:?}")
    }

    #[test]
    fn text_reads_back_bit_for_bit() {
        let d = sample();
        let back = Description::from_text(&d.to_text()).expect("reads back");
        assert!(same(&d, &back), "{d:?}\n{back:?}");
        assert_eq!(back.bodies[0].x.to_bits(), (-0.0f64).to_bits());
        assert_eq!(back.springs[0].gradient[1], std::f64::consts::PI);
    }

    #[test]
    fn an_empty_description_reads_back() {
        let d = Description::default();
        assert_eq!(Description::from_text(&d.to_text()), Ok(d));
    }

    #[test]
    fn a_damaged_text_names_the_word() {
        let text = sample().to_text();
        let e = Description::from_text(&text.replacen("rigid", "blob", 1)).unwrap_err();
        assert_eq!((e.expected, e.found.as_str()), ("point or rigid", "blob"));
        let words: Vec<&str> = text.split_whitespace().collect();
        assert_eq!(words[e.word], "rigid");
        let cut = words[..words.len() - 1].join(" ");
        let e = Description::from_text(&cut).unwrap_err();
        assert_eq!(e.found, "");
        let e = Description::from_text(&format!("{text} extra")).unwrap_err();
        assert_eq!(
            (e.expected, e.found.as_str()),
            ("the end of the text", "extra")
        );
        assert_eq!(e.word, words.len());
    }
}
