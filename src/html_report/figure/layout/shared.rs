//! What the layouts share: finding a coordinate, drawing a support by its name.

use humanvib::LinearSystem;

use super::super::parts::{BACKREST_X, SEAT_Z, SupportShape};

/// The index of a coordinate by name.
pub(super) fn coordinate(system: &LinearSystem, name: &str) -> Option<usize> {
    system.info.coordinates.iter().position(|c| *c == name)
}

/// The support's drawing, by name: seat, floor and backrest where a seated body has them,
/// other supports as levels below the floor.
pub(in super::super) fn support_shape(name: &str, index: usize) -> SupportShape {
    match name {
        "seat" => SupportShape::Level {
            z: SEAT_Z,
            x0: -0.22,
            x1: 0.22,
            side: -1.0,
        },
        "floor" => SupportShape::Level {
            z: 0.0,
            x0: -0.15,
            x1: 0.75,
            side: 1.0,
        },
        "backrest" => SupportShape::Wall {
            x: BACKREST_X,
            z0: 0.62,
            z1: 1.22,
        },
        _ => SupportShape::Level {
            z: -0.1 * index as f64,
            x0: -0.3,
            x1: 0.6,
            side: 1.0,
        },
    }
}
