//! The thesis's seated family (its 9-DOF lumped and 11-DOF multibody models and their
//! variants): five bodies stacked on the seat, the legs forward on the floor, the arms as a
//! double pendulum hanging beside the upper torso.

use humanvib::LinearSystem;

use super::super::parts::{Axis, Body, End, Figure, Hinge, Motion, Point, Spring};
use super::shared::coordinate;

/// The arms' pendulum lengths (thesis: l1 = L17, l2 = L18), m; the models keep them private.
const ARM_LENGTHS: [f64; 2] = [0.312, 0.389];
/// Where the shoulder pin is drawn relative to the upper torso's centre (beside the torso,
/// so that the hanging arms do not hide it), m.
const SHOULDER_OFFSET: Point = (0.25, 0.03);

/// The thesis family's bodies by index: name, position, drawing radius.
const THESIS_BODIES: [(&str, Point, f64); 5] = [
    ("legs", (0.36, 0.52), 0.046),
    ("pelvis", (0.0, 0.60), 0.038),
    ("central torso", (0.0, 0.84), 0.040),
    ("upper torso", (0.0, 1.08), 0.044),
    ("head", (0.0, 1.33), 0.028),
];

/// The thesis family's springs: name, first body index, second end (body index, or
/// support name), axis, lane.
const THESIS_SPRINGS: [(&str, usize, ThesisEnd, Axis, f64); 13] = [
    ("k1v", 1, ThesisEnd::Support("floor"), Axis::Z, 0.0),
    ("k1h", 1, ThesisEnd::Support("floor"), Axis::X, 0.0),
    ("k2v", 2, ThesisEnd::Support("seat"), Axis::Z, 0.0),
    ("k2h", 2, ThesisEnd::Support("seat"), Axis::X, -0.02),
    ("k21", 2, ThesisEnd::Body(1), Axis::X, 0.0),
    ("k32", 2, ThesisEnd::Body(3), Axis::Z, 0.0),
    ("k42", 2, ThesisEnd::Body(4), Axis::Z, 0.15),
    ("k43", 3, ThesisEnd::Body(4), Axis::Z, 0.0),
    ("k34", 3, ThesisEnd::Body(4), Axis::X, 0.07),
    ("k54", 4, ThesisEnd::Body(5), Axis::Z, 0.0),
    ("k4v", 4, ThesisEnd::Support("backrest"), Axis::Z, 0.0),
    ("k4h", 4, ThesisEnd::Support("backrest"), Axis::X, 0.04),
    ("k8h", 2, ThesisEnd::Body(3), Axis::X, 0.07),
];

/// The second end of a spring of the thesis table.
#[derive(Clone, Copy, Debug)]
enum ThesisEnd {
    Body(usize),
    Support(&'static str),
}

/// The thesis family: every coordinate is one of z1..z5, x1..x4, th1, th2 and every
/// spring is in the table.
pub(super) fn layout(system: &LinearSystem) -> Option<Figure> {
    let info = &system.info;
    let known = |c: &str| {
        matches!(
            c,
            "z1" | "z2" | "z3" | "z4" | "z5" | "x1" | "x2" | "x3" | "x4" | "th1" | "th2"
        )
    };
    if !info.coordinates.iter().all(|c| known(c)) || coordinate(system, "z4").is_none() {
        return None;
    }
    let mut bodies = Vec::new();
    let mut index_of = [usize::MAX; 6];
    for (i, (label, base, radius)) in THESIS_BODIES.iter().enumerate() {
        let n = i + 1;
        let x = coordinate(system, &format!("x{n}"));
        let z = coordinate(system, &format!("z{n}"));
        if x.is_none() && z.is_none() {
            continue;
        }
        index_of[n] = bodies.len();
        bodies.push(Body {
            label: (*label).to_string(),
            base: *base,
            radius: *radius,
            motion: Motion::Point { x, z },
        });
    }
    let mut links = Vec::new();
    for (a, b) in [(1, 2), (2, 3), (3, 4), (4, 5)] {
        if index_of[a] != usize::MAX && index_of[b] != usize::MAX {
            links.push((index_of[a], index_of[b]));
        }
    }
    let upper = index_of[4];
    if let (Some(th1), Some(th2)) = (coordinate(system, "th1"), coordinate(system, "th2")) {
        let ut = bodies[upper].base;
        let hinge = Hinge::Offset(upper, SHOULDER_OFFSET);
        let shoulder = (ut.0 + SHOULDER_OFFSET.0, ut.1 + SHOULDER_OFFSET.1);
        let [l1, l2] = ARM_LENGTHS;
        let upper_arm = bodies.len();
        bodies.push(Body {
            label: "upper arms".into(),
            base: (shoulder.0, shoulder.1 - l1 / 2.0),
            radius: 0.024,
            motion: Motion::Pendulum {
                hinge,
                angle: th1,
                half: l1 / 2.0,
                full: l1,
            },
        });
        bodies.push(Body {
            label: "lower arms".into(),
            base: (shoulder.0, shoulder.1 - l1 - l2 / 2.0),
            radius: 0.025,
            motion: Motion::Pendulum {
                hinge: Hinge::EndOf(upper_arm),
                angle: th2,
                half: l2 / 2.0,
                full: l2,
            },
        });
    }
    let support = |name: &str| info.supports.iter().position(|s| *s == name);
    let mut springs = Vec::new();
    for name in info.springs {
        let (_, a, b, axis, lane) = THESIS_SPRINGS.iter().find(|s| s.0 == *name)?;
        let b = match b {
            ThesisEnd::Body(n) if index_of[*n] != usize::MAX => End::Body(index_of[*n]),
            ThesisEnd::Support(s) => End::Support(support(s)?),
            ThesisEnd::Body(_) => return None,
        };
        if index_of[*a] == usize::MAX {
            return None;
        }
        springs.push(Spring {
            name: (*name).to_string(),
            a: index_of[*a],
            b,
            axis: *axis,
            lane: *lane,
            damper: false,
        });
    }
    Some(Figure {
        bodies,
        links,
        springs,
        supports: Vec::new(),
        known_layout: true,
        rigid: Vec::new(),
        frontal: false,
    })
}
