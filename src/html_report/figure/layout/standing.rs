//! The 15-segment standing body's picture: seen from the front, the right limbs on the
//! viewer's left, each segment where it sits in a standing person, the feet on the floor.

use humanvib::LinearSystem;

use super::super::parts::{Axis, Body, End, Figure, Motion, Point, Spring, Support, SupportShape};
use super::shared::{coordinate, support_shape};

/// The segments: model body name, label (the thesis's Fig. 3.2 abbreviations), position
/// (m: lateral, up), drawing radius (m).
const SEGMENTS: [(&str, &str, Point, f64); 15] = [
    ("head", "H", (0.0, 1.60), 0.050),
    ("neck", "N", (0.0, 1.47), 0.025),
    ("upper_torso", "UT", (0.0, 1.30), 0.060),
    ("right_upper_arm", "RUA", (-0.22, 1.17), 0.030),
    ("left_upper_arm", "LUA", (0.22, 1.17), 0.030),
    ("right_lower_arm", "RLA", (-0.25, 0.88), 0.030),
    ("left_lower_arm", "LLA", (0.25, 0.88), 0.030),
    ("central_torso", "CT", (0.0, 1.09), 0.055),
    ("lower_torso", "LT", (0.0, 0.90), 0.055),
    ("right_upper_leg", "RUL", (-0.10, 0.66), 0.045),
    ("left_upper_leg", "LUL", (0.10, 0.66), 0.045),
    ("right_lower_leg", "RLL", (-0.10, 0.31), 0.035),
    ("left_lower_leg", "LLL", (0.10, 0.31), 0.035),
    ("right_foot", "RF", (-0.12, 0.04), 0.030),
    ("left_foot", "LF", (0.12, 0.04), 0.030),
];

/// Table 3.4's joints K1 ... K14 by segment number (1-based, as in the thesis): the upper
/// and the lower segment.
const JOINTS: [(usize, usize); 14] = [
    (1, 2),
    (2, 3),
    (3, 8),
    (3, 4),
    (3, 5),
    (4, 6),
    (5, 7),
    (8, 9),
    (9, 10),
    (9, 11),
    (10, 12),
    (11, 13),
    (12, 14),
    (13, 15),
];

/// Sideways offset of the horizontal springs' drawings from the vertical ones', m (to their
/// right, with their names on the right).
const HORIZONTAL_LANE: f64 = -0.045;

/// The standing body: coordinates `z_<segment>` (and `x_<segment>`) of its segments,
/// springs `k<i>v` (and `k<i>h`) of its joints, a floor.
pub(super) fn layout(system: &LinearSystem) -> Option<Figure> {
    let info = &system.info;
    let floor = info.supports.iter().position(|s| *s == "floor")?;
    let known = |c: &str| {
        let name = c.strip_prefix("z_").or_else(|| c.strip_prefix("x_"));
        name.is_some_and(|n| SEGMENTS.iter().any(|s| s.0 == n))
    };
    if info.coordinates.is_empty() || !info.coordinates.iter().all(|c| known(c)) {
        return None;
    }
    let bodies: Vec<Body> = SEGMENTS
        .iter()
        .map(|(name, label, base, radius)| Body {
            label: (*label).to_string(),
            base: *base,
            radius: *radius,
            motion: Motion::Point {
                x: coordinate(system, &format!("x_{name}")),
                z: coordinate(system, &format!("z_{name}")),
            },
        })
        .collect();
    let mut springs = Vec::new();
    for name in info.springs {
        let joint = name.strip_prefix('k')?;
        let (number, axis) = match joint.split_at(joint.len().checked_sub(1)?) {
            (n, "v") => (n, Axis::Z),
            (n, "h") => (n, Axis::X),
            _ => return None,
        };
        let (upper, lower) = *JOINTS.get(number.parse::<usize>().ok()?.checked_sub(1)?)?;
        springs.push(Spring {
            name: (*name).to_string(),
            a: upper - 1,
            b: End::Body(lower - 1),
            axis,
            lane: if axis == Axis::X {
                HORIZONTAL_LANE
            } else {
                0.0
            },
            damper: false,
        });
    }
    let links = JOINTS.iter().map(|(a, b)| (a - 1, b - 1)).collect();
    let mut supports: Vec<Support> = Vec::new();
    for (i, name) in info.supports.iter().enumerate() {
        let shape = if i == floor {
            SupportShape::Level {
                z: 0.0,
                x0: -0.35,
                x1: 0.35,
                side: 1.0,
            }
        } else {
            support_shape(name, i)
        };
        supports.push(Support {
            name: (*name).to_string(),
            shape,
        });
    }
    Some(Figure {
        bodies,
        links,
        springs,
        supports,
        known_layout: true,
        rigid: Vec::new(),
        frontal: true,
    })
}
