//! Supports: a hatched ground line.

use std::fmt::Write as _;

use super::view::unit;

/// A hatched ground line from `a` to `b` (pixels), the hatching on the side `normal`.
pub(super) fn hatched(s: &mut String, a: (f64, f64), b: (f64, f64), normal: (f64, f64)) {
    let _ = write!(
        s,
        r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" class="ground"/>"##,
        a.0, a.1, b.0, b.1
    );
    let length = (b.0 - a.0).hypot(b.1 - a.1);
    let (ux, uy) = unit((b.0 - a.0, b.1 - a.1));
    let steps = (length / 7.0).floor() as usize;
    let mut d = String::new();
    for i in 0..=steps {
        let t = i as f64 * 7.0;
        let (x, y) = (a.0 + ux * t, a.1 + uy * t);
        let _ = write!(
            d,
            "M{x:.1},{y:.1}l{:.1},{:.1}",
            normal.0 * 6.0 - ux * 5.0,
            normal.1 * 6.0 - uy * 5.0
        );
    }
    let _ = write!(s, r##"<path d="{d}" class="hatch"/>"##);
}
