//! The drawing of springs and dampers: a zigzag and a dashpot between two points.

use std::fmt::Write as _;

use super::view::unit;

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
