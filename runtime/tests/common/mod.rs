//! What the runtime's tests share: the descriptions of the small systems that they
//! assemble by hand.

use humanvib::{CoordinateKind, ModelInfo};

/// One mass on a spring and a damper to a moving base.
pub const ONE_DOF: ModelInfo = ModelInfo {
    name: "one-dof",
    description: "a mass on a spring and a damper to a moving base",
    coordinates: &["z"],
    kinds: &[CoordinateKind::Length],
    supports: &["base"],
    springs: &["k"],
    outputs: &["mass_z"],
    operating_point: &[0.0],
    declared_point: &[0.0],
    settle: false,
    spring_kinds: &[CoordinateKind::Length],
    spring_forces: &[0.0],
    allow_free_modes: false,
};

/// Two masses in a chain hanging from a moving base.
pub const CHAIN2: ModelInfo = ModelInfo {
    name: "chain-2",
    description: "base - k1, c1 - m1 - k2, c2 - m2",
    coordinates: &["z1", "z2"],
    kinds: &[CoordinateKind::Length; 2],
    supports: &["base"],
    springs: &["k1", "k2"],
    outputs: &["m1_z", "m2_z"],
    operating_point: &[0.0; 2],
    declared_point: &[0.0; 2],
    settle: false,
    spring_kinds: &[CoordinateKind::Length, CoordinateKind::Length],
    spring_forces: &[0.0, 0.0],
    allow_free_modes: false,
};
