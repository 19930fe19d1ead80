//! Drawing one spring, damper or spring-and-damper pair of a described model between its
//! ends: straight between bodies (beside them when the straight line would cross a body or
//! another element), down to a level, across to a wall or a post, and as a coil at a pin
//! for a torsional one.

use std::fmt::Write as _;

use humanvib::description::{Anchor, Component, ElementKind};

use super::super::escape;
use super::spring::{dashpot, zigzag};
use super::support::hatched;
use super::topology::{Point, Shape};
use super::view::{View, stub_line, unit};
use super::{Drawn, Ends, Figure, LANES};

/// Distance from point `c` to the segment `p`-`q`.
fn distance(c: Point, p: Point, q: Point) -> f64 {
    let (vx, vz) = (q.0 - p.0, q.1 - p.1);
    let l2 = vx * vx + vz * vz;
    let t = if l2 > 0.0 {
        (((c.0 - p.0) * vx + (c.1 - p.1) * vz) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (c.0 - p.0 - t * vx).hypot(c.1 - p.1 - t * vz)
}

/// Whether two points are one.
fn near(a: Point, b: Point) -> bool {
    (a.0 - b.0).hypot(a.1 - b.1) < 1e-3
}

impl Figure {
    /// The first lane whose segment from `a` to `b` crosses no other body and no element
    /// drawn before; `sideways` skips the straight line (an x element between stacked bodies).
    fn lane(
        &self,
        a: Point,
        b: Point,
        skip: &[Point],
        used: &[(Point, Point)],
        sideways: bool,
    ) -> f64 {
        let (ux, uz) = unit((b.0 - a.0, b.1 - a.1));
        for &lane in LANES.iter().skip(usize::from(sideways)) {
            let off = (lane * uz, -lane * ux);
            let (p, q) = ((a.0 + off.0, a.1 + off.1), (b.0 + off.0, b.1 + off.1));
            let crosses = self.layout.centres.iter().enumerate().any(|(k, c)| {
                !skip.iter().any(|s| near(*s, *c)) && distance(*c, p, q) < self.radius[k] + 0.01
            });
            // Over a segment drawn before: either one's middle on the other.
            let middle = |a: Point, b: Point| ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0);
            let overlaps = used.iter().any(|(u, v)| {
                distance(middle(p, q), *u, *v) < 0.01 || distance(middle(*u, *v), p, q) < 0.01
            });
            if !crosses && !overlaps {
                return lane;
            }
        }
        LANES[LANES.len() - 1]
    }

    /// Where an element between a body and an anchor is drawn.
    fn ends(
        &self,
        s: &mut String,
        view: &View,
        body: usize,
        other: Anchor,
        c: Component,
        used: &mut Vec<(Point, Point)>,
    ) -> Ends {
        let a = self.layout.centres[body];
        let ra = self.radius[body];
        match other {
            Anchor::Body(b) => {
                let cb = self.layout.centres[b];
                let rb = self.radius[b];
                let stacked = (cb.0 - a.0).abs() < (cb.1 - a.1).abs();
                let sideways = (c == Component::X && stacked) || (c == Component::Z && !stacked);
                let lane = self.lane(a, cb, &[a, cb], used, sideways);
                let (ux, uz) = unit((cb.0 - a.0, cb.1 - a.1));
                let off = (lane * uz, -lane * ux);
                let (pa, pb) = ((a.0 + off.0, a.1 + off.1), (cb.0 + off.0, cb.1 + off.1));
                used.push((pa, pb));
                let (start, end) = if lane == 0.0 { (ra, rb) } else { (0.0, 0.0) };
                Ends {
                    p: (pa.0 + ux * start, pa.1 + uz * start),
                    q: (pb.0 - ux * end, pb.1 - uz * end),
                    stubs: if lane == 0.0 {
                        Vec::new()
                    } else {
                        vec![(a, pa), (cb, pb)]
                    },
                }
            }
            Anchor::Support(k) => {
                self.support_ends(s, view, a, ra, self.layout.supports[k], c, used)
            }
        }
    }

    /// Where an element from a body at `a` (radius `ra`) to a support is drawn.
    #[allow(clippy::too_many_arguments)]
    fn support_ends(
        &self,
        s: &mut String,
        view: &View,
        a: Point,
        ra: f64,
        shape: Shape,
        c: Component,
        used: &mut Vec<(Point, Point)>,
    ) -> Ends {
        match (shape, c) {
            (Shape::Level { z, .. }, Component::X) => {
                // A post standing on the level with a hatched stop at the body's height, on
                // the side clear of the other bodies.
                let crowded = self
                    .layout
                    .centres
                    .iter()
                    .any(|c| c.0 > a.0 + 1e-3 && c.0 < a.0 + 0.35 && (c.1 - a.1).abs() < 0.05);
                let side = if crowded { -1.0 } else { 1.0 };
                let x = a.0 + side * 0.2;
                stub_line(s, view, (x, z), (x, a.1 - 0.05));
                hatched(
                    s,
                    view.px((x, a.1 + 0.05)),
                    view.px((x, a.1 - 0.05)),
                    (side, 0.0),
                );
                Ends {
                    p: (a.0 + side * ra, a.1),
                    q: (x, a.1),
                    stubs: Vec::new(),
                }
            }
            (Shape::Level { z, .. }, _) => {
                let lane = self.lane((a.0, a.1), (a.0, z), &[a], used, false);
                used.push(((a.0 + lane, a.1), (a.0 + lane, z)));
                let start = if lane == 0.0 { a.1 - ra } else { a.1 };
                Ends {
                    p: (a.0 + lane, start),
                    q: (a.0 + lane, z),
                    stubs: if lane == 0.0 {
                        Vec::new()
                    } else {
                        vec![(a, (a.0 + lane, a.1))]
                    },
                }
            }
            (Shape::Wall { x, .. }, Component::X) => {
                let side = if a.0 > x { -1.0 } else { 1.0 };
                Ends {
                    p: (a.0 + side * ra, a.1 + 0.02),
                    q: (x, a.1 + 0.02),
                    stubs: vec![(a, (a.0 + side * ra, a.1 + 0.02))],
                }
            }
            (Shape::Wall { x, .. }, _) => {
                // A ledge from the wall below the body; the element up to an arm from it.
                let ledge = a.1 - 0.17;
                let xs = x + 0.11;
                hatched(
                    s,
                    view.px((x, ledge)),
                    view.px((xs + 0.04, ledge)),
                    (0.0, 1.0),
                );
                let arm = a.1 - 0.04;
                Ends {
                    p: (xs, ledge),
                    q: (xs, arm),
                    stubs: vec![(a, (xs, arm))],
                }
            }
            (Shape::Mount { x, z }, _) => Ends {
                p: a,
                q: (x, z),
                stubs: Vec::new(),
            },
        }
    }

    /// One spring, damper or pair with its name, in a group that names what it draws.
    pub(super) fn draw_element(
        &self,
        s: &mut String,
        view: &View,
        e: &Drawn,
        used: &mut Vec<(Point, Point)>,
    ) {
        let desc = self.element(e);
        let names: Vec<&str> = [
            e.spring.map(|k| &self.d.springs[k]),
            e.damper.map(|c| &self.d.dampers[c]),
        ]
        .into_iter()
        .flatten()
        .map(|x| x.name.as_str())
        .collect();
        let mut open = String::new();
        if let Some(k) = e.spring {
            let _ = write!(
                open,
                r##" data-spring="{}""##,
                escape(&self.d.springs[k].name)
            );
        }
        if let Some(c) = e.damper {
            let _ = write!(
                open,
                r##" data-damper="{}""##,
                escape(&self.d.dampers[c].name)
            );
        }
        // What the element is, in words, for a reader hovering over it: a zigzag is a spring,
        // a dashpot a damper.
        let what: Vec<String> = [
            e.spring
                .map(|k| format!("spring {}", self.d.springs[k].name)),
            e.damper
                .map(|c| format!("dashpot (damper) {}", self.d.dampers[c].name)),
        ]
        .into_iter()
        .flatten()
        .collect();
        let _ = write!(s, "<g{open}><title>{}</title>", escape(&what.join(", ")));
        let ends = desc.ends();
        let torsional =
            desc.kind == ElementKind::Torsional || desc.component() == Some(Component::Angle);
        let body = ends.iter().find_map(|a| match a {
            Anchor::Body(b) => Some(*b),
            Anchor::Support(_) => None,
        });
        match (torsional, body, ends.len()) {
            (true, Some(b), _) | (false, Some(b), 1) => {
                self.draw_coil(s, view, b, &names.join(", "))
            }
            (false, Some(b), _) => {
                let other = ends
                    .iter()
                    .copied()
                    .find(|a| *a != Anchor::Body(b))
                    .unwrap_or(Anchor::Body(b));
                let c = desc.component().unwrap_or(Component::Z);
                let at = self.ends(s, view, b, other, c, used);
                for (from, to) in &at.stubs {
                    stub_line(s, view, *from, *to);
                }
                let (p, q) = (view.px(at.p), view.px(at.q));
                self.draw_pair(s, p, q, e);
                let mid = ((p.0 + q.0) / 2.0, (p.1 + q.1) / 2.0);
                let (ux, uy) = unit((q.0 - p.0, q.1 - p.1));
                let side = if e.spring.is_some() && e.damper.is_some() {
                    15.0
                } else {
                    9.0
                };
                let (lx, ly) = (mid.0 - uy * side, mid.1 + ux * side);
                let anchor = if -uy * side >= 0.0 { "start" } else { "end" };
                let _ = write!(
                    s,
                    r##"<text x="{lx:.1}" y="{:.1}" class="spring-label" text-anchor="{anchor}">{}</text>"##,
                    ly + 3.0,
                    escape(&names.join(", "))
                );
            }
            // Between supports only, or reading coordinates only: its name by the first support.
            _ => {
                let _ = write!(
                    s,
                    r##"<text x="4" y="{:.1}" class="spring-label">{}</text>"##,
                    view.height - 4.0,
                    escape(&names.join(", "))
                );
            }
        }
        s.push_str("</g>");
    }

    /// A zigzag, a dashpot, or both side by side between bars, from `p` to `q` (pixels).
    fn draw_pair(&self, s: &mut String, p: (f64, f64), q: (f64, f64), e: &Drawn) {
        match (e.spring, e.damper) {
            (Some(_), Some(_)) => {
                let (ux, uy) = unit((q.0 - p.0, q.1 - p.1));
                let n = (-uy * 7.0, ux * 7.0);
                let bar = |c: (f64, f64)| ((c.0 - n.0, c.1 - n.1), (c.0 + n.0, c.1 + n.1));
                let (p1, p2) = bar(p);
                let (q1, q2) = bar(q);
                let _ = write!(
                    s,
                    r##"<path d="M{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}" class="rigid"/>"##,
                    p1.0, p1.1, p2.0, p2.1, q1.0, q1.1, q2.0, q2.1
                );
                zigzag(s, p1, q1);
                dashpot(s, p2, q2);
            }
            (Some(_), None) => zigzag(s, p, q),
            _ => dashpot(s, p, q),
        }
    }

    /// A torsional element: a coil around the body's pin (or its centre), with its name.
    fn draw_coil(&self, s: &mut String, view: &View, body: usize, name: &str) {
        let at = self.layout.hinges[body].unwrap_or(self.layout.centres[body]);
        let (cx, cy) = view.px(at);
        let mut d = String::new();
        for i in 0..=36 {
            let t = f64::from(i) / 36.0 * 3.0 * std::f64::consts::PI;
            let r = 4.0 + 2.2 * t;
            let (x, y) = (cx + r * t.cos(), cy - r * t.sin());
            let _ = write!(d, "{}{x:.1},{y:.1}", if i == 0 { "M" } else { "L" });
        }
        let _ = write!(s, r##"<path d="{d}" class="spring"/>"##);
        let _ = write!(
            s,
            r##"<text x="{:.1}" y="{:.1}" class="spring-label">{}</text>"##,
            cx + 26.0,
            cy - 8.0,
            escape(name)
        );
    }
}
