//! Fairley and Griffin's (1989) apparent-mass model: one suspended mass above a mass
//! resting rigidly on the seat.

use humanvib::LinearSystem;

use super::super::parts::{Axis, Body, End, Figure, Motion, Spring};

/// Fairley and Griffin (1989): one suspended mass above a mass resting on the seat.
pub(super) fn layout(system: &LinearSystem) -> Option<Figure> {
    let info = &system.info;
    if info.name != "fairley-griffin-1989" || info.coordinates != ["z"] {
        return None;
    }
    let seat = info.supports.iter().position(|s| *s == "seat")?;
    let springs = info
        .springs
        .iter()
        .map(|name| Spring {
            name: (*name).to_string(),
            a: 0,
            b: End::Support(seat),
            axis: Axis::Z,
            lane: 0.0,
            damper: false,
        })
        .collect();
    Some(Figure {
        bodies: vec![Body {
            label: "upper body".into(),
            base: (0.0, 0.85),
            radius: 0.06,
            motion: Motion::Point {
                x: None,
                z: Some(0),
            },
        }],
        links: Vec::new(),
        springs,
        supports: Vec::new(),
        known_layout: true,
        rigid: vec![("seated mass".into(), seat)],
        frontal: false,
    })
}
