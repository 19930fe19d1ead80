//! The sagittal-plane picture of a model: where its bodies sit, which springs and dampers
//! join them, and the supports. Drawn as hand-written SVG, undisplaced (the model diagram) or
//! displaced by a mode shape (the mode-shape pictures).
//!
//! Everything is derived from the model's [`LinearSystem`]: its coordinates name the bodies
//! (`z1`, `x1` are body 1; `th1`, `th2` the arms' angles), its springs' names say what they
//! join, and its damping matrices say where a damper sits beside a spring. A small table
//! places the known bodies (the thesis's seated family, Fairley and Griffin's model); any
//! other model gets a generic stacked layout.

// Drawn from the model's own description; unused until the report switches to it.
#[allow(dead_code)]
pub mod described;
mod standing;

use std::fmt::Write as _;

use humanvib::LinearSystem;

use super::escape;

/// World coordinates, metres: `x` forward, `z` up.
type Point = (f64, f64);

/// Height of the seat surface, m.
const SEAT_Z: f64 = 0.45;
/// Fore-and-aft position of the backrest, m.
const BACKREST_X: f64 = -0.25;
/// The arms' pendulum lengths (thesis: l1 = L17, l2 = L18), m; the models keep them private.
const ARM_LENGTHS: [f64; 2] = [0.312, 0.389];
/// Where the shoulder pin is drawn relative to the upper torso's centre (beside the torso,
/// so that the hanging arms do not hide it), m.
const SHOULDER_OFFSET: Point = (0.25, 0.03);
/// The largest displacement of any body in a mode-shape picture, m (drawing scale).
const MODE_AMPLITUDE: f64 = 0.075;

/// A direction of motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Axis {
    X,
    Z,
}

/// How a body moves.
#[derive(Clone, Debug)]
enum Motion {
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
enum Hinge {
    /// At this offset from a body's centre.
    Offset(usize, Point),
    /// At the far end of another pendulum.
    EndOf(usize),
}

/// One body of the picture.
#[derive(Clone, Debug)]
struct Body {
    label: String,
    base: Point,
    radius: f64,
    motion: Motion,
}

/// What a spring's second end is fixed to.
#[derive(Clone, Copy, Debug)]
enum End {
    Body(usize),
    Support(usize),
}

/// A spring (and possibly a damper beside it).
#[derive(Clone, Debug)]
struct Spring {
    name: String,
    a: usize,
    b: End,
    axis: Axis,
    /// Sideways offset of the drawing from the line between the ends, m.
    lane: f64,
    damper: bool,
}

/// How a support is drawn.
#[derive(Clone, Copy, Debug)]
enum SupportShape {
    /// A horizontal surface at height `z` from `x0` to `x1`; `side` is where its
    /// fore-and-aft stops stand relative to a body (+1 in front, -1 behind).
    Level { z: f64, x0: f64, x1: f64, side: f64 },
    /// A vertical surface at `x` from `z0` to `z1`.
    Wall { x: f64, z0: f64, z1: f64 },
}

/// A support of the picture.
#[derive(Clone, Debug)]
struct Support {
    name: String,
    shape: SupportShape,
}

/// A model's picture: bodies, stick-figure links, springs, supports.
#[derive(Clone, Debug)]
pub struct Figure {
    bodies: Vec<Body>,
    links: Vec<(usize, usize)>,
    springs: Vec<Spring>,
    supports: Vec<Support>,
    /// Whether the layout comes from the table of known bodies.
    pub known_layout: bool,
    /// A body resting rigidly on a support, drawn as a block (label, support index).
    rigid: Vec<(String, usize)>,
    /// Seen from the front (left and right limbs side by side), not from the side.
    pub frontal: bool,
}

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

/// The index of a coordinate by name.
fn coordinate(system: &LinearSystem, name: &str) -> Option<usize> {
    system.info.coordinates.iter().position(|c| *c == name)
}

/// The support's drawing, by name: seat, floor and backrest where a seated body has them,
/// other supports as levels below the floor.
fn support_shape(name: &str, index: usize) -> SupportShape {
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

impl Figure {
    /// The picture of `system`.
    pub fn new(system: &LinearSystem) -> Figure {
        let supports = system
            .info
            .supports
            .iter()
            .enumerate()
            .map(|(i, name)| Support {
                name: (*name).to_string(),
                shape: support_shape(name, i),
            })
            .collect();
        let mut figure = Figure::thesis(system)
            .or_else(|| Figure::fairley_griffin(system))
            .or_else(|| Figure::standing(system))
            .unwrap_or_else(|| Figure::generic(system));
        if figure.supports.is_empty() {
            figure.supports = supports;
        }
        for i in 0..figure.springs.len() {
            figure.springs[i].damper = figure.has_damper(system, &figure.springs[i]);
        }
        figure
    }

    /// The thesis family: every coordinate is one of z1..z5, x1..x4, th1, th2 and every
    /// spring is in the table.
    fn thesis(system: &LinearSystem) -> Option<Figure> {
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

    /// Fairley and Griffin (1989): one suspended mass above a mass resting on the seat.
    fn fairley_griffin(system: &LinearSystem) -> Option<Figure> {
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

    /// Any other model: one body per coordinate suffix (`z1`, `x1` -> body 1), stacked
    /// above the first support; springs guessed from their names (`k21`: bodies 2 and 1,
    /// `k1v`: body 1 to the first support), the rest to the first body.
    fn generic(system: &LinearSystem) -> Figure {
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

    /// The bodies' positions with the coordinates' displacements `q`, and each pendulum's
    /// hinge (`None` for points).
    fn positions(&self, q: &[f64]) -> (Vec<Point>, Vec<Option<Point>>) {
        let mut centres: Vec<Point> = Vec::with_capacity(self.bodies.len());
        let mut hinges: Vec<Option<Point>> = Vec::with_capacity(self.bodies.len());
        let mut ends: Vec<Point> = Vec::with_capacity(self.bodies.len());
        for body in &self.bodies {
            match &body.motion {
                Motion::Point { x, z } => {
                    let dx = x.map_or(0.0, |i| q[i]);
                    let dz = z.map_or(0.0, |i| q[i]);
                    let p = (body.base.0 + dx, body.base.1 + dz);
                    centres.push(p);
                    hinges.push(None);
                    ends.push(p);
                }
                Motion::Pendulum {
                    hinge,
                    angle,
                    half,
                    full,
                } => {
                    let h = match *hinge {
                        Hinge::Offset(b, (ox, oz)) => (centres[b].0 + ox, centres[b].1 + oz),
                        Hinge::EndOf(b) => ends[b],
                    };
                    let (s, c) = q[*angle].sin_cos();
                    centres.push((h.0 + half * s, h.1 - half * c));
                    hinges.push(Some(h));
                    ends.push((h.0 + full * s, h.1 - full * c));
                }
            }
        }
        (centres, hinges)
    }

    /// The coordinates' displacements that draw `shape` with the largest body displacement
    /// [`MODE_AMPLITUDE`] (linearized; angles and lengths on one scale, as the model has
    /// them).
    fn scaled_shape(&self, shape: &[f64]) -> Vec<f64> {
        let (rest, _) = self.positions(&vec![0.0; shape.len()]);
        let h = 1e-6;
        let probe: Vec<f64> = shape.iter().map(|v| v * h).collect();
        let (moved, _) = self.positions(&probe);
        let largest = rest
            .iter()
            .zip(&moved)
            .map(|(a, b)| ((b.0 - a.0).hypot(b.1 - a.1)) / h)
            .fold(0.0, f64::max);
        let scale = if largest > 0.0 {
            MODE_AMPLITUDE / largest
        } else {
            0.0
        };
        shape.iter().map(|v| v * scale).collect()
    }

    /// The box (m) holding the bodies at rest (with `label` metres to their right for
    /// names and `margin` around them for their motion), the supports and their stops.
    fn bounds(&self, label: f64, margin: f64) -> (f64, f64, f64, f64) {
        let mut b = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        let mut add = |x: f64, z: f64| {
            b = (b.0.min(x), b.1.max(x), b.2.min(z), b.3.max(z));
        };
        let (centres, _) = self.positions(&vec![0.0; self.dof()]);
        for (body, c) in self.bodies.iter().zip(&centres) {
            add(c.0 - body.radius - margin, c.1 - body.radius - margin);
            add(
                c.0 + body.radius + label + margin,
                c.1 + body.radius + 0.04 + margin,
            );
        }
        for support in &self.supports {
            match support.shape {
                SupportShape::Level { z, x0, x1, .. } => {
                    add(x0 - 0.03, z - 0.08);
                    add(x1, z);
                }
                SupportShape::Wall { x, z0, z1 } => {
                    add(x - 0.08, z0);
                    add(x, z1);
                }
            }
        }
        for spring in &self.springs {
            if let End::Support(k) = spring.b
                && let SupportShape::Level { side, .. } = self.supports[k].shape
                && spring.axis == Axis::X
            {
                add(centres[spring.a].0 + side * 0.24, centres[spring.a].1);
            }
        }
        if !self.rigid.is_empty() {
            add(0.30 + label, SEAT_Z + 0.1);
        }
        if !b.0.is_finite() {
            return (-0.5, 0.5, -0.1, 1.0);
        }
        (b.0 - 0.04, b.1 + 0.04, b.2 - 0.03, b.3 + 0.03)
    }

    /// The model's diagram: supports, springs and dampers, bodies with their names.
    pub fn diagram_svg(&self, title: &str) -> String {
        let q = vec![0.0; self.dof()];
        let view = View::new(self.bounds(0.3, 0.0), 390.0);
        let mut s = view.open(title, "diagram");
        self.draw_supports(&mut s, &view);
        let (centres, hinges) = self.positions(&q);
        self.draw_rigid(&mut s, &view);
        for spring in &self.springs {
            self.draw_spring(&mut s, &view, spring, &centres);
        }
        self.draw_arms(&mut s, &view, &centres, &hinges, "#555", 2.0);
        for (body, c) in self.bodies.iter().zip(&centres) {
            let (x, y) = view.px(*c);
            let _ = write!(
                s,
                r##"<circle cx="{x:.1}" cy="{y:.1}" r="{:.1}" class="mass"/>"##,
                body.radius * view.scale
            );
            let _ = write!(
                s,
                r##"<text x="{:.1}" y="{:.1}" class="body-label">{}</text>"##,
                x + body.radius * view.scale + 3.0,
                y - body.radius * view.scale - 1.0,
                escape(&body.label)
            );
        }
        s.push_str("</svg>");
        s
    }

    /// The number of coordinates the figure reads.
    fn dof(&self) -> usize {
        self.bodies
            .iter()
            .flat_map(|b| match &b.motion {
                Motion::Point { x, z } => vec![*x, *z],
                Motion::Pendulum { angle, .. } => vec![Some(*angle)],
            })
            .flatten()
            .map(|i| i + 1)
            .max()
            .unwrap_or(0)
    }

    /// The stick figure at rest (grey) and displaced by `shape` (coloured), with the supports.
    pub fn mode_svg(&self, shape: &[f64], title: &str) -> String {
        let view = View::new(self.bounds(0.0, MODE_AMPLITUDE), 165.0);
        let mut s = view.open(title, "mode");
        self.draw_supports(&mut s, &view);
        let (rest, rest_hinges) = self.positions(&vec![0.0; shape.len()]);
        let (moved, moved_hinges) = self.positions(&self.scaled_shape(shape));
        for (centres, hinges, colour, class) in [
            (&rest, &rest_hinges, "#bbb", "rest"),
            (&moved, &moved_hinges, "#c0392b", "moved"),
        ] {
            for (a, b) in &self.links {
                let (x1, y1) = view.px(centres[*a]);
                let (x2, y2) = view.px(centres[*b]);
                let _ = write!(
                    s,
                    r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="2"/>"##
                );
            }
            self.draw_arms(&mut s, &view, centres, hinges, colour, 2.0);
            for (body, c) in self.bodies.iter().zip(centres.iter()) {
                let (x, y) = view.px(*c);
                let _ = write!(
                    s,
                    r##"<circle cx="{x:.1}" cy="{y:.1}" r="{:.1}" class="{class}"/>"##,
                    (body.radius * view.scale).max(3.0)
                );
            }
        }
        s.push_str("</svg>");
        s
    }

    /// The arms' rods from their hinges to their far ends, and the hinge pins.
    fn draw_arms(
        &self,
        s: &mut String,
        view: &View,
        centres: &[Point],
        hinges: &[Option<Point>],
        colour: &str,
        width: f64,
    ) {
        for (i, body) in self.bodies.iter().enumerate() {
            let (Motion::Pendulum { hinge, .. }, Some(h)) = (&body.motion, hinges[i]) else {
                continue;
            };
            let c = centres[i];
            let end = (2.0 * c.0 - h.0, 2.0 * c.1 - h.1);
            let (x1, y1) = view.px(h);
            let (x2, y2) = view.px(end);
            let _ = write!(
                s,
                r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="{width}"/>"##
            );
            if let Hinge::Offset(b, _) = hinge {
                let (bx, by) = view.px(centres[*b]);
                let _ = write!(
                    s,
                    r##"<line x1="{bx:.1}" y1="{by:.1}" x2="{x1:.1}" y2="{y1:.1}" stroke="{colour}" stroke-width="{width}"/>"##
                );
            }
            let _ = write!(
                s,
                r##"<circle cx="{x1:.1}" cy="{y1:.1}" r="2.5" fill="#fff" stroke="{colour}"/>"##
            );
        }
    }

    /// The supports: hatched ground lines with their names.
    fn draw_supports(&self, s: &mut String, view: &View) {
        for support in &self.supports {
            match support.shape {
                SupportShape::Level { z, x0, x1, .. } => {
                    let a = view.px((x0, z));
                    let b = view.px((x1, z));
                    hatched(s, a, b, (0.0, 1.0));
                    let _ = write!(
                        s,
                        r##"<text x="{:.1}" y="{:.1}" class="support-label">{}</text>"##,
                        a.0,
                        a.1 + 16.0,
                        escape(&support.name)
                    );
                }
                SupportShape::Wall { x, z0, z1 } => {
                    let a = view.px((x, z0));
                    let b = view.px((x, z1));
                    hatched(s, b, a, (-1.0, 0.0));
                    let _ = write!(
                        s,
                        r##"<text x="{:.1}" y="{:.1}" class="support-label" transform="rotate(-90 {:.1} {:.1})">{}</text>"##,
                        a.0 - 12.0,
                        a.1,
                        a.0 - 12.0,
                        a.1,
                        escape(&support.name)
                    );
                }
            }
        }
    }

    /// Bodies resting rigidly on a support: a block on it.
    fn draw_rigid(&self, s: &mut String, view: &View) {
        for (label, support) in &self.rigid {
            let SupportShape::Level { z, .. } = self.supports[*support].shape else {
                continue;
            };
            let (x, y) = view.px((0.14, z + 0.1));
            let w = 0.16 * view.scale;
            let h = 0.1 * view.scale;
            let _ = write!(
                s,
                r##"<rect x="{x:.1}" y="{y:.1}" width="{w:.1}" height="{h:.1}" class="mass"/>"##
            );
            let _ = write!(
                s,
                r##"<text x="{:.1}" y="{:.1}" class="body-label">{}</text>"##,
                x + w + 4.0,
                y + h / 2.0,
                escape(label)
            );
        }
    }

    /// One spring (and its damper) between its ends, with its name.
    fn draw_spring(&self, s: &mut String, view: &View, spring: &Spring, centres: &[Point]) {
        let a = centres[spring.a];
        let ra = self.bodies[spring.a].radius;
        let (p, q, stub) = match spring.b {
            End::Body(b) => {
                let c = centres[b];
                let rb = self.bodies[b].radius;
                let (ux, uz) = unit((c.0 - a.0, c.1 - a.1));
                let off = (spring.lane * uz, -spring.lane * ux);
                let pa = (a.0 + off.0, a.1 + off.1);
                let pb = (c.0 + off.0, c.1 + off.1);
                let start = if spring.lane == 0.0 { ra } else { 0.02 };
                let end = if spring.lane == 0.0 { rb } else { 0.02 };
                stub_line(s, view, a, pa);
                stub_line(s, view, c, pb);
                (
                    (pa.0 + ux * start, pa.1 + uz * start),
                    (pb.0 - ux * end, pb.1 - uz * end),
                    None,
                )
            }
            End::Support(k) => self.support_end(s, view, spring, a, ra, self.supports[k].shape),
        };
        if let Some((from, to)) = stub {
            stub_line(s, view, from, to);
        }
        let (p, q) = (view.px(p), view.px(q));
        if spring.damper {
            let (ux, uy) = unit((q.0 - p.0, q.1 - p.1));
            let n = (-uy * 7.0, ux * 7.0);
            let bar = |c: (f64, f64)| ((c.0 - n.0, c.1 - n.1), (c.0 + n.0, c.1 + n.1));
            let (p1, p2) = bar(p);
            let (q1, q2) = bar(q);
            let _ = write!(
                s,
                r##"<path d="M{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}" class="rigid"/>"##,
                p1.0, p1.1, p2.0, p2.1, q1.0, q1.1, q2.0, q2.1
            );
            zigzag(s, p1, q1);
            dashpot(s, p2, q2);
        } else {
            zigzag(s, p, q);
        }
        let mid = ((p.0 + q.0) / 2.0, (p.1 + q.1) / 2.0);
        let (ux, uy) = unit((q.0 - p.0, q.1 - p.1));
        let side = if spring.damper { 15.0 } else { 9.0 };
        // A spring drawn beside another between the same bodies, on its right: its name on
        // the right too, clear of the other's.
        let side = if spring.lane < 0.0 && matches!(spring.b, End::Body(_)) {
            -side
        } else {
            side
        };
        let (lx, ly) = (mid.0 - uy * side, mid.1 + ux * side);
        let anchor = if -uy * side >= 0.0 { "start" } else { "end" };
        let _ = write!(
            s,
            r##"<text x="{lx:.1}" y="{:.1}" class="spring-label" text-anchor="{anchor}">{}</text>"##,
            ly + 3.0,
            escape(&spring.name)
        );
    }

    /// The ends of a spring from body centre `a` to a support, and a rigid stub to draw.
    fn support_end(
        &self,
        s: &mut String,
        view: &View,
        spring: &Spring,
        a: Point,
        ra: f64,
        shape: SupportShape,
    ) -> (Point, Point, Option<(Point, Point)>) {
        match (shape, spring.axis) {
            (SupportShape::Level { z, .. }, Axis::Z) => {
                let x = a.0 + spring.lane;
                ((x, a.1 - ra), (x, z), None)
            }
            (SupportShape::Level { z, side, .. }, Axis::X) => {
                // A post standing on the support with a hatched stop at the body's height.
                let zb = a.1 + spring.lane;
                let x = a.0 + side * 0.2;
                stub_line(s, view, (x, z), (x, zb - 0.05));
                let top = view.px((x, zb + 0.05));
                let bottom = view.px((x, zb - 0.05));
                let normal = (side, 0.0);
                hatched(s, top, bottom, normal);
                let start = (a.0 + side * ra, zb);
                let from = if spring.lane == 0.0 {
                    None
                } else {
                    Some((a, start))
                };
                (start, (x, zb), from)
            }
            (SupportShape::Wall { x, .. }, Axis::X) => {
                let zb = a.1 + spring.lane;
                let side = if a.0 > x { -1.0 } else { 1.0 };
                (
                    (a.0 + side * ra, zb),
                    (x, zb),
                    Some((a, (a.0 + side * ra, zb))),
                )
            }
            (SupportShape::Wall { x, .. }, Axis::Z) => {
                // A ledge from the wall below the body; the spring from it up to an arm
                // from the body.
                let ledge_z = a.1 - 0.17;
                let xs = x + 0.11;
                let l0 = view.px((x, ledge_z));
                let l1 = view.px((xs + 0.04, ledge_z));
                hatched(s, l0, l1, (0.0, 1.0));
                let arm_z = a.1 - 0.04;
                ((xs, ledge_z), (xs, arm_z), Some((a, (xs, arm_z))))
            }
        }
    }
}

/// A rigid connecting line between two world points.
fn stub_line(s: &mut String, view: &View, a: Point, b: Point) {
    let (x1, y1) = view.px(a);
    let (x2, y2) = view.px(b);
    let _ = write!(
        s,
        r##"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" class="rigid"/>"##
    );
}

/// The unit vector along `v` (zero stays zero).
fn unit(v: (f64, f64)) -> (f64, f64) {
    let n = v.0.hypot(v.1);
    if n > 0.0 {
        (v.0 / n, v.1 / n)
    } else {
        (0.0, 0.0)
    }
}

/// A hatched ground line from `a` to `b` (pixels), the hatching on the side `normal`.
fn hatched(s: &mut String, a: (f64, f64), b: (f64, f64), normal: (f64, f64)) {
    let _ = write!(
        s,
        r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" class="ground"/>"##,
        a.0, a.1, b.0, b.1
    );
    let length = (b.0 - a.0).hypot(b.1 - a.1);
    let (ux, uy) = unit((b.0 - a.0, b.1 - a.1));
    let steps = (length / 7.0).floor() as usize;
    let mut d = String::new();
    for i in 0..=steps {
        let t = i as f64 * 7.0;
        let (x, y) = (a.0 + ux * t, a.1 + uy * t);
        let _ = write!(
            d,
            "M{x:.1},{y:.1}l{:.1},{:.1}",
            normal.0 * 6.0 - ux * 5.0,
            normal.1 * 6.0 - uy * 5.0
        );
    }
    let _ = write!(s, r##"<path d="{d}" class="hatch"/>"##);
}

/// A spring's zigzag from `p` to `q` (pixels).
fn zigzag(s: &mut String, p: (f64, f64), q: (f64, f64)) {
    let length = (q.0 - p.0).hypot(q.1 - p.1);
    let (ux, uy) = unit((q.0 - p.0, q.1 - p.1));
    let (nx, ny) = (-uy, ux);
    let lead = (length * 0.2).min(8.0);
    let teeth = 8;
    let pitch = (length - 2.0 * lead) / teeth as f64;
    let amplitude = 5.0;
    let mut d = format!("M{:.1},{:.1}", p.0, p.1);
    let at = |t: f64, side: f64| (p.0 + ux * t + nx * side, p.1 + uy * t + ny * side);
    let (x, y) = at(lead, 0.0);
    let _ = write!(d, "L{x:.1},{y:.1}");
    for i in 0..teeth {
        let side = if i % 2 == 0 { amplitude } else { -amplitude };
        let (x, y) = at(lead + pitch * (i as f64 + 0.5), side);
        let _ = write!(d, "L{x:.1},{y:.1}");
    }
    let (x, y) = at(length - lead, 0.0);
    let _ = write!(d, "L{x:.1},{y:.1}L{:.1},{:.1}", q.0, q.1);
    let _ = write!(s, r##"<path d="{d}" class="spring"/>"##);
}

/// A dashpot from `p` to `q` (pixels): a rod with a piston into a cylinder.
fn dashpot(s: &mut String, p: (f64, f64), q: (f64, f64)) {
    let length = (q.0 - p.0).hypot(q.1 - p.1);
    let (ux, uy) = unit((q.0 - p.0, q.1 - p.1));
    let (nx, ny) = (-uy, ux);
    let at = |t: f64, side: f64| (p.0 + ux * t + nx * side, p.1 + uy * t + ny * side);
    let w = 5.0;
    let (c0, piston, c1) = (length * 0.35, length * 0.5, length * 0.65);
    let pts = [
        at(0.0, 0.0),
        at(piston, 0.0),
        at(piston, -w + 1.5),
        at(piston, w - 1.5),
        at(c0, -w),
        at(c1, -w),
        at(c1, w),
        at(c0, w),
        at(c1, 0.0),
        at(length, 0.0),
    ];
    let _ = write!(
        s,
        r##"<path d="M{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}L{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}" class="damper"/>"##,
        pts[0].0,
        pts[0].1,
        pts[1].0,
        pts[1].1,
        pts[2].0,
        pts[2].1,
        pts[3].0,
        pts[3].1,
        pts[4].0,
        pts[4].1,
        pts[5].0,
        pts[5].1,
        pts[6].0,
        pts[6].1,
        pts[7].0,
        pts[7].1,
        pts[8].0,
        pts[8].1,
        pts[9].0,
        pts[9].1
    );
}

/// The mapping from world metres to SVG pixels.
struct View {
    scale: f64,
    x0: f64,
    z1: f64,
    width: f64,
    height: f64,
}

impl View {
    /// A view of the box `(x0, x1, z0, z1)` (m) at `scale` pixels per metre.
    fn new((x0, x1, z0, z1): (f64, f64, f64, f64), scale: f64) -> View {
        View {
            scale,
            x0,
            z1,
            width: (x1 - x0) * scale,
            height: (z1 - z0) * scale,
        }
    }

    /// Pixels of a world point.
    fn px(&self, p: Point) -> (f64, f64) {
        ((p.0 - self.x0) * self.scale, (self.z1 - p.1) * self.scale)
    }

    /// The opening `<svg>` tag with a title.
    fn open(&self, title: &str, class: &str) -> String {
        format!(
            r##"<svg xmlns="http://www.w3.org/2000/svg" class="{class}" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" role="img"><title>{}</title>"##,
            escape(title),
            w = self.width,
            h = self.height
        )
    }
}
