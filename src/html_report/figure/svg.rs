//! The two pictures of a model: its diagram (supports, springs and dampers, named bodies)
//! and a mode shape (the stick figure at rest and displaced).

use std::fmt::Write as _;

use super::super::markup::escape;
use super::parts::{Figure, Hinge, MODE_AMPLITUDE, Motion, Point};
use super::view::View;

impl Figure {
    /// The model's diagram: supports, springs and dampers, bodies with their names.
    pub fn diagram_svg(&self, title: &str) -> String {
        let q = vec![0.0; self.dof()];
        let view = View::new(self.bounds(0.3, 0.0), 390.0);
        let mut s = view.open(title, "diagram");
        self.draw_supports(&mut s, &view);
        let (centres, hinges) = self.positions(&q);
        self.draw_rigid(&mut s, &view);
        for spring in &self.springs {
            self.draw_spring(&mut s, &view, spring, &centres);
        }
        self.draw_arms(&mut s, &view, &centres, &hinges, "#555", 2.0);
        for (body, c) in self.bodies.iter().zip(&centres) {
            let (x, y) = view.px(*c);
            let _ = write!(
                s,
                r##"<circle cx="{x:.1}" cy="{y:.1}" r="{:.1}" class="mass"/>"##,
                body.radius * view.scale
            );
            let _ = write!(
                s,
                r##"<text x="{:.1}" y="{:.1}" class="body-label">{}</text>"##,
                x + body.radius * view.scale + 3.0,
                y - body.radius * view.scale - 1.0,
                escape(&body.label)
            );
        }
        s.push_str("</svg>");
        s
    }

    /// The stick figure at rest (grey) and displaced by `shape` (coloured), with the supports.
    pub fn mode_svg(&self, shape: &[f64], title: &str) -> String {
        let view = View::new(self.bounds(0.0, MODE_AMPLITUDE), 165.0);
        let mut s = view.open(title, "mode");
        self.draw_supports(&mut s, &view);
        let (rest, rest_hinges) = self.positions(&vec![0.0; shape.len()]);
        let (moved, moved_hinges) = self.positions(&self.scaled_shape(shape));
        for (centres, hinges, colour, class) in [
            (&rest, &rest_hinges, "#bbb", "rest"),
            (&moved, &moved_hinges, "#c0392b", "moved"),
        ] {
            for (a, b) in &self.links {
                let (x1, y1) = view.px(centres[*a]);
                let (x2, y2) = view.px(centres[*b]);
                let _ = write!(
                    s,
                    r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="2"/>"##
                );
            }
            self.draw_arms(&mut s, &view, centres, hinges, colour, 2.0);
            for (body, c) in self.bodies.iter().zip(centres.iter()) {
                let (x, y) = view.px(*c);
                let _ = write!(
                    s,
                    r##"<circle cx="{x:.1}" cy="{y:.1}" r="{:.1}" class="{class}"/>"##,
                    (body.radius * view.scale).max(3.0)
                );
            }
        }
        s.push_str("</svg>");
        s
    }

    /// The arms' rods from their hinges to their far ends, and the hinge pins.
    fn draw_arms(
        &self,
        s: &mut String,
        view: &View,
        centres: &[Point],
        hinges: &[Option<Point>],
        colour: &str,
        width: f64,
    ) {
        for (i, body) in self.bodies.iter().enumerate() {
            let (Motion::Pendulum { hinge, .. }, Some(h)) = (&body.motion, hinges[i]) else {
                continue;
            };
            let c = centres[i];
            let end = (2.0 * c.0 - h.0, 2.0 * c.1 - h.1);
            let (x1, y1) = view.px(h);
            let (x2, y2) = view.px(end);
            let _ = write!(
                s,
                r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="{width}"/>"##
            );
            if let Hinge::Offset(b, _) = hinge {
                let (bx, by) = view.px(centres[*b]);
                let _ = write!(
                    s,
                    r##"<line x1="{bx:.1}" y1="{by:.1}" x2="{x1:.1}" y2="{y1:.1}" stroke="{colour}" stroke-width="{width}"/>"##
                );
            }
            let _ = write!(
                s,
                r##"<circle cx="{x1:.1}" cy="{y1:.1}" r="2.5" fill="#fff" stroke="{colour}"/>"##
            );
        }
    }
}
