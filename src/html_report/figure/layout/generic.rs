//! The layout of any model no other layout recognizes: its bodies stacked above the first
//! support, its springs guessed from their names.

use humanvib::LinearSystem;

use super::super::parts::{Axis, Body, End, Figure, Motion, SEAT_Z, Spring};

/// Any other model: one body per coordinate suffix (`z1`, `x1` -> body 1), stacked
/// above the first support; springs guessed from their names (`k21`: bodies 2 and 1,
/// `k1v`: body 1 to the first support), the rest to the first body.
pub(super) fn layout(system: &LinearSystem) -> Figure {
    let info = &system.info;
    let mut keys: Vec<String> = Vec::new();
    let mut bodies: Vec<Body> = Vec::new();
    for (i, c) in info.coordinates.iter().enumerate() {
        let axis = if c.starts_with('x') { Axis::X } else { Axis::Z };
        let key = c.trim_start_matches(|ch: char| ch.is_ascii_alphabetic());
        let key = if key.is_empty() { "body" } else { key };
        let j = match keys.iter().position(|k| k == key) {
            Some(j) => j,
            None => {
                keys.push(key.to_string());
                bodies.push(Body {
                    label: format!("body {key}"),
                    base: (0.0, SEAT_Z + 0.2 + 0.22 * bodies.len() as f64),
                    radius: 0.035,
                    motion: Motion::Point { x: None, z: None },
                });
                bodies.len() - 1
            }
        };
        if let Motion::Point { x, z } = &mut bodies[j].motion {
            match axis {
                Axis::X if x.is_none() => *x = Some(i),
                Axis::Z if z.is_none() => *z = Some(i),
                _ => {}
            }
        }
    }
    let links = (1..bodies.len()).map(|i| (i - 1, i)).collect();
    let springs = if bodies.is_empty() {
        Vec::new()
    } else {
        info.springs
            .iter()
            .map(|name| {
                let digits: Vec<usize> = name
                    .chars()
                    .filter_map(|c| c.to_digit(10))
                    .map(|d| d as usize)
                    .collect();
                let find = |d: usize| keys.iter().position(|k| *k == d.to_string());
                let axis = if name.ends_with('h') || name.ends_with('x') {
                    Axis::X
                } else {
                    Axis::Z
                };
                let (a, b) = match digits.as_slice() {
                    [p, q] if find(*p).is_some() && find(*q).is_some() && p != q => {
                        (find(*p).unwrap_or(0), End::Body(find(*q).unwrap_or(0)))
                    }
                    [p, ..] if find(*p).is_some() => (find(*p).unwrap_or(0), End::Support(0)),
                    _ => (0, End::Support(0)),
                };
                Spring {
                    name: (*name).to_string(),
                    a,
                    b,
                    axis,
                    lane: 0.0,
                    damper: false,
                }
            })
            .filter(|s| !info.supports.is_empty() || matches!(s.b, End::Body(_)))
            .collect()
    };
    Figure {
        bodies,
        links,
        springs,
        supports: Vec::new(),
        known_layout: false,
        rigid: Vec::new(),
        frontal: false,
    }
}
