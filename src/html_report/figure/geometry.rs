//! Where the bodies of a picture are: at rest, displaced by a mode shape, and the box that
//! holds them.

use super::parts::{Axis, End, Figure, Hinge, MODE_AMPLITUDE, Motion, Point, SEAT_Z, SupportShape};

impl Figure {
    /// The bodies' positions with the coordinates' displacements `q`, and each pendulum's
    /// hinge (`None` for points).
    pub(super) fn positions(&self, q: &[f64]) -> (Vec<Point>, Vec<Option<Point>>) {
        let mut centres: Vec<Point> = Vec::with_capacity(self.bodies.len());
        let mut hinges: Vec<Option<Point>> = Vec::with_capacity(self.bodies.len());
        let mut ends: Vec<Point> = Vec::with_capacity(self.bodies.len());
        for body in &self.bodies {
            match &body.motion {
                Motion::Point { x, z } => {
                    let dx = x.map_or(0.0, |i| q[i]);
                    let dz = z.map_or(0.0, |i| q[i]);
                    let p = (body.base.0 + dx, body.base.1 + dz);
                    centres.push(p);
                    hinges.push(None);
                    ends.push(p);
                }
                Motion::Pendulum {
                    hinge,
                    angle,
                    half,
                    full,
                } => {
                    let h = match *hinge {
                        Hinge::Offset(b, (ox, oz)) => (centres[b].0 + ox, centres[b].1 + oz),
                        Hinge::EndOf(b) => ends[b],
                    };
                    let (s, c) = q[*angle].sin_cos();
                    centres.push((h.0 + half * s, h.1 - half * c));
                    hinges.push(Some(h));
                    ends.push((h.0 + full * s, h.1 - full * c));
                }
            }
        }
        (centres, hinges)
    }

    /// The coordinates' displacements that draw `shape` with the largest body displacement
    /// [`MODE_AMPLITUDE`] (linearized; angles and lengths on one scale, as the model has
    /// them).
    pub(super) fn scaled_shape(&self, shape: &[f64]) -> Vec<f64> {
        let (rest, _) = self.positions(&vec![0.0; shape.len()]);
        let h = 1e-6;
        let probe: Vec<f64> = shape.iter().map(|v| v * h).collect();
        let (moved, _) = self.positions(&probe);
        let largest = rest
            .iter()
            .zip(&moved)
            .map(|(a, b)| ((b.0 - a.0).hypot(b.1 - a.1)) / h)
            .fold(0.0, f64::max);
        let scale = if largest > 0.0 {
            MODE_AMPLITUDE / largest
        } else {
            0.0
        };
        shape.iter().map(|v| v * scale).collect()
    }

    /// The box (m) holding the bodies at rest (with `label` metres to their right for
    /// names and `margin` around them for their motion), the supports and their stops.
    pub(super) fn bounds(&self, label: f64, margin: f64) -> (f64, f64, f64, f64) {
        let mut b = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        let mut add = |x: f64, z: f64| {
            b = (b.0.min(x), b.1.max(x), b.2.min(z), b.3.max(z));
        };
        let (centres, _) = self.positions(&vec![0.0; self.dof()]);
        for (body, c) in self.bodies.iter().zip(&centres) {
            add(c.0 - body.radius - margin, c.1 - body.radius - margin);
            add(
                c.0 + body.radius + label + margin,
                c.1 + body.radius + 0.04 + margin,
            );
        }
        for support in &self.supports {
            match support.shape {
                SupportShape::Level { z, x0, x1, .. } => {
                    add(x0 - 0.03, z - 0.08);
                    add(x1, z);
                }
                SupportShape::Wall { x, z0, z1 } => {
                    add(x - 0.08, z0);
                    add(x, z1);
                }
            }
        }
        for spring in &self.springs {
            if let End::Support(k) = spring.b
                && let SupportShape::Level { side, .. } = self.supports[k].shape
                && spring.axis == Axis::X
            {
                add(centres[spring.a].0 + side * 0.24, centres[spring.a].1);
            }
        }
        if !self.rigid.is_empty() {
            add(0.30 + label, SEAT_Z + 0.1);
        }
        if !b.0.is_finite() {
            return (-0.5, 0.5, -0.1, 1.0);
        }
        (b.0 - 0.04, b.1 + 0.04, b.2 - 0.03, b.3 + 0.03)
    }

    /// The number of coordinates the figure reads.
    pub(super) fn dof(&self) -> usize {
        self.bodies
            .iter()
            .flat_map(|b| match &b.motion {
                Motion::Point { x, z } => vec![*x, *z],
                Motion::Pendulum { angle, .. } => vec![Some(*angle)],
            })
            .flatten()
            .map(|i| i + 1)
            .max()
            .unwrap_or(0)
    }
}
