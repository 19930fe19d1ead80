//! Supports: hatched ground lines and walls with their names, and bodies resting rigidly on
//! them.

use std::fmt::Write as _;

use super::super::markup::escape;
use super::parts::{Figure, SupportShape};
use super::view::{View, unit};

impl Figure {
    /// The supports: hatched ground lines with their names.
    pub(super) fn draw_supports(&self, s: &mut String, view: &View) {
        for support in &self.supports {
            match support.shape {
                SupportShape::Level { z, x0, x1, .. } => {
                    let a = view.px((x0, z));
                    let b = view.px((x1, z));
                    hatched(s, a, b, (0.0, 1.0));
                    let _ = write!(
                        s,
                        r##"<text x="{:.1}" y="{:.1}" class="support-label">{}</text>"##,
                        a.0,
                        a.1 + 16.0,
                        escape(&support.name)
                    );
                }
                SupportShape::Wall { x, z0, z1 } => {
                    let a = view.px((x, z0));
                    let b = view.px((x, z1));
                    hatched(s, b, a, (-1.0, 0.0));
                    let _ = write!(
                        s,
                        r##"<text x="{:.1}" y="{:.1}" class="support-label" transform="rotate(-90 {:.1} {:.1})">{}</text>"##,
                        a.0 - 12.0,
                        a.1,
                        a.0 - 12.0,
                        a.1,
                        escape(&support.name)
                    );
                }
            }
        }
    }

    /// Bodies resting rigidly on a support: a block on it.
    pub(super) fn draw_rigid(&self, s: &mut String, view: &View) {
        for (label, support) in &self.rigid {
            let SupportShape::Level { z, .. } = self.supports[*support].shape else {
                continue;
            };
            let (x, y) = view.px((0.14, z + 0.1));
            let w = 0.16 * view.scale;
            let h = 0.1 * view.scale;
            let _ = write!(
                s,
                r##"<rect x="{x:.1}" y="{y:.1}" width="{w:.1}" height="{h:.1}" class="mass"/>"##
            );
            let _ = write!(
                s,
                r##"<text x="{:.1}" y="{:.1}" class="body-label">{}</text>"##,
                x + w + 4.0,
                y + h / 2.0,
                escape(label)
            );
        }
    }
}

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
