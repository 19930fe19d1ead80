//! The sagittal-plane picture of a model: where its bodies sit, which springs and dampers
//! join them, and the supports. Drawn as hand-written SVG, undisplaced (the model diagram) or
//! displaced by a mode shape (the mode-shape pictures).
//!
//! Everything is derived from the model's [`LinearSystem`]: its coordinates name the bodies
//! (`z1`, `x1` are body 1; `th1`, `th2` the arms' angles), its springs' names say what they
//! join, and its damping matrices say where a damper sits beside a spring. One layout per
//! kind of picture places the bodies ([`layout`]: the thesis's seated family, Fairley and
//! Griffin's model, the standing body seen from the front); any other model gets a generic
//! stacked layout. The drawing itself is shared: [`svg`] assembles the two pictures from
//! [`spring`], [`support`] and [`view`], at the positions [`geometry`] computes.

// Drawn from the model's own description; the report switches to it once it draws the built-in
// models as clearly as their layouts do (its tests draw every built-in and a user file now).
#[allow(dead_code)]
pub mod described;
mod geometry;
mod layout;
mod parts;
mod spring;
mod support;
mod svg;
mod view;

use humanvib::LinearSystem;

pub use parts::Figure;
use parts::{Axis, End, Motion, Spring, Support};

impl Figure {
    /// The picture of `system`.
    pub fn new(system: &LinearSystem) -> Figure {
        let mut figure = layout::layout(system);
        if figure.supports.is_empty() {
            figure.supports = system
                .info
                .supports
                .iter()
                .enumerate()
                .map(|(i, name)| Support {
                    name: (*name).to_string(),
                    shape: layout::support_shape(name, i),
                })
                .collect();
        }
        for i in 0..figure.springs.len() {
            figure.springs[i].damper = figure.has_damper(system, &figure.springs[i]);
        }
        figure
    }

    /// Whether the model's damping matrices couple the spring's ends: a damper beside it.
    fn has_damper(&self, system: &LinearSystem, spring: &Spring) -> bool {
        let coordinate_of = |body: usize| match &self.bodies[body].motion {
            Motion::Point { x, z } => match spring.axis {
                Axis::X => *x,
                Axis::Z => *z,
            },
            Motion::Pendulum { .. } => None,
        };
        let Some(i) = coordinate_of(spring.a) else {
            return false;
        };
        match spring.b {
            End::Body(b) => coordinate_of(b).is_some_and(|j| system.damping[(i, j)] != 0.0),
            End::Support(s) => {
                let column = 2 * s + usize::from(spring.axis == Axis::Z);
                column < system.support_damping.ncols()
                    && system.support_damping[(i, column)] != 0.0
            }
        }
    }

    /// Whether any spring has a damper beside it.
    pub fn has_dampers(&self) -> bool {
        self.springs.iter().any(|s| s.damper)
    }
}
