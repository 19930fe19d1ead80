//! Springs and dampers: a zigzag, a dashpot beside it where the model has a damper, the
//! spring's name, and how each end meets a body or a support.

use std::fmt::Write as _;

use super::super::markup::escape;
use super::parts::{Axis, End, Figure, Point, Spring, SupportShape};
use super::support::hatched;
use super::view::{View, stub_line, unit};

impl Figure {
    /// One spring (and its damper) between its ends, with its name.
    pub(super) fn draw_spring(
        &self,
        s: &mut String,
        view: &View,
        spring: &Spring,
        centres: &[Point],
    ) {
        let a = centres[spring.a];
        let ra = self.bodies[spring.a].radius;
        let (p, q, stub) = match spring.b {
            End::Body(b) => {
                let c = centres[b];
                let rb = self.bodies[b].radius;
                let (ux, uz) = unit((c.0 - a.0, c.1 - a.1));
                let off = (spring.lane * uz, -spring.lane * ux);
                let pa = (a.0 + off.0, a.1 + off.1);
                let pb = (c.0 + off.0, c.1 + off.1);
                let start = if spring.lane == 0.0 { ra } else { 0.02 };
                let end = if spring.lane == 0.0 { rb } else { 0.02 };
                stub_line(s, view, a, pa);
                stub_line(s, view, c, pb);
                (
                    (pa.0 + ux * start, pa.1 + uz * start),
                    (pb.0 - ux * end, pb.1 - uz * end),
                    None,
                )
            }
            End::Support(k) => self.support_end(s, view, spring, a, ra, self.supports[k].shape),
        };
        if let Some((from, to)) = stub {
            stub_line(s, view, from, to);
        }
        let (p, q) = (view.px(p), view.px(q));
        if spring.damper {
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
        } else {
            zigzag(s, p, q);
        }
        let mid = ((p.0 + q.0) / 2.0, (p.1 + q.1) / 2.0);
        let (ux, uy) = unit((q.0 - p.0, q.1 - p.1));
        let side = if spring.damper { 15.0 } else { 9.0 };
        // A spring drawn beside another between the same bodies, on its right: its name on
        // the right too, clear of the other's.
        let side = if spring.lane < 0.0 && matches!(spring.b, End::Body(_)) {
            -side
        } else {
            side
        };
        let (lx, ly) = (mid.0 - uy * side, mid.1 + ux * side);
        let anchor = if -uy * side >= 0.0 { "start" } else { "end" };
        let _ = write!(
            s,
            r##"<text x="{lx:.1}" y="{:.1}" class="spring-label" text-anchor="{anchor}">{}</text>"##,
            ly + 3.0,
            escape(&spring.name)
        );
    }

    /// The ends of a spring from body centre `a` to a support, and a rigid stub to draw.
    fn support_end(
        &self,
        s: &mut String,
        view: &View,
        spring: &Spring,
        a: Point,
        ra: f64,
        shape: SupportShape,
    ) -> (Point, Point, Option<(Point, Point)>) {
        match (shape, spring.axis) {
            (SupportShape::Level { z, .. }, Axis::Z) => {
                let x = a.0 + spring.lane;
                ((x, a.1 - ra), (x, z), None)
            }
            (SupportShape::Level { z, side, .. }, Axis::X) => {
                // A post standing on the support with a hatched stop at the body's height.
                let zb = a.1 + spring.lane;
                let x = a.0 + side * 0.2;
                stub_line(s, view, (x, z), (x, zb - 0.05));
                let top = view.px((x, zb + 0.05));
                let bottom = view.px((x, zb - 0.05));
                let normal = (side, 0.0);
                hatched(s, top, bottom, normal);
                let start = (a.0 + side * ra, zb);
                let from = if spring.lane == 0.0 {
                    None
                } else {
                    Some((a, start))
                };
                (start, (x, zb), from)
            }
            (SupportShape::Wall { x, .. }, Axis::X) => {
                let zb = a.1 + spring.lane;
                let side = if a.0 > x { -1.0 } else { 1.0 };
                (
                    (a.0 + side * ra, zb),
                    (x, zb),
                    Some((a, (a.0 + side * ra, zb))),
                )
            }
            (SupportShape::Wall { x, .. }, Axis::Z) => {
                // A ledge from the wall below the body; the spring from it up to an arm
                // from the body.
                let ledge_z = a.1 - 0.17;
                let xs = x + 0.11;
                let l0 = view.px((x, ledge_z));
                let l1 = view.px((xs + 0.04, ledge_z));
                hatched(s, l0, l1, (0.0, 1.0));
                let arm_z = a.1 - 0.04;
                ((xs, ledge_z), (xs, arm_z), Some((a, (xs, arm_z))))
            }
        }
    }
}

/// A spring's zigzag from `p` to `q` (pixels).
pub(super) fn zigzag(s: &mut String, p: (f64, f64), q: (f64, f64)) {
    let length = (q.0 - p.0).hypot(q.1 - p.1);
    let (ux, uy) = unit((q.0 - p.0, q.1 - p.1));
    let (nx, ny) = (-uy, ux);
    let lead = (length * 0.2).min(8.0);
    let teeth = 8;
    let pitch = (length - 2.0 * lead) / teeth as f64;
    let amplitude = 5.0;
    let mut d = format!("M{:.1},{:.1}", p.0, p.1);
    let at = |t: f64, side: f64| (p.0 + ux * t + nx * side, p.1 + uy * t + ny * side);
    let (x, y) = at(lead, 0.0);
    let _ = write!(d, "L{x:.1},{y:.1}");
    for i in 0..teeth {
        let side = if i % 2 == 0 { amplitude } else { -amplitude };
        let (x, y) = at(lead + pitch * (i as f64 + 0.5), side);
        let _ = write!(d, "L{x:.1},{y:.1}");
    }
    let (x, y) = at(length - lead, 0.0);
    let _ = write!(d, "L{x:.1},{y:.1}L{:.1},{:.1}", q.0, q.1);
    let _ = write!(s, r##"<path d="{d}" class="spring"/>"##);
}

/// A dashpot from `p` to `q` (pixels): a rod with a piston into a cylinder.
pub(super) fn dashpot(s: &mut String, p: (f64, f64), q: (f64, f64)) {
    let length = (q.0 - p.0).hypot(q.1 - p.1);
    let (ux, uy) = unit((q.0 - p.0, q.1 - p.1));
    let (nx, ny) = (-uy, ux);
    let at = |t: f64, side: f64| (p.0 + ux * t + nx * side, p.1 + uy * t + ny * side);
    let w = 5.0;
    let (c0, piston, c1) = (length * 0.35, length * 0.5, length * 0.65);
    let pts = [
        at(0.0, 0.0),
        at(piston, 0.0),
        at(piston, -w + 1.5),
        at(piston, w - 1.5),
        at(c0, -w),
        at(c1, -w),
        at(c1, w),
        at(c0, w),
        at(c1, 0.0),
        at(length, 0.0),
    ];
    let _ = write!(
        s,
        r##"<path d="M{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}L{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}" class="damper"/>"##,
        pts[0].0,
        pts[0].1,
        pts[1].0,
        pts[1].1,
        pts[2].0,
        pts[2].1,
        pts[3].0,
        pts[3].1,
        pts[4].0,
        pts[4].1,
        pts[5].0,
        pts[5].1,
        pts[6].0,
        pts[6].1,
        pts[7].0,
        pts[7].1,
        pts[8].0,
        pts[8].1,
        pts[9].0,
        pts[9].1
    );
}
