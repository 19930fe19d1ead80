//! The mapping from world metres to SVG pixels, and the drawing primitives every part of a
//! picture uses: rigid lines and unit vectors.

use std::fmt::Write as _;

use super::super::markup::escape;
/// World coordinates, metres: `x` forward, `z` up.
pub(super) type Point = (f64, f64);

/// The mapping from world metres to SVG pixels.
pub(super) struct View {
    /// Pixels per metre.
    pub(super) scale: f64,
    x0: f64,
    z1: f64,
    width: f64,
    pub(super) height: f64,
}

impl View {
    /// A view of the box `(x0, x1, z0, z1)` (m) at `scale` pixels per metre.
    pub(super) fn new((x0, x1, z0, z1): (f64, f64, f64, f64), scale: f64) -> View {
        View {
            scale,
            x0,
            z1,
            width: (x1 - x0) * scale,
            height: (z1 - z0) * scale,
        }
    }

    /// Pixels of a world point.
    pub(super) fn px(&self, p: Point) -> (f64, f64) {
        ((p.0 - self.x0) * self.scale, (self.z1 - p.1) * self.scale)
    }

    /// The opening `<svg>` tag with a title.
    pub(super) fn open(&self, title: &str, class: &str) -> String {
        format!(
            r##"<svg xmlns="http://www.w3.org/2000/svg" class="{class}" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" role="img"><title>{}</title>"##,
            escape(title),
            w = self.width,
            h = self.height
        )
    }
}

/// A rigid connecting line between two world points.
pub(super) fn stub_line(s: &mut String, view: &View, a: Point, b: Point) {
    let (x1, y1) = view.px(a);
    let (x2, y2) = view.px(b);
    let _ = write!(
        s,
        r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" class="rigid"/>"##
    );
}

/// The unit vector along `v` (zero stays zero).
pub(super) fn unit(v: (f64, f64)) -> (f64, f64) {
    let n = v.0.hypot(v.1);
    if n > 0.0 {
        (v.0 / n, v.1 / n)
    } else {
        (0.0, 0.0)
    }
}
