//! The picture of a model, drawn as hand-written SVG from the model's own description
//! ([`humanvib::Description`]): every body, spring, damper (a dashpot) and support the model
//! holds, where [`topology`] places them, undisplaced (the model diagram) or displaced
//! through the bodies' gradients by a mode shape (the mode-shape pictures). Nothing here
//! knows a model by name, so a user's model file draws like a built-in one. [`draw`] draws
//! the parts with the primitives of [`spring`], [`support`] and [`view`].

mod draw;
mod spring;
mod support;
mod topology;
mod view;

use std::fmt::Write as _;

use humanvib::description::{Anchor, Description, ElementDescription};

use super::escape;
use support::hatched;
use topology::{Layout, Point, Shape};
use view::{View, stub_line};

/// The largest displacement of any body in a mode-shape picture, m (drawing scale).
const MODE_AMPLITUDE: f64 = 0.075;

/// Sideways offsets tried, m, for an element that would run through a body or over another.
const LANES: [f64; 7] = [0.0, 0.07, -0.07, 0.14, -0.14, 0.21, -0.21];

/// A spring, a damper, or a spring with a damper beside it.
#[derive(Clone, Debug)]
struct Drawn {
    spring: Option<usize>,
    damper: Option<usize>,
}

/// The picture of a described model.
#[derive(Clone, Debug)]
pub struct Figure {
    d: Description,
    layout: Layout,
    radius: Vec<f64>,
    elements: Vec<Drawn>,
    /// Seen from the front (limbs side by side).
    pub frontal: bool,
}

/// Where an element is drawn: its two ends (m) and rigid stubs to draw with it.
struct Ends {
    p: Point,
    q: Point,
    stubs: Vec<(Point, Point)>,
}

impl Figure {
    /// The picture of the model `d` describes.
    pub fn new(d: &Description) -> Figure {
        let layout = Layout::new(d);
        let heaviest = d.bodies.iter().map(|b| b.mass).fold(0.0, f64::max);
        let radius = d
            .bodies
            .iter()
            .map(|b| {
                if heaviest > 0.0 {
                    0.018 + 0.03 * (b.mass / heaviest).sqrt()
                } else {
                    0.03
                }
            })
            .collect();
        // A damper reading what a spring reads is drawn beside it.
        let mut used = vec![false; d.dampers.len()];
        let mut elements: Vec<Drawn> = (0..d.springs.len())
            .map(|k| {
                let damper = (0..d.dampers.len())
                    .find(|&c| !used[c] && d.dampers[c].reads == d.springs[k].reads);
                if let Some(c) = damper {
                    used[c] = true;
                }
                Drawn {
                    spring: Some(k),
                    damper,
                }
            })
            .collect();
        elements.extend((0..d.dampers.len()).filter(|&c| !used[c]).map(|c| Drawn {
            spring: None,
            damper: Some(c),
        }));
        Figure {
            frontal: layout.limbs,
            d: d.clone(),
            layout,
            radius,
            elements,
        }
    }

    /// The names of the model's dampers, each drawn as a dashpot.
    pub fn damper_names(&self) -> Vec<&str> {
        self.d.dampers.iter().map(|c| c.name.as_str()).collect()
    }

    /// The element's description (its spring's, else its damper's).
    fn element(&self, e: &Drawn) -> &ElementDescription {
        match (e.spring, e.damper) {
            (Some(k), _) => &self.d.springs[k],
            (None, Some(c)) => &self.d.dampers[c],
            (None, None) => unreachable!("an element is a spring or a damper"),
        }
    }

    /// The bodies' centres and pins displaced by `q` (coordinates, SI; linearized).
    fn displaced(&self, q: &[f64]) -> (Vec<Point>, Vec<Option<Point>>) {
        let dot = |g: &[f64]| g.iter().zip(q).map(|(a, b)| a * b).sum::<f64>();
        let mut centres = Vec::with_capacity(self.d.bodies.len());
        let mut hinges = Vec::with_capacity(self.d.bodies.len());
        for (k, b) in self.d.bodies.iter().enumerate() {
            let (dx, dz, turn) = (dot(&b.dx), dot(&b.dz), dot(&b.dangle));
            let c = self.layout.centres[k];
            centres.push((c.0 + dx, c.1 + dz));
            // The centre moves with its pin and turns about it: dc = dh + turn (-r_z, r_x).
            hinges.push(self.layout.hinges[k].map(|h| {
                let (rx, rz) = (c.0 - h.0, c.1 - h.1);
                (h.0 + dx + turn * rz, h.1 + dz - turn * rx)
            }));
        }
        (centres, hinges)
    }

    /// The coordinates that move the bodies by at most [`MODE_AMPLITUDE`].
    fn scaled(&self, shape: &[f64]) -> Vec<f64> {
        let (rest, _) = self.displaced(&vec![0.0; shape.len()]);
        let (moved, _) = self.displaced(shape);
        let largest = rest
            .iter()
            .zip(&moved)
            .map(|(a, b)| (b.0 - a.0).hypot(b.1 - a.1))
            .fold(0.0, f64::max);
        let s = if largest > 0.0 {
            MODE_AMPLITUDE / largest
        } else {
            0.0
        };
        shape.iter().map(|v| v * s).collect()
    }

    /// The far end of a jointed body's rod: as far beyond its centre as its pin is before.
    fn rod(c: Point, h: Point) -> Point {
        (2.0 * c.0 - h.0, 2.0 * c.1 - h.1)
    }

    /// The box (m) holding the picture, `label` m to the right of bodies for names.
    fn bounds(&self, label: f64, margin: f64) -> (f64, f64, f64, f64) {
        let mut b = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        let mut add = |x: f64, z: f64| b = (b.0.min(x), b.1.max(x), b.2.min(z), b.3.max(z));
        for (k, c) in self.layout.centres.iter().enumerate() {
            let r = self.radius[k] + margin;
            add(c.0 - r, c.1 - r);
            add(c.0 + r + label, c.1 + r + 0.03);
            if let Some(h) = self.layout.hinges[k] {
                let e = Self::rod(*c, h);
                add(h.0, h.1);
                add(e.0 - margin, e.1 - margin);
                add(e.0 + margin, e.1 + margin);
            }
        }
        for s in &self.layout.supports {
            match *s {
                Shape::Level { z, x0, x1 } => {
                    add(x0 - 0.15, z - 0.08);
                    add(x1 + 0.25, z);
                }
                Shape::Wall { x, z0, z1 } => {
                    add(x - 0.1, z0);
                    add(x, z1);
                }
                Shape::Mount { x, z } => {
                    add(x - 0.08, z);
                    add(x + 0.08, z + 0.06);
                }
            }
        }
        if !b.0.is_finite() {
            return (-0.5, 0.5, -0.1, 1.0);
        }
        (b.0 - 0.05, b.1 + 0.05, b.2 - 0.05, b.3 + 0.05)
    }

    /// The model's diagram: supports, springs and dampers, bodies with their names.
    pub fn diagram_svg(&self, title: &str) -> String {
        let view = View::new(self.bounds(0.3, 0.0), 390.0);
        let mut s = view.open(title, "diagram");
        self.draw_supports(&mut s, &view);
        let centres = &self.layout.centres;
        let mut used: Vec<(Point, Point)> = Vec::new();
        for e in &self.elements {
            self.draw_element(&mut s, &view, e, &mut used);
        }
        self.draw_rods(&mut s, &view, centres, &self.layout.hinges, "#555");
        for (k, b) in self.d.bodies.iter().enumerate() {
            let (x, y) = view.px(centres[k]);
            let r = self.radius[k] * view.scale;
            let _ = write!(s, r##"<g data-body="{}">"##, escape(&b.name));
            if b.support.is_some() {
                let _ = write!(
                    s,
                    r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" class="mass"/>"##,
                    x - 1.6 * r,
                    y - r,
                    3.2 * r,
                    2.0 * r
                );
            } else {
                let _ = write!(
                    s,
                    r##"<circle cx="{x:.1}" cy="{y:.1}" r="{r:.1}" class="mass"/>"##
                );
            }
            let _ = write!(
                s,
                r##"<text x="{:.1}" y="{:.1}" class="body-label">{}</text></g>"##,
                x + 1.6 * r + 3.0,
                y - r - 1.0,
                escape(&b.name.replace('_', " "))
            );
        }
        s.push_str("</svg>");
        s
    }

    /// The picture at rest (grey) and displaced by `shape` (coloured), with the supports.
    pub fn mode_svg(&self, shape: &[f64], title: &str) -> String {
        let view = View::new(self.bounds(0.0, MODE_AMPLITUDE), 165.0);
        let mut s = view.open(title, "mode");
        self.draw_supports(&mut s, &view);
        let rest = self.displaced(&vec![0.0; shape.len()]);
        let moved = self.displaced(&self.scaled(shape));
        let mut links: Vec<(usize, usize)> = Vec::new();
        for e in &self.elements {
            let ends = self.element(e).ends();
            if let [Anchor::Body(a), Anchor::Body(b), ..] = ends[..]
                && !links.contains(&(a, b))
                && !links.contains(&(b, a))
            {
                links.push((a, b));
            }
        }
        for ((centres, hinges), colour, class) in
            [(&rest, "#bbb", "rest"), (&moved, "#c0392b", "moved")]
        {
            for &(a, b) in &links {
                let (x1, y1) = view.px(centres[a]);
                let (x2, y2) = view.px(centres[b]);
                let _ = write!(
                    s,
                    r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="2"/>"##
                );
            }
            self.draw_rods(&mut s, &view, centres, hinges, colour);
            for (k, c) in centres.iter().enumerate() {
                let (x, y) = view.px(*c);
                let _ = write!(
                    s,
                    r##"<circle cx="{x:.1}" cy="{y:.1}" r="{:.1}" class="{class}"/>"##,
                    (self.radius[k] * view.scale).max(3.0)
                );
            }
        }
        s.push_str("</svg>");
        s
    }

    /// Jointed bodies' rods from their pins through their centres, the pins, and a stub from
    /// a parent drawn apart from its pin.
    fn draw_rods(
        &self,
        s: &mut String,
        view: &View,
        centres: &[Point],
        hinges: &[Option<Point>],
        colour: &str,
    ) {
        for (k, b) in self.d.bodies.iter().enumerate() {
            let (Some(j), Some(h)) = (&b.joint, hinges[k]) else {
                continue;
            };
            let (x1, y1) = view.px(h);
            let (x2, y2) = view.px(Self::rod(centres[k], h));
            let _ = write!(
                s,
                r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="2"/>"##
            );
            if let Anchor::Body(p) = j.parent {
                let (px, py) = view.px(centres[p]);
                let _ = write!(
                    s,
                    r##"<line x1="{px:.1}" y1="{py:.1}" x2="{x1:.1}" y2="{y1:.1}" stroke="{colour}" stroke-width="2"/>"##
                );
            }
            let _ = write!(
                s,
                r##"<circle cx="{x1:.1}" cy="{y1:.1}" r="2.5" fill="#fff" stroke="{colour}"/>"##
            );
        }
    }

    /// The supports: hatched surfaces and mounts with their names.
    fn draw_supports(&self, s: &mut String, view: &View) {
        for (name, shape) in self.d.supports.iter().zip(&self.layout.supports) {
            let _ = write!(s, r##"<g data-support="{}">"##, escape(name));
            let (a, label, rotate) = match *shape {
                Shape::Level { z, x0, x1 } => {
                    let a = view.px((x0, z));
                    hatched(s, a, view.px((x1, z)), (0.0, 1.0));
                    (a, (a.0, a.1 + 16.0), false)
                }
                Shape::Wall { x, z0, z1 } => {
                    let a = view.px((x, z0));
                    hatched(s, view.px((x, z1)), a, (-1.0, 0.0));
                    (a, (a.0 - 12.0, a.1), true)
                }
                Shape::Mount { x, z } => {
                    let a = view.px((x - 0.06, z + 0.04));
                    hatched(s, a, view.px((x + 0.06, z + 0.04)), (0.0, -1.0));
                    stub_line(s, view, (x, z + 0.04), (x, z));
                    (a, (a.0, a.1 - 12.0), false)
                }
            };
            let _ = a;
            let transform = if rotate {
                format!(
                    r##" transform="rotate(-90 {:.1} {:.1})""##,
                    label.0, label.1
                )
            } else {
                String::new()
            };
            let _ = write!(
                s,
                r##"<text x="{:.1}" y="{:.1}" class="support-label"{transform}>{}</text></g>"##,
                label.0,
                label.1,
                escape(name)
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Figure;
    use humanvib::Model;

    /// Every spring the model's info names is drawn once as a zigzag (or a coil), every
    /// damper once as a dashpot, every body and support once.
    fn assert_complete(model: &dyn Model) {
        let info = model.info();
        let d = model.describe();
        let figure = Figure::new(&d);
        let svg = figure.diagram_svg("test");
        let count = |pattern: &str| svg.matches(pattern).count();
        for name in info.springs.iter() {
            assert_eq!(
                count(&format!(r#"data-spring="{name}""#)),
                1,
                "{}: spring {name}",
                info.name
            );
        }
        assert_eq!(
            count(r#"class="spring""#),
            info.springs.len(),
            "{}",
            info.name
        );
        for c in &d.dampers {
            assert_eq!(count(&format!(r#"data-damper="{}""#, c.name)), 1);
        }
        assert_eq!(count(r#"class="damper""#), d.dampers.len(), "{}", info.name);
        assert_eq!(count("<g data-body="), d.bodies.len(), "{}", info.name);
        for name in info.supports.iter() {
            assert_eq!(count(&format!(r#"data-support="{name}""#)), 1);
        }
        assert!(!svg.contains("NaN"), "{}", info.name);
        let modes = model.linear_system().modes().expect("modes");
        for mode in &modes.modes {
            let svg = figure.mode_svg(mode.shape.as_slice(), "mode");
            assert_eq!(svg.matches(r#"class="moved""#).count(), d.bodies.len());
            assert!(!svg.contains("NaN"), "{}", info.name);
        }
    }

    #[test]
    fn every_builtin_model_is_drawn_whole() {
        for model in humanvib_models::builtin() {
            assert_complete(model);
        }
    }

    #[test]
    fn a_user_model_file_is_drawn_whole() {
        let text = r#"
            /// A mass on a spring and a damper, with a pendulum held by a torsional spring.
            pub model Rig {
                parameters { m = 10 kg; k = 5 kN/m; c = 40 N*s/m; mp = 1 kg; l = 30 cm; kt = 50 N*m/rad; }
                gravity 9.81 m/s^2 along -z;
                coordinates { z, th: angle }
                supports { ground }
                bodies { cart: point(m) at (0 m, z); bob: point(mp); }
                joints { hang: pin(th) from cart to bob, centre (0 m, -l); }
                springs { k: cart.z - ground.z; kt: bob.angle - cart.angle; }
                dampers { c: cart.z - ground.z; }
            }"#;
        let models = humanvib::model_file::from_str(text, "rig.hvm").expect("the file compiles");
        assert_complete(&models[0]);
        let svg = Figure::new(&models[0].describe()).diagram_svg("rig");
        // The pendulum's pin is drawn (a white circle), at its real length below the cart.
        assert!(svg.contains(r##"fill="#fff""##));
    }
}
