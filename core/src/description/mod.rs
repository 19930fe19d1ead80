//! A model's own description: its bodies, where they sit and how they move with the
//! coordinates, which bodies and supports each spring and damper joins, and its supports.
//!
//! Plain data (no syn, no quote), computed by the engine (`humanvib_engine::describe`) and handed to
//! run time by generated code and model files alike, so that a report can draw any model,
//! a user's included, from what the model file says rather than from tables of names.

/// A model's bodies, springs, dampers and supports, in its declared configuration (as
/// written, before it settles under its own weight).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Description {
    /// The bodies, in declaration order.
    pub bodies: Vec<BodyDescription>,
    /// The springs, in matrix order (as `ModelInfo::springs`).
    pub springs: Vec<ElementDescription>,
    /// The dampers, in declaration order.
    pub dampers: Vec<ElementDescription>,
    /// The supports' names, in the order of their displacement variables.
    pub supports: Vec<String>,
}

/// What kind of body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BodyKind {
    /// A point mass.
    Point,
    /// A planar rigid body with this rotational inertia about its centre, kg*m^2.
    Rigid {
        /// Rotational inertia about the centre of mass.
        inertia: f64,
    },
}

/// One body in the declared configuration (every support at rest).
#[derive(Clone, Debug, PartialEq)]
pub struct BodyDescription {
    /// Its name in the model.
    pub name: String,
    /// Its mass, kg.
    pub mass: f64,
    /// Point or rigid.
    pub kind: BodyKind,
    /// x of its centre of mass, m.
    pub x: f64,
    /// z of its centre of mass, m.
    pub z: f64,
    /// Its orientation, rad.
    pub angle: f64,
    /// d(x)/dq: the centre's x against each coordinate (a mode shape `phi` moves the centre
    /// by `dx . phi`).
    pub dx: Vec<f64>,
    /// d(z)/dq.
    pub dz: Vec<f64>,
    /// d(angle)/dq (zero for a body no joint turns).
    pub dangle: Vec<f64>,
    /// The joint that places it, if one does.
    pub joint: Option<JointDescription>,
    /// The support it moves with when no coordinate moves it (a body resting rigidly on a
    /// support, placed `at (seat.x, seat.z)`).
    pub support: Option<usize>,
}

/// A body or a support: what a joint hangs from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The body of this index.
    Body(usize),
    /// The support of this index.
    Support(usize),
}

/// The kind of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// A revolute joint.
    Pin,
    /// A prismatic joint.
    Slider,
}

/// The joint that places a body relative to its parent.
#[derive(Clone, Debug, PartialEq)]
pub struct JointDescription {
    /// The joint's name.
    pub name: String,
    /// Pin or slider.
    pub kind: JointKind,
    /// What the body hangs from.
    pub parent: Anchor,
    /// The index of the coordinate the joint moves along.
    pub coordinate: usize,
    /// For a pin, where the pin sits in the declared configuration (x, z), m.
    pub hinge: Option<(f64, f64)>,
}

/// What a stretch measures: a translation or a rotation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElementKind {
    /// A length (N/m, N*s/m).
    Translational,
    /// An angle (N*m/rad, N*m*s/rad).
    Torsional,
}

/// A component of a body's or a support's placement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Component {
    /// `.x`
    X,
    /// `.z`
    Z,
    /// `.angle`
    Angle,
}

/// One quantity a stretch expression reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Read {
    /// A component of the body of this index.
    Body(usize, Component),
    /// A component (`X` or `Z`) of the support of this index.
    Support(usize, Component),
    /// The coordinate of this index, by its name.
    Coordinate(usize),
}

/// A spring or a damper.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementDescription {
    /// Its name.
    pub name: String,
    /// Translational or torsional.
    pub kind: ElementKind,
    /// Its stiffness or damping constant, SI.
    pub constant: f64,
    /// Its stretch in the declared configuration, m or rad.
    pub stretch: f64,
    /// d(stretch)/dq in the declared configuration.
    pub gradient: Vec<f64>,
    /// What its stretch reads, in the order written (`a.z - b.z`: `a.z` first): the first
    /// two are its ends.
    pub reads: Vec<Read>,
}

impl Description {
    /// The index of the body named `name`.
    pub fn body(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// The index of the support named `name`.
    pub fn support(&self, name: &str) -> Option<usize> {
        self.supports.iter().position(|s| s == name)
    }
}

impl ElementDescription {
    /// The bodies and supports it joins, in the order its stretch reads them, each once.
    pub fn ends(&self) -> Vec<Anchor> {
        let mut out: Vec<Anchor> = Vec::new();
        for r in &self.reads {
            let a = match *r {
                Read::Body(b, _) => Anchor::Body(b),
                Read::Support(s, _) => Anchor::Support(s),
                Read::Coordinate(_) => continue,
            };
            if !out.contains(&a) {
                out.push(a);
            }
        }
        out
    }

    /// The component its stretch reads first (`Z` for `a.z - b.z`), if it reads one.
    pub fn component(&self) -> Option<Component> {
        self.reads.iter().find_map(|r| match *r {
            Read::Body(_, c) | Read::Support(_, c) => Some(c),
            Read::Coordinate(_) => None,
        })
    }
}

mod text;
pub use text::DescriptionTextError;
