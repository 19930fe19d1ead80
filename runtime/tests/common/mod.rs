//! What the runtime's tests share: the descriptions of the small systems that they
//! assemble by hand.

use humanvib::{CoordinateKind, ModelInfo};
use std::borrow::Cow;

/// One mass on a spring and a damper to a moving base.
pub const ONE_DOF: ModelInfo = ModelInfo {
    name: Cow::Borrowed("one-dof"),
    description: Cow::Borrowed("a mass on a spring and a damper to a moving base"),
    coordinates: Cow::Borrowed(&[Cow::Borrowed("z")]),
    kinds: Cow::Borrowed(&[CoordinateKind::Length]),
    supports: Cow::Borrowed(&[Cow::Borrowed("base")]),
    springs: Cow::Borrowed(&[Cow::Borrowed("k")]),
    outputs: Cow::Borrowed(&[Cow::Borrowed("mass_z")]),
    operating_point: Cow::Borrowed(&[0.0]),
    declared_point: Cow::Borrowed(&[0.0]),
    settle: false,
    spring_kinds: Cow::Borrowed(&[CoordinateKind::Length]),
    spring_forces: Cow::Borrowed(&[0.0]),
    allow_free_modes: false,
};

/// Two masses in a chain hanging from a moving base.
pub const CHAIN2: ModelInfo = ModelInfo {
    name: Cow::Borrowed("chain-2"),
    description: Cow::Borrowed("base - k1, c1 - m1 - k2, c2 - m2"),
    coordinates: Cow::Borrowed(&[Cow::Borrowed("z1"), Cow::Borrowed("z2")]),
    kinds: Cow::Borrowed(&[CoordinateKind::Length; 2]),
    supports: Cow::Borrowed(&[Cow::Borrowed("base")]),
    springs: Cow::Borrowed(&[Cow::Borrowed("k1"), Cow::Borrowed("k2")]),
    outputs: Cow::Borrowed(&[Cow::Borrowed("m1_z"), Cow::Borrowed("m2_z")]),
    operating_point: Cow::Borrowed(&[0.0; 2]),
    declared_point: Cow::Borrowed(&[0.0; 2]),
    settle: false,
    spring_kinds: Cow::Borrowed(&[CoordinateKind::Length, CoordinateKind::Length]),
    spring_forces: Cow::Borrowed(&[0.0, 0.0]),
    allow_free_modes: false,
};
