//! What a picture is made of: bodies and how they move, stick-figure links, springs and
//! dampers, supports. A layout fills these in; the drawing reads them.

/// World coordinates, metres: `x` forward, `z` up.
pub(super) type Point = (f64, f64);

/// Height of the seat surface, m.
pub(super) const SEAT_Z: f64 = 0.45;
/// Fore-and-aft position of the backrest, m.
pub(super) const BACKREST_X: f64 = -0.25;
/// The largest displacement of any body in a mode-shape picture, m (drawing scale).
pub(super) const MODE_AMPLITUDE: f64 = 0.075;

/// A direction of motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Axis {
    X,
    Z,
}

/// How a body moves.
#[derive(Clone, Debug)]
pub(super) enum Motion {
    /// A point moved by its `x` and `z` coordinates (either may be absent).
    Point { x: Option<usize>, z: Option<usize> },
    /// A pendulum hanging from a hinge, its angle (from the vertical) the coordinate
    /// `angle`; its centre at `half` below the hinge, its far end (the next hinge) at `full`.
    Pendulum {
        hinge: Hinge,
        angle: usize,
        half: f64,
        full: f64,
    },
}

/// Where a pendulum hangs.
#[derive(Clone, Copy, Debug)]
pub(super) enum Hinge {
    /// At this offset from a body's centre.
    Offset(usize, Point),
    /// At the far end of another pendulum.
    EndOf(usize),
}

/// One body of the picture.
#[derive(Clone, Debug)]
pub(super) struct Body {
    pub(super) label: String,
    pub(super) base: Point,
    pub(super) radius: f64,
    pub(super) motion: Motion,
}

/// What a spring's second end is fixed to.
#[derive(Clone, Copy, Debug)]
pub(super) enum End {
    Body(usize),
    Support(usize),
}

/// A spring (and possibly a damper beside it).
#[derive(Clone, Debug)]
pub(super) struct Spring {
    pub(super) name: String,
    pub(super) a: usize,
    pub(super) b: End,
    pub(super) axis: Axis,
    /// Sideways offset of the drawing from the line between the ends, m.
    pub(super) lane: f64,
    pub(super) damper: bool,
}

/// How a support is drawn.
#[derive(Clone, Copy, Debug)]
pub(super) enum SupportShape {
    /// A horizontal surface at height `z` from `x0` to `x1`; `side` is where its
    /// fore-and-aft stops stand relative to a body (+1 in front, -1 behind).
    Level { z: f64, x0: f64, x1: f64, side: f64 },
    /// A vertical surface at `x` from `z0` to `z1`.
    Wall { x: f64, z0: f64, z1: f64 },
}

/// A support of the picture.
#[derive(Clone, Debug)]
pub(super) struct Support {
    pub(super) name: String,
    pub(super) shape: SupportShape,
}

/// A model's picture: bodies, stick-figure links, springs, supports.
#[derive(Clone, Debug)]
pub struct Figure {
    pub(super) bodies: Vec<Body>,
    pub(super) links: Vec<(usize, usize)>,
    pub(super) springs: Vec<Spring>,
    pub(super) supports: Vec<Support>,
    /// Whether the layout comes from the table of known bodies.
    pub known_layout: bool,
    /// A body resting rigidly on a support, drawn as a block (label, support index).
    pub(super) rigid: Vec<(String, usize)>,
    /// Seen from the front (left and right limbs side by side), not from the side.
    pub frontal: bool,
}
